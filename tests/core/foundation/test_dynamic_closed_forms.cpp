// Dynamic closed forms on a Winkler foundation: the harmonic point load on an infinite beam
// (every regime) and the damped moving load (core/foundation/dynamic_closed_forms.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "core/foundation/dynamic_closed_forms.hpp"
#include "core/foundation/winkler_closed_forms.hpp"
#include "core/scalars.hpp"
#include "tests/support/finite_difference.hpp"

namespace holzer {
namespace {

constexpr double kEI = 6.4e6, kK = 4e7, kM = 60.0, kP = 1e5;
const WinklerBeam<double> kRail{kEI, kK};

TEST(HarmonicPointLoad, BelowTheCutoffItIsHetenyiWithTheDynamicModulus) {
  for (double omega : {0.0, 400.0, 800.0}) {
    const WinklerBeam<double> eff{kEI, kK - kM * omega * omega};
    const double beta = WinklerBeta(eff);
    for (double x : {0.0, 0.3, -0.7, 2.0, -5.0}) {
      const auto h = InfiniteBeamHarmonicPointLoad(kEI, kM, kK, omega, kP, x);
      const RailResponse<double> ref = InfiniteBeamPointLoad(eff, kP, x);
      const double ws = kP * beta / (2 * eff.k);
      EXPECT_NEAR(std::abs(h.w - ref.w), 0.0, 1e-13 * ws) << x;
      EXPECT_NEAR(std::abs(h.slope - ref.slope), 0.0, 1e-13 * ws * beta) << x;
      EXPECT_NEAR(std::abs(h.moment - ref.moment), 0.0, 1e-13 * kP / beta) << x;
      EXPECT_NEAR(std::abs(h.shear - ref.shear), 0.0, 1e-13 * kP) << x;
      EXPECT_NEAR(std::abs(h.pressure - kK * ref.w), 0.0, 1e-13 * kK * ws) << x;
    }
  }
}

TEST(HarmonicPointLoad, AboveTheCutoffItSolvesTheBeamEquationWithTheShearJump) {
  // EI w'''' = (m omega^2 - k) w away from the load (checked on the moment: -EI w'''' =
  // d^2 M / dx^2 by central differences), continuity of w, slope, M at x = 0 and the jump
  // V(0+) - V(0-) = -P; the far field is one outgoing wave e^(-i kappa |x|).
  const double omega = 1500.0, b4 = (kM * omega * omega - kK) / kEI;
  const double kappa = std::pow(b4, 0.25);
  auto at = [&](double x) { return InfiniteBeamHarmonicPointLoad(kEI, kM, kK, omega, kP, x); };
  for (double x : {0.2, 0.9, -1.4}) {
    const double h = 1e-3;
    const std::complex<double> m2 =
        (at(x + h).moment - 2.0 * at(x).moment + at(x - h).moment) / (h * h);
    EXPECT_NEAR(std::abs(-m2 - kEI * b4 * at(x).w), 0.0, 1e-5 * std::abs(kEI * b4 * at(x).w)) << x;
    const std::complex<double> dw = (at(x + h).w - at(x - h).w) / (2 * h);
    EXPECT_NEAR(std::abs(dw - at(x).slope), 0.0, 1e-5 * std::abs(at(x).slope)) << x;
  }
  const double tiny = 1e-12;
  EXPECT_NEAR(std::abs(at(tiny).w - at(-tiny).w), 0.0, 1e-9 * std::abs(at(0).w));
  EXPECT_NEAR(std::abs(at(tiny).moment - at(-tiny).moment), 0.0, 1e-9 * kP / kappa);
  EXPECT_NEAR(std::abs(at(0.0).slope), 0.0, 1e-12 * std::abs(at(0).w) * kappa);
  EXPECT_NEAR(std::abs(at(tiny).shear - at(-tiny).shear + kP), 0.0, 1e-9 * kP);
  const std::complex<double> far = at(30.0 / kappa).w, next = at(31.0 / kappa).w;
  EXPECT_NEAR(std::abs(next / far - std::exp(std::complex<double>(0.0, -1.0))), 0.0, 1e-12);
}

TEST(MovingLoad, UndampedBelowTheCriticalSpeedIsTheClosedForm) {
  const double v_cr = CriticalSpeed(kRail, kM);
  for (double alpha : {0.0, 0.3, 0.7, 0.95}) {
    const double v = alpha * v_cr, beta = WinklerBeta(kRail);
    for (double zeta : {0.0, 0.4, -0.4, 1.5, -3.0}) {
      const RailResponse<double> d = MovingLoadDampedSteadyState(kRail, kM, 0.0, kP, v, zeta);
      const RailResponse<double> c = MovingLoadSteadyState(kRail, kM, kP, v, zeta);
      const double ws = kP * beta / (2 * kK) / std::sqrt(1 - alpha * alpha);
      EXPECT_NEAR(d.w, c.w, 1e-12 * ws) << alpha << " " << zeta;
      EXPECT_NEAR(d.slope, c.slope, 1e-12 * ws * beta) << alpha << " " << zeta;
      EXPECT_NEAR(d.moment, c.moment, 1e-12 * kP / beta / (1 - alpha * alpha)) << alpha;
      EXPECT_NEAR(d.shear, c.shear, 1e-12 * kP / (1 - alpha * alpha)) << alpha << " " << zeta;
    }
    EXPECT_NEAR(MovingLoadDampedAmplification(kRail, kM, 0.0, alpha),
                MovingLoadAmplification(kRail, kM, alpha * v_cr), 1e-12);
  }
}

TEST(MovingLoad, DampedSteadyStateSolvesTheMovingFrameEquation) {
  // EI w'''' + m v^2 w'' - c v w' + k w = 0 away from the load, written with M = -EI w'' and
  // V = -EI w''': -V' - (m v^2 / EI) M - c v slope + k w = 0, V' by central differences;
  // continuity of w, slope, M across the load and the jump V(0+) - V(0-) = -P; the foundation
  // and the damper carry the load: int k w = P (the damper's int c v w' vanishes).
  const double v_cr = CriticalSpeed(kRail, kM), beta = WinklerBeta(kRail);
  for (double alpha : {0.5, 1.0, 1.6})
    for (double xi : {0.05, 0.3}) {
      const double v = alpha * v_cr, c = 2 * xi * std::sqrt(kK * kM);
      const MovingLoadField f = MakeMovingLoadField(kRail, kM, xi, kP, v);
      const double ws = kP * beta / (2 * kK);
      for (double zeta : {0.7, -0.9, 2.0}) {
        const double h = 1e-4;
        const double dV = (f.At(zeta + h).shear - f.At(zeta - h).shear) / (2 * h);
        const RailResponse<double> r = f.At(zeta);
        const double residual = -dV - kM * v * v / kEI * r.moment - c * v * r.slope + kK * r.w;
        EXPECT_NEAR(residual, 0.0, 1e-6 * kK * ws) << alpha << " " << xi << " " << zeta;
      }
      const double t = 1e-12;
      EXPECT_NEAR(f.At(t).w, f.At(-t).w, 1e-9 * ws);
      EXPECT_NEAR(f.At(t).slope, f.At(-t).slope, 1e-9 * ws * beta);
      EXPECT_NEAR(f.At(t).moment, f.At(-t).moment, 1e-9 * kP / beta);
      EXPECT_NEAR(f.At(t).shear - f.At(-t).shear, -kP, 1e-9 * kP);
      // int k w over +-L (Simpson), L where the slowest root has decayed below 1e-14.
      double slowest = 1e300;
      for (const auto& r : f.roots) slowest = std::min(slowest, std::abs(r.real()));
      const double L = 33.0 / (slowest * beta);
      const int n = 200000;
      double sum = 0.0;
      for (int i = 0; i <= n; ++i) {
        const double wgt = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        sum += wgt * f.At(-L + 2 * L * i / n).pressure;
      }
      EXPECT_NEAR(sum * 2 * L / n / 3, kP, 1e-7 * kP) << alpha << " " << xi;
    }
}

TEST(MovingLoad, AmplificationIsOneAtRestAndDampingBoundsItAtTheCriticalSpeed) {
  for (double xi : {0.0, 0.1, 0.3})
    EXPECT_NEAR(MovingLoadDampedAmplification(kRail, kM, xi, 0.0), 1.0, 1e-12);
  // Undamped: 1 / sqrt(1 - alpha^2); damping lowers it; at v_cr it is finite with damping.
  EXPECT_GT(MovingLoadDampedAmplification(kRail, kM, 0.0, 0.9),
            MovingLoadDampedAmplification(kRail, kM, 0.1, 0.9));
  const double at_critical = MovingLoadDampedAmplification(kRail, kM, 0.1, 1.0);
  EXPECT_TRUE(std::isfinite(at_critical));
  EXPECT_GT(at_critical, MovingLoadDampedAmplification(kRail, kM, 0.3, 1.0));
  // With damping the peak lags behind the load.
  const MovingLoadPeak peak =
      MovingLoadDampedPeak(kRail, kM, 0.2, kP, 0.8 * CriticalSpeed(kRail, kM));
  EXPECT_LT(peak.zeta, 0.0);
  EXPECT_THROW(MovingLoadDampedSteadyState(kRail, kM, 0.0, kP, CriticalSpeed(kRail, kM), 0.0),
               std::invalid_argument);
  EXPECT_THROW(MovingLoadDampedSteadyState(kRail, kM, -0.1, kP, 1.0, 0.0), std::invalid_argument);
}

/// The amplification on Duals seeded in (v, k, EI, m, xi), as MovingLoadDampedAmplificationAtSpeed.
Dual SeededAmplification(double v, double k, double EI, double m, double xi) {
  const int n = 5;
  const WinklerBeam<Dual> rail{MakeVariable(EI, n, 2), MakeVariable(k, n, 1)};
  return MovingLoadDampedAmplificationAtSpeed(rail, MakeVariable(m, n, 3), MakeVariable(xi, n, 4),
                                              MakeVariable(v, n, 0));
}

TEST(MovingLoad, AmplificationDerivativesAreTheUndampedClosedFormsBelowVcr) {
  // Undamped, alpha < 1: A = 1 / sqrt(1 - alpha^2), alpha = v / v_cr, v_cr = (4 k EI / m^2)^(1/4),
  // dA/dalpha = alpha A^3: dA/dv = alpha A^3 / v_cr, dA/dk = dA/dEI = -alpha^2 A^3 / 4 (per
  // unit relative change), dA/dm = alpha^2 A^3 / (2 m); all four also against the templated
  // closed form MovingLoadAmplification on the same Duals.
  const double v_cr = CriticalSpeed(kRail, kM);
  for (double alpha : {0.2, 0.5, 0.8, 0.95}) {
    const Dual a = SeededAmplification(alpha * v_cr, kK, kEI, kM, 0.0);
    const int n = 5;
    const WinklerBeam<Dual> rail{MakeVariable(kEI, n, 2), MakeVariable(kK, n, 1)};
    const Dual ref =
        MovingLoadAmplification(rail, MakeVariable(kM, n, 3), MakeVariable(alpha * v_cr, n, 0));
    const double A = 1.0 / std::sqrt(1.0 - alpha * alpha), A3 = A * A * A;
    const Eigen::Vector4d closed(alpha * A3 / v_cr, -alpha * alpha * A3 / (4 * kK),
                                 -alpha * alpha * A3 / (4 * kEI), alpha * alpha * A3 / (2 * kM));
    EXPECT_NEAR(a.value(), A, 1e-13 * A) << alpha;
    for (int d = 0; d < 4; ++d) {
      EXPECT_NEAR(a.derivatives()(d), closed(d), 1e-13 * std::abs(closed(d))) << alpha << " " << d;
      EXPECT_NEAR(ref.derivatives()(d), closed(d), 1e-13 * std::abs(closed(d)))
          << alpha << " " << d;
    }
  }
}

TEST(MovingLoad, DampedAmplificationDerivativesAreCentralDifferences) {
  // Below, at and above v_cr, light to heavy damping; parameters (v, k, EI, m, xi), and the
  // damping given as c = 2 xi sqrt(k m) (xi then moves with k and m).
  const double v_cr = CriticalSpeed(kRail, kM);
  for (double xi : {0.05, 0.1, 0.3})
    for (double alpha : {0.3, 0.8, 1.0, 1.3, 2.0}) {
      const double v = alpha * v_cr;
      const Dual a = SeededAmplification(v, kK, kEI, kM, xi);
      auto amplification = [&](const Eigen::VectorXd& p) {
        return MovingLoadDampedAmplification({p(2), p(1)}, p(3), p(4),
                                             p(0) / CriticalSpeed<double>({p(2), p(1)}, p(3)));
      };
      Eigen::VectorXd p0(5);
      p0 << v, kK, kEI, kM, xi;
      EXPECT_NEAR(a.value(), amplification(p0), 1e-12 * a.value());
      const Eigen::VectorXd exact = a.derivatives();
      GradientCheck check = CheckGradient(amplification, p0, exact, 1e-7, 1e-9 * exact.norm());
      EXPECT_TRUE(check.ok) << "alpha " << alpha << " xi " << xi << "\n" << check.report;
      // Damping c at fixed value: xi = c / (2 sqrt(k m)) on Duals.
      const double c = 2 * xi * std::sqrt(kK * kM);
      const int n = 4;
      const WinklerBeam<Dual> rail{MakeVariable(kEI, n, 2), MakeVariable(kK, n, 1)};
      const Dual m = MakeVariable(kM, n, 3);
      const Dual xi_c = MakeConstant(c, n) / (2.0 * sqrt(rail.k * m));
      const Dual ac = MovingLoadDampedAmplificationAtSpeed(rail, m, xi_c, MakeVariable(v, n, 0));
      auto with_c = [&](const Eigen::VectorXd& p) {
        return amplification(
            (Eigen::VectorXd(5) << p(0), p(1), p(2), p(3), c / (2 * std::sqrt(p(1) * p(3))))
                .finished());
      };
      const Eigen::VectorXd exact_c = ac.derivatives();
      check = CheckGradient(with_c, p0.head(4), exact_c, 1e-7, 1e-9 * exact_c.norm());
      EXPECT_TRUE(check.ok) << "damping c, alpha " << alpha << " xi " << xi << "\n" << check.report;
    }
}

}  // namespace
}  // namespace holzer
