// Seed 002's dynamic closed forms (core/foundation/dynamic_closed_forms.hpp): compiled once
// here instead of in every unit that includes the header (the quartic's eigensolver alone cost
// each of them about 6 s).
#include "core/foundation/dynamic_closed_forms.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

namespace holzer {

RailResponse<std::complex<double>> InfiniteBeamHarmonicPointLoad(double EI, double m, double k,
                                                                 double omega, double P, double x) {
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

std::array<std::complex<double>, 4> MovingLoadRoots(double alpha, double xi) {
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

MovingLoadField MakeMovingLoadField(const WinklerBeam<double>& beam, double m, double xi, double P,
                                    double v) {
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

RailResponse<double> MovingLoadDampedSteadyState(const WinklerBeam<double>& beam, double m,
                                                 double xi, double P, double v, double zeta) {
  return MakeMovingLoadField(beam, m, xi, P, v).At(zeta);
}

MovingLoadPeak MovingLoadDampedPeak(const WinklerBeam<double>& beam, double m, double xi, double P,
                                    double v) {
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

double MovingLoadDampedAmplification(const WinklerBeam<double>& beam, double m, double xi,
                                     double alpha) {
  const double v = alpha * CriticalSpeed(beam, m);
  const double beta = WinklerBeta(beam);
  return MovingLoadDampedPeak(beam, m, xi, 1.0, v).w / (beta / (2.0 * beam.k));
}

MovingLoadAmplificationPartials MovingLoadDampedAmplificationPartials(double alpha, double xi) {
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

}  // namespace holzer
