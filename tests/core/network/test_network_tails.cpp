// Tails (semi-infinite members) on networks: an oblique infinite beam made of one member and
// two tails is Hetenyi's beam on a Winkler foundation in either bending plane and the infinite
// rod on its foundation statically, and the radiating closed form above the cut-off; loads and
// points on the tails themselves; the spectrum of a network with tails is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "core/foundation/dynamic_closed_forms.hpp"
#include "core/foundation/winkler_closed_forms.hpp"
#include "core/network/network_operator.hpp"
#include "core/network/network_response.hpp"

namespace holzer {
namespace {

const Eigen::Vector3d kAxis = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
const Eigen::Vector3d kRef(0.3, 0.4, 2.0);
const Eigen::Vector3d kCentre(0.2, 0.1, -0.3);

Section<double> RailSection() {
  Section<double> s{1e9, 1e6, 2e6, 5e6, 60.0, 2.0};
  s.kx = 4e7;
  s.ky = 9e7;
  s.kz = 3e8;
  s.krz = 1e5;
  return s;
}

/// One member from kCentre - 1.5 axis to kCentre + 2 axis and a tail at each end leading away
/// along the axis: an infinite uniform beam, every motion on its foundation.
Network<double> ObliqueInfiniteBeam() {
  Network<double> net;
  net.name = "oblique_rail";
  net.nodes = {{"a", kCentre - 1.5 * kAxis}, {"b", kCentre + 2.0 * kAxis}};
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  net.members.push_back({"rail", 0, 1, RailSection(), kRef, o, o});
  net.tails.push_back({"left", 0, -kAxis, RailSection(), kRef, o});
  net.tails.push_back({"right", 1, kAxis, RailSection(), kRef, o});
  return net;
}

/// The member's section axes e_x, e_y (global).
Eigen::Vector3d SectionAxis(const Network<double>& net, int row) {
  return Geometry(net, 0).R.row(row).transpose();
}

struct Probe {
  NetworkMemberPoint at;
  double x;  // along the axis from the load
};

/// The load at rail@0.7; probes on the member and on both tails.
const std::vector<Probe> kProbes = {{{0, 1.2, -1}, 0.5},
                                    {{-1, 0.9, 1}, 2.8 + 0.9},
                                    {{-1, 1.1, 0}, -(0.7 + 1.1)},
                                    {{0, 0.7, -1}, 0.0}};

std::vector<NetworkMemberPoint> ProbePoints() {
  std::vector<NetworkMemberPoint> at;
  for (const Probe& p : kProbes) at.push_back(p.at);
  return at;
}

TEST(NetworkTails, ObliqueInfiniteBeamIsHetenyisBeamInEitherPlaneAndTheInfiniteRod) {
  const Network<double> net = ObliqueInfiniteBeam();
  const Section<double> s = RailSection();
  const double P = 1e5;
  for (int plane = 0; plane < 2; ++plane) {
    SCOPED_TRACE(plane == 0 ? "bending along e_x" : "bending along e_y");
    const Eigen::Vector3d e = SectionAxis(net, plane);
    MemberPointLoad load;
    load.at = {0, 0.7, -1};
    load.load.head<3>() = P * e;
    const NetworkPointResponse r = NetworkResponseAtPoints(net, 0.0, {}, {load}, ProbePoints());
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    EXPECT_FALSE(r.complex);
    const WinklerBeam<double> beam{plane == 0 ? s.EIx : s.EIy, plane == 0 ? s.kx : s.ky};
    const double beta = WinklerBeta(beam), w_scale = P * beta / (2.0 * beam.k);
    for (size_t i = 0; i < kProbes.size(); ++i) {
      const RailResponse<double> ref = InfiniteBeamPointLoad(beam, P, kProbes[i].x);
      const Eigen::Vector3d u = r.point_displacements.row(i).head<3>().transpose();
      EXPECT_NEAR(u.dot(e), ref.w, 1e-11 * w_scale) << "probe " << i;
      EXPECT_NEAR(u.dot(kAxis), 0.0, 1e-11 * w_scale) << "probe " << i;
    }
  }
  // A force along the axis: u = F / (2 sqrt(EA kz)) e^(-gamma |x|), gamma = sqrt(kz / EA).
  MemberPointLoad axial;
  axial.at = {0, 0.7, -1};
  axial.load.head<3>() = P * kAxis;
  const NetworkPointResponse r = NetworkResponseAtPoints(net, 0.0, {}, {axial}, ProbePoints());
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  const double u0 = P / (2.0 * std::sqrt(s.EA * s.kz)), gamma = std::sqrt(s.kz / s.EA);
  for (size_t i = 0; i < kProbes.size(); ++i)
    EXPECT_NEAR(r.point_displacements.row(i).head<3>().dot(kAxis.transpose()),
                u0 * std::exp(-gamma * std::abs(kProbes[i].x)), 1e-11 * u0)
        << "probe " << i;
}

TEST(NetworkTails, AboveTheCutOffTheResponseRadiatesAsTheClosedForm) {
  const Network<double> net = ObliqueInfiniteBeam();
  const Section<double> s = RailSection();
  const double P = 1e5, omega = 1500.0;  // above sqrt(kx / m) = 816.5 rad/s
  const Eigen::Vector3d e = SectionAxis(net, 0);
  // The load on a tail this time: right@0.4, i.e. 2.8 + 0.4 from rail@0.7.
  MemberPointLoad load;
  load.at = {-1, 0.4, 1};
  load.load.head<3>() = P * e;
  const NetworkPointResponse r = NetworkResponseAtPoints(net, omega, {}, {load}, ProbePoints());
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  EXPECT_TRUE(r.complex);
  const double kappa = std::pow((s.m * omega * omega - s.kx) / s.EIx, 0.25);
  const double scale = P / (4.0 * s.EIx * kappa * kappa * kappa);
  for (size_t i = 0; i < kProbes.size(); ++i) {
    const double x = kProbes[i].x - (2.8 + 0.4);
    const RailResponse<std::complex<double>> ref =
        InfiniteBeamHarmonicPointLoad(s.EIx, s.m, s.kx, omega, P, x);
    const std::complex<double> w(r.point_displacements.row(i).head<3>().dot(e.transpose()),
                                 r.point_displacements_imag.row(i).head<3>().dot(e.transpose()));
    EXPECT_NEAR(std::abs(w - ref.w), 0.0, 1e-10 * scale) << "probe " << i;
  }
}

TEST(NetworkTails, SpectrumIsRefusedAndFoundationsHoldTheRigidMotions) {
  const Network<double> net = ObliqueInfiniteBeam();
  EXPECT_EQ(NetworkRigidBodyModeCount(net), 0);
  FrequencyRequest request;
  request.count = 3;
  try {
    NetworkNaturalFrequencies(net, request);
    ADD_FAILURE() << "natural frequencies of a network with tails";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("spectrum is continuous"), std::string::npos) << e.what();
  }
  // Without the axial foundation the rigid translation along the axis is free.
  Network<double> sliding = net;
  sliding.members[0].section.kz = 0.0;
  for (NetworkTail<double>& t : sliding.tails) t.section.kz = 0.0;
  EXPECT_EQ(NetworkRigidBodyModeCount(sliding), 1);
  Network<double> bad = net;
  bad.tails[0].section.F0 = 1.0;
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace holzer
