// Every solver on the same problems: exact linear least squares, a noisy damped sinusoid,
// Rosenbrock, an active bound, failing models, report fields.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "optim/ipopt_solver.hpp"
#include "optim/levenberg_marquardt.hpp"
#include "optim/nlopt_solver.hpp"
#include "tests/optim/test_problems.hpp"

namespace holzer::optim {
namespace {

using testing::Sci;

/// Linear problem: |x - x*|_j / scale_j against the closed form.
constexpr double kLinearEstimateTolerance = 1e-8;
/// Linear problem: covariance against sigma^2 (A^T A)^-1, relative (max-norm).
constexpr double kLinearCovarianceTolerance = 1e-8;
/// Damped sinusoid: |x - truth|_j <= this many reported standard deviations.
constexpr double kTruthInSigmas = 4.0;
/// Damped sinusoid: every solver's estimate agrees with Levenberg-Marquardt's to this many
/// standard deviations.
constexpr double kAgreementInSigmas = 1e-3;
/// Rosenbrock: |x - (1, 1)|_inf for the main solvers.
constexpr double kRosenbrockTolerance = 1e-6;
/// Rosenbrock: |x - (1, 1)|_inf for Nelder-Mead and COBYLA.
constexpr double kLooseRosenbrockTolerance = 1e-4;
/// Bounded Rosenbrock: distance of x0 from its active upper bound 0.5.
constexpr double kBoundTolerance = 1e-8;
/// Bounded Rosenbrock: |x1 - 0.25|.
constexpr double kBoundedSolutionTolerance = 1e-6;

struct SolverCase {
  std::string name;
  std::function<Estimate(const LeastSquaresProblem&)> solve;
  double rosenbrock_tolerance = kRosenbrockTolerance;
};

void PrintTo(const SolverCase& solver, std::ostream* out) { *out << solver.name; }

std::string CaseName(const ::testing::TestParamInfo<SolverCase>& info) { return info.param.name; }

IpoptOptions QuickIpopt() {
  IpoptOptions options;
  options.max_seconds = 10.0;
  return options;
}

std::vector<SolverCase> MainSolvers() {
  LevenbergMarquardtOptions gauss_newton;
  gauss_newton.gauss_newton = true;
  return {
      {"LevenbergMarquardt",
       [](const LeastSquaresProblem& p) { return SolveLevenbergMarquardt(p); }},
      {"GaussNewton",
       [gauss_newton](const LeastSquaresProblem& p) {
         return SolveLevenbergMarquardt(p, gauss_newton);
       }},
      {"Ipopt", [](const LeastSquaresProblem& p) { return SolveIpopt(p, QuickIpopt()); }},
      {"NloptLbfgs", [](const LeastSquaresProblem& p) { return SolveNlopt(p); }},
      {"NloptBobyqa",
       [](const LeastSquaresProblem& p) { return SolveNlopt(p, NloptOptions::DerivativeFree()); }},
  };
}

std::vector<SolverCase> VariantSolvers() {
  IpoptOptions limited_memory = QuickIpopt();
  limited_memory.limited_memory = true;
  const auto nlopt = [](NloptAlgorithm algorithm, double relative_x_tolerance = 1e-12) {
    NloptOptions options;
    options.algorithm = algorithm;
    options.relative_x_tolerance = relative_x_tolerance;
    return [options](const LeastSquaresProblem& p) { return SolveNlopt(p, options); };
  };
  return {
      {"IpoptLimitedMemory",
       [limited_memory](const LeastSquaresProblem& p) { return SolveIpopt(p, limited_memory); }},
      {"NloptSlsqp", nlopt(NloptAlgorithm::kSlsqp)},
      {"NloptMma", nlopt(NloptAlgorithm::kMma)},
      {"NloptNelderMead", nlopt(NloptAlgorithm::kNelderMead), kLooseRosenbrockTolerance},
      // COBYLA's linear models crawl along the valley: xtol_rel 1e-8 stops it after ~14400
      // evaluations (with 1e-12 it is still improving at the 20000 budget).
      {"NloptCobyla", nlopt(NloptAlgorithm::kCobyla, 1e-8), kLooseRosenbrockTolerance},
  };
}

class optim_Solver : public ::testing::TestWithParam<SolverCase> {};
class optim_SolverVariant : public ::testing::TestWithParam<SolverCase> {};

TEST_P(optim_Solver, LinearLeastSquaresIsExact) {
  const testing::LinearData data = testing::MakeLinearData(11);
  const auto problem = testing::MakeLinearProblem(data);
  const Estimate estimate = GetParam().solve(*problem);
  ASSERT_EQ(estimate.report.status, SolveStatus::kConverged) << estimate.report.message;
  const Eigen::Vector3d scale(1e3, 1.0, 1e-2);
  const double estimate_error =
      (estimate.x - data.solution).cwiseQuotient(scale).cwiseAbs().maxCoeff();
  const double covariance_error = (estimate.covariance - data.covariance).cwiseAbs().maxCoeff() /
                                  data.covariance.cwiseAbs().maxCoeff();
  EXPECT_LE(estimate_error, kLinearEstimateTolerance) << estimate.report.Summary();
  EXPECT_LE(covariance_error, kLinearCovarianceTolerance);
  EXPECT_EQ(estimate.covariance_status, CovarianceStatus::kOk);
  RecordProperty("estimate_error", Sci(estimate_error));
  RecordProperty("covariance_error", Sci(covariance_error));
  RecordProperty("summary", estimate.report.Summary());
}

TEST_P(optim_Solver, DampedSinusoidRecoversTruth) {
  const testing::SinusoidData data = testing::MakeSinusoidData(2024);
  const auto problem = testing::MakeSinusoidProblem(data);
  const Estimate estimate = GetParam().solve(*problem);
  ASSERT_EQ(estimate.report.status, SolveStatus::kConverged) << estimate.report.message;
  ASSERT_EQ(estimate.covariance_status, CovarianceStatus::kOk);
  const Eigen::VectorXd sigmas =
      (estimate.x - data.truth).cwiseQuotient(estimate.standard_deviation);
  EXPECT_LE(sigmas.cwiseAbs().maxCoeff(), kTruthInSigmas) << sigmas.transpose();
  const Estimate reference = SolveLevenbergMarquardt(*problem);
  const double agreement =
      (estimate.x - reference.x).cwiseQuotient(reference.standard_deviation).cwiseAbs().maxCoeff();
  EXPECT_LE(agreement, kAgreementInSigmas);
  RecordProperty("truth_in_sigmas", Sci(sigmas.cwiseAbs().maxCoeff()));
  RecordProperty("agreement_in_sigmas", Sci(agreement));
  RecordProperty("summary", estimate.report.Summary());
}

void ExpectRosenbrockMinimum(const SolverCase& solver) {
  const auto problem = testing::MakeRosenbrockProblem();
  const Estimate estimate = solver.solve(*problem);
  ASSERT_EQ(estimate.report.status, SolveStatus::kConverged) << estimate.report.message;
  const double error = (estimate.x - Eigen::Vector2d(1.0, 1.0)).cwiseAbs().maxCoeff();
  EXPECT_LE(error, solver.rosenbrock_tolerance) << estimate.report.Summary();
  ::testing::Test::RecordProperty("error", Sci(error));
  ::testing::Test::RecordProperty("summary", estimate.report.Summary());
}

void ExpectActiveBound(const SolverCase& solver) {
  const auto problem = testing::MakeRosenbrockProblem(0.5);
  const Estimate estimate = solver.solve(*problem);
  ASSERT_EQ(estimate.report.status, SolveStatus::kConverged) << estimate.report.message;
  EXPECT_LE(estimate.x(0), 0.5);
  EXPECT_GE(estimate.x(0), 0.5 - kBoundTolerance) << estimate.report.Summary();
  EXPECT_NEAR(estimate.x(1), 0.25, kBoundedSolutionTolerance);
  ::testing::Test::RecordProperty("bound_gap", Sci(0.5 - estimate.x(0)));
  ::testing::Test::RecordProperty("summary", estimate.report.Summary());
}

TEST_P(optim_Solver, RosenbrockConvergesToOneOne) { ExpectRosenbrockMinimum(GetParam()); }
TEST_P(optim_SolverVariant, RosenbrockConvergesToOneOne) { ExpectRosenbrockMinimum(GetParam()); }

TEST_P(optim_Solver, SolutionSitsOnActiveBound) { ExpectActiveBound(GetParam()); }

TEST_P(optim_Solver, FailingModelsEndWithAStatusAndTheMessage) {
  struct Failure {
    testing::FailureMode mode;
    int healthy_calls;
    const char* message;
  };
  const Failure failures[] = {
      {testing::FailureMode::kThrowStd, 0, "model blew up"},
      {testing::FailureMode::kThrowStd, 3, "model blew up"},
      {testing::FailureMode::kReturnFalse, 0, "cannot evaluate here"},
      {testing::FailureMode::kReturnFalse, 3, "cannot evaluate here"},
      {testing::FailureMode::kThrowUnknown, 2, "unknown exception"},
      {testing::FailureMode::kNonFinite, 3, "non-finite residual"},
  };
  for (const Failure& failure : failures) {
    SCOPED_TRACE(std::string(failure.message) + " after " + std::to_string(failure.healthy_calls) +
                 " healthy calls");
    const auto problem = testing::MakeFailingProblem(failure.mode, failure.healthy_calls);
    Estimate estimate;
    EXPECT_NO_THROW(estimate = GetParam().solve(*problem));
    EXPECT_NE(estimate.report.status, SolveStatus::kConverged);
    EXPECT_NE(estimate.report.message.find(failure.message), std::string::npos)
        << estimate.report.message;
    EXPECT_EQ(estimate.x.size(), 2);
    if (failure.healthy_calls == 0) {
      EXPECT_EQ(estimate.report.status, SolveStatus::kNumericalFailure);
      EXPECT_EQ(estimate.x, Eigen::Vector2d(-1.2, 1.0));
      EXPECT_EQ(estimate.covariance_status, CovarianceStatus::kNotComputed);
      EXPECT_TRUE(std::isnan(estimate.standard_deviation(0)));
    }
  }
}

TEST_P(optim_Solver, InvalidProblemIsAStatus) {
  testing::SinusoidData data = testing::MakeSinusoidData(1);
  data.parameters[2].lower = 1.0;
  data.parameters[2].upper = 0.5;
  const auto problem = testing::MakeSinusoidProblem(data);
  const Estimate estimate = GetParam().solve(*problem);
  EXPECT_EQ(estimate.report.status, SolveStatus::kInvalidProblem);
  EXPECT_NE(estimate.report.message.find("parameter 2 'b': expected lower <= upper"),
            std::string::npos)
      << estimate.report.message;
}

TEST_P(optim_Solver, ReportIsFilled) {
  const testing::SinusoidData data = testing::MakeSinusoidData(2024);
  const auto problem = testing::MakeSinusoidProblem(data);
  const Estimate estimate = GetParam().solve(*problem);
  const SolveReport& report = estimate.report;
  EXPECT_FALSE(report.solver.empty());
  EXPECT_EQ(report.status, SolveStatus::kConverged);
  EXPECT_FALSE(report.message.empty());
  EXPECT_GT(report.iterations, 0);
  EXPECT_GT(report.residual_evaluations + report.jacobian_evaluations, 0);
  EXPECT_GT(report.jacobian_evaluations, 0);  // at least the one for the covariance
  EXPECT_LT(report.final_cost, report.initial_cost);
  EXPECT_GE(report.seconds, 0.0);
  EXPECT_EQ(report.Summary().rfind(report.solver + ": converged, ", 0), 0u) << report.Summary();
  RecordProperty("summary", report.Summary());
}

INSTANTIATE_TEST_SUITE_P(Each, optim_Solver, ::testing::ValuesIn(MainSolvers()), CaseName);
INSTANTIATE_TEST_SUITE_P(Each, optim_SolverVariant, ::testing::ValuesIn(VariantSolvers()),
                         CaseName);

TEST(optim_Nlopt, RoundoffLimitedKeepsTheBestPointAndIsVerified) {
  const testing::LinearData data = testing::MakeLinearData(11);
  const auto problem = testing::MakeLinearProblem(data);
  NloptOptions options = NloptOptions::DerivativeFree();
  options.relative_x_tolerance = 0.0;  // nothing but roundoff stops BOBYQA
  options.relative_f_tolerance = 0.0;
  const Estimate accepted = SolveNlopt(*problem, options);
  EXPECT_NE(accepted.report.message.find("ROUNDOFF_LIMITED"), std::string::npos)
      << accepted.report.message;
  EXPECT_EQ(accepted.report.status, SolveStatus::kConverged) << accepted.report.message;
  const Eigen::Vector3d scale(1e3, 1.0, 1e-2);
  const double error = (accepted.x - data.solution).cwiseQuotient(scale).cwiseAbs().maxCoeff();
  EXPECT_LE(error, kLinearEstimateTolerance);
  RecordProperty("message", accepted.report.message);
  RecordProperty("estimate_error", Sci(error));

  options.roundoff_tolerance = 1e-12;  // now the same point is not accepted
  const Estimate rejected = SolveNlopt(*problem, options);
  EXPECT_EQ(rejected.report.status, SolveStatus::kNumericalFailure);
  EXPECT_NE(rejected.report.message.find("not converged: best point is"), std::string::npos)
      << rejected.report.message;
  EXPECT_NE(rejected.report.message.find("(> 1e-12)"), std::string::npos)
      << rejected.report.message;
  EXPECT_EQ(rejected.x, accepted.x);
  EXPECT_EQ(rejected.covariance_status, CovarianceStatus::kOk);
}

TEST(optim_Convergence, AClaimedConvergenceShortOfTheOptimumIsNotReported) {
  // Each solver stopped early by its own test (a relative cost decrease of 0.5, Ipopt
  // tolerances of 1e3 and more) would say "converged" on Rosenbrock's valley; the first-order test
  // in whitened units (the Gauss-Newton step from the point) says how far it is, and the status is
  // not converged; the point reached is kept and its solver's words stay in the message.
  const auto problem = testing::MakeRosenbrockProblem();
  LevenbergMarquardtOptions lm;
  lm.function_tolerance = 0.5;
  const Estimate early = SolveLevenbergMarquardt(*problem, lm);
  EXPECT_EQ(early.report.status, SolveStatus::kSolverFailure) << early.report.message;
  EXPECT_NE(early.report.message.find("<= function_tolerance"), std::string::npos)
      << early.report.message;
  EXPECT_NE(early.report.message.find("not converged: best point is"), std::string::npos)
      << early.report.message;
  EXPECT_EQ(early.x.size(), 2);
  EXPECT_LT(early.report.final_cost, early.report.initial_cost);
  IpoptOptions ipopt;
  ipopt.tolerance = 1e3;
  ipopt.numeric_options["dual_inf_tol"] = 1e6;
  ipopt.numeric_options["compl_inf_tol"] = 1e6;
  const Estimate loose = SolveIpopt(*problem, ipopt);
  EXPECT_NE(loose.report.message.find("Solve_Succeeded"), std::string::npos)
      << loose.report.message;
  EXPECT_EQ(loose.report.status, SolveStatus::kSolverFailure) << loose.report.message;
  EXPECT_NE(loose.report.message.find("not converged"), std::string::npos) << loose.report.message;
  // With the defaults both reach (1, 1) and pass the test (within 1e-4 standard deviations).
  for (const Estimate& e : {SolveLevenbergMarquardt(*problem), SolveIpopt(*problem)}) {
    EXPECT_EQ(e.report.status, SolveStatus::kConverged) << e.report.message;
    EXPECT_NE(e.report.message.find("standard deviations from the linearised optimum (<="),
              std::string::npos)
        << e.report.message;
  }
}

TEST(optim_SolverOptions, InvalidOptionsThrow) {
  const auto problem = testing::MakeRosenbrockProblem();
  LevenbergMarquardtOptions lm;
  lm.max_iterations = 0;
  EXPECT_THROW(SolveLevenbergMarquardt(*problem, lm), std::invalid_argument);
  IpoptOptions ipopt;
  ipopt.string_options["no_such_option"] = "yes";
  EXPECT_THROW(SolveIpopt(*problem, ipopt), std::invalid_argument);
  NloptOptions nlopt;
  nlopt.max_evaluations = 0;
  EXPECT_THROW(SolveNlopt(*problem, nlopt), std::invalid_argument);
}

TEST(optim_SolverOptions, BudgetsEndWithMaxIterations) {
  const auto problem = testing::MakeRosenbrockProblem();
  LevenbergMarquardtOptions lm;
  lm.max_iterations = 2;
  EXPECT_EQ(SolveLevenbergMarquardt(*problem, lm).report.status, SolveStatus::kMaxIterations);
  IpoptOptions ipopt;
  ipopt.max_iterations = 2;
  EXPECT_EQ(SolveIpopt(*problem, ipopt).report.status, SolveStatus::kMaxIterations);
  NloptOptions nlopt = NloptOptions::DerivativeFree();
  nlopt.max_evaluations = 10;
  const Estimate estimate = SolveNlopt(*problem, nlopt);
  EXPECT_EQ(estimate.report.status, SolveStatus::kMaxIterations);
  EXPECT_EQ(estimate.report.iterations, 10);
}

}  // namespace
}  // namespace holzer::optim
