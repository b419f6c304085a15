// Euler-Bernoulli member with an axial force and a Pasternak foundation, in planar bending:
// dynamic stiffness, field matrix, state inside the member, particular solution of a uniform
// load and the Wittrick-Williams clamped-end count. Scalar-generic (double, Dual, Dual1).
//
// Governing equation (harmonic amplitude w(x); own derivation, seed 001 eq. 1 for the preload,
// seed 002 for the foundation): EI w'''' - N w'' + (k - m omega^2) w = 0 with N = F0 + G, F0
// the axial preload (tension > 0) and G >= 0 the shear modulus of a Pasternak layer (force).
// Energy: Pi = 1/2 int (EI w''^2 + N w'^2 + (k - m omega^2) w^2) dx; its boundary terms give
// the end forces (V(0), -M(0), -V(L), M(L)) with M = EI w'' and the generalised shear
// V = EI w''' - N w', so K (their Hessian in the end displacements) is symmetric and equals
// the Euler member's at N = 0. State z = (w, theta, M, V):
//   z' = A z,  A = [0 1 0 0; 0 0 1/EI 0; 0 N 0 1; m omega^2 - k 0 0 0].
// Dimensionless (xi = x / L): w'''' - n w'' - q w = 0, q = (m omega^2 - k) L^4 / EI,
// n = N L^2 / EI; roots s^2 = p of p^2 - n p - q = 0, p = (n +- sqrt(n^2 + 4q)) / 2.
//
// Representations (each exact; chosen for conditioning, all entire in the parameters where
// two roots meet):
// - Series (max |s|^2 <= kAxialSeriesLimitS2): the Cauchy function phi (phi(0) = phi' = phi''
//   = 0, phi''' = 1) is an entire function of (q, n): phi = sum a_m xi^m / m!, a_3 = 1,
//   a_{m+4} = n a_{m+2} + q a_m. The field matrix is linear in phi..phi''' (AxialFieldMatrix)
//   and K follows from its blocks: exact and smooth at omega = 0, N = 0, the foundation
//   cut-off and where the roots turn complex.
// - Separated pairs (n^2 + 4q >= n^2 / 2: two real roots p1, p2 of s^2, |p1 - p2| >= |n|/sqrt2):
//   per pair, decaying exponentials e^{-r xi}, e^{-r (1 - xi)} (r = sqrt p > 1), or
//   C_p = cosh(sqrt(p) xi), S_p = sinh(sqrt(p) xi) / sqrt(p), entire in p (cos, sin / b for
//   p = -b^2 < 0; series near p = 0).
// - Coupled pairs (q < -n^2 / 8, which contains every complex root s = +-a +- i b): with
//   pa = a^2 = (sqrt(-q) + n/2) / 2, pb = -b^2 = (n/2 - sqrt(-q)) / 2 (either may change sign:
//   b^2 < 0 is two real roots a +- |b|, a^2 < 0 two trigonometric ones), the solutions are the
//   products {C_pa, S_pa} x {C_pb, S_pb}, or for a > 1 the scaled e^{-a xi} {C_pb, S_pb}(xi),
//   e^{-a (1 - xi)} {C_pb, S_pb}(1 - xi): entire in b^2 across the real/complex transition.
// K = Bf Bd^-1 with Bd the end displacements and Bf the end forces of the four functions: every
// function is bounded by a few units on [0, 1], so nothing overflows at any argument.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include "core/euler_beam.hpp"
#include "core/scalars.hpp"

namespace holzer {

/// Largest max |s|^2 (dimensionless, s L) summed as the Cauchy series: max |s| <= 2.
inline constexpr double kAxialSeriesLimitS2 = 4.0;

/// N = F0 + G, the coefficient of -w'' (tension-like: preload plus Pasternak shear modulus).
template <class T>
T AxialForce(const BeamProperties<T>& p) {
  return p.F0 + p.G;
}

namespace axial_detail {

inline bool IsNonZero(double x) { return x != 0.0; }
template <class D>
bool IsNonZero(const Eigen::AutoDiffScalar<D>& x) {
  if (x.value() != 0.0) return true;
  for (Eigen::Index i = 0; i < x.derivatives().size(); ++i)
    if (x.derivatives()(i) != 0.0) return true;
  return false;
}

/// Largest |s^2| over the roots of p^2 - n p - q = 0 (bounds |s| for the series).
inline double MaxRootSquared(double q, double n) {
  const double disc = n * n + 4.0 * q;
  return disc >= 0.0 ? 0.5 * (std::abs(n) + std::sqrt(disc)) : std::sqrt(-q);
}

inline constexpr int kCauchyTerms = 27;  // odd a_m, m = 3..55: 2.5^55 / 52! < 1e-45

/// 1 / m! for m = 0..64, in the precision R of the scalar it scales (long double for the
/// extended-precision quotient of NetworkOperator::StrainFormQuotient, double otherwise).
template <class R>
struct InverseFactorials {
  R v[65];
  constexpr InverseFactorials() : v{} {
    R f = 1.0;
    for (int m = 0; m <= 64; ++m) {
      if (m > 0) f *= m;
      v[m] = R(1.0) / f;
    }
  }
};
inline constexpr InverseFactorials<double> kInverseFactorial{};
inline constexpr InverseFactorials<long double> kInverseFactorialLong{};
/// The table for scalar T.
template <class T>
constexpr const auto& InverseFactorialsOf() {
  if constexpr (std::is_same_v<T, long double>)
    return kInverseFactorialLong;
  else
    return kInverseFactorial;
}

/// The Cauchy function at xi = 1 by its series: phi[-1] = int_0^1 phi, phi[k] = phi^(k)(1),
/// k = 0..3, stored as c[0..4] = (Phi, phi, phi', phi'', phi''').
template <class T>
std::array<T, 5> CauchySeries(const T& q, const T& n) {
  std::array<T, 5> c;
  for (T& v : c) v = T(0.0);
  T a_prev(0.0), a(1.0);  // a_{m-2}, a_m for m = 3 (a_1 = 0)
  for (int j = 0; j < kCauchyTerms; ++j) {
    const int m = 2 * j + 3;
    c[0] += a * InverseFactorialsOf<T>().v[m + 1];
    for (int k = 0; k < 4; ++k) c[k + 1] += a * InverseFactorialsOf<T>().v[m - k];
    const T next = n * a + q * a_prev;  // a_{m+2} = n a_m + q a_{m-2}
    a_prev = a;
    a = next;
  }
  return c;
}

/// C_p(t) = cosh(sqrt(p) t), S_p(t) = sinh(sqrt(p) t) / sqrt(p), entire in p (cos and
/// sin(b t) / b for p = -b^2); series where |p| t^2 <= 1.
template <class T>
void CoshSinhPair(const T& p, const T& t, T* C, T* S) {
  using std::cos;
  using std::cosh;
  using std::sin;
  using std::sinh;
  using std::sqrt;
  const T z = p * t * t;
  if (std::abs(Value(z)) <= 1.0) {
    T c(0.0), s(0.0), term(1.0);  // term = z^k
    for (int k = 0; k < 15; ++k) {
      c += term * InverseFactorialsOf<T>().v[2 * k];
      s += term * InverseFactorialsOf<T>().v[2 * k + 1];
      term = term * z;
    }
    *C = c;
    *S = t * s;
  } else if (Value(p) > 0.0) {
    const T r = sqrt(p);
    *C = cosh(r * t);
    *S = sinh(r * t) / r;
  } else {
    const T r = sqrt(-p);
    *C = cos(r * t);
    *S = sin(r * t) / r;
  }
}

/// Value and first three derivatives in xi of a function.
template <class T>
using Jet = std::array<T, 4>;

template <class T>
Jet<T> Product(const Jet<T>& f, const Jet<T>& g) {
  return {f[0] * g[0], f[1] * g[0] + f[0] * g[1], f[2] * g[0] + 2.0 * f[1] * g[1] + f[0] * g[2],
          f[3] * g[0] + 3.0 * f[2] * g[1] + 3.0 * f[1] * g[2] + f[0] * g[3]};
}

/// Jets of C_p(t), S_p(t) with t = xi (mirror false) or t = 1 - xi (mirror true).
template <class T>
void CoshSinhJets(const T& p, const T& xi, bool mirror, Jet<T>* jc, Jet<T>* js) {
  T C, S;
  CoshSinhPair(p, mirror ? T(1.0 - xi) : xi, &C, &S);
  const double s = mirror ? -1.0 : 1.0;  // d/dxi = s d/dt
  *jc = {C, s * p * S, p * C, s * p * p * S};
  *js = {S, s * C, p * S, s * p * C};
}

/// Jet of e^{-r t}, t = xi or 1 - xi.
template <class T>
Jet<T> DecayJet(const T& r, const T& xi, bool mirror) {
  using std::exp;
  const T e = exp(-r * (mirror ? T(1.0 - xi) : xi));
  const T g = mirror ? T(r) : T(-r);  // d/dxi e^{-r t} = g e
  return {e, g * e, g * g * e, g * g * g * e};
}

/// Jets of e^{-a t} C_pb(t) and e^{-a t} S_pb(t) (a > 1, a^2 > pb): for pb > 1 (two real roots
/// a -+ c, c = sqrt(pb) < a) as combinations of e^{-(a - c) t} and e^{-(a + c) t}, which
/// never overflow; otherwise as products (C_pb, S_pb bounded by cosh 1).
template <class T>
void DampedJets(const T& a, const T& pb, const T& xi, bool mirror, Jet<T>* jc, Jet<T>* js) {
  using std::sqrt;
  if (Value(pb) > 1.0) {
    const T c = sqrt(pb);
    const Jet<T> slow = DecayJet(T(a - c), xi, mirror), fast = DecayJet(T(a + c), xi, mirror);
    for (int k = 0; k < 4; ++k) {
      (*jc)[k] = 0.5 * (slow[k] + fast[k]);
      (*js)[k] = (slow[k] - fast[k]) / (2.0 * c);
    }
    return;
  }
  Jet<T> c, s;
  CoshSinhJets(pb, xi, mirror, &c, &s);
  const Jet<T> e = DecayJet(a, xi, mirror);
  *jc = Product(e, c);
  *js = Product(e, s);
}

/// The four bounded solutions of w'''' - n w'' - q w = 0 chosen for (q, n) outside the series
/// range (see the file comment), as jets at xi.
template <class T>
std::array<Jet<T>, 4> BasisJets(const T& q, const T& n, const T& xi) {
  using std::sqrt;
  std::array<Jet<T>, 4> b;
  const double qv = Value(q), nv = Value(n);
  if (qv < -0.125 * nv * nv) {
    // Coupled pairs: +-a +- i b with a^2 = pa, b^2 = -pb.
    const T sq = sqrt(-q);
    const T pa = 0.5 * (sq + 0.5 * n), pb = 0.5 * (0.5 * n - sq);
    if (Value(pa) > 1.0) {
      const T a = sqrt(pa);
      DampedJets(a, pb, xi, false, &b[0], &b[1]);
      DampedJets(a, pb, xi, true, &b[2], &b[3]);
    } else {
      Jet<T> ca, sa, cb, sb;
      CoshSinhJets(pa, xi, false, &ca, &sa);
      CoshSinhJets(pb, xi, false, &cb, &sb);
      b = {Product(ca, cb), Product(ca, sb), Product(sa, cb), Product(sa, sb)};
    }
    return b;
  }
  // Separated pairs: p1 the root of larger magnitude (no cancellation), p2 = -q / p1.
  const T D = sqrt(n * n + 4.0 * q);
  const T p1 = 0.5 * (nv >= 0.0 ? T(n + D) : T(n - D));
  const T p2 = -q / p1;
  int k = 0;
  for (const T* p : {&p1, &p2}) {
    if (Value(*p) > 1.0) {
      const T r = sqrt(*p);
      b[k++] = DecayJet(r, xi, false);
      b[k++] = DecayJet(r, xi, true);
    } else {
      CoshSinhJets(*p, xi, false, &b[k], &b[k + 1]);
      k += 2;
    }
  }
  return b;
}

/// The dimensionless field matrix (EI = 1, length 1) from the Cauchy function values
/// c = (Phi, phi, phi', phi'', phi''') at 1 (derivation: w = (phi''' - n phi') w0 + phi'' th0
/// + phi' M0 + phi V0, then th = w', M = w'', V = w''' - n w' with phi'''' = n phi'' + q phi).
template <class T>
Matrix4<T> CauchyFieldMatrix(const std::array<T, 5>& c, const T& q, const T& n) {
  const T &f0 = c[1], &f1 = c[2], &f2 = c[3], &f3 = c[4];
  Matrix4<T> F;
  F << f3 - n * f1, f2, f1, f0,         //
      q * f0, f3, f2, f1,               //
      q * f1, n * f2 + q * f0, f3, f2,  //
      q * (f2 - n * f0), q * f1, q * f0, f3 - n * f1;
  return F;
}

/// Cauchy function values (Phi unused: 0) at 1 in closed form outside the series range:
/// separated pairs phi = (S_p1 - S_p2) / (p1 - p2) and derivatives; coupled pairs
/// phi = (C_a S_b - S_a C_b) / (2 (pa - pb)), phi' = S_a S_b / 2, phi'' = (C_a S_b + S_a C_b) / 2,
/// phi''' = C_a C_b + (pa + pb) S_a S_b / 2. Unscaled (cosh): for arguments up to ~700.
template <class T>
std::array<T, 5> CauchyClosedForm(const T& q, const T& n) {
  using std::sqrt;
  const double qv = Value(q), nv = Value(n);
  const T one(1.0);
  std::array<T, 5> c;
  c[0] = T(0.0);
  if (qv < -0.125 * nv * nv) {
    const T sq = sqrt(-q);
    const T pa = 0.5 * (sq + 0.5 * n), pb = 0.5 * (0.5 * n - sq);
    T Ca, Sa, Cb, Sb;
    CoshSinhPair(pa, one, &Ca, &Sa);
    CoshSinhPair(pb, one, &Cb, &Sb);
    c[1] = (Ca * Sb - Sa * Cb) / (2.0 * (pa - pb));
    c[2] = 0.5 * Sa * Sb;
    c[3] = 0.5 * (Ca * Sb + Sa * Cb);
    c[4] = Ca * Cb + 0.5 * (pa + pb) * Sa * Sb;
    return c;
  }
  const T D = sqrt(n * n + 4.0 * q);
  const T p1 = 0.5 * (nv >= 0.0 ? T(n + D) : T(n - D));
  const T p2 = -q / p1;
  T C1, S1, C2, S2;
  CoshSinhPair(p1, one, &C1, &S1);
  CoshSinhPair(p2, one, &C2, &S2);
  const T d = p1 - p2;
  c[1] = (S1 - S2) / d;
  c[2] = (C1 - C2) / d;
  c[3] = (p1 * S1 - p2 * S2) / d;
  c[4] = (p1 * C1 - p2 * C2) / d;
  return c;
}

/// Dimensionless dynamic stiffness coefficients (f1..f6 in the layout of DynamicStiffness) at
/// (q, n) on any scalar, without chaining.
template <class T>
StiffnessCoefficients<T> AxialCoefficientsDirect(const T& q, const T& n) {
  Matrix4<T> K;
  if (MaxRootSquared(Value(q), Value(n)) <= kAxialSeriesLimitS2) {
    // From the field-matrix blocks: s0 = F12^-1 (uL - F11 u0), sL = F21 u0 + F22 s0,
    // forces (V0, -M0) = P s0, (-VL, ML) = -P sL with P = [0 1; -1 0].
    const Matrix4<T> F = CauchyFieldMatrix(CauchySeries(q, n), q, n);
    using M2 = Eigen::Matrix<T, 2, 2>;
    const M2 F11 = F.template block<2, 2>(0, 0), F12 = F.template block<2, 2>(0, 2);
    const M2 F21 = F.template block<2, 2>(2, 0), F22 = F.template block<2, 2>(2, 2);
    const T det = F12(0, 0) * F12(1, 1) - F12(0, 1) * F12(1, 0);
    M2 inv;
    inv << F12(1, 1) / det, -F12(0, 1) / det, -F12(1, 0) / det, F12(0, 0) / det;
    M2 P;
    P << T(0.0), T(1.0), T(-1.0), T(0.0);
    const M2 G = inv * F11;
    K.template block<2, 2>(0, 0) = -(P * G);
    K.template block<2, 2>(0, 2) = P * inv;
    K.template block<2, 2>(2, 0) = -(P * (F21 - F22 * G));
    K.template block<2, 2>(2, 2) = -(P * (F22 * inv));
  } else {
    const std::array<Jet<T>, 4> b0 = BasisJets(q, n, T(0.0)), b1 = BasisJets(q, n, T(1.0));
    Matrix4<T> Bd, Bf;
    for (int j = 0; j < 4; ++j) {
      Bd.col(j) << b0[j][0], b0[j][1], b1[j][0], b1[j][1];
      Bf.col(j) << b0[j][3] - n * b0[j][1], -b0[j][2], -(b1[j][3] - n * b1[j][1]), b1[j][2];
    }
    // K = Bf Bd^-1, i.e. K^T = Bd^-T Bf^T.
    K = Bd.transpose().partialPivLu().solve(Bf.transpose()).transpose();
  }
  // The member is symmetric end for end: average the entries that are equal in exact
  // arithmetic, so K is exactly symmetric with the Euler layout.
  StiffnessCoefficients<T> f;
  f.f1 = 0.5 * (K(0, 0) + K(2, 2));
  f.f2 = 0.25 * (K(0, 1) + K(1, 0) - K(2, 3) - K(3, 2));
  f.f3 = 0.5 * (K(1, 1) + K(3, 3));
  f.f4 = -0.5 * (K(0, 2) + K(2, 0));
  f.f5 = 0.25 * (K(0, 3) + K(3, 0) - K(1, 2) - K(2, 1));
  f.f6 = 0.5 * (K(1, 3) + K(3, 1));
  return f;
}

}  // namespace axial_detail

/// Dimensionless coefficients f1..f6 (DynamicStiffnessCoefficients' layout) of the member with
/// q = (m omega^2 - k) L^4 / EI and n = N L^2 / EI, any regime. At (0, 0): (12, 6, 4, 12, 6, 2).
template <class T>
StiffnessCoefficients<T> AxialStiffnessCoefficients(const T& q, const T& n) {
  return axial_detail::AxialCoefficientsDirect(q, n);
}

/// Dual (any AutoDiffScalar) version: the coefficients depend on (q, n) only, so they are
/// differentiated with a two-direction fixed-size dual and chained, f + f_q dq + f_n dn.
template <class D>
StiffnessCoefficients<Eigen::AutoDiffScalar<D>> AxialStiffnessCoefficients(
    const Eigen::AutoDiffScalar<D>& q, const Eigen::AutoDiffScalar<D>& n) {
  using T = Eigen::AutoDiffScalar<D>;
  using Dual2 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 2, 1>>;
  const StiffnessCoefficients<Dual2> f =
      axial_detail::AxialCoefficientsDirect(Dual2(q.value(), 2, 0), Dual2(n.value(), 2, 1));
  // Chain on the derivative vectors (one of them may be empty: a constant).
  const D& gq = q.derivatives();
  const D& gn = n.derivatives();
  auto chain = [&](const Dual2& v) {
    D d = gq.size() > 0 ? D(gq * v.derivatives()(0)) : D(gn * v.derivatives()(1));
    if (gq.size() > 0 && gn.size() > 0) d += gn * v.derivatives()(1);
    return T(v.value(), d);
  };
  return {chain(f.f1), chain(f.f2), chain(f.f3), chain(f.f4), chain(f.f5), chain(f.f6)};
}

/// n = N L^2 / EI, the member's dimensionless axial parameter.
template <class T>
T AxialParameter(const BeamProperties<T>& p) {
  return AxialForce(p) * p.L * p.L / p.EI;
}

/// Dynamic stiffness of the member with axial force: end forces (V(0), -M(0), -V(L), M(L)),
/// V = EI w''' - N w', = K (w_a, theta_a, w_b, theta_b), the layout of DynamicStiffness.
/// K(0) at k = 0 is the classical beam-column (stability-function) stiffness.
template <class T>
Matrix4<T> AxialDynamicStiffness(const BeamProperties<T>& p, const T& omega) {
  return StiffnessFromCoefficients(
      AxialStiffnessCoefficients(BeamFrequencyParameter(p, omega), AxialParameter(p)), p.EI, p.L);
}

/// Field (transfer) matrix over x: z(x) = F z(0), z = (w, theta, M, V = EI w''' - N w').
/// F = D F^(q_x, n_x) D^-1 with D = diag(1, 1/x, EI/x^2, EI/x^3) and F^ the dimensionless
/// Cauchy-function matrix CauchyFieldMatrix (series, or closed forms in cosh: use for |s| x up
/// to ~700).
template <class T>
Matrix4<T> AxialFieldMatrix(const BeamProperties<T>& p, const T& omega, const T& x) {
  const T x2 = x * x;
  const T qx = (p.m * omega * omega - p.k) * x2 * x2 / p.EI;
  const T nx = AxialForce(p) * x2 / p.EI;
  const std::array<T, 5> c =
      axial_detail::MaxRootSquared(Value(qx), Value(nx)) <= kAxialSeriesLimitS2
          ? axial_detail::CauchySeries(qx, nx)
          : axial_detail::CauchyClosedForm(qx, nx);
  // D F^ D^-1 written out (no negative power of x: exact at x = 0), with q_x = b4 x^4,
  // n_x = (N / EI) x^2, mw2 = m omega^2 - k.
  const T mw2 = p.m * omega * omega - p.k, b4 = mw2 / p.EI, N = AxialForce(p);
  const T &f0 = c[1], &f1 = c[2], &f2 = c[3], &f3 = c[4];
  const T& EI = p.EI;
  const T x3 = x2 * x;
  Matrix4<T> F;
  F << f3 - nx * f1, x * f2, x2 * f1 / EI, x3 * f0 / EI,      //
      b4 * x3 * f0, f3, x * f2 / EI, x2 * f1 / EI,            //
      mw2 * x2 * f1, N * x * f2 + mw2 * x3 * f0, f3, x * f2,  //
      mw2 * x * (f2 - nx * f0), mw2 * x2 * f1, b4 * x3 * f0, f3 - nx * f1;
  return F;
}

/// State z = (w, theta, M, V) at x inside the member vibrating at omega with end
/// displacements d = (w_a, theta_a, w_b, theta_b). In the series range z(x) = F(x) z(0) with
/// z(0) from the end forces K d; beyond, the four bounded solutions of BasisJets fitted to d.
/// Undefined at a clamped-clamped member frequency.
template <class T>
Vector4<T> AxialBeamStateAt(const BeamProperties<T>& p, const T& omega, const Vector4<T>& d,
                            const T& x) {
  const T q = BeamFrequencyParameter(p, omega), n = AxialParameter(p);
  if (axial_detail::MaxRootSquared(Value(q), Value(n)) <= kAxialSeriesLimitS2) {
    const Vector4<T> forces = AxialDynamicStiffness(p, omega) * d;
    Vector4<T> z0;
    z0 << d(0), d(1), -forces(1), forces(0);
    return AxialFieldMatrix(p, omega, x) * z0;
  }
  const T& L = p.L;
  const auto b0 = axial_detail::BasisJets(q, n, T(0.0)), b1 = axial_detail::BasisJets(q, n, T(1.0));
  Matrix4<T> Bd;
  for (int j = 0; j < 4; ++j) Bd.col(j) << b0[j][0], b0[j][1], b1[j][0], b1[j][1];
  Vector4<T> dh;
  dh << d(0), L * d(1), d(2), L * d(3);
  const Vector4<T> c = Bd.partialPivLu().solve(dh);
  const auto bx = axial_detail::BasisJets(q, n, T(x / L));
  axial_detail::Jet<T> w;
  for (T& v : w) v = T(0.0);
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < 4; ++k) w[k] += c(j) * bx[j][k];
  const T L2 = L * L;
  Vector4<T> z;
  z << w[0], w[1] / L, p.EI * w[2] / L2, p.EI * (w[3] - n * w[1]) / (L2 * L);
  return z;
}

/// Particular solution under a uniform load q (force per length, +w) with zero state at
/// x = 0: w_p = (q x^4 / EI) Phi(1), Phi = int phi of the Cauchy function at (q_x, n_x)
/// (Phi'''' - n Phi'' - q_x Phi = 1 since phi''' - n phi' - q_x Phi is constant = 1). Then
/// theta = q x^3 phi / EI, M = q x^2 phi', V = q x (phi'' - n_x phi). For static k = 0,
/// N != 0 it is (q / N^2) EI (cosh(sqrt(N/EI) x) - 1) - q x^2 / (2N); for k > 0 it differs
/// from the constant q / (k - m omega^2) by a homogeneous solution. Series: for pieces in the
/// series range (the response splits members to |s| L <= 2.5).
template <class T>
Vector4<T> AxialParticularState(const BeamProperties<T>& beam, const T& omega, const T& q,
                                const T& x) {
  const T x2 = x * x;
  const T qx = (beam.m * omega * omega - beam.k) * x2 * x2 / beam.EI;
  const T nx = AxialForce(beam) * x2 / beam.EI;
  const std::array<T, 5> c = axial_detail::CauchySeries(qx, nx);
  Vector4<T> z;
  z << q / beam.EI * x2 * x2 * c[0], q / beam.EI * x2 * x * c[1], q * x2 * c[2],
      q * x * (c[3] - nx * c[1]);
  return z;
}

/// Lower bound on the first clamped-clamped eigenvalue q_1(n) (Rayleigh quotient
/// int w''^2 + n int w'^2 over int w^2 with int w''^2 >= 4.7300407^4 int w^2, int w'^2 >=
/// pi^2 int w^2, int w'^2 <= int w''^2 / (4 pi^2), and int w'^2 <= |w| |w''| giving >= -n^2/4).
inline double ClampedEigenvalueLowerBound(double n) {
  constexpr double kQ1 = 500.5639017;  // 4.730040744862704^4, rounded down
  constexpr double kPi2 = M_PI * M_PI;
  if (n >= 0.0) return kQ1 + kPi2 * n;
  const double by_buckling = n > -4.0 * kPi2 ? kQ1 * (1.0 + n / (4.0 * kPi2)) : -1e300;
  return std::max(by_buckling, -0.25 * n * n);
}

/// Wittrick-Williams count J0 of the member: clamped-clamped eigenvalues q_j(n) < q, i.e.
/// natural frequencies (omega_j^2 of either sign) strictly below omega.
/// Derivation (Wittrick-Williams on the member's own halves): the clamped-clamped member is
/// two halves (q/16, n/4) joined at the middle node, whose stiffness is
/// K_bb + K_aa = EI/h^3 diag(2 f1, 2 f3 h^2) of the half, so
///   J0(q, n) = 2 J0(q/16, n/4) + [f1 < 0] + [f3 < 0]  (coefficients of the half),
/// recursed until q lies below ClampedEigenvalueLowerBound (J0 = 0 there). Exact for every
/// sign of N and k (tension, compression beyond buckling, below the cut-off).
int AxialClampedEndCount(const BeamProperties<double>& p, double omega);

/// Largest |s| L over the member's characteristic roots at omega (beta L for N = 0): the
/// wavenumber that decides subdivision and series ranges.
double AxialWavenumberLength(const BeamProperties<double>& p, double omega);

/// True when the member carries an axial force (N = F0 + G nonzero, or with a nonzero
/// derivative): the members of this header replace the Euler ones.
template <class T>
bool HasAxialForce(const BeamProperties<T>& p) {
  return axial_detail::IsNonZero(T(p.F0 + p.G));
}

/// The entry points above instantiated once (core/axial_beam.cpp, on Dual
/// core/euler_beam_dual.cpp). The coefficients on double are called by every member count.
#define HOLZER_AXIAL_BEAM_INSTANCES(EXTERN, T)                                                  \
  EXTERN template StiffnessCoefficients<T> AxialStiffnessCoefficients(const T&, const T&);      \
  EXTERN template Matrix4<T> AxialDynamicStiffness(const BeamProperties<T>&, const T&);         \
  EXTERN template Matrix4<T> AxialFieldMatrix(const BeamProperties<T>&, const T&, const T&);    \
  EXTERN template Vector4<T> AxialBeamStateAt(const BeamProperties<T>&, const T&,               \
                                              const Vector4<T>&, const T&);                     \
  EXTERN template Vector4<T> AxialParticularState(const BeamProperties<T>&, const T&, const T&, \
                                                  const T&);
HOLZER_EXTERN_INSTANCES(HOLZER_AXIAL_BEAM_INSTANCES)

}  // namespace holzer
