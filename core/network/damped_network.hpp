// Complex roots of a damped network (seed 001, "Equations of Motion": "for the general case
// which involves damping and/or control, the modal characteristics are given by the complex
// roots s" of |A(sigma + j omega)| = 0). D(s) is the network's dynamic stiffness at the root
// variable s (time factor e^(s t)): the members' exact stiffness with their viscous and
// Kelvin-Voigt damping (core/network/damped_member.hpp), the bodies' s^2 M, the springs'
// k + c s, the dampers' s c e e^T and the controllers' gain s^k e^(-s tau) b c^T (a loop: D is
// then not symmetric, and each root has a left null vector y beside its right one x).
//
// Every root in a rectangle of the s-plane, never one missed:
// - The region is sigma_min <= Re s <= sigma_max, |Im s| <= omega_max (the roots of a real
//   network come in conjugate pairs; those with Im s >= 0 are reported). Its members are cut
//   into pieces of wave size at most 6 on the region's boundary (where |k + lambda| and so the
//   wave size are largest; kLongPieceSize): a piece's K(s) = Q P^-1 has poles at its
//   clamped-clamped roots, the zeros of det P, each simple with a residue of rank 1, so F =
//   det D times the pieces' det P is analytic on the region and its zeros are the network's
//   roots. The argument principle counts them: the winding of F along the boundary, followed
//   by log F (a sparse LU of D) and its slope d/ds log F (by a forward difference), the step
//   halved until the slope times the step is below pi / 2 at both ends and the phase change
//   agrees with the slopes' trapezoidal rule to pi / 8 (no aliasing past a nearby zero). A zero
//   of F that is not a root of D (a piece's clamped-clamped root that is also a root of the
//   network, its mode inside the piece: an undamped rod's mode with a node at every joint of
//   its equal pieces) leaves the count open: the search is then repeated on pieces of wave size
//   at most 2 (kPoleFreePieceSize), which have no poles in the region. A member whose two ends
//   are supported has pole-free pieces from the start.
// - Roots are found from the undamped network's Wittrick-Williams roots (s = i omega),
//   continued as the damping (and the loop's gains) ramps from 0 to 1: Newton steps on the
//   Rayleigh functional, s <- s - y^T D x / y^T D' x with x <- D^-1 D' x, y <- D^-T D'^T y
//   (y = x for a symmetric D; quadratic for simple and semisimple roots), a step accepted while the
//   mode's MAC with the last stays above 0.8; a repeated undamped root from the basis the damping
//   splits (the eigenvectors of the pencil of D's change with the damping scale), one branch per
//   mode; each root polished on an operator cut for a small region around it. The real axis
//   separately, by sign changes of det D(sigma), which is real there, refined by bisection; s = 0
//   (rigid modes) by a small circle.
// - The count must close: roots found on the axis plus twice those above it (with
//   multiplicity) equal the region's winding number; if not, the axis next to each real root
//   is scanned finely, multiplicities are taken by small circles, boxes of the upper
//   half-region are bisected while their winding exceeds the roots found in them and Newton
//   starts from the boxes left. A count that still does not close is a status with a message.
//   Roots farther apart than their combined precision (with D's rounding bound) are distinct;
//   a root Newton reaches only linearly with multiplicity 2 is defective (no derivative).
// - Kelvin-Voigt damping puts an essential singularity at s = -1 / eta (EI (1 + eta s) = 0,
//   where roots accumulate): the region's left edge is kept at half that distance from it,
//   and the result says so.
// - An appendage's absorbers put a pole of the inertia at their own roots s_a = omega_a (-zeta_a
//   +- i sqrt(1 - zeta_a^2)), where the member's roots accumulate (infinitely many, ever closer
//   to s_a): a square around s_a and one around its conjugate are left out of the region
//   (DampedExclusion), the count is the region's winding less the squares', the continuation
//   starts from the undamped roots outside the squares' frequency bands, the box search cuts
//   the squares out of its boxes, and the result lists each square with the roots found next
//   to it.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <complex>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/network/damped_member.hpp"
#include "core/network/network_assembly.hpp"
#include "core/network/network_response.hpp"
#include "core/status.hpp"

namespace holzer {

/// sigma_min <= Re s <= sigma_max, |Im s| <= omega_max (rad/s), less a square of half-width
/// `exclusion` |s_a| around each absorber root s_a (DampedExclusion).
struct DampedRegion {
  double sigma_min = 0.0, sigma_max = 0.0, omega_max = 0.0;
  double exclusion = 0.01;
};

/// A square of the s-plane left out of a region, around a pole of D(s) where roots accumulate
/// (an appendage's absorbers' root, Im center > 0; its conjugate's square is left out too):
/// |Re (s - center)| <= half_width and |Im (s - center)| <= half_width.
struct DampedExclusion {
  Complex center;
  double half_width = 0.0;
  std::string what;  ///< e.g. "absorbers of member 'beam1' (omega_a = 94.25 rad/s, zeta_a = 0.02)"
  int roots_near = 0;  ///< roots found outside it within 4 half-widths of its center
};

/// The absorbers' roots of net's appendages (one square per distinct omega and zeta, naming
/// the members that carry them), half-width `relative` times |s_a| = omega.
std::vector<DampedExclusion> AbsorberExclusions(const Network<double>& net, double relative);

/// True when s lies in one of the squares or in its conjugate.
bool Excluded(const std::vector<DampedExclusion>& squares, Complex s);

/// The region's default for roots up to omega_max: sigma from -omega_max (damping ratios up to
/// 1 at |s| = omega_max, and every overdamped root above -omega_max) to +omega_max / 20 (so
/// that an unstable root would show), its left edge moved right of every Kelvin-Voigt
/// singularity (DampedNetworkRoots does this for a given region too).
DampedRegion DefaultDampedRegion(double omega_max);

/// Pieces are cut until their wave size on the region's boundary is at most this: 2 keeps every
/// piece's clamped-clamped roots out of the region (D analytic there), 6 gives fewer pieces,
/// whose poles LogDeterminant cancels with their clamped-end determinants.
inline constexpr double kPoleFreePieceSize = 2.0;
inline constexpr double kLongPieceSize = 6.0;

/// D(s) of a network on its pieces for a region (the subdivision chosen once, so that D is one
/// meromorphic function on the whole region, and det D times its pieces' clamped-end
/// determinants an analytic one).
class DampedOperator {
 public:
  /// Throws std::invalid_argument on a bad network, tails (continuous spectrum), or a region
  /// that is empty or not finite. The pieces: enough for the network and for it with its
  /// damping scaled down to 0 (ScaledDamping) on the region's boundary and the boundaries of
  /// its absorbers' squares, or `counts` when given (another operator's, so that vectors are
  /// shared). Hysteretic damping (a
  /// member's gamma > 0) is not causal: refused unless for_response (D on the imaginary axis
  /// only, DampedHarmonicResponse).
  DampedOperator(const Network<double>& net, const DampedRegion& region,
                 const std::vector<int>* counts = nullptr, bool for_response = false,
                 double piece_size = kPoleFreePieceSize);

  const Network<double>& network() const { return net_; }
  /// The pieces: member i cut into counts()[i] (SubdivideNetwork), and their DOFs.
  const Network<double>& structure() const { return structure_; }
  const NetworkDofMap& dofs() const { return dofs_; }
  const std::vector<int>& counts() const { return counts_; }
  /// True when D(s) is symmetric (no controllers: reciprocal elements only), so that its left
  /// null vectors are its right ones.
  bool symmetric() const { return net_.controllers.empty(); }

  /// D(s) on dofs(), and with d_ds given dD/ds, with log_clamped the log of the product of its
  /// pieces' clamped-end determinants (DampedLocalStiffness).
  Eigen::SparseMatrix<Complex> Assemble(Complex s, Eigen::SparseMatrix<Complex>* d_ds = nullptr,
                                        Complex* log_clamped = nullptr) const;
  /// y^T (dD/dp) x for parameter `name` (any of network().ParameterNames(): a section
  /// property, a node coordinate, a body's, spring's or damper's value) at s, from one pass
  /// over the elements that depend on it (dual numbers in the parameter, the exponential's
  /// Frechet derivative for the members).
  Complex ParameterForm(Complex s, const std::string& name, const Eigen::VectorXcd& x,
                        const Eigen::VectorXcd& y) const;

  /// log F(s) for F = det D(s) times the pieces' clamped-end determinants (analytic on the
  /// region, its zeros the network's roots), log |F| + i arg F with arg taken modulo 2 pi, and
  /// with d_log_det given its derivative d/ds log F (by a forward difference of log F at a step
  /// 1e-7 of the region's size); false when D(s) is singular to working precision (s on a
  /// root).
  bool LogDeterminant(Complex s, Complex* log_det, Complex* d_log_det = nullptr) const;
  /// The number of evaluations of LogDeterminant so far.
  int evaluations() const { return evaluations_; }

  /// D factorised (sparse LU, its ordering computed once for D's pattern); *ok false when D
  /// is singular to working precision.
  class Factorisation;
  Factorisation& Factor(const Eigen::SparseMatrix<Complex>& D, bool* ok) const;
  /// D(s) x = b and, with c and z given, D(s)^T z = c, on one factorisation; false when D is
  /// singular to working precision there or a solution is not finite.
  bool Solve(Complex s, const Eigen::VectorXcd& b, Eigen::VectorXcd* x,
             const Eigen::VectorXcd* c = nullptr, Eigen::VectorXcd* z = nullptr) const;

 private:
  Network<double> net_, structure_;
  NetworkDofMap dofs_;
  std::vector<int> counts_;
  double scale_ = 1.0;  ///< the region's size
  mutable int evaluations_ = 0;
  mutable std::shared_ptr<Factorisation> factor_;
};

/// One complex root (Im s >= 0) and its mode.
struct DampedRoot {
  Complex s;
  double hz = 0.0;    ///< Im s / 2 pi
  double zeta = 0.0;  ///< -Re s / |s| (1 for a real negative root)
  int multiplicity = 1;
  /// Two roots coalesced with one mode (a mode at its critical damping): no derivative.
  bool defective = false;
  /// |s - s_true| bound: the last Newton step and the rounding of D at the root.
  double precision = 0.0;
  /// The right null vector on the operator's dofs (D x = 0), scaled so that its largest
  /// component is 1, and the left one (y^T D = 0; x itself when D is complex symmetric, i.e.
  /// without controllers), likewise.
  Eigen::VectorXcd x, y;
  /// (ux, uy, uz, rx, ry, rz) of every node of the network (rows), complex.
  Eigen::MatrixXcd node_displacements;
  /// The undamped root it continues (index into DampedRoots::undamped_hz), or -1, and that
  /// mode's kind (core/network/network_modes.hpp: "bending-x", ..., "rigid"); "real" for a
  /// root found on the real axis alone, "" for one found by the box search.
  int undamped = -1;
  std::string kind;
  /// The MAC of this mode with that undamped mode (node translations and rotations times the
  /// network's extent; 1: the damping leaves the shape real and unchanged; for a repeated
  /// undamped root, with the span of its modes), NaN without one.
  double mac_undamped = std::numeric_limits<double>::quiet_NaN();
  /// Newton steps it took (quadratic convergence takes a few; a defective root converges
  /// only linearly and takes many).
  int iterations = 0;
};

struct DampedRoots {
  ComputationStatus status = ComputationStatus::kSuccess;
  std::string message;
  DampedRegion region;
  std::vector<std::string> notes;         ///< the region's adjustments (Kelvin-Voigt singularities)
  std::vector<DampedExclusion> excluded;  ///< the squares left out (appendages' absorbers)
  /// The argument principle's count of roots in the whole region (both half-planes), and the
  /// roots found there: on the real axis plus twice those above it, with multiplicity.
  int count = 0;
  int found = 0;
  std::vector<DampedRoot> roots;    ///< Im s >= 0, by increasing |s|
  std::vector<double> undamped_hz;  ///< the undamped network's roots used as starting points
  int evaluations = 0;              ///< determinants evaluated (contours, axis, Newton)
  std::vector<int> counts;          ///< the pieces of each member the modes x are on
  /// The roots found with Re s > 0 beyond their precision (and 1e-12 |s|), and those within
  /// it of the imaginary axis (undamped motions), both half-planes with multiplicity: the
  /// verdict of a loop's stability in the region (above omega_max it says nothing).
  int unstable = 0, marginal = 0;
};

/// The roots of net in region (DefaultDampedRegion when omega_max is given alone). Throws
/// std::invalid_argument as DampedOperator does.
DampedRoots DampedNetworkRoots(const Network<double>& net, const DampedRegion& region);

/// The damping ratio's rate d zeta for a root s moving by ds (zeta = -Re s / |s|): -(dRe |s| -
/// Re s d|s|) / |s|^2 with d|s| = (Re s dRe + Im s dIm) / |s|.
inline double DampingRatioRate(Complex s, Complex ds) {
  const double a = std::abs(s), da = (s.real() * ds.real() + s.imag() * ds.imag()) / a;
  return -(ds.real() * a - s.real() * da) / (a * a);
}

/// The root of net next to `near` (a root of a nearby network: the same model before a
/// parameter step, for finite differences and continuation): Newton from near.s with its
/// mode, polished as DampedNetworkRoots does; *status kNoConvergence when Newton does not
/// converge (the root returned is then the last iterate).
DampedRoot RefineDampedRoot(const Network<double>& net, const DampedRegion& region,
                            const DampedRoot& near, ComputationStatus* status);

/// ds/dp of each root for each of `names` (DampedOperator::ParameterForm): -(y^T D_p x) /
/// (y^T D_s x); NaN rows for defective or repeated roots (no derivative of their own).
Eigen::MatrixXcd DampedRootDerivatives(const Network<double>& net, const DampedRoots& roots,
                                       const std::vector<std::string>& names);

/// The harmonic response of a (damped) network at omega > 0 to node loads F cos(omega t): the
/// complex amplitudes u (time factor e^(i omega t)) of D(i omega) u = F, every member exact at
/// i omega with its damping; node_displacements and node_displacements_imag hold Re u and Im u
/// (complex true). kNumericalIssue when D(i omega) is singular (an undamped root). Throws
/// std::invalid_argument as DampedOperator does, for omega <= 0 and for a load that
/// NetworkLoadVector refuses (a node that does not exist, a value that is not finite, a DOF the
/// network does not solve).
NetworkResponse DampedHarmonicResponse(const Network<double>& net, double omega,
                                       const std::vector<NodeLoad>& loads);

/// The directional derivatives of repeated root i (multiplicity m, semisimple: m modes): per
/// parameter the rates ds/dp of the m branches a change of that parameter alone splits off,
/// the eigenvalues mu of the small pencil (X^T D_p X) v = -mu (X^T D_s X) v on a basis X of
/// the root's modes (rows by increasing Im, then Re; NaN for a defective root, which has none).
/// With `directions` (names.size() x k) the rates along each of its columns instead, a combined
/// change sum_j c_j dp_j (whose branches are not the sums of single parameters' branches).
Eigen::MatrixXcd DampedRepeatedRootDerivatives(const Network<double>& net, const DampedRoots& roots,
                                               size_t i, const std::vector<std::string>& names,
                                               const Eigen::MatrixXd* directions = nullptr);

}  // namespace holzer
