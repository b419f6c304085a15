// ScalarResidualProblem: dual Jacobian against central differences (with chunking), values,
// and the problem checks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/scalars.hpp"
#include "optim/problem.hpp"
#include "tests/optim/test_problems.hpp"

namespace holzer::optim {
namespace {

using testing::Sci;

/// Dual value against double value (the same arithmetic).
constexpr double kValueTolerance = 1e-14;
/// Dual Jacobian against central differences, relative to max(1, |J_ij|).
constexpr double kJacobianTolerance = 1e-7;

constexpr double kInf = std::numeric_limits<double>::infinity();

static_assert(kMaxDerivatives == 16, "the sizes 17, 20 and 33 below need 2 or 3 chunks");

/// Central differences with step cbrt(eps) max(1, |x_j|).
Eigen::MatrixXd CentralDifferences(const LeastSquaresProblem& problem, const Eigen::VectorXd& x) {
  const double base_step = std::cbrt(std::numeric_limits<double>::epsilon());
  Eigen::MatrixXd J(problem.NumResiduals(), x.size());
  Eigen::VectorXd r_plus;
  Eigen::VectorXd r_minus;
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    const double h = base_step * std::max(1.0, std::abs(x(j)));
    Eigen::VectorXd x_plus = x;
    Eigen::VectorXd x_minus = x;
    x_plus(j) += h;
    x_minus(j) -= h;
    EXPECT_TRUE(problem.Residuals(x_plus, r_plus, nullptr));
    EXPECT_TRUE(problem.Residuals(x_minus, r_minus, nullptr));
    J.col(j) = (r_plus - r_minus) / (x_plus(j) - x_minus(j));
  }
  return J;
}

/// Largest |J_ad - J_fd| / max(1, |J_ad|) and the value mismatch |r_jacobian - r_residuals|.
struct JacobianCheck {
  double jacobian_error = 0.0;
  double value_error = 0.0;
};

JacobianCheck Check(const LeastSquaresProblem& problem, const Eigen::VectorXd& x) {
  Eigen::VectorXd r;
  Eigen::VectorXd r_jacobian;
  Eigen::MatrixXd J;
  std::string error;
  EXPECT_TRUE(problem.Residuals(x, r, &error)) << error;
  EXPECT_TRUE(problem.Jacobian(x, r_jacobian, J, &error)) << error;
  EXPECT_EQ(J.rows(), problem.NumResiduals());
  EXPECT_EQ(J.cols(), x.size());
  const Eigen::MatrixXd fd = CentralDifferences(problem, x);
  JacobianCheck check;
  check.value_error = (r - r_jacobian).cwiseAbs().maxCoeff();
  check.jacobian_error = ((J - fd).array().abs() / J.array().abs().max(1.0)).maxCoeff();
  return check;
}

class optim_ScalarResidualProblemJacobian : public ::testing::TestWithParam<int> {};

TEST_P(optim_ScalarResidualProblemJacobian, MatchesCentralDifferences) {
  const int n = GetParam();
  const auto problem = testing::MakeCoupledProblem(n);
  const Eigen::VectorXd x = InitialPoint(*problem);
  const JacobianCheck check = Check(*problem, x);
  EXPECT_LE(check.value_error, kValueTolerance);
  EXPECT_LE(check.jacobian_error, kJacobianTolerance) << "n = " << n;
  RecordProperty("jacobian_error", Sci(check.jacobian_error));
}

// 3: one chunk; 16: exactly kMaxDerivatives; 17, 20, 33: two and three chunks.
INSTANTIATE_TEST_SUITE_P(Sizes, optim_ScalarResidualProblemJacobian,
                         ::testing::Values(3, kMaxDerivatives, kMaxDerivatives + 1, 20, 33));

TEST(optim_ScalarResidualProblem, ConstantResidualHasZeroRow) {
  const int n = 20;
  const auto problem = testing::MakeCoupledProblem(n);
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  ASSERT_TRUE(problem->Jacobian(InitialPoint(*problem), r, J, nullptr));
  EXPECT_EQ(r(n), 1.0);
  EXPECT_EQ(J.row(n).cwiseAbs().maxCoeff(), 0.0);
  // The weighted sum r(n + 1) = sum (j + 1) x_j has the exact gradient (1, ..., n) in both
  // chunks.
  for (int j = 0; j < n; ++j) EXPECT_EQ(J(n + 1, j), j + 1.0);
}

TEST(optim_ScalarResidualProblem, SinusoidAndRosenbrockJacobians) {
  const testing::SinusoidData data = testing::MakeSinusoidData(7);
  const auto sinusoid = testing::MakeSinusoidProblem(data);
  const JacobianCheck at_start = Check(*sinusoid, InitialPoint(*sinusoid));
  const JacobianCheck at_truth = Check(*sinusoid, data.truth);
  EXPECT_LE(at_start.jacobian_error, kJacobianTolerance);
  EXPECT_LE(at_truth.jacobian_error, kJacobianTolerance);
  EXPECT_LE(at_start.value_error, kValueTolerance);
  const auto rosenbrock = testing::MakeRosenbrockProblem();
  const JacobianCheck check = Check(*rosenbrock, Eigen::Vector2d(-1.2, 1.0));
  EXPECT_LE(check.jacobian_error, kJacobianTolerance);
}

struct FalseResiduals {
  template <class T>
  bool operator()(const Eigen::Matrix<T, -1, 1>&, Eigen::Matrix<T, -1, 1>&) const {
    return false;
  }
};

struct ShortResiduals {
  template <class T>
  bool operator()(const Eigen::Matrix<T, -1, 1>& x, Eigen::Matrix<T, -1, 1>& r) const {
    r.resize(1);
    r(0) = x(0);
    return true;
  }
};

TEST(optim_ScalarResidualProblem, FunctorFailuresBecomeMessages) {
  const std::vector<Parameter> parameters = {Parameter{"a", 1.0}};
  const ScalarResidualProblem<FalseResiduals> false_problem(parameters, 2);
  const ScalarResidualProblem<ShortResiduals> short_problem(parameters, 2);
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  std::string error;
  EXPECT_FALSE(false_problem.Residuals(Eigen::VectorXd::Ones(1), r, &error));
  EXPECT_NE(error.find("returned false"), std::string::npos) << error;
  EXPECT_FALSE(false_problem.Jacobian(Eigen::VectorXd::Ones(1), r, J, nullptr));
  EXPECT_FALSE(short_problem.Residuals(Eigen::VectorXd::Ones(1), r, &error));
  EXPECT_NE(error.find("expected 2 residuals, got 1"), std::string::npos) << error;
  EXPECT_FALSE(short_problem.Jacobian(Eigen::VectorXd::Ones(1), r, J, &error));
  EXPECT_FALSE(short_problem.Residuals(Eigen::VectorXd::Ones(2), r, &error));
  EXPECT_NE(error.find("expected 1 parameters, got 2"), std::string::npos) << error;
}

TEST(optim_ValidateProblem, AcceptsGoodAndNamesTheDefect) {
  std::string error;
  EXPECT_TRUE(ValidateProblem(*testing::MakeRosenbrockProblem(), &error)) << error;

  const auto check = [](std::vector<Parameter> parameters, int m, const std::string& expected) {
    const ScalarResidualProblem<FalseResiduals> problem(std::move(parameters), m);
    std::string message;
    EXPECT_FALSE(ValidateProblem(problem, &message));
    EXPECT_NE(message.find(expected), std::string::npos) << message;
  };
  check({}, 1, "expected at least one parameter");
  check({Parameter{"a", 1.0}}, 0, "expected at least one residual");
  check({Parameter{"a", 1.0, 2.0, 1.0}}, 1, "parameter 0 'a': expected lower <= upper");
  check({Parameter{"a", 1.0}, Parameter{"b", 1.0, -kInf, kInf, 0.0}}, 1,
        "parameter 1 'b': expected a finite scale > 0");
  check({Parameter{"a", std::nan("")}}, 1, "expected a finite initial value");
  check({Parameter{"a", 1.0, kInf, kInf}}, 1, "expected bounds admitting a finite value");
}

TEST(optim_InitialPoint, ClampsIntoBounds) {
  const ScalarResidualProblem<FalseResiduals> problem(
      {Parameter{"a", -5.0, -1.0, 1.0}, Parameter{"b", 5.0, -1.0, 1.0}, Parameter{"c", 0.5}}, 1);
  EXPECT_EQ(InitialPoint(problem), Eigen::Vector3d(-1.0, 1.0, 0.5));
}

}  // namespace
}  // namespace holzer::optim
