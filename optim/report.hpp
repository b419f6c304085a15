// What every solve returns: a status, a one-line report and the estimate with its covariance.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>

namespace holzer::optim {

/// How a solve ended.
enum class SolveStatus {
  kConverged,         ///< A stopping tolerance was met.
  kMaxIterations,     ///< Iteration, evaluation or time budget exhausted.
  kNumericalFailure,  ///< The problem failed to evaluate, or no progress was possible.
  kInvalidProblem,    ///< The problem description is inconsistent (see ValidateProblem).
  kSolverFailure,     ///< The underlying solver failed for its own reasons.
};

/// "converged", "max iterations", "numerical failure", "invalid problem", "solver failure".
const char* ToString(SolveStatus status);

/// Brief account of one solve.
struct SolveReport {
  std::string solver;  ///< e.g. "levenberg_marquardt", "ipopt".
  SolveStatus status = SolveStatus::kSolverFailure;
  std::string message;           ///< Why it stopped, errors, notes.
  int iterations = 0;            ///< Solver iterations (see each solver).
  int residual_evaluations = 0;  ///< Calls of Residuals().
  int jacobian_evaluations = 0;  ///< Calls of Jacobian().
  double initial_cost = std::numeric_limits<double>::quiet_NaN();  ///< 0.5 |r|^2 at start.
  double final_cost = std::numeric_limits<double>::quiet_NaN();    ///< 0.5 |r|^2 at x.
  double seconds = 0.0;                                            ///< Wall time of the solve [s].

  /// True when status is kConverged.
  bool Converged() const { return status == SolveStatus::kConverged; }

  /// "solver: status, N iterations, M evaluations, cost a -> b, t s" (M = residual +
  /// Jacobian evaluations).
  std::string Summary() const;
};

/// Outcome of a covariance computation.
enum class CovarianceStatus {
  kOk,                  ///< J has full column rank.
  kRankDeficient,       ///< Pseudo-inverse; unidentifiable parameters have infinite std.
  kNoDegreesOfFreedom,  ///< Scaling by s^2 asked for with m <= n: covariance is NaN.
  kNonFinite,           ///< J (or the cost) is not finite: covariance is NaN.
  kNotComputed,         ///< No Jacobian at the solution (failed solve): covariance is NaN.
};

/// "ok", "rank deficient", "no degrees of freedom", "non-finite", "not computed".
const char* ToString(CovarianceStatus status);

/// Settings of CovarianceFromJacobian.
struct CovarianceOptions {
  /// Multiply by the residual variance estimate s^2 = 2 cost / (m - n): use when the
  /// residuals are not whitened by the true noise level.
  bool scale_by_residual_variance = false;
  /// Singular values of the column-equilibrated J below rank_tolerance * (largest) count as
  /// zero (dimensionless).
  double rank_tolerance = 1e-10;
};

/// Covariance of an estimate and how it was obtained.
struct CovarianceResult {
  Eigen::MatrixXd covariance;          ///< n x n, units x_i x_j.
  Eigen::VectorXd standard_deviation;  ///< sqrt(diag), +inf for unidentifiable parameters.
  CovarianceStatus status = CovarianceStatus::kNotComputed;
  std::string message;  ///< Empty when status is kOk.
  int rank = 0;         ///< Numerical rank of J.
  double condition_number = std::numeric_limits<double>::quiet_NaN();  ///< Of equilibrated J.
  double residual_variance = 1.0;  ///< The factor s^2 applied (1 when not scaling).
};

/// Inverse Fisher information (J^T J)^-1 for whitened residuals, from the m x n Jacobian J at
/// the estimate. Computed from the SVD of J D (D equilibrates the columns), never by forming
/// J^T J. Rank deficiency is reported, not hidden: the pseudo-inverse is returned and every
/// parameter with a component in the null space gets standard_deviation = +inf. cost (0.5
/// |r|^2) is needed only when options.scale_by_residual_variance.
CovarianceResult CovarianceFromJacobian(const Eigen::MatrixXd& J,
                                        const CovarianceOptions& options = {},
                                        double cost = std::numeric_limits<double>::quiet_NaN());

/// Result of a solve: the estimate in user units with its covariance at the solution.
struct Estimate {
  Eigen::VectorXd x;  ///< Best point found (n), inside the bounds; empty
                      ///< when the status is kInvalidProblem.
  /// (J^T J)^-1 at x (n x n), bounds ignored; NaN if not computed.
  Eigen::MatrixXd covariance;
  Eigen::VectorXd standard_deviation;  ///< sqrt(diag(covariance)).
  CovarianceStatus covariance_status = CovarianceStatus::kNotComputed;
  SolveReport report;
};

}  // namespace holzer::optim
