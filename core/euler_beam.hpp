// Euler-Bernoulli beam member in planar bending: field matrix, dynamic stiffness, clamped-end
// eigenvalue count and the displacement field inside the member. Scalar-generic (double, Dual).
//
// Notation (README, "Notation"): x along the member from end a (x = 0) to end b (x = L);
// w(x) lateral displacement, theta = w', M = EI w'', V = EI w''' (internal bending moment and
// shear with the sign of the derivatives), lambda = beta L with beta^4 = m omega^2 / EI, and
// q = lambda^4 = m omega^2 L^4 / EI. The state vector is z = (w, theta, M, V).
// Harmonic motion of EI w'''' + k w = -m w_tt (k: a Winkler foundation, 0 without) gives
// z' = A z with A = [0 1 0 0; 0 0 1/EI 0; 0 0 0 1; m omega^2 - k 0 0 0], so everything below
// depends on q = (m omega^2 - k) L^4 / EI: q > 0 above the foundation's cut-off frequency
// sqrt(k / m) (waves), q < 0 below it (decaying solutions), q = 0 at it.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>

#include "core/krylov.hpp"
#include "core/scalars.hpp"

namespace holzer {

template <class T>
using Matrix4 = Eigen::Matrix<T, 4, 4>;
template <class T>
using Vector4 = Eigen::Matrix<T, 4, 1>;

/// Properties of a uniform Euler-Bernoulli beam: length L, bending stiffness EI, mass per
/// length m and Winkler foundation modulus k (force per length per deflection; 0: none), in
/// any consistent unit system; axial preload F0 (force, tension > 0) and the shear modulus G
/// (force, >= 0) of a Pasternak foundation layer, which enter as N = F0 + G
/// (core/axial_beam.hpp; with N = 0 the functions here are the plain Euler member's).
template <class T>
struct BeamProperties {
  T L, EI, m;
  T k = T(0.0);
  T F0 = T(0.0);
  T G = T(0.0);
};

// The member with an axial force (core/axial_beam.hpp, included at the end of this file).
template <class T>
bool HasAxialForce(const BeamProperties<T>& p);
template <class T>
Matrix4<T> AxialDynamicStiffness(const BeamProperties<T>& p, const T& omega);
template <class T>
Matrix4<T> AxialFieldMatrix(const BeamProperties<T>& p, const T& omega, const T& x);
template <class T>
Vector4<T> AxialBeamStateAt(const BeamProperties<T>& p, const T& omega, const Vector4<T>& d,
                            const T& x);
int AxialClampedEndCount(const BeamProperties<double>& p, double omega);

/// q = (m omega^2 - k) L^4 / EI, the member's one frequency variable (lambda^4 for k = 0).
template <class T>
T BeamFrequencyParameter(const BeamProperties<T>& p, const T& omega) {
  const T L2 = p.L * p.L;
  return (p.m * omega * omega - p.k) * L2 * L2 / p.EI;
}

/// Field (transfer) matrix over length x of the beam: z(x) = F z(0) (seed 000 eq. 2.7,
/// derived anew in the state z = (w, theta, M, V) with Krylov functions; det F = 1).
/// Use for beta x up to a few hundred; beyond, cosh overflows (use DynamicStiffness).
template <class T>
Matrix4<T> FieldMatrix(const BeamProperties<T>& p, const T& omega, const T& x) {
  if (HasAxialForce(p)) return AxialFieldMatrix(p, omega, x);
  const T mw2 = p.m * omega * omega - p.k;  // EI beta^4
  const T b4 = mw2 / p.EI;                  // beta^4
  const T x2 = x * x;
  const T q = b4 * x2 * x2;
  const Krylov<T> k = KrylovFunctions(q);
  const T& EI = p.EI;
  Matrix4<T> F;
  F << k.S, x * k.Tr, x2 * k.Ur / EI, x2 * x * k.Vr / EI,      //
      b4 * x2 * x * k.Vr, k.S, x * k.Tr / EI, x2 * k.Ur / EI,  //
      mw2 * x2 * k.Ur, mw2 * x2 * x * k.Vr, k.S, x * k.Tr,     //
      mw2 * x * k.Tr, mw2 * x2 * k.Ur, b4 * x2 * x * k.Vr, k.S;
  return F;
}

/// The six distinct dimensionless coefficients of the beam dynamic stiffness; at omega = 0 they
/// are the static values (12, 6, 4, 12, 6, 2).
template <class T>
struct StiffnessCoefficients {
  T f1, f2, f3, f4, f5, f6;
};

/// Dimensionless dynamic-stiffness coefficients as functions of q = lambda^4 (any sign).
///   f1 = lambda^3 (cos sinh + sin cosh) / delta,  f2 = lambda^2 sin sinh / delta,
///   f3 = lambda (sin cosh - cos sinh) / delta,    f4 = lambda^3 (sin + sinh) / delta,
///   f5 = lambda^2 (cosh - cos) / delta,           f6 = lambda (sinh - sin) / delta,
/// delta = 1 - cos lambda cosh lambda. Below kKrylovSeriesLimit: Krylov series in q (exact and
/// smooth at q = 0). Above: numerator and denominator divided by cosh lambda, so only
/// sech = 2 e^-l / (1 + e^-2l) and tanh = (1 - e^-2l) / (1 + e^-2l) appear: no overflow and
/// no lost digits for lambda up to 1e4 and beyond.
template <class T>
StiffnessCoefficients<T> DynamicStiffnessCoefficients(const T& q) {
  using std::cos;
  using std::exp;
  using std::sin;
  using std::sqrt;
  StiffnessCoefficients<T> f;
  if (std::abs(Value(q)) <= kKrylovSeriesLimitQ) {
    const Krylov<T> k = KrylovFunctions(q);
    f.f1 = 2.0 * (k.S * k.Tr - q * k.Ur * k.Vr) / k.Dr;
    f.f2 = (k.Tr * k.Tr - q * k.Vr * k.Vr) / k.Dr;
    f.f3 = 2.0 * (k.Tr * k.Ur - k.S * k.Vr) / k.Dr;
    f.f4 = 2.0 * k.Tr / k.Dr;
    f.f5 = 2.0 * k.Ur / k.Dr;
    f.f6 = 2.0 * k.Vr / k.Dr;
    return f;
  }
  if (Value(q) < 0.0) {
    // Below the cut-off: the same Krylov expressions with every function scaled by e^-mu
    // (Dr by e^-2mu), so that products of two stay O(1) and the end-to-end terms f4..f6,
    // which carry one function, pick up the decay e^-mu.
    T e;
    const Krylov<T> k = ScaledKrylovBelowCutoff(q, &e);
    f.f1 = 2.0 * (k.S * k.Tr - q * k.Ur * k.Vr) / k.Dr;
    f.f2 = (k.Tr * k.Tr - q * k.Vr * k.Vr) / k.Dr;
    f.f3 = 2.0 * (k.Tr * k.Ur - k.S * k.Vr) / k.Dr;
    f.f4 = 2.0 * e * k.Tr / k.Dr;
    f.f5 = 2.0 * e * k.Ur / k.Dr;
    f.f6 = 2.0 * e * k.Vr / k.Dr;
    return f;
  }
  const T l = sqrt(sqrt(q));
  const T e = exp(-l);
  const T e2 = e * e;
  const T h = 2.0 * e / (1.0 + e2);     // sech lambda
  const T t = (1.0 - e2) / (1.0 + e2);  // tanh lambda
  const T c = cos(l), s = sin(l);
  const T d = h - c;  // delta / cosh
  const T l2 = l * l;
  f.f1 = l2 * l * (c * t + s) / d;
  f.f2 = l2 * s * t / d;
  f.f3 = l * (s - c * t) / d;
  f.f4 = l2 * l * (s * h + t) / d;
  f.f5 = l2 * (1.0 - c * h) / d;
  f.f6 = l * (t - s * h) / d;
  return f;
}

/// Dual version: the coefficients depend on q alone, so they are differentiated once in q with
/// a one-direction fixed-size dual and chained, f(q) + f'(q) dq, instead of carrying the whole
/// derivative vector through the series or the scaled closed forms.
/// (core/euler_beam_dual.cpp)
StiffnessCoefficients<Dual> DynamicStiffnessCoefficients(const Dual& q);

template <class T>
Matrix4<T> StiffnessFromCoefficients(const StiffnessCoefficients<T>& f, const T& EI, const T& L);

/// Dynamic stiffness of the beam, end forces = K (w_a, theta_a, w_b, theta_b), where the end
/// forces are the force and moment the nodes apply to the member, (V(0), -M(0), -V(L), M(L)).
/// Symmetric; K(0) is the classical static stiffness EI/L^3 [12 6L -12 6L; ...].

template <class T>
Matrix4<T> DynamicStiffness(const BeamProperties<T>& p, const T& omega) {
  if (HasAxialForce(p)) return AxialDynamicStiffness(p, omega);
  return StiffnessFromCoefficients(DynamicStiffnessCoefficients(BeamFrequencyParameter(p, omega)),
                                   p.EI, p.L);
}

/// The symmetric member matrix of the dimensionless coefficients f1..f6, EI/L^3 times
///   [f1, L f2, -f4, L f5;  L f2, L^2 f3, -L f5, L^2 f6;  -f4, -L f5, f1, -L f2;
///    L f5, L^2 f6, -L f2, L^2 f3]  (the layout of DynamicStiffness, shared by every member).
template <class T>
Matrix4<T> StiffnessFromCoefficients(const StiffnessCoefficients<T>& f, const T& EI, const T& L) {
  const T k3 = EI / (L * L * L);
  const T a = k3 * f.f1, b = k3 * L * f.f2, c = k3 * L * L * f.f3;
  const T d = k3 * f.f4, e = k3 * L * f.f5, g = k3 * L * L * f.f6;
  Matrix4<T> K;
  K << a, b, -d, e,   //
      b, c, -e, g,    //
      -d, -e, a, -b,  //
      e, g, -b, c;
  return K;
}

/// Wittrick-Williams clamped-end count J0 of the beam at omega: the number of natural
/// frequencies of the member with both ends clamped that lie strictly below omega,
///   J0 = j - (1 - (-1)^j sgn(1 - cos lambda cosh lambda)) / 2,  j = floor(lambda / pi).
inline int ClampedEndCount(const BeamProperties<double>& p, double omega) {
  if (HasAxialForce(p)) return AxialClampedEndCount(p, omega);
  const double q = BeamFrequencyParameter(p, omega);
  if (q <= 0.0) return 0;
  const double l = std::sqrt(std::sqrt(q));
  // Below the first clamped-clamped root (4.730) the count is 0; there sech - cos cancels.
  if (l < 4.0) return 0;
  const int j = static_cast<int>(std::floor(l / M_PI));
  // sgn(delta) = sgn(sech - cos); exact at the roots does not matter (measure zero).
  const double e = std::exp(-l);
  const double d = 2.0 * e / (1.0 + e * e) - std::cos(l);
  const int sign = d >= 0.0 ? 1 : -1;
  const int parity = (j % 2 == 0) ? 1 : -1;
  return j - (1 - parity * sign) / 2;
}

/// Displacement state z = (w, theta, M, V) at x inside the beam vibrating at omega with end
/// displacements d = (w_a, theta_a, w_b, theta_b).
/// lambda <= kKrylovSeriesLimit: z(x) = F(x) z(0), z(0) from the end forces K d.
/// Above: w = a1 cos bx + a2 sin bx + a3 e^{-bx} + a4 e^{-b(L-x)} fitted to d, which stays
/// well conditioned at any lambda (no growing exponentials). Undefined at a clamped-clamped
/// member frequency (delta = 0), where the end displacements do not determine the field.
template <class T>
Vector4<T> BeamStateAt(const BeamProperties<T>& p, const T& omega, const Vector4<T>& d,
                       const T& x) {
  using std::cos;
  using std::exp;
  using std::sin;
  using std::sqrt;
  if (HasAxialForce(p)) return AxialBeamStateAt(p, omega, d, x);
  const T q = BeamFrequencyParameter(p, omega);
  // Below the cut-off (q < 0) the field-matrix form serves any |q| up to cosh overflow
  // (|q|^(1/4) ~ 700): the solver's pieces have |q|^(1/4) <= 2.5.
  if (Value(q) <= kKrylovSeriesLimitQ) {
    const Vector4<T> forces = DynamicStiffness(p, omega) * d;
    Vector4<T> z0;
    z0 << d(0), d(1), -forces(1), forces(0);
    return FieldMatrix(p, omega, x) * z0;
  }
  const T l = sqrt(sqrt(q));
  const T b = l / p.L;
  const T el = exp(-l);
  const T c = cos(l), s = sin(l);
  Matrix4<T> B;
  B << T(1.0), T(0.0), T(1.0), el,  //
      T(0.0), b, -b, b * el,        //
      c, s, el, T(1.0),             //
      -b * s, b * c, -b * el, b;
  const Vector4<T> a = B.partialPivLu().solve(d);
  const T bx = b * x;
  const T cx = cos(bx), sx = sin(bx), e1 = exp(-bx), e2 = exp(-(l - bx));
  const T b2 = b * b;
  Vector4<T> z;
  z(0) = a(0) * cx + a(1) * sx + a(2) * e1 + a(3) * e2;
  z(1) = b * (-a(0) * sx + a(1) * cx - a(2) * e1 + a(3) * e2);
  z(2) = p.EI * b2 * (-a(0) * cx - a(1) * sx + a(2) * e1 + a(3) * e2);
  z(3) = p.EI * b2 * b * (a(0) * sx - a(1) * cx - a(2) * e1 + a(3) * e2);
  return z;
}

/// The entry points above instantiated once, in core/euler_beam.cpp and core/euler_beam_dual.cpp
/// (core/scalars.hpp); their helpers are instantiated there as they are used. Out of line, one
/// Dual member stiffness (bench_frequencies BM_StiffnessDual) costs 200 ns instead of 135 ns
/// inlined into its caller (n = 1; 310 instead of 230 ns at n = 16); the engine's gradients did
/// not change measurably.
#define HOLZER_EULER_BEAM_INSTANCES(EXTERN, T)                                                  \
  EXTERN template Matrix4<T> FieldMatrix(const BeamProperties<T>&, const T&, const T&);         \
  EXTERN template Matrix4<T> DynamicStiffness(const BeamProperties<T>&, const T&);              \
  EXTERN template Vector4<T> BeamStateAt(const BeamProperties<T>&, const T&, const Vector4<T>&, \
                                         const T&);
HOLZER_EXTERN_INSTANCES(HOLZER_EULER_BEAM_INSTANCES)

}  // namespace holzer

#include "core/axial_beam.hpp"  // IWYU pragma: export
