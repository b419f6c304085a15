// The least-squares problem through NLopt; NLopt headers stay in the .cpp.
#pragma once

#include "optim/problem.hpp"
#include "optim/report.hpp"

namespace holzer::optim {

/// NLopt algorithms offered for bound-constrained least squares.
enum class NloptAlgorithm {
  kLbfgs,       ///< LD_LBFGS: limited-memory BFGS, exact gradient (default).
  kSlsqp,       ///< LD_SLSQP: sequential quadratic programming, exact gradient.
  kMma,         ///< LD_MMA: method of moving asymptotes, exact gradient.
  kBobyqa,      ///< LN_BOBYQA: quadratic models, derivative-free (default derivative-free).
  kNelderMead,  ///< LN_NELDERMEAD: simplex, derivative-free.
  kCobyla,      ///< LN_COBYLA: linear models, derivative-free.
};

/// NLopt's name, e.g. "LD_LBFGS".
const char* ToString(NloptAlgorithm algorithm);

/// True for the LD_ algorithms (they call Jacobian() for the gradient J^T r).
bool UsesGradient(NloptAlgorithm algorithm);

/// Settings of SolveNlopt. Tolerances act on the scaled variables z = x / scale.
struct NloptOptions {
  NloptAlgorithm algorithm = NloptAlgorithm::kLbfgs;
  int max_evaluations = 20000;          ///< Always set, so nothing hangs (> 0).
  double max_seconds = 30.0;            ///< Always set [s] (> 0).
  double relative_x_tolerance = 1e-12;  ///< NLopt xtol_rel (>= 0).
  double relative_f_tolerance = 1e-15;  ///< NLopt ftol_rel (>= 0).
  double absolute_f_tolerance = 0.0;    ///< NLopt ftol_abs (>= 0; 0: off).
  /// Initial step of derivative-free algorithms in scaled units (0: NLopt's default).
  double initial_step = 0.0;
  /// When NLopt stops with roundoff_limited or one of its success codes (xtol, ftol, ...), the
  /// best point counts as converged only if the
  /// Gauss-Newton step from it (over the variables not held by a bound) is at most this long
  /// in standard deviations, |J dx| = sqrt(2 x predicted decrease); otherwise it is a
  /// numerical failure (after roundoff) or a solver failure (a success code short of the
  /// optimum). Either way the best point is returned.
  double roundoff_tolerance = 1e-4;
  CovarianceOptions covariance;  ///< How the covariance at the solution is computed.

  /// Options for a derivative-free solve with the given algorithm.
  static NloptOptions DerivativeFree(NloptAlgorithm algorithm = NloptAlgorithm::kBobyqa) {
    NloptOptions options;
    options.algorithm = algorithm;
    return options;
  }
};

/// Minimises 0.5 |r(x)|^2 subject to the parameter bounds with NLopt on the scaled variables
/// z = x / scale (gradient S J^T r for the LD_ algorithms). Returns the best point evaluated
/// (also after roundoff_limited or a forced stop), with covariance (J^T J)^-1 there; the
/// Jacobian is evaluated at the end for every algorithm. NLopt has no iteration count of its
/// own: report.iterations is the number of objective evaluations. Never throws for problem
/// failures (an evaluation failure stops NLopt with forced_stop and becomes a numerical
/// failure); throws std::invalid_argument for invalid options.
Estimate SolveNlopt(const LeastSquaresProblem& problem, const NloptOptions& options = {});

}  // namespace holzer::optim
