// Bound-constrained minimisation of a smooth scalar objective with an exact gradient (design
// problems), through Ipopt and NLopt; the least-squares adapters (ipopt_solver.hpp,
// nlopt_solver.hpp) are the estimation counterpart. Ipopt and NLopt headers stay in the .cpp.
//
// Notation: x parameters in user units (ordered as parameters()), f(x) the objective, g its
// gradient df/dx, z = x / scale what the solvers iterate on, and the solvers minimise
// f / ObjectiveScale(), so that tolerances act on an objective of order one.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "optim/nlopt_solver.hpp"
#include "optim/problem.hpp"
#include "optim/report.hpp"

namespace holzer::optim {

/// A smooth objective f(x) subject to lower <= x <= upper (the parameters' bounds).
///
/// Evaluations return false (and, if error is not null, a message) when the model cannot be
/// evaluated at x; they may also throw. The solvers catch everything at their boundary and turn
/// it into a SolveStatus.
class ObjectiveProblem {
 public:
  virtual ~ObjectiveProblem() = default;

  /// The unknowns, their starts, bounds and scales (n entries).
  virtual const std::vector<Parameter>& parameters() const = 0;

  /// Typical magnitude of f (> 0, finite): the solvers minimise f / ObjectiveScale().
  virtual double ObjectiveScale() const { return 1.0; }

  /// f at x (n entries).
  virtual bool Value(const Eigen::VectorXd& x, double* f, std::string* error) const = 0;

  /// f and its gradient g = df/dx (resized to n) at x.
  virtual bool Gradient(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* g,
                        std::string* error) const = 0;

  /// Number n of parameters.
  int NumParameters() const { return static_cast<int>(parameters().size()); }
};

/// Checks a problem's description (not its evaluations) as ValidateProblem does for least
/// squares (n >= 1, finite starts, scales > 0, lower <= upper) and ObjectiveScale() finite > 0.
/// Returns false and a message on the first defect; exceptions are caught and reported.
bool ValidateObjectiveProblem(const ObjectiveProblem& problem, std::string* error);

/// Settings of MinimizeIpopt and MinimizeNlopt.
struct MinimizeOptions {
  /// Ipopt: max_iter (>= 0). NLopt: at most 20 x max_iterations objective evaluations.
  int max_iterations = 500;
  /// Ipopt: tol on the scaled problem (> 0). NLopt: xtol_rel on z and the convergence test
  /// below.
  double tolerance = 1e-10;
  double max_seconds = 600.0;  ///< Wall-time budget [s] (> 0).
  /// NLopt gradient algorithm: kSlsqp (default), kMma or kLbfgs (derivative-free ones are
  /// rejected: this interface is for exact gradients).
  NloptAlgorithm nlopt_algorithm = NloptAlgorithm::kSlsqp;
  /// A solve counts as converged when the projected gradient of f / ObjectiveScale() on z,
  /// |z - P(z - grad_z)|_inf, is at most this at the final point (both solvers).
  double projected_gradient_tolerance = 1e-6;
  /// Ipopt: end the solve at the first iterate whose gradient passes the projected-gradient
  /// test above (for objectives whose rounding defeats Ipopt's line search near the optimum,
  /// where it would otherwise spend its iterations backtracking). NLopt: unused.
  bool ipopt_stop_when_stationary = false;
  int print_level = 0;  ///< Ipopt print_level 0 (silent) .. 12.
};

/// The result of a minimisation.
struct Minimum {
  Eigen::VectorXd x;  ///< Best point (n, user units, inside the bounds); empty if invalid.
  double f = std::numeric_limits<double>::quiet_NaN();  ///< f(x).
  Eigen::VectorXd gradient;                             ///< df/dx at x (n).
  /// |z - P(z - grad_z)|_inf of f / ObjectiveScale() on z = x / scale at x (0 at a KKT point).
  double projected_gradient = std::numeric_limits<double>::quiet_NaN();
  /// report.initial_cost / final_cost hold f at the start and at x; residual_evaluations
  /// counts Value() calls, jacobian_evaluations Gradient() calls.
  SolveReport report;
};

/// Minimises f subject to the bounds with Ipopt (L-BFGS Hessian approximation, exact gradient,
/// bound_relax_factor 0). Never throws for problem failures (they become a status); throws
/// std::invalid_argument for invalid options.
Minimum MinimizeIpopt(const ObjectiveProblem& problem, const MinimizeOptions& options = {});

/// Minimises f subject to the bounds with NLopt's gradient algorithm options.nlopt_algorithm.
/// Returns the best point evaluated; NLopt's success codes and ROUNDOFF_LIMITED count as
/// converged only if the projected-gradient test holds there. report.iterations is the number
/// of objective calls. Never throws for problem failures; throws std::invalid_argument for
/// invalid options.
Minimum MinimizeNlopt(const ObjectiveProblem& problem, const MinimizeOptions& options = {});

}  // namespace holzer::optim
