// Members with an appendage (distributed absorbers, core/network/member3d.hpp EffectiveSection)
// against closed forms: a simply supported member has, per wavenumber k = n pi / L and motion,
// one root below the absorber frequency omega_a (acoustic) and one above the band gap
// (optical); roots accumulate at omega_a, so frequencies are asked for in windows on either
// side of it. With the absorbers damped (zeta_a, zeta_t) each wavenumber's two branches are the
// roots of a quartic in s; they accumulate at the absorbers' own roots, which the damped roots
// leave out in small squares.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "ad/network_gradients.hpp"
#include "core/network/damped_network.hpp"
#include "core/network/network_modes.hpp"
#include "core/network/network_operator.hpp"
#include "tests/support/damped_gradients.hpp"

namespace holzer {
namespace {

constexpr double kL = 2.0;

/// A member along e_z with principal axes turned 45 degrees about it (so bending x and y mix in
/// the global frame); both ends hold ux, uy, uz and the twist rz: bending simply supported in
/// both planes, axial and torsion fixed-fixed.
Network<double> SimplySupported(const Section<double>& s) {
  Network<double> net;
  net.name = "simply-supported";
  net.nodes = {{"a", Eigen::Vector3d::Zero()}, {"b", Eigen::Vector3d(0.0, 0.0, kL)}};
  net.members.push_back({"beam", 0, 1, s, Eigen::Vector3d(1.0, 1.0, 0.0), Eigen::Vector3d::Zero(),
                         Eigen::Vector3d::Zero()});
  for (int node : {0, 1}) {
    NetworkSupport pin;
    pin.node = node;
    pin.fixed = {true, true, true, false, false, true};
    net.supports.push_back(pin);
  }
  return net;
}

Section<double> EulerSection() {
  Section<double> s{50.0, 3.0, 1.0, 2.0, 1.0, 0.5};
  s.phi_a = 0.3;
  s.omega_a = 20.0;
  s.phi_t = 0.2;  // torsion: its own fraction, the same frequency
  s.omega_t = 20.0;
  return s;
}

/// The two roots omega^2 of m_eff(omega) omega^2 = E (E = EI k^4 / m, EA k^2 / m or
/// GJ k^2 / Ip): with lambda = omega^2, a = omega_a^2, m_eff = m (1 - phi + phi a / (a - lambda)),
/// (1 - phi) lambda^2 - (a + E) lambda + E a = 0 (own derivation), lower < a < upper.
std::pair<double, double> AppendageRoots(double E, double phi, double omega_a) {
  const double a = omega_a * omega_a;
  const double b = a + E, disc = std::sqrt(b * b - 4.0 * (1.0 - phi) * E * a);
  // Lower root without cancellation: product of the roots E a / (1 - phi).
  const double upper = (b + disc) / (2.0 * (1.0 - phi));
  return {E * a / ((1.0 - phi) * upper), upper};
}

/// The Euler member's closed-form roots (rad/s) in [lo, hi].
std::vector<double> EulerSpectrum(const Section<double>& s, double lo, double hi) {
  std::vector<double> out;
  struct Motion {
    double stiffness, inertia;
    int power;
    double phi, omega_0;
  };
  const Motion motions[] = {{s.EIx, s.m, 4, s.phi_a, s.omega_a},
                            {s.EIy, s.m, 4, s.phi_a, s.omega_a},
                            {s.EA, s.m, 2, s.phi_a, s.omega_a},
                            {s.GJ, s.Ip, 2, s.phi_t, s.omega_t}};
  for (const Motion& motion : motions)
    for (int n = 1; n < 100000; ++n) {
      const double k = n * M_PI / kL;
      const double E = motion.stiffness * std::pow(k, motion.power) / motion.inertia;
      const auto [lower, upper] = AppendageRoots(E, motion.phi, motion.omega_0);
      for (double w : {std::sqrt(lower), std::sqrt(upper)})
        if (w >= lo && w <= hi) out.push_back(w);
      if (std::sqrt(lower) > hi) break;
      if (std::sqrt(lower) < lo && std::sqrt(upper) > hi && std::sqrt(E) > hi) break;
    }
  std::sort(out.begin(), out.end());
  return out;
}

FrequencyResult Window(const Network<double>& net, double lo, double hi) {
  FrequencyRequest request;
  request.min_omega = lo;
  request.max_omega = hi;
  return NetworkNaturalFrequencies(net, request);
}

void ExpectSpectrum(const FrequencyResult& r, const std::vector<double>& expected, double tol) {
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  ASSERT_EQ(r.omega.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i)
    EXPECT_NEAR(r.omega[i] / expected[i], 1.0, tol) << "root " << i << " of " << expected.size();
}

TEST(NetworkAppendage, EulerMemberHasAcousticAndOpticalBranchesOfTheClosedForm) {
  const Section<double> s = EulerSection();
  const Network<double> net = SimplySupported(s);
  // The lower of the two band-gap tops (torsion: 22.4 rad/s; bending and axial: 23.9).
  const double gap_top =
      std::min(s.omega_a / std::sqrt(1.0 - s.phi_a), s.omega_t / std::sqrt(1.0 - s.phi_t));
  // Below omega_a: the acoustic roots of every n up to 0.999 omega_a (they accumulate at it).
  const double below = 0.999 * s.omega_a;
  const std::vector<double> lower = EulerSpectrum(s, 0.0, below);
  EXPECT_GT(lower.size(), 20u);
  ExpectSpectrum(Window(net, 0.0, below), lower, 1e-10);
  // Above: nothing in the band gap, then the optical branch of each motion.
  const std::vector<double> upper = EulerSpectrum(s, 1.001 * s.omega_a, 300.0);
  EXPECT_GT(upper.size(), 10u);
  EXPECT_GT(upper.front(), gap_top);
  ExpectSpectrum(Window(net, 1.001 * s.omega_a, 300.0), upper, 1e-10);
  EXPECT_TRUE(Window(net, 1.001 * s.omega_a, gap_top * 0.9999).omega.empty());
}

TEST(NetworkAppendage, TorsionAbsorbersOfTheirOwnFrequencyMakeASecondAccumulationPoint) {
  Section<double> s = EulerSection();
  s.omega_t = 50.0;
  const Network<double> net = SimplySupported(s);
  EXPECT_EQ(AppendageFrequencies(net), (std::vector<double>{20.0, 50.0}));
  for (auto [lo, hi] : {std::pair{0.0, 19.98}, std::pair{20.02, 49.95}, std::pair{50.05, 300.0}})
    ExpectSpectrum(Window(net, lo, hi), EulerSpectrum(s, lo, hi), 1e-10);
  EXPECT_THROW(Window(net, 20.02, 60.0), std::invalid_argument);
}

/// Determinant of the simply supported Timoshenko plane at wavenumber k (w = W sin kz,
/// psi = P cos kz), times (1 - r^2) to clear the absorber's pole: a cubic in omega^2,
///   [(m_eff omega^2 - kGA k^2)(rI omega^2 - EI k^2 - kGA) - (kGA k)^2] (1 - r^2).
double TimoshenkoDeterminant(const Section<double>& s, double k, double w) {
  const double r2 = w * w / (s.omega_a * s.omega_a);
  const double meff_w2_cleared = s.m * ((1.0 - s.phi_a) * (1.0 - r2) + s.phi_a) * w * w;
  return (meff_w2_cleared - s.kGAx * k * k * (1.0 - r2)) *
             (s.rIx * w * w - s.EIx * k * k - s.kGAx) -
         s.kGAx * s.kGAx * k * k * (1.0 - r2);
}

/// All sign changes of f on [lo, hi] (fine grid, then bisection to full precision).
std::vector<double> RootsOf(const std::function<double(double)>& f, double lo, double hi) {
  std::vector<double> out;
  const int n = 20000;
  double x0 = lo, f0 = f(lo);
  for (int i = 1; i <= n; ++i) {
    const double x1 = lo + (hi - lo) * i / n, f1 = f(x1);
    if ((f0 < 0.0) != (f1 < 0.0)) {
      double a = x0, b = x1, fa = f0;
      for (int it = 0; it < 200 && b - a > 1e-15 * b; ++it) {
        const double c = 0.5 * (a + b), fc = f(c);
        if ((fc < 0.0) == (fa < 0.0))
          a = c, fa = fc;
        else
          b = c;
      }
      out.push_back(0.5 * (a + b));
    }
    x0 = x1, f0 = f1;
  }
  return out;
}

TEST(NetworkAppendage, TimoshenkoMemberMatchesTheSimplySupportedDeterminantAcrossTheGap) {
  // Shear and rotary inertia in the x-z plane only; y-z Euler; axial and torsion much stiffer
  // (their roots stay above the window), so the window holds the two bending spectra.
  Section<double> s{1.0e6, 1.0e6, 1.0, 1.0, 1.0, 0.5};
  s.kGAx = 40.0;
  s.rIx = 0.01;
  s.phi_a = 0.35;
  s.omega_a = 20.0;
  const Network<double> net = SimplySupported(s);
  const double lo = 1.001 * s.omega_a, hi = 200.0;
  // n = 0: w = 0, psi = const at the cut-off sqrt(kGA / rI) (63.2 rad/s).
  std::vector<double> expected = {std::sqrt(s.kGAx / s.rIx)};
  for (int n = 1; n <= 60; ++n) {
    const double k = n * M_PI / kL;
    for (double w : RootsOf([&](double x) { return TimoshenkoDeterminant(s, k, x); }, lo, hi))
      expected.push_back(w);
    const auto [lower, upper] = AppendageRoots(s.EIy * std::pow(k, 4) / s.m, s.phi_a, s.omega_a);
    if (std::sqrt(upper) <= hi) expected.push_back(std::sqrt(upper));
    (void)lower;
  }
  std::sort(expected.begin(), expected.end());
  EXPECT_GT(expected.size(), 8u);
  // The window starts inside the band gap, where the effective mass is negative.
  ExpectSpectrum(Window(net, lo, hi), expected, 1e-9);
}

TEST(NetworkAppendage, RequestsThatReachTheAccumulationPointAreRejected) {
  const Network<double> net = SimplySupported(EulerSection());
  FrequencyRequest by_count;
  by_count.count = 5;
  EXPECT_THROW(NetworkNaturalFrequencies(net, by_count), std::invalid_argument);
  EXPECT_THROW(Window(net, 0.0, 30.0), std::invalid_argument);
  EXPECT_THROW(Window(net, 19.9999, 30.0), std::invalid_argument);
  EXPECT_NO_THROW(Window(net, 20.01, 30.0));
  Network<double> bad = net;
  bad.members[0].section.phi_a = 1.0;
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
  bad.members[0].section.phi_a = 0.2;
  bad.members[0].section.omega_a = 0.0;
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
  bad = net;
  bad.members[0].section.phi_t = -0.1;
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
}

TEST(NetworkAppendage, GradientsOfBothBranchesAgreeWithTheClosedForm) {
  const Section<double> s = EulerSection();
  const Network<double> net = SimplySupported(s);
  const std::vector<std::string> names = {"beam.phi_a", "beam.omega_a", "beam.m", "beam.EIx",
                                          "beam.phi_t"};
  // First bending-x root of each branch (n = 1): the closed form as a function of the
  // parameters, differentiated by central differences.
  auto closed = [&](const std::vector<double>& p, bool upper_branch) {
    const double E = p[3] * std::pow(M_PI / kL, 4) / p[2];
    const auto [lower, upper] = AppendageRoots(E, p[0], p[1]);
    return std::sqrt(upper_branch ? upper : lower);
  };
  const std::vector<double> p0 = {s.phi_a, s.omega_a, s.m, s.EIx, s.phi_t};
  for (bool upper_branch : {false, true}) {
    const double w0 = closed(p0, upper_branch);
    FrequencyRequest request;
    request.min_omega = w0 * (1.0 - 1e-6);
    request.max_omega = w0 * (1.0 + 1e-6);
    const NetworkModes modes = ComputeNetworkModes(net, request);
    ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
    ASSERT_EQ(modes.modes.size(), 1u);
    EXPECT_NEAR(modes.modes[0].omega / w0, 1.0, 1e-10);
    const NetworkFrequencyGradients g = NetworkFrequencyDerivatives(net, modes, names);
    for (size_t j = 0; j < names.size(); ++j) {
      std::vector<double> plus = p0, minus = p0;
      const double h = 1e-6 * p0[j];
      plus[j] += h, minus[j] -= h;
      const double fd = (closed(plus, upper_branch) - closed(minus, upper_branch)) / (2.0 * h);
      EXPECT_NEAR(g.d_omega(0, static_cast<int>(j)), fd, 1e-7 * std::abs(fd) + 1e-12)
          << names[j] << (upper_branch ? " (optical)" : " (acoustic)");
    }
  }
}

// ---- damped absorbers (core/network/damped_member.hpp, damped_network.hpp) ----

/// The roots s (Im s > 0) of one wavenumber and motion with damped absorbers: m_eff(s) s^2 + E
/// inertia = 0 with m_eff = inertia (1 - phi + phi (a + b s) / (s^2 + b s + a)), a = omega_0^2,
/// b = 2 zeta omega_0, is (1 - phi) s^4 + b s^3 + (a + E) s^2 + E b s + E a = 0 (own
/// derivation; zeta = 0 gives AppendageRoots with lambda = -s^2): the companion matrix's
/// eigenvalues, polished by Newton on the quartic.
std::vector<Complex> DampedAppendageRoots(double E, double phi, double omega_0, double zeta) {
  const double a = omega_0 * omega_0, b = 2.0 * zeta * omega_0;
  const double c[5] = {E * a, E * b, a + E, b, 1.0 - phi};  // c[k] s^k
  Eigen::Matrix4d companion = Eigen::Matrix4d::Zero();
  for (int k = 0; k < 4; ++k) companion(0, k) = -c[3 - k] / c[4];
  for (int k = 1; k < 4; ++k) companion(k, k - 1) = 1.0;
  std::vector<Complex> out;
  for (Complex s : Eigen::EigenSolver<Eigen::Matrix4d>(companion).eigenvalues()) {
    for (int it = 0; it < 3; ++it) {
      Complex p = c[4], dp = 0.0;
      for (int k = 3; k >= 0; --k) dp = dp * s + p, p = p * s + c[k];
      s -= p / dp;
    }
    if (s.imag() > 0.0) out.push_back(s);
  }
  return out;
}

/// EulerSection with damped absorbers: zeta_a = 0.05 on the translations' (omega_a = 20) and
/// zeta_t = 0.08 on the torsion's (the same omega, so a second square of its own).
Section<double> DampedAbsorberSection() {
  Section<double> s = EulerSection();
  s.zeta_a = 0.05, s.zeta_t = 0.08;
  return s;
}

TEST(DampedAppendage, DampedMemberAtImaginarySIsTheUndampedAppendageMember) {
  // zeta = 0 at s = i omega: member3d's stiffness of EffectiveSection(omega) on both sides of
  // omega_a, to rounding; with zeta > 0 its derivatives in phi_a, omega_a, zeta_a, zeta_t and s
  // are central differences'.
  Section<double> s = EulerSection();
  for (double w : {3.0, 12.0, 19.0, 21.5, 40.0}) {
    // A piece as long as its waves allow (DampedWaveSize <= 2, about 1.9).
    const double L = 1.9 / DampedWaveSize(s, 1.0, Complex(0.0, w), kAllMotions);
    const Matrix12<double> real = LocalDynamicStiffness(s, L, w);
    const Matrix12c K = DampedLocalStiffness(s, L, Complex(0.0, w), kAllMotions);
    EXPECT_LT((K - real.cast<Complex>()).cwiseAbs().maxCoeff(), 1e-13 * real.cwiseAbs().maxCoeff())
        << "omega " << w;
  }
  s = DampedAbsorberSection();
  const double L = 0.4, h = 1e-6;
  const Complex s0(-1.5, 18.0);
  PieceDirection d;
  d.s = 0.3, d.section.phi_a = 0.1, d.section.omega_a = 2.0, d.section.zeta_a = 0.04;
  d.section.zeta_t = 0.02, d.section.phi_t = 0.05, d.section.omega_t = -1.0;
  const auto at = [&](double t) {
    Section<double> q = s;
    q.phi_a += 0.1 * t, q.omega_a += 2.0 * t, q.zeta_a += 0.04 * t;
    q.zeta_t += 0.02 * t, q.phi_t += 0.05 * t, q.omega_t -= t;
    return DampedLocalStiffness(q, L, s0 + 0.3 * t, kAllMotions);
  };
  Matrix12c dK;
  DampedLocalStiffness(s, L, s0, kAllMotions, &d, &dK);
  const Matrix12c fd = (at(h) - at(-h)) / (2.0 * h);
  EXPECT_LT((fd - dK).cwiseAbs().maxCoeff(), 1e-7 * dK.cwiseAbs().maxCoeff());
}

TEST(DampedAppendage, SimplySupportedRootsAreTheQuarticsOutsideTheSquares) {
  // Every motion and wavenumber k = n pi / L has the quartic's two roots above the axis; those
  // of large n crowd at the absorbers' roots s_a = omega_a (-zeta + i sqrt(1 - zeta^2)), inside
  // the two squares (half-width 1 % of |s_a|). Every closed-form root in the region and outside
  // the squares (51 of them) is found, to 2e-12 relative, and no other.
  const Section<double> s = DampedAbsorberSection();
  const Network<double> net = SimplySupported(s);
  const DampedRegion region = DefaultDampedRegion(45.0);
  const DampedRoots r = DampedNetworkRoots(net, region);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  EXPECT_EQ(r.count, r.found);
  ASSERT_EQ(r.excluded.size(), 2u);
  std::vector<Complex> expected;
  struct Motion {
    double stiffness, inertia;
    int power;
    double phi, omega_0, zeta;
  };
  const Motion motions[] = {{s.EIx, s.m, 4, s.phi_a, s.omega_a, s.zeta_a},
                            {s.EIy, s.m, 4, s.phi_a, s.omega_a, s.zeta_a},
                            {s.EA, s.m, 2, s.phi_a, s.omega_a, s.zeta_a},
                            {s.GJ, s.Ip, 2, s.phi_t, s.omega_t, s.zeta_t}};
  for (const Motion& motion : motions)
    for (int n = 1; n < 2000; ++n) {
      const double k = n * M_PI / kL;
      const double E = motion.stiffness * std::pow(k, motion.power) / motion.inertia;
      for (const Complex root : DampedAppendageRoots(E, motion.phi, motion.omega_0, motion.zeta))
        if (root.real() > r.region.sigma_min && root.real() < r.region.sigma_max &&
            root.imag() < r.region.omega_max && !Excluded(r.excluded, root))
          expected.push_back(root);
    }
  EXPECT_GT(expected.size(), 40u);
  ASSERT_EQ(r.roots.size(), expected.size());
  for (const Complex& e : expected) {
    double nearest = 1e300;
    for (const DampedRoot& q : r.roots) nearest = std::min(nearest, std::abs(q.s - e));
    EXPECT_LT(nearest, 2e-12 * std::abs(e)) << "closed form " << e;  // measured: 4.3e-13
  }
  for (const DampedExclusion& e : r.excluded) {
    EXPECT_NEAR(std::abs(e.center), 20.0, 1e-12);
    EXPECT_NE(e.what.find("'beam'"), std::string::npos) << e.what;
    EXPECT_GT(e.roots_near, 0) << e.what;
  }
}

TEST(DampedAppendage, GradientsOfTheAbsorbersAreCentralDifferences) {
  // ds/dp = -(x^T D_p x) / (x^T D_s x) for the absorbers' fraction, frequency and damping
  // ratios against central differences of re-solved roots, on both branches.
  const Network<double> net = SimplySupported(DampedAbsorberSection());
  const DampedRoots r = DampedNetworkRoots(net, DefaultDampedRegion(30.0));
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  const std::vector<std::string> names = {"beam.phi_a", "beam.omega_a", "beam.zeta_a",
                                          "beam.zeta_t", "beam.EIx"};
  EXPECT_GT(test::ExpectRootGradientsAreCentralDifferences(net, r, names), 40);
}

TEST(DampedAppendage, UndampedAbsorbersRespondAsTheRealSolverAndDampedOnesAbsorb) {
  // zeta = 0: D(i omega) u = F is the real solver's response on both sides of omega_a; damped
  // absorbers turn the response at omega_a finite and out of phase.
  Network<double> net = SimplySupported(EulerSection());
  net.nodes.push_back({"mid", Eigen::Vector3d(0.0, 0.0, 0.5 * kL)});
  NetworkMember<double> half = net.members[0];
  net.members[0].node_b = 2, net.members[0].name = "left";
  half.node_a = 2, half.name = "right";
  net.members.push_back(half);
  NodeLoad load;
  load.node = 2, load.load(0) = 1.0, load.load(5) = 0.3;
  for (double w : {7.0, 18.5, 23.0}) {
    const NetworkResponse real = NetworkHarmonicResponse(net, w, {load});
    const NetworkResponse complex = DampedHarmonicResponse(net, w, {load});
    ASSERT_EQ(complex.status, ComputationStatus::kSuccess) << complex.message;
    const double size = real.node_displacements.cwiseAbs().maxCoeff();
    EXPECT_LT((complex.node_displacements - real.node_displacements).cwiseAbs().maxCoeff(),
              1e-12 * size)
        << w;
    EXPECT_LT(complex.node_displacements_imag.cwiseAbs().maxCoeff(), 1e-12 * size) << w;
  }
  for (NetworkMember<double>& m : net.members) m.section.zeta_a = m.section.zeta_t = 0.05;
  const NetworkResponse at = DampedHarmonicResponse(net, 20.0, {load});
  ASSERT_EQ(at.status, ComputationStatus::kSuccess) << at.message;
  EXPECT_TRUE(at.node_displacements.allFinite());
  EXPECT_GT(std::abs(at.node_displacements_imag(2, 0)),
            1e-3 * std::abs(at.node_displacements(2, 0)));
}

TEST(DampedAppendage, FileChecksTheAbsorbersDampingRatio) {
  Network<double> net = SimplySupported(DampedAbsorberSection());
  net.members[0].section.zeta_a = 1.0;
  EXPECT_THROW(net.Validate(), std::invalid_argument);
  net.members[0].section.zeta_a = -0.1;
  EXPECT_THROW(net.Validate(), std::invalid_argument);
  net.members[0].section.zeta_a = 0.1, net.members[0].section.omega_a = 0.0;
  net.members[0].section.phi_a = 0.0;
  EXPECT_THROW(net.Validate(), std::invalid_argument);
  // The undamped solver refuses damped absorbers, naming them.
  Network<double> damped = SimplySupported(DampedAbsorberSection());
  try {
    Window(damped, 0.0, 10.0);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("zeta_a"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace holzer
