// Natural frequencies of 3-D networks against closed forms: a cantilever in any orientation
// carries four decoupled spectra (bending in x and y, torsion, axial); free structures have six
// rigid-body modes; supports and springs remove them one by one; a skew pinned-pinned line of
// members with axial preload (tension, compression up to the Euler load) or Timoshenko shear
// (both spectra, above the cut-off) has the simply supported closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "core/frequencies.hpp"
#include "core/network/network_modes.hpp"
#include "core/network/network_operator.hpp"
#include "core/network/reference_networks.hpp"
#include "core/reference_models.hpp"
#include "tests/core/network/line_networks.hpp"
#include "tests/support/beam_roots.hpp"

namespace holzer {
namespace {

using test::Cantilever;
using test::CantileverRoot;
using test::ClampedClampedRoot;
using test::PinnedLine;
using test::SkewAxis;
using test::WorstRelativeError;

std::vector<double> CantileverSpectrum(const Section<double>& s, double L, double max_omega) {
  std::vector<double> w;
  for (double EI : {s.EIx, s.EIy})
    for (int n = 1;; ++n) {
      const double x = CantileverRoot(n);
      const double omega = x * x * std::sqrt(EI / (s.m * std::pow(L, 4)));
      if (omega > max_omega) break;
      w.push_back(omega);
    }
  for (auto [S, mu] : {std::pair{s.EA, s.m}, std::pair{s.GJ, s.Ip}})
    for (int n = 1;; ++n) {
      const double omega = (2 * n - 1) * M_PI / 2.0 * std::sqrt(S / mu) / L;
      if (omega > max_omega) break;
      w.push_back(omega);
    }
  std::sort(w.begin(), w.end());
  return w;
}

TEST(NetworkFrequencies, SkewCantileverHasTheFourClosedFormSpectra) {
  // Torsion and axial waves as fast as the bending ones over the range (about 180 roots).
  const Section<double> s{2.0e3, 50.0, 1.0, 2.3, 1.0, 0.05};
  const SkewAxis skew;
  const double L = 1.7;
  const Network<double> net = Cantilever(skew.from, skew.To(L), skew.ref, s);
  const double max_omega = 3000.0;
  const std::vector<double> expected = CantileverSpectrum(s, L, max_omega);
  FrequencyRequest request;
  request.max_omega = max_omega;
  const FrequencyResult r = NetworkNaturalFrequencies(net, request);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  ASSERT_EQ(r.omega.size(), expected.size());
  EXPECT_GT(expected.size(), 40u);
  for (size_t i = 0; i < expected.size(); ++i)
    EXPECT_NEAR(r.omega[i] / expected[i], 1.0, 1e-10) << "root " << i;
}

/// omega of a massless Euler cantilever of length L carrying a body (mass M, inertia J) at its
/// tip, in one bending plane: the two roots of det(K - omega^2 diag(M, J)) = 0 with the tip
/// stiffness K = EI [12 / L^3, -6 / L^2; -6 / L^2, 4 / L].
/// With shear (kGA > 0, Timoshenko) K is the inverse of the tip flexibility
/// [L^3 / (3 EI) + L / kGA, L^2 / (2 EI); L^2 / (2 EI), L / EI].
std::array<double, 2> MasslessCantileverWithTipBody(double EI, double L, double M, double J,
                                                    double kGA = 0.0) {
  const double fw = L * L * L / (3.0 * EI) + (kGA > 0.0 ? L / kGA : 0.0);
  const double fc = L * L / (2.0 * EI), ft = L / EI, det = fw * ft - fc * fc;
  const double a = ft / det, b = -fc / det, d = fw / det;
  // omega^4 M J - omega^2 (a J + d M) + (a d - b^2) = 0.
  const double p = a * J + d * M, q = a * d - b * b;
  const double disc = std::sqrt(p * p - 4.0 * M * J * q);
  return {std::sqrt((p - disc) / (2.0 * M * J)), std::sqrt((p + disc) / (2.0 * M * J))};
}

TEST(NetworkFrequencies, MasslessMembersAreTheirStaticStiffness) {
  // A light arm (m = 0, Ip = 0) carrying a body at its tip (NAFEMS-type lumped-mass tests):
  // exactly six roots, the two bending planes' 2x2 problems, EA / (L M) and GJ / (L J); a
  // massless motion has no clamped-end poles, so the count finds nothing else far above.
  const Section<double> s{2.0e3, 50.0, 1.0, 2.3, 0.0, 0.0};
  const SkewAxis skew;
  const double L = 1.7, M = 3.0, J = 0.2;
  Network<double> net = Cantilever(skew.from, skew.To(L), skew.ref, s);
  net.bodies.push_back({"tip", 1, M, J, J, J, 0.0, 0.0, 0.0, Vector3<double>::Zero()});
  std::vector<double> expected;
  for (double EI : {s.EIx, s.EIy})
    for (double w : MasslessCantileverWithTipBody(EI, L, M, J)) expected.push_back(w);
  expected.push_back(std::sqrt(s.EA / (L * M)));
  expected.push_back(std::sqrt(s.GJ / (L * J)));
  std::sort(expected.begin(), expected.end());
  FrequencyRequest request;
  request.max_omega = 1e4 * expected.back();
  const FrequencyResult r = NetworkNaturalFrequencies(net, request);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  ASSERT_EQ(r.omega.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i)
    EXPECT_NEAR(r.omega[i] / expected[i], 1.0, 1e-12) << "root " << i;
  // The same arm as a planar model: bending in its plane alone.
  Model<double> planar = UniformCantilever(1, L, s.EIx, 0.0);
  planar.bodies.push_back({"tip", 1, {M, J, 0.0, 0.0}});
  const FrequencyResult p = NaturalFrequencies(planar, {10});
  ASSERT_EQ(p.status, ComputationStatus::kNoConvergence) << p.message;  // only two roots exist
  EXPECT_EQ(p.issue, PrecisionIssue::kNoUpperBound);
  const FrequencyResult both = NaturalFrequencies(planar, {2});
  ASSERT_EQ(both.status, ComputationStatus::kSuccess) << both.message;
  const std::array<double, 2> w = MasslessCantileverWithTipBody(s.EIx, L, M, J);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(both.omega[i] / w[i], 1.0, 1e-12) << i;
  // Its modes: the tip body's motions, at unit generalised mass (the body's alone).
  const NetworkModes modes = ComputeNetworkModes(net, request);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  ASSERT_EQ(modes.modes.size(), expected.size());
  for (const NetworkMode& mode : modes.modes) {
    const Eigen::Matrix<double, 6, 1> x = mode.node_displacements.row(1).transpose();
    EXPECT_NEAR(M * x.head<3>().squaredNorm() + J * x.tail<3>().squaredNorm(), 1.0, 1e-10);
  }
  // A massless Timoshenko arm: shear adds L / kGA to the tip flexibility.
  Network<double> shear = net;
  shear.members[0].section.kGAx = shear.members[0].section.kGAy = 40.0;
  std::vector<double> with_shear;
  for (double EI : {s.EIx, s.EIy})
    for (double w : MasslessCantileverWithTipBody(EI, L, M, J, 40.0)) with_shear.push_back(w);
  with_shear.push_back(std::sqrt(s.EA / (L * M)));
  with_shear.push_back(std::sqrt(s.GJ / (L * J)));
  std::sort(with_shear.begin(), with_shear.end());
  const FrequencyResult t = NetworkNaturalFrequencies(shear, request);
  ASSERT_EQ(t.status, ComputationStatus::kSuccess) << t.message;
  ASSERT_EQ(t.omega.size(), with_shear.size());
  for (size_t i = 0; i < with_shear.size(); ++i)
    EXPECT_NEAR(t.omega[i] / with_shear[i], 1.0, 1e-12) << "Timoshenko root " << i;
  // Nothing with mass at all: no natural frequencies, said so.
  net.bodies.clear();
  EXPECT_THROW(
      {
        try {
          NetworkNaturalFrequencies(net, request);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("has no mass"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
}

TEST(NetworkFrequencies, EqualBendingStiffnessGivesDoubleRoots) {
  const Section<double> s{5.0e3, 80.0, 1.0, 1.0, 1.0, 0.05};  // torsion above bending 2
  const Network<double> net = Cantilever({0, 0, 0}, {0, 0, 2.0}, {1, 0, 0}, s);
  FrequencyRequest request;
  request.count = 6;
  const FrequencyResult r = NetworkNaturalFrequencies(net, request);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  const double w1 = std::pow(CantileverRoot(1), 2) * std::sqrt(1.0 / 16.0);
  const double w2 = std::pow(CantileverRoot(2), 2) * std::sqrt(1.0 / 16.0);
  ASSERT_EQ(r.omega.size(), 6u);
  EXPECT_NEAR(r.omega[0] / w1, 1.0, 1e-10);
  EXPECT_NEAR(r.omega[1] / w1, 1.0, 1e-10);
  EXPECT_EQ(r.multiplicity[0], 2);
  EXPECT_NEAR(r.omega[2] / w2, 1.0, 1e-10);
  EXPECT_EQ(r.multiplicity[3], 2);
}

TEST(NetworkFrequencies, NearlyRepeatedRootsAreEachLocated) {
  // EIy = EIx (1 + eps) splits each double root of the cantilever by eps / 2: the roots are
  // w_n and w_n sqrt(1 + eps). Even when the split is 1e-8 or 5e-9 (far below the sign test's
  // reach once both roots sit inside its step), both are found to 1e-10, simple.
  for (double eps : {1e-4, 1e-6, 1e-8}) {
    const Section<double> s{5.0e3, 80.0, 1.0, 1.0 + eps, 1.0, 0.05};
    const Network<double> net = Cantilever({0, 0, 0}, {0, 0, 2.0}, {1, 0, 0}, s);
    FrequencyRequest request;
    request.count = 4;
    const FrequencyResult r = NetworkNaturalFrequencies(net, request);
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << "eps " << eps << ": " << r.message;
    ASSERT_EQ(r.omega.size(), 4u);
    for (int n = 1; n <= 2; ++n) {
      const double w = std::pow(CantileverRoot(n), 2) * std::sqrt(1.0 / 16.0);
      EXPECT_NEAR(r.omega[2 * n - 2] / w, 1.0, 1e-10) << "eps " << eps << " n " << n;
      EXPECT_NEAR(r.omega[2 * n - 1] / (w * std::sqrt(1.0 + eps)), 1.0, 1e-10) << eps;
      EXPECT_EQ(r.multiplicity[2 * n - 1], 1);
    }
  }
  // Mini-MAST with the tip body's Jxx raised by 1e-4: the bending-y root falls by about 1e-8
  // and the bending-x root stays the symmetric model's (a case that once came back flagged as
  // located only to 1e-2: the regula falsi stopped beside the neighbouring root).
  Network<double> mast = ClampedMiniMastNetwork();
  FrequencyRequest request;
  request.count = 2;
  const FrequencyResult symmetric = NetworkNaturalFrequencies(mast, request);
  ASSERT_EQ(symmetric.status, ComputationStatus::kSuccess) << symmetric.message;
  mast.Parameter("body3.Jxx") *= 1.0 + 1e-4;
  const FrequencyResult r = NetworkNaturalFrequencies(mast, request);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  EXPECT_LT(r.omega[0], symmetric.omega[0] * (1.0 - 1e-9));
  EXPECT_NEAR(r.omega[1] / symmetric.omega[1], 1.0, 1e-10);
}

TEST(NetworkFrequencies, FreeFreeHasSixRigidModesAndSupportsRemoveThem) {
  const Section<double> s{5.0e3, 80.0, 1.0, 1.7, 1.0, 0.05};  // torsion above bending 1
  Network<double> net = Cantilever({0, 0, 0}, {0.4, 1.0, 0.3}, {0, 0, 1}, s);
  net.supports.clear();
  EXPECT_EQ(NetworkRigidBodyModeCount(net), 6);
  FrequencyRequest request;
  request.count = 8;
  const FrequencyResult r = NetworkNaturalFrequencies(net, request);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  EXPECT_EQ(r.rigid_body_modes, 6);
  // First elastic modes: free-free bending 4.73004^2 sqrt(EI / m L^4), EIx and EIy.
  const double L = Eigen::Vector3d(0.4, 1.0, 0.3).norm();
  const double x = 4.730040744862704;
  std::vector<double> expected = {x * x * std::sqrt(1.0 / std::pow(L, 4)),
                                  x * x * std::sqrt(1.7 / std::pow(L, 4))};
  EXPECT_NEAR(r.omega[6] / expected[0], 1.0, 1e-10);
  EXPECT_NEAR(r.omega[7] / expected[1], 1.0, 1e-10);
  // A pin holding the three translations of one end leaves the three rotations about it.
  NetworkSupport pin;
  pin.node = 0;
  pin.fixed = {true, true, true, false, false, false};
  net.supports.push_back(pin);
  EXPECT_EQ(NetworkRigidBodyModeCount(net), 3);
  // A second pin at the other end leaves the rotation about the axis.
  pin.node = 1;
  net.supports.push_back(pin);
  EXPECT_EQ(NetworkRigidBodyModeCount(net), 1);
  const FrequencyResult r2 = NetworkNaturalFrequencies(net, request);
  EXPECT_EQ(r2.rigid_body_modes, 1);
  // Pinned-pinned bending: (n pi)^2 sqrt(EI / m L^4).
  EXPECT_NEAR(r2.omega[1] / (M_PI * M_PI / (L * L)), 1.0, 1e-10);
}

/// The rod spectra of PinnedLine below max_omega: torsion free-free n pi sqrt(GJ / Ip) / L and
/// axial fixed-fixed n pi sqrt(EA / m) / L (n >= 1), and the rigid rotation about the axis (0).
std::vector<double> PinnedLineRodSpectrum(const Section<double>& s, double L, double max_omega) {
  std::vector<double> w = {0.0};
  for (double c : {std::sqrt(s.GJ / s.Ip), std::sqrt(s.EA / s.m)})
    for (int n = 1; n * M_PI * c / L < max_omega; ++n) w.push_back(n * M_PI * c / L);
  return w;
}

/// Simply supported Euler-Bernoulli bending with axial preload F0 (tension > 0), w = sin(k z),
/// k = n pi / L, in EI w'''' - F0 w'' - m omega^2 w = 0 (seed 001 eq. 1 with GA rigid):
/// m omega^2 = EI k^4 + F0 k^2, n = 1, 2, ... below max_omega.
std::vector<double> PreloadedSimplySupported(double EI, double m, double F0, double L,
                                             double max_omega) {
  std::vector<double> w;
  for (int n = 1;; ++n) {
    const double k = n * M_PI / L;
    const double omega = std::sqrt((std::pow(k, 4) * EI + F0 * k * k) / m);
    if (omega >= max_omega) break;
    w.push_back(omega);
  }
  return w;
}

/// The relative distance from omega to the nearest entry of the list.
double Clearance(const std::vector<double>& list, double omega) {
  double d = std::numeric_limits<double>::infinity();
  for (double w : list) d = std::min(d, std::abs(w / omega - 1.0));
  return d;
}

TEST(NetworkFrequencies, PreloadedSkewPinnedLineHasTheSimplySupportedClosedForms) {
  // Two members of unequal length on a skew axis (the transformation, the interior joint and
  // the principal axes all enter); bending planes EIx != EIy.
  const SkewAxis skew;
  const double L = 1.7, EIx = 1.0, EIy = 2.3, m = 1.0;
  const double euler_x = M_PI * M_PI * EIx / (L * L);  // the weaker plane's Euler load
  for (double F0 : {3.0, -0.5 * euler_x}) {
    Section<double> s{2.0e3, 50.0, EIx, EIy, m, 0.05};
    s.F0 = F0;
    const Network<double> net = PinnedLine(skew.from, skew.To(L), {0.37}, skew.ref, s);
    EXPECT_EQ(NetworkRigidBodyModeCount(net), 1);
    // Ten modes or more of the stiffer plane: max_omega half-way to its eleventh.
    const double k10 = 10.5 * M_PI / L;
    const double max_omega = std::sqrt((std::pow(k10, 4) * EIy + F0 * k10 * k10) / m);
    std::vector<double> expected = PinnedLineRodSpectrum(s, L, max_omega);
    for (double EI : {EIx, EIy}) {
      const std::vector<double> bending = PreloadedSimplySupported(EI, m, F0, L, max_omega);
      ASSERT_GE(bending.size(), 10u);
      expected.insert(expected.end(), bending.begin(), bending.end());
    }
    ASSERT_GT(Clearance(expected, max_omega), 1e-3);
    FrequencyRequest request;
    request.max_omega = max_omega;
    const FrequencyResult r = NetworkNaturalFrequencies(net, request);
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    EXPECT_EQ(r.rigid_body_modes, 1);
    const double worst = WorstRelativeError(r, expected, 1e-10);
    std::printf("F0 = %g: %zu roots, worst relative error %.2e\n", F0, r.omega.size(), worst);
  }
}

TEST(NetworkFrequencies, CompressionTowardsTheEulerLoadDrivesTheFirstRootToZero) {
  // omega_1^2 = (EI k^4 - P k^2) / m = (1 - P / P_E) EI k^4 / m with k = pi / L, P_E = EI k^2.
  const SkewAxis skew;
  const double L = 1.7, EIx = 1.0, EIy = 2.3, m = 1.0;
  const double k = M_PI / L, euler_x = EIx * k * k;
  const double omega_free = std::sqrt(EIx * std::pow(k, 4) / m);
  double previous = omega_free;
  for (double f : {0.9, 0.99, 0.999, 0.9999}) {
    Section<double> s{2.0e3, 50.0, EIx, EIy, m, 0.05};
    s.F0 = -f * euler_x;
    // Four equal members: one uniform member to the solver.
    const Network<double> net = PinnedLine(skew.from, skew.To(L), {0.37, 0.5, 0.7}, skew.ref, s);
    // The same beam with a spring of zero stiffness at an interior node: no longer one
    // uniform member, but a chain of four (core/network/network_chains.hpp) whose transfer
    // keeps the stiffness against the preload exact.
    Network<double> chained = net;
    chained.springs.push_back({"zero", 1, Vector6<double>::Zero()});
    // And three members with the zero spring at a joint: too short a run for a chain
    // (kChainMinParts), an assembled joint whose DOFs carry the cancellation of the stiffness
    // against the preload.
    Network<double> joint = PinnedLine(skew.from, skew.To(L), {0.37, 0.7}, skew.ref, s);
    joint.springs.push_back({"zero", 1, Vector6<double>::Zero()});
    FrequencyRequest request;
    request.count = 3;  // the rigid rotation, the first x and the first y mode
    const double expected = omega_free * std::sqrt(1.0 - f);
    for (const Network<double>* model :
         std::vector<const Network<double>*>{&net, &chained, &joint}) {
      const char* name = model == &net ? "merged" : model == &chained ? "chained" : "joint";
      const FrequencyResult r = NetworkNaturalFrequencies(*model, request);
      ASSERT_EQ(r.omega.size(), 3u);
      EXPECT_EQ(r.omega[0], 0.0);
      const double error = std::abs(r.omega[1] / expected - 1.0);
      EXPECT_LE(error, r.relative_precision[1]) << name << " P / P_E = " << f;
      // Every variant within the 1e-10 tolerance at every preload: the Rayleigh step in
      // extended precision (RootRounding) removes the cancellation of the stiffness against
      // the preload that the assembled K carries (before it, the joint's stated precision
      // reached 2e-9 at 0.9999). The precision stated includes the model's own rounding, the
      // lengths' (eps |L dq/dL|), which near buckling is amplified by 1 / (1 - P / P_E); the
      // closed form's inputs (F0 = -f P_E rounded, L) carry the same amplification.
      ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
      EXPECT_LT(error, 1e-10) << name << " P / P_E = " << f;
      EXPECT_LT(r.omega[1], previous);
      // The stiffer plane is still far from buckling: its first root stays finite.
      const double expected_y = std::sqrt((EIy * std::pow(k, 4) + s.F0 * k * k) / m);
      EXPECT_NEAR(r.omega[2] / expected_y, 1.0, 1e-10);
      std::printf(
          "P / P_E = %g (%s): omega_1 = %.10g (closed form %.10g, rel. error %.2e, "
          "stated %.1e)\n",
          f, name, r.omega[1], expected, error, r.relative_precision[1]);
    }
    previous = expected;
  }
  EXPECT_LT(previous, 0.011 * omega_free);
}

/// The two simply supported Timoshenko frequencies of mode n (w = W sin kz, psi = P cos kz,
/// k = n pi / L; own derivation): the equations (kGA (w' - psi))' + m omega^2 w = 0 and
/// EI psi'' + kGA (w' - psi) + rI omega^2 psi = 0 give
///   [kGA k^2 - m l, -kGA k; kGA k, -(EI k^2 + kGA - rI l)] (W, P) = 0,  l = omega^2,
/// whose determinant is
///   m rI l^2 - (m EI k^2 + m kGA + rI kGA k^2) l + kGA EI k^4 = 0.
/// The lower root is the first spectrum, the upper the second (above omega_c = sqrt(kGA / rI));
/// n = 0 gives only the upper, omega_c itself: w = 0, psi = const, the thickness-shear mode
/// that pinned ends (w held, psi free, M = EI psi' = 0) admit. *upper: how many are upper.
std::vector<double> TimoshenkoSimplySupported(double EI, double kGA, double m, double rI, double L,
                                              double max_omega, int* upper) {
  std::vector<double> w;
  *upper = 0;
  for (int n = 0;; ++n) {
    const double k = n * M_PI / L, k2 = k * k;
    const double a = m * rI, b = m * EI * k2 + m * kGA + rI * kGA * k2, c = kGA * EI * k2 * k2;
    const double root = std::sqrt(b * b - 4.0 * a * c);
    // l_lo l_hi = c / a: the lower root without cancellation.
    const double l_hi = (b + root) / (2.0 * a), l_lo = c / (a * l_hi);
    if (n > 0 && std::sqrt(l_lo) < max_omega) w.push_back(std::sqrt(l_lo));
    if (std::sqrt(l_hi) < max_omega) w.push_back(std::sqrt(l_hi)), ++*upper;
    if (std::sqrt(l_lo) >= max_omega) break;
  }
  return w;
}

TEST(NetworkFrequencies, TimoshenkoPinnedLineHasBothSpectraAboveTheCutoff) {
  // Shear-deformable planes with different cut-offs (63.2 and 67.7 rad/s); every root below
  // about 3.7 times them, on both spectra, with torsion and axial roots among them.
  Section<double> s{2.0e3, 3.0, 1.0, 1.7, 1.0, 0.002};
  s.kGAx = 40.0, s.kGAy = 55.0, s.rIx = 0.01, s.rIy = 0.012;
  const double L = 1.0, max_omega = 250.0;
  std::vector<double> expected = PinnedLineRodSpectrum(s, L, max_omega);
  int second_spectrum = 0;
  for (int plane = 0; plane < 2; ++plane) {
    const double EI = plane ? s.EIy : s.EIx, kGA = plane ? s.kGAy : s.kGAx;
    const double rI = plane ? s.rIy : s.rIx;
    int upper = 0;
    const std::vector<double> w = TimoshenkoSimplySupported(EI, kGA, s.m, rI, L, max_omega, &upper);
    second_spectrum += upper;
    expected.insert(expected.end(), w.begin(), w.end());
  }
  EXPECT_GE(second_spectrum, 8);
  ASSERT_GT(Clearance(expected, max_omega), 1e-3);
  // The beam along x as one member, then on a skew axis as three unequal members.
  const SkewAxis skew;
  const Network<double> nets[] = {
      PinnedLine(Eigen::Vector3d::Zero(), Eigen::Vector3d(L, 0, 0), {}, {0, 1, 0}, s),
      PinnedLine(skew.from, skew.To(L), {0.29, 0.71}, skew.ref, s)};
  for (const Network<double>& net : nets) {
    FrequencyRequest request;
    request.max_omega = max_omega;
    const FrequencyResult r = NetworkNaturalFrequencies(net, request);
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    EXPECT_EQ(r.rigid_body_modes, 1);
    const double worst = WorstRelativeError(r, expected, 1e-10);
    std::printf("%zu member(s): %zu roots (%d on the second spectra), worst rel. error %.2e\n",
                net.members.size(), r.omega.size(), second_spectrum, worst);
  }
}

TEST(NetworkFrequencies, HundredsOfTorsionRootsOfASkewCantilever) {
  // Slow torsion waves: about 580 torsion roots below 4000 rad/s, with the bending and axial
  // roots among them; the member is k L ~ 1800 long in torsion there.
  const Section<double> s{2.0e3, 0.7, 1.0, 2.3, 1.0, 0.05};
  const SkewAxis skew;
  const double L = 1.7;
  const Network<double> net = Cantilever(skew.from, skew.To(L), skew.ref, s);
  const double max_omega = 4000.0;
  const std::vector<double> expected = CantileverSpectrum(s, L, max_omega);
  ASSERT_GT(Clearance(expected, max_omega), 1e-6);
  int torsion = 0;
  for (int n = 1; (2 * n - 1) * M_PI / 2.0 * std::sqrt(s.GJ / s.Ip) / L < max_omega; ++n) ++torsion;
  EXPECT_GT(torsion, 500);
  FrequencyRequest request;
  request.max_omega = max_omega;
  const FrequencyResult r = NetworkNaturalFrequencies(net, request);
  EXPECT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  const double worst = WorstRelativeError(r, expected, 1e-10);
  std::printf("%zu roots (%d torsion), worst relative error %.2e, %d evaluations\n", r.omega.size(),
              torsion, worst, r.evaluations);
}

TEST(NetworkFrequencies, RodRootsAtTheMembersOwnPolesOfAFixedFixedRod) {
  // A clamped-clamped skew member of two equal halves: the even torsion and axial modes
  // n pi sqrt(S / mu) / L leave the middle node at rest, so each of them lies exactly at a
  // clamped-clamped pole of both halves (the halves are whole rods now, not split). About 290
  // of the 580 torsion roots below 4000 rad/s are of that kind.
  const Section<double> s{2.0e3, 0.7, 1.0, 2.3, 1.0, 0.05};
  const SkewAxis skew;
  const double L = 1.7, max_omega = 4000.0;
  Network<double> net = PinnedLine(skew.from, skew.To(L), {0.5}, skew.ref, s);
  for (NetworkSupport& support : net.supports) support.fixed.fill(true);
  std::vector<double> expected;
  for (double EI : {s.EIx, s.EIy})
    for (int n = 1;; ++n) {
      const double x = ClampedClampedRoot(n);
      const double omega = x * x * std::sqrt(EI / (s.m * std::pow(L, 4)));
      if (omega > max_omega) break;
      expected.push_back(omega);
    }
  int at_poles = 0;
  for (double c : {std::sqrt(s.GJ / s.Ip), std::sqrt(s.EA / s.m)})
    for (int n = 1; n * M_PI * c / L < max_omega; ++n) {
      expected.push_back(n * M_PI * c / L);
      at_poles += n % 2 == 0;
    }
  ASSERT_GT(Clearance(expected, max_omega), 1e-6);
  EXPECT_GT(at_poles, 280);
  FrequencyRequest request;
  request.max_omega = max_omega;
  const FrequencyResult r = NetworkNaturalFrequencies(net, request);
  EXPECT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  const double worst = WorstRelativeError(r, expected, 1e-10);
  double stated = 0.0;
  for (double p : r.relative_precision) stated = std::max(stated, p);
  std::printf(
      "%zu roots (%d at the halves' poles), worst relative error %.2e (stated %.1e), "
      "%d evaluations\n",
      r.omega.size(), at_poles, worst, stated, r.evaluations);
}

TEST(NetworkFrequencies, DisconnectedAndUnderConstrainedNetworksAreReported) {
  // Two members that share no node: two parts, each free (six rigid motions).
  const Section<double> s{5.0e3, 80.0, 1.0, 1.7, 1.0, 0.05};
  Network<double> net;
  net.nodes = {{"a0", Eigen::Vector3d(0, 0, 0)},
               {"a1", Eigen::Vector3d(0.4, 1.0, 0.3)},
               {"b0", Eigen::Vector3d(2, 0, 0)},
               {"b1", Eigen::Vector3d(2, 0, 1.5)}};
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  net.members.push_back({"a", 0, 1, s, Eigen::Vector3d::UnitZ(), zero, zero});
  net.members.push_back({"b", 2, 3, s, Eigen::Vector3d::UnitX(), zero, zero});
  const std::vector<NetworkPart> parts = NetworkParts(net);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].nodes, (std::vector<int>{0, 1}));
  EXPECT_EQ(parts[1].nodes, (std::vector<int>{2, 3}));
  EXPECT_EQ(parts[0].rigid_body_modes, 6);
  EXPECT_EQ(parts[1].rigid_body_modes, 6);
  EXPECT_EQ(NetworkRigidBodyModeCount(net), 12);
  FrequencyRequest request;
  request.count = 14;
  const NetworkModes free_parts = ComputeNetworkModes(net, request);
  ASSERT_EQ(free_parts.status, ComputationStatus::kSuccess) << free_parts.message;
  EXPECT_EQ(free_parts.note,
            "the network has 2 disconnected parts; part 1 (nodes a0, a1) is free: 6 rigid-body "
            "modes (zero frequencies); part 2 (nodes b0, b1) is free: 6 rigid-body modes (zero "
            "frequencies)");
  EXPECT_EQ(free_parts.parts.size(), 2u);
  // It still computes: twelve zeros (with shapes), then member b's free-free bending
  // 4.73004^2 sqrt(EI / m) / L^2 in x and in y (member a is shorter, so stiffer).
  ASSERT_EQ(free_parts.modes.size(), 14u);
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(free_parts.modes[i].omega, 0.0);
    EXPECT_EQ(free_parts.modes[i].kind, ModeKind::kRigid);
  }
  // The rigid shapes (the parts' rigid motions) have unit generalised mass and are mutually
  // orthogonal.
  {
    NetworkOperator op(net);
    const double w_low = 1e-6 * NetworkCharacteristicFrequency(net);
    const NetworkOperator::Structure& st = op.StructureAt(w_low);
    Eigen::MatrixXd U(free_parts.modes[0].u.size(), 12);
    for (int i = 0; i < 12; ++i) U.col(i) = free_parts.modes[i].u;
    const Eigen::MatrixXd B = GeneralisedMass(st.net, st.dofs, w_low, U);
    EXPECT_LT((B - Eigen::MatrixXd::Identity(12, 12)).cwiseAbs().maxCoeff(), 1e-9);
  }
  const double x_ff = 4.730040744862704, Lb = 1.5;
  EXPECT_NEAR(free_parts.modes[12].omega / (x_ff * x_ff / (Lb * Lb)), 1.0, 1e-10);
  EXPECT_NEAR(free_parts.modes[13].omega / (x_ff * x_ff * std::sqrt(1.7) / (Lb * Lb)), 1.0, 1e-10);
  // Clamping a0 holds part 1; part 2 stays free. The first elastic root is member a's
  // cantilever root 1.8751^2 sqrt(EI / m) / L^2.
  NetworkSupport clamp;
  clamp.node = 0;
  clamp.fixed.fill(true);
  net.supports.push_back(clamp);
  const NetworkModes one_held = ComputeNetworkModes(net, request);
  ASSERT_EQ(one_held.status, ComputationStatus::kSuccess) << one_held.message;
  EXPECT_EQ(one_held.note,
            "the network has 2 disconnected parts; part 1 (nodes a0, a1) is held; part 2 "
            "(nodes b0, b1) is free: 6 rigid-body modes (zero frequencies)");
  EXPECT_EQ(one_held.frequencies.rigid_body_modes, 6);
  EXPECT_EQ(one_held.modes[5].omega, 0.0);
  const double La = net.nodes[1].x.norm();
  EXPECT_NEAR(one_held.modes[6].omega / std::pow(CantileverRoot(1) / La, 2), 1.0, 1e-10);
}

TEST(NetworkFrequencies, PinnedNetworksNameTheirRigidModes) {
  const Section<double> s{5.0e3, 80.0, 1.0, 1.7, 1.0, 0.05};
  const Eigen::Vector3d from(0.3, -0.2, 0.1), to(1.3, 0.8, 0.6);
  // Pinned at both ends: one part, free to turn about the line through the pins.
  Network<double> net = PinnedLine(from, to, {0.5}, Eigen::Vector3d(0.2, 1.0, 3.0), s);
  ASSERT_EQ(NetworkParts(net).size(), 1u);
  EXPECT_EQ(NetworkParts(net)[0].rigid_body_modes, 1);
  EXPECT_EQ(NetworkTopologyNote(net),
            "the network is under-constrained: 1 rigid-body mode (a zero frequency)");
  FrequencyRequest request;
  request.count = 2;
  const NetworkModes modes = ComputeNetworkModes(net, request);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  EXPECT_EQ(modes.note, NetworkTopologyNote(net));
  EXPECT_EQ(modes.modes[0].omega, 0.0);
  const double L = (to - from).norm();
  EXPECT_NEAR(modes.modes[1].omega / (M_PI * M_PI / (L * L)), 1.0, 1e-10);  // pinned-pinned
  // One pin: three rotations about it.
  net.supports.pop_back();
  EXPECT_EQ(NetworkTopologyNote(net),
            "the network is under-constrained: 3 rigid-body modes (zero frequencies)");
  // No support: free; a clamp: nothing to say.
  net.supports.clear();
  EXPECT_EQ(NetworkTopologyNote(net), "the network is free: 6 rigid-body modes (zero frequencies)");
  NetworkSupport clamp;
  clamp.node = 0;
  clamp.fixed.fill(true);
  net.supports.push_back(clamp);
  EXPECT_EQ(NetworkTopologyNote(net), "");
  EXPECT_EQ(NetworkParts(net)[0].rigid_body_modes, 0);
  EXPECT_EQ(ComputeNetworkModes(net, request).note, "");
}

TEST(NetworkMergedRuns, PlainJointsMergeAndJointsWithPointsOrNewSectionsChain) {
  const Section<double> s{2.0e3, 50.0, 1.0, 2.3, 1.0, 0.05};
  const Network<double> cut = test::CutCantilever(5, 1.0, s);
  MergedRuns runs = MergeUniformRuns(cut);
  ASSERT_EQ(runs.net.members.size(), 1u);
  EXPECT_TRUE(runs.any);
  EXPECT_EQ(runs.net.nodes.size(), 2u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(runs.group[i], 0);
    EXPECT_NEAR(runs.start[i], 0.2 * i, 1e-15);
  }
  EXPECT_NEAR(Geometry(runs.net, 0).L, 1.0, 1e-15);
  std::vector<Network<double>> kept(6, cut);
  NetworkBody<double> body;
  body.name = "body";
  body.node = 2;
  body.m = 0.1;
  kept[0].bodies.push_back(body);
  kept[1].springs.push_back({"spring", 2, Vector6<double>::Zero()});
  for (int i = 2; i < 5; ++i) {
    kept[2].members[i].section.EIx *= 1.0 + 1e-15;
    kept[4].members[i].ref = Eigen::Vector3d(1.0, 0.0, 0.0);  // another section frame
  }
  for (int i = 3; i <= 5; ++i)  // a kink of 1e-6 at n2
    kept[3].nodes[i].x += Eigen::Vector3d(0.0, 0.0, 2e-7 * (i - 2));
  kept[5].members[1].offset_b = -1e-3 * test::SkewAxis().dir;  // along the axis
  // A body, a spring or a section that differs at n2: not uniform, but a chain of the five
  // members (one solver member whose segments come from transfer matrices), the body or
  // spring a point of it at n2 in the chain's axes.
  for (size_t k = 0; k < 3; ++k) {
    runs = MergeUniformRuns(kept[k]);
    ASSERT_EQ(runs.net.members.size(), 1u) << k;
    ASSERT_EQ(runs.chain[0], 0) << k;
    EXPECT_EQ(runs.node[2], -1) << k;
    EXPECT_TRUE(runs.net.bodies.empty() && runs.net.springs.empty()) << k;
    const Chain& chain = runs.chains[0];
    ASSERT_EQ(chain.parts.size(), 5u) << k;
    EXPECT_NEAR(chain.length, 1.0, 1e-15) << k;
    ASSERT_EQ(chain.points.size(), k < 2 ? 1u : 0u) << k;
    if (k == 0) {
      EXPECT_DOUBLE_EQ(chain.points[0].s, chain.parts[2].start);
      const double translation_mass = chain.points[0].M.topLeftCorner<3, 3>().trace();
      EXPECT_NEAR(translation_mass, 3 * 0.1, 1e-15);
    }
  }
  // A kink, another frame, an end offset: node n2 stays (members m0, m1 | m2, m3, m4).
  for (size_t k = 3; k < kept.size(); ++k) {
    runs = MergeUniformRuns(kept[k]);
    ASSERT_EQ(runs.net.members.size(), 2u) << k;
    EXPECT_EQ(runs.node[2], 1) << k;
    EXPECT_EQ(runs.group[1], 0) << k;
    EXPECT_EQ(runs.group[2], 1) << k;
    EXPECT_EQ(runs.start[2], 0.0) << k;
    EXPECT_EQ(runs.chain[0], -1) << k;
  }
  // Members with appendages are never merged nor chained (their accumulated roots are per
  // member).
  Network<double> absorbers = cut;
  for (NetworkMember<double>& m : absorbers.members) m.section.phi_a = 0.1, m.section.omega_a = 9;
  EXPECT_EQ(MergeUniformRuns(absorbers).net.members.size(), 5u);
  EXPECT_FALSE(MergeUniformRuns(absorbers).any);
}

}  // namespace
}  // namespace holzer
