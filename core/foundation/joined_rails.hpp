// Two semi-infinite rails joined rigidly at x = 0 (seed 002 eqs. 27-38): rail 1 (EI1, k1) on
// x < 0, rail 2 (EI2, k2) on x > 0, continuity of w, w', M and V at the joint, point loads
// anywhere. Sign convention: core/foundation/winkler_closed_forms.hpp.
//
// Derivation (done here, not copied from the print).
//  (1) On each side the solution is the decaying homogeneous solution plus, for the loads on
//      that side, the infinite-beam solution of that side's rail (Hetenyi) as particular
//      solution. A load at x_P < 0 belongs to side 1, at x_P >= 0 to side 2.
//  (2) Decaying homogeneous solutions in terms of the joint values u = w(0), t = w'(0) of the
//      homogeneous part (xi = beta_i |x|, Hetenyi's A..D):
//        side 2 (x > 0):  w = u D + (u + t / beta2) B,
//        side 1 (x < 0):  w = u D + (u - t / beta1) B.
//      Their joint moment and shear (M = -EI w'', V = -EI w'''):
//        side 2:  M = 2 EI2 beta2^2 u + 2 EI2 beta2 t,   V = -4 EI2 beta2^3 u - 2 EI2 beta2^2 t,
//        side 1:  M = 2 EI1 beta1^2 u - 2 EI1 beta1 t,   V =  4 EI1 beta1^3 u - 2 EI1 beta1^2 t.
//      (For a free end loaded by F, C these are the seed's eqs. 21-26 with V = -F, M = C; the
//      printed eqs. 22-26 carry M(0)/(2 alpha) in the slope where the derivation gives
//      M(0)/alpha, which is what eq. 21 prints and what Hetenyi's end-moment rotation
//      4 beta^3 C / k requires.)
//  (3) Continuity of w and w' makes the total joint deflection W and slope Theta common:
//      u_i = W - w_pi, t_i = Theta - theta_pi, with (w_pi, theta_pi, M_pi, V_pi) the particular
//      solution of side i at x = 0 (the limit from side i; zero without loads on side i).
//  (4) Continuity of M and V gives two equations for (W, Theta):
//        a11 W + a12 Theta = M_p2 - M_p1 + 2 EI1 b1^2 w_p1 - 2 EI1 b1 th_p1
//                                          - 2 EI2 b2^2 w_p2 - 2 EI2 b2 th_p2,
//        a21 W + a22 Theta = V_p2 - V_p1 + 4 EI1 b1^3 w_p1 - 2 EI1 b1^2 th_p1
//                                          + 4 EI2 b2^3 w_p2 + 2 EI2 b2^2 th_p2,
//      a11 = 2 (EI1 b1^2 - EI2 b2^2), a12 = -2 (EI1 b1 + EI2 b2), a21 = 4 (EI1 b1^3 + EI2 b2^3),
//      a22 = -a11. With p = EI1 b1, q = EI2 b2 the determinant is
//        4 p^2 b1^2 + 4 q^2 b2^2 + 8 p q (b1^2 + b1 b2 + b2^2) > 0,
//      so the 2x2 system is solved in closed form (Cramer) on T.
// The seed instead keeps M(0), Q(0) of the joint as unknowns and imposes w, w' continuity
// (eqs. 27-30: its G11, G12, G22 are the flexibility coefficients 1/alpha^3, 1/alpha^2,
// 1/alpha summed over both sides); that is the flexibility form of the same 2x2 system. The
// seed writes one alpha for both rails in eqs. 3-4 (alpha^4 = K2 / 4 EI2) although EI differs;
// here beta1 and beta2 are each rail's own. Its eq. 28 and the printed (30)-(37) have sign and
// index inconsistencies (e.g. phi where q is defined in (36)-(37)); they are not used.
#pragma once

#include <vector>

#include "core/foundation/winkler_closed_forms.hpp"

namespace holzer {

/// Two semi-infinite rails on Winkler foundations joined rigidly at x = 0: rail 1 on x < 0,
/// rail 2 on x > 0 (EI [N m^2], k [N/m^2]).
template <class T>
struct JoinedRails {
  WinklerBeam<T> rail1;  ///< x < 0
  WinklerBeam<T> rail2;  ///< x > 0
};

/// The solved joint: joint values and the homogeneous data of each side (derivation above).
template <class T>
struct JoinedRailsSolution {
  JoinedRails<T> rails;
  std::vector<WheelLoad<T>> loads;
  RailResponse<T> joint;  ///< w, slope, M, V, p at x = 0 (p: k2 w). With a load at x = 0 the
                          ///< shear is that of the section just left of it (rail 1's limit)
  T u1, t1;               ///< homogeneous joint deflection and slope, side 1
  T u2, t2;               ///< the same, side 2
};

namespace detail {

/// Sum over the loads on one side of that side's infinite-beam response at x (`side`: the
/// one-sided limit for x at a load). Returns zeros shaped like `zero` when there are none.
template <class T>
RailResponse<T> ParticularResponse(const WinklerBeam<T>& beam,
                                   const std::vector<WheelLoad<T>>& loads, bool right_side,
                                   const T& x, LimitSide side, const T& zero) {
  RailResponse<T> r{zero, zero, zero, zero, zero};
  for (const WheelLoad<T>& l : loads) {
    const bool on_right = Value(l.x) >= 0.0;
    if (on_right != right_side) continue;
    r += InfiniteBeamPointLoad(beam, l.P, T(x - l.x), side);
  }
  return r;
}

/// Decaying homogeneous response of one side at x with joint data (u, t) (derivation (2)).
template <class T>
RailResponse<T> HomogeneousResponse(const WinklerBeam<T>& beam, const T& u, const T& t,
                                    bool right_side, const T& x) {
  const T beta = WinklerBeta(beam);
  const double s = right_side ? 1.0 : -1.0;  // d/dx = s d/d|x|
  const Hetenyi<T> h = HetenyiFunctions(T(s * beta * x));
  const T c1 = u;
  const T c2 = u + s * t / beta;
  const T EIb2 = beam.EI * beta * beta;
  RailResponse<T> r;
  r.w = c1 * h.D + c2 * h.B;
  r.slope = s * beta * (c2 * h.C - c1 * h.A);
  r.moment = 2.0 * EIb2 * (c2 * h.D - c1 * h.B);
  r.shear = -2.0 * s * EIb2 * beta * (c2 * h.A + c1 * h.C);
  r.pressure = beam.k * r.w;
  return r;
}

}  // namespace detail

/// Solves the joined rails under point loads (seed 002 eqs. 27-38; derivation in the file
/// comment). `loads` must not be empty; a load at x = 0 belongs to rail 2 (the result is
/// continuous in its position, so the assignment does not matter).
template <class T>
JoinedRailsSolution<T> SolveJoinedRails(const JoinedRails<T>& rails,
                                        const std::vector<WheelLoad<T>>& loads) {
  const T zero = detail::FoundationZero(loads.front().P);
  const WinklerBeam<T>& r1 = rails.rail1;
  const WinklerBeam<T>& r2 = rails.rail2;
  // A load at x = 0 sits inside side 2: side 2's particular solution is taken at the joint
  // as the limit from the left of that load (its shear jump belongs to side 2).
  const RailResponse<T> p1 =
      detail::ParticularResponse(r1, loads, false, zero, LimitSide::kRight, zero);
  const RailResponse<T> p2 =
      detail::ParticularResponse(r2, loads, true, zero, LimitSide::kLeft, zero);
  const T b1 = WinklerBeta(r1), b2 = WinklerBeta(r2);
  const T e1 = r1.EI * b1, e2 = r2.EI * b2;  // EI beta
  const T a11 = 2.0 * (e1 * b1 - e2 * b2);
  const T a12 = -2.0 * (e1 + e2);
  const T a21 = 4.0 * (e1 * b1 * b1 + e2 * b2 * b2);
  const T a22 = -a11;
  const T f1 = p2.moment - p1.moment + 2.0 * e1 * b1 * p1.w - 2.0 * e1 * p1.slope -
               2.0 * e2 * b2 * p2.w - 2.0 * e2 * p2.slope;
  const T f2 = p2.shear - p1.shear + 4.0 * e1 * b1 * b1 * p1.w - 2.0 * e1 * b1 * p1.slope +
               4.0 * e2 * b2 * b2 * p2.w + 2.0 * e2 * b2 * p2.slope;
  const T det = a11 * a22 - a12 * a21;
  const T W = (f1 * a22 - a12 * f2) / det;
  const T Theta = (a11 * f2 - a21 * f1) / det;
  JoinedRailsSolution<T> s{rails,    loads,           RailResponse<T>{}, W - p1.w, Theta - p1.slope,
                           W - p2.w, Theta - p2.slope};
  s.joint = p2;
  s.joint += detail::HomogeneousResponse(r2, s.u2, s.t2, true, zero);
  return s;
}

/// Response of the joined rails at x (rail 1 for x < 0, rail 2 for x >= 0). At a load position
/// V and the slope are right-hand limits; the joint itself is side 2's limit (equal to side 1's
/// by construction).
template <class T>
RailResponse<T> JoinedRailsResponse(const JoinedRailsSolution<T>& s, const T& x) {
  const T zero = detail::FoundationZero(s.loads.front().P);
  const bool right = Value(x) >= 0.0;
  const WinklerBeam<T>& beam = right ? s.rails.rail2 : s.rails.rail1;
  RailResponse<T> r = detail::ParticularResponse(beam, s.loads, right, x, LimitSide::kRight, zero);
  r += detail::HomogeneousResponse(beam, right ? s.u2 : s.u1, right ? s.t2 : s.t1, right, x);
  return r;
}

/// The joint values from side 1 (x -> 0-): equal to JoinedRailsSolution::joint up to rounding
/// for w, slope, M, V (continuity); the pressure is k1 w.
template <class T>
RailResponse<T> JointFromRail1(const JoinedRailsSolution<T>& s) {
  const T zero = detail::FoundationZero(s.loads.front().P);
  RailResponse<T> r =
      detail::ParticularResponse(s.rails.rail1, s.loads, false, zero, LimitSide::kRight, zero);
  r += detail::HomogeneousResponse(s.rails.rail1, s.u1, s.t1, false, zero);
  return r;
}

}  // namespace holzer
