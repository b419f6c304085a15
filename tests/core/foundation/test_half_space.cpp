// Elastic half-space settlement (core/foundation/half_space.hpp): Boussinesq's point load, the
// uniformly loaded rectangle, superposition, 1/r decay and the sleeper comparison.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/foundation/half_space.hpp"
#include "core/foundation/joined_rails.hpp"
#include "tests/core/foundation/foundation_test_util.hpp"

namespace holzer {
namespace {

using test::kDualVsDouble;

constexpr double kBoussinesq = 1e-13;  // relative, against the closed forms
constexpr double kFarField = 1e-3;     // rectangle vs point load at r = 20 a (error ~ (a/r)^2)
constexpr double kQuadrature = 1e-9;   // rectangle formula vs Gauss quadrature, relative

constexpr double kE = 1.2e8, kNu = 0.3, kF = 5e4;  // ballast / subgrade [Pa], [-], [N]

template <class T>
class HalfSpaceTyped : public ::testing::Test {};
TYPED_TEST_SUITE(HalfSpaceTyped, test::Scalars);

TYPED_TEST(HalfSpaceTyped, BoussinesqPointLoad) {
  using T = TypeParam;
  const HalfSpace<T> hs{test::Input<T>(kE, 0), test::Input<T>(kNu, 1)};
  const T P = test::Input<T>(kF, 2);
  const double r = 1.7;
  const double w = (1 - kNu * kNu) * kF / (M_PI * kE * r);
  const T wt = BoussinesqSettlement(hs, P, test::Constant<T>(r));
  EXPECT_NEAR(Value(wt), w, kBoussinesq * w);
  // The seed's form (1 - nu) P / (2 pi G r) with G = E / 2(1 + nu).
  const double G = kE / (2 * (1 + kNu));
  EXPECT_NEAR(Value(wt), (1 - kNu) * kF / (2 * M_PI * G * r), kBoussinesq * w);
  if constexpr (std::is_same_v<T, Dual>) {
    EXPECT_NEAR(wt.derivatives()(0), -w / kE, kBoussinesq * w / kE);
    EXPECT_NEAR(wt.derivatives()(1), -2 * kNu / (1 - kNu * kNu) * w, kBoussinesq * w);
    EXPECT_NEAR(wt.derivatives()(2), w / kF, kBoussinesq * w / kF);
  }
  // A rectangle through the same scalar path.
  const SurfaceLoad<T> sq{test::Constant<T>(0.0), test::Constant<T>(0.0), P, test::Constant<T>(0.3),
                          test::Constant<T>(0.3)};
  const T c = SurfaceLoadSettlement(hs, sq, test::Constant<T>(0.1), test::Constant<T>(0.05));
  const HalfSpace<double> hd{kE, kNu};
  EXPECT_NEAR(Value(c),
              SurfaceLoadSettlement(hd, SurfaceLoad<double>{0, 0, kF, 0.3, 0.3}, 0.1, 0.05),
              kDualVsDouble * Value(c));
}

TEST(HalfSpace, DecayAndSuperposition) {
  const HalfSpace<double> hs{kE, kNu};
  const SurfaceLoad<double> p{0.0, 0.0, kF, 0.0, 0.0};
  for (double r : {0.3, 1.0, 4.0}) {
    const double w1 = SurfaceLoadSettlement(hs, p, r, 0.0);
    EXPECT_NEAR(SurfaceLoadSettlement(hs, p, 2 * r, 0.0), w1 / 2, kBoussinesq * w1);
    EXPECT_NEAR(SurfaceLoadSettlement(hs, p, 0.6 * r, 0.8 * r), w1, kBoussinesq * w1);  // |r|
  }
  const std::vector<SurfaceLoad<double>> two{{-0.6, 0.0, kF, 0.0, 0.0},
                                             {0.6, 0.0, 2 * kF, 0.0, 0.0}};
  const double w = HalfSpaceSettlement(hs, two, 0.1, 0.2);
  const double expected = BoussinesqSettlement(hs, kF, std::hypot(0.7, 0.2)) +
                          BoussinesqSettlement(hs, 2 * kF, std::hypot(0.5, 0.2));
  EXPECT_NEAR(w, expected, kBoussinesq * expected);
}

TEST(HalfSpace, UniformlyLoadedRectangle) {
  const HalfSpace<double> hs{kE, kNu};
  // Centre of a square of side a: 4 asinh(1) / pi (1 - nu^2) q a / E.
  const double a = 0.5, q = kF / (a * a);
  const double centre = SurfaceLoadSettlement(hs, {0.0, 0.0, kF, a, a}, 0.0, 0.0);
  EXPECT_NEAR(centre, 4 * std::asinh(1.0) / M_PI * (1 - kNu * kNu) * q * a / kE,
              kBoussinesq * centre);
  // Far field: the point load.
  const SurfaceLoad<double> rect{0.2, -0.1, kF, 0.25, 0.6};
  const double r = 20 * 0.6;
  const double far = SurfaceLoadSettlement(hs, rect, 0.2 + r, -0.1);
  EXPECT_NEAR(far, BoussinesqSettlement(hs, kF, r), kFarField * far);
  // An outside point against a 2-D Gauss quadrature of eq. (1) over the rectangle.
  {
    const double x = 0.9, y = 0.4, x1 = 0.075, x2 = 0.325, y1 = -0.4, y2 = 0.2;
    auto inner = [&](double xi) {
      auto f = [&](double eta) {
        return BoussinesqSettlement(hs, kF / (0.25 * 0.6), std::hypot(x - xi, y - eta));
      };
      return test::Integrate(f, y1, y2, 40);
    };
    const double total = test::Integrate(inner, x1, x2, 40);
    const double w = SurfaceLoadSettlement(hs, rect, x, y);
    EXPECT_NEAR(w, total, kQuadrature * w);
  }
  // Inside points: polar coordinates about the point, int int dA / r = int R(theta) dtheta
  // with R the distance to the rectangle's edge, over the four quadrants (split at the
  // corner directions, where R has a kink).
  for (const std::pair<double, double>& pt :
       std::vector<std::pair<double, double>>{{0.25, 0.05}, {0.2, -0.1}, {0.1, 0.15}}) {
    const double x = pt.first, y = pt.second;
    const double us[2] = {0.325 - x, x - 0.075}, vs[2] = {0.2 - y, y + 0.4};
    double total = 0.0;
    for (double u : us) {
      for (double v : vs) {
        const double corner = std::atan2(v, u);
        auto r1 = [&](double t) { return u / std::cos(t); };
        auto r2 = [&](double t) { return v / std::sin(t); };
        total += test::Integrate(r1, 0.0, corner, 40) + test::Integrate(r2, corner, M_PI / 2, 40);
      }
    }
    total *= (1 - kNu * kNu) * kF / (0.25 * 0.6) / (M_PI * kE);
    const double w = SurfaceLoadSettlement(hs, rect, x, y);
    EXPECT_NEAR(w, total, kQuadrature * w) << x << ' ' << y;
  }
}

TEST(HalfSpace, SleeperReactionsOfTheWinklerRail) {
  // Sleepers every 0.6 m under a rail on k = 4e7 N/m^2 loaded by 100 kN at x = 0.
  const WinklerBeam<double> beam{6.4e6, 4e7};
  const double spacing = 0.6, P = 1e5;
  std::vector<double> xs;
  for (int i = -15; i <= 15; ++i) xs.push_back(i * spacing);
  auto rail = [&](double x) { return InfiniteBeamPointLoad(beam, P, x); };
  const HalfSpace<double> hs{kE, kNu};
  const std::vector<SleeperSettlement<double>> s =
      CompareWithHalfSpace(rail, xs, spacing, hs, 0.3, 0.9);
  ASSERT_EQ(s.size(), xs.size());
  double sum = 0.0;
  for (const SleeperSettlement<double>& e : s) sum += e.reaction;
  // The sleeper sum is a midpoint rule of int k w = P (spacing 0.6 m ~ 0.67 / beta).
  EXPECT_NEAR(sum, P, 1e-2 * P);
  const SleeperSettlement<double>& mid = s[15];
  EXPECT_NEAR(mid.winkler_w, P * WinklerBeta(beam) / (2 * beam.k), kBoussinesq * mid.winkler_w);
  EXPECT_NEAR(mid.reaction, beam.k * mid.winkler_w * spacing, kBoussinesq * mid.reaction);
  std::vector<SurfaceLoad<double>> loads;
  for (const SleeperSettlement<double>& e : s) loads.push_back({e.x, 0.0, e.reaction, 0.3, 0.9});
  EXPECT_NEAR(mid.half_space, HalfSpaceSettlement(hs, loads, 0.0, 0.0),
              kBoussinesq * mid.half_space);
  // The half-space settlement decays like 1/r far away, the Winkler deflection exponentially.
  EXPECT_GT(s.back().half_space / mid.half_space, 0.02);
  EXPECT_LT(std::abs(s.back().winkler_w / mid.winkler_w), 1e-3);
  std::printf("sleeper at 0: R %.1f N, Winkler w %.4e m, half-space w %.4e m\n", mid.reaction,
              mid.winkler_w, mid.half_space);
  // The same helper on the joined rails.
  const JoinedRailsSolution<double> j =
      SolveJoinedRails(JoinedRails<double>{{6.4e6, 4e7}, {4.5e6, 4e7}}, {{0.3, P}});
  auto joined = [&](double x) { return JoinedRailsResponse(j, x); };
  const std::vector<SleeperSettlement<double>> sj =
      CompareWithHalfSpace(joined, xs, spacing, hs, 0.3, 0.9);
  EXPECT_NEAR(sj[15].winkler_w, JoinedRailsResponse(j, 0.0).w, kBoussinesq * sj[15].winkler_w);
}

}  // namespace
}  // namespace holzer
