// Internal helpers shared by the solver adapters (compiled into holzer_optim, not installed).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "optim/problem.hpp"
#include "optim/report.hpp"

namespace holzer::optim::detail {

/// A problem's description read once and checked (user units).
struct ProblemLayout {
  int n = 0;                ///< Number of parameters.
  int m = 0;                ///< Number of residuals.
  Eigen::VectorXd lower;    ///< Lower bounds (-inf: none).
  Eigen::VectorXd upper;    ///< Upper bounds (+inf: none).
  Eigen::VectorXd scale;    ///< Typical magnitudes: z = x / scale.
  Eigen::VectorXd initial;  ///< Start clamped into the bounds.
};

/// Reads and validates a problem; false and a message when it is invalid.
bool ReadLayout(const LeastSquaresProblem& problem, ProblemLayout* layout, std::string* error);

/// Wall-clock time since construction.
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  /// Elapsed time [s].
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

/// Calls into a problem that never throw: counts evaluations, catches every exception, checks
/// sizes and finiteness, keeps the last error message and the best point evaluated.
class GuardedEvaluator {
 public:
  GuardedEvaluator(const LeastSquaresProblem& problem, int num_parameters, int num_residuals)
      : problem_(problem), n_(num_parameters), m_(num_residuals) {}

  /// r (m) at x (n, user units); false on any failure (see last_error()).
  bool Residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r);
  /// r (m) and J (m x n) at x; false on any failure.
  bool Jacobian(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd& J);

  int residual_evaluations() const { return residual_evaluations_; }
  int jacobian_evaluations() const { return jacobian_evaluations_; }
  /// Number of failed evaluations.
  int failures() const { return failures_; }
  /// Message of the most recent failure ("" if none).
  const std::string& last_error() const { return last_error_; }

  /// True once an evaluation succeeded.
  bool has_best() const { return has_best_; }
  /// Point of lowest cost among successful evaluations (user units).
  const Eigen::VectorXd& best_x() const { return best_x_; }
  /// Its cost 0.5 |r|^2.
  double best_cost() const { return best_cost_; }

 private:
  bool Check(const char* what, int count, bool ok, const std::string& message,
             const Eigen::VectorXd& x, const Eigen::VectorXd& r, const Eigen::MatrixXd* J);
  bool Failure(std::string message);

  const LeastSquaresProblem& problem_;
  int n_;
  int m_;
  int residual_evaluations_ = 0;
  int jacobian_evaluations_ = 0;
  int failures_ = 0;
  std::string last_error_;
  bool has_best_ = false;
  Eigen::VectorXd best_x_;
  double best_cost_ = 0.0;
};

/// Cost 0.5 |r|^2.
inline double Cost(const Eigen::VectorXd& r) { return 0.5 * r.squaredNorm(); }

/// Clamps z into [lower, upper] componentwise.
inline Eigen::VectorXd Clamp(const Eigen::VectorXd& z, const Eigen::VectorXd& lower,
                             const Eigen::VectorXd& upper) {
  return z.cwiseMax(lower).cwiseMin(upper);
}

/// Infinity norm of the projected gradient z - P(z - g): zero at a bound-constrained
/// stationary point.
inline double ProjectedGradientNorm(const Eigen::VectorXd& z, const Eigen::VectorXd& g,
                                    const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  if (z.size() == 0) return 0.0;
  return (z - Clamp(z - g, lower, upper)).cwiseAbs().maxCoeff();
}

/// Within this (relative to max(1, |bound|), in scaled units) of a bound a variable is on it
/// when a solver's claim is verified (an interior-point solver stops a hair inside).
inline constexpr double kActiveBoundGap = 1e-7;

/// True when z_j is held by a bound: on it (within gap relative to max(1, |bound|) of a finite
/// bound) with the gradient g_j pointing outwards. The Levenberg-Marquardt iteration uses
/// gap 0 (it clamps exactly), the verification kActiveBoundGap.
inline bool HeldByBound(double z, double g, double lower, double upper, double gap) {
  const auto on = [gap, z](double bound) {
    return std::isfinite(bound) && std::abs(z - bound) <= gap * std::max(1.0, std::abs(bound));
  };
  return ((z <= lower || on(lower)) && g > 0.0) || ((z >= upper || on(upper)) && g < 0.0);
}

/// Length |J_F dz_F| of the Gauss-Newton step over the free variables F (those not on a bound,
/// within kActiveBoundGap, with the gradient g = jz^T r pointing outwards),
/// dz_F = argmin |J_F dz_F + r|. For
/// whitened residuals it is the distance from z to the linearised optimum in standard
/// deviations, sqrt(2 x predicted cost decrease).
double GaussNewtonStepInSigmas(const Eigen::MatrixXd& jz, const Eigen::VectorXd& r,
                               const Eigen::VectorXd& z, const Eigen::VectorXd& lower,
                               const Eigen::VectorXd& upper);

/// Verifies a solver's claim of convergence (status kConverged) at z: the Gauss-Newton step
/// from z (GaussNewtonStepInSigmas, a first-order optimality test in whitened units whose free
/// set respects the bound multipliers' signs) must be at most `tolerance` standard deviations.
/// Returns kConverged when it is, else `otherwise`; any other status is returned unchanged.
/// Appends the distance found to *message (after the solver's own words).
SolveStatus VerifyStationary(SolveStatus status, const Eigen::MatrixXd& jz,
                             const Eigen::VectorXd& r, const Eigen::VectorXd& z,
                             const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                             double tolerance, SolveStatus otherwise, std::string* message);

/// Appends note to message, separated by "; ".
void AppendMessage(std::string* message, const std::string& note);

/// Sets estimate->covariance, standard_deviation and covariance_status from the Jacobian J at
/// estimate->x (NaN and kNotComputed when J is null); notes a defect in the report message.
void AttachCovariance(const Eigen::MatrixXd* J, double cost, const CovarianceOptions& options,
                      Estimate* estimate);

/// An estimate for a solve that ended before any progress: x = start (or empty), NaN
/// covariance, the given status and message.
Estimate EarlyExit(std::string solver, SolveStatus status, std::string message,
                   const Eigen::VectorXd& x, double seconds);

/// Names the solver in *estimate and evaluates the start: sets report.initial_cost and returns
/// true, or turns *estimate into an early exit (numerical failure "at the initial point: ...")
/// and returns false when the model cannot be evaluated there.
bool StartEstimate(const std::string& solver, const ProblemLayout& layout,
                   GuardedEvaluator& evaluator, const Stopwatch& clock, Estimate* estimate);

/// Fills the end of a solve's report (status, message, iterations, evaluation counts, time)
/// and attaches the covariance from the Jacobian at the solution (none: J null).
void FinishEstimate(SolveStatus status, const std::string& message, int iterations,
                    const GuardedEvaluator& evaluator, const Eigen::MatrixXd* J,
                    const CovarianceOptions& covariance, const Stopwatch& clock,
                    Estimate* estimate);

}  // namespace holzer::optim::detail
