// The small-parameter (perturbation) method for a rail with a small step at x = 0
// (seed 002 eqs. 49-53), to first and second order, and its error against the exact
// joined-rails solution (core/foundation/joined_rails.hpp). Sign convention:
// core/foundation/winkler_closed_forms.hpp.
//
// Base rail: EI, k on the whole line; G(u) is its unit-force deflection (Hetenyi), g(u) the
// full unit-force response (g.w = G, g.slope = G', g.moment = -EI G'', g.shear = -EI G'''),
// H the Heaviside step at x = 0 and w = w0 + eps w1 + eps^2 w2 + ...
//
// (a) Bending-stiffness step EI(x) = EI (1 + eps H(x)) (the problem of seed eqs. 27-38):
//       (EI (1 + eps H) w'')'' + k w = q.
//     Order eps^n (n >= 1):  EI wn'''' + k wn = (H m_{n-1})'',   m_j = -EI wj''
//     (the uniform rail under the load of the stiffness perturbation: a distributed couple
//     density -H m_{n-1}). Integrating G against it by parts twice (no boundary terms):
//       wn(x)     = int_0^inf G''(x - xi) m_{n-1}(xi) dxi = -(1/EI) int_0^inf g.moment(x-xi)
//       m_{n-1} wn'(x)    = -(1/EI) int_0^inf g.shear(x - xi) m_{n-1}(xi) dxi m_n(x)    = k
//       int_0^inf G(x - xi) m_{n-1}(xi) dxi - H(x) m_{n-1}(x)   (G'''' = (delta - kG)/EI)
//     The true bending moment is -EI (1 + eps H) w'', so its order-n coefficient is
//       Mn = m_n + H m_{n-1} = k int_0^inf G(x - xi) m_{n-1}(xi) dxi,  Vn = Mn' (kernel G').
// (b) Foundation step k(x) = k (1 + eps H(x)) (the seed's eq. 49, eps = (c21 - c22)/c22):
//       EI wn'''' + k wn = -k H w_{n-1}   (seed eq. 53, whose printed signs in eqs. 52-53 are
//       inconsistent: the perturbation load is -k H w_{n-1}, not +4 alpha^4 ... on the left),
//       wn = -k int_0^inf G(x - xi) w_{n-1}(xi) dxi, and slope, M, V with kernels g.slope,
//       g.moment, g.shear. The pressure of order n is k (wn + H w_{n-1}).
// The seed perturbs the foundation (b) although its exact solution (eqs. 27-38) treats a step
// of EI; both are provided. m_0 and w_0 are Hetenyi's closed forms; the order-1 source on
// xi > 0 is evaluated by one inner quadrature, so order 2 is a double integral.
//
// Quadrature: 10-point Gauss-Legendre on panels of at most kSmallParameterPanel / beta, split
// at x, at the joint and at every load position (kinks of the integrands), truncated at
// kSmallParameterReach / beta beyond the last of them (integrands decay like e^(-beta xi)).
// Cost: O(100) kernel evaluations per output at order 1, O(1e4..1e5) at order 2.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/foundation/joined_rails.hpp"
#include "core/quadrature.hpp"

namespace holzer {

/// Which property steps at x = 0 in the small-parameter method.
enum class StepKind {
  kBendingStiffness,   ///< EI on x < 0, EI (1 + eps) on x > 0
  kFoundationModulus,  ///< k on x < 0, k (1 + eps) on x > 0 (seed eq. 49)
};

/// Panel length of the small-parameter quadrature, in units of 1/beta.
inline constexpr double kSmallParameterPanel = 0.5;
/// Truncation of the small-parameter integrals beyond the last kink, in units of 1/beta
/// (e^-36 ~ 2e-16).
inline constexpr double kSmallParameterReach = 36.0;

/// The expansion coefficients at one point: response = order[0] + eps order[1] +
/// eps^2 order[2] (w, slope, M, V, p; seed eq. 50).
template <class T>
struct SmallParameterExpansion {
  std::array<RailResponse<T>, 3> order;

  /// The approximation of the given order (0, 1 or 2) at step size eps.
  RailResponse<T> Approximation(const T& eps, int up_to) const {
    RailResponse<T> r = order[0];
    T f = eps;
    for (int n = 1; n <= up_to; ++n) {
      const RailResponse<T>& c = order[n];
      r += RailResponse<T>{T(f * c.w), T(f * c.slope), T(f * c.moment), T(f * c.shear),
                           T(f * c.pressure)};
      f = f * eps;
    }
    return r;
  }
};

namespace detail {

/// Gauss-Legendre integral over [0, end] of f(xi) (returning std::array<T, N>) on panels of
/// at most `panel`, split at the cuts (values of T; those outside (0, end) are ignored).
template <std::size_t N, class T, class F>
std::array<T, N> IntegrateHalfLine(F&& f, std::vector<T> cuts, const T& end, double panel,
                                   const T& zero) {
  cuts.push_back(zero);
  cuts.push_back(end);
  std::sort(cuts.begin(), cuts.end(), [](const T& a, const T& b) { return Value(a) < Value(b); });
  std::array<T, N> sum;
  sum.fill(zero);
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double a = Value(cuts[i]), b = Value(cuts[i + 1]);
    if (a < 0.0 || b <= a || b > Value(end)) continue;
    const int n = std::max(1, static_cast<int>(std::ceil((b - a) / panel)));
    const T h = (cuts[i + 1] - cuts[i]) / static_cast<double>(n);
    for (int p = 0; p < n; ++p) {
      const T c = cuts[i] + (p + 0.5) * h;
      for (int j = 0; j < kGaussPoints; ++j) {
        const std::array<T, N> v = f(T(c + 0.5 * kGaussX[j] * h));
        for (std::size_t q = 0; q < N; ++q) sum[q] = sum[q] + 0.5 * kGaussW[j] * h * v[q];
      }
    }
  }
  return sum;
}

}  // namespace detail

/// Small-parameter expansion (orders 0, 1, 2) at x of the base rail `beam` with a step of
/// `kind` at x = 0 under point loads (not empty); derivation in the file comment (seed 002
/// eqs. 49-53). Compare with SolveJoinedRails for rails {beam, stepped beam}.
template <class T>
SmallParameterExpansion<T> SmallParameterResponse(const WinklerBeam<T>& beam,
                                                  const std::vector<WheelLoad<T>>& loads,
                                                  StepKind kind, const T& x) {
  const T zero = detail::FoundationZero(loads.front().P);
  const T beta = WinklerBeta(beam);
  const double panel = kSmallParameterPanel / Value(beta);
  std::vector<T> load_cuts;
  T last = zero;
  for (const WheelLoad<T>& l : loads) {
    load_cuts.push_back(l.x);
    if (Value(l.x) > Value(last)) last = l.x;
  }
  const bool ei_step = kind == StepKind::kBendingStiffness;
  auto unit = [&](const T& u) { return InfiniteBeamPointLoad(beam, T(1.0 + zero), u); };
  // Order-0 source on xi > 0: m_0 (EI step) or w_0 (k step).
  auto source0 = [&](const T& xi) {
    const RailResponse<T> r = InfiniteBeamResponse(beam, loads, xi);
    return ei_step ? r.moment : r.w;
  };
  // Order-1 source at xi > 0 from one inner integral of G against the order-0 source.
  auto source1 = [&](const T& xi) {
    std::vector<T> cuts = load_cuts;
    cuts.push_back(xi);
    const T end = (Value(xi) > Value(last) ? xi : last) + kSmallParameterReach / beta;
    const std::array<T, 1> I = detail::IntegrateHalfLine<1>(
        [&](const T& eta) { return std::array<T, 1>{T(unit(T(xi - eta)).w * source0(eta))}; }, cuts,
        end, panel, zero);
    return ei_step ? T(beam.k * I[0] - source0(xi)) : T(-beam.k * I[0]);
  };
  // Order-n coefficients at x from the order-(n-1) source.
  auto order = [&](const auto& source) {
    std::vector<T> cuts = load_cuts;
    cuts.push_back(x);
    const T end = (Value(x) > Value(last) ? x : last) + kSmallParameterReach / beta;
    const std::array<T, 4> I = detail::IntegrateHalfLine<4>(
        [&](const T& xi) {
          const RailResponse<T> g = unit(T(x - xi));
          const T s = source(xi);
          return std::array<T, 4>{T(g.w * s), T(g.slope * s), T(g.moment * s), T(g.shear * s)};
        },
        cuts, end, panel, zero);
    RailResponse<T> r;
    if (ei_step) {
      r.w = -I[2] / beam.EI;
      r.slope = -I[3] / beam.EI;
      r.moment = beam.k * I[0];
      r.shear = beam.k * I[1];
      r.pressure = beam.k * r.w;
    } else {
      r.w = -beam.k * I[0];
      r.slope = -beam.k * I[1];
      r.moment = -beam.k * I[2];
      r.shear = -beam.k * I[3];
      r.pressure = beam.k * r.w;
      if (Value(x) >= 0.0) r.pressure = r.pressure + beam.k * source(x);
    }
    return r;
  };
  SmallParameterExpansion<T> e;
  e.order[0] = InfiniteBeamResponse(beam, loads, x);
  e.order[1] = order(source0);
  e.order[2] = order(source1);
  return e;
}

/// Largest errors of the small-parameter approximations of orders 0, 1, 2 against the exact
/// joined-rails solution, over the points xs, for a step eps of `kind` (double only).
struct SmallParameterErrors {
  std::array<double, 3> w;       ///< max |w_approx - w_exact| [m]
  std::array<double, 3> moment;  ///< max |M_approx - M_exact| [N m]
};

/// The exact solution of the stepped rail (rail 1 = beam on x < 0, rail 2 stepped by eps).
inline JoinedRails<double> SteppedRails(const WinklerBeam<double>& beam, StepKind kind,
                                        double eps) {
  WinklerBeam<double> stepped = beam;
  if (kind == StepKind::kBendingStiffness) {
    stepped.EI *= 1.0 + eps;
  } else {
    stepped.k *= 1.0 + eps;
  }
  return JoinedRails<double>{beam, stepped};
}

/// Errors of the expansions `at` (evaluated at xs) against the exact joined solution.
inline SmallParameterErrors CompareSmallParameter(
    const WinklerBeam<double>& beam, const std::vector<WheelLoad<double>>& loads, StepKind kind,
    double eps, const std::vector<double>& xs,
    const std::vector<SmallParameterExpansion<double>>& at) {
  const JoinedRailsSolution<double> exact = SolveJoinedRails(SteppedRails(beam, kind, eps), loads);
  SmallParameterErrors e{};
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const RailResponse<double> r = JoinedRailsResponse(exact, xs[i]);
    for (int n = 0; n < 3; ++n) {
      const RailResponse<double> a = at[i].Approximation(eps, n);
      e.w[n] = std::max(e.w[n], std::abs(a.w - r.w));
      e.moment[n] = std::max(e.moment[n], std::abs(a.moment - r.moment));
    }
  }
  return e;
}

}  // namespace holzer
