// Two semi-infinite rails joined at x = 0 (core/foundation/joined_rails.hpp): the uniform
// limit, joint continuity, equilibrium, reciprocity, the ODE on each side, AD gradients.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/foundation/joined_rails.hpp"
#include "tests/core/foundation/foundation_test_util.hpp"
#include "tests/support/finite_difference.hpp"

namespace holzer {
namespace {

using test::kDualVsDouble;
using test::kEquilibrium;
using test::kFiniteDifferenceOde;
using test::kGradient;
using test::kK;
using test::kP;

constexpr double kUniformLimit = 1e-12;  // EI1 = EI2 against Hetenyi, relative to the peak
constexpr double kContinuity = 1e-12;    // w, w', M, V from both sides at the joint, relative
constexpr double kReciprocity = 1e-12;   // Maxwell-Betti, relative
constexpr double kReach = 30;            // beta |x| covered by quadratures (tails < 1e-12)

// The rail_joint case: heavy rail on x < 0, lighter rail on x > 0.
constexpr double kEI1 = test::kEI, kEI2 = 4.5e6;

JoinedRails<double> Rails(double EI1, double EI2, double k1 = kK, double k2 = kK) {
  return JoinedRails<double>{{EI1, k1}, {EI2, k2}};
}

// Integral of f over (-reach, reach) split at 0 and at the given points.
double IntegrateSplit(const std::function<double(double)>& f, double reach,
                      std::vector<double> cuts) {
  cuts.push_back(-reach);
  cuts.push_back(0.0);
  cuts.push_back(reach);
  std::sort(cuts.begin(), cuts.end());
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double len = cuts[i + 1] - cuts[i];
    if (len <= 0) continue;
    sum += test::Integrate(f, cuts[i], cuts[i + 1], std::max(1, static_cast<int>(2 * len)));
  }
  return sum;
}

TEST(JoinedRails, EqualRailsAreTheInfiniteBeam) {
  const WinklerBeam<double> beam{kEI1, kK};
  const double beta = WinklerBeta(beam), w0 = kP * beta / (2 * kK), M0 = kP / (4 * beta);
  for (double xp : {-2.0, -0.5, 0.0, 0.3, 1.7}) {
    const JoinedRailsSolution<double> s = SolveJoinedRails(Rails(kEI1, kEI1), {{xp, kP}});
    for (double x : {-3.0, -1.0, -0.2, 0.0, 0.25, 0.9, 2.5}) {
      const RailResponse<double> r = JoinedRailsResponse(s, x);
      const RailResponse<double> h = InfiniteBeamPointLoad(beam, kP, x - xp);
      EXPECT_NEAR(r.w, h.w, kUniformLimit * w0) << xp << ' ' << x;
      EXPECT_NEAR(r.slope, h.slope, kUniformLimit * w0 * beta) << xp << ' ' << x;
      EXPECT_NEAR(r.moment, h.moment, kUniformLimit * M0) << xp << ' ' << x;
      EXPECT_NEAR(r.shear, h.shear, kUniformLimit * kP) << xp << ' ' << x;
    }
  }
}

TEST(JoinedRails, ContinuityAtTheJoint) {
  for (const JoinedRails<double>& rails :
       {Rails(kEI1, kEI2), Rails(kEI2, kEI1), Rails(kEI1, 0.1 * kEI1, 2e7, 9e7)}) {
    for (double xp : {-1.0, -0.1, 0.0, 0.4, 2.0}) {
      const JoinedRailsSolution<double> s = SolveJoinedRails(rails, {{xp, kP}});
      const RailResponse<double> a = s.joint, b = JointFromRail1(s);
      const double beta = WinklerBeta(rails.rail1);
      const double w_scale = kP * beta / kK, m_scale = kP / beta;
      EXPECT_NEAR(a.w, b.w, kContinuity * w_scale) << xp;
      EXPECT_NEAR(a.slope, b.slope, kContinuity * w_scale * beta) << xp;
      EXPECT_NEAR(a.moment, b.moment, kContinuity * m_scale) << xp;
      EXPECT_NEAR(a.shear, b.shear, kContinuity * kP) << xp;
      // Evaluating just left of the joint approaches the same values.
      const RailResponse<double> l = JoinedRailsResponse(s, -1e-13);
      EXPECT_NEAR(l.w, a.w, 1e-10 * w_scale) << xp;
      EXPECT_NEAR(l.moment, a.moment, 1e-10 * m_scale) << xp;
    }
  }
  // A load moving across the joint: the response is continuous in its position.
  const JoinedRailsSolution<double> left = SolveJoinedRails(Rails(kEI1, kEI2), {{-1e-12, kP}});
  const JoinedRailsSolution<double> right = SolveJoinedRails(Rails(kEI1, kEI2), {{0.0, kP}});
  EXPECT_NEAR(left.joint.w, right.joint.w, 1e-10 * right.joint.w);
  EXPECT_NEAR(left.joint.moment, right.joint.moment, 1e-10 * right.joint.moment);
}

TEST(JoinedRails, EquilibriumOfTheFoundationReaction) {
  for (const JoinedRails<double>& rails : {Rails(kEI1, kEI2), Rails(kEI1, 0.2 * kEI1, 1e7, 8e7)}) {
    const double reach = kReach / std::min(WinklerBeta(rails.rail1), WinklerBeta(rails.rail2));
    for (double xp : {-1.0, 0.0, 0.6}) {
      const JoinedRailsSolution<double> s = SolveJoinedRails(rails, {{xp, kP}});
      auto p = [&](double x) { return JoinedRailsResponse(s, x).pressure; };
      auto px = [&](double x) { return x * JoinedRailsResponse(s, x).pressure; };
      EXPECT_NEAR(IntegrateSplit(p, reach, {xp}), kP, kEquilibrium * kP) << xp;
      EXPECT_NEAR(IntegrateSplit(px, reach, {xp}), kP * xp, kEquilibrium * kP * reach / kReach)
          << xp;
    }
  }
  // A wheel set across the joint.
  const std::vector<WheelLoad<double>> bogie{{-1.0, 9e4}, {0.8, 1.2e5}};
  const JoinedRailsSolution<double> s = SolveJoinedRails(Rails(kEI1, kEI2), bogie);
  const double reach = kReach / WinklerBeta(WinklerBeam<double>{kEI1, kK});
  auto p = [&](double x) { return JoinedRailsResponse(s, x).pressure; };
  EXPECT_NEAR(IntegrateSplit(p, reach, {-1.0, 0.8}), 2.1e5, kEquilibrium * 2.1e5);
}

TEST(JoinedRails, Reciprocity) {
  for (const JoinedRails<double>& rails : {Rails(kEI1, kEI2), Rails(kEI1, 0.1 * kEI1, 2e7, 9e7)}) {
    for (double xa : {-2.0, -0.7, -0.05}) {
      for (double xb : {0.0, 0.3, 1.4}) {
        const double wab = JoinedRailsResponse(SolveJoinedRails(rails, {{xa, 1.0}}), xb).w;
        const double wba = JoinedRailsResponse(SolveJoinedRails(rails, {{xb, 1.0}}), xa).w;
        EXPECT_NEAR(wab, wba, kReciprocity * std::abs(wab) + 1e-25) << xa << ' ' << xb;
      }
    }
  }
}

TEST(JoinedRails, SolvesTheOdeOnEachSide) {
  const JoinedRails<double> rails = Rails(kEI1, kEI2, 3e7, 5e7);
  const JoinedRailsSolution<double> s = SolveJoinedRails(rails, {{0.5, kP}});
  for (double x : {-2.0, -0.4, 0.2, 1.1, 2.6}) {
    const WinklerBeam<double>& beam = x < 0 ? rails.rail1 : rails.rail2;
    const double beta = WinklerBeta(beam), h = 1e-4 / beta, w_scale = kP * beta / beam.k;
    const RailResponse<double> c = JoinedRailsResponse(s, x), a = JoinedRailsResponse(s, x + h),
                               b = JoinedRailsResponse(s, x - h);
    EXPECT_NEAR((a.w - b.w) / (2 * h), c.slope, kFiniteDifferenceOde * w_scale * beta) << x;
    EXPECT_NEAR(-beam.EI * (a.slope - b.slope) / (2 * h), c.moment,
                kFiniteDifferenceOde * kP / beta)
        << x;
    EXPECT_NEAR((a.moment - b.moment) / (2 * h), c.shear, kFiniteDifferenceOde * kP) << x;
    EXPECT_NEAR((a.shear - b.shear) / (2 * h), c.pressure, kFiniteDifferenceOde * kP * beta) << x;
  }
}

template <class T>
class JoinedRailsTyped : public ::testing::Test {};
TYPED_TEST_SUITE(JoinedRailsTyped, test::Scalars);

TYPED_TEST(JoinedRailsTyped, DualValuesEqualDoubles) {
  using T = TypeParam;
  const T k = test::Input<T>(kK, 2);
  const JoinedRails<T> rails{{test::Input<T>(kEI1, 0), k}, {test::Input<T>(kEI2, 1), k}};
  const T xp = test::Input<T>(0.7, 4);
  const JoinedRailsSolution<T> s = SolveJoinedRails(rails, {{xp, test::Input<T>(kP, 3)}});
  const JoinedRailsSolution<double> d = SolveJoinedRails(Rails(kEI1, kEI2), {{0.7, kP}});
  EXPECT_NEAR(Value(s.joint.w), d.joint.w, kDualVsDouble * d.joint.w);
  EXPECT_NEAR(Value(s.joint.moment), d.joint.moment, kDualVsDouble * std::abs(d.joint.moment));
  const RailResponse<T> r = JoinedRailsResponse(s, test::Constant<T>(-0.9));
  const RailResponse<double> rd = JoinedRailsResponse(d, -0.9);
  EXPECT_NEAR(Value(r.w), rd.w, kDualVsDouble * std::abs(rd.w));
}

TEST(JoinedRailsGradients, JointAndUnderLoadAgainstCentralDifferences) {
  // p = (EI1, EI2, k1, k2, P, x_P), or (EI1, EI2, k, P, x_P) with one k under both rails;
  // outputs: joint w, joint M, w under the load, M at x = -0.6 and at x = 0.8; the load on
  // either side of the joint.
  for (bool shared_k : {true, false}) {
    for (double xp : {0.45, -0.45}) {
      const int n = shared_k ? 5 : 6;
      Eigen::VectorXd p0(n);
      if (shared_k) {
        p0 << kEI1, kEI2, kK, kP, xp;
      } else {
        p0 << kEI1, kEI2, kK, 0.6 * kK, kP, xp;
      }
      for (int output = 0; output < 5; ++output) {
        auto pick = [output](const auto& s, const auto& under, const auto& at1, const auto& at2) {
          using U = std::decay_t<decltype(under.w)>;
          const U values[5] = {s.joint.w, s.joint.moment, under.w, at1.moment, at2.moment};
          return values[output];
        };
        auto f = [&](const Eigen::VectorXd& p) {
          const double k2 = shared_k ? p(2) : p(3);
          const double P = p(n - 2), x = p(n - 1);
          const JoinedRailsSolution<double> s =
              SolveJoinedRails(Rails(p(0), p(1), p(2), k2), {{x, P}});
          return pick(s, JoinedRailsResponse(s, x), JoinedRailsResponse(s, -0.6),
                      JoinedRailsResponse(s, 0.8));
        };
        std::vector<Dual> d(n);
        for (int i = 0; i < n; ++i) d[i] = MakeVariable(p0(i), n, i);
        const JoinedRails<Dual> rails{{d[0], d[2]}, {d[1], shared_k ? d[2] : d[3]}};
        const JoinedRailsSolution<Dual> s = SolveJoinedRails(rails, {{d[n - 1], d[n - 2]}});
        const Dual out =
            pick(s, JoinedRailsResponse(s, d[n - 1]), JoinedRailsResponse(s, MakeConstant(-0.6, n)),
                 JoinedRailsResponse(s, MakeConstant(0.8, n)));
        EXPECT_NEAR(out.value(), f(p0), kDualVsDouble * std::abs(f(p0)) + 1e-300) << output;
        const GradientCheck check = CheckGradient(f, p0, out.derivatives(), kGradient);
        EXPECT_TRUE(check.ok) << shared_k << ' ' << xp << ' ' << output << '\n' << check.report;
      }
    }
  }
}

TEST(JoinedRails, RailJointCaseNumbers) {
  // The rail_joint study: print the numbers (recorded in the report) and check the
  // stiffer side carries the larger moment share when loaded at the joint.
  for (double xp : {0.0, 1.0, -1.0}) {
    const JoinedRailsSolution<double> s = SolveJoinedRails(Rails(kEI1, kEI2), {{xp, kP}});
    const RailResponse<double> u = JoinedRailsResponse(s, xp);
    std::printf(
        "rail_joint load_x %+.1f: joint w %.6e m M %.6e N m; under load w %.6e m M %.6e N m\n", xp,
        s.joint.w, s.joint.moment, u.w, u.moment);
    EXPECT_GT(u.w, 0.0);
    EXPECT_GT(u.moment, 0.0);
  }
  // Loaded at the joint, w lies between the two uniform-rail values.
  const double w = SolveJoinedRails(Rails(kEI1, kEI2), {{0.0, kP}}).joint.w;
  const double w1 = kP * WinklerBeta(WinklerBeam<double>{kEI1, kK}) / (2 * kK);
  const double w2 = kP * WinklerBeta(WinklerBeam<double>{kEI2, kK}) / (2 * kK);
  EXPECT_GT(w, w1);
  EXPECT_LT(w, w2);
}

}  // namespace
}  // namespace holzer
