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
  /// The relative precision every root must reach (kMinRootTolerance .. kMaxRootTolerance).
  /// Roots that miss it are still returned, each with the precision it reached, and the
  /// status says kNumericalIssue. Repeated roots are not a fixed distance apart: two roots
  /// closer than their combined precision are one cluster (FrequencyResult::multiplicity).
  double tolerance = 1e-10;
};

/// The range of FrequencyRequest::tolerance: a root is never located closer than a few
/// units of roundoff, and beyond 1e-3 a root is no longer a number an engineer can use.
inline constexpr double kMinRootTolerance = 1e-14;
inline constexpr double kMaxRootTolerance = 1e-3;

/// Throws std::invalid_argument, prefixed by `where` (an option or a field), unless
/// kMinRootTolerance <= tolerance <= kMaxRootTolerance.
void CheckRootTolerance(double tolerance, const std::string& where);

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

/// Why a root missed its tolerance (FrequencyResult::issue), for programs that read it.
enum class PrecisionIssue {
  kNone,
  kShortMembers,    ///< bending stiffness of members short against the wavelength rounds K
  kStiffAxial,      ///< axial or torsional stiffness far above the bending the mode uses
  kNearRepeated,    ///< another root lies within the rounding of this one
  kIllConditioned,  ///< K(omega) cancels at the root for another reason (e.g. near buckling)
  kCountMismatch,   ///< fewer roots were located than the count says exist
  kNoUpperBound,    ///< the count never reached the number of roots requested
};
/// "none", "short-members", "stiff-axial", "near-repeated", "ill-conditioned",
/// "count-mismatch", "no-upper-bound": stable codes (JSON "code").
const char* ToCode(PrecisionIssue issue);

/// The rounding of a root omega of K and the step that removes most of it, from the null
/// vector u of K(omega) and the slope u^T K'(omega) u (the root finder's operator provides it:
/// NetworkOperator::RootConditioning):
/// - bound: 4 eps |u|^T |K| |u| / |omega u^T K' u|, the relative rounding of the assembled K
///   (inside omega (1 -+ bound) the sign of det K is noise); stiff rods (EA >> EI / L^2) and
///   short pieces make it large, whatever the members' accuracy;
/// - step: the Newton step q / (omega u^T K' u) on the Rayleigh quotient q = u^T K(omega) u,
///   summed piece by piece in extended precision with the rods in strain form
///   (NetworkOperator::StrainFormQuotient), whose rounding is that of the energies the mode
///   has: the root is omega (1 - step);
/// - step_precision: of omega (1 - step) as far as the quotient goes: its rounding and the
///   model's own in double (the pieces' lengths from their ends' coordinates, eps times the
///   sum of max(1, |ends| / L) |L dq/dL|) over the
///   slope, and 3 eps (the pieces' frames and the final rounding). The root
///   finder, which knows the count's bracket, adds what depends on the distance s (relative)
///   to the nearest other root or member pole: the bias of q by the error of u (rounding mixes
///   in the eigenvectors of other eigenvalues), at most bound^2 / s, and the step's
///   linearisation error, at most step^2 / s.
struct RootRounding {
  double bound = 1.0;
  double step = 0.0;
  double step_precision = 1.0;
};

/// Natural frequencies in rad/s, ascending, each repeated root listed once per multiplicity.
struct FrequencyResult {
  ComputationStatus status = ComputationStatus::kSuccess;
  std::string message;
  PrecisionIssue issue = PrecisionIssue::kNone;
  double tolerance = 1e-10;  ///< the request's
  std::vector<double> omega;
  std::vector<int> multiplicity;  ///< multiplicity of the root each entry belongs to
  /// The relative precision each root reached, a bound on its error: for a simple root
  /// polished by the Rayleigh step, that step's precision (RootRounding::step_precision plus
  /// the null vector's bias); otherwise det K changes sign across omega (1 -+ p), with p at
  /// least the rounding of the assembled K at the root (RootRounding::bound). For a cluster it
  /// also covers the spread of its members (rigid modes: 0). Every entry is returned; those
  /// above `tolerance` are what the status reports.
  std::vector<double> relative_precision;
  int rigid_body_modes = 0;  ///< zero frequencies (an under-constrained model)
  int evaluations = 0;       ///< factorisations of K(omega)
};

/// Natural frequencies of a planar model, answered by the one engine (its plane network,
/// NetworkNaturalFrequencies). Throws std::invalid_argument on a bad model or request;
/// numerical trouble is reported in the result's status.
FrequencyResult NaturalFrequencies(const Model<double>& model, const FrequencyRequest& request);

}  // namespace holzer
