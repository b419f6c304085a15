// The least-squares problem through Ipopt (interior point); Ipopt headers stay in the .cpp.
#pragma once

#include <map>
#include <string>

#include "optim/problem.hpp"
#include "optim/report.hpp"

namespace holzer::optim {

/// Settings of SolveIpopt.
struct IpoptOptions {
  int max_iterations = 500;   ///< Ipopt max_iter, >= 0.
  double tolerance = 1e-10;   ///< Ipopt tol: relative optimality error of the scaled NLP, > 0.
  double max_seconds = 60.0;  ///< Ipopt max_cpu_time [s], > 0.
  /// Hessian: false gives the Gauss-Newton J^T J in eval_h; true lets Ipopt use L-BFGS.
  bool limited_memory = false;
  int print_level = 0;  ///< Ipopt print_level 0 (silent) .. 12; the banner shows if > 0.
  std::map<std::string, std::string> string_options;  ///< Further Ipopt options by name.
  std::map<std::string, double> numeric_options;      ///< e.g. {"bound_push", 1e-6}.
  std::map<std::string, int> integer_options;         ///< e.g. {"max_soc", 2}.
  /// Ipopt's success (or acceptable level) counts as converged only if the Gauss-Newton step
  /// from its point is at most this long in standard deviations (detail::VerifyStationary);
  /// otherwise kSolverFailure, Ipopt's own message kept.
  double stationarity_tolerance = 1e-4;
  CovarianceOptions covariance;  ///< How the covariance at the solution is computed.
};

/// Minimises 0.5 |r(x)|^2 subject to the parameter bounds with Ipopt, on the scaled variables
/// z = x / scale: gradient J^T r exact, Hessian the Gauss-Newton J^T J (or limited memory).
/// Options are applied before app->Initialize("") (no ipopt.opt is read). The final point is
/// clamped onto the original bounds (Ipopt relaxes them by ~1e-8). report.iterations is
/// Ipopt's iteration count. Returns the estimate with covariance (J^T J)^-1 at the solution.
/// Never throws for problem failures (they become a status); throws std::invalid_argument for
/// invalid options, including option names or values Ipopt rejects.
Estimate SolveIpopt(const LeastSquaresProblem& problem, const IpoptOptions& options = {});

}  // namespace holzer::optim
