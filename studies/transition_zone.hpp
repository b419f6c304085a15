// Transition-zone design (seed 002, issue 5): a rail (EI) on a soft foundation k_soft (e.g. an
// embankment) meets a stiff one k_stiff (a bridge or slab track) through a transition of
// length Lt cut into n equal segments of moduli k_1..k_n (and rail EI_t). Choose k_i (and
// optionally EI_t and Lt) within bounds so that the largest rail slope under a passing wheel
// is smallest.
//
// Why the slope under the wheel (derivation): statically, the deflection at x of a unit load
// at s is a symmetric Green's function G(x, s) = G(s, x) (Maxwell). The wheel rides the path
// w_P(s) = G(s, s), so w_P'(s) = G_x(s, s) + G_s(s, s) = 2 theta(s; s): the slope of the wheel's
// vertical path (its vertical velocity / speed) is twice the rail slope under the wheel, and on
// uniform track both vanish (symmetry). The path curvature w_P'' = 2 d theta(s; s) / ds (its
// vertical acceleration / speed^2) is reported beside.
//
// Objective (smooth for gradient solvers): the p-mean of theta over a dense set of load
// positions s_j,
//   f = ( (1/N) sum_j theta_j^(2p) )^(1/(2p)),     max_j |theta_j| / N^(1/(2p)) <= f <= max_j
//   |theta_j|,
// differentiated exactly: d theta_j / d v from NetworkPointResponseDerivatives on the model's
// plane network (implicit differentiation of K u = f, the load moving with a segment when Lt
// changes), then one Dual evaluation of f. The
// exact maximum over the positions is reported beside f. Positions: N_soft equally spaced over
// approach / beta_soft before the transition, a fixed number per segment (fractions of the
// segment, so f is smooth in Lt), N_stiff over approach / beta_stiff after it, none at a node.
// Sign convention: w positive downwards (the load direction), theta = dw/dx, SI units.
#pragma once

#include <Eigen/Core>
#include <ostream>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "core/status.hpp"
#include "optim/minimize.hpp"

namespace holzer::studies {

/// The track around the transition and the load-position grid.
struct TransitionTrack {
  double EI = 6.4e6;      ///< rail bending stiffness outside the transition [N m^2]
  double m = 60.0;        ///< rail mass per length [kg/m] (required by the model; static)
  double k_soft = 2e7;    ///< foundation modulus before the transition [N/m^2]
  double k_stiff = 2e8;   ///< foundation modulus after it [N/m^2]
  double load = 1e5;      ///< wheel load [N], downwards
  double approach = 6.0;  ///< loads from approach / beta_soft before to approach / beta_stiff after
  double reach = 20.0;    ///< free ends reach / beta beyond the outermost load position
  double spacing = 0.2;   ///< largest spacing of the load positions [m]
  int exponent = 16;      ///< p of the p-mean (of theta^2p)
};

/// A transition: length and the n segments' moduli (k.size() = n >= 1), rail EI_t.
struct TransitionDesign {
  double length = 10.0;
  std::vector<double> k;
  double EI = 6.4e6;
};

/// The design variables, in this order: k_1..k_n (if k), EI_t (if EI), Lt (if length).
struct TransitionVariables {
  bool k = true;
  bool EI = false;
  bool length = false;
  double k_lower = 2e7, k_upper = 2e8;
  double EI_lower = 3e6, EI_upper = 2e7;
  double length_lower = 2.0, length_upper = 30.0;
};

/// Objective, its gradient and the curves along the load positions.
struct TransitionEvaluation {
  ComputationStatus status = ComputationStatus::kSuccess;
  std::string message;
  double objective = 0.0;      ///< the p-mean f [rad]
  double max_slope = 0.0;      ///< max_j |theta_j| [rad]
  double max_position = 0.0;   ///< s_j of that maximum [m]
  double max_curvature = 0.0;  ///< max_j |w_P''(s_j)| [1/m] (with gradient only)
  Eigen::VectorXd gradient;    ///< d f / d variables (with gradient only)
  /// Along the positions s (m, 0 = start of the transition): deflection under the load w_P,
  /// rail slope under the load theta, path curvature w_P'' (with gradient only).
  std::vector<double> s, w, theta, curvature;
};

/// beta = (k / (4 EI))^(1/4) (Hetenyi).
double TrackBeta(double k, double EI);

/// The network model: free-free members "soft" | "t1".."tn" | "stiff" (nodes soft_end, t0..tn,
/// stiff_end), lengths approach/beta + reach/beta outside. Throws std::invalid_argument for
/// an invalid track or design.
Model<double> TransitionModel(const TransitionTrack& track, const TransitionDesign& design);

/// Number of load positions on each transition segment for a reference transition length.
int PositionsPerSegment(const TransitionTrack& track, int segments, double reference_length);

/// Evaluates the design (positions_per_segment from PositionsPerSegment; keep it fixed while
/// Lt varies). With gradient, also d f / d variables and the curvature. Throws
/// std::invalid_argument for invalid input; a failed solve is a status.
TransitionEvaluation EvaluateTransition(const TransitionTrack& track,
                                        const TransitionDesign& design,
                                        const TransitionVariables& variables,
                                        int positions_per_segment, bool gradient);

/// The design problem for optim's minimisers: x = the variables of `variables` (scales k_stiff,
/// EI, Lt upper bound), the rest of the design as in `start`, objective scale = f at the start
/// (or `objective_scale` when > 0, e.g. f of a reference design when starting elsewhere, so
/// that the solvers' tolerances mean the same from any start). Value and Gradient remember
/// their last point: a repeated x (Ipopt's f after the gradient at the same point, the start
/// evaluated by the constructor, the minimisers' final check) costs nothing.
class TransitionZoneProblem : public optim::ObjectiveProblem {
 public:
  TransitionZoneProblem(TransitionTrack track, TransitionDesign start,
                        TransitionVariables variables, double objective_scale = 0.0);
  const std::vector<optim::Parameter>& parameters() const override { return parameters_; }
  double ObjectiveScale() const override { return objective_scale_; }
  bool Value(const Eigen::VectorXd& x, double* f, std::string* error) const override;
  bool Gradient(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* g,
                std::string* error) const override;

  /// The design at x.
  TransitionDesign Design(const Eigen::VectorXd& x) const;
  /// The full evaluation at x (curves, exact maximum).
  TransitionEvaluation Evaluate(const Eigen::VectorXd& x, bool gradient) const;
  int positions_per_segment() const { return positions_per_segment_; }

 private:
  TransitionTrack track_;
  TransitionDesign start_;
  TransitionVariables variables_;
  std::vector<optim::Parameter> parameters_;
  int positions_per_segment_ = 1;
  double objective_scale_ = 1.0;
  // The last evaluations (x, f) and (x, f, g); not thread-safe, like the minimisers' calls.
  mutable Eigen::VectorXd value_x_, gradient_x_, gradient_g_;
  mutable double value_f_ = 0.0, gradient_f_ = 0.0;
};

/// Runs the study; argv as for main. Returns the exit code (0 ok, 1 a computation failed,
/// 2 bad input).
int RunTransitionZone(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace holzer::studies
