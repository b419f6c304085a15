// Runs of distinct members condensed by transfer matrices (issue 13): a chain of collinear
// Euler-Bernoulli members and rods joined at plain nodes, which may carry bodies and springs,
// is one member to the solver, and each of its segments' dynamic stiffness comes from the
// product of the field matrices of its parts and the point matrices of its nodes (seed 000
// eqs. 2.7, 2.19 and 2.20, per motion), not from an assembly of short members.
//
// Why: the assembled K of members of length l keeps entries of size EI / l^3 beside inertia
// terms of size m omega^2 l, so its rounding moves a root by eps / (beta l)^4: a chain of 1000
// distinct members loses eight digits. A field matrix over a part of beta l << 1 is I plus
// small terms that it carries to full relative accuracy, and the product over a segment of
// beta L <= 2.5 stays of order one, so the segment's stiffness (below) is exact to about
// (number of parts) eps of its own size.
//
// Per motion, in the state z = (w, theta, M, V) of a bending plane (core/euler_beam.hpp) or
// (u, N) of a rod (N = S u'):
//   P = product over the segment of F(part) and, at each node with a point element, the point
//       matrix: w, theta continuous, M += (P_e d)_theta, V -= (P_e d)_w (P_e = K - omega^2 M of
//       the node in the plane's (w, theta); own derivation from the node's equilibrium with the
//       end-force convention (V(0), -M(0), -V(L), M(L)) of DynamicStiffness), for a rod
//       N += P_e u;
//   with P = [A B; C D] (displacements first), the forces at end a are f_a = B^-1 (u_b - A u_a),
//   at end b f_b = C u_a + D f_a, and the end forces (V_a, -M_a, -V_b, M_b) give the segment's
//   K = [Ea (-B^-1 A), Ea B^-1; Eb (C - D B^-1 A), Eb D B^-1] (rods: (-N_a, N_b)).
// K has poles where det B = 0 (the segment clamped at both ends resonates); det K times the
// product of the segments' det B (normalised to 1 at omega = 0 for a uniform segment) is free
// of them (ChainSegmentPoleFactor), and the segment's Wittrick-Williams count is the number of
// its clamped-clamped frequencies below omega: by Morse's index theorem the number of zeros
// of det B(s) along it (ChainSegmentClampedCount; an assembly of its interior nodes would
// count with the rounding this scheme avoids).
#pragma once

#include <utility>
#include <vector>

#include "core/network/member3d.hpp"
#include "core/network/network.hpp"

namespace holzer {

/// A member of a chain: its section and where it lies along the chain (from the chain's end a).
struct ChainPart {
  Section<double> section;
  double start = 0.0, length = 0.0;
};

/// The bodies and springs of an interior node of a chain, in the chain's local axes (the node's
/// 6 local displacements): force = (K - omega^2 M) d.
struct ChainPoint {
  double s = 0.0;
  Matrix6<double> K = Matrix6<double>::Zero(), M = Matrix6<double>::Zero();
};

struct Chain {
  std::vector<ChainPart> parts;    ///< in order along the chain
  std::vector<ChainPoint> points;  ///< ascending s, strictly inside the chain
  double length = 0.0;
};

/// True when a section can be a part of a chain: no appendage, Euler-Bernoulli in every
/// solved bending plane (Timoshenko members are merged only when uniform).
bool ChainableSection(const Section<double>& s, const MotionSet& motions);

/// True when a node's local point matrices couple no two motions (the chain's motions are
/// transferred one by one): entries between DOFs of different solved motions are zero up to
/// 1e-12 of the largest.
bool PointDecouplesMotions(const Matrix6<double>& K, const Matrix6<double>& M,
                           const MotionSet& motions);

/// Segments per chain are ceil(beta L / kNetworkSubdivisionLambda) with the parts' largest
/// beta, so that every transfer product is of order one, and at most this many (a chain of
/// beta L above 1.6e5 would lose the transfers' accuracy: its roots then say so).
inline constexpr int kChainMaxSegments = 1 << 16;

/// Local 12x12 dynamic stiffness of the chain's segment [s0, s1] at omega (end forces the
/// segment's end nodes apply, local axes; the layout of LocalDynamicStiffness), of the solved
/// motions. Points at s0 <= s < s1 belong to the segment (one at s0 acts on its end a). A
/// segment within one part and without points is that part's own LocalDynamicStiffness
/// (exact at any beta L).
template <class T>
Matrix12<T> ChainSegmentStiffness(const Chain& chain, double s0, double s1, const T& omega,
                                  const MotionSet& motions);

/// Wittrick-Williams clamped count J0 of the segment: the natural frequencies below omega of
/// the segment with both ends clamped, by Morse's index theorem (the conjugate points of the
/// solution clamped at s0, zeros of det B along the segment), per motion.
int ChainSegmentClampedCount(const Chain& chain, double s0, double s1, double omega,
                             const MotionSet& motions);

/// (sign, log |.|) of the product over the solved motions of det B (above), each normalised
/// by its value for a uniform segment of the first part's section at omega = 0.
std::pair<int, double> ChainSegmentPoleFactor(const Chain& chain, double s0, double s1,
                                              double omega, const MotionSet& motions);

/// The six local displacements at s in [s0, s1] of the segment vibrating at omega with end
/// displacements d_local (12, local axes), by the transfer from its end a.
Vector6<double> ChainSegmentDisplacement(const Chain& chain, double s0, double s1, double omega,
                                         const MotionSet& motions, const Vector12<double>& d_local,
                                         double s);

#define HOLZER_NETWORK_CHAIN_INSTANCES(EXTERN, T)                                           \
  EXTERN template Matrix12<T> ChainSegmentStiffness(const Chain&, double, double, const T&, \
                                                    const MotionSet&);
HOLZER_EXTERN_INSTANCES(HOLZER_NETWORK_CHAIN_INSTANCES)

}  // namespace holzer
