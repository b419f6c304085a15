// Actuators, sensors and static output feedback (core/network/network.hpp NetworkController)
// in the complex roots of core/network/damped_network.hpp: collocated feedback of a tip's
// velocity, displacement or acceleration is a dashpot, a spring or a point mass of the gain's
// value (the same roots to rounding); collocated rate feedback keeps every root in Re s < 0 for
// every positive gain (Balas 1979); positive position feedback beyond the static stiffness is
// unstable and said so; a non-collocated loop makes D unsymmetric, its roots have left and
// right null vectors, and their gradients (gain, stiffness, damping) are central differences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "core/network/damped_network.hpp"
#include "core/network/network_modes.hpp"
#include "tests/support/damped_gradients.hpp"
#include "tests/support/mass_on_spring.hpp"

namespace holzer {
namespace {

/// A cantilever along z (EIx = 1, EIy = 2.3, m = 1, L = 1, rods EA = 50, GJ = 8, Ip = 0.1) in
/// two members through a mid node, light viscous damping of every motion, a tip actuator along
/// x and tip and mid sensors along x.
Network<double> Cantilever() {
  Network<double> net;
  net.name = "cantilever";
  net.nodes = {{"root", {0, 0, 0}}, {"mid", {0, 0, 0.5}}, {"tip", {0, 0, 1}}};
  for (int k = 0; k < 2; ++k) {
    NetworkMember<double> m;
    m.name = k == 0 ? "inner" : "outer";
    m.node_a = k, m.node_b = k + 1;
    m.section = Section<double>{50.0, 8.0, 1.0, 2.3, 1.0, 0.1};
    m.section.cx = m.section.cy = m.section.cz = 0.05, m.section.crz = 0.005;
    m.ref = {1, 0, 0}, m.offset_a.setZero(), m.offset_b.setZero();
    net.members.push_back(m);
  }
  NetworkSupport support;
  support.node = 0, support.fixed.fill(true);
  net.supports = {support};
  net.actuators = {{"push", 2, Eigen::Vector3d::UnitX(), false}};
  net.sensors = {{"tip_x", 2, Eigen::Vector3d::UnitX(), false, 0},
                 {"tip_rate", 2, Eigen::Vector3d::UnitX(), false, 1},
                 {"tip_acc", 2, Eigen::Vector3d::UnitX(), false, 2},
                 {"mid_x", 1, Eigen::Vector3d::UnitX(), false, 0}};
  return net;
}

/// Every root of a against its nearest in b, relative to |s|; a and b of one size.
double Distance(const DampedRoots& a, const DampedRoots& b) {
  EXPECT_EQ(a.roots.size(), b.roots.size());
  double worst = 0.0;
  for (const DampedRoot& q : a.roots) {
    double nearest = 1e300;
    for (const DampedRoot& p : b.roots) nearest = std::min(nearest, std::abs(q.s - p.s));
    worst = std::max(worst, nearest / std::abs(q.s));
  }
  return worst;
}

const DampedRegion kRegion{-40.0, 4.0, 40.0};

TEST(NetworkLoop, CollocatedFeedbackIsADashpotASpringOrAMass) {
  // u = -g y at the tip along x: velocity feedback adds g s e e^T (a dashpot c = g), position
  // feedback g e e^T (a spring k = g), acceleration feedback g s^2 e e^T (a mass g moving along
  // x only; a body would move along y and z too, so the comparison is with three loops).
  const double g = 0.7;
  for (int kind = 0; kind < 3; ++kind) {
    Network<double> loop = Cantilever();
    Network<double> passive = Cantilever();
    if (kind < 2) {
      loop.controllers = {{"loop", 0, kind == 0 ? 1 : 0, g}};
      NetworkSpring<double> s;
      s.name = "passive", s.node = 2, s.k.setZero(), s.c.setZero();
      (kind == 0 ? s.c : s.k)(0) = g;
      passive.springs = {s};
    } else {
      loop.actuators.push_back({"push_y", 2, Eigen::Vector3d::UnitY(), false});
      loop.actuators.push_back({"push_z", 2, Eigen::Vector3d::UnitZ(), false});
      loop.sensors.push_back({"acc_y", 2, Eigen::Vector3d::UnitY(), false, 2});
      loop.sensors.push_back({"acc_z", 2, Eigen::Vector3d::UnitZ(), false, 2});
      loop.controllers = {{"ax", 0, 2, g}, {"ay", 1, 4, g}, {"az", 2, 5, g}};
      NetworkBody<double> b;
      b.name = "mass", b.node = 2, b.m = g, b.c.setZero();
      passive.bodies = {b};
    }
    const DampedRoots a = DampedNetworkRoots(loop, kRegion);
    const DampedRoots b = DampedNetworkRoots(passive, kRegion);
    ASSERT_EQ(a.status, ComputationStatus::kSuccess) << a.message;
    ASSERT_EQ(b.status, ComputationStatus::kSuccess) << b.message;
    EXPECT_EQ(a.count, b.count);
    EXPECT_EQ(a.found, a.count);
    EXPECT_GT(a.roots.size(), 5u);
    EXPECT_LT(Distance(a, b), 1e-12) << "kind " << kind;
    EXPECT_EQ(a.unstable, 0);
    EXPECT_EQ(a.marginal, 0);
  }
}

TEST(NetworkLoop, CollocatedRateFeedbackIsStableForEveryPositiveGain) {
  // Balas: with ideal collocated actuator and rate sensor the loop only dissipates, so every
  // root stays in Re s < 0 however large the gain. The second x-bending mode's damping first
  // grows (0.002 at g = 0.01 to 0.23 at g = 3, measured), then falls as the dashpot pins the
  // tip, its root going to the propped cantilever's x^2 = 15.4182 (tan x = tanh x).
  std::vector<double> zeta, omega;
  for (double g : {0.01, 0.1, 1.0, 10.0, 100.0}) {
    Network<double> net = Cantilever();
    net.controllers = {{"loop", 0, 1, g}};
    const DampedRoots r = DampedNetworkRoots(net, kRegion);
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << g << ": " << r.message;
    EXPECT_EQ(r.found, r.count) << g;
    EXPECT_EQ(r.unstable, 0) << g;
    for (const DampedRoot& q : r.roots) EXPECT_LT(q.s.real(), 0.0) << "gain " << g << " " << q.s;
    const auto second = std::find_if(r.roots.begin(), r.roots.end(), [](const DampedRoot& q) {
      return q.kind == "bending-x" && q.s.imag() > 10.0;
    });
    ASSERT_NE(second, r.roots.end()) << g;
    zeta.push_back(second->zeta), omega.push_back(second->s.imag());
  }
  EXPECT_GT(zeta[2], 10.0 * zeta[0]);
  EXPECT_LT(zeta[4], 0.2 * zeta[3]);
  EXPECT_NEAR(omega[4], 15.418206, 2e-3 * 15.418206);
}

TEST(NetworkLoop, PositivePositionFeedbackBeyondTheStaticStiffnessIsUnstable) {
  // u = +6 x_tip (gain -6): a negative tip spring stronger than the cantilever's 3 EI / L^3 = 3
  // in x: a real root s > 0, found on the axis and counted as unstable.
  Network<double> net = Cantilever();
  net.controllers = {{"loop", 0, 0, -6.0}};
  const DampedRoots r = DampedNetworkRoots(net, DampedRegion{-40.0, 10.0, 40.0});
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  EXPECT_EQ(r.found, r.count);
  EXPECT_EQ(r.unstable, 1);
  int positive = 0;
  for (const DampedRoot& q : r.roots)
    if (q.s.real() > 0.0) {
      ++positive;
      EXPECT_EQ(q.s.imag(), 0.0);
    }
  EXPECT_EQ(positive, 1);
}

TEST(NetworkLoop, NonCollocatedLoopHasLeftVectorsAndExactGradients) {
  // Tip force from the mid displacement: D is not symmetric; at each root D x = 0 and y^T D = 0
  // to rounding, y differs from x, and ds/dp = -(y^T D_p x) / (y^T D_s x) for the gain, a
  // stiffness and a damping agree with central differences of re-solved roots.
  Network<double> net = Cantilever();
  net.controllers = {{"loop", 0, 3, 2.5}};
  const DampedRoots r = DampedNetworkRoots(net, kRegion);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  EXPECT_EQ(r.found, r.count);
  const DampedOperator op(net, r.region, &r.counts);
  EXPECT_FALSE(op.symmetric());
  int unsymmetric = 0;
  for (const DampedRoot& q : r.roots) {
    if (q.multiplicity != 1) continue;
    ASSERT_EQ(q.y.size(), q.x.size());
    const Eigen::SparseMatrix<Complex> D = op.Assemble(q.s);
    const double size = D.cwiseAbs().sum() / D.rows();  // a typical row sum
    EXPECT_LT((D * q.x).norm(), 1e-9 * size * q.x.norm()) << q.s;
    EXPECT_LT((D.transpose() * q.y).norm(), 1e-9 * size * q.y.norm()) << q.s;
    if ((q.x - q.y).norm() > 1e-6 * q.x.norm()) ++unsymmetric;
  }
  EXPECT_GT(unsymmetric, 0);
  const std::vector<std::string> names = {"loop.gain", "outer.EIx", "inner.cx", "tip.x"};
  EXPECT_GT(test::ExpectRootGradientsAreCentralDifferences(net, r, names), 20);
}

TEST(NetworkLoop, DelayedRateFeedbackOfAMassIsItsCharacteristicEquation) {
  // A mass M on a massless rod k with a dashpot c and delayed rate feedback g: f(s) = M s^2 +
  // c s + k + g s e^(-s tau) = 0 (retarded: infinitely many roots, their chains going to Re s
  // -> -infinity). The region's count against an independent argument principle of f on 4e5
  // boundary points, every root a zero of f (Newton on f moves it by < 1e-11 |s|), the
  // verdict and the note, and ds / d(gain, tau, mass) against central differences.
  const double M = 1.0, k = 100.0, c = 0.2, g = 0.5, tau = 0.1;
  Network<double> net = test::MassOnSpring(k, M, c);
  net.actuators = {{"push", 1, Eigen::Vector3d::UnitZ(), false}};
  net.sensors = {{"rate", 1, Eigen::Vector3d::UnitZ(), false, 1}};
  net.controllers = {{"loop", 0, 0, g, tau}};
  const DampedRegion region{-80.0, 5.0, 200.0};
  const DampedRoots r = DampedNetworkRoots(net, region);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  EXPECT_EQ(r.found, r.count);
  EXPECT_EQ(r.unstable, 0);
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes.back().find("delayed"), std::string::npos) << r.notes.back();
  const auto f = [&](Complex s) { return M * s * s + c * s + k + g * s * std::exp(-s * tau); };
  const auto df = [&](Complex s) {
    return 2.0 * M * s + c + g * (1.0 - s * tau) * std::exp(-s * tau);
  };
  // The independent count: the winding of f along the region's boundary.
  const int n = 400000;
  const Complex corners[] = {{region.sigma_min, -region.omega_max},
                             {region.sigma_max, -region.omega_max},
                             {region.sigma_max, region.omega_max},
                             {region.sigma_min, region.omega_max}};
  double phase = 0.0;
  Complex last = f(corners[0]);
  for (int side = 0; side < 4; ++side)
    for (int i = 1; i <= n / 4; ++i) {
      const Complex s = corners[side] + (corners[(side + 1) % 4] - corners[side]) * (4.0 * i / n);
      const Complex v = f(s);
      phase += std::arg(v / last);
      last = v;
    }
  const int winding = static_cast<int>(std::lround(phase / (2.0 * M_PI)));
  EXPECT_EQ(r.count, winding);
  EXPECT_GT(winding, 6);
  for (const DampedRoot& q : r.roots) {
    Complex s = q.s;
    for (int it = 0; it < 5; ++it) s -= f(s) / df(s);
    EXPECT_LT(std::abs(s - q.s), 1e-11 * std::abs(q.s)) << q.s;
  }
  // Every root above the axis (the pair and the chain's), each in the three parameters.
  const auto complex = std::count_if(r.roots.begin(), r.roots.end(),
                                     [](const DampedRoot& q) { return q.s.imag() > 1e-6; });
  EXPECT_GE(complex, 3);
  EXPECT_EQ(
      test::ExpectRootGradientsAreCentralDifferences(net, r, {"loop.gain", "loop.tau", "mass.m"}),
      3 * complex);
}

TEST(NetworkLoop, TheUndampedSolverRefusesALoopAndBadLoopsAreRefused) {
  Network<double> net = Cantilever();
  for (NetworkMember<double>& m : net.members)
    m.section.cx = m.section.cy = m.section.cz = m.section.crz = 0.0;
  net.controllers = {{"loop", 0, 1, 1.0}};
  FrequencyRequest request;
  request.max_omega = 30.0;
  try {
    NetworkNaturalFrequencies(net, request);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("controller 'loop'"), std::string::npos) << e.what();
  }
  Network<double> bad = Cantilever();
  bad.controllers = {{"loop", 0, 7, 1.0}};
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
  bad = Cantilever();
  bad.sensors[0].direction.setZero();
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
  bad = Cantilever();
  bad.sensors[0].derivative = 3;
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
  bad = Cantilever();
  bad.controllers = {{"loop", 0, 1, std::nan("")}};
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace holzer
