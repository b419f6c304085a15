// Small-parameter method (core/foundation/small_parameter.hpp): its coefficients against
// derivatives of the exact joined-rails solution in eps, and the order of convergence.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/foundation/small_parameter.hpp"
#include "tests/core/foundation/foundation_test_util.hpp"

namespace holzer {
namespace {

using test::kEI;
using test::kK;
using test::kP;

constexpr double kFirstOrderVsAd = 1e-10;  // w1, M1 against d/d eps of the exact solution
constexpr double kSecondOrderVsFd = 1e-6;  // w2 against a central difference of d/d eps
constexpr double kOrderTolerance = 0.2;    // observed orders 2 and 3 within this

const std::vector<double> kPoints{-2.0, -1.0, -0.3, 0.0, 0.3, 0.8, 2.0};

// d/d eps (and its value) of the exact solution at eps = e0, by a one-direction Dual.
RailResponse<Dual> ExactInEps(StepKind kind, double e0, double xp, double x) {
  const Dual eps = MakeVariable(e0, 1, 0);
  const Dual EI = MakeConstant(kEI, 1), k = MakeConstant(kK, 1);
  const WinklerBeam<Dual> base{EI, k};
  WinklerBeam<Dual> stepped = base;
  if (kind == StepKind::kBendingStiffness) {
    stepped.EI = EI * (1.0 + eps);
  } else {
    stepped.k = k * (1.0 + eps);
  }
  const JoinedRailsSolution<Dual> s = SolveJoinedRails(
      JoinedRails<Dual>{base, stepped}, {{MakeConstant(xp, 1), MakeConstant(kP, 1)}});
  return JoinedRailsResponse(s, MakeConstant(x, 1));
}

class SmallParameter : public ::testing::TestWithParam<StepKind> {};

TEST_P(SmallParameter, CoefficientsAreTheEpsDerivativesOfTheExactSolution) {
  const WinklerBeam<double> beam{kEI, kK};
  const double beta = WinklerBeta(beam), w_scale = kP * beta / (2 * kK), m_scale = kP / (4 * beta);
  for (double xp : {-0.6, 0.0, 0.35}) {
    for (double x : kPoints) {
      const SmallParameterExpansion<double> e =
          SmallParameterResponse(beam, {{xp, kP}}, GetParam(), x);
      const RailResponse<Dual> d = ExactInEps(GetParam(), 0.0, xp, x);
      EXPECT_NEAR(e.order[0].w, d.w.value(), 1e-14 * w_scale);
      EXPECT_NEAR(e.order[1].w, d.w.derivatives()(0), kFirstOrderVsAd * w_scale) << xp << ' ' << x;
      EXPECT_NEAR(e.order[1].slope, d.slope.derivatives()(0), kFirstOrderVsAd * w_scale * beta)
          << xp << ' ' << x;
      EXPECT_NEAR(e.order[1].moment, d.moment.derivatives()(0), kFirstOrderVsAd * m_scale)
          << xp << ' ' << x;
      EXPECT_NEAR(e.order[1].shear, d.shear.derivatives()(0), kFirstOrderVsAd * kP)
          << xp << ' ' << x;
      if (x != 0.0) {  // the k-step pressure jumps at the joint
        EXPECT_NEAR(e.order[1].pressure, d.pressure.derivatives()(0),
                    kFirstOrderVsAd * kK * w_scale)
            << xp << ' ' << x;
      }
      // w2 = (1/2) d^2 w / d eps^2: central difference of the exact first derivative.
      const double h = 1e-3;
      const double d2 = (ExactInEps(GetParam(), h, xp, x).w.derivatives()(0) -
                         ExactInEps(GetParam(), -h, xp, x).w.derivatives()(0)) /
                        (2 * h);
      EXPECT_NEAR(e.order[2].w, 0.5 * d2, kSecondOrderVsFd * w_scale) << xp << ' ' << x;
      const double m2 = (ExactInEps(GetParam(), h, xp, x).moment.derivatives()(0) -
                         ExactInEps(GetParam(), -h, xp, x).moment.derivatives()(0)) /
                        (2 * h);
      EXPECT_NEAR(e.order[2].moment, 0.5 * m2, kSecondOrderVsFd * m_scale) << xp << ' ' << x;
    }
  }
}

TEST_P(SmallParameter, ErrorDecreasesLikeEpsSquaredAndCubed) {
  const WinklerBeam<double> beam{kEI, kK};
  const char* name = GetParam() == StepKind::kBendingStiffness ? "EI" : "k";
  for (double xp : {-0.6, 0.35}) {
    const std::vector<WheelLoad<double>> loads{{xp, kP}};
    std::vector<SmallParameterExpansion<double>> at;
    for (double x : kPoints) at.push_back(SmallParameterResponse(beam, loads, GetParam(), x));
    std::array<SmallParameterErrors, 3> e;
    const double eps[3] = {0.1, 0.05, 0.025};
    for (int i = 0; i < 3; ++i) {
      e[i] = CompareSmallParameter(beam, loads, GetParam(), eps[i], kPoints, at);
      std::printf(
          "%s step, load at %+.2f m, eps %.3f: max |w error| order 0 %.3e, 1 %.3e, 2 %.3e m;"
          " max |M error| order 1 %.3e, 2 %.3e N m\n",
          name, xp, eps[i], e[i].w[0], e[i].w[1], e[i].w[2], e[i].moment[1], e[i].moment[2]);
    }
    for (int i = 0; i < 2; ++i) {
      for (int n = 0; n < 3; ++n) {
        const double order_w = std::log2(e[i].w[n] / e[i + 1].w[n]);
        const double order_m = std::log2(e[i].moment[n] / e[i + 1].moment[n]);
        std::printf("  observed order (eps %.3f -> %.3f), approximation %d: w %.3f, M %.3f\n",
                    eps[i], eps[i + 1], n, order_w, order_m);
        EXPECT_NEAR(order_w, n + 1.0, kOrderTolerance) << name << ' ' << xp << ' ' << n;
        EXPECT_NEAR(order_m, n + 1.0, kOrderTolerance) << name << ' ' << xp << ' ' << n;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Steps, SmallParameter,
                         ::testing::Values(StepKind::kBendingStiffness,
                                           StepKind::kFoundationModulus),
                         [](const ::testing::TestParamInfo<StepKind>& info) {
                           return std::string(info.param == StepKind::kBendingStiffness
                                                  ? "BendingStiffness"
                                                  : "FoundationModulus");
                         });

}  // namespace
}  // namespace holzer
