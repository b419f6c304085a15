// Gauss-Newton / Levenberg-Marquardt maximum likelihood for a LeastSquaresProblem.
#pragma once

#include "optim/problem.hpp"
#include "optim/report.hpp"

namespace holzer::optim {

/// Settings of SolveLevenbergMarquardt. Tolerances act on the scaled variables z = x / scale.
struct LevenbergMarquardtOptions {
  int max_iterations = 200;            ///< Trial steps (accepted or rejected), >= 1.
  double function_tolerance = 1e-14;   ///< Stop when cost decrease <= tol * cost.
  double gradient_tolerance = 1e-10;   ///< Stop when |z - P(z - g)|_inf <= tol, g = dcost/dz.
  double parameter_tolerance = 1e-10;  ///< Stop when |dz| <= tol (|z| + tol).
  /// Pure Gauss-Newton: lambda = 0 fixed; a step that does not decrease the cost is halved.
  bool gauss_newton = false;
  double initial_lambda = 1e-3;  ///< Damping relative to diag(J^T J) (dimensionless).
  double max_lambda = 1e32;      ///< Give up (numerical failure) beyond this damping.
  /// Accept a step when actual / predicted cost decrease exceeds this (0 <= . < 1).
  double min_relative_decrease = 1e-4;
  /// Give up after this many consecutive trial points that fail to evaluate.
  int max_consecutive_failures = 5;
  /// Whichever test stopped the iteration, the point counts as converged only if the
  /// Gauss-Newton step from it is at most this long in standard deviations
  /// (detail::VerifyStationary); otherwise the status is kSolverFailure (best point kept).
  double stationarity_tolerance = 1e-4;
  CovarianceOptions covariance;  ///< How the covariance at the solution is computed.
};

/// Minimises 0.5 |r(x)|^2 subject to the parameter bounds by Levenberg-Marquardt (or pure
/// Gauss-Newton), on the scaled variables z = x / scale. Each iteration solves
///   (J_F^T J_F + lambda D_F) dz_F = -J_F^T r,   D = diag(J^T J),
/// over the free variables F (variables on a bound whose gradient points outwards are held),
/// by QR of the stacked system [J_F; sqrt(lambda D_F)] dz_F = [-r; 0], projects the step onto
/// the bounds, and accepts it when the cost decreases by at least min_relative_decrease of the
/// decrease the linear model predicts (Nielsen's update of lambda). With lambda = 0 this is the
/// Gauss-Newton iteration theta = theta0 + (J^T J)^-1 J^T (y - y0) of whitened residuals.
/// report.iterations counts trial steps (accepted or rejected). Returns the estimate with
/// covariance (J^T J)^-1 at the solution (the last accepted point). Never throws for problem
/// failures (they become a status); throws std::invalid_argument for invalid options.
Estimate SolveLevenbergMarquardt(const LeastSquaresProblem& problem,
                                 const LevenbergMarquardtOptions& options = {});

}  // namespace holzer::optim
