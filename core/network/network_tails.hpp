// Semi-infinite members on networks (NetworkTail, core/network/network.hpp): the end stiffness
// each of their motions puts on their start, real below its cut-off and complex above
// (radiation), on the node's global DOFs.
//
// Bending in each plane is seed 002's tail (core/semi_infinite.hpp, direction +1: the node is
// the member's start, (w, theta) the plane's end-a displacements of MotionSelection). A rod
// (axial: S = EA, mu = m, k = kz; torsion: GJ, Ip, krz) obeys S u'' + (mu omega^2 - k) u = 0
// for z > 0 (own derivation): below its cut-off (mu omega^2 < k) u = u0 e^(-gamma z),
// gamma = sqrt((k - mu omega^2) / S), and the force the node applies, -S u'(0), is
// S gamma u0; above it the outgoing wave u0 e^(i (omega t - kappa z)) (time factor e^(i omega t),
// kappa = sqrt((mu omega^2 - k) / S)) gives i S kappa u0: K = sqrt(S (k - mu omega^2)) or
// i sqrt(S (mu omega^2 - k)). At the cut-off both are 0 (u = u0 everywhere).
#pragma once

#include <string>
#include <utility>

#include "core/network/network.hpp"
#include "core/semi_infinite.hpp"

namespace holzer {

/// Real and imaginary parts of the 1x1 end stiffness of a semi-infinite rod (see above).
template <class T>
std::pair<T, T> RodTailStiffnessParts(const T& S, const T& mu, const T& k, const T& omega) {
  using std::sqrt;
  const T a = S * (k - mu * omega * omega);
  const T zero = a * 0.0;
  if (Value(a) > 0.0) return {sqrt(a), zero};
  if (Value(a) < 0.0) return {zero, sqrt(-a)};
  return {zero, zero};
}

/// Real and imaginary parts of the tail's local 6x6 end stiffness at omega (the forces and
/// moments its node applies at its start, local axes: (ux, uy, uz, rx, ry, rz)), of the solved
/// motions. Throws std::invalid_argument where a bending plane is at its cut-off exactly (no
/// bounded response).
template <class T>
std::pair<Matrix6<T>, Matrix6<T>> LocalTailStiffness(const NetworkTail<T>& tail, const T& omega,
                                                     const MotionSet& motions) {
  const Section<T>& s = tail.section;
  const T zero = omega * 0.0;
  Matrix6<T> re, im;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) re(r, c) = im(r, c) = zero;
  for (const MemberMotion p : {MemberMotion::kBendingX, MemberMotion::kBendingY}) {
    if (!motions[static_cast<int>(p)]) continue;
    const BendingPlane<T> plane = PlaneOf(s, p);
    const Tail<T> planar{tail.name, -1, 1, plane.EI, plane.m, plane.k};
    const auto [kr, ki] = TailStiffnessParts(planar, omega);
    const MotionDofs sel = MotionSelection(p);
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        const double sign = sel.sign[a] * sel.sign[b];
        re(sel.index[a], sel.index[b]) += sign * kr(a, b);
        im(sel.index[a], sel.index[b]) += sign * ki(a, b);
      }
  }
  for (const MemberMotion p : {MemberMotion::kAxial, MemberMotion::kTorsion}) {
    if (!motions[static_cast<int>(p)]) continue;
    const RodMotion<T> rod = RodOf(s, p);
    const auto [kr, ki] = RodTailStiffnessParts(rod.S, rod.mu, rod.k, omega);
    const int i = MotionSelection(p).index[0];
    re(i, i) += kr;
    im(i, i) += ki;
  }
  return {re, im};
}

/// The same on the tail's node's global DOFs: Tt^T K Tt (TailTransformation).
template <class T>
std::pair<Matrix6<T>, Matrix6<T>> TailGlobalStiffness(const Network<T>& net, int tail,
                                                      const T& omega, const MotionSet& motions) {
  const Matrix6<T> Tt = TailTransformation(net, tail, TailFrame(net, tail));
  const auto [re, im] = LocalTailStiffness(net.tails[tail], omega, motions);
  return {Tt.transpose() * re * Tt, Tt.transpose() * im * Tt};
}

/// Empty, or where a solved bending plane of the tail is at its cut-off exactly
/// (m omega^2 = k: no bounded response, like omega at a natural frequency) the message that
/// says so.
std::string NetworkTailAtCutOff(const Network<double>& net, int tail, double omega);

/// True when a solved motion of the tail radiates at omega (above its cut-off: a complex
/// response).
bool NetworkTailRadiates(const Network<double>& net, int tail, double omega);

#define HOLZER_NETWORK_TAIL_INSTANCES(EXTERN, T)                         \
  EXTERN template std::pair<Matrix6<T>, Matrix6<T>> LocalTailStiffness(  \
      const NetworkTail<T>&, const T&, const MotionSet&);                \
  EXTERN template std::pair<Matrix6<T>, Matrix6<T>> TailGlobalStiffness( \
      const Network<T>&, int, const T&, const MotionSet&);
HOLZER_EXTERN_INSTANCES(HOLZER_NETWORK_TAIL_INSTANCES)

}  // namespace holzer
