// Timoshenko beam member in planar bending: dynamic stiffness exact below, at and above the
// second-spectrum cut-off, its Wittrick-Williams clamped-end count J0 and the state inside the
// member. Scalar-generic (double, Dual). No foundation, no axial force.
//
// Notation: x along the member from end a (x = 0) to end b (x = L); w(x) deflection, psi(x) the
// rotation of the section (not the slope w'), M = EI psi', shear Q = kGA (w' - psi) (kGA
// includes the shear coefficient), m mass and rI rotary inertia per length (rI = rho I, may be
// 0). The state is z = (w, psi, M, V) with V = -Q, the transverse force with the sign of
// core/euler_beam.hpp's V = EI w''' (V = M' when rI = 0). Harmonic motion at omega of
//   (kGA (w' - psi))' + m omega^2 w = 0,   (EI psi')' + kGA (w' - psi) + rI omega^2 psi = 0
// gives (own derivation) z' = A z with
//   w' = psi - V / kGA,  psi' = M / EI,  M' = V - rI omega^2 psi,  V' = m omega^2 w.
// In the reduced variables xi = x / L, (w / L, psi, M L / EI, V L^2 / EI) it reads z' = Ah z,
//   Ah = [0 1 0 -sigma; 0 0 1 0; 0 -rho 0 1; q 0 0 0],
//   q = m omega^2 L^4 / EI,  rho = rI omega^2 L^2 / EI,  sigma = EI / (kGA L^2) = Phi / 12,
// with characteristic polynomial s^4 + a s^2 - b, a = rho + q sigma, b = q (1 - rho sigma).
// Its roots are s = +-i alpha (always waves) and s^2 = eps (decaying/growing below the cut-off
// omega_c = sqrt(kGA / rI), where b > 0; eps = 0 at it; waves above it):
//   alpha^2 = (a + sqrt(Dh)) / 2,  eps = b / alpha^2,  Dh = (rho - q sigma)^2 + 4 q,
// so alpha^2 + eps = sqrt(Dh) and eps alpha^2 = b (no cancellation in either).
//
// Three evaluations, switched on the values (all exact; the switch is invisible to 1e-12):
//   series  alpha <= 2: exp(Ah) by Cayley-Hamilton, exp(X) = sum_j phi_j X^j with the phi_j
//           summed from A^4 = -a A^2 + b I (entire in a, b: exact and smooth at omega = 0).
//   closed  alpha > 2, eps <= 4: the same phi_j as divided differences of cosh sqrt(u) and
//           sinh sqrt(u) / sqrt(u) at u = eps and -alpha^2 (entire in eps: smooth through the
//           cut-off, where eps changes sign).
//   scaled  eps > 4 (gamma = sqrt(eps) > 2): the end-value matrices of the basis
//           cos alpha xi, sin alpha xi, e^{-gamma xi}, e^{-gamma (1 - xi)} (no growing
//           exponentials: no overflow at any frequency), K = Fb Db^-1.
// Duals are differentiated in the three reduced parameters (q, rho, sigma) with a fixed-size
// dual and chained, as core/euler_beam.hpp does in q.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/euler_beam.hpp"
#include "core/scalars.hpp"

namespace holzer {

/// Properties of a uniform Timoshenko beam: length L, bending stiffness EI, shear stiffness kGA
/// (the shear coefficient included), mass per length m and rotary inertia per length rI
/// (rho I; 0 for none), in any consistent unit system.
template <class T>
struct TimoshenkoProperties {
  T L, EI, kGA, m, rI;
};

/// The second-spectrum cut-off omega_c = sqrt(kGA / rI) (infinity when rI = 0): below it one
/// pair of wavenumbers is hyperbolic, above it both are trigonometric.
inline double TimoshenkoCutoffFrequency(const TimoshenkoProperties<double>& p) {
  return p.rI > 0.0 ? std::sqrt(p.kGA / p.rI) : std::numeric_limits<double>::infinity();
}

namespace timoshenko_detail {

/// alpha below which the series is summed; eps above which the scaled basis is used.
inline constexpr double kSeriesAlpha2 = 4.0;
inline constexpr double kScaledEps = 4.0;
inline constexpr int kSeriesTerms = 34;  // 2^34 / 34! < 1e-28

/// Three-direction fixed-size dual: K in (q, rho, sigma).
using Dual3 = Eigen::AutoDiffScalar<Eigen::Vector3d>;
/// Four-direction fixed-size dual: the state in (q, rho, sigma, xi).
using Dual4 = Eigen::AutoDiffScalar<Eigen::Vector4d>;

inline void CheckProperties(double L, double EI, double kGA, double m, double rI, double omega,
                            const char* where) {
  auto bad = [where](const char* what, const char* expected, double v) {
    throw std::invalid_argument(std::string(where) + ": " + what + " = " + std::to_string(v) +
                                ", expected " + expected);
  };
  if (!(L > 0.0) || !std::isfinite(L)) bad("L", "a finite length > 0", L);
  if (!(EI > 0.0) || !std::isfinite(EI)) bad("EI", "a finite bending stiffness > 0", EI);
  if (!(kGA > 0.0) || !std::isfinite(kGA)) bad("kGA", "a finite shear stiffness > 0", kGA);
  // m <= 0 is an effective mass (core/network/member3d.hpp EffectiveSection, band gap).
  if (!std::isfinite(m)) bad("m", "a finite (effective) mass per length", m);
  if (!(rI >= 0.0) || !std::isfinite(rI)) bad("rI", "a finite rotary inertia per length >= 0", rI);
  if (!(omega >= 0.0) || !std::isfinite(omega)) bad("omega", "a finite frequency >= 0", omega);
}

template <class T>
void CheckProperties(const TimoshenkoProperties<T>& p, const T& omega, const char* where) {
  CheckProperties(Value(p.L), Value(p.EI), Value(p.kGA), Value(p.m), Value(p.rI), Value(omega),
                  where);
}

/// Values of the spectrum of X = xi Ah (reduced parameters r = rho xi^2, s = q sigma xi^2,
/// c = q xi^4): a = r + s, b = c - r s, sqrt(Dh) = sqrt((r - s)^2 + 4 c), alpha^2, eps.
struct SpectrumValues {
  double sqrt_d, alpha2, eps;
};
/// With a negative mass (an appendage's band gap, c < 0) Dh may be negative: the four roots are
/// then complex, |s|^4 = |b|, and only the series (entire in a, b) is used: alpha2 = 0 marks it
/// (callers keep |b| small by subdividing; beyond |b| = 81 the series would lose accuracy).
inline SpectrumValues Spectrum(double r, double s, double c) {
  SpectrumValues v;
  const double dh = (r - s) * (r - s) + 4.0 * c;
  if (dh < 0.0) {
    if (std::abs(c - r * s) > 81.0)
      throw std::domain_error(
          "Timoshenko member with negative effective mass: |q (1 - rho sigma)| > 81 (subdivide "
          "the member)");
    return {0.0, 0.0, 0.0};
  }
  v.sqrt_d = std::sqrt(dh);
  v.alpha2 = 0.5 * (r + s + v.sqrt_d);
  v.eps = v.alpha2 > 0.0 ? (c - r * s) / v.alpha2 : 0.0;
  return v;
}

/// cosh sqrt(u) and sinh sqrt(u) / sqrt(u), entire in u (series for |u| <= 4, cos / sin of
/// sqrt(-u) below, cosh / sinh above: callers keep u below the overflow of cosh).
template <class S>
void EvenOddHyperbolic(const S& u, S* ch, S* sh) {
  using std::cos;
  using std::cosh;
  using std::sin;
  using std::sinh;
  using std::sqrt;
  const double uv = Value(u);
  if (std::abs(uv) <= 4.0) {
    // sum u^k / (2k)!, sum u^k / (2k+1)!; 4^15 / 30! < 1e-23.
    constexpr int n = 16;
    double ce[n], co[n];
    double f = 1.0;
    for (int k = 0; k < n; ++k) {
      if (k > 0) f /= (2.0 * k - 1.0) * (2.0 * k);
      ce[k] = f;
      co[k] = f / (2.0 * k + 1.0);
    }
    S e(ce[n - 1]), o(co[n - 1]);
    for (int k = n - 2; k >= 0; --k) {
      e = e * u + ce[k];
      o = o * u + co[k];
    }
    *ch = e;
    *sh = o;
    return;
  }
  if (uv < 0.0) {
    const S g = sqrt(-u);
    *ch = cos(g);
    *sh = sin(g) / g;
    return;
  }
  const S g = sqrt(u);
  *ch = cosh(g);
  *sh = sinh(g) / g;
}

/// Coefficients phi_0..3 of exp(X) = sum_j phi_j X^j for X with X^4 + a X^2 - b I = 0, where
/// a = r + s, b = c - r s (see Spectrum). Series (Cayley-Hamilton) for alpha^2 <= 4, else
///   phi_0 = (alpha^2 C(eps) + eps cos alpha) / sqrt(Dh),
///   phi_1 = (alpha^2 S(eps) + eps sin alpha / alpha) / sqrt(Dh),
///   phi_2 = (C(eps) - cos alpha) / sqrt(Dh),  phi_3 = (S(eps) - sin alpha / alpha) / sqrt(Dh),
/// C(u) = cosh sqrt(u), S(u) = sinh sqrt(u) / sqrt(u): f(B) = f(-alpha^2) I +
/// f[eps, -alpha^2] (B + alpha^2 I) for B = X^2, exp(X) = C(B) + X S(B).
template <class S>
void ExpCoefficients(const S& r, const S& s, const S& c, S phi[4]) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const SpectrumValues v = Spectrum(Value(r), Value(s), Value(c));
  const S a = r + s, b = c - r * s;
  if (v.alpha2 <= kSeriesAlpha2) {
    // X^n = sum_j k_j X^j: k <- (b k3, k0, k1 - a k3, k2) per power.
    S k[4] = {S(1.0), S(0.0), S(0.0), S(0.0)};
    for (int j = 0; j < 4; ++j) phi[j] = k[j];
    double f = 1.0;
    for (int n = 1; n < kSeriesTerms; ++n) {
      const S k0 = b * k[3];
      const S k2 = k[1] - a * k[3];
      k[3] = k[2];
      k[2] = k2;
      k[1] = k[0];
      k[0] = k0;
      f /= n;
      for (int j = 0; j < 4; ++j) phi[j] += f * k[j];
    }
    return;
  }
  const S sqrt_d = sqrt((r - s) * (r - s) + 4.0 * c);
  const S alpha2 = 0.5 * (a + sqrt_d);
  const S eps = b / alpha2;
  const S alpha = sqrt(alpha2);
  S ch, sh;
  EvenOddHyperbolic(eps, &ch, &sh);
  const S co = cos(alpha), si = sin(alpha) / alpha;
  phi[0] = (alpha2 * ch + eps * co) / sqrt_d;
  phi[1] = (alpha2 * sh + eps * si) / sqrt_d;
  phi[2] = (ch - co) / sqrt_d;
  phi[3] = (sh - si) / sqrt_d;
}

/// Reduced field matrix exp(xi Ah): z(xi) = F z(0) in the reduced state (file comment).
template <class S>
Matrix4<S> ReducedFieldMatrix(const S& q, const S& rho, const S& sigma, const S& xi) {
  Matrix4<S> X;
  const S z(0.0);
  X << z, xi, z, -sigma * xi,  //
      z, z, xi, z,             //
      z, -rho * xi, z, xi,     //
      q * xi, z, z, z;
  const S xi2 = xi * xi;
  S phi[4];
  ExpCoefficients<S>(rho * xi2, q * sigma * xi2, q * xi2 * xi2, phi);
  const Matrix4<S> X2 = X * X;
  Matrix4<S> F = X2 * X * phi[3] + X2 * phi[2] + X * phi[1];
  for (int i = 0; i < 4; ++i) F(i, i) += phi[0];
  return F;
}

/// Reduced stiffness from the reduced field matrix over the member: with u = (w, psi),
/// f = (M, V), u(1) = F11 u(0) + F12 f(0), f(1) = F21 u(0) + F22 f(0), and end forces
/// (V(0), -M(0)) = E f(0), (-V(1), M(1)) = -E f(1), E = [0 1; -1 0]:
///   K = [-E G F11, E G; -E (F21 - F22 G F11), -E F22 G], G = F12^-1 (symmetrised).
template <class S>
Matrix4<S> StiffnessFromReducedField(const Matrix4<S>& F) {
  using M2 = Eigen::Matrix<S, 2, 2>;
  const M2 F11 = F.template block<2, 2>(0, 0), F12 = F.template block<2, 2>(0, 2);
  const M2 F21 = F.template block<2, 2>(2, 0), F22 = F.template block<2, 2>(2, 2);
  const S det = F12(0, 0) * F12(1, 1) - F12(0, 1) * F12(1, 0);
  M2 G;
  G << F12(1, 1) / det, -F12(0, 1) / det, -F12(1, 0) / det, F12(0, 0) / det;
  // E Y = [Y(1, :); -Y(0, :)]
  auto e = [](const M2& Y) {
    M2 R;
    R << Y(1, 0), Y(1, 1), -Y(0, 0), -Y(0, 1);
    return R;
  };
  const M2 GF11 = G * F11;
  Matrix4<S> K;
  K.template block<2, 2>(0, 0) = -e(GF11);
  K.template block<2, 2>(0, 2) = e(G);
  K.template block<2, 2>(2, 0) = -e(M2(F21 - F22 * GF11));
  K.template block<2, 2>(2, 2) = -e(M2(F22 * G));
  const Matrix4<S> Kt = K.transpose();
  return (K + Kt) * 0.5;
}

/// Reduced state of the four scaled basis potentials at xi (columns: phi = cos alpha xi,
/// sin alpha xi, e^{-gamma xi}, e^{-gamma (1 - xi)}). A potential phi solving
/// phi'''' + a phi'' - b phi = 0 gives the solution (own derivation, adjugate of the operator)
///   w = phi',  psi = phi'' + q sigma phi,  M = phi''' + q sigma phi',  V = q phi.
template <class S>
Matrix4<S> ScaledBasisState(const S& q, const S& sigma, const S& alpha, const S& gamma,
                            const S& xi) {
  using std::cos;
  using std::exp;
  using std::sin;
  const S c = cos(alpha * xi), s = sin(alpha * xi);
  const S e1 = exp(-gamma * xi), e2 = exp(-gamma * (1.0 - xi));
  const S a2 = alpha * alpha, g2 = gamma * gamma;
  // rows: phi, phi', phi'', phi'''
  Matrix4<S> D;
  D << c, s, e1, e2,                                   //
      -alpha * s, alpha * c, -gamma * e1, gamma * e2,  //
      -a2 * c, -a2 * s, g2 * e1, g2 * e2,              //
      a2 * alpha * s, -a2 * alpha * c, -g2 * gamma * e1, g2 * gamma * e2;
  const S qs = q * sigma;
  Matrix4<S> Z;
  Z.row(0) = D.row(1);
  Z.row(1) = D.row(2) + qs * D.row(0);
  Z.row(2) = D.row(3) + qs * D.row(1);
  Z.row(3) = q * D.row(0);
  return Z;
}

/// alpha, gamma of the scaled regime (eps > 4).
template <class S>
void ScaledWavenumbers(const S& q, const S& rho, const S& sigma, S* alpha, S* gamma) {
  using std::sqrt;
  const S s = q * sigma;
  const S sqrt_d = sqrt((rho - s) * (rho - s) + 4.0 * q);
  const S alpha2 = 0.5 * (rho + s + sqrt_d);
  *alpha = sqrt(alpha2);
  *gamma = sqrt((q - rho * s) / alpha2);
}

/// End-value matrices of the scaled basis: Db (w, psi at 0 and 1 per coefficient) and Fb (the
/// end forces (V(0), -M(0), -V(1), M(1)) per coefficient).
template <class S>
void ScaledEndMatrices(const S& q, const S& rho, const S& sigma, Matrix4<S>* Db, Matrix4<S>* Fb) {
  S alpha, gamma;
  ScaledWavenumbers(q, rho, sigma, &alpha, &gamma);
  const Matrix4<S> Z0 = ScaledBasisState(q, sigma, alpha, gamma, S(0.0));
  const Matrix4<S> Z1 = ScaledBasisState(q, sigma, alpha, gamma, S(1.0));
  Db->row(0) = Z0.row(0);
  Db->row(1) = Z0.row(1);
  Db->row(2) = Z1.row(0);
  Db->row(3) = Z1.row(1);
  Fb->row(0) = Z0.row(3);
  Fb->row(1) = -Z0.row(2);
  Fb->row(2) = -Z1.row(3);
  Fb->row(3) = Z1.row(2);
}

/// Reduced dynamic stiffness Kh(q, rho, sigma): end forces (V L^2/EI at a, -M L/EI at a, ...) =
/// Kh (w_a / L, psi_a, w_b / L, psi_b).
template <class S>
Matrix4<S> ReducedStiffness(const S& q, const S& rho, const S& sigma) {
  const SpectrumValues v = Spectrum(Value(rho), Value(q) * Value(sigma), Value(q));
  if (v.alpha2 <= kSeriesAlpha2 || v.eps <= kScaledEps)
    return StiffnessFromReducedField(ReducedFieldMatrix(q, rho, sigma, S(1.0)));
  Matrix4<S> Db, Fb;
  ScaledEndMatrices(q, rho, sigma, &Db, &Fb);
  // K Db = Fb  <=>  Db^T K^T = Fb^T
  const Matrix4<S> DbT = Db.transpose(), FbT = Fb.transpose();
  const Matrix4<S> K = DbT.partialPivLu().solve(FbT).transpose();
  const Matrix4<S> Kt = K.transpose();
  return (K + Kt) * 0.5;
}

/// Reduced state matrix at xi: z(xi) = Z dh, dh = (w_a / L, psi_a, w_b / L, psi_b).
template <class S>
Matrix4<S> ReducedStateMatrix(const S& q, const S& rho, const S& sigma, const S& xi) {
  const SpectrumValues v = Spectrum(Value(rho), Value(q) * Value(sigma), Value(q));
  if (v.alpha2 <= kSeriesAlpha2 || v.eps <= kScaledEps) {
    // z(0) = (w_a, psi_a, M(0), V(0)) with (V(0), -M(0)) the first two end forces.
    const Matrix4<S> K = ReducedStiffness(q, rho, sigma);
    Matrix4<S> Z0 = Matrix4<S>::Zero();
    Z0(0, 0) = S(1.0);
    Z0(1, 1) = S(1.0);
    Z0.row(2) = -K.row(1);
    Z0.row(3) = K.row(0);
    return ReducedFieldMatrix(q, rho, sigma, xi) * Z0;
  }
  Matrix4<S> Db, Fb;
  ScaledEndMatrices(q, rho, sigma, &Db, &Fb);
  S alpha, gamma;
  ScaledWavenumbers(q, rho, sigma, &alpha, &gamma);
  // coefficients = Db^-1 dh; Z = Zb(xi) Db^-1 = (Db^-T Zb^T)^T
  const Matrix4<S> Zb = ScaledBasisState(q, sigma, alpha, gamma, xi);
  const Matrix4<S> DbT = Db.transpose(), ZbT = Zb.transpose();
  return DbT.partialPivLu().solve(ZbT).transpose();
}

/// Kh for any scalar; Duals through Dual3 in (q, rho, sigma) and the chain rule
/// (core/timoshenko_beam_dual.cpp).
template <class T>
Matrix4<T> ReducedStiffnessChained(const T& q, const T& rho, const T& sigma) {
  return ReducedStiffness(q, rho, sigma);
}
Matrix4<Dual> ReducedStiffnessChained(const Dual& q, const Dual& rho, const Dual& sigma);

/// The reduced state matrix for any scalar; Duals through Dual4 in (q, rho, sigma, xi)
/// (core/timoshenko_beam_dual.cpp).
template <class T>
Matrix4<T> ReducedStateMatrixChained(const T& q, const T& rho, const T& sigma, const T& xi) {
  return ReducedStateMatrix(q, rho, sigma, xi);
}
Matrix4<Dual> ReducedStateMatrixChained(const Dual& q, const Dual& rho, const Dual& sigma,
                                        const Dual& xi);

/// Number of n in {first, first + 2, first + 4, ...} with n pi < x.
inline int CountMultiplesOfPiBelow(double x, int first) {
  const double t = x / M_PI;
  if (!(t > first)) return 0;
  return static_cast<int>(std::ceil((t - first) / 2.0));
}

}  // namespace timoshenko_detail

/// Dynamic stiffness of the Timoshenko member, end forces = K (w_a, psi_a, w_b, psi_b), where
/// the end forces are the force and moment the nodes apply to the member,
/// (V(0), -M(0), -V(L), M(L)) = (-Q(0), -M(0), Q(L), M(L)) with Q = kGA (w' - psi): the
/// convention of core/euler_beam.hpp's DynamicStiffness (V = -Q there too when kGA -> infinity).
/// K = EI / L^3 S Kh S, S = diag(1, L, 1, L), Kh the reduced stiffness (file comment). K(0) is
/// the classical static Timoshenko stiffness EI / ((1 + Phi) L^3) [12, 6L, -12, 6L; 6L,
/// (4 + Phi) L^2, -6L, (2 - Phi) L^2; ...], Phi = 12 EI / (kGA L^2); symmetric; exact below, at
/// and above omega_c and at any frequency without overflow. Throws std::invalid_argument for
/// L, EI, kGA not finite > 0, m not finite (m <= 0: an effective mass, series only), rI not finite
/// >= 0 or omega not finite >= 0.
template <class T>
Matrix4<T> TimoshenkoDynamicStiffness(const TimoshenkoProperties<T>& p, const T& omega) {
  timoshenko_detail::CheckProperties(p, omega, "TimoshenkoDynamicStiffness");
  const T w2 = omega * omega, L2 = p.L * p.L;
  const T q = p.m * w2 * L2 * L2 / p.EI, rho = p.rI * w2 * L2 / p.EI, sigma = p.EI / (p.kGA * L2);
  Matrix4<T> K = timoshenko_detail::ReducedStiffnessChained(q, rho, sigma);
  const T k3 = p.EI / (L2 * p.L);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      T f = k3 * K(i, j);
      if (i % 2 == 1) f = f * p.L;
      if (j % 2 == 1) f = f * p.L;
      K(i, j) = f;
    }
  return K;
}

/// Wittrick-Williams clamped-end count J0 of the Timoshenko member at omega: the number of
/// natural frequencies of the member with both ends clamped (w = psi = 0) strictly below omega.
/// Own derivation (Howson & Williams 1973, J. Sound Vib., is the classical reference; this form
/// has no sign ambiguity at the simply supported frequencies and is verified in
/// tests/core/test_timoshenko_beam.cpp against determinant sign changes and a converged FE
/// count): the clamped-clamped modes are symmetric or
/// antisymmetric about mid-span. In each class c the rotational end stiffness h_c (eigenvalue
/// of the psi-psi block of K for psi_b = -+ psi_a) decreases strictly with omega (W-W), is
/// positive at omega = 0, vanishes at the class's simply supported frequencies and has poles at
/// its clamped-clamped ones, which therefore interlace; with N_c simply supported frequencies of
/// the class below omega,
///   J0_c = N_c - (1 - (-1)^N_c sgn den_c) / 2,
/// den_c the class's clamped-end determinant (sign alternates at each clamped-clamped frequency,
/// + at omega = 0; HalfMemberSigns in core/timoshenko_beam.cpp). The simply supported frequencies
/// are w = sin(n pi x / L), psi = cos(n pi x / L) on the branch of alpha (n pi < alpha L) and,
/// above omega_c, on the branch of gamma = sqrt(-eps) (n pi < gamma L), symmetric for odd n,
/// antisymmetric for even n, plus the antisymmetric mode w = 0, psi = const exactly at omega_c.
/// Rounding of N_c at a simply supported frequency does not change J0_c (the formula is continuous
/// there).
int TimoshenkoClampedEndCount(const TimoshenkoProperties<double>& p, double omega);

/// State (w, psi, M, Q) at x in [0, L] of the member vibrating at omega with end displacements
/// d = (w_a, psi_a, w_b, psi_b); Q = kGA (w' - psi) (= -V of the file comment). Series and
/// closed regimes: z(x) = exp(A x) z(0), z(0) from the end forces K d; scaled regime: the
/// decaying basis fitted to d (bounded at any frequency). Undefined at a clamped-clamped member
/// frequency, where the end displacements do not determine the field.
template <class T>
Vector4<T> TimoshenkoStateAt(const TimoshenkoProperties<T>& p, const T& omega, const Vector4<T>& d,
                             const T& x) {
  timoshenko_detail::CheckProperties(p, omega, "TimoshenkoStateAt");
  if (!(Value(x) >= 0.0 && Value(x) <= Value(p.L)))
    throw std::invalid_argument("TimoshenkoStateAt: x = " + std::to_string(Value(x)) +
                                ", expected a position in [0, L = " + std::to_string(Value(p.L)) +
                                "]");
  const T w2 = omega * omega, L2 = p.L * p.L;
  const T q = p.m * w2 * L2 * L2 / p.EI, rho = p.rI * w2 * L2 / p.EI, sigma = p.EI / (p.kGA * L2);
  const Matrix4<T> Z = timoshenko_detail::ReducedStateMatrixChained(q, rho, sigma, T(x / p.L));
  Vector4<T> dh;
  dh << d(0) / p.L, d(1), d(2) / p.L, d(3);
  const Vector4<T> z = Z * dh;
  Vector4<T> r;
  r << z(0) * p.L, z(1), z(2) * p.EI / p.L, -z(3) * p.EI / L2;
  return r;
}

/// The templates above instantiated once, in core/timoshenko_beam{,_dual}.cpp (core/scalars.hpp).
#define HOLZER_TIMOSHENKO_BEAM_INSTANCES(EXTERN, T)                                                \
  EXTERN template Matrix4<T> TimoshenkoDynamicStiffness(const TimoshenkoProperties<T>&, const T&); \
  EXTERN template Vector4<T> TimoshenkoStateAt(const TimoshenkoProperties<T>&, const T&,           \
                                               const Vector4<T>&, const T&);
HOLZER_EXTERN_INSTANCES(HOLZER_TIMOSHENKO_BEAM_INSTANCES)

}  // namespace holzer
