// Damped members and the complex roots of damped networks (core/network/damped_member.hpp,
// damped_network.hpp) against closed forms: the damped member at s = i omega is the undamped
// member of member3d.hpp, its derivatives are central differences', a viscously damped beam's
// roots are s = -c / 2m +- i sqrt(omega_n^2 - (c / 2m)^2), a Kelvin-Voigt beam's solve
// s^2 + eta omega_n^2 s + omega_n^2 = 0, a mass on a spring and dashpot has its two roots, a
// rod ending in its matched dashpot has none, and every count closes.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "core/network/damped_network.hpp"
#include "core/network/network_operator.hpp"
#include "tests/support/damped_gradients.hpp"
#include "tests/support/mass_on_spring.hpp"

namespace holzer {
namespace {

/// The roots x_n of cos x cosh x = -1 (a cantilever's omega_n = x_n^2 sqrt(EI / (m L^4))).
constexpr double kCantileverX[] = {1.8751040687119611, 4.6940911329741745, 7.8547574382376126,
                                   10.995540734875467, 14.137168391046471, 17.278759532088237};

Section<double> TestSection() {
  Section<double> s{2.0e6, 3.0e5, 1.5e4, 2.5e4, 2.7, 0.4};
  s.F0 = -3000.0, s.kx = 1e4, s.Gy = 500.0, s.kz = 2e3, s.krz = 10.0;
  return s;
}

TEST(DampedMember, AtImaginarySIsTheUndampedMember) {
  // Bending with preload, Winkler and Pasternak foundations, the rods on theirs: K(i omega) of
  // the exponential equals member3d's closed forms to rounding while the piece is short.
  const Section<double> s = TestSection();
  for (double L : {0.3, 1.0, 2.0})
    for (double w : {0.0, 5.0, 50.0, 300.0, 900.0}) {
      if (DampedWaveSize(s, L, Complex(0.0, w), kAllMotions) > 2.0) continue;
      const Matrix12<double> real = LocalDynamicStiffness(s, L, w);
      const Matrix12c K = DampedLocalStiffness(s, L, Complex(0.0, w), kAllMotions);
      EXPECT_LT((K - real.cast<Complex>()).cwiseAbs().maxCoeff(),
                1e-13 * real.cwiseAbs().maxCoeff())
          << "L " << L << " omega " << w;
    }
}

TEST(DampedMember, DerivativesAreCentralDifferences) {
  Section<double> s = TestSection();
  s.cx = 3.0, s.cz = 1.0, s.crz = 0.2, s.eta = 1e-3;
  const double L = 1.3, h = 1e-4;
  const Complex s0(-2.0, 40.0);
  PieceDirection along_s;
  along_s.s = 1.0;
  PieceDirection mixed;
  mixed.L = 1.0, mixed.section.EIx = 100.0, mixed.section.eta = 1e-4, mixed.section.cx = 0.5;
  mixed.section.m = 0.1, mixed.section.GJ = 50.0;
  const auto at = [&](double t) {
    Section<double> q = s;
    q.EIx += 100.0 * t, q.eta += 1e-4 * t, q.cx += 0.5 * t, q.m += 0.1 * t, q.GJ += 50.0 * t;
    return DampedLocalStiffness(q, L + t, s0, kAllMotions);
  };
  Matrix12c dK;
  DampedLocalStiffness(s, L, s0, kAllMotions, &along_s, &dK);
  const Matrix12c fd_s = (DampedLocalStiffness(s, L, s0 + h, kAllMotions) -
                          DampedLocalStiffness(s, L, s0 - h, kAllMotions)) /
                         (2.0 * h);
  EXPECT_LT((fd_s - dK).cwiseAbs().maxCoeff(), 1e-7 * dK.cwiseAbs().maxCoeff());
  DampedLocalStiffness(s, L, s0, kAllMotions, &mixed, &dK);
  const Matrix12c fd = (at(h) - at(-h)) / (2.0 * h);
  EXPECT_LT((fd - dK).cwiseAbs().maxCoeff(), 1e-7 * dK.cwiseAbs().maxCoeff());
}

/// A cantilever along z, clamped at its root: EIx = 1, EIy = 2.3, m = 1, L = 1, and rods.
Network<double> Cantilever() {
  Network<double> net;
  net.name = "cantilever";
  net.nodes = {{"root", {0, 0, 0}}, {"tip", {0, 0, 1}}};
  NetworkMember<double> m;
  m.name = "beam", m.node_a = 0, m.node_b = 1;
  m.section = Section<double>{50.0, 8.0, 1.0, 2.3, 1.0, 0.1};
  m.ref = {1, 0, 0}, m.offset_a.setZero(), m.offset_b.setZero();
  net.members = {m};
  NetworkSupport support;
  support.node = 0, support.fixed.fill(true);
  net.supports = {support};
  return net;
}

TEST(DampedRoots, ViscousBeamRootsAreTheClosedForm) {
  // c = 3 per length on both bending planes: every bending mode s = -1.5 +- i sqrt(omega_n^2 -
  // 2.25); the rods (no damping) stay on the imaginary axis. Region omega_max = 200.
  Network<double> net = Cantilever();
  net.members[0].section.cx = net.members[0].section.cy = 3.0;
  const DampedRoots r = DampedNetworkRoots(net, DefaultDampedRegion(200.0));
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  EXPECT_EQ(r.count, r.found);
  int bending = 0;
  for (double EI : {1.0, 2.3})
    for (double x : kCantileverX) {
      const double wn = x * x * std::sqrt(EI);
      if (wn >= 200.0) continue;
      const Complex exact(-1.5, std::sqrt(wn * wn - 2.25));
      double nearest = 1e300;
      for (const DampedRoot& q : r.roots) nearest = std::min(nearest, std::abs(q.s - exact));
      EXPECT_LT(nearest, 1e-12 * std::abs(exact)) << exact;
      ++bending;
    }
  // The undamped rods: axial x = (2n - 1) pi / 2 sqrt(EA / m) / L, torsion with GJ / Ip.
  int rods = 0;
  for (const DampedRoot& q : r.roots)
    if (std::abs(q.s.real()) < 1e-9 * std::abs(q.s)) ++rods;
  EXPECT_EQ(static_cast<int>(r.roots.size()), bending + rods);
  EXPECT_EQ(r.count, 2 * static_cast<int>(r.roots.size()));
  for (const DampedRoot& q : r.roots) {
    EXPECT_NEAR(q.zeta, -q.s.real() / std::abs(q.s), 1e-15);
    EXPECT_LT(q.precision, 1e-11 * std::abs(q.s));
  }
}

TEST(DampedRoots, AMemberBetweenTwoClampsHasItsClampedRoots) {
  // One member clamped at both ends: D has no unknowns, every root is one of the member's
  // clamped-clamped roots, so the member has pole-free pieces (their joints carry the modes):
  // each bending root s = -c / 2m +- i sqrt(omega_n^2 - (c / 2m)^2), omega_n = x_n^2 sqrt(EI /
  // m L^4), cos x cosh x = 1.
  Network<double> net = Cantilever();
  NetworkSupport far;
  far.node = 1, far.fixed.fill(true);
  net.supports.push_back(far);
  net.members[0].section.cx = net.members[0].section.cy = 3.0;
  const DampedRoots r = DampedNetworkRoots(net, DefaultDampedRegion(70.0));
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  EXPECT_EQ(r.count, r.found);
  EXPECT_TRUE(r.notes.empty());
  const double x[] = {4.7300407448627040, 7.8532046240958376};
  int bending = 0;
  for (double EI : {1.0, 2.3})
    for (double xn : x) {
      const double wn = xn * xn * std::sqrt(EI);
      if (wn >= 70.0) continue;
      const Complex exact(-1.5, std::sqrt(wn * wn - 2.25));
      double nearest = 1e300;
      for (const DampedRoot& q : r.roots) nearest = std::min(nearest, std::abs(q.s - exact));
      EXPECT_LT(nearest, 1e-10 * std::abs(exact)) << "EI " << EI << " x " << xn;
      ++bending;
    }
  EXPECT_EQ(bending, 3);
}

TEST(DampedRoots, ANodeAtEveryJointIsSearchedAgainOnPoleFreePieces) {
  // Two equal rods in a line between two clamps, free at the joint: the whole rod's even axial
  // (and torsion) modes have a node at the joint, where each member vibrates clamped-clamped,
  // a zero of the long pieces' cancelled determinant that D (the joint's DOFs) does not show.
  // The count does not close there; the search on pole-free pieces finds every axial root of
  // the rod of length 2 with viscous cz: s = -cz / 2m +- i sqrt(w_k^2 - (cz / 2m)^2), w_k =
  // k pi / 2 sqrt(EA / m).
  Network<double> net;
  net.name = "rods";
  net.nodes = {{"a", {0, 0, 0}}, {"joint", {0, 0, 1}}, {"b", {0, 0, 2}}};
  for (int k = 0; k < 2; ++k) {
    NetworkMember<double> m;
    m.name = k == 0 ? "inner" : "outer";
    m.node_a = k, m.node_b = k + 1;
    m.section = Section<double>{50.0, 8.0, 100.0, 230.0, 1.0, 0.1};  // one long piece each
    m.section.cx = m.section.cy = m.section.cz = 0.4, m.section.crz = 0.04;
    m.ref = {1, 0, 0}, m.offset_a.setZero(), m.offset_b.setZero();
    net.members.push_back(m);
  }
  for (int node : {0, 2}) {
    NetworkSupport clamp;
    clamp.node = node, clamp.fixed.fill(true);
    net.supports.push_back(clamp);
  }
  const DampedRoots r = DampedNetworkRoots(net, DefaultDampedRegion(25.0));
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  EXPECT_EQ(r.count, r.found);
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes.back().find("searched again on pole-free pieces"), std::string::npos)
      << r.notes.back();
  int axial = 0;
  for (int k = 1; k < 10; ++k) {
    const double wk = k * M_PI / 2.0 * std::sqrt(50.0);
    if (wk >= 25.0) break;
    const Complex exact(-0.2, std::sqrt(wk * wk - 0.04));
    double nearest = 1e300;
    for (const DampedRoot& q : r.roots) nearest = std::min(nearest, std::abs(q.s - exact));
    EXPECT_LT(nearest, 1e-10 * std::abs(exact)) << "k " << k;
    ++axial;
  }
  EXPECT_EQ(axial, 2);
}

TEST(DampedRoots, KelvinVoigtBeamSolvesItsQuadratic) {
  // EI (1 + eta s), eta = 2e-3: each bending mode's s^2 + eta omega_n^2 s + omega_n^2 = 0 (the
  // mode shapes do not change: the stiffness is scaled by one factor in every member); modes
  // above omega = 1 / eta are overdamped (two real roots), which the axis scan finds.
  Network<double> net = Cantilever();
  net.members[0].section.eta = 2e-3;
  const DampedRoots r = DampedNetworkRoots(net, DefaultDampedRegion(120.0));
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  for (double EI : {1.0, 2.3})
    for (double x : kCantileverX) {
      const double wn = x * x * std::sqrt(EI);
      if (wn >= 100.0) continue;
      const double b = 2e-3 * wn * wn;
      const Complex exact = (-b + std::sqrt(Complex(b * b - 4.0 * wn * wn))) / 2.0;
      double nearest = 1e300;
      for (const DampedRoot& q : r.roots) nearest = std::min(nearest, std::abs(q.s - exact));
      EXPECT_LT(nearest, 1e-11 * std::abs(exact)) << exact;
    }
}

using test::MassOnSpring;

TEST(DampedRoots, OneDegreeOfFreedomUnderAndOverDamped) {
  // M s^2 + c s + k = 0: k = 400, M = 1; c = 8 (zeta 0.2) gives a pair, c = 50 (zeta 1.25)
  // two real roots, found on the axis.
  for (double c : {8.0, 50.0}) {
    const DampedRoots r =
        DampedNetworkRoots(MassOnSpring(400.0, 1.0, c), DefaultDampedRegion(100.0));
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    EXPECT_EQ(r.count, 2) << c;
    const Complex disc = std::sqrt(Complex(c * c - 1600.0));
    for (const Complex exact : {(-c + disc) / 2.0, (-c - disc) / 2.0}) {
      if (exact.imag() < 0.0) continue;
      double nearest = 1e300;
      for (const DampedRoot& q : r.roots) nearest = std::min(nearest, std::abs(q.s - exact));
      EXPECT_LT(nearest, 1e-12 * std::abs(exact)) << "c " << c << " root " << exact;
    }
    if (c == 8.0) {
      EXPECT_NEAR(r.roots.at(0).zeta, 0.2, 1e-14);
    }
  }
}

TEST(DampedRoots, ARodEndingInItsMatchedDashpotHasNoRoot) {
  // EA u'' = m s^2 u, fixed at 0, EA u'(L) + c s u(L) = 0 with c = sqrt(EA m): the
  // characteristic function is c s e^(gamma L), which has no zero: the wave is absorbed. The
  // count says 0; the same rod with half that dashpot has roots (the count says so too).
  const double EA = 4.0, m = 1.0;
  for (const double c : {std::sqrt(EA * m), 0.5 * std::sqrt(EA * m)}) {
    Network<double> net = MassOnSpring(EA, 0.0, c);
    net.bodies.clear();
    net.members[0].section.m = m;
    // Not the default region: far left the rod's end stiffness and the dashpot cancel to
    // e^(2 sigma L / a), below rounding at sigma = -40 (det D is noise there).
    const DampedRoots r = DampedNetworkRoots(net, DampedRegion{-8.0, 2.0, 40.0});
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    if (c == std::sqrt(EA * m)) {
      EXPECT_EQ(r.count, 0);
      EXPECT_TRUE(r.roots.empty());
    } else {
      // sqrt(EA m) cosh(gamma L) + c sinh(gamma L) = 0, tanh(gamma L) = -2: gamma L =
      // -(ln 3) / 2 + i pi (n + 1/2), s = gamma sqrt(EA / m): Re s = -ln 3 for every root.
      EXPECT_GT(r.count, 0);
      for (const DampedRoot& q : r.roots) EXPECT_NEAR(q.s.real(), -std::log(3.0), 1e-10) << q.s;
    }
  }
}

TEST(DampedRoots, TheUndampedSolverRefusesADampedModel) {
  Network<double> net = Cantilever();
  net.members[0].section.cx = 1.0;
  try {
    NetworkNaturalFrequencies(net, FrequencyRequest{3});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("holzer roots"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace holzer

namespace holzer {
namespace {

TEST(DampedRoots, GradientsOfEveryParameterKindAreCentralDifferences) {
  // A cantilever with viscous and Kelvin-Voigt damping, a tip body, a tip spring with a
  // dashpot and a damper between the tip and a second node: ds/dp = -(x^T D_p x) / (x^T D_s x)
  // against central differences of re-solved roots for a section stiffness, its mass, both
  // damping kinds, the body's mass, the spring's dashpot, the damper and a node coordinate.
  Network<double> net = Cantilever();
  Section<double>& s = net.members[0].section;
  s.cx = 0.8, s.cy = 1.1, s.crz = 0.05, s.cz = 2.0, s.eta = 1e-3;
  net.nodes.push_back({"side", {0.3, 0.2, 0.6}});
  NetworkMember<double> stub = net.members[0];
  stub.name = "stub", stub.node_a = 0, stub.node_b = 2;
  net.members.push_back(stub);
  NetworkBody<double> body;
  body.name = "tipmass", body.node = 1, body.m = 0.2, body.Jxx = body.Jyy = 0.01, body.Jzz = 0.02;
  body.c.setZero();
  net.bodies = {body};
  NetworkSpring<double> spring;
  spring.name = "mount", spring.node = 1, spring.k.setZero(), spring.c.setZero();
  spring.k(0) = 3.0, spring.c(0) = 0.4, spring.c(4) = 0.01;
  net.springs = {spring};
  net.dampers = {NetworkDamper<double>{"strut", 1, 2, 0.7}};
  const DampedRegion region{-60.0, 3.0, 60.0};
  const DampedRoots r = DampedNetworkRoots(net, region);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  const std::vector<std::string> names = {"beam.EIx",  "beam.m",   "beam.cx", "beam.eta",
                                          "tipmass.m", "mount.cx", "strut.c", "side.x",
                                          "beam.GJ",   "mount.cry"};
  EXPECT_GT(test::ExpectRootGradientsAreCentralDifferences(net, r, names), 40);
}

TEST(DampedRoots, CriticalDampingIsADefectiveRootWithoutDerivative) {
  // M s^2 + c s + k with c = 2 sqrt(k M) = 40: s = -20 twice with one mode (defective): the
  // count is 2, the root has multiplicity 2, is marked defective and has no derivative.
  const Network<double> net = MassOnSpring(400.0, 1.0, 40.0);
  const DampedRoots r = DampedNetworkRoots(net, DefaultDampedRegion(100.0));
  EXPECT_EQ(r.count, 2);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  ASSERT_EQ(r.roots.size(), 1u);
  EXPECT_NEAR(r.roots[0].s.real(), -20.0, 1e-6);
  EXPECT_EQ(r.roots[0].multiplicity, 2);
  EXPECT_TRUE(r.roots[0].defective);
  const Eigen::MatrixXcd d = DampedRootDerivatives(net, r, {"dashpot.cz"});
  EXPECT_TRUE(std::isnan(d(0, 0).real()));
}

}  // namespace
}  // namespace holzer

namespace holzer {
namespace {

TEST(DampedResponse, MassSpringDashpotIsTheClosedForm) {
  // u = F / (k - M omega^2 + i c omega) for k = 400, M = 1, c = 8 at three frequencies.
  const Network<double> net = MassOnSpring(400.0, 1.0, 8.0);
  for (double w : {5.0, 20.0, 60.0}) {
    NodeLoad load;
    load.node = 1;
    load.load(2) = 3.0;
    const NetworkResponse r = DampedHarmonicResponse(net, w, {load});
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    const Complex exact = 3.0 / Complex(400.0 - w * w, 8.0 * w);
    const Complex u(r.node_displacements(1, 2), r.node_displacements_imag(1, 2));
    EXPECT_LT(std::abs(u - exact), 1e-14 * std::abs(exact)) << w;
  }
}

TEST(DampedResponse, UndampedItIsTheRealResponseAndItIsReciprocal) {
  // Without damping D(i omega) = K(omega): the real solver's response to 1e-12; with damping
  // D is complex symmetric, so the response at b to a force at a equals the response at a to
  // the same force at b (Maxwell-Betti) to rounding; the real solver refuses a damped model.
  Network<double> net = Cantilever();
  net.nodes.push_back({"side", {0.3, 0.2, 0.6}});
  NetworkMember<double> stub = net.members[0];
  stub.name = "stub", stub.node_a = 0, stub.node_b = 2;
  net.members.push_back(stub);
  NodeLoad at_tip, at_side;
  at_tip.node = 1, at_tip.load(0) = 1.0;
  at_side.node = 2, at_side.load(1) = 1.0;
  const double w = 7.3;
  const NetworkResponse real = NetworkHarmonicResponse(net, w, {at_tip});
  const NetworkResponse complex = DampedHarmonicResponse(net, w, {at_tip});
  ASSERT_EQ(complex.status, ComputationStatus::kSuccess) << complex.message;
  EXPECT_LT((complex.node_displacements - real.node_displacements).cwiseAbs().maxCoeff(),
            1e-12 * real.node_displacements.cwiseAbs().maxCoeff());
  EXPECT_LT(complex.node_displacements_imag.cwiseAbs().maxCoeff(),
            1e-12 * real.node_displacements.cwiseAbs().maxCoeff());
  net.members[0].section.cx = 0.8, net.members[0].section.eta = 2e-3;
  net.dampers = {NetworkDamper<double>{"strut", 1, 2, 0.7}};
  const NetworkResponse a = DampedHarmonicResponse(net, w, {at_tip});
  const NetworkResponse b = DampedHarmonicResponse(net, w, {at_side});
  const Complex ab(a.node_displacements(2, 1), a.node_displacements_imag(2, 1));
  const Complex ba(b.node_displacements(1, 0), b.node_displacements_imag(1, 0));
  EXPECT_GT(std::abs(ab.imag()), 1e-6 * std::abs(ab));  // damped: not in phase
  EXPECT_LT(std::abs(ab - ba), 1e-12 * std::abs(ab));
  EXPECT_THROW(NetworkHarmonicResponse(net, w, {at_tip}), std::invalid_argument);
}

}  // namespace
}  // namespace holzer

namespace holzer {
namespace {

TEST(DampedResponse, HystereticDampingForResponsesOnly) {
  // A massless rod of stiffness k (1 + i gamma) with a mass M: u = F / (k (1 + i gamma) -
  // M omega^2) at positive frequencies; roots refuse it (not causal).
  Network<double> net = MassOnSpring(400.0, 1.0, 0.0);
  net.members[0].section.gamma = 0.05;
  NodeLoad load;
  load.node = 1, load.load(2) = 1.0;
  for (double w : {10.0, 19.0, 30.0}) {
    const NetworkResponse r = DampedHarmonicResponse(net, w, {load});
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    const Complex exact = 1.0 / (400.0 * Complex(1.0, 0.05) - w * w);
    const Complex u(r.node_displacements(1, 2), r.node_displacements_imag(1, 2));
    EXPECT_LT(std::abs(u - exact), 1e-13 * std::abs(exact)) << w;
  }
  try {
    DampedNetworkRoots(net, DefaultDampedRegion(50.0));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not causal"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace holzer

namespace holzer {
namespace {

/// The cantilever with a dashpot c along x at its tip.
Network<double> CantileverWithTipDashpot(double c) {
  Network<double> net = Cantilever();
  NetworkSpring<double> d;
  d.name = "dashpot", d.node = 1, d.k.setZero(), d.c.setZero();
  d.c(0) = c;
  net.springs = {d};
  return net;
}

TEST(DampedRoots, ATipDashpotSweptThroughCriticalMakesModeOneOverdamped) {
  // As c grows the first x-bending pair moves to the real axis, coalesces there (a defective
  // double root at the critical c*) and splits into two real roots. Every count closes on the
  // way; c* is bisected on whether the pair is still complex, and next to it the two roots are
  // within sqrt(eps) of each other, found as one root of multiplicity 2 or as two.
  const DampedRegion region{-20.0, 1.0, 20.0};
  const auto lowest = [&](double c, DampedRoots* out) {
    *out = DampedNetworkRoots(CantileverWithTipDashpot(c), region);
    EXPECT_EQ(out->status, ComputationStatus::kSuccess) << "c " << c << ": " << out->message;
    EXPECT_EQ(out->count, out->found) << c;
    std::vector<const DampedRoot*> mode1;
    for (const DampedRoot& q : out->roots)
      if ((q.kind == "bending-x" || q.kind == "real") && std::abs(q.s) < 10.0) mode1.push_back(&q);
    return mode1;
  };
  DampedRoots r;
  const auto below = lowest(1.0, &r);
  ASSERT_EQ(below.size(), 1u);
  EXPECT_GT(below[0]->s.imag(), 1.0);  // underdamped
  const auto above = lowest(2.0, &r);
  ASSERT_EQ(above.size(), 2u);  // overdamped: two real roots
  for (const DampedRoot* q : above) EXPECT_EQ(q->s.imag(), 0.0);
  double a = 1.0, b = 2.0;
  for (int it = 0; it < 44; ++it) {
    const double c = 0.5 * (a + b);
    const auto m = lowest(c, &r);
    const bool complex = m.size() == 1 && m[0]->s.imag() > 0.0 && m[0]->multiplicity == 1;
    (complex ? a : b) = c;
  }
  const auto at = lowest(b, &r);
  int multiplicity = 0;
  for (const DampedRoot* q : at) multiplicity += q->multiplicity;
  EXPECT_EQ(multiplicity, 2) << "c* = " << b;
  if (at.size() == 2) {
    EXPECT_LT(std::abs(at[0]->s - at[1]->s), 1e-5 * std::abs(at[0]->s));
  } else if (at.size() == 1) {
    EXPECT_TRUE(at[0]->defective);
  }
}

}  // namespace
}  // namespace holzer

namespace holzer {
namespace {

TEST(DampedMember, TimoshenkoAtImaginarySIsTheUndampedMember) {
  Section<double> s{2.0e6, 3.0e5, 1.5e4, 2.5e4, 2.7, 0.4};
  s.kGAx = 4e5, s.rIx = 0.02, s.kGAy = 9e5, s.rIy = 0.05;
  for (double L : {0.3, 1.0})
    for (double w : {0.0, 5.0, 50.0, 300.0}) {
      const Matrix12<double> real = LocalDynamicStiffness(s, L, w);
      const Matrix12c K = DampedLocalStiffness(s, L, Complex(0.0, w), kAllMotions);
      EXPECT_LT((K - real.cast<Complex>()).cwiseAbs().maxCoeff(),
                1e-13 * real.cwiseAbs().maxCoeff())
          << "L " << L << " omega " << w;
    }
}

TEST(DampedRoots, KelvinVoigtTimoshenkoBeamSolvesItsQuadratic) {
  // Kelvin-Voigt damping scales every stiffness (EI and kGA) by 1 + eta s: each undamped
  // Timoshenko mode omega_n (shear and rotary inertia) becomes s^2 + eta omega_n^2 s +
  // omega_n^2 = 0 exactly.
  Network<double> net = Cantilever();
  Section<double>& s = net.members[0].section;
  s.kGAx = 30.0, s.rIx = 0.004, s.kGAy = 60.0, s.rIy = 0.004;
  FrequencyRequest request;
  request.max_omega = 80.0;
  const FrequencyResult undamped = NetworkNaturalFrequencies(net, request);
  s.eta = 2e-3;
  const DampedRoots r = DampedNetworkRoots(net, DefaultDampedRegion(80.0));
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  ASSERT_GT(undamped.omega.size(), 4u);
  for (double wn : undamped.omega) {
    if (wn >= 78.0) continue;
    const double b = 2e-3 * wn * wn;
    const Complex exact = (-b + std::sqrt(Complex(b * b - 4.0 * wn * wn))) / 2.0;
    double nearest = 1e300;
    for (const DampedRoot& q : r.roots) nearest = std::min(nearest, std::abs(q.s - exact));
    EXPECT_LT(nearest, 1e-10 * std::abs(exact)) << exact;
  }
}

}  // namespace
}  // namespace holzer
