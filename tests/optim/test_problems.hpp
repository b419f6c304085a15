// Problems shared by the optim tests. The dual-number instantiations live in
// test_problems.cpp only, so the test files themselves compile quickly.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "optim/problem.hpp"

namespace holzer::optim::testing {

/// Standard normal deviates: std::mt19937 words turned into uniforms by hand, then
/// Box-Muller, so the numbers are the same with every standard library.
class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint32_t seed) : engine_(seed) {}
  double Next();

 private:
  double Uniform();  // in (0, 1)
  std::mt19937 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

/// y = A x_true + sigma e with the closed-form whitened least-squares solution
/// x* = (A^T A)^-1 A^T y and covariance sigma^2 (A^T A)^-1 (both computed by equilibrated QR).
/// Columns are [1e-3, t, 100 t^2], x_true = (2e3, -3, 5e-3), so the parameter scales are
/// (1e3, 1, 1e-2).
struct LinearData {
  Eigen::MatrixXd A;
  Eigen::VectorXd y;
  double sigma = 0.1;
  std::vector<Parameter> parameters;
  Eigen::VectorXd solution;
  Eigen::MatrixXd covariance;
};
LinearData MakeLinearData(std::uint32_t seed);
/// r = (A x - y) / sigma, written directly against LeastSquaresProblem (no dual numbers).
std::unique_ptr<LeastSquaresProblem> MakeLinearProblem(const LinearData& data);

/// y = A e^{-b t} cos(w t) + B e^{-b t} sin(w t) + sigma e at 80 times in [0, 8];
/// parameters (A, B, b, w), truth (1, 0.5, 0.3, 2), sigma = 0.02.
struct SinusoidData {
  Eigen::VectorXd t;
  Eigen::VectorXd y;
  double sigma = 0.02;
  Eigen::VectorXd truth;
  std::vector<Parameter> parameters;
};
SinusoidData MakeSinusoidData(std::uint32_t seed);
/// The damped-sinusoid residuals through ScalarResidualProblem.
std::unique_ptr<LeastSquaresProblem> MakeSinusoidProblem(const SinusoidData& data);

/// Rosenbrock as residuals r = (10 (x1 - x0^2), 1 - x0) through ScalarResidualProblem, start
/// (-1.2, 1), x0 <= x0_upper. Minimum (1, 1); with x0_upper = 0.5 it is (0.5, 0.25).
std::unique_ptr<LeastSquaresProblem> MakeRosenbrockProblem(
    double x0_upper = std::numeric_limits<double>::infinity());

/// How MakeFailingProblem fails.
enum class FailureMode {
  kThrowStd,      ///< throws std::runtime_error("model blew up")
  kThrowUnknown,  ///< throws 42 (not a std::exception)
  kReturnFalse,   ///< returns false with "cannot evaluate here"
  kNonFinite,     ///< returns NaN residuals
};
/// Rosenbrock whose Residuals() and Jacobian() succeed for the first healthy_calls calls (both
/// counted together) and fail in the given way afterwards.
std::unique_ptr<LeastSquaresProblem> MakeFailingProblem(FailureMode mode, int healthy_calls);

/// n parameters, n + 4 residuals coupling parameters across chunk boundaries (sin, cos, exp,
/// sqrt, pow, products) plus one constant residual (empty derivative vector).
std::unique_ptr<LeastSquaresProblem> MakeCoupledProblem(int n);

/// A number for RecordProperty: 3 significant digits, scientific ("1.234e-09").
std::string Sci(double value);

}  // namespace holzer::optim::testing
