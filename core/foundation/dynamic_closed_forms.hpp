// Dynamic closed forms of an infinite Euler-Bernoulli beam on a Winkler foundation: the
// harmonic point load in every regime (below the cut-off sqrt(k / m): decaying; above it: one
// decaying and one outgoing wave) and the steadily moving load with viscous foundation damping.
// Sign convention of core/foundation/winkler_closed_forms.hpp: w positive in the load
// direction, M = -EI w'' (sagging), V = -EI w''', p = k w. Double precision (complex roots).
//
// Harmonic load P cos(omega t) at x = 0 (own derivation). The amplitude w(x) (w(x, t) =
// Re(w e^(i omega t))) is even in x; for s = |x| it is c1 e^(r1 s) + c2 e^(r2 s) with the two
// roots of r^4 = b4 = (m omega^2 - k) / EI kept by core/semi_infinite.hpp ((1) decay below
// the cut-off, (2) decay and radiation above). w'(0+) = 0 and EI w'''(0+) = P / 2 (the shear
// jump of the load, half to each side) give
//   c1 = P / (2 EI r1 (r1^2 - r2^2)),  c2 = -P / (2 EI r2 (r1^2 - r2^2)).                (1)
// Below the cut-off this is Hetenyi's beam with k replaced by k - m omega^2; above it
// w = -P / (4 EI kappa^3) (e^(-kappa s) + i e^(-i kappa s)).
//
// Moving load (own derivation). EI w'''' + m w_tt + c w_t + k w = P delta(x - v t), c = 2 xi
// sqrt(k m) (xi: damping ratio of the foundation's mass-spring), in the moving frame
// zeta = x - v t: EI w'''' + m v^2 w'' - c v w' + k w = P delta(zeta). With u = beta zeta,
// beta^4 = k / (4 EI), alpha = v / v_cr, v_cr = (4 k EI / m^2)^(1/4) and w = (P beta / (2 k)) W:
//   W'''' + 4 alpha^2 W'' - 8 xi alpha W' + 4 W = 8 delta(u),                             (2)
// (m v^2 beta^2 = alpha^2 k and c v beta = 2 xi alpha k). The bounded solution is the sum of
// residues over the roots of p(r) = r^4 + 4 alpha^2 r^2 - 8 xi alpha r + 4:
//   W(u) = 8 sum_{Re r < 0} e^(r u) / p'(r)  (u > 0),  W(u) = -8 sum_{Re r > 0} e^(r u) / p'(r)
//   (u < 0).                                                                              (3)
// For xi alpha > 0, p has no root on the imaginary axis (Im p(i y) = -8 xi alpha y, and
// p(0) = 4), so two roots lie on each side at every speed: a steady state exists above v_cr
// too. Undamped (xi = 0), alpha < 1 gives the closed form MovingLoadSteadyState; at
// alpha >= 1 all four roots are imaginary (undamped waves, no decaying steady state: the
// limit xi -> 0+ of (3) has waves ahead of and behind the load; at alpha = 1 exactly it
// grows without bound), and the functions below reject it.
//
// Derivatives of the damped amplification (own derivation). Normalised, the amplification is
// A(alpha, xi) = max_u W(u) = W(u*), W(u) = Re sum_side w_j e^(r_j u), w_j = +-8 / p'(r_j);
// W is C^2 (only its third derivative jumps at the load), so W'(u*) = 0 and along
// theta = alpha or xi
//   dA/dtheta = Re sum_side (dw_j + w_j u* dr_j) e^(r_j u*),                              (4)
// with the roots' and weights' derivatives from p(r_j) = 0:
//   dr_j = -p_theta(r_j) / p'(r_j),  dw_j = -w_j (p''(r_j) dr_j + p'_theta(r_j)) / p'(r_j),
//   p_alpha = 8 alpha r^2 - 8 xi r,  p_xi = -8 alpha r,  p'_alpha = 16 alpha r - 8 xi,
//   p'_xi = -8 alpha,  p'' = 12 r^2 + 8 alpha^2.                                          (5)
// Any parameter then follows by the chain rule through alpha = v / v_cr(k, EI, m) and xi (or
// xi = c / (2 sqrt(k m)) for a given damping c), on the scalar T.
#pragma once

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

#include "core/foundation/winkler_closed_forms.hpp"

namespace holzer {

/// Harmonic point force P cos(omega t) at x = 0 on an infinite beam (EI, m, k): complex
/// amplitudes of w, slope, M, V, p at x by eq. (1), any omega except the cut-off
/// m omega^2 = k (no bounded response). At x = 0 slope and V are the limits x -> 0+.
inline RailResponse<std::complex<double>> InfiniteBeamHarmonicPointLoad(double EI, double m,
                                                                        double k, double omega,
                                                                        double P, double x) {
  using C = std::complex<double>;
  const double b4 = (m * omega * omega - k) / EI;
  if (b4 == 0.0)
    throw std::invalid_argument(
        "InfiniteBeamHarmonicPointLoad: omega at the cut-off sqrt(k / m): no bounded response");
  C r1, r2;
  if (b4 > 0.0) {
    const double kappa = std::sqrt(std::sqrt(b4));
    r1 = C(-kappa, 0.0);
    r2 = C(0.0, -kappa);
  } else {
    const double beta = std::sqrt(std::sqrt(-0.25 * b4));
    r1 = C(-beta, beta);
    r2 = C(-beta, -beta);
  }
  const C c1 = P / (2.0 * EI * r1 * (r1 * r1 - r2 * r2));
  const C c2 = -P / (2.0 * EI * r2 * (r1 * r1 - r2 * r2));
  const double sg = x >= 0.0 ? 1.0 : -1.0;
  const double s = std::abs(x);
  const C e1 = c1 * std::exp(r1 * s), e2 = c2 * std::exp(r2 * s);
  RailResponse<C> out;
  out.w = e1 + e2;
  out.slope = sg * (r1 * e1 + r2 * e2);
  out.moment = -EI * (r1 * r1 * e1 + r2 * r2 * e2);
  out.shear = -sg * EI * (r1 * r1 * r1 * e1 + r2 * r2 * r2 * e2);
  out.pressure = k * out.w;
  return out;
}

/// The four roots of p(r) = r^4 + 4 alpha^2 r^2 - 8 xi alpha r + 4 (eq. (2)): eigenvalues of
/// the companion matrix, each polished by Newton's method.
inline std::array<std::complex<double>, 4> MovingLoadRoots(double alpha, double xi) {
  using C = std::complex<double>;
  const double a2 = 4.0 * alpha * alpha, a1 = -8.0 * xi * alpha, a0 = 4.0;
  Eigen::Matrix4d companion = Eigen::Matrix4d::Zero();
  companion(1, 0) = companion(2, 1) = companion(3, 2) = 1.0;
  companion(0, 3) = -a0;
  companion(1, 3) = -a1;
  companion(2, 3) = -a2;
  const Eigen::EigenSolver<Eigen::Matrix4d> solver(companion, false);
  std::array<C, 4> roots;
  for (int i = 0; i < 4; ++i) {
    C r = solver.eigenvalues()(i);
    for (int it = 0; it < 3; ++it) {
      const C p = ((r * r + a2) * r + a1) * r + a0;
      const C dp = (4.0 * r * r + 2.0 * a2) * r + a1;
      if (std::abs(dp) == 0.0) break;
      r -= p / dp;
    }
    roots[i] = r;
  }
  return roots;
}

/// The steady-state field of eq. (3) with its roots solved once: a constant force P moving at
/// speed v >= 0 along an infinite beam (EI, mass m per length) on a Winkler foundation k with
/// viscous damping c = 2 xi sqrt(k m) per length.
struct MovingLoadField {
  WinklerBeam<double> beam{1.0, 1.0};
  double alpha = 0.0, xi = 0.0, beta = 1.0, scale = 0.0;
  std::array<std::complex<double>, 4> roots{};
  std::array<std::complex<double>, 4> weights{};  ///< 8 / p'(r) (ahead) or -8 / p'(r) (behind)

  /// w, slope, M, V, p at zeta = x - v t from the load; at zeta = 0 slope and V are the limits
  /// zeta -> 0+.
  RailResponse<double> At(double zeta) const {
    using C = std::complex<double>;
    const double u = beta * zeta;
    const bool ahead = zeta >= 0.0;
    C d[4] = {0.0, 0.0, 0.0, 0.0};  // W and its first three u-derivatives
    for (int i = 0; i < 4; ++i) {
      if ((roots[i].real() < 0.0) != ahead) continue;
      C term = weights[i] * std::exp(roots[i] * u);
      for (int n = 0; n < 4; ++n, term *= roots[i]) d[n] += term;
    }
    RailResponse<double> out;
    out.w = scale * d[0].real();
    out.slope = scale * beta * d[1].real();
    out.moment = -beam.EI * scale * beta * beta * d[2].real();
    out.shear = -beam.EI * scale * beta * beta * beta * d[3].real();
    out.pressure = beam.k * out.w;
    return out;
  }
};

/// Solves eq. (3) for the load P at speed v with damping ratio xi. Requires xi >= 0, v >= 0,
/// and xi > 0 when v >= v_cr (std::invalid_argument otherwise: no decaying steady state).
inline MovingLoadField MakeMovingLoadField(const WinklerBeam<double>& beam, double m, double xi,
                                           double P, double v) {
  if (!(xi >= 0.0) || !(v >= 0.0))
    throw std::invalid_argument(
        "MovingLoadDampedSteadyState: expected xi >= 0 and v >= 0, got xi = " + std::to_string(xi) +
        ", v = " + std::to_string(v));
  MovingLoadField f;
  f.beam = beam;
  f.xi = xi;
  f.alpha = v / CriticalSpeed(beam, m);
  if (xi * f.alpha == 0.0 && f.alpha >= 1.0)
    throw std::invalid_argument(
        "MovingLoadDampedSteadyState: an undamped load at v >= v_cr has no decaying steady "
        "state (v / v_cr = " +
        std::to_string(f.alpha) + "): give xi > 0");
  f.beta = WinklerBeta(beam);
  f.scale = P * f.beta / (2.0 * beam.k);
  f.roots = MovingLoadRoots(f.alpha, xi);
  int left = 0;
  for (int i = 0; i < 4; ++i) {
    const std::complex<double> r = f.roots[i];
    const std::complex<double> dp =
        (4.0 * r * r + 8.0 * f.alpha * f.alpha) * r - 8.0 * xi * f.alpha;
    const bool decays_ahead = r.real() < 0.0;
    left += decays_ahead;
    f.weights[i] = (decays_ahead ? 8.0 : -8.0) / dp;
  }
  if (left != 2)
    throw std::invalid_argument("MovingLoadDampedSteadyState: roots not split 2 + 2 (v / v_cr = " +
                                std::to_string(f.alpha) + ", xi = " + std::to_string(xi) + ")");
  return f;
}

/// One point of the steady state (MakeMovingLoadField(...).At(zeta)).
inline RailResponse<double> MovingLoadDampedSteadyState(const WinklerBeam<double>& beam, double m,
                                                        double xi, double P, double v,
                                                        double zeta) {
  return MakeMovingLoadField(beam, m, xi, P, v).At(zeta);
}

/// Largest deflection of the steady state, max over zeta of w, and where it occurs.
struct MovingLoadPeak {
  double w = 0.0;
  double zeta = 0.0;
};

/// The peak of MovingLoadDampedSteadyState: a scan of u = beta zeta over [-40, 40] in steps of
/// 0.01 (the steady state decays over a few 1 / beta except near v_cr at small xi, where it
/// decays like e^(-c xi |u|)), then golden-section refinement on the bracketing steps.
inline MovingLoadPeak MovingLoadDampedPeak(const WinklerBeam<double>& beam, double m, double xi,
                                           double P, double v) {
  const MovingLoadField field = MakeMovingLoadField(beam, m, xi, P, v);
  const double beta = field.beta;
  auto w_at = [&](double u) { return field.At(u / beta).w; };
  constexpr double kSpan = 40.0, kStep = 0.01;
  double best_u = 0.0, best_w = w_at(0.0);
  for (double u = -kSpan; u <= kSpan; u += kStep) {
    const double w = w_at(u);
    if (w > best_w) best_w = w, best_u = u;
  }
  double lo = best_u - kStep, hi = best_u + kStep;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 60; ++it) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (w_at(a) > w_at(b))
      hi = b;
    else
      lo = a;
  }
  const double u = 0.5 * (lo + hi);
  const double w = w_at(u);
  if (w > best_w) return {w, u / beta};
  return {best_w, best_u / beta};
}

/// Dynamic amplification of the moving load: the steady state's peak deflection over the
/// static peak P beta / (2 k) (Hetenyi), at v / v_cr = alpha for damping ratio xi.
inline double MovingLoadDampedAmplification(const WinklerBeam<double>& beam, double m, double xi,
                                            double alpha) {
  const double v = alpha * CriticalSpeed(beam, m);
  const double beta = WinklerBeta(beam);
  return MovingLoadDampedPeak(beam, m, xi, 1.0, v).w / (beta / (2.0 * beam.k));
}

/// A(alpha, xi) of MovingLoadDampedAmplification with its partial derivatives, eqs. (4), (5),
/// and the peak's place u* = beta zeta* (polished by Newton's method on W'(u) = 0 from the
/// scan's peak). Same domain as MovingLoadDampedAmplification (std::invalid_argument outside).
struct MovingLoadAmplificationPartials {
  double amplification = 0.0;
  double d_alpha = 0.0;  ///< dA / d(v / v_cr) at fixed xi
  double d_xi = 0.0;     ///< dA / dxi at fixed v / v_cr
  double u_peak = 0.0;
};

inline MovingLoadAmplificationPartials MovingLoadDampedAmplificationPartials(double alpha,
                                                                             double xi) {
  using C = std::complex<double>;
  // A unit rail with beta = 1, v_cr = 1 and P beta / (2 k) = 1 / 2: W = 2 w, u = zeta.
  const WinklerBeam<double> unit{0.25, 1.0};
  const MovingLoadField field = MakeMovingLoadField(unit, 1.0, xi, 1.0, alpha);
  double u = MovingLoadDampedPeak(unit, 1.0, xi, 1.0, alpha).zeta;
  // The n-th derivative of W at u: Re sum_side w_j r_j^n e^(r_j u).
  auto derivative = [&](double at, int order) {
    C sum = 0.0;
    for (int j = 0; j < 4; ++j) {
      if ((field.roots[j].real() < 0.0) != (at >= 0.0)) continue;
      C term = field.weights[j] * std::exp(field.roots[j] * at);
      for (int n = 0; n < order; ++n) term *= field.roots[j];
      sum += term;
    }
    return sum.real();
  };
  for (int it = 0; it < 4; ++it) {
    const double w2 = derivative(u, 2);
    if (!(w2 < 0.0)) break;
    const double step = -derivative(u, 1) / w2;
    if (!(std::abs(step) < 0.01)) break;  // stay within the scan's bracket
    if ((u >= 0.0) != (u + step >= 0.0)) break;
    u += step;
  }
  MovingLoadAmplificationPartials out;
  out.u_peak = u;
  out.amplification = derivative(u, 0);
  C d_alpha = 0.0, d_xi = 0.0;
  for (int j = 0; j < 4; ++j) {
    const C r = field.roots[j], w = field.weights[j];
    if ((r.real() < 0.0) != (u >= 0.0)) continue;
    const C dp = (4.0 * r * r + 8.0 * alpha * alpha) * r - 8.0 * xi * alpha;
    const C ddp = 12.0 * r * r + 8.0 * alpha * alpha;
    const C e = std::exp(r * u);
    const C dr_alpha = -(8.0 * alpha * r * r - 8.0 * xi * r) / dp;  // (5)
    const C dr_xi = 8.0 * alpha * r / dp;
    const C dw_alpha = -w * (ddp * dr_alpha + 16.0 * alpha * r - 8.0 * xi) / dp;
    const C dw_xi = -w * (ddp * dr_xi - 8.0 * alpha) / dp;
    d_alpha += (dw_alpha + w * u * dr_alpha) * e;  // (4)
    d_xi += (dw_xi + w * u * dr_xi) * e;
  }
  out.d_alpha = d_alpha.real();
  out.d_xi = d_xi.real();
  return out;
}

/// Dynamic amplification (peak steady-state deflection over the static peak) of a load moving
/// at speed v along the rail (EI, k), mass m, foundation damping ratio xi, on the scalar T:
/// with T = Dual seeded in v, k, EI, m, xi (or in a damping c through xi = c / (2 sqrt(k m)))
/// the derivatives are exact, eqs. (4), (5) chained through alpha = v / v_cr. The value is
/// MovingLoadDampedAmplification(beam, m, xi, v / v_cr).
template <class T>
T MovingLoadDampedAmplificationAtSpeed(const WinklerBeam<T>& beam, const T& m, const T& xi,
                                       const T& v) {
  const T alpha = v / CriticalSpeed(beam, m);
  const MovingLoadAmplificationPartials a =
      MovingLoadDampedAmplificationPartials(Value(alpha), Value(xi));
  // First-order chain rule on any scalar: the value, plus the derivatives of alpha and xi
  // weighted by the partials (for T = double both corrections are zero).
  return a.amplification + a.d_alpha * (alpha - Value(alpha)) + a.d_xi * (xi - Value(xi));
}

}  // namespace holzer
