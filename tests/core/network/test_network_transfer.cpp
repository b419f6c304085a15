// Transfer functions between actuators and sensors (core/network/network_transfer.hpp) against
// closed forms: a mass on a spring and dashpot has G = 1 / (k - M w^2 + i c w) from force to
// displacement (i w G to velocity, -w^2 G to acceleration), and closing a rate loop of gain g
// adds i g w; an undamped cantilever's tip receptance is the real solver's response and is
// reciprocal; the adjoint derivatives are central differences; a root of D is reported.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>

#include "core/network/network_response.hpp"
#include "core/network/network_transfer.hpp"
#include "tests/support/mass_on_spring.hpp"

namespace holzer {
namespace {

constexpr double kM = 2.0, kK = 300.0, kC = 0.8, kG = 3.0;

/// test::MassOnSpring with a force actuator on the mass, its displacement, velocity and
/// acceleration sensors, and a rate loop of gain kG.
Network<double> MassOnSpring() {
  Network<double> net = test::MassOnSpring(kK, kM, kC);
  net.actuators = {{"push", 1, Eigen::Vector3d::UnitZ(), false}};
  for (int k = 0; k < 3; ++k)
    net.sensors.push_back({"z" + std::to_string(k), 1, Eigen::Vector3d::UnitZ(), false, k});
  net.controllers = {{"loop", 0, 1, kG}};
  return net;
}

TEST(NetworkTransfer, MassSpringDashpotOpenAndClosed) {
  const Network<double> net = MassOnSpring();
  const std::vector<double> omega = {1.0, 5.0, 12.2, 40.0};
  for (int k = 0; k < 3; ++k)
    for (const bool open : {true, false}) {
      const NetworkTransfer t = NetworkTransferFunction(net, 0, k, omega, open);
      ASSERT_EQ(t.status, ComputationStatus::kSuccess) << t.message;
      for (size_t i = 0; i < omega.size(); ++i) {
        const double w = omega[i];
        const Complex iw(0.0, w);
        const Complex receptance = 1.0 / (kK - kM * w * w + iw * (kC + (open ? 0.0 : kG)));
        const Complex exact = std::pow(iw, k) * receptance;
        EXPECT_LT(std::abs(t.value(static_cast<Eigen::Index>(i)) - exact), 1e-12 * std::abs(exact))
            << "sensor " << k << " open " << open << " omega " << w;
      }
    }
}

TEST(NetworkTransfer, DerivativesAreCentralDifferences) {
  // dG/dp = -z^T D_p q against central differences of G for the gain, the mass, the stiffness
  // and the dashpot, loop closed.
  const Network<double> net = MassOnSpring();
  const std::vector<double> omega = {3.0, 12.0, 30.0};
  const std::vector<std::string> names = {"loop.gain", "mass.m", "spring.EA", "dashpot.cz"};
  const NetworkTransfer t = NetworkTransferFunction(net, 0, 0, omega, false, names);
  for (size_t j = 0; j < names.size(); ++j) {
    const double p = net.Parameter(names[j]), h = 1e-6 * std::abs(p);
    Network<double> up = net, down = net;
    up.Parameter(names[j]) += h, down.Parameter(names[j]) -= h;
    const Eigen::VectorXcd fd = (NetworkTransferFunction(up, 0, 0, omega, false).value -
                                 NetworkTransferFunction(down, 0, 0, omega, false).value) /
                                (2.0 * h);
    for (Eigen::Index i = 0; i < fd.size(); ++i)
      EXPECT_LT(std::abs(t.derivatives(i, static_cast<Eigen::Index>(j)) - fd(i)),
                1e-7 * std::abs(t.value(i)) / std::abs(p))
          << names[j] << " omega " << omega[i];
  }
}

TEST(NetworkTransfer, UndampedCantileverIsTheRealResponseAndReciprocal) {
  // A 3-D cantilever with a stub from its tip, a tip force along x and an oblique force at the
  // stub's end: the tip's x receptance
  // is NetworkHarmonicResponse's; the tip-to-side and side-to-tip receptances are equal.
  Network<double> net;
  net.name = "cantilever";
  net.nodes = {{"root", {0, 0, 0}}, {"tip", {0, 0, 1}}, {"side", {0.3, 0.2, 0.6}}};
  for (int k = 0; k < 2; ++k) {
    NetworkMember<double> m;
    m.name = k == 0 ? "beam" : "stub";
    m.node_a = k == 0 ? 0 : 1, m.node_b = k == 0 ? 1 : 2;
    m.section = Section<double>{50.0, 8.0, 1.0, 2.3, 1.0, 0.1};
    m.ref = {1, 0, 0}, m.offset_a.setZero(), m.offset_b.setZero();
    net.members.push_back(m);
  }
  NetworkSupport support;
  support.node = 0, support.fixed.fill(true);
  net.supports = {support};
  net.actuators = {{"at_tip", 1, Eigen::Vector3d::UnitX(), false},
                   {"at_side", 2, Eigen::Vector3d(0.0, 1.0, 0.5), false}};
  net.sensors = {{"tip", 1, Eigen::Vector3d::UnitX(), false, 0},
                 {"side", 2, Eigen::Vector3d(0.0, 1.0, 0.5), false, 0}};
  const double w = 7.3;
  NodeLoad load;
  load.node = 1, load.load(0) = 1.0;
  const NetworkResponse real = NetworkHarmonicResponse(net, w, {load});
  const NetworkTransfer t = NetworkTransferFunction(net, 0, 0, {w}, true);
  ASSERT_EQ(t.status, ComputationStatus::kSuccess) << t.message;
  EXPECT_LT(std::abs(t.value(0) - real.node_displacements(1, 0)),
            1e-12 * std::abs(real.node_displacements(1, 0)));
  const Complex ab = NetworkTransferFunction(net, 0, 1, {w}, true).value(0);
  const Complex ba = NetworkTransferFunction(net, 1, 0, {w}, true).value(0);
  EXPECT_GT(std::abs(ab), 1e-6 * std::abs(t.value(0)));
  EXPECT_LT(std::abs(ab - ba), 1e-12 * std::abs(ab));
}

TEST(NetworkTransfer, AnUndampedRootIsReportedAndBadRequestsRefused) {
  Network<double> net = MassOnSpring();
  net.springs.clear();
  net.controllers.clear();
  const double root = std::sqrt(kK / kM);
  const NetworkTransfer t = NetworkTransferFunction(net, 0, 0, {1.0, root}, true);
  EXPECT_EQ(t.status, ComputationStatus::kNumericalIssue);
  EXPECT_NE(t.message.find("singular"), std::string::npos) << t.message;
  EXPECT_TRUE(std::isfinite(t.value(0).real()));
  EXPECT_TRUE(std::isnan(t.value(1).real()));
  EXPECT_THROW(NetworkTransferFunction(net, 0, 0, {0.0}, true), std::invalid_argument);
  EXPECT_THROW(NetworkTransferFunction(net, 0, 0, {std::nan("")}, true), std::invalid_argument);
  EXPECT_THROW(NetworkTransferFunction(net, 1, 0, {1.0}, true), std::invalid_argument);
  EXPECT_THROW(NetworkTransferFunction(net, 0, 0, {1.0}, true, {"nothing.x"}),
               std::invalid_argument);
}

}  // namespace
}  // namespace holzer
