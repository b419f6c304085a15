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
RailResponse<std::complex<double>> InfiniteBeamHarmonicPointLoad(double EI, double m, double k,
                                                                 double omega, double P, double x);

/// The four roots of p(r) = r^4 + 4 alpha^2 r^2 - 8 xi alpha r + 4 (eq. (2)): eigenvalues of
/// the companion matrix, each polished by Newton's method.
std::array<std::complex<double>, 4> MovingLoadRoots(double alpha, double xi);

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
MovingLoadField MakeMovingLoadField(const WinklerBeam<double>& beam, double m, double xi, double P,
                                    double v);

/// One point of the steady state (MakeMovingLoadField(...).At(zeta)).
RailResponse<double> MovingLoadDampedSteadyState(const WinklerBeam<double>& beam, double m,
                                                 double xi, double P, double v, double zeta);

/// Largest deflection of the steady state, max over zeta of w, and where it occurs.
struct MovingLoadPeak {
  double w = 0.0;
  double zeta = 0.0;
};

/// The peak of MovingLoadDampedSteadyState: a scan of u = beta zeta over [-40, 40] in steps of
/// 0.01 (the steady state decays over a few 1 / beta except near v_cr at small xi, where it
/// decays like e^(-c xi |u|)), then golden-section refinement on the bracketing steps.
MovingLoadPeak MovingLoadDampedPeak(const WinklerBeam<double>& beam, double m, double xi, double P,
                                    double v);

/// Dynamic amplification of the moving load: the steady state's peak deflection over the
/// static peak P beta / (2 k) (Hetenyi), at v / v_cr = alpha for damping ratio xi.
double MovingLoadDampedAmplification(const WinklerBeam<double>& beam, double m, double xi,
                                     double alpha);

/// A(alpha, xi) of MovingLoadDampedAmplification with its partial derivatives, eqs. (4), (5),
/// and the peak's place u* = beta zeta* (polished by Newton's method on W'(u) = 0 from the
/// scan's peak). Same domain as MovingLoadDampedAmplification (std::invalid_argument outside).
struct MovingLoadAmplificationPartials {
  double amplification = 0.0;
  double d_alpha = 0.0;  ///< dA / d(v / v_cr) at fixed xi
  double d_xi = 0.0;     ///< dA / dxi at fixed v / v_cr
  double u_peak = 0.0;
};

MovingLoadAmplificationPartials MovingLoadDampedAmplificationPartials(double alpha, double xi);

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
