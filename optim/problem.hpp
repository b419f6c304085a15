// Solver-independent least-squares problem.
//
// Notation (used throughout optim/):
//   x  parameters in user units, n = x.size(), ordered as parameters()
//   r  whitened residuals r_i = (y_model,i - y_meas,i) / sigma_i, m = r.size()
//   J  Jacobian dr/dx, m x n
//   cost = 0.5 r.r (the negative log-likelihood up to a constant for Gaussian noise)
//   Fisher information = J^T J, covariance of the estimate ~ (J^T J)^-1
//   z  scaled variables z_j = x_j / scale_j: what the solvers iterate on
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/scalars.hpp"

namespace holzer::optim {

/// One unknown of a problem (all values in user units).
struct Parameter {
  std::string name;                                         ///< Used in messages.
  double initial = 0.0;                                     ///< Starting value.
  double lower = -std::numeric_limits<double>::infinity();  ///< Lower bound (-inf: none).
  double upper = std::numeric_limits<double>::infinity();   ///< Upper bound (+inf: none).
  double scale = 1.0;  ///< Typical magnitude (> 0); solvers work internally on x / scale.
};

/// A least-squares problem: minimise cost = 0.5 |r(x)|^2 subject to lower <= x <= upper.
///
/// Evaluations return false (and, if error is not null, a message) for a numerical failure at
/// x, e.g. a model that cannot be evaluated there; they may also throw. The solvers catch
/// everything at their boundary and turn it into a SolveStatus.
class LeastSquaresProblem {
 public:
  virtual ~LeastSquaresProblem() = default;

  /// The unknowns, their starts, bounds and scales (n entries).
  virtual const std::vector<Parameter>& parameters() const = 0;

  /// Number m of residuals.
  virtual int NumResiduals() const = 0;

  /// Whitened residuals r (resized to m) at x (n entries).
  virtual bool Residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r,
                         std::string* error) const = 0;

  /// Residuals r (m) and Jacobian J = dr/dx (m x n) at x.
  virtual bool Jacobian(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd& J,
                        std::string* error) const = 0;

  /// Number n of parameters.
  int NumParameters() const { return static_cast<int>(parameters().size()); }
};

/// Checks a problem's description (not its evaluations): n >= 1, m >= 1, finite initial
/// values and scales > 0, lower <= upper, no bound that excludes every finite value.
/// Returns false and a message "parameter 'a': expected ..., got ..." on the first defect.
/// Exceptions thrown by parameters() or NumResiduals() are caught and reported the same way.
bool ValidateProblem(const LeastSquaresProblem& problem, std::string* error);

/// The initial values of a problem, clamped into their bounds (n entries, user units).
Eigen::VectorXd InitialPoint(const LeastSquaresProblem& problem);

/// Residuals written once for the scalar.
///
/// Functor must provide
///   template <class T>
///   bool operator()(const Eigen::Matrix<T, -1, 1>& x, Eigen::Matrix<T, -1, 1>& r) const;
/// which fills r (m entries, passed in sized m and zeroed) and returns false when the model
/// cannot be evaluated at x. Residuals() calls it with T = double, Jacobian() with T =
/// holzer::Dual, seeding at most kMaxDerivatives parameters per call (ceil(n / 16) calls), so
/// any n works. Inside the functor: never hold dual expressions in `auto`, initialise scalars
/// (`T s{0}`), call math unqualified (`exp(x)`, found by ADL). A residual that does not depend
/// on x may carry an empty derivative vector: it is read as zero.
template <class Functor>
class ScalarResidualProblem : public LeastSquaresProblem {
 public:
  /// parameters: the n unknowns; num_residuals: m; functor: the residual model.
  ScalarResidualProblem(std::vector<Parameter> parameters, int num_residuals,
                        Functor functor = Functor())
      : parameters_(std::move(parameters)),
        num_residuals_(num_residuals),
        functor_(std::move(functor)) {}

  const std::vector<Parameter>& parameters() const override { return parameters_; }
  int NumResiduals() const override { return num_residuals_; }

  /// The residual model.
  const Functor& functor() const { return functor_; }

  bool Residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r, std::string* error) const override {
    if (!SizeMatches(x, error)) return false;
    r.setZero(num_residuals_);
    if (!functor_(x, r)) return Fail(error, "residual functor returned false");
    if (r.size() != num_residuals_) return WrongSize(error, r.size());
    return true;
  }

  bool Jacobian(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd& J,
                std::string* error) const override {
    using DualVectorX = Eigen::Matrix<Dual, Eigen::Dynamic, 1>;
    const int n = static_cast<int>(x.size());
    const int m = num_residuals_;
    if (!SizeMatches(x, error)) return false;
    J.setZero(m, n);
    if (n == 0) return Residuals(x, r, error);
    DualVectorX x_dual(n);
    DualVectorX r_dual(m);
    // Chunk k seeds parameters [start, start + width): one forward sweep per chunk.
    for (int start = 0; start < n; start += kMaxDerivatives) {
      const int width = std::min(kMaxDerivatives, n - start);
      for (int j = 0; j < n; ++j) {
        const int k = j - start;
        x_dual(j) =
            (k >= 0 && k < width) ? MakeVariable(x(j), width, k) : MakeConstant(x(j), width);
      }
      r_dual.resize(m);
      for (int i = 0; i < m; ++i) r_dual(i) = MakeConstant(0.0, width);
      const DualVectorX& x_in = x_dual;
      if (!functor_(x_in, r_dual)) {
        return Fail(error, "residual functor returned false (dual evaluation)");
      }
      if (r_dual.size() != m) return WrongSize(error, r_dual.size());
      if (start == 0) {
        r.resize(m);
        for (int i = 0; i < m; ++i) r(i) = r_dual(i).value();
      }
      for (int i = 0; i < m; ++i) {
        const DualVector& d = r_dual(i).derivatives();
        if (d.size() == 0) continue;  // constant residual: derivatives are zero
        if (d.size() != width) {
          return Fail(error, "residual " + std::to_string(i) + ": expected " +
                                 std::to_string(width) + " derivatives, got " +
                                 std::to_string(d.size()));
        }
        J.block(i, start, 1, width) = d.transpose();
      }
    }
    return true;
  }

 private:
  static bool Fail(std::string* error, const std::string& message) {
    if (error != nullptr) *error = message;
    return false;
  }
  bool SizeMatches(const Eigen::VectorXd& x, std::string* error) const {
    if (x.size() == static_cast<Eigen::Index>(parameters_.size())) return true;
    return Fail(error, "expected " + std::to_string(parameters_.size()) + " parameters, got " +
                           std::to_string(x.size()));
  }
  bool WrongSize(std::string* error, Eigen::Index size) const {
    return Fail(error, "residual functor: expected " + std::to_string(num_residuals_) +
                           " residuals, got " + std::to_string(size));
  }

  std::vector<Parameter> parameters_;
  int num_residuals_;
  Functor functor_;
};

}  // namespace holzer::optim
