// Sensitivities of a network's frequencies (ad/network_sensitivity.hpp): the elasticities of a
// uniform cantilever, which dimensional analysis fixes exactly; the finite-difference column
// against the exact derivatives on a space truss; the MAC's identities; and the Fisher
// information's blind directions, which the same dimensional analysis predicts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ad/network_sensitivity.hpp"
#include "core/network/reference_networks.hpp"
#include "tests/core/network/line_networks.hpp"

namespace holzer {
namespace {

/// A uniform cantilever along x from the origin, clamped at "root"; EIx != EIy so that no root
/// is repeated.
Network<double> AxisCantilever() {
  const Section<double> s{2.0e3, 50.0, 1.0, 2.3, 1.0, 0.05};
  return test::Cantilever(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.7, 0.0, 0.0),
                          Eigen::Vector3d(0.0, 1.0, 0.0), s);
}

TEST(NetworkSensitivity, CantileverElasticitiesAreTheDimensionalExponents) {
  // omega = c_n sqrt(S / mu) L^-k with k = 2 (bending, S = EI, mu = m) or 1 (rods: EA, m;
  // GJ, Ip): e(S) = +1/2, e(mu) = -1/2, e(L) = -k, every other property 0.
  const Network<double> net = AxisCantilever();
  const std::vector<std::string> names = {"beam.EIx", "beam.EIy", "beam.EA", "beam.GJ",
                                          "beam.m",   "beam.Ip",  "tip.x"};
  FrequencyRequest request;
  request.count = 12;
  const FrequencySensitivities s =
      NetworkFrequencySensitivities(net, request, NetworkParameterSet(net, names));
  ASSERT_EQ(s.modes.status, ComputationStatus::kSuccess) << s.modes.message;
  ASSERT_EQ(s.modes.modes.size(), 12u);
  int kinds[4] = {0, 0, 0, 0};
  for (size_t i = 0; i < s.modes.modes.size(); ++i) {
    const NetworkMode& mode = s.modes.modes[i];
    ASSERT_FALSE(s.directional[i]);
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(7);
    switch (mode.kind) {
      case ModeKind::kBendingX:
        expected << 0.5, 0, 0, 0, -0.5, 0, -2;
        ++kinds[0];
        break;
      case ModeKind::kBendingY:
        expected << 0, 0.5, 0, 0, -0.5, 0, -2;
        ++kinds[1];
        break;
      case ModeKind::kAxial:
        expected << 0, 0, 0.5, 0, -0.5, 0, -1;
        ++kinds[2];
        break;
      case ModeKind::kTorsion:
        expected << 0, 0, 0, 0.5, 0, -0.5, -1;
        ++kinds[3];
        break;
      default:
        FAIL() << "mode " << i << " of kind " << ToString(mode.kind);
    }
    for (int j = 0; j < 7; ++j) {
      EXPECT_NEAR(s.elasticity(i, j), expected(j), 1e-12) << "mode " << i << " " << names[j];
      EXPECT_LT(s.fd_agreement(i, j), 1e-7) << "mode " << i << " " << names[j];
    }
    // Ranked by |elasticity|: L first (2 or 1 against 1/2).
    EXPECT_EQ(s.names[s.rank[i][0]], "tip.x") << i;
  }
  EXPECT_GT(kinds[0], 0);
  EXPECT_GT(kinds[1], 0);
  EXPECT_GT(kinds[2] + kinds[3], 0);
  EXPECT_EQ(s.fd_solves, 28);  // four per parameter (five-point stencil)
  // The MAC: 1 on the diagonal, symmetric, 0 between modes of different planes (no common
  // translation component).
  for (int i = 0; i < 12; ++i) {
    EXPECT_NEAR(s.mac(i, i), 1.0, 1e-14);
    for (int j = 0; j < 12; ++j) {
      EXPECT_NEAR(s.mac(i, j), s.mac(j, i), 1e-15);
      const ModeKind a = s.modes.modes[i].kind, b = s.modes.modes[j].kind;
      if ((a == ModeKind::kBendingX && b == ModeKind::kBendingY) ||
          (a == ModeKind::kBendingX && b == ModeKind::kAxial)) {
        EXPECT_LT(s.mac(i, j), 1e-20) << i << " " << j;
      }
    }
  }
}

TEST(NetworkSensitivity, FrequenciesCannotSeeTheScalesDimensionalAnalysisHides) {
  // Every root depends on EIx / m, EIy / m, EA / m or GJ / Ip only: scaling (EIx, EIy, EA, m)
  // together, or (GJ, Ip) together, leaves every frequency unchanged. The Fisher information of
  // the frequencies in (EIx, EIy, EA, GJ, m, Ip) has rank 4, and no parameter has a finite
  // posterior standard deviation from frequencies alone.
  const Network<double> net = AxisCantilever();
  const std::vector<std::string> names = {"beam.EIx", "beam.EIy", "beam.EA",
                                          "beam.GJ",  "beam.m",   "beam.Ip"};
  FrequencyRequest request;
  request.count = 12;
  SensitivityOptions options;
  options.finite_differences = false;
  const FrequencySensitivities s =
      NetworkFrequencySensitivities(net, request, NetworkParameterSet(net, names), options);
  const FrequencyIdentifiability f = FrequencyFisherInformation(s, 0.01);
  EXPECT_EQ(f.parameters.size(), 6u);
  EXPECT_EQ(f.modes.size(), 12u);
  EXPECT_EQ(f.rank, 4);
  EXPECT_TRUE(std::isinf(f.condition));
  for (int c = 0; c < 6; ++c) EXPECT_TRUE(std::isinf(f.relative_std(c))) << names[c];
  // With the masses known (only the stiffnesses studied) every stiffness is identified: a
  // bending-x root alone fixes EIx to sigma / (1/2) / sqrt(number of such roots).
  const std::vector<std::string> stiffness = {"beam.EIx", "beam.EIy", "beam.EA", "beam.GJ"};
  const FrequencySensitivities k =
      NetworkFrequencySensitivities(net, request, NetworkParameterSet(net, stiffness), options);
  const FrequencyIdentifiability g = FrequencyFisherInformation(k, 0.01);
  EXPECT_EQ(g.rank, 4);
  std::vector<int> per_kind(4, 0);
  for (const NetworkMode& mode : k.modes.modes) {
    if (mode.kind == ModeKind::kBendingX) ++per_kind[0];
    if (mode.kind == ModeKind::kBendingY) ++per_kind[1];
    if (mode.kind == ModeKind::kAxial) ++per_kind[2];
    if (mode.kind == ModeKind::kTorsion) ++per_kind[3];
  }
  for (int c = 0; c < 4; ++c) {
    if (per_kind[c] == 0) continue;
    EXPECT_NEAR(g.relative_std(c), 0.01 / 0.5 / std::sqrt(per_kind[c]), 1e-12) << stiffness[c];
    for (int d = 0; d < 4; ++d) {
      if (d == c) continue;
      EXPECT_NEAR(g.correlation(c, d), 0.0, 1e-12);
    }
  }
}

TEST(NetworkSensitivity, FiniteDifferencesAgreeWithTheExactDerivativesOnASpaceTruss) {
  Network<double> tower = SpaceTrussTower(2, 1.0);
  tower.Parameter("m3.EIx") *= 1.3;
  tower.Parameter("m7.m") *= 1.2;
  const std::vector<std::string> names =
      MatchParameters(tower.ParameterNames(), {"m3.*", "m7.m", "n1_2.?"});
  ASSERT_GE(names.size(), 8u);
  FrequencyRequest request;
  request.count = 8;
  const FrequencySensitivities s =
      NetworkFrequencySensitivities(tower, request, NetworkParameterSet(tower, names));
  ASSERT_EQ(s.modes.status, ComputationStatus::kSuccess) << s.modes.message;
  double worst = 0.0;
  int compared = 0;
  for (Eigen::Index i = 0; i < s.fd_agreement.rows(); ++i)
    for (Eigen::Index j = 0; j < s.fd_agreement.cols(); ++j) {
      if (std::isnan(s.fd_agreement(i, j))) continue;
      ++compared;
      worst = std::max(worst, s.fd_agreement(i, j));
    }
  EXPECT_GT(compared, 8 * 8);
  EXPECT_LT(worst, 1e-7);
  std::printf("%d entries compared, worst |exact - difference| %.2e (elasticity units)\n", compared,
              worst);
}

TEST(NetworkSensitivity, PatternsSelectParametersAndAnUnmatchedPatternIsAnError) {
  const std::vector<std::string> names = {"beam.EIx", "beam.EIy", "beam.m", "tip.x", "tip.y"};
  EXPECT_EQ(MatchParameters(names, {"beam.EI*"}),
            (std::vector<std::string>{"beam.EIx", "beam.EIy"}));
  EXPECT_EQ(MatchParameters(names, {"tip.*", "beam.m"}),
            (std::vector<std::string>{"beam.m", "tip.x", "tip.y"}));
  try {
    MatchParameters(names, {"beam.GJ*"});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'beam.GJ*' matches no parameter"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace holzer

namespace holzer {
namespace {

TEST(NetworkSensitivity, ShapeDerivativesAtPointsAgreeWithDifferencesOnASpaceTruss) {
  // The six displacements of each simple mode at two member points, unit generalised mass: the
  // exact derivatives against five-point differences of re-solved, sign-aligned shapes, in
  // units of (|p| / max |shape at the points|): within 1e-6 (2.3e-7 measured).
  Network<double> tower = SpaceTrussTower(2, 1.0);
  tower.Parameter("m3.EIx") *= 1.3;
  tower.Parameter("m7.m") *= 1.2;
  const std::vector<std::string> names =
      MatchParameters(tower.ParameterNames(), {"m3.EIx", "m7.m", "m2.EA", "n1_2.x"});
  SensitivityOptions options;
  options.shape_points = {{tower.FindMember("m17"), 0.3, -1}, {tower.FindMember("m2"), 0.7, -1}};
  FrequencyRequest request;
  request.count = 4;
  const FrequencySensitivities s =
      NetworkFrequencySensitivities(tower, request, NetworkParameterSet(tower, names), options);
  ASSERT_EQ(s.shapes.size(), 4u);
  double worst = 0.0;
  int compared = 0;
  for (size_t i = 0; i < s.shapes.size(); ++i) {
    ASSERT_EQ(s.shapes[i].status, ComputationStatus::kSuccess) << s.shapes[i].message;
    const double top = s.shapes[i].values.leftCols(6).cwiseAbs().maxCoeff();
    for (size_t k = 0; k < 2; ++k)
      for (int q = 0; q < 6; ++q)
        for (size_t j = 0; j < names.size(); ++j) {
          const double exact = s.shapes[i].d_values[k](q, j), fd = s.fd_shapes[i](6 * k + q, j);
          ASSERT_TRUE(std::isfinite(fd)) << i << " " << k << " " << q << " " << names[j];
          const double scale = s.values(j) != 0.0 ? std::abs(s.values(j)) : 1.0;
          worst = std::max(worst, std::abs(exact - fd) * scale / top);
          ++compared;
        }
  }
  EXPECT_EQ(compared, 4 * 2 * 6 * 4);
  EXPECT_LT(worst, 1e-6);
  std::printf("%d shape entries compared, worst %.2e (normalised)\n", compared, worst);
}

}  // namespace
}  // namespace holzer
