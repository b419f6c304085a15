// Natural frequencies that are never missed: Wittrick-Williams counting, isolation by
// bisection on the count, refinement to full precision (README, "Roots").
#pragma once

#include <string>
#include <vector>

#include "core/model.hpp"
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

/// Sign count and determinant of K(omega) from an LDL^T factorisation without pivoting
/// (Sylvester's law of inertia: the signs of D are the signs of K's eigenvalues).
struct Inertia {
  int negative_pivots = 0;  ///< s{K}: eigenvalues of K(omega) below zero
  int clamped_count = 0;    ///< sum of the members' J0(omega)
  int det_sign = 1;         ///< sign of det K(omega)
  double log_abs_det = 0;   ///< log |det K(omega)|
  bool singular = false;    ///< a pivot was exactly zero or not finite

  /// Wittrick-Williams count J(omega): natural frequencies strictly below omega.
  int Count() const { return negative_pivots + clamped_count; }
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

/// Natural frequencies of a planar model, answered by the one engine (its plane network,
/// NetworkNaturalFrequencies). Throws std::invalid_argument on a bad model or request;
/// numerical trouble is reported in the result's status.
FrequencyResult NaturalFrequencies(const Model<double>& model, const FrequencyRequest& request);

}  // namespace holzer
