// Plane networks (Network::solved, a subset of the six node DOFs): a beam solved in (uy, rz)
// has the Euler spectra and nothing else, a member in a plane frame solved in (ux, uy, rz) its
// in-plane bending and axial spectra; the roots of a space frame lying in a plane are the union
// of its in-plane and out-of-plane roots; rigid motions are the in-plane ones; members, bodies,
// springs and loads that would couple the plane to the rest are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/network/network_modes.hpp"
#include "core/network/network_operator.hpp"
#include "core/network/network_response.hpp"
#include "tests/core/network/line_networks.hpp"
#include "tests/support/beam_roots.hpp"

namespace holzer {
namespace {

using test::CantileverRoot;
using test::ClampedClampedRoot;
using test::WorstRelativeError;

constexpr double kPlaneClosedForm = 1e-10;                                      // relative
constexpr std::array<bool, 6> kBeamXY{false, true, false, false, false, true};  // uy, rz
constexpr std::array<bool, 6> kFrameXY{true, true, false, false, false, true};  // ux, uy, rz
constexpr std::array<bool, 6> kOutOfXY{false, false, true, true, true, false};  // uz, rx, ry

/// A section whose only nonzero properties are those of bending along e_x (EIx, m).
Section<double> BendingXOnly(double EI, double m) {
  Section<double> s{};
  s.EIx = EI;
  s.m = m;
  return s;
}

/// A cantilever from the origin to `tip`, clamped at the origin, solved in `solved`.
Network<double> PlaneCantilever(const Eigen::Vector3d& tip, const Eigen::Vector3d& ref,
                                const Section<double>& s, const std::array<bool, 6>& solved) {
  Network<double> net;
  net.nodes = {{"root", Eigen::Vector3d::Zero()}, {"tip", tip}};
  net.members.push_back({"beam", 0, 1, s, ref, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  NetworkSupport clamp;
  clamp.node = 0;
  clamp.fixed.fill(true);
  net.supports.push_back(clamp);
  net.solved = solved;
  return net;
}

TEST(PlaneNetwork, BeamSolvedInUyRzHasTheEulerCantileverSpectrumOnly) {
  // Bending along e_x = global y, rotation about e_y = global z: (w, theta) = (uy, rz); the
  // other motions' properties are zero and take no part.
  const double L = 1.5, EI = 2.0, m = 0.5;
  const Network<double> net =
      PlaneCantilever({L, 0.0, 0.0}, {0.0, 1.0, 0.0}, BendingXOnly(EI, m), kBeamXY);
  FrequencyRequest request;
  request.count = 40;
  const FrequencyResult r = NetworkNaturalFrequencies(net, request);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  std::vector<double> expected;
  for (int n = 1; n <= 40; ++n)
    expected.push_back(static_cast<double>(std::pow(CantileverRoot(n), 2)) *
                       std::sqrt(EI / (m * std::pow(L, 4))));
  WorstRelativeError(r, expected, kPlaneClosedForm);
  EXPECT_EQ(NumberNetworkDofs(net).n_dofs, 2);  // the tip's uy, rz
}

TEST(PlaneNetwork, ObliqueMemberOfAPlaneFrameHasItsInPlaneBendingAndAxialSpectra) {
  // Along (cos a, sin a, 0) with e_x = z: bending along e_y (in the plane, EIy) and the axial
  // rod are solved; bending along z (EIx) and torsion are not, whatever their properties.
  const double L = 2.0, a = 0.6, EIy = 3.0, EA = 400.0, m = 1.5;
  Section<double> s{};
  s.EIy = EIy;
  s.EA = EA;
  s.m = m;
  s.EIx = 1.7;  // not solved: must not appear
  s.GJ = 0.0;   // not solved: may be zero
  const Network<double> net = PlaneCantilever(L * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0),
                                              {0.0, 0.0, 1.0}, s, kFrameXY);
  const double w_bend = std::sqrt(EIy / (m * std::pow(L, 4)));
  const double w_rod = std::sqrt(EA / m) / L;
  FrequencyRequest request;
  request.max_omega = 3000.0 * w_bend;
  std::vector<double> expected;
  for (int n = 1;; ++n) {
    const double w = static_cast<double>(std::pow(CantileverRoot(n), 2)) * w_bend;
    if (w > request.max_omega) break;
    expected.push_back(w);
  }
  for (int n = 1;; ++n) {
    const double w = (n - 0.5) * M_PI * w_rod;
    if (w > request.max_omega) break;
    expected.push_back(w);
  }
  ASSERT_GT(expected.size(), 30u);
  const FrequencyResult r = NetworkNaturalFrequencies(net, request);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  WorstRelativeError(r, expected, kPlaneClosedForm);
}

/// A portal frame in the x-y plane (columns of height h along y, a beam of span b on top),
/// clamped at both feet, a body at the top left corner, a spring at the top right, sections
/// with e_x = z (in-plane bending along e_y) and all properties given, solved in `solved`.
Network<double> PortalFrame(const std::array<bool, 6>& solved) {
  const double h = 3.0, b = 4.0;
  Section<double> column{2.0e4, 900.0, 700.0, 1100.0, 2.0, 0.05};
  Section<double> beam{3.0e4, 700.0, 500.0, 1500.0, 2.5, 0.04};
  Network<double> net;
  net.nodes = {{"foot_l", {0.0, 0.0, 0.0}},
               {"top_l", {0.0, h, 0.0}},
               {"top_r", {b, h, 0.0}},
               {"foot_r", {b, 0.0, 0.0}}};
  const Eigen::Vector3d z(0.0, 0.0, 1.0), o = Eigen::Vector3d::Zero();
  net.members = {{"col_l", 0, 1, column, z, o, o},
                 {"top", 1, 2, beam, z, o, o},
                 {"col_r", 3, 2, column, z, o, o}};
  NetworkBody<double> body;
  body.name = "mass";
  body.node = 1;
  body.m = 3.0;
  body.Jxx = 0.4, body.Jyy = 0.5, body.Jzz = 0.7;
  body.c = Eigen::Vector3d::Zero();
  net.bodies.push_back(body);
  Vector6<double> k;
  k << 50.0, 80.0, 60.0, 5.0, 7.0, 9.0;
  for (int i = 0; i < 6; ++i)
    if (!solved[i]) k(i) = 0.0;
  net.springs.push_back({"spring", 2, k});
  NetworkSupport clamp;
  clamp.fixed.fill(true);
  for (int node : {0, 3}) {
    clamp.node = node;
    net.supports.push_back(clamp);
  }
  net.solved = solved;
  return net;
}

TEST(PlaneNetwork, SpaceFrameInAPlaneHasTheUnionOfItsInPlaneAndOutOfPlaneRoots) {
  FrequencyRequest request;
  request.max_omega = 3000.0;
  Network<double> full = PortalFrame(kAllNodeDofs);
  full.springs[0].k << 50.0, 80.0, 60.0, 5.0, 7.0, 9.0;
  const FrequencyResult all = NetworkNaturalFrequencies(full, request);
  const FrequencyResult in = NetworkNaturalFrequencies(PortalFrame(kFrameXY), request);
  const FrequencyResult out = NetworkNaturalFrequencies(PortalFrame(kOutOfXY), request);
  for (const FrequencyResult* r : {&all, &in, &out})
    ASSERT_EQ(r->status, ComputationStatus::kSuccess) << r->message;
  ASSERT_GT(in.omega.size(), 10u);
  ASSERT_GT(out.omega.size(), 10u);
  std::vector<double> both = in.omega;
  both.insert(both.end(), out.omega.begin(), out.omega.end());
  WorstRelativeError(all, both, kPlaneClosedForm);
}

TEST(PlaneNetwork, FreeBeamInAPlaneHasTwoRigidModesThenTheFreeFreeSpectrum) {
  const double L = 2.0, EI = 5.0, m = 0.8;
  Network<double> net =
      PlaneCantilever({L, 0.0, 0.0}, {0.0, 1.0, 0.0}, BendingXOnly(EI, m), kBeamXY);
  net.supports.clear();
  EXPECT_EQ(NetworkRigidBodyModeCount(net), 2);  // translation uy, rotation rz
  FrequencyRequest request;
  request.count = 22;
  const FrequencyResult r = NetworkNaturalFrequencies(net, request);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  std::vector<double> expected = {0.0, 0.0};
  for (int n = 1; n <= 20; ++n)
    expected.push_back(static_cast<double>(std::pow(ClampedClampedRoot(n), 2)) *
                       std::sqrt(EI / (m * std::pow(L, 4))));
  WorstRelativeError(r, expected, kPlaneClosedForm);
}

TEST(PlaneNetwork, StaticTipLoadAndUniformLoadOnAPlaneCantilever) {
  const double L = 1.5, EI = 2.0, P = 0.3, q = 0.7;
  const Network<double> net =
      PlaneCantilever({L, 0.0, 0.0}, {0.0, 1.0, 0.0}, BendingXOnly(EI, 0.5), kBeamXY);
  NodeLoad tip;
  tip.node = 1;
  tip.load(1) = P;
  const NetworkResponse point = NetworkStaticDeflection(net, {tip});
  ASSERT_EQ(point.status, ComputationStatus::kSuccess) << point.message;
  EXPECT_NEAR(point.node_displacements(1, 1) / (P * std::pow(L, 3) / (3.0 * EI)), 1.0, 1e-13);
  EXPECT_NEAR(point.node_displacements(1, 5) / (P * L * L / (2.0 * EI)), 1.0, 1e-13);
  const NetworkResponse uniform =
      NetworkHarmonicResponse(net, 0.0, {}, {{0, Eigen::Vector3d(0.0, q, 0.0)}});
  ASSERT_EQ(uniform.status, ComputationStatus::kSuccess) << uniform.message;
  EXPECT_NEAR(uniform.node_displacements(1, 1) / (q * std::pow(L, 4) / (8.0 * EI)), 1.0, 1e-13);
}

/// The message of the std::invalid_argument that f throws ("" if none).
template <class F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(PlaneNetwork, RefusesWhatWouldCoupleThePlaneToTheRest) {
  // A member across the plane (along z): its bending moves ux with ry.
  Network<double> across = PlaneCantilever({0.0, 0.0, 1.0}, {1.0, 0.0, 0.0},
                                           Section<double>{1, 1, 1, 1, 1, 1}, kFrameXY);
  EXPECT_NE(ErrorOf([&] { across.Validate(); }).find("lies out of the plane"), std::string::npos);
  // A spring on uz; a body whose c.g. lies off the plane (couples ux to ry).
  Network<double> spring = PortalFrame(kFrameXY);
  spring.springs[0].k(2) = 1.0;
  EXPECT_NE(ErrorOf([&] { spring.Validate(); }).find("a stiffness on uz"), std::string::npos);
  Network<double> body = PortalFrame(kFrameXY);
  body.bodies[0].c = Eigen::Vector3d(0.0, 0.0, 0.1);
  EXPECT_NE(ErrorOf([&] { body.Validate(); }).find("couples the solved DOF"), std::string::npos);
  // A load along z and a distributed load across the plane.
  const Network<double> frame = PortalFrame(kFrameXY);
  NodeLoad fz;
  fz.node = 1;
  fz.load(2) = 1.0;
  EXPECT_NE(ErrorOf([&] { NetworkStaticDeflection(frame, {fz}); }).find("a load on uz"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] {
              NetworkHarmonicResponse(frame, 0.0, {}, {{1, Eigen::Vector3d(0.0, 0.0, 1.0)}});
            }).find("does not solve"),
            std::string::npos);
  // The solved motions' properties must be positive; the others only >= 0.
  Network<double> no_EA = PortalFrame(kFrameXY);
  no_EA.members[1].section.EA = 0.0;
  EXPECT_NE(ErrorOf([&] { no_EA.Validate(); }).find("expected EA > 0"), std::string::npos);
  Network<double> no_GJ = PortalFrame(kFrameXY);
  no_GJ.members[1].section.GJ = 0.0;
  EXPECT_EQ(ErrorOf([&] { no_GJ.Validate(); }), "");
}

}  // namespace
}  // namespace holzer
