// Derivatives of network responses (ad/network_response_gradients.hpp): a cantilever's tip
// deflection against the closed form P L^3 / 3 EI, and a space truss's node displacements,
// static and harmonic, against central differences of re-solved responses in member
// properties, a node coordinate and omega.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ad/network_response_gradients.hpp"
#include "core/network/reference_networks.hpp"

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
  Network<double> net;
  net.nodes = {{"root", Eigen::Vector3d::Zero()}, {"tip", Eigen::Vector3d(0.0, 0.0, L)}};
  net.members.push_back({"beam", 0, 1, s, Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero(),
                         Eigen::Vector3d::Zero()});
  NetworkSupport clamp;
  clamp.node = 0;
  clamp.fixed.fill(true);
  net.supports.push_back(clamp);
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

}  // namespace
}  // namespace holzer
