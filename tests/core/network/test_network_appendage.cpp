// Members with an appendage (distributed absorbers, core/network/member3d.hpp EffectiveSection)
// against closed forms: a simply supported member has, per wavenumber k = n pi / L and motion,
// one root below the absorber frequency omega_a (acoustic) and one above the band gap
// (optical); roots accumulate at omega_a, so frequencies are asked for in windows on either
// side of it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "ad/network_gradients.hpp"
#include "core/network/network_modes.hpp"
#include "core/network/network_operator.hpp"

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

}  // namespace
}  // namespace holzer
