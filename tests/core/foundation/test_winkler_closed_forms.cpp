// Winkler-foundation closed forms: Hetenyi's infinite beam, point moments, superposition,
// semi-infinite beams and the moving-load steady state (core/foundation/winkler_closed_forms.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/foundation/winkler_closed_forms.hpp"
#include "tests/core/foundation/foundation_test_util.hpp"
#include "tests/support/finite_difference.hpp"

namespace holzer {
namespace {

using test::kDualVsDouble;
using test::kEI;
using test::kEquilibrium;
using test::kFiniteDifferenceOde;
using test::kGradient;
using test::kK;
using test::kP;

constexpr double kClosedForm = 1e-12;    // relative, against Hetenyi's printed-free closed forms
constexpr double kQuadratureReach = 30;  // beta |x| covered by the quadrature: the tails of
                                         // k w and x k w beyond 30 are < 1e-12 (beyond 20 the
                                         // tail of k w alone is 8e-10 P)

constexpr double kPi = 3.14159265358979323846;

template <class T>
class WinklerTyped : public ::testing::Test {};
TYPED_TEST_SUITE(WinklerTyped, test::Scalars);

TYPED_TEST(WinklerTyped, HetenyiUnderTheLoad) {
  using T = TypeParam;
  const WinklerBeam<T> beam{test::Input<T>(kEI, 0), test::Input<T>(kK, 1)};
  const T P = test::Input<T>(kP, 2);
  const double beta = std::pow(kK / (4 * kEI), 0.25);
  const RailResponse<T> r = InfiniteBeamPointLoad(beam, P, test::Constant<T>(0.0));
  const double w0 = kP * beta / (2 * kK), M0 = kP / (4 * beta);
  EXPECT_NEAR(Value(r.w), w0, kClosedForm * w0);
  EXPECT_NEAR(Value(r.moment), M0, kClosedForm * M0);
  EXPECT_NEAR(Value(r.pressure), kK * w0, kClosedForm * kK * w0);
  EXPECT_NEAR(Value(r.slope), 0.0, kClosedForm * w0 * beta);
  EXPECT_NEAR(Value(r.shear), -kP / 2, kClosedForm * kP);  // right-hand limit
  EXPECT_NEAR(Value(WinklerBeta(beam)), beta, kClosedForm * beta);
  if constexpr (std::is_same_v<T, Dual>) {
    const RailResponse<double> d = InfiniteBeamPointLoad(WinklerBeam<double>{kEI, kK}, kP, 0.0);
    EXPECT_NEAR(r.w.value(), d.w, kDualVsDouble * d.w);
    EXPECT_NEAR(r.moment.value(), d.moment, kDualVsDouble * d.moment);
    // w0 = P beta / 2k ~ P EI^-1/4 k^-3/4: dw/dEI = -w0 / (4 EI), dw/dk = -3 w0 / (4 k).
    EXPECT_NEAR(r.w.derivatives()(0), -w0 / (4 * kEI), kClosedForm * w0 / kEI);
    EXPECT_NEAR(r.w.derivatives()(1), -3 * w0 / (4 * kK), kClosedForm * w0 / kK);
    EXPECT_NEAR(r.w.derivatives()(2), w0 / kP, kClosedForm * w0 / kP);
  }
}

TEST(Hetenyi, ZerosDecayAndSymmetry) {
  const WinklerBeam<double> beam{kEI, kK};
  const double beta = WinklerBeta(beam), w0 = kP * beta / (2 * kK), M0 = kP / (4 * beta);
  // First zero of w at 3 pi / (4 beta), of M at pi / (4 beta); sign changes across them.
  const double xw = 3 * kPi / (4 * beta), xm = kPi / (4 * beta), dx = 1e-3 / beta;
  EXPECT_NEAR(InfiniteBeamPointLoad(beam, kP, xw).w, 0.0, kClosedForm * w0);
  EXPECT_GT(InfiniteBeamPointLoad(beam, kP, xw - dx).w, 0.0);
  EXPECT_LT(InfiniteBeamPointLoad(beam, kP, xw + dx).w, 0.0);
  EXPECT_NEAR(InfiniteBeamPointLoad(beam, kP, xm).moment, 0.0, kClosedForm * M0);
  EXPECT_GT(InfiniteBeamPointLoad(beam, kP, xm - dx).moment, 0.0);
  EXPECT_LT(InfiniteBeamPointLoad(beam, kP, xm + dx).moment, 0.0);
  for (double x : {0.1, 0.7, 1.9, 4.0}) {
    const RailResponse<double> r = InfiniteBeamPointLoad(beam, kP, x);
    const RailResponse<double> l = InfiniteBeamPointLoad(beam, kP, -x);
    const RailResponse<double> next = InfiniteBeamPointLoad(beam, kP, x + kPi / beta);
    // Decay by e^-pi per half wave length 2 pi / beta / 2, with a change of sign.
    EXPECT_NEAR(next.w, -std::exp(-kPi) * r.w, kClosedForm * w0) << x;
    EXPECT_NEAR(next.moment, -std::exp(-kPi) * r.moment, kClosedForm * M0) << x;
    // w, M even; slope, V odd.
    EXPECT_NEAR(l.w, r.w, kClosedForm * w0);
    EXPECT_NEAR(l.moment, r.moment, kClosedForm * M0);
    EXPECT_NEAR(l.slope, -r.slope, kClosedForm * w0 * beta);
    EXPECT_NEAR(l.shear, -r.shear, kClosedForm * kP);
  }
  // The jump of V across the load is -P (V(0-) - V(0+) = P).
  const double v_left = InfiniteBeamPointLoad(beam, kP, 0.0, LimitSide::kLeft).shear;
  const double v_right = InfiniteBeamPointLoad(beam, kP, 0.0, LimitSide::kRight).shear;
  EXPECT_NEAR(v_left - v_right, kP, kClosedForm * kP);
}

TEST(Hetenyi, EquilibriumOfTheFoundationReaction) {
  const WinklerBeam<double> beam{kEI, kK};
  const double beta = WinklerBeta(beam), reach = kQuadratureReach / beta;
  auto p = [&](double x) { return InfiniteBeamPointLoad(beam, kP, x).pressure; };
  // Split at the load (kink of w''') and use panels of 1/(2 beta).
  const int n = static_cast<int>(2 * kQuadratureReach);
  const double total = test::Integrate(p, -reach, 0.0, n) + test::Integrate(p, 0.0, reach, n);
  EXPECT_NEAR(total, kP, kEquilibrium * kP);
  // A point moment: no net force.
  const double C = 3e4;
  auto pc = [&](double x) { return InfiniteBeamPointMoment(beam, C, x).pressure; };
  auto mc = [&](double x) { return x * InfiniteBeamPointMoment(beam, C, x).pressure; };
  EXPECT_NEAR(test::Integrate(pc, -reach, 0.0, n) + test::Integrate(pc, 0.0, reach, n), 0.0,
              kEquilibrium * C * beta);
  // Rigid rotation dw = x dtheta: C dtheta = int k w x dtheta dx.
  EXPECT_NEAR(test::Integrate(mc, -reach, 0.0, n) + test::Integrate(mc, 0.0, reach, n), C,
              kEquilibrium * C);
}

TEST(Hetenyi, OutputsAreConsistentDerivativesAndSolveTheOde) {
  const WinklerBeam<double> beam{kEI, kK};
  const double beta = WinklerBeta(beam), h = 1e-4 / beta;
  const double w0 = kP * beta / (2 * kK);
  for (double x : {-3.1, -0.8, 0.35, 1.2, 2.7}) {
    auto at = [&](double y) { return InfiniteBeamPointLoad(beam, kP, y); };
    const RailResponse<double> r = at(x), a = at(x + h), b = at(x - h);
    EXPECT_NEAR((a.w - b.w) / (2 * h), r.slope, kFiniteDifferenceOde * w0 * beta) << x;
    EXPECT_NEAR(-kEI * (a.slope - b.slope) / (2 * h), r.moment, kFiniteDifferenceOde * kP / beta)
        << x;
    EXPECT_NEAR((a.moment - b.moment) / (2 * h), r.shear, kFiniteDifferenceOde * kP) << x;
    // V' = M'' = -EI w'''' = k w: the ODE EI w'''' + k w = 0 away from the load.
    EXPECT_NEAR((a.shear - b.shear) / (2 * h), r.pressure, kFiniteDifferenceOde * kP * beta) << x;
  }
  // The same for a point moment.
  const double C = 2e4;
  for (double x : {-2.0, -0.3, 0.6, 1.7}) {
    auto at = [&](double y) { return InfiniteBeamPointMoment(beam, C, y); };
    const RailResponse<double> r = at(x), a = at(x + h), b = at(x - h);
    const double wc = C * beta * beta / kK;
    EXPECT_NEAR((a.w - b.w) / (2 * h), r.slope, kFiniteDifferenceOde * wc * beta) << x;
    EXPECT_NEAR(-kEI * (a.slope - b.slope) / (2 * h), r.moment, kFiniteDifferenceOde * C) << x;
    EXPECT_NEAR((a.moment - b.moment) / (2 * h), r.shear, kFiniteDifferenceOde * C * beta) << x;
    EXPECT_NEAR((a.shear - b.shear) / (2 * h), r.pressure, kFiniteDifferenceOde * C * beta * beta)
        << x;
  }
}

TEST(Hetenyi, PointMomentIsTheLimitOfAForceCouple) {
  const WinklerBeam<double> beam{kEI, kK};
  const double beta = WinklerBeta(beam), C = 1e4, a = 1e-4 / beta, P = C / a;
  for (double x : {-1.3, -0.2, 0.4, 2.2}) {
    const RailResponse<double> m = InfiniteBeamPointMoment(beam, C, x);
    const double w =
        InfiniteBeamPointLoad(beam, P, x - a / 2).w - InfiniteBeamPointLoad(beam, P, x + a / 2).w;
    const double M = InfiniteBeamPointLoad(beam, P, x - a / 2).moment -
                     InfiniteBeamPointLoad(beam, P, x + a / 2).moment;
    EXPECT_NEAR(w, m.w, 1e-7 * C * beta * beta / kK) << x;
    EXPECT_NEAR(M, m.moment, 1e-7 * C) << x;
  }
  // M jumps by +C across the moment.
  EXPECT_NEAR(InfiniteBeamPointMoment(beam, C, 0.0, LimitSide::kRight).moment -
                  InfiniteBeamPointMoment(beam, C, 0.0, LimitSide::kLeft).moment,
              C, kClosedForm * C);
}

TEST(Hetenyi, WheelSetSuperposition) {
  const WinklerBeam<double> beam{kEI, kK};
  const std::vector<WheelLoad<double>> bogie{{-1.25, 9e4}, {1.25, 9e4}, {8.75, 1.1e5}};
  for (double x : {-3.0, -1.25, 0.0, 0.8, 5.0, 8.75}) {
    const RailResponse<double> r = InfiniteBeamResponse(beam, bogie, x);
    double w = 0, M = 0;
    for (const WheelLoad<double>& l : bogie) {
      w += InfiniteBeamPointLoad(beam, l.P, x - l.x).w;
      M += InfiniteBeamPointLoad(beam, l.P, x - l.x).moment;
    }
    EXPECT_NEAR(r.w, w, kClosedForm * std::abs(w));
    EXPECT_NEAR(r.moment, M, kClosedForm * kP / WinklerBeta(beam));
  }
  // Symmetric pair: slope zero at mid-span.
  const std::vector<WheelLoad<double>> pair{{-1.25, kP}, {1.25, kP}};
  EXPECT_NEAR(InfiniteBeamResponse(beam, pair, 0.0).slope, 0.0, 1e-18);
}

TEST(SemiInfinite, EndLoadedBeam) {
  const WinklerBeam<double> beam{kEI, kK};
  const double beta = WinklerBeta(beam), F0 = 7e4, C0 = 2.5e4;
  const RailResponse<double> r = SemiInfiniteBeamEndLoads(beam, F0, C0, 0.0);
  // Hetenyi: w(0) = 2 beta (F0 - beta C0) / k, slope(0) = 2 beta^2 (2 beta C0 - F0) / k.
  EXPECT_NEAR(r.w, 2 * beta * (F0 - beta * C0) / kK, kClosedForm * 2 * beta * F0 / kK);
  EXPECT_NEAR(r.slope, 2 * beta * beta * (2 * beta * C0 - F0) / kK,
              kClosedForm * 4 * beta * beta * F0 / kK);
  EXPECT_NEAR(r.moment, C0, kClosedForm * C0);
  EXPECT_NEAR(r.shear, -F0, kClosedForm * F0);
  // Force and moment balance with the foundation reaction.
  const double reach = kQuadratureReach / beta;
  const int n = static_cast<int>(2 * kQuadratureReach);
  auto p = [&](double x) { return SemiInfiniteBeamEndLoads(beam, F0, C0, x).pressure; };
  auto px = [&](double x) { return x * SemiInfiniteBeamEndLoads(beam, F0, C0, x).pressure; };
  EXPECT_NEAR(test::Integrate(p, 0.0, reach, n), F0, kEquilibrium * F0);
  EXPECT_NEAR(test::Integrate(px, 0.0, reach, n), C0, kEquilibrium * F0 / beta);
  // Consistent derivatives and the ODE.
  const double h = 1e-4 / beta;
  for (double x : {0.3, 1.1, 2.5}) {
    auto at = [&](double y) { return SemiInfiniteBeamEndLoads(beam, F0, C0, y); };
    const RailResponse<double> c = at(x), a = at(x + h), b = at(x - h);
    EXPECT_NEAR((a.w - b.w) / (2 * h), c.slope, kFiniteDifferenceOde * F0 * beta * beta / kK);
    EXPECT_NEAR(-kEI * (a.slope - b.slope) / (2 * h), c.moment, kFiniteDifferenceOde * F0 / beta);
    EXPECT_NEAR((a.moment - b.moment) / (2 * h), c.shear, kFiniteDifferenceOde * F0);
    EXPECT_NEAR((a.shear - b.shear) / (2 * h), c.pressure, kFiniteDifferenceOde * F0 * beta);
  }
}

TEST(SemiInfinite, PointLoadNearAFreeEnd) {
  const WinklerBeam<double> beam{kEI, kK};
  const double beta = WinklerBeta(beam), reach_far = kQuadratureReach / beta;
  const int n = static_cast<int>(2 * kQuadratureReach);
  for (double a : {0.0, 0.4, 1.5, 3.0}) {
    const RailResponse<double> end = SemiInfiniteBeamPointLoad(beam, kP, a, 0.0);
    EXPECT_NEAR(end.moment, 0.0, kClosedForm * kP / beta) << a;
    EXPECT_NEAR(end.shear, a == 0.0 ? -kP : 0.0, kClosedForm * kP) << a;
    auto p = [&](double x) { return SemiInfiniteBeamPointLoad(beam, kP, a, x).pressure; };
    auto px = [&](double x) { return x * SemiInfiniteBeamPointLoad(beam, kP, a, x).pressure; };
    const double total = test::Integrate(p, 0.0, a, n) + test::Integrate(p, a, a + reach_far, n);
    const double moment = test::Integrate(px, 0.0, a, n) + test::Integrate(px, a, a + reach_far, n);
    EXPECT_NEAR(total, kP, kEquilibrium * kP) << a;
    EXPECT_NEAR(moment, kP * a, kEquilibrium * kP / beta) << a;
  }
  // a = 0 is the end-loaded beam: w(0) = 2 P beta / k.
  EXPECT_NEAR(SemiInfiniteBeamPointLoad(beam, kP, 0.0, 0.0).w, 2 * kP * beta / kK,
              kClosedForm * 2 * kP * beta / kK);
  // Far from the end the infinite beam is recovered (end effect ~ e^-(beta a)).
  const double a = 40 / beta;
  EXPECT_NEAR(SemiInfiniteBeamPointLoad(beam, kP, a, a).w, kP * beta / (2 * kK),
              kClosedForm * kP * beta / kK);
}

TEST(MovingLoad, CriticalSpeedAndSteadyState) {
  const WinklerBeam<double> beam{kEI, kK};
  const double m = 60.0, beta = WinklerBeta(beam);  // rail mass [kg/m]
  const double v_cr = CriticalSpeed(beam, m);
  EXPECT_NEAR(std::pow(v_cr, 4), 4 * kK * kEI / (m * m), kClosedForm * std::pow(v_cr, 4));
  // v = 0: Hetenyi.
  for (double x : {-1.0, 0.0, 0.5, 2.0}) {
    const RailResponse<double> s = MovingLoadSteadyState(beam, m, kP, 0.0, x);
    const RailResponse<double> h = InfiniteBeamPointLoad(beam, kP, x);
    EXPECT_NEAR(s.w, h.w, kClosedForm * h.w + 1e-20) << x;
    EXPECT_NEAR(s.moment, h.moment, kClosedForm * kP / beta) << x;
    EXPECT_NEAR(s.shear, h.shear, kClosedForm * kP) << x;
  }
  // Amplification of w(0), M(0) = P / (4 beta a), and the moving-frame ODE
  // EI w'''' + m v^2 w'' + k w = 0, i.e. -V' - m v^2 M / EI + k w = 0, away from the load.
  for (double ratio : {0.3, 0.7, 0.95}) {
    const double v = ratio * v_cr, a = std::sqrt(1 - ratio * ratio);
    const RailResponse<double> s = MovingLoadSteadyState(beam, m, kP, v, 0.0);
    const double amp = MovingLoadAmplification(beam, m, v);
    EXPECT_NEAR(amp, 1 / a, kClosedForm / a);
    EXPECT_NEAR(s.w, amp * kP * beta / (2 * kK), kClosedForm * amp * kP * beta / kK);
    EXPECT_NEAR(s.moment, kP / (4 * beta * a), kClosedForm * kP / (beta * a));
    EXPECT_NEAR(s.slope, 0.0, kClosedForm * kP * beta * beta / kK);
    const double h = 1e-4 / beta;
    for (double x : {-1.5, 0.4, 2.3}) {
      auto at = [&](double y) { return MovingLoadSteadyState(beam, m, kP, v, y); };
      const RailResponse<double> c = at(x), p = at(x + h), q = at(x - h);
      const double scale = kP * beta / a;
      EXPECT_NEAR((p.w - q.w) / (2 * h), c.slope, kFiniteDifferenceOde * scale * beta / kK);
      EXPECT_NEAR((p.moment - q.moment) / (2 * h), c.shear, kFiniteDifferenceOde * scale / beta);
      const double residual =
          -(p.shear - q.shear) / (2 * h) - m * v * v * c.moment / kEI + c.pressure;
      EXPECT_NEAR(residual, 0.0, kFiniteDifferenceOde * scale) << ratio << ' ' << x;
    }
  }
}

TEST(WinklerGradients, DeflectionAndMomentAgainstCentralDifferences) {
  // f(EI, k, P, x_P): w and M at x = 0 of an infinite beam with the load at x_P (x_P != 0: M
  // has a kink under the load).
  Eigen::VectorXd p0(4);
  p0 << kEI, kK, kP, 0.37;
  for (int output = 0; output < 2; ++output) {
    auto f = [&](const Eigen::VectorXd& p) {
      const RailResponse<double> r =
          InfiniteBeamPointLoad(WinklerBeam<double>{p(0), p(1)}, p(2), -p(3));
      return output == 0 ? r.w : r.moment;
    };
    std::vector<Dual> d(4);
    for (int i = 0; i < 4; ++i) d[i] = MakeVariable(p0(i), 4, i);
    const RailResponse<Dual> r =
        InfiniteBeamPointLoad(WinklerBeam<Dual>{d[0], d[1]}, d[2], Dual(-d[3]));
    const Dual out = output == 0 ? r.w : r.moment;
    EXPECT_NEAR(out.value(), f(p0), kDualVsDouble * std::abs(f(p0)));
    const GradientCheck check = CheckGradient(f, p0, out.derivatives(), kGradient);
    EXPECT_TRUE(check.ok) << check.report;
  }
}

}  // namespace
}  // namespace holzer
