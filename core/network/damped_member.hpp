// A member's exact dynamic stiffness at a complex root variable s (time factor e^(s t)), with
// viscous and Kelvin-Voigt damping: seed 001's "general case which involves damping", where
// the modal characteristics are the complex roots of |A(s)| = 0. Undamped at s = i omega it is
// the member of core/network/member3d.hpp (the tests pin every motion to it).
//
// Each motion is a first-order system along the member in dimensionless form (xi = z / L), its
// transfer matrix the exponential of a constant matrix (own derivation from the equations of
// core/axial_beam.hpp and member3d.hpp with omega^2 -> -s^2 and the damping terms):
//   bending, EI_s w'''' - N w'' + (k + lambda) w = 0, EI_s = EI (1 + eta s + i gamma sgn Im s)
//     (gamma hysteretic, on the imaginary axis only), N = F0 + G,
//     lambda = m s^2 + c s (c = cx or cy): state (w, L w', L^2 M / EI_s, L^3 V / EI_s) with
//     M = EI_s w'', V = EI_s w''' - N w', A = [0 1 0 0; 0 0 1 0; 0 n 0 1; -q 0 0 0],
//     n = N L^2 / EI_s, q = (k + lambda) L^4 / EI_s; end forces (V(0), -M(0), -V(L), M(L));
//   rods, S_s u'' - (k + mu s^2 + c s) u = 0, S_s = S (1 + eta s) (S = EA or GJ, mu = m or Ip,
//     c = cz or crz, k = kz or krz): state (u, L u'), A = [0 1; x^2 0], x^2 = (k + mu s^2 +
//     c s) L^2 / S_s; end forces (-S_s u'(0), S_s u'(L)).
// With Phi = exp(A) (Pade, scaling and squaring) the end displacements are P z(0) and the end
// forces Q z(0), so K = Q P^-1, with poles at the zeros of det P (the piece's clamped-clamped
// roots, the first at a wave size of 4.73 for bending and pi for rods): pieces are kept short
// (DampedWaveSize at most 6 or 2, core/network/damped_network.hpp: the exponentials below e^6 in
// size) and det P is returned beside K, so that the network's determinant can be freed of
// those poles. Derivatives in any direction (of
// s, of the section's properties and of the length) come from the exponential's Frechet
// derivative, exp([A E; 0 A]) = [exp(A) L(A, E); 0 exp(A)], exact to rounding.
//
// Timoshenko planes (kGA > 0): TimoshenkoBlock in the .cpp, the state (w, L psi, L^2 M / EI_s,
// L^3 Q / EI_s) with kGA damped as EI is. Appendages (member3d.hpp's EffectiveSection) with
// their absorbers' damping zeta_a, zeta_t: the inertia m (Ip) becomes m times 1 - phi + phi
// (omega^2 + 2 zeta omega s) / (s^2 + 2 zeta omega s + omega^2), with poles at the absorbers' own
// roots s = omega (-zeta +- i sqrt(1 - zeta^2)), where the member's roots accumulate (the
// network's roots exclude a small square around each: core/network/damped_network.hpp).
#pragma once

#include <Eigen/Core>
#include <complex>

#include "core/network/member3d.hpp"

namespace holzer {

using Complex = std::complex<double>;
using Matrix12c = Eigen::Matrix<Complex, 12, 12>;

/// A direction of change of a piece: of its section's properties, its length and s (all zero
/// by default).
struct PieceDirection {
  Section<double> section{};
  double L = 0.0;
  Complex s = 0.0;
};

/// The piece's local 12x12 dynamic stiffness at s (the layout of LocalDynamicStiffness) of its
/// solved motions, and with direction and derivative given, its derivative in that direction.
/// With log_clamped given, the log of its clamped-end determinant there: the product over the
/// solved motions of det P, an entire function of s (away from Kelvin-Voigt and absorber
/// singularities) whose zeros are the piece's clamped-clamped roots, K's poles (each simple
/// for one motion, K's residue there of rank 1), so that det D times it has no poles.
Matrix12c DampedLocalStiffness(const Section<double>& section, double L, Complex s,
                               const MotionSet& motions, const PieceDirection* direction = nullptr,
                               Matrix12c* derivative = nullptr, Complex* log_clamped = nullptr);

/// The largest dimensionless wave size of the piece's solved motions at s: for bending sqrt
/// of the largest |p| with p^2 - n p - q = 0 (Timoshenko: its state matrix's spectral radius),
/// for rods |x|. A piece whose size is at most 2
/// has no pole at s (see above).
double DampedWaveSize(const Section<double>& section, double L, Complex s,
                      const MotionSet& motions);

}  // namespace holzer
