// Natural frequencies that are never missed: Wittrick-Williams counting, isolation by
// bisection on the count, refinement to full precision (README, "Roots").
#pragma once

#include <string>
#include <vector>

#include "core/assembly.hpp"
#include "core/status.hpp"

namespace holzer {

/// What to compute: the first `count` natural frequencies, or all below `max_omega` (rad/s).
/// Exactly one of the two must be set (count > 0 or max_omega > 0).
struct FrequencyRequest {
  int count = 0;
  double max_omega = 0.0;
  /// With max_omega: only the roots above min_omega (a window [min_omega, max_omega]).
  double min_omega = 0.0;
  /// Roots closer than this relative distance are reported as one repeated root.
  double cluster_tolerance = 1e-11;
};

/// Relative precision every simple root is verified to (status kNumericalIssue beyond).
inline constexpr double kRootTolerance = 1e-10;

/// Natural frequencies in rad/s, ascending, each repeated root listed once per multiplicity.
struct FrequencyResult {
  ComputationStatus status = ComputationStatus::kSuccess;
  std::string message;
  std::vector<double> omega;
  std::vector<int> multiplicity;  ///< multiplicity of the root each entry belongs to
  /// Verified relative precision of each root: det K changes sign across omega (1 -+ p).
  /// At most kRootTolerance unless the status says otherwise (rigid modes: 0).
  std::vector<double> relative_precision;
  int rigid_body_modes = 0;  ///< zero frequencies (an under-constrained model)
  int evaluations = 0;       ///< factorisations of K(omega)
};

/// Wittrick-Williams count: the number of natural frequencies strictly below omega.
int CountBelow(DynamicStiffnessOperator& op, double omega);

/// Natural frequencies of the model (see FrequencyRequest). Throws std::invalid_argument on a
/// bad request; numerical trouble is reported in the result's status.
FrequencyResult NaturalFrequencies(DynamicStiffnessOperator& op, const FrequencyRequest& request);
FrequencyResult NaturalFrequencies(const Model<double>& model, const FrequencyRequest& request);

/// Number of rigid-body modes: the dimension of the rigid motions w = a + b x (per connected
/// part of the model) that the supports leave free (none in a part resting on a foundation).
/// Counted from geometry, because at omega -> 0 their eigenvalues -omega^2 m of K sink below the
/// rounding of the stiffness.
int RigidBodyModeCount(const Model<double>& model);

/// A frequency scale of the model: the smallest sqrt(EI / (m L^4)) of its members (rad/s).
double CharacteristicFrequency(const Model<double>& model);

}  // namespace holzer
