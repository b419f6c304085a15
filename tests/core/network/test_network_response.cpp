// Harmonic response of 3-D networks, K(omega) u = f with every member exact: the Mini-MAST
// driving-point receptance against its modal expansion (the mode-acceleration sum, with a
// rigorous bound on the truncated modes), Maxwell-Betti reciprocity between nodes and between
// points along different oblique members of a space truss (static and harmonic, forces and
// moments), a free-free rod's and a point-loaded cantilever's closed forms, and what the
// solver refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "core/network/network_modes.hpp"
#include "core/network/network_response.hpp"
#include "core/network/reference_networks.hpp"
#include "tests/core/network/line_networks.hpp"

namespace holzer {
namespace {

constexpr double kRounding = 1e-10;     // relative slack of the modal bound's two sides
constexpr double kReciprocity = 1e-12;  // relative to the larger response
constexpr double kRodClosedForm = 1e-12;

/// f^T phi_i of each mode (unit generalised mass) for the loads.
std::vector<double> ModalLoads(const NetworkModes& modes, const std::vector<NodeLoad>& loads) {
  std::vector<double> p;
  for (const NetworkMode& mode : modes.modes) {
    double s = 0.0;
    for (const NodeLoad& l : loads) s += mode.node_displacements.row(l.node).dot(l.load);
    p.push_back(s);
  }
  return p;
}

/// f^T u for the response u (node rows) to the same loads.
double Work(const Eigen::MatrixXd& u, const std::vector<NodeLoad>& loads) {
  double s = 0.0;
  for (const NodeLoad& l : loads) s += u.row(l.node).dot(l.load);
  return s;
}

TEST(NetworkResponse, MiniMastDrivingPointIsItsModalExpansion) {
  // The exact K(omega)^-1 is the sum over all modes of phi phi^T / (w_i^2 - w^2) (unit
  // generalised mass), so the driving-point receptance h(w) = f^T u(w) of a load f is
  //   h(w) = h(0) + sum_i r_i w^2 / (w_i^2 (w_i^2 - w^2)),  r_i = (f^T phi_i)^2 >= 0
  // (the mode-acceleration form), and the modes above N leave a remainder R_N with
  //   0 <= R_N <= w^2 / (w_{N+1}^2 - w^2) (h(0) - sum_{i <= N} r_i / w_i^2)   for w < w_{N+1}.
  const Network<double> net = ClampedMiniMastNetwork();
  FrequencyRequest request;
  request.count = 41;
  const NetworkModes modes = ComputeNetworkModes(net, request);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  ASSERT_EQ(modes.modes.size(), 41u);
  // A lateral force, a vertical force and a torque at the tip, and a lateral force at bay 10.
  NodeLoad tip, bay;
  tip.node = 2;
  tip.load << 3.0, -1.0, 0.5, 0.0, 0.0, 40.0;
  bay.node = 1;
  bay.load << 0.0, 2.0, 0.0, 0.0, 0.0, 0.0;
  const std::vector<NodeLoad> loads = {tip, bay};
  const std::vector<double> p = ModalLoads(modes, loads);
  const NetworkResponse stat = NetworkStaticDeflection(net, loads);
  ASSERT_EQ(stat.status, ComputationStatus::kSuccess) << stat.message;
  const double h0 = Work(stat.node_displacements, loads);
  const std::vector<double>& w = modes.frequencies.omega;
  // Below the first root, between roots 2 and 3, and between roots 6 and 7.
  for (double omega : {0.5 * w[0], 0.5 * (w[2] + w[3]), 0.5 * (w[6] + w[7])}) {
    const NetworkResponse r = NetworkHarmonicResponse(net, omega, loads);
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    const double h = Work(r.node_displacements, loads);
    double previous_bound = INFINITY;
    for (int n : {10, 20, 40}) {
      double sum = h0, static_part = 0.0;
      for (int i = 0; i < n; ++i) {
        const double ri = p[i] * p[i], wi2 = w[i] * w[i];
        sum += ri * omega * omega / (wi2 * (wi2 - omega * omega));
        static_part += ri / wi2;
      }
      const double bound =
          omega * omega / (w[n] * w[n] - omega * omega) * std::max(h0 - static_part, 0.0);
      const double remainder = h - sum;
      const double slack = kRounding * (std::abs(h) + std::abs(h0));
      EXPECT_GE(remainder, -slack) << "omega " << omega << ", " << n << " modes";
      EXPECT_LE(remainder, bound + slack) << "omega " << omega << ", " << n << " modes";
      EXPECT_LE(bound, previous_bound);
      previous_bound = bound;
      std::printf("omega %8.3f rad/s, %2d modes: h %.10e, remainder %.2e, bound %.2e\n", omega, n,
                  h, remainder, bound);
    }
  }
}

TEST(NetworkResponse, ReciprocityBetweenObliqueMembersOfASpaceTruss) {
  // Maxwell-Betti: K(w) symmetric, so the response at B along b to a unit load at A along a
  // equals the response at A along a to a unit load at B along b, for forces and moments alike,
  // statically and at any w that is not a root.
  const Network<double> tower = SpaceTrussTower(3, 1.0);
  const int a = 5, b = static_cast<int>(tower.nodes.size()) - 2;
  FrequencyRequest request;
  request.count = 3;
  const FrequencyResult roots = NetworkNaturalFrequencies(tower, request);
  ASSERT_EQ(roots.status, ComputationStatus::kSuccess) << roots.message;
  Eigen::Matrix<double, 6, 1> da, db;
  da << 0.3, -1.0, 0.7, 0.2, 0.0, -0.4;  // a force and a moment at A
  db << -0.5, 0.4, 1.0, 0.0, 0.6, 0.1;
  for (double omega : {0.0, 0.6 * roots.omega[0], 0.5 * (roots.omega[1] + roots.omega[2])}) {
    NodeLoad la, lb;
    la.node = a, la.load = da;
    lb.node = b, lb.load = db;
    const NetworkResponse ra = NetworkHarmonicResponse(tower, omega, {la});
    const NetworkResponse rb = NetworkHarmonicResponse(tower, omega, {lb});
    ASSERT_EQ(ra.status, ComputationStatus::kSuccess) << ra.message;
    ASSERT_EQ(rb.status, ComputationStatus::kSuccess) << rb.message;
    const double ab = ra.node_displacements.row(b).dot(db);
    const double ba = rb.node_displacements.row(a).dot(da);
    EXPECT_NEAR(ab, ba, kReciprocity * std::max(std::abs(ab), std::abs(ba))) << omega;
    EXPECT_GT(std::abs(ab), 0.0);
  }
}

TEST(NetworkResponse, FreeFreeRodUnderAnAxialEndForce) {
  // A free skew member (six rigid modes: no static solution, but a harmonic one) pushed along
  // its axis at end a: the rod's condensed stiffness is -(EA / L) x tan x, x = w L sqrt(m / EA),
  // so u_a = -F L / (EA x tan x); bending and torsion stay at rest.
  const Section<double> s{2.0e3, 50.0, 1.0, 2.3, 1.0, 0.05};
  const test::SkewAxis skew;
  const double L = 1.3;
  Network<double> net;
  net.nodes = {{"a", skew.from}, {"b", skew.To(L)}};
  net.members.push_back(
      {"rod", 0, 1, s, skew.ref, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  NodeLoad push;
  push.node = 0;
  const double F = 2.5;
  push.load.head<3>() = F * skew.dir;
  EXPECT_THROW(NetworkStaticDeflection(net, {push}), std::invalid_argument);
  for (double x : {0.3, 1.2, 2.0}) {
    const double omega = x / (L * std::sqrt(s.m / s.EA));
    const NetworkResponse r = NetworkHarmonicResponse(net, omega, {push});
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    const Eigen::Vector3d ua = r.node_displacements.row(0).head<3>().transpose();
    const double expected = -F * L / (s.EA * x * std::tan(x));
    EXPECT_NEAR(ua.dot(skew.dir) / expected, 1.0, kRodClosedForm) << x;
    EXPECT_LT((ua - ua.dot(skew.dir) * skew.dir).norm(), kRodClosedForm * std::abs(expected));
    EXPECT_LT(r.node_displacements.row(0).tail<3>().norm(), kRodClosedForm * std::abs(expected));
  }
  EXPECT_THROW(NetworkHarmonicResponse(net, -1.0, {push}), std::invalid_argument);
  EXPECT_THROW(NetworkHarmonicResponse(net, NAN, {push}), std::invalid_argument);
}

TEST(NetworkResponse, LoadsAndOutputsAtPointsAlongASkewCantilever) {
  // A skew cantilever loaded at s = a in local axes (forces along e_x, e_y, e_z and a torque
  // about e_z): Euler-Bernoulli statics give displacements and stress resultants; at the load
  // and at the tip,
  //   w(a) = P a^3 / (3 EI),  w(L) = P a^2 (3 L - a) / (6 EI),  u_z = P a / EA,  phi = T a / GJ
  // in each bending plane with its own EI; at s = L the point is the tip node.
  const Section<double> s{2.0e3, 50.0, 1.0, 2.3, 1.0, 0.05};
  const test::SkewAxis skew;
  const double L = 1.7, a = 0.65;
  Network<double> net;
  net.nodes = {{"root", skew.from}, {"tip", skew.To(L)}};
  net.members.push_back(
      {"beam", 0, 1, s, skew.ref, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  NetworkSupport clamp;
  clamp.node = 0;
  clamp.fixed.fill(true);
  net.supports.push_back(clamp);
  const Eigen::Matrix3d R = Geometry(net, 0).R;
  const Eigen::Vector3d P(0.8, -1.1, 3.0);
  const double T = 0.4;
  MemberPointLoad load;
  load.at = {0, a};
  load.load.head<3>() = R.transpose() * P;
  load.load.tail<3>() = R.transpose() * Eigen::Vector3d(0.0, 0.0, T);
  const NetworkPointResponse r = NetworkResponseAtPoints(net, 0.0, {}, {load}, {{0, a}, {0, L}});
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  const Eigen::Vector3d ua = R * r.point_displacements.row(0).head<3>().transpose();
  const Eigen::Vector3d uL = R * r.point_displacements.row(1).head<3>().transpose();
  const Eigen::Vector3d rL = R * r.point_displacements.row(1).tail<3>().transpose();
  const double EI[2] = {s.EIx, s.EIy};
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(ua(k) / (P(k) * std::pow(a, 3) / (3 * EI[k])), 1.0, kRodClosedForm) << k;
    EXPECT_NEAR(uL(k) / (P(k) * a * a * (3 * L - a) / (6 * EI[k])), 1.0, kRodClosedForm) << k;
  }
  EXPECT_NEAR(uL(2) / (P(2) * a / s.EA), 1.0, kRodClosedForm);
  EXPECT_NEAR(rL(2) / (T * a / s.GJ), 1.0, kRodClosedForm);
  // Stress resultants in local axes: between the root and the load the part beyond carries P
  // and T, so (F, M) = (P, (a - s) e_z x P + T e_z); beyond the load and at the free tip, 0.
  const NetworkPointResponse f =
      NetworkResponseAtPoints(net, 0.0, {}, {load}, {{0, 0.0}, {0, 0.3}, {0, 1.2}, {0, L}});
  ASSERT_EQ(f.status, ComputationStatus::kSuccess) << f.message;
  const double scale = P.norm() * L;
  for (int row = 0; row < 2; ++row) {
    const double arm = a - (row == 0 ? 0.0 : 0.3);
    Eigen::Matrix<double, 6, 1> expected;
    expected << P, arm * Eigen::Vector3d::UnitZ().cross(P) + T * Eigen::Vector3d::UnitZ();
    EXPECT_LT((f.point_resultants.row(row).transpose() - expected).norm(), kRodClosedForm * scale)
        << "row " << row << ": " << f.point_resultants.row(row);
  }
  for (int row = 2; row < 4; ++row)
    EXPECT_LT(f.point_resultants.row(row).norm(), kRodClosedForm * scale) << "row " << row;
  // The tip point is the tip node of the network's own response.
  NodeLoad same;
  same.node = 1;
  same.load = load.load;
  const NetworkPointResponse at_tip = NetworkResponseAtPoints(net, 0.0, {same}, {}, {{0, L}});
  const NetworkResponse node = NetworkStaticDeflection(net, {same});
  EXPECT_LT((at_tip.point_displacements.row(0) - node.node_displacements.row(1)).norm(),
            kReciprocity * node.node_displacements.row(1).norm());
  // Points off the member are refused.
  EXPECT_THROW(NetworkResponseAtPoints(net, 0.0, {}, {load}, {{0, L * 1.01}}),
               std::invalid_argument);
  EXPECT_THROW(NetworkResponseAtPoints(net, 0.0, {}, {load}, {{3, 0.1}}), std::invalid_argument);
}

TEST(NetworkResponse, ReciprocityBetweenPointsOnDifferentObliqueMembers) {
  // Maxwell-Betti between interior points of two oblique members of a space truss (and a point
  // at an end offset), forces and moments, statically and at two frequencies.
  Network<double> tower = SpaceTrussTower(2, 1.0);
  // Diagonals above the clamped base (not along a global axis, neither end held).
  std::vector<int> diagonals;
  for (size_t i = 0; i < tower.members.size(); ++i) {
    const MemberGeometry<double> g = Geometry(tower, static_cast<int>(i));
    const Eigen::Vector3d axis = (g.end_b - g.end_a) / g.L;
    if (g.end_a.z() > 0.5 && g.end_b.z() > 0.5 && axis.cwiseAbs().maxCoeff() < 0.99)
      diagonals.push_back(static_cast<int>(i));
  }
  ASSERT_GE(diagonals.size(), 3u);
  const int ma = diagonals.front(), mb = diagonals.back(), mc = diagonals[1];
  tower.members[mc].offset_b = Eigen::Vector3d(0.02, -0.01, 0.03);
  const NetworkMemberPoint pa{ma, 0.37}, pb{mb, 0.81};
  ASSERT_GT(Geometry(tower, mb).L, 0.81);
  const NetworkMemberPoint pc{mc, Geometry(tower, mc).L};  // the end point at the offset
  FrequencyRequest request;
  request.count = 3;
  const FrequencyResult roots = NetworkNaturalFrequencies(tower, request);
  ASSERT_EQ(roots.status, ComputationStatus::kSuccess) << roots.message;
  Eigen::Matrix<double, 6, 1> da, db;
  da << 0.3, -1.0, 0.7, 0.2, 0.0, -0.4;
  db << -0.5, 0.4, 1.0, 0.0, 0.6, 0.1;
  for (const NetworkMemberPoint& q : {pb, pc})
    for (double omega : {0.0, 0.6 * roots.omega[0], 0.5 * (roots.omega[1] + roots.omega[2])}) {
      const MemberPointLoad la{pa, da}, lb{q, db};
      const NetworkPointResponse ra = NetworkResponseAtPoints(tower, omega, {}, {la}, {q});
      const NetworkPointResponse rb = NetworkResponseAtPoints(tower, omega, {}, {lb}, {pa});
      ASSERT_EQ(ra.status, ComputationStatus::kSuccess) << ra.message;
      ASSERT_EQ(rb.status, ComputationStatus::kSuccess) << rb.message;
      const double ab = ra.point_displacements.row(0).dot(db);
      const double ba = rb.point_displacements.row(0).dot(da);
      EXPECT_NEAR(ab, ba, kReciprocity * std::max(std::abs(ab), std::abs(ba))) << omega;
      EXPECT_GT(std::abs(ab), 0.0);
    }
}

TEST(NetworkResponse, InfluenceLineIsTheResponseToAUnitForceAtThePoint) {
  // Maxwell-Betti along an oblique diagonal of a space truss: the displacement along b at A for
  // a unit force along a at each position equals the displacement along a at each position for
  // a unit force along b at A (one response), statically and harmonically.
  const Network<double> tower = SpaceTrussTower(2, 1.0);
  int diagonal = -1, other = -1;
  for (size_t i = 0; i < tower.members.size(); ++i) {
    const MemberGeometry<double> g = Geometry(tower, static_cast<int>(i));
    if (g.end_a.z() > 0.5 && ((g.end_b - g.end_a) / g.L).cwiseAbs().maxCoeff() < 0.99)
      (diagonal < 0 ? diagonal : other) = static_cast<int>(i);
  }
  ASSERT_GE(other, 0);
  const double L = Geometry(tower, diagonal).L;
  const Eigen::Vector3d a = Eigen::Vector3d(0.3, -1.0, 0.7).normalized();
  const Eigen::Vector3d b = Eigen::Vector3d(-0.5, 0.4, 1.0).normalized();
  const NetworkMemberPoint A{other, 0.4 * Geometry(tower, other).L};
  std::vector<NetworkMemberPoint> positions;
  for (int i = 0; i <= 6; ++i) positions.push_back({diagonal, L * i / 6.0});
  for (double omega : {0.0, 3.0}) {
    std::string message;
    const std::vector<Vector12<double>> line =
        NetworkInfluenceLine(tower, A, positions, a, omega, {}, {}, &message);
    MemberPointLoad at_A;
    at_A.at = A;
    at_A.load.head<3>() = b;
    const NetworkPointResponse r = NetworkResponseAtPoints(tower, omega, {}, {at_A}, positions);
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    ASSERT_EQ(line.size(), positions.size());
    double scale = 0.0;
    for (size_t i = 0; i < positions.size(); ++i)
      scale = std::max(scale, std::abs(line[i].head<3>().dot(b)));
    ASSERT_GT(scale, 0.0);
    for (size_t i = 0; i < positions.size(); ++i)
      EXPECT_NEAR(line[i].head<3>().dot(b), r.point_displacements.row(i).head<3>().dot(a),
                  kReciprocity * scale)
          << "omega " << omega << ", position " << i;
  }
}

TEST(NetworkResponse, UniformLoadsOnASkewPinnedLineAreTheClosedForms) {
  // A skew pinned line (simply supported in both planes, axial fixed-fixed) under a uniform
  // load q_x e_x + q_y e_y + q_z e_z per length (local axes), on Winkler foundations kx, ky,
  // kz, split at two unequal cuts. With b^4 = (m w^2 - kx) / EIx (ky, EIy in the other plane)
  // and k^2 = (m w^2 - kz) / EA:
  //   w(L/2) = q_x / (EIx b^4) ((1 / cos(bL/2) + 1 / cosh(bL/2)) / 2 - 1)  (5 q L^4 / 384 EI
  //   statically without a foundation), u(L/2) = -q_z / (EA k^2) (1 - 1 / cos(kL/2)).
  // Statically without foundations the resultants are the textbook ones: at the support
  // shear q_x L / 2 and axial force N = q_z L / 2 (u = q_z z (L - z) / 2 EA: tension at end a
  // for q_z > 0), at mid-span moment q_x L^2 / 8 and neither shear nor axial force.
  const test::SkewAxis skew;
  const double L = 1.7, qx = 2.0, qy = 1.5, qz = -3.0;
  for (const double omega : {0.0, 9.0, 41.0}) {  // 41: b L = 10.8, between roots 3 and 4
    Section<double> s{2.0e3, 50.0, 1.0, 2.3, 1.0, 0.05};
    s.krz = 5.0;  // holds the rotation about the axis, which the pins leave free
    if (omega > 0.0) s.kx = 30.0, s.ky = 12.0, s.kz = 40.0;
    const Network<double> net = test::PinnedLine(skew.from, skew.To(L), {0.3, 0.65}, skew.ref, s);
    const Eigen::Matrix3d R = Geometry(net, 0).R;
    std::vector<MemberDistributedLoad> q;
    for (int m = 0; m < 3; ++m) q.push_back({m, R.transpose() * Eigen::Vector3d(qx, qy, qz)});
    const NetworkPointResponse r =
        NetworkResponseAtPoints(net, omega, {}, {}, {{1, 0.5 * L - 0.3 * L}, {0, 0.0}}, q);
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    const Eigen::Vector3d u = R * r.point_displacements.row(0).head<3>().transpose();
    auto bending = [&](double q, double EI, double kf) {
      if (omega == 0.0) return 5.0 * q * std::pow(L, 4) / (384.0 * EI);
      const double b4 = (s.m * omega * omega - kf) / EI, b = std::pow(b4, 0.25);
      return q / (EI * b4) *
             (0.5 * (1.0 / std::cos(0.5 * b * L) + 1.0 / std::cosh(0.5 * b * L)) - 1.0);
    };
    double uz = qz * L * L / (8.0 * s.EA);
    if (omega > 0.0) {
      const double k2 = (s.m * omega * omega - s.kz) / s.EA, k = std::sqrt(k2);
      uz = -qz / (s.EA * k2) * (1.0 - 1.0 / std::cos(0.5 * k * L));
    }
    EXPECT_NEAR(u(0) / bending(qx, s.EIx, s.kx), 1.0, kRodClosedForm) << omega;
    EXPECT_NEAR(u(1) / bending(qy, s.EIy, s.ky), 1.0, kRodClosedForm) << omega;
    EXPECT_NEAR(u(2) / uz, 1.0, kRodClosedForm) << omega;
    if (omega != 0.0) continue;
    const Eigen::Matrix<double, 1, 6> mid = r.point_resultants.row(0),
                                      support = r.point_resultants.row(1);
    const double F = std::abs(qx) * L, M = std::abs(qx) * L * L;
    EXPECT_NEAR(std::abs(mid(4)), M / 8.0, kRodClosedForm * M) << mid;
    EXPECT_NEAR(std::abs(mid(3)), qy * L * L / 8.0, kRodClosedForm * M) << mid;
    EXPECT_NEAR(mid(0), 0.0, kRodClosedForm * F) << mid;
    EXPECT_NEAR(mid(1), 0.0, kRodClosedForm * F) << mid;
    EXPECT_NEAR(mid(2), 0.0, kRodClosedForm * std::abs(qz) * L) << mid;
    EXPECT_NEAR(std::abs(support(0)), F / 2.0, kRodClosedForm * F) << support;
    EXPECT_NEAR(std::abs(support(1)), qy * L / 2.0, kRodClosedForm * F) << support;
    EXPECT_NEAR(support(2), qz * L / 2.0, kRodClosedForm * std::abs(qz) * L) << support;
    EXPECT_NEAR(support(4), 0.0, kRodClosedForm * M) << support;
  }
  // Across a Timoshenko plane a distributed load is refused.
  Section<double> shear{2.0e3, 50.0, 1.0, 2.3, 1.0, 0.05};
  shear.kGAx = 1e3, shear.krz = 5.0;
  const Network<double> timoshenko = test::PinnedLine(skew.from, skew.To(L), {}, skew.ref, shear);
  const Eigen::Vector3d across = Geometry(timoshenko, 0).R.transpose() * Eigen::Vector3d::UnitX();
  EXPECT_THROW(NetworkHarmonicResponse(timoshenko, 0.0, {}, {{0, across}}), std::invalid_argument);
  EXPECT_THROW(NetworkHarmonicResponse(timoshenko, 0.0, {}, {{5, across}}), std::invalid_argument);
}

}  // namespace
}  // namespace holzer
