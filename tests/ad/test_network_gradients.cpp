// Exact frequency derivatives of 3-D networks against re-solved differences on the Mini-MAST:
// simple roots (torsion, axial) against central differences, double bending roots (their
// directional derivatives) against one-sided differences of the split branches, in member,
// body and geometry (node coordinate) parameters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ad/network_gradients.hpp"
#include "ad/network_sensitivity.hpp"
#include "core/network/reference_networks.hpp"
#include "tests/core/network/line_networks.hpp"
#include "tests/support/beam_roots.hpp"

namespace holzer {
namespace {

std::vector<double> Frequencies(const Network<double>& net, int count) {
  FrequencyRequest request;
  request.count = count;
  return NetworkNaturalFrequencies(net, request).omega;
}

TEST(NetworkGradients, MiniMastSimpleAndRepeatedRootsAgainstResolvedDifferences) {
  const Network<double> net = MiniMastNetwork();
  FrequencyRequest request;
  request.count = 16;
  const NetworkModes modes = ComputeNetworkModes(net, request);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  const std::vector<std::string> names = {"beam1.EIx", "beam1.GJ",  "beam2.m",   "beam2.Ip",
                                          "body3.m",   "body3.Jzz", "body2.Jxx", "beam1.EA",
                                          "bay18.z",   "beam2.EIy"};
  const NetworkFrequencyGradients g = NetworkFrequencyDerivatives(net, modes, names);
  const std::vector<double> w0 = Frequencies(net, 16);
  for (size_t p = 0; p < names.size(); ++p) {
    Network<double> plus = net;
    const double value = net.Parameter(names[p]);
    // Central differences with h = 1e-4 p (truncation ~1e-8, root rounding ~1e-10 relative).
    const double h = 1e-4 * std::abs(value);
    plus.Parameter(names[p]) = value + h;
    Network<double> minus = net;
    minus.Parameter(names[p]) = value - h;
    const std::vector<double> wp = Frequencies(plus, 16), wm = Frequencies(minus, 16);
    // One-sided differences (h1 = 1e-5 p, truncation ~1e-5 of the slope) of the sorted roots:
    // a double root split by the change has branches whose slopes, ascending, are its
    // directional derivatives when the change moves them apart or keeps them together.
    const double h1 = 1e-5 * std::abs(value);
    Network<double> forward_net = net;
    forward_net.Parameter(names[p]) = value + h1;
    const std::vector<double> wf = Frequencies(forward_net, 16);
    for (int i = 6; i < 16; ++i) {
      const double exact = g.d_omega(i, p);
      const double scale = w0[i] / std::abs(value);  // d omega / dp of order omega / p
      if (!g.directional[i]) {
        const double fd = (wp[i] - wm[i]) / (2.0 * h);
        EXPECT_NEAR(exact / scale, fd / scale, 2e-6) << names[p] << " mode " << i;
      } else {
        const double forward = (wf[i] - w0[i]) / h1;
        EXPECT_NEAR(exact / scale, forward / scale, 5e-5) << names[p] << " mode " << i;
      }
    }
  }
  // Mass scaling: d omega / d m_beam2 < 0 for every simple elastic mode.
  for (int i = 6; i < 16; ++i) {
    if (!g.directional[i]) {
      EXPECT_LT(g.d_omega(i, 2), 0.0);
    }
  }
}

TEST(NetworkModeGradients, ShapesAtPointsAgainstCentralDifferences) {
  // A space truss tower made unsymmetric (no repeated roots): the first four modes' twelve
  // quantities at two points of oblique members, unit generalised mass, in member properties,
  // a foundation and node coordinates, against central differences of re-solved modes.
  Network<double> tower = SpaceTrussTower(2, 1.0);
  tower.Parameter("m3.EIx") *= 1.3;
  tower.Parameter("m7.m") *= 1.2;
  tower.Parameter("m17.ky") = 2.0e3;
  // n1_1.z lengthens m2, on which a point stays at its s.
  const std::vector<std::string> names = {"m3.EIx", "m5.EA",  "m2.m",   "m17.ky",
                                          "m9.Ip",  "n1_2.x", "m17.GJ", "n1_1.z"};
  const std::vector<NetworkMemberPoint> points = {{tower.FindMember("m17"), 0.3, -1},
                                                  {tower.FindMember("m2"), 0.7, -1}};
  FrequencyRequest request;
  request.count = 4;
  auto modes_of = [&](const Network<double>& net) {
    const NetworkModes m = ComputeNetworkModes(net, request);
    EXPECT_EQ(m.status, ComputationStatus::kSuccess) << m.message;
    return m;
  };
  const NetworkModes base = modes_of(tower);
  for (int i = 0; i < 4; ++i) {
    const NetworkMode& mode = base.modes[i];
    ASSERT_EQ(mode.multiplicity, 1) << i;
    const NetworkModePointGradients g = NetworkModePointDerivatives(tower, mode, points, names);
    ASSERT_EQ(g.status, ComputationStatus::kSuccess) << g.message;
    EXPECT_NEAR(g.generalised_mass, 1.0, 1e-10) << "mode " << i;
    const double scale = g.values.cwiseAbs().maxCoeff();
    // A re-solved mode with the base mode's sign (node displacements in phase).
    auto shape = [&](const Network<double>& net) {
      const NetworkModes m = modes_of(net);
      const NetworkMode& mi = m.modes[i];
      const double sign =
          (mi.node_displacements.array() * mode.node_displacements.array()).sum() < 0 ? -1.0 : 1.0;
      return Eigen::MatrixXd(sign * NetworkModeAtPoints(net, mi, points));
    };
    for (size_t j = 0; j < names.size(); ++j) {
      const double p = tower.Parameter(names[j]);
      // A node coordinate moves the members' axial forces with a large third derivative: the
      // plain central difference at a relative step of 1e-5 is still 2e-6 off d Fz / dx,
      // while at 1e-6 the re-solved axial forces' rounding (~1e-13 of EA / L |u|) is 1e-5 of
      // some derivatives. The five-point stencil (error h^4 f^(5) / 30) at 1e-5 has neither.
      const double h = 1e-5 * std::max(std::abs(p), 1.0);
      auto shifted = [&](double by) {
        Network<double> net = tower;
        net.Parameter(names[j]) += by;
        return shape(net);
      };
      const Eigen::MatrixXd fd = FivePointDifference<Eigen::MatrixXd>(
          shifted(h), shifted(-h), shifted(2.0 * h), shifted(-2.0 * h), h);
      for (size_t pt = 0; pt < points.size(); ++pt)
        for (int q = 0; q < 12; ++q)
          EXPECT_NEAR(g.d_values[pt](q, j), fd(pt, q),
                      1e-6 * (std::abs(fd(pt, q)) + scale / std::max(std::abs(p), 1.0)))
              << "mode " << i << " " << names[j] << " point " << pt << " quantity " << q;
    }
  }
}

TEST(NetworkModeGradients, CantileverShapeScalesAsTheClosedForm) {
  // The unit-mass cantilever shape phi(beta s) / sqrt(m L) does not depend on EI, and scales as
  // m^(-1/2): d w / d EIx = 0, d w / d m = -w / (2 m), d omega / d m = -omega / (2 m).
  const Section<double> s{3e6, 4e3, 2.0e3, 7.0e3, 1.3, 0.02};
  const Network<double> net = test::Cantilever(Eigen::Vector3d::Zero(),
                                               2.4 * Eigen::Vector3d(0.3, -0.4, 0.866).normalized(),
                                               Eigen::Vector3d(1.0, 0.2, 0.0), s);
  FrequencyRequest request;
  request.count = 6;
  const NetworkModes modes = ComputeNetworkModes(net, request);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  const std::vector<NetworkMemberPoint> points = {{0, 0.9, -1}, {0, 2.4, -1}};
  for (const NetworkMode& mode : modes.modes) {
    if (mode.kind != ModeKind::kBendingX) continue;
    const NetworkModePointGradients g =
        NetworkModePointDerivatives(net, mode, points, {"beam.EIx", "beam.m"});
    ASSERT_EQ(g.status, ComputationStatus::kSuccess) << g.message;
    EXPECT_NEAR(g.d_omega(1), -mode.omega / (2.0 * s.m), 1e-10 * mode.omega / s.m);
    for (int p = 0; p < 2; ++p)
      for (int q = 0; q < 3; ++q) {  // the displacements
        const double w = g.values(p, q), scale = g.values.leftCols(3).cwiseAbs().maxCoeff();
        EXPECT_NEAR(g.d_values[p](q, 0), 0.0, 1e-10 * scale / s.EIx);
        EXPECT_NEAR(g.d_values[p](q, 1), -w / (2.0 * s.m), 1e-10 * scale / s.m);
      }
  }
}

TEST(NetworkSensorModes, CantileverTransientAndItsDerivatives) {
  // An oblique cantilever with a sensor at its tip along the section axis e_x: bending-x modes
  // read phi(L) / sqrt(m L) = +-2 / sqrt(m L), every other mode 0 (its tip moves across e_x);
  // the transient response (seed 000 eq. 4.5) at 0.9 L on the dual sensor modes against
  // central differences of re-solved modes in EIx, m and the tip's coordinate.
  const Section<double> s{3e6, 4e3, 2.0e3, 7.0e3, 1.3, 0.02};
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.4, 0.866).normalized(), ref(1.0, 0.2, 0.0);
  const double L = 2.4;
  const Network<double> net = test::Cantilever(Eigen::Vector3d::Zero(), L * axis, ref, s);
  const Eigen::Vector3d ex = Geometry(net, 0).R.row(0).transpose();
  const NetworkMemberPoint tip{0, L, -1};
  FrequencyRequest request;
  request.count = 5;
  auto modes_of = [&](const Network<double>& n) {
    const NetworkModes m = ComputeNetworkModes(n, request);
    EXPECT_EQ(m.status, ComputationStatus::kSuccess) << m.message;
    return m.modes;
  };
  const std::vector<NetworkMode> modes = modes_of(net);
  const SensorModes<double> values = NetworkSensorModes(net, modes, tip, ex);
  for (size_t i = 0; i < modes.size(); ++i) {
    const double expected = modes[i].kind == ModeKind::kBendingX ? 2.0 / std::sqrt(s.m * L) : 0.0;
    EXPECT_NEAR(std::abs(values.shape[i]), expected, 1e-9 / std::sqrt(s.m * L)) << i;
  }
  const std::vector<std::string> names = {"beam.EIx", "beam.m", "tip.z"};
  // The sensor of the transient inside the span: a point stays at its s while tip.z changes L.
  const NetworkMemberPoint sensor{0, 0.9 * L, -1};
  const SensorModes<Dual> dual = NetworkSensorModesWithDerivatives(net, modes, sensor, ex, names);
  const std::vector<double> A = {0.02, -0.004, 0.003, 0.001, -0.0005},
                            B = {0.0, 0.002, -0.001, 0.0005, 0.0002};
  const double b = 0.3, t = 0.7;
  auto transient = [&](const SensorModes<double>& m) {
    return TransientResponse(m, b, A, B, {t})[0];
  };
  std::vector<Dual> Ad, Bd;
  for (size_t i = 0; i < A.size(); ++i) {
    Ad.push_back(MakeConstant(A[i], 3));
    Bd.push_back(MakeConstant(B[i], 3));
  }
  const Dual y = TransientResponse(dual, MakeConstant(b, 3), Ad, Bd, {t})[0];
  EXPECT_NEAR(y.value(), transient(NetworkSensorModes(net, modes, sensor, ex)),
              1e-15 * std::abs(y.value()));
  for (int j = 0; j < 3; ++j) {
    const double p = net.Parameter(names[j]), h = 1e-6 * std::max(std::abs(p), 1.0);
    auto y_at = [&](double dp) {
      Network<double> n = net;
      n.Parameter(names[j]) += dp;
      std::vector<NetworkMode> m = modes_of(n);
      for (size_t i = 0; i < m.size(); ++i)  // the base modes' signs
        if ((m[i].node_displacements.array() * modes[i].node_displacements.array()).sum() < 0)
          m[i].node_displacements = -m[i].node_displacements, m[i].u = -m[i].u;
      return transient(NetworkSensorModes(n, m, sensor, ex));
    };
    const double fd = (y_at(h) - y_at(-h)) / (2.0 * h);
    EXPECT_NEAR(y.derivatives()(j), fd,
                1e-6 * (std::abs(fd) + std::abs(y.value()) / std::max(std::abs(p), 1.0)))
        << names[j];
  }
}

TEST(NetworkMergedRuns, ThousandEqualMembersKeepEveryRootAndEveryMembersDerivative) {
  // A uniform cantilever cut into 1000 members is one beam to the solver: the first 40 roots
  // (x and y bending, torsion, axial) keep full accuracy (unmerged, the pieces' stiffness
  // 12 EI / l^3 = 1.2e10 would round them away at 1e-4).
  const double L = 1.0;
  const Section<double> s{2.0e3, 50.0, 1.0, 2.3, 1.0, 0.05};
  const int members = 1000;
  const Network<double> net = test::CutCantilever(members, L, s);
  // (omega, family): 0 x bending, 1 y bending, 2 torsion, 3 axial.
  std::vector<std::pair<double, int>> closed;
  for (int n = 1; n <= 40; ++n) {
    const double x = static_cast<double>(test::CantileverRoot(n));
    closed.push_back({x * x * std::sqrt(s.EIx / s.m) / (L * L), 0});
    closed.push_back({x * x * std::sqrt(s.EIy / s.m) / (L * L), 1});
    const double q = (2 * n - 1) * M_PI / 2 / L;
    closed.push_back({q * std::sqrt(s.GJ / s.Ip), 2});
    closed.push_back({q * std::sqrt(s.EA / s.m), 3});
  }
  std::sort(closed.begin(), closed.end());
  closed.resize(40);
  std::vector<double> expected;
  for (const auto& [w, family] : closed) expected.push_back(w);
  FrequencyRequest request;
  request.count = 40;
  NetworkOperator op(net);
  const NetworkModes modes = ComputeNetworkModes(op, request);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  const double worst = test::WorstRelativeError(modes.frequencies, expected, 1e-10);
  RecordProperty("worst_relative_error", std::to_string(worst));
  // The modes live on the members (read back from the merged beam's exact field): every
  // member's stiffness and mass derivatives, summed, are those of the whole beam, omega / (2 EI)
  // for its bending plane and -omega / (2 m) (omega ~ sqrt(EI / m), sqrt(EA / m)). On 100
  // members (the sums of 1000 take half a minute). Each member's u^T K_p u is a quadratic
  // form of its end displacements with entries up to 12 EI / l^3 = 1.2e7 against a strain
  // energy of order EI w''^2 l: about eps 1e8 of it is rounding, 1e-7 of the sums.
  const int few = 100;
  const Network<double> short_net = test::CutCantilever(few, L, s);
  const NetworkModes short_modes = ComputeNetworkModes(short_net, request);
  ASSERT_EQ(short_modes.status, ComputationStatus::kSuccess) << short_modes.message;
  std::vector<std::string> names;
  for (int i = 0; i < few; ++i) names.push_back("m" + std::to_string(i) + ".EIx");
  for (int i = 0; i < few; ++i) names.push_back("m" + std::to_string(i) + ".m");
  const NetworkFrequencyGradients g = NetworkFrequencyDerivatives(short_net, short_modes, names);
  for (int i = 0; i < 40; ++i) {
    const double w = short_modes.frequencies.omega[i];
    const int family = closed[i].second;
    ASSERT_FALSE(g.directional[i]) << i;
    const double d_EIx = g.d_omega.row(i).head(few).sum();
    const double d_m = g.d_omega.row(i).tail(few).sum();
    EXPECT_NEAR(d_EIx, family == 0 ? w / (2.0 * s.EIx) : 0.0, 1e-7 * w / s.EIx) << i;
    EXPECT_NEAR(d_m, family == 2 ? 0.0 : -w / (2.0 * s.m), 1e-7 * w / s.m) << i;
  }
}

}  // namespace
}  // namespace holzer
