// Derivatives of network responses (ad/network_response_gradients.hpp): a cantilever's tip
// deflection against the closed form P L^3 / 3 EI, and a space truss's node displacements,
// static and harmonic, against central differences of re-solved responses in member
// properties, a node coordinate and omega. At points on members: a cantilever under a load
// along its span against closed forms (the load's position and size, EI), the twelve
// quantities at points of oblique members and under a moving load, and a radiating response
// (real and imaginary parts) against central differences.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ad/network_response_gradients.hpp"
#include "core/network/reference_networks.hpp"
#include "tests/core/network/line_networks.hpp"

namespace holzer {
namespace {

constexpr double kResponseClosedForm = 1e-12;  // relative
constexpr double kResponseStep = 1e-6;         // relative step of the central differences
// O(h^2) ~ 1e-12 relative; the responses are reproducible to ~1e-14 relative, which a step of
// 1e-6 turns into ~1e-8 of the derivative's scale: the comparison's floor.
constexpr double kResponseDifference = 1e-7;

TEST(NetworkResponseGradients, CantileverTipDeflectionIsTheClosedForm) {
  // w = P L^3 / (3 EIx): dw/dEIx = -w / EIx, dw/dm = 0 statically, and along the axis
  // dw/dz_tip = 3 w / L for a tip moved along the member (L grows).
  const Section<double> s{2.0e3, 50.0, 1.5, 2.3, 1.0, 0.05};
  const double L = 1.7, P = 0.9;
  const Network<double> net = test::Cantilever(
      Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, L), Eigen::Vector3d::UnitX(), s);
  NodeLoad load;
  load.node = 1;
  load.load(0) = P;  // along e_x = global x: the EIx plane
  const NetworkResponseGradients g =
      NetworkResponseDerivatives(net, 0.0, {load}, {{1, 0}}, {"beam.EIx", "beam.m", "tip.z"});
  ASSERT_EQ(g.status, ComputationStatus::kSuccess) << g.message;
  const double w = P * L * L * L / (3.0 * s.EIx);
  EXPECT_NEAR(g.values(0) / w, 1.0, kResponseClosedForm);
  EXPECT_NEAR(g.d_values(0, 0) / (-w / s.EIx), 1.0, kResponseClosedForm);
  EXPECT_NEAR(g.d_values(0, 1), 0.0, kResponseClosedForm * w);
  EXPECT_NEAR(g.d_values(0, 2) / (3.0 * w / L), 1.0, kResponseClosedForm);
  EXPECT_NEAR(g.d_omega(0), 0.0, kResponseClosedForm * w);  // even in omega
}

TEST(NetworkResponseGradients, SpaceTrussAgainstCentralDifferences) {
  const Network<double> tower = SpaceTrussTower(2, 1.0);
  const std::vector<std::string> names = {"m3.EIx", "m5.EA",  "m2.m",  "m7.GJ",
                                          "m9.Ip",  "n1_2.x", "n2_1.z"};
  NodeLoad la, lb;
  la.node = tower.FindNode("n2_0");
  la.load << 0.3, -1.0, 0.7, 0.2, 0.0, -0.4;
  lb.node = tower.FindNode("n1_3");
  lb.load << 0.0, 0.5, 0.0, 0.0, 0.3, 0.0;
  ASSERT_GE(la.node, 0);
  ASSERT_GE(lb.node, 0);
  const std::vector<NodeDof> outputs = {
      {tower.FindNode("n2_2"), 0}, {tower.FindNode("n2_2"), 5}, {tower.FindNode("n1_1"), 2}};
  // The square tower's first roots are double (bending in x and y): harmonic responses below
  // the first and half-way to the next distinct root.
  FrequencyRequest request;
  request.count = 4;
  const FrequencyResult roots = NetworkNaturalFrequencies(tower, request);
  ASSERT_EQ(roots.status, ComputationStatus::kSuccess) << roots.message;
  size_t next = 1;
  while (next < roots.omega.size() && roots.omega[next] < roots.omega[0] * (1.0 + 1e-6)) ++next;
  ASSERT_LT(next, roots.omega.size());
  auto respond = [&](const Network<double>& net, double omega) {
    const NetworkResponse r = NetworkHarmonicResponse(net, omega, {la, lb});
    EXPECT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    Eigen::VectorXd y(outputs.size());
    for (size_t k = 0; k < outputs.size(); ++k)
      y(k) = r.node_displacements(outputs[k].node, outputs[k].dof);
    return y;
  };
  for (double omega : {0.0, 0.5 * roots.omega[0], 0.5 * (roots.omega[0] + roots.omega[next])}) {
    const NetworkResponseGradients g =
        NetworkResponseDerivatives(tower, omega, {la, lb}, outputs, names);
    ASSERT_EQ(g.status, ComputationStatus::kSuccess) << g.message;
    const Eigen::VectorXd y0 = respond(tower, omega);
    const double scale = y0.cwiseAbs().maxCoeff();
    for (size_t k = 0; k < outputs.size(); ++k) EXPECT_EQ(g.values(k), y0(k));
    for (size_t j = 0; j < names.size(); ++j) {
      Network<double> hi = tower, lo = tower;
      const double p = tower.Parameter(names[j]);
      const double h = kResponseStep * std::max(std::abs(p), 1.0);
      hi.Parameter(names[j]) = p + h;
      lo.Parameter(names[j]) = p - h;
      const Eigen::VectorXd fd = (respond(hi, omega) - respond(lo, omega)) / (2.0 * h);
      for (size_t k = 0; k < outputs.size(); ++k)
        EXPECT_NEAR(g.d_values(k, j), fd(k),
                    kResponseDifference * (std::abs(fd(k)) + scale / std::max(std::abs(p), 1.0)))
            << names[j] << " output " << k << " omega " << omega;
    }
    if (omega == 0.0) continue;
    const double h = kResponseStep * omega;
    const Eigen::VectorXd fd = (respond(tower, omega + h) - respond(tower, omega - h)) / (2.0 * h);
    for (size_t k = 0; k < outputs.size(); ++k)
      EXPECT_NEAR(g.d_omega(k), fd(k), kResponseDifference * (std::abs(fd(k)) + scale / omega))
          << "d/d omega, output " << k << " omega " << omega;
  }
}

TEST(NetworkResponseGradients, NodeOutputsOfANetworkWithTailsInTailProperties) {
  // Below the cut-offs the tails' end stiffness is real and depends on their properties and
  // omega: the node derivatives must carry it (against central differences).
  Section<double> s{2e8, 4e5, 1e6, 3e6, 50.0, 1.5};
  s.kx = 2e6;
  s.ky = 9e8;
  s.kz = 1e6;
  s.krz = 1e9;
  const Eigen::Vector3d axis(0.6, 0.0, 0.8), o = Eigen::Vector3d::Zero(), ref(0.0, 1.0, 0.2);
  Network<double> net;
  net.name = "rail on tails";
  net.nodes = {{"a", Eigen::Vector3d::Zero()}, {"b", 2.5 * axis}};
  net.members.push_back({"rail", 0, 1, s, ref, o, o});
  net.tails.push_back({"west", 0, -axis, s, ref, o});
  net.tails.push_back({"east", 1, axis, s, ref, o});
  NodeLoad load;
  load.node = 1;
  load.load << 0.5, 0.2, -0.3, 0.0, 0.1, 0.0;
  const std::vector<NodeDof> outputs = {{0, 0}, {1, 1}, {1, 2}};
  const std::vector<std::string> names = {"west.kx", "east.EIy", "east.kz", "rail.m"};
  const double omega = 0.5 * std::sqrt(s.kx / s.m);
  const NetworkResponseGradients g = NetworkResponseDerivatives(net, omega, {load}, outputs, names);
  ASSERT_EQ(g.status, ComputationStatus::kSuccess) << g.message;
  auto respond = [&](const Network<double>& n, double w) {
    const NetworkResponse r = NetworkHarmonicResponse(n, w, {load});
    Eigen::VectorXd y(outputs.size());
    for (size_t k = 0; k < outputs.size(); ++k)
      y(k) = r.node_displacements(outputs[k].node, outputs[k].dof);
    return y;
  };
  const double scale = respond(net, omega).cwiseAbs().maxCoeff();
  for (size_t j = 0; j <= names.size(); ++j) {
    const bool by_omega = j == names.size();
    const double p = by_omega ? omega : net.Parameter(names[j]);
    const double h = kResponseStep * std::max(std::abs(p), 1.0);
    Network<double> hi = net, lo = net;
    if (!by_omega) hi.Parameter(names[j]) += h, lo.Parameter(names[j]) -= h;
    const Eigen::VectorXd fd =
        (respond(hi, by_omega ? omega + h : omega) - respond(lo, by_omega ? omega - h : omega)) /
        (2.0 * h);
    for (size_t k = 0; k < outputs.size(); ++k) {
      const double exact = by_omega ? g.d_omega(k) : g.d_values(k, j);
      EXPECT_NEAR(exact, fd(k), kResponseDifference * (std::abs(fd(k)) + scale / std::max(p, 1.0)))
          << (by_omega ? "omega" : names[j]) << " output " << k;
    }
  }
}

TEST(NetworkPointGradients, CantileverLoadAlongTheSpanIsTheClosedForm) {
  // A tip-free cantilever (EIx, along z) with a force P along x at s = a: at the tip
  // w(L) = P a^2 (3 L - a) / (6 EI), so dw/da = P a (2 L - a) / (2 EI) and dw/dP = w / P; under
  // the load, moving with it, w(a; a) = P a^3 / (3 EI) and its total derivative P a^2 / EI;
  // the root moment P a (the part beyond the root acting on it: My = -P a about +y, which
  // turns x into z) is independent of EI.
  const Section<double> s{2.0e3, 50.0, 1.5, 2.3, 1.0, 0.05};
  const double L = 1.7, P = 0.9, a = 0.6;
  const Network<double> net = test::Cantilever(
      Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, L), Eigen::Vector3d::UnitX(), s);
  MemberPointLoad load;
  load.at = {0, a, -1};
  load.load(0) = P;
  const std::vector<NetworkResponsePoint> at = {{{0, L, -1}, -1}, {{}, 0}, {{0, 0.0, -1}, -1}};
  const NetworkPointGradients g = NetworkPointResponseDerivatives(
      net, 0.0, {}, {load}, at, {}, {"load0.s", "load0.Fx", "beam.EIx"});
  ASSERT_EQ(g.status, ComputationStatus::kSuccess) << g.message;
  const double w_tip = P * a * a * (3.0 * L - a) / (6.0 * s.EIx),
               w_load = P * a * a * a / (3.0 * s.EIx);
  EXPECT_NEAR(g.values(0, 0) / w_tip, 1.0, kResponseClosedForm);
  EXPECT_NEAR(g.d_values[0](0, 0) / (P * a * (2.0 * L - a) / (2.0 * s.EIx)), 1.0,
              kResponseClosedForm);
  EXPECT_NEAR(g.d_values[0](0, 1) / (w_tip / P), 1.0, kResponseClosedForm);
  EXPECT_NEAR(g.d_values[0](0, 2) / (-w_tip / s.EIx), 1.0, kResponseClosedForm);
  EXPECT_NEAR(g.values(1, 0) / w_load, 1.0, kResponseClosedForm);
  EXPECT_NEAR(g.d_values[1](0, 0) / (P * a * a / s.EIx), 1.0, kResponseClosedForm);
  EXPECT_NEAR(std::abs(g.values(2, 10)) / (P * a), 1.0, kResponseClosedForm);
  EXPECT_NEAR(std::abs(g.d_values[2](10, 0)), P, kResponseClosedForm * P);
  EXPECT_NEAR(g.d_values[2](10, 2), 0.0, kResponseClosedForm * P * a / s.EIx);
}

TEST(NetworkPointGradients, ObliqueMembersAgainstCentralDifferences) {
  // A space truss tower: a force and moment at a point on one face diagonal, a uniform load on
  // another; the twelve quantities at a point on that diagonal, under the moving load and at a
  // member end, static and harmonic, in member properties, a foundation, a node coordinate, the
  // load's position and components, the uniform load and omega.
  Network<double> tower = SpaceTrussTower(2, 1.0);
  tower.Parameter("m17.ky") = 3.0e3;
  const int d0 = tower.FindMember("m2"), d1 = tower.FindMember("m17"), d2 = tower.FindMember("m5");
  ASSERT_GE(d0, 0);
  ASSERT_GE(d1, 0);
  ASSERT_GE(d2, 0);
  const double L0 = Geometry(tower, d0).L, L1 = Geometry(tower, d1).L;
  MemberPointLoad load;
  load.at = {d0, 0.4 * L0, -1};
  load.load << 0.3, -1.0, 0.7, 0.1, 0.0, -0.2;
  const MemberDistributedLoad q{d1, Eigen::Vector3d(0.2, -0.1, 0.3)};
  const std::vector<NetworkResponsePoint> at = {
      {{d1, 0.3 * L1, -1}, -1}, {{}, 0}, {{d2, 0.0, -1}, -1}};
  const std::vector<std::string> names = {"m2.EIx", "m17.EA",  "m17.m",    "m17.ky",   "m5.GJ",
                                          "n1_2.x", "load0.s", "load0.Fy", "dload0.qz"};
  auto respond = [&](const Network<double>& net, const MemberPointLoad& l,
                     const MemberDistributedLoad& dl, double omega) {
    std::vector<NetworkMemberPoint> points = {at[0].at, l.at, at[2].at};
    const NetworkPointResponse r = NetworkResponseAtPoints(net, omega, {}, {l}, points, {dl});
    EXPECT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    Eigen::MatrixXd y(3, 12);
    y << r.point_displacements, r.point_resultants;
    return y;
  };
  FrequencyRequest request;
  request.count = 1;
  const FrequencyResult roots = NetworkNaturalFrequencies(tower, request);
  ASSERT_EQ(roots.status, ComputationStatus::kSuccess) << roots.message;
  for (double omega : {0.0, 0.5 * roots.omega[0]}) {
    const NetworkPointGradients g =
        NetworkPointResponseDerivatives(tower, omega, {}, {load}, at, {q}, names);
    ASSERT_EQ(g.status, ComputationStatus::kSuccess) << g.message;
    const Eigen::MatrixXd y0 = respond(tower, load, q, omega);
    EXPECT_LT((g.values - y0).cwiseAbs().maxCoeff(), 1e-14 * y0.cwiseAbs().maxCoeff());
    const double u_scale = y0.leftCols(6).cwiseAbs().maxCoeff(),
                 r_scale = y0.rightCols(6).cwiseAbs().maxCoeff();
    for (size_t j = 0; j <= names.size(); ++j) {
      const bool by_omega = j == names.size();
      if (by_omega && omega == 0.0) continue;
      Network<double> hi = tower, lo = tower;
      MemberPointLoad l_hi = load, l_lo = load;
      MemberDistributedLoad q_hi = q, q_lo = q;
      double p = omega;
      auto shift = [&](double h, Network<double>* net, MemberPointLoad* l,
                       MemberDistributedLoad* dl) {
        if (by_omega) return;
        if (names[j] == "load0.s")
          l->at.s += h;
        else if (names[j] == "load0.Fy")
          l->load(1) += h;
        else if (names[j] == "dload0.qz")
          dl->q(2) += h;
        else
          net->Parameter(names[j]) += h;
      };
      if (!by_omega)
        p = names[j] == "load0.s"     ? load.at.s
            : names[j] == "load0.Fy"  ? load.load(1)
            : names[j] == "dload0.qz" ? q.q(2)
                                      : tower.Parameter(names[j]);
      const double h = kResponseStep * std::max(std::abs(p), 1.0);
      shift(h, &hi, &l_hi, &q_hi);
      shift(-h, &lo, &l_lo, &q_lo);
      const Eigen::MatrixXd fd =
          by_omega
              ? Eigen::MatrixXd(
                    (respond(tower, load, q, omega + h) - respond(tower, load, q, omega - h)) /
                    (2.0 * h))
              : Eigen::MatrixXd((respond(hi, l_hi, q_hi, omega) - respond(lo, l_lo, q_lo, omega)) /
                                (2.0 * h));
      for (int pt = 0; pt < 3; ++pt)
        for (int i = 0; i < 12; ++i) {
          const double exact = by_omega ? g.d_omega(pt, i) : g.d_values[pt](i, j);
          const double scale = (i < 6 ? u_scale : r_scale) / std::max(std::abs(p), 1.0);
          EXPECT_NEAR(exact, fd(pt, i), kResponseDifference * (std::abs(fd(pt, i)) + scale))
              << (by_omega ? "omega" : names[j]) << " point " << pt << " quantity " << i
              << " omega " << omega;
        }
    }
  }
}

TEST(NetworkPointGradients, RadiatingTailsAgainstCentralDifferences) {
  // A member between two tails along an oblique axis, every motion on its foundation, driven
  // above the cut-offs of bending in e_x and the rod (a complex, radiating response): the real
  // and imaginary parts at a point on a tail and under a load on the other, in the tail's and
  // the member's properties, the load's position and omega.
  const Eigen::Vector3d axis = Eigen::Vector3d(0.6, 0.0, 0.8);
  Section<double> s{2e8, 4e5, 1e6, 3e6, 50.0, 1.5};
  s.kx = 2e6;
  s.ky = 9e8;
  s.kz = 1e6;
  s.krz = 1e9;
  Network<double> net;
  net.name = "radiating rail";
  net.nodes = {{"a", Eigen::Vector3d::Zero()}, {"b", 2.5 * axis}};
  const Eigen::Vector3d o = Eigen::Vector3d::Zero(), ref(0.0, 1.0, 0.2);
  net.members.push_back({"rail", 0, 1, s, ref, o, o});
  net.tails.push_back({"west", 0, -axis, s, ref, o});
  net.tails.push_back({"east", 1, axis, s, ref, o});
  const double omega = 1.7 * std::sqrt(s.kx / s.m);  // above bending-x's and the rod's cut-off
  MemberPointLoad load;
  load.at = {-1, 0.8, 1};  // on the east tail
  load.load << 0.5, 0.2, -0.3, 0.0, 0.1, 0.0;
  const std::vector<NetworkResponsePoint> at = {{{-1, 1.3, 0}, -1}, {{}, 0}, {{0, 0.9, -1}, -1}};
  const std::vector<std::string> names = {"west.EIx", "east.kx", "rail.m", "load0.s"};
  auto respond = [&](const Network<double>& n, const MemberPointLoad& l, double w) {
    const NetworkPointResponse r =
        NetworkResponseAtPoints(n, w, {}, {l}, {at[0].at, l.at, at[2].at});
    EXPECT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    EXPECT_TRUE(r.complex);
    Eigen::MatrixXd y(3, 24);
    y << r.point_displacements, r.point_resultants, r.point_displacements_imag,
        r.point_resultants_imag;
    return y;
  };
  const NetworkPointGradients g =
      NetworkPointResponseDerivatives(net, omega, {}, {load}, at, {}, names);
  ASSERT_EQ(g.status, ComputationStatus::kSuccess) << g.message;
  ASSERT_TRUE(g.complex);
  const Eigen::MatrixXd y0 = respond(net, load, omega);
  Eigen::MatrixXd values(3, 24);
  values << g.values, g.values_imag;
  EXPECT_LT((values - y0).cwiseAbs().maxCoeff(), 1e-14 * y0.cwiseAbs().maxCoeff());
  const double u_scale = std::max(y0.leftCols(6).cwiseAbs().maxCoeff(),
                                  y0.middleCols(12, 6).cwiseAbs().maxCoeff()),
               r_scale = std::max(y0.middleCols(6, 6).cwiseAbs().maxCoeff(),
                                  y0.rightCols(6).cwiseAbs().maxCoeff());
  for (size_t j = 0; j <= names.size(); ++j) {
    const bool by_omega = j == names.size();
    const double p = by_omega ? omega : names[j] == "load0.s" ? load.at.s : net.Parameter(names[j]);
    const double h = kResponseStep * std::max(std::abs(p), 1.0);
    Eigen::MatrixXd fd;
    if (by_omega) {
      fd = (respond(net, load, omega + h) - respond(net, load, omega - h)) / (2.0 * h);
    } else if (names[j] == "load0.s") {
      MemberPointLoad hi = load, lo = load;
      hi.at.s += h;
      lo.at.s -= h;
      fd = (respond(net, hi, omega) - respond(net, lo, omega)) / (2.0 * h);
    } else {
      Network<double> hi = net, lo = net;
      hi.Parameter(names[j]) += h;
      lo.Parameter(names[j]) -= h;
      fd = (respond(hi, load, omega) - respond(lo, load, omega)) / (2.0 * h);
    }
    for (int pt = 0; pt < 3; ++pt)
      for (int i = 0; i < 24; ++i) {
        const bool imaginary = i >= 12;
        const int k = i % 12;
        const double exact = by_omega ? (imaginary ? g.d_omega_imag : g.d_omega)(pt, k)
                                      : (imaginary ? g.d_values_imag : g.d_values)[pt](k, j);
        const double scale = (k < 6 ? u_scale : r_scale) / std::max(std::abs(p), 1.0);
        EXPECT_NEAR(exact, fd(pt, i), kResponseDifference * (std::abs(fd(pt, i)) + scale))
            << (by_omega ? "omega" : names[j]) << " point " << pt << " quantity " << i;
      }
  }
}

}  // namespace
}  // namespace holzer
