// A uniform 3-D member: bending in the two principal planes, torsion and axial motion, each
// with its exact dynamic stiffness, in the member's local frame (seed 001, "Partial
// Differential Equations": eq. 1 for bending, eqs. 2-3, the wave equations, for torsion and
// elongation). Scalar-generic (double, Dual).
//
// Local frame: e_z along the member from end a (z = 0) to end b (z = L); e_x the section's
// first principal axis, e_y = e_z x e_x. Local end displacements, 12 of them, in the order
//   (ux, uy, uz, rx, ry, rz) at end a, then at end b
// (translations along and rotations about e_x, e_y, e_z). The four motions decouple (shear
// centre at the centroid, principal axes):
//   bending in the x-z plane (EIx): planar (w, theta) = (ux, +ry)  (a rotation ry about e_y
//     turns e_z towards e_x, so the slope dux/dz is +ry);
//   bending in the y-z plane (EIy): planar (w, theta) = (uy, -rx);
//   axial (EA, mass m): uz;   torsion (GJ, polar mass moment per length Ip): rz.
// Each planar 4x4 block K_p acts on d_p = S_p d_local, so its share of the 12x12 matrix is
// S_p^T K_p S_p (virtual work is invariant under the signed selection S_p).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/euler_beam.hpp"
#include "core/scalars.hpp"
#include "core/timoshenko_beam.hpp"

namespace holzer {

template <class T>
using Matrix12 = Eigen::Matrix<T, 12, 12>;
template <class T>
using Vector12 = Eigen::Matrix<T, 12, 1>;
template <class T>
using Matrix2 = Eigen::Matrix<T, 2, 2>;

/// Section properties of a uniform 3-D member, any consistent unit system.
template <class T>
struct Section {
  T EA;             ///< axial stiffness (> 0)
  T GJ;             ///< torsional stiffness (> 0)
  T EIx;            ///< bending stiffness for deflection along e_x (x-z plane) (> 0)
  T EIy;            ///< bending stiffness for deflection along e_y (y-z plane) (> 0)
  T m;              ///< mass per length (> 0)
  T Ip;             ///< polar mass moment of inertia per length, for torsion (> 0)
  T F0 = T(0.0);    ///< axial preload in bending, tension positive (seed 001 eq. 1)
  T kGAx = T(0.0);  ///< shear stiffness for deflection along e_x; 0: Euler-Bernoulli (rigid)
  T kGAy = T(0.0);  ///< shear stiffness for deflection along e_y; 0: Euler-Bernoulli (rigid)
  T rIx = T(0.0);   ///< rotary inertia per length of the x-z bending rotation (Timoshenko)
  T rIy = T(0.0);   ///< rotary inertia per length of the y-z bending rotation (Timoshenko)
  /// Appendage (EffectiveSection): fraction of m carried by distributed absorbers moving with
  /// the translations (0 <= phi_a < 1) and their natural frequency omega_a [rad/s]; omega_a = 0:
  /// none. phi_t, omega_t: the same for Ip and the torsional rotation.
  T phi_a = T(0.0);
  T omega_a = T(0.0);
  T phi_t = T(0.0);
  T omega_t = T(0.0);
  /// Elastic foundation along the member (seed 002's Winkler and Pasternak foundations, per
  /// motion, local axes), each per unit length: kx, ky resist the deflections along e_x, e_y
  /// (force per length per displacement), kz the axial displacement, krz the torsional rotation
  /// (moment per length per radian); Gx, Gy are the Pasternak shear layer's moduli (force) in
  /// the two bending planes, acting as a tension G w'' (N = F0 + G in core/axial_beam.hpp).
  /// All >= 0; 0: none. Not with Timoshenko shear in the same plane.
  T kx = T(0.0);
  T ky = T(0.0);
  T kz = T(0.0);
  T krz = T(0.0);
  T Gx = T(0.0);
  T Gy = T(0.0);
  /// Damping (roots complex: core/network/damped_network.hpp; ignored by the undamped solver,
  /// which refuses a damped network). Viscous damping per length of the deflections along e_x,
  /// e_y (cx, cy: force per length per velocity), of the axial displacement (cz) and of the
  /// torsional rotation (crz: moment per length per angular velocity), each >= 0; and the
  /// Kelvin-Voigt retardation time eta >= 0 of every stiffness (EI -> EI (1 + eta s), likewise
  /// GJ, EA, kGA: strain-rate damping, a member mode of frequency omega loses the fraction
  /// eta omega / 2 of critical damping).
  T cx = T(0.0);
  T cy = T(0.0);
  T cz = T(0.0);
  T crz = T(0.0);
  T eta = T(0.0);
  /// Hysteretic loss factor gamma >= 0 of every stiffness, EI (1 + i gamma sgn omega): not
  /// causal, so for frequency responses only (roots and transients refuse it).
  T gamma = T(0.0);
  /// The appendage absorbers' damping ratios (of phi_a, omega_a and of phi_t, omega_t), each
  /// 0 <= zeta < 1: a dashpot 2 zeta omega_a dM beside each absorber's spring, so that
  /// m_eff(s) = m (1 - phi_a + phi_a (omega_a^2 + 2 zeta_a omega_a s) / (s^2 + 2 zeta_a omega_a s
  /// + omega_a^2)) (DampedAbsorberFactor, core/network/damped_member.cpp).
  T zeta_a = T(0.0);
  T zeta_t = T(0.0);
};

/// The section on scalar U, every property converted by f (e.g. ScalarCast<U>, or to Dual
/// constants of a given derivative length).
template <class U, class T, class F>
Section<U> MapSection(const Section<T>& s, F&& f) {
  return {f(s.EA),      f(s.GJ),    f(s.EIx),     f(s.EIy),    f(s.m),     f(s.Ip),
          f(s.F0),      f(s.kGAx),  f(s.kGAy),    f(s.rIx),    f(s.rIy),   f(s.phi_a),
          f(s.omega_a), f(s.phi_t), f(s.omega_t), f(s.kx),     f(s.ky),    f(s.kz),
          f(s.krz),     f(s.Gx),    f(s.Gy),      f(s.cx),     f(s.cy),    f(s.cz),
          f(s.crz),     f(s.eta),   f(s.gamma),   f(s.zeta_a), f(s.zeta_t)};
}

/// True when no property of the section carries a derivative (IsConstant, core/scalars.hpp).
template <class T>
bool IsConstantSection(const Section<T>& s) {
  bool constant = true;
  MapSection<double>(s, [&constant](const T& v) {
    constant = constant && IsConstant(v);
    return 0.0;
  });
  return constant;
}

/// The factor 1 - phi + phi / (1 - omega^2 / omega_0^2) of EffectiveSection (1 without absorbers).
template <class T>
T AbsorberFactor(const T& phi, const T& omega_0, const T& omega) {
  const T r2 = (omega * omega) / (omega_0 * omega_0);
  return 1.0 - phi + phi / (1.0 - r2);
}

/// The section the member's motions see at omega with its appendage: seed 001's "secondary
/// mass" (the Mini-MAST diagonals and hinges, near 15 Hz) as distributed mass-spring absorbers.
/// An absorber of mass dM = phi_a m dz on a spring k_a = dM omega_a^2, driven by the member's
/// displacement u, moves as y = u / (1 - r^2), r = omega / omega_a, and pushes on the member with
/// k_a (y - u) = dM omega^2 u / (1 - r^2) (own derivation); the member equations therefore keep
/// their form with the inertia per length
///   m_eff(omega) = m (1 - phi_a + phi_a / (1 - r^2)),
/// and Ip_eff likewise with phi_t, omega_t (absorbers turning with the torsional rotation; the
/// section's rotary inertia rIx, rIy is the primary structure's). m_eff omega^2 increases strictly
/// with omega on each side of omega_a (d/dr [r^2 / (1 - r^2)] = 2 r / (1 - r^2)^2 > 0), so K(omega)
/// decreases there and the Wittrick-Williams count holds on each branch; m_eff < 0 in the band
/// gap omega_a < omega < omega_a / sqrt(1 - phi_a) (no waves: the member behaves as if on a
/// foundation). The absorbers clamped to a fixed member all vibrate at omega_a: infinitely many
/// roots accumulate at omega_a from below, and no frequency window may contain it.
template <class T>
Section<T> EffectiveSection(const Section<T>& s, const T& omega) {
  Section<T> e = s;
  if (Value(s.omega_a) > 0.0) e.m = s.m * AbsorberFactor(s.phi_a, s.omega_a, omega);
  if (Value(s.omega_t) > 0.0) e.Ip = s.Ip * AbsorberFactor(s.phi_t, s.omega_t, omega);
  return e;
}

/// Count offset of one appendage above its omega_a: the roots accumulated at omega_a, which are
/// infinitely many; the count above omega_a is only meaningful relative to another frequency
/// above it (windows), and this constant keeps it monotone across omega_a.
inline constexpr int kAppendageAccumulatedRoots = 1 << 20;

/// The motions of a 3-D member, for energy bookkeeping (mode kinds).
enum class MemberMotion { kBendingX = 0, kBendingY = 1, kTorsion = 2, kAxial = 3 };
inline constexpr int kMemberMotions = 4;

/// Which of a member's motions a network solves (indexed by MemberMotion): all four in 3-D,
/// those in its plane in a plane network (SolvedMotions, core/network/network.hpp). The others
/// are not part of the problem: no stiffness, no clamped-end roots, their properties unused.
using MotionSet = std::array<bool, kMemberMotions>;
inline constexpr MotionSet kAllMotions{true, true, true, true};

/// True for the rods' motions (axial, torsion); false for the bending planes.
inline bool IsRodMotion(MemberMotion p) {
  return p == MemberMotion::kAxial || p == MemberMotion::kTorsion;
}

/// A rod's stiffness S, inertia mu and foundation k per length: axial (EA, m, kz) or torsion
/// (GJ, Ip, krz) of the section (the rods' counterpart of PlaneOf).
template <class T>
struct RodMotion {
  T S, mu, k;
};
template <class T>
RodMotion<T> RodOf(const Section<T>& s, MemberMotion motion) {
  if (motion == MemberMotion::kAxial) return {s.EA, s.m, s.kz};
  return {s.GJ, s.Ip, s.krz};
}

/// x cot x and x csc x as functions of s = x^2 (smooth at 0: series for |s| < 1e-4, error
/// below 1e-22 relative there; closed forms above; for s < 0, x = i y, they are y coth y and
/// y csch y, written with e^{-2y} so that nothing overflows).
template <class T>
void RodCoefficients(const T& s, T* x_cot, T* x_csc) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (std::abs(Value(s)) < 1e-4) {
    // x cot x = 1 - s/3 - s^2/45 - 2 s^3/945 - s^4/4725,
    // x csc x = 1 + s/6 + 7 s^2/360 + 31 s^3/15120 + 127 s^4/604800.
    *x_cot = 1.0 - s * (1.0 / 3.0 + s * (1.0 / 45.0 + s * (2.0 / 945.0 + s / 4725.0)));
    *x_csc =
        1.0 + s * (1.0 / 6.0 + s * (7.0 / 360.0 + s * (31.0 / 15120.0 + s * 127.0 / 604800.0)));
    return;
  }
  if (Value(s) < 0.0) {
    using std::exp;
    const T y = sqrt(-s);
    const T e = exp(-2.0 * y);
    *x_cot = y * (1.0 + e) / (1.0 - e);
    *x_csc = 2.0 * y * sqrt(e) / (1.0 - e);
    return;
  }
  const T x = sqrt(s);
  const T sx = sin(x);
  *x_cot = x * cos(x) / sx;
  *x_csc = x / sx;
}

/// x^2 = (mu omega^2 - k) L^2 / S of a rod: its one frequency variable.
template <class T>
T RodFrequencyParameter(const T& S, const T& mu, const T& k, const T& L, const T& omega) {
  return (mu * omega * omega - k) * L * L / S;
}

/// Dynamic stiffness of a rod in axial or torsional motion on a foundation k (seed 001 eqs.
/// 2-3 with seed 002's Winkler term): S u'' + (mu omega^2 - k) u = 0 with S = EA (or GJ),
/// mu = m (or Ip) and k = kz (or krz); end forces (-S u'(0), S u'(L)) = K (u_a, u_b),
///   K = (S / L) [x cot x, -x csc x; -x csc x, x cot x],  x^2 = RodFrequencyParameter
/// (u = A cos(x z / L) + B sin(x z / L)); K(0) = (S / L) [1 -1; -1 1] without a foundation.
/// x^2 < 0 (below the foundation's cut-off omega^2 = k / mu, or an appendage's band gap
/// mu < 0) gives the hyperbolic rod (u = A cosh(|x| z / L) + B sinh(|x| z / L)).
template <class T>
Matrix2<T> RodDynamicStiffness(const T& S, const T& mu, const T& k, const T& L, const T& omega) {
  const T s = RodFrequencyParameter(S, mu, k, L, omega);
  T c, d;
  RodCoefficients(s, &c, &d);
  const T e = S / L;
  Matrix2<T> K;
  K << e * c, -e * d, -e * d, e * c;
  return K;
}

/// The sum of a rod's row, (S / L) (x cot x - x csc x) = -(S / L) x tan(x / 2): its end force
/// under a rigid translation u_a = u_b = 1, which the two entries of RodDynamicStiffness give
/// only with the cancellation of S / L against mu omega^2 L / 2 (own derivation; series
/// -(s/2 + s^2/24 + s^3/240 + 17 s^4/40320) for |s| < 1e-4, error below 1e-21 relative; for
/// s < 0, x = i y: (S / L) y tanh(y / 2)). With it a rod's share of u^T K u is
/// (S / L) [x cot x (u_a - u_b)^2] + 2 RodTranslationStiffness u_a u_b without cancellation.
template <class T>
T RodTranslationStiffness(const T& S, const T& mu, const T& k, const T& L, const T& omega) {
  using std::sqrt;
  using std::tan;
  using std::tanh;
  const T s = RodFrequencyParameter(S, mu, k, L, omega);
  T t;
  if (std::abs(Value(s)) < 1e-4)
    t = -s * (0.5 + s * (1.0 / 24.0 + s * (1.0 / 240.0 + s * (17.0 / 40320.0))));
  else if (Value(s) < 0.0)
    t = sqrt(-s) * tanh(0.5 * sqrt(-s));
  else
    t = -sqrt(s) * tan(0.5 * sqrt(s));
  return S / L * t;
}

/// Clamped-clamped count of a rod: its fixed-fixed frequencies are x = n pi (n >= 1), so
/// J0 = number of n >= 1 with n pi < x (none for x^2 <= 0: the hyperbolic rod is positive).
inline int RodClampedEndCount(double S, double mu, double k, double L, double omega) {
  const double s = RodFrequencyParameter(S, mu, k, L, omega);
  if (!(s > 0.0)) return 0;
  const double x = std::sqrt(s);
  if (x <= M_PI) return 0;
  return static_cast<int>(std::ceil(x / M_PI)) - 1;
}

/// Signed selections of the local 12 end displacements for each motion (see the header).
/// Planar bending blocks act on (w_a, theta_a, w_b, theta_b); rods on (u_a, u_b).
struct MotionDofs {
  int index[4];
  double sign[4];
  int size;
};
inline MotionDofs MotionSelection(MemberMotion motion) {
  switch (motion) {
    case MemberMotion::kBendingX:
      return {{0, 4, 6, 10}, {1, 1, 1, 1}, 4};
    case MemberMotion::kBendingY:
      return {{1, 3, 7, 9}, {1, -1, 1, -1}, 4};
    case MemberMotion::kAxial:
      return {{2, 8, 0, 0}, {1, 1, 0, 0}, 2};
    case MemberMotion::kTorsion:
      return {{5, 11, 0, 0}, {1, 1, 0, 0}, 2};
  }
  return {{0, 0, 0, 0}, {0, 0, 0, 0}, 0};
}

/// The motion each of a member's 12 local end displacements belongs to (MotionSelection
/// inverted; indices 0..5 are end a).
inline std::array<MemberMotion, 12> LocalDofMotions() {
  std::array<MemberMotion, 12> out{};
  for (int p = 0; p < kMemberMotions; ++p) {
    const MotionDofs sel = MotionSelection(static_cast<MemberMotion>(p));
    for (int a = 0; a < sel.size; ++a) out[sel.index[a]] = static_cast<MemberMotion>(p);
  }
  return out;
}

/// True when bending in the plane of kGA is Timoshenko's (shear-deformable, rotary inertia).
template <class T>
bool IsTimoshenko(const T& kGA) {
  return Value(kGA) > 0.0;
}

/// One bending plane of a member: its stiffnesses, inertias and foundation.
template <class T>
struct BendingPlane {
  T EI, kGA, m, rI, F0, k, G;
};

/// The plane of EIx (deflection along e_x) or of EIy (along e_y).
template <class T>
BendingPlane<T> PlaneOf(const Section<T>& s, MemberMotion motion) {
  if (motion == MemberMotion::kBendingX) return {s.EIx, s.kGAx, s.m, s.rIx, s.F0, s.kx, s.Gx};
  return {s.EIy, s.kGAy, s.m, s.rIy, s.F0, s.ky, s.Gy};
}

/// One bending plane at omega: Euler-Bernoulli with the axial preload F0 and the foundation
/// (k, G) (seed 001 eq. 1 with GA rigid, seed 002's Winkler and Pasternak terms;
/// core/axial_beam.hpp), or Timoshenko (core/timoshenko_beam.hpp) when kGA > 0 (the section
/// rotation psi is then the node rotation; no preload or foundation in this member).
template <class T>
Matrix4<T> BendingDynamicStiffness(const T& L, const BendingPlane<T>& p, const T& omega) {
  if (IsTimoshenko(p.kGA))
    return TimoshenkoDynamicStiffness(TimoshenkoProperties<T>{L, p.EI, p.kGA, p.m, p.rI}, omega);
  return DynamicStiffness(BeamProperties<T>{L, p.EI, p.m, p.k, p.F0, p.G}, omega);
}

/// For m <= 0 (an appendage's band gap) a Timoshenko plane has no clamped-clamped frequency
/// while rI omega^2 L^2 / EI < pi^2: its energy EI psi'^2 + kGA (w' - psi)^2 + |m| omega^2 w^2
/// - rI omega^2 psi^2 is then positive (psi clamped: int psi'^2 >= (pi / L)^2 int psi^2);
/// pieces are always that short (NetworkBendingWaveLength <= 2.5), longer ones are rejected.
inline int BendingClampedEndCount(double L, const BendingPlane<double>& p, double omega) {
  if (IsTimoshenko(p.kGA) && !(p.m > 0.0)) {
    if (p.rI * omega * omega * L * L / p.EI < M_PI * M_PI) return 0;
    throw std::domain_error(
        "Timoshenko member with an appendage in its band gap: rI omega^2 L^2 / EI >= pi^2 "
        "(subdivide the member)");
  }
  if (IsTimoshenko(p.kGA))
    return TimoshenkoClampedEndCount(TimoshenkoProperties<double>{L, p.EI, p.kGA, p.m, p.rI},
                                     omega);
  return ClampedEndCount(BeamProperties<double>{L, p.EI, p.m, p.k, p.F0, p.G}, omega);
}

/// The block of one motion at omega (4x4 for bending, 2x2 in its top-left for rods).
template <class T>
Matrix4<T> MotionDynamicStiffness(const Section<T>& section, const T& L, const T& omega,
                                  MemberMotion motion) {
  const Section<T> s = EffectiveSection(section, omega);
  Matrix4<T> K;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) K(r, c) = T(0.0);
  switch (motion) {
    case MemberMotion::kBendingX:
    case MemberMotion::kBendingY:
      return BendingDynamicStiffness(L, PlaneOf(s, motion), omega);
    case MemberMotion::kAxial:
    case MemberMotion::kTorsion: {
      const RodMotion<T> rod = RodOf(s, motion);
      K.template topLeftCorner<2, 2>() = RodDynamicStiffness(rod.S, rod.mu, rod.k, L, omega);
      return K;
    }
  }
  return K;
}

/// Adds S^T K_p S of one motion's block to the local 12x12 matrix.
template <class T>
void AddMotionBlock(MemberMotion motion, const Matrix4<T>& Kp, Matrix12<T>* K) {
  const MotionDofs sel = MotionSelection(motion);
  for (int r = 0; r < sel.size; ++r)
    for (int c = 0; c < sel.size; ++c)
      (*K)(sel.index[r], sel.index[c]) += (sel.sign[r] * sel.sign[c]) * Kp(r, c);
}

/// Local 12x12 dynamic stiffness of the member: end forces and moments the nodes apply to the
/// member, in the local frame, = K d_local (the solved motions' blocks; zero elsewhere).
template <class T>
Matrix12<T> LocalDynamicStiffness(const Section<T>& s, const T& L, const T& omega,
                                  const MotionSet& motions = kAllMotions) {
  Matrix12<T> K;
  for (int r = 0; r < 12; ++r)
    for (int c = 0; c < 12; ++c) K(r, c) = T(0.0);
  for (int p = 0; p < kMemberMotions; ++p) {
    const auto motion = static_cast<MemberMotion>(p);
    if (motions[p]) AddMotionBlock(motion, MotionDynamicStiffness(s, L, omega, motion), &K);
  }
  return K;
}

/// The local displacements of one motion, d_p = S_p d_local (4 entries; rods use the first 2).
template <class T>
Vector4<T> MotionDisplacements(MemberMotion motion, const Vector12<T>& d_local) {
  const MotionDofs sel = MotionSelection(motion);
  Vector4<T> d;
  for (int r = 0; r < 4; ++r) d(r) = r < sel.size ? T(sel.sign[r] * d_local(sel.index[r])) : T(0.0);
  return d;
}

/// Wittrick-Williams clamped-end count of the whole member: the four motions decouple when
/// both ends are clamped, so J0 is the sum of theirs (of the effective section with an
/// appendage; the roots accumulated at omega_a are not included: NetworkOperator adds them),
/// of the solved motions.
inline int LocalClampedEndCount(const Section<double>& section, double L, double omega,
                                const MotionSet& motions = kAllMotions) {
  const Section<double> s = EffectiveSection(section, omega);
  auto solved = [&](MemberMotion p) { return motions[static_cast<int>(p)]; };
  int count = 0;
  for (const MemberMotion p : {MemberMotion::kBendingX, MemberMotion::kBendingY})
    if (solved(p)) count += BendingClampedEndCount(L, PlaneOf(s, p), omega);
  for (const MemberMotion p : {MemberMotion::kAxial, MemberMotion::kTorsion})
    if (solved(p)) {
      const RodMotion<double> rod = RodOf(s, p);
      count += RodClampedEndCount(rod.S, rod.mu, rod.k, L, omega);
    }
  return count;
}

/// The templates above instantiated once, in core/network/member3d.cpp (core/scalars.hpp).
#define HOLZER_MEMBER3D_INSTANCES(EXTERN, T)                                                      \
  EXTERN template Matrix2<T> RodDynamicStiffness(const T&, const T&, const T&, const T&,          \
                                                 const T&);                                       \
  EXTERN template Matrix4<T> BendingDynamicStiffness(const T&, const BendingPlane<T>&, const T&); \
  EXTERN template Matrix4<T> MotionDynamicStiffness(const Section<T>&, const T&, const T&,        \
                                                    MemberMotion);                                \
  EXTERN template Matrix12<T> LocalDynamicStiffness(const Section<T>&, const T&, const T&,        \
                                                    const MotionSet&);
HOLZER_EXTERN_INSTANCES(HOLZER_MEMBER3D_INSTANCES)

}  // namespace holzer
