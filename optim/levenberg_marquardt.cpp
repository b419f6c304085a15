#include "optim/levenberg_marquardt.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "optim/detail/evaluation.hpp"

namespace holzer::optim {
namespace {

/// Marquardt's diagonal D_j = (J^T J)_jj is raised to at least this fraction of its largest
/// entry, so parameters the residuals do not see are still damped.
constexpr double kMinDiagonalFraction = 1e-12;
/// Floor of lambda after successful steps (relative to diag(J^T J)).
constexpr double kMinLambda = 1e-20;
/// Pure Gauss-Newton gives up when the step has been halved to this fraction.
constexpr double kMinStepFraction = 1e-20;

std::string Number(double value) {
  std::ostringstream out;
  out.precision(3);
  out << value;
  return out.str();
}

void Require(bool condition, const std::string& expectation, double got) {
  if (!condition) {
    throw std::invalid_argument("LevenbergMarquardtOptions: expected " + expectation + ", got " +
                                Number(got));
  }
}

void ValidateOptions(const LevenbergMarquardtOptions& o) {
  Require(o.max_iterations >= 1, "max_iterations >= 1", o.max_iterations);
  Require(o.function_tolerance >= 0.0, "function_tolerance >= 0", o.function_tolerance);
  Require(o.gradient_tolerance >= 0.0, "gradient_tolerance >= 0", o.gradient_tolerance);
  Require(o.parameter_tolerance >= 0.0, "parameter_tolerance >= 0", o.parameter_tolerance);
  Require(o.initial_lambda > 0.0 && std::isfinite(o.initial_lambda), "finite initial_lambda > 0",
          o.initial_lambda);
  Require(o.max_lambda >= o.initial_lambda, "max_lambda >= initial_lambda", o.max_lambda);
  Require(o.min_relative_decrease >= 0.0 && o.min_relative_decrease < 1.0,
          "0 <= min_relative_decrease < 1", o.min_relative_decrease);
  Require(o.max_consecutive_failures >= 0, "max_consecutive_failures >= 0",
          o.max_consecutive_failures);
  Require(o.stationarity_tolerance >= 0.0, "stationarity_tolerance >= 0", o.stationarity_tolerance);
}

}  // namespace

// One iteration on the scaled variables z = x / s (S = diag(s), J_z = J S, g = J_z^T r):
//   (1) F = { j : not (z_j at lower and g_j > 0) and not (z_j at upper and g_j < 0) }
//   (2) [J_z,F; sqrt(lambda D_F)] dz_F = [-r; 0] in the least-squares sense (QR), i.e.
//       (J_z,F^T J_z,F + lambda D_F) dz_F = -g_F, the damped Gauss-Newton step
//   (3) z+ = P(z + alpha dz), step = z+ - z (P: projection onto the bounds)
//   (4) predicted = -(g.step + 0.5 |J_z step|^2), rho = (cost - cost(z+)) / predicted
//   (5) accept when rho > min_relative_decrease: lambda *= max(1/3, 1 - (2 rho - 1)^3), nu = 2;
//       otherwise lambda *= nu, nu *= 2 (Nielsen), or alpha /= 2 for pure Gauss-Newton.
// With lambda = 0 and alpha = 1, (2) is theta = theta0 + (J^T J)^-1 J^T (y - y0) for whitened
// residuals r = (y0 - y) / sigma.
Estimate SolveLevenbergMarquardt(const LeastSquaresProblem& problem,
                                 const LevenbergMarquardtOptions& options) {
  ValidateOptions(options);
  const detail::Stopwatch clock;
  const std::string solver = options.gauss_newton ? "gauss_newton" : "levenberg_marquardt";

  detail::ProblemLayout layout;
  std::string error;
  if (!detail::ReadLayout(problem, &layout, &error)) {
    return detail::EarlyExit(solver, SolveStatus::kInvalidProblem, error, Eigen::VectorXd(),
                             clock.Seconds());
  }
  const int n = layout.n;
  const int m = layout.m;
  const Eigen::VectorXd& s = layout.scale;
  const Eigen::VectorXd lz = layout.lower.cwiseQuotient(s);
  const Eigen::VectorXd uz = layout.upper.cwiseQuotient(s);
  const auto to_x = [&](const Eigen::VectorXd& z) -> Eigen::VectorXd {
    return detail::Clamp(z.cwiseProduct(s), layout.lower, layout.upper);
  };

  detail::GuardedEvaluator evaluator(problem, n, m);
  Estimate estimate;
  SolveReport& report = estimate.report;
  report.solver = solver;

  Eigen::VectorXd z = detail::Clamp(layout.initial.cwiseQuotient(s), lz, uz);
  Eigen::VectorXd x = to_x(z);
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  bool jacobian_valid = evaluator.Jacobian(x, r, J);
  double cost = jacobian_valid ? detail::Cost(r) : std::numeric_limits<double>::quiet_NaN();
  report.initial_cost = cost;

  SolveStatus status = SolveStatus::kMaxIterations;
  std::string message =
      "maximum iterations (" + std::to_string(options.max_iterations) + ") reached";
  int iterations = 0;
  if (!jacobian_valid) {
    status = SolveStatus::kNumericalFailure;
    message = "at the initial point: " + evaluator.last_error();
  }

  Eigen::MatrixXd js;
  if (jacobian_valid) js = J * s.asDiagonal();
  double lambda = options.gauss_newton ? 0.0 : options.initial_lambda;
  double nu = 2.0;
  double alpha = 1.0;
  int consecutive_failures = 0;
  Eigen::VectorXd g;
  Eigen::VectorXd r_trial;
  std::vector<int> free_set;
  free_set.reserve(n);

  // Reaction to a rejected trial point; false when no further attempt makes sense.
  const auto reject = [&]() -> bool {
    if (options.gauss_newton) {
      alpha *= 0.5;
      if (alpha < kMinStepFraction) {
        status = SolveStatus::kNumericalFailure;
        message = "no decrease along the Gauss-Newton direction";
        return false;
      }
    } else {
      lambda *= nu;
      nu *= 2.0;
      if (lambda > options.max_lambda) {
        status = SolveStatus::kNumericalFailure;
        message = "damping exceeded max_lambda (" + Number(options.max_lambda) +
                  ") without a decrease of the cost";
        return false;
      }
    }
    return true;
  };

  while (jacobian_valid) {
    g = js.transpose() * r;
    const double projected_gradient = detail::ProjectedGradientNorm(z, g, lz, uz);
    if (projected_gradient <= options.gradient_tolerance) {
      status = SolveStatus::kConverged;
      message = "projected gradient " + Number(projected_gradient) + " <= gradient_tolerance";
      break;
    }
    if (iterations >= options.max_iterations) break;
    ++iterations;

    // (1) free variables
    free_set.clear();
    for (int j = 0; j < n; ++j)
      if (!detail::HeldByBound(z(j), g(j), lz(j), uz(j), 0.0)) free_set.push_back(j);
    const int nf = static_cast<int>(free_set.size());
    // (2) damped step on the free variables
    const int rows = m + (lambda > 0.0 ? nf : 0);
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(rows, nf);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(rows);
    b.head(m) = -r;
    for (int k = 0; k < nf; ++k) a.col(k).head(m) = js.col(free_set[k]);
    if (lambda > 0.0) {
      const Eigen::VectorXd diagonal = js.colwise().squaredNorm().transpose();
      const double max_diagonal = diagonal.size() > 0 ? diagonal.maxCoeff() : 0.0;
      const double floor = max_diagonal > 0.0 ? kMinDiagonalFraction * max_diagonal : 1.0;
      for (int k = 0; k < nf; ++k) {
        a(m + k, k) = std::sqrt(lambda * std::max(diagonal(free_set[k]), floor));
      }
    }
    const Eigen::VectorXd step_free = a.completeOrthogonalDecomposition().solve(b);
    if (!step_free.allFinite()) {
      status = SolveStatus::kNumericalFailure;
      message = "the linearised system gave a non-finite step";
      break;
    }
    // (3) projected trial point
    Eigen::VectorXd dz = Eigen::VectorXd::Zero(n);
    for (int k = 0; k < nf; ++k) dz(free_set[k]) = alpha * step_free(k);
    const Eigen::VectorXd z_trial = detail::Clamp(z + dz, lz, uz);
    const Eigen::VectorXd step = z_trial - z;
    const double step_norm = step.norm();
    if (step_norm <= options.parameter_tolerance * (z.norm() + options.parameter_tolerance)) {
      status = SolveStatus::kConverged;
      message = "relative step " + Number(step_norm / (z.norm() + options.parameter_tolerance)) +
                " <= parameter_tolerance";
      break;
    }
    // (4) model and actual decrease
    const double predicted = -(g.dot(step) + 0.5 * (js * step).squaredNorm());
    const Eigen::VectorXd x_trial = to_x(z_trial);
    if (!evaluator.Residuals(x_trial, r_trial)) {
      if (++consecutive_failures > options.max_consecutive_failures) {
        status = SolveStatus::kNumericalFailure;
        message = std::to_string(consecutive_failures) +
                  " consecutive trial points failed to evaluate; last: " + evaluator.last_error();
        break;
      }
      if (!reject()) break;
      continue;
    }
    consecutive_failures = 0;
    const double cost_trial = detail::Cost(r_trial);
    const double actual = cost - cost_trial;
    const double rho = predicted > 0.0 ? actual / predicted : -1.0;
    if (!(rho > options.min_relative_decrease)) {
      if (!reject()) break;
      continue;
    }
    // (5) accept
    const double cost_before = cost;
    z = z_trial;
    x = x_trial;
    jacobian_valid = evaluator.Jacobian(x, r, J);
    if (!jacobian_valid) {
      cost = cost_trial;
      status = SolveStatus::kNumericalFailure;
      message = "at an accepted point: " + evaluator.last_error();
      break;
    }
    cost = detail::Cost(r);
    js = J * s.asDiagonal();
    if (!options.gauss_newton) {
      const double t = 2.0 * rho - 1.0;
      lambda = std::max(kMinLambda, lambda * std::max(1.0 / 3.0, 1.0 - t * t * t));
      nu = 2.0;
    }
    alpha = 1.0;
    if (actual <= options.function_tolerance * cost_before) {
      status = SolveStatus::kConverged;
      message = "relative cost decrease " + Number(cost_before > 0.0 ? actual / cost_before : 0.0) +
                " <= function_tolerance";
      break;
    }
  }

  if (jacobian_valid)
    status = detail::VerifyStationary(status, js, r, z, lz, uz, options.stationarity_tolerance,
                                      SolveStatus::kSolverFailure, &message);
  estimate.x = x;
  report.status = status;
  report.message = message;
  report.iterations = iterations;
  report.residual_evaluations = evaluator.residual_evaluations();
  report.jacobian_evaluations = evaluator.jacobian_evaluations();
  report.final_cost = cost;
  detail::AttachCovariance(jacobian_valid ? &J : nullptr, cost, options.covariance, &estimate);
  report.seconds = clock.Seconds();
  return estimate;
}

}  // namespace holzer::optim
