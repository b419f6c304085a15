// Static (omega = 0) and steady harmonic response of a model to concentrated loads anywhere
// along its members: deflection, slope, bending moment, shear and foundation pressure.
#pragma once

#include <string>
#include <vector>

#include "core/modes.hpp"
#include "core/status.hpp"

namespace holzer {

/// A concentrated force (in the +w direction) and moment (in the +theta direction) acting at
/// distance x (0 <= x <= L) from the first end of member `member`: amplitudes of a load
/// varying as cos(omega t), or static at omega = 0.
struct PointLoad {
  int member = 0;
  double x = 0.0;
  double force = 0.0;
  double moment = 0.0;
};

/// The response field: the model with its members cut at the load points, and the DOF
/// vector on the solver's user-facing structure.
struct Response {
  ComputationStatus status = ComputationStatus::kSuccess;
  std::string message;
  Model<double> loaded_model;  ///< members cut at the load points; nodes "member@k" added
  Mode field;                  ///< omega, structure and u of the response (not normalised)
  /// Per member of the original model: the loaded-model members it was cut into, with the
  /// distance of each one's start from the original member's start.
  std::vector<std::vector<std::pair<double, int>>> parts;

  /// (w, theta, M, V) at x along member `member` of the original model.
  Vector4<double> StateAt(int member, double x) const;
  /// Foundation pressure k w at x (force per length, in the -w direction on the beam).
  double FoundationPressure(int member, double x) const;
};

/// Solves K(omega) u = f for the loads; throws std::invalid_argument for a load off its member
/// or on an unknown member, and reports a singular K (omega at a natural frequency) as status
/// kNumericalIssue. Loads at a member end act at that end (an offset body feels the moment).
Response SolveResponse(const Model<double>& model, const std::vector<PointLoad>& loads,
                       double omega = 0.0);

}  // namespace holzer
