// Closed forms of an Euler-Bernoulli beam on a Winkler foundation under static point loads
// (Hetenyi's infinite and semi-infinite beams; seed 002 eqs. 18-21 are the decaying
// semi-infinite solutions in the Krylov basis of eq. 10).
//
// Governing equation (seed 002 eq. 1 for one uniform rail, eqs. 3-4):
//   EI w'''' + k w = q(x),   beta = (k / (4 EI))^(1/4)  [1/m]   (seed's alpha),
// 1/beta is the characteristic length.
//
// Sign convention (all of core/foundation; the one notation table for the foundation code):
//   x      position along the rail [m]
//   w      deflection [m], positive in the load direction (a wheel load P > 0 gives w > 0)
//   slope  dw/dx [-]
//   M      bending moment [N m] = -EI w'', positive sagging (positive under a load P > 0)
//   V      shear force [N] = dM/dx = -EI w''' (seed eq. 13's Q); across a point load P it jumps
//          by V(x_P+) - V(x_P-) = -P
//   p      foundation pressure [N/m] = k w (force per unit length of rail, on the rail)
//   P      point force [N], positive in the direction of positive w
//   C      point moment [N m], work-conjugate to the slope: C > 0 turns the beam towards
//          positive dw/dx (equivalent load q = -C delta'(x)); M jumps by +C across it
//
// Hetenyi's functions of xi = beta |x| >= 0:
//   A = e^-xi (cos xi + sin xi),  B = e^-xi sin xi,  C = e^-xi (cos xi - sin xi),
//   D = e^-xi cos xi,  with dA/dxi = -2B, dB/dxi = C, dC/dxi = -2D, dD/dxi = -A.
// The seed's Krylov functions B1..B4 (eq. 10) grow like e^(beta x); the decaying combinations
// its eqs. 18-21 keep are exactly D and B (the seed's printed (18) and (46) have several typos;
// nothing here is copied from them).
//
// Every function is templated on the scalar T (double or holzer::Dual). Branches use Value();
// all inputs of one call must carry derivative vectors of the same length.
#pragma once

#include <cmath>
#include <vector>

#include "core/scalars.hpp"

namespace holzer {

/// A uniform rail on a Winkler foundation: bending stiffness EI [N m^2] and foundation
/// modulus k [N/m^2] (force per unit length per unit deflection).
template <class T>
struct WinklerBeam {
  T EI;
  T k;
};

/// beta = (k / (4 EI))^(1/4) [1/m] (seed 002 eqs. 3-4, their alpha).
template <class T>
T WinklerBeta(const WinklerBeam<T>& beam) {
  using std::sqrt;
  return sqrt(sqrt(beam.k / (4.0 * beam.EI)));
}

/// The static response at one point: w [m], slope [-], M [N m], V [N], p = k w [N/m].
template <class T>
struct RailResponse {
  T w;
  T slope;
  T moment;
  T shear;
  T pressure;

  RailResponse& operator+=(const RailResponse& o) {
    w = w + o.w;
    slope = slope + o.slope;
    moment = moment + o.moment;
    shear = shear + o.shear;
    pressure = pressure + o.pressure;
    return *this;
  }
};

/// A point force P [N] at x [m] (a wheel load).
template <class T>
struct WheelLoad {
  T x;
  T P;
};

/// Which one-sided limit is returned for V (and slope) exactly at a load: x -> x_P+ or x_P-.
enum class LimitSide { kRight, kLeft };

namespace detail {
/// Zero with the derivative layout of `like` (no empty-derivative Duals in sums).
template <class T>
T FoundationZero(const T& like) {
  return like * 0.0;
}
}  // namespace detail

/// Hetenyi's functions A, B, C, D of xi >= 0 (file comment).
template <class T>
struct Hetenyi {
  T A, B, C, D;
};

template <class T>
Hetenyi<T> HetenyiFunctions(const T& xi) {
  using std::cos;
  using std::exp;
  using std::sin;
  const T e = exp(-xi);
  const T c = e * cos(xi);
  const T s = e * sin(xi);
  return Hetenyi<T>{c + s, s, c - s, c};
}

/// Response of an infinite beam to a point force P at x = 0, at distance x from it
/// (Hetenyi):
///   w = P beta / (2k) A,  slope = -(P beta^2 / k) sgn(x) B,  M = P / (4 beta) C,
///   V = -(P / 2) sgn(x) D,  p = k w,   with A..D at beta |x|.
/// At x = 0, sgn is +1 for `side` kRight (the limit x -> 0+) and -1 for kLeft.
template <class T>
RailResponse<T> InfiniteBeamPointLoad(const WinklerBeam<T>& beam, const T& P, const T& x,
                                      LimitSide side = LimitSide::kRight) {
  const T beta = WinklerBeta(beam);
  const double xv = Value(x);
  const bool right = xv > 0.0 || (xv == 0.0 && side == LimitSide::kRight);
  const double s = right ? 1.0 : -1.0;
  const T xi = beta * x * s;
  const Hetenyi<T> h = HetenyiFunctions(xi);
  RailResponse<T> r;
  r.w = P * beta / (2.0 * beam.k) * h.A;
  r.slope = -s * P * beta * beta / beam.k * h.B;
  r.moment = P / (4.0 * beta) * h.C;
  r.shear = -0.5 * s * P * h.D;
  r.pressure = beam.k * r.w;
  return r;
}

/// Response of an infinite beam to a point moment C [N m] at x = 0 (sign in file comment), at
/// distance x: the limit of forces +P at x = a/2 and -P at -a/2 with P a = C, i.e. -C times the
/// x-derivative of the unit-force response:
///   w = (C beta^2 / k) sgn(x) B,  slope = (C beta^3 / k) C_h,  M = (C / 2) sgn(x) D,
///   V = -(C beta / 2) A,  p = k w.
template <class T>
RailResponse<T> InfiniteBeamPointMoment(const WinklerBeam<T>& beam, const T& C, const T& x,
                                        LimitSide side = LimitSide::kRight) {
  const T beta = WinklerBeta(beam);
  const double xv = Value(x);
  const bool right = xv > 0.0 || (xv == 0.0 && side == LimitSide::kRight);
  const double s = right ? 1.0 : -1.0;
  const T xi = beta * x * s;
  const Hetenyi<T> h = HetenyiFunctions(xi);
  const T b2k = beta * beta / beam.k;
  RailResponse<T> r;
  r.w = s * C * b2k * h.B;
  r.slope = C * b2k * beta * h.C;
  r.moment = 0.5 * s * C * h.D;
  r.shear = -0.5 * C * beta * h.A;
  r.pressure = beam.k * r.w;
  return r;
}

/// Response at x of an infinite uniform beam to a set of point forces (a wheel set or a train),
/// by superposition of InfiniteBeamPointLoad. `loads` must not be empty. At a load position
/// V and the slope are the right-hand limits.
template <class T>
RailResponse<T> InfiniteBeamResponse(const WinklerBeam<T>& beam,
                                     const std::vector<WheelLoad<T>>& loads, const T& x) {
  RailResponse<T> r = InfiniteBeamPointLoad(beam, loads.front().P, T(x - loads.front().x));
  for (std::size_t i = 1; i < loads.size(); ++i) {
    r += InfiniteBeamPointLoad(beam, loads[i].P, T(x - loads[i].x));
  }
  return r;
}

/// Response at x >= 0 of a semi-infinite beam occupying x >= 0 whose end x = 0 carries a
/// force F0 [N] (in the load direction) and a moment C0 [N m] (work-conjugate to the slope).
/// Virtual work on [0, inf) gives the end conditions M(0) = C0 and V(0) = -F0; the decaying
/// homogeneous solution w = e^-xi (c1 cos xi + c2 sin xi) = c1 D + c2 B (seed 002 eqs. 18-21)
/// then has c2 = 2 beta^2 C0 / k and c1 + c2 = 2 beta F0 / k:
///   w = (2 beta / k) (F0 D - beta C0 C_h),  slope = (2 beta^2 / k) (2 beta C0 D - F0 A),
///   M = C0 A - (F0 / beta) B,  V = -F0 C_h - 2 beta C0 B.
/// Hence w(0) = 2 beta F0 / k - 2 beta^2 C0 / k and slope(0) = -2 beta^2 F0 / k + 4 beta^3 C0 / k.
template <class T>
RailResponse<T> SemiInfiniteBeamEndLoads(const WinklerBeam<T>& beam, const T& F0, const T& C0,
                                         const T& x) {
  const T beta = WinklerBeta(beam);
  const Hetenyi<T> h = HetenyiFunctions(T(beta * x));
  const T f = 2.0 * beta / beam.k;
  RailResponse<T> r;
  r.w = f * (F0 * h.D - beta * C0 * h.C);
  r.slope = f * beta * (2.0 * beta * C0 * h.D - F0 * h.A);
  r.moment = C0 * h.A - F0 / beta * h.B;
  r.shear = -F0 * h.C - 2.0 * beta * C0 * h.B;
  r.pressure = beam.k * r.w;
  return r;
}

/// Response at x >= 0 of a semi-infinite beam on x >= 0 with a free end at x = 0 and a point
/// force P at x = a >= 0. End conditioning: the infinite-beam solution of the load leaves a
/// moment M_inf(0) and shear V_inf(0) on the section x = 0 (left-hand limits, so a load at
/// a = 0 belongs to the beam); the end loads F0 = V_inf(0), C0 = -M_inf(0) of
/// SemiInfiniteBeamEndLoads cancel them, so the sum has M(0) = V(0) = 0. At a = 0 this is the
/// end-loaded beam with w(0) = 2 P beta / k.
template <class T>
RailResponse<T> SemiInfiniteBeamPointLoad(const WinklerBeam<T>& beam, const T& P, const T& a,
                                          const T& x) {
  const RailResponse<T> at_end = InfiniteBeamPointLoad(beam, P, T(-a), LimitSide::kLeft);
  RailResponse<T> r = InfiniteBeamPointLoad(beam, P, T(x - a));
  r += SemiInfiniteBeamEndLoads(beam, at_end.shear, T(-at_end.moment), x);
  return r;
}

/// Critical speed [m/s] of a constant load moving along an infinite Euler beam of mass m
/// [kg/m] per unit length on a Winkler foundation: v_cr = (4 k EI / m^2)^(1/4).
template <class T>
T CriticalSpeed(const WinklerBeam<T>& beam, const T& m) {
  using std::sqrt;
  return sqrt(sqrt(4.0 * beam.k * beam.EI / (m * m)));
}

/// Steady-state deflection and moment of an infinite beam (mass m [kg/m]) on a Winkler
/// foundation under a constant force P moving at speed v < v_cr, at zeta = x - v t from the
/// load. In the moving frame EI w'''' + m v^2 w'' + k w = P delta(zeta); with alpha = v / v_cr
/// the roots are beta (+-a +- i b), a = sqrt(1 - alpha^2), b = sqrt(1 + alpha^2), and the even
/// decaying solution with w'(0) = 0 and the shear jump P is
///   w = P beta / (2 k a) e^-(a u) (cos b u + (a / b) sin b u),   u = beta |zeta|,
/// and slope, M = -EI w'', V = -EI w''' by differentiating that form (so M(0) = P / (4 beta a)).
/// w(0) = P beta / (2 k sqrt(1 - alpha^2)): the dynamic amplification is 1 / sqrt(1 - alpha^2).
/// Requires v < v_cr. At zeta = 0 slope and V are the limits zeta -> 0+.
template <class T>
RailResponse<T> MovingLoadSteadyState(const WinklerBeam<T>& beam, const T& m, const T& P,
                                      const T& v, const T& zeta) {
  using std::cos;
  using std::exp;
  using std::sin;
  using std::sqrt;
  const T beta = WinklerBeta(beam);
  const T alpha = v / CriticalSpeed(beam, m);
  const T alpha2 = alpha * alpha;
  const T a = sqrt(1.0 - alpha2);
  const T b = sqrt(1.0 + alpha2);
  const double s = Value(zeta) >= 0.0 ? 1.0 : -1.0;
  const T u = beta * zeta * s;
  const T c1 = P * beta / (2.0 * beam.k * a);
  const T c2 = c1 * a / b;
  // w = e^-au (p cos bu + q sin bu); d/du maps (p, q) -> (-a p + b q, -b p - a q).
  const T e = exp(-a * u);
  const T cs = cos(b * u);
  const T sn = sin(b * u);
  const T p1 = -a * c1 + b * c2, q1 = -b * c1 - a * c2;  // first u-derivative (p1 = 0)
  const T p2 = -a * p1 + b * q1, q2 = -b * p1 - a * q1;  // second
  const T p3 = -a * p2 + b * q2, q3 = -b * p2 - a * q2;  // third
  RailResponse<T> r;
  r.w = e * (c1 * cs + c2 * sn);
  r.slope = s * beta * e * (p1 * cs + q1 * sn);
  r.moment = -beam.EI * beta * beta * e * (p2 * cs + q2 * sn);
  r.shear = -s * beam.EI * beta * beta * beta * e * (p3 * cs + q3 * sn);
  r.pressure = beam.k * r.w;
  return r;
}

/// Dynamic amplification of the steady-state deflection under a moving load,
/// w(0; v) / w(0; 0) = 1 / sqrt(1 - (v / v_cr)^2), for v < v_cr.
template <class T>
T MovingLoadAmplification(const WinklerBeam<T>& beam, const T& m, const T& v) {
  using std::sqrt;
  const T alpha = v / CriticalSpeed(beam, m);
  return 1.0 / sqrt(1.0 - alpha * alpha);
}

}  // namespace holzer
