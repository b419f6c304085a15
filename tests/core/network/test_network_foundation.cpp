// Network members on elastic foundations (seed 002's Winkler and Pasternak foundations carried
// to 3-D members, per motion in local axes): a skew pinned line has the simply supported closed
// forms with every foundation term, a free-free member on a full foundation has no rigid-body
// modes (they become the foundation's own frequencies, double in each bending plane), Hetenyi's
// infinite beam (and the infinite rod and shaft) on a foundation answer a point load at the middle
// of a long oblique member in either bending plane, and the frequencies' derivatives with
// respect to the foundation moduli are the closed forms' and the central differences'.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "ad/network_gradients.hpp"
#include "core/network/network_assembly.hpp"
#include "core/network/network_modes.hpp"
#include "core/network/network_response.hpp"
#include "tests/core/network/line_networks.hpp"

namespace holzer {
namespace {

using test::PinnedLine;
using test::SkewAxis;
using test::WorstRelativeError;

constexpr double kClosedForm = 1e-10;   // roots, relative
constexpr double kHetenyi = 1e-10;      // static, relative; the free ends are e^-30 away
constexpr double kGradientForm = 1e-8;  // d omega / d k against the closed form, relative
constexpr double kRelativeStep = 1e-5;  // central differences of re-solved roots
constexpr double kDifference = 1e-6;    // relative; O(h^2) ~ 1e-10
// Roots are reproducible to ~1e-13 relative, so a central difference of step h carries about
// 1e-13 w / h of noise: the absolute floor of the comparison is kRootNoise w / h.
constexpr double kRootNoise = 1e-12;
constexpr double kFreeFreeRoot1 = 4.730040744862704;  // cos x cosh x = 1
constexpr double kFreeFreeRoot2 = 7.853204624095838;

/// A section with every foundation term: Winkler along e_x, e_y, e_z and about e_z, Pasternak
/// in both bending planes.
Section<double> FoundationSection() {
  Section<double> s{2.0e3, 50.0, 1.0, 2.3, 1.0, 0.05};
  s.kx = 400.0, s.ky = 30.0, s.kz = 900.0, s.krz = 20.0, s.Gx = 5.0, s.Gy = 2.0;
  return s;
}

/// The pinned line's root of one motion at wavenumber k = n pi / L (PinnedLine: simply
/// supported in both bending planes, axial fixed-fixed, torsion free-free):
///   m w^2 = EI k^4 + G k^2 + k_f (bending, n >= 1), m w^2 = EA k^2 + kz (n >= 1),
///   Ip w^2 = GJ k^2 + krz (n >= 0: the rigid rotation about the axis is held by krz).
double PinnedLineRoot(const Section<double>& s, MemberMotion motion, double k) {
  switch (motion) {
    case MemberMotion::kBendingX:
      return std::sqrt((s.EIx * std::pow(k, 4) + s.Gx * k * k + s.kx) / s.m);
    case MemberMotion::kBendingY:
      return std::sqrt((s.EIy * std::pow(k, 4) + s.Gy * k * k + s.ky) / s.m);
    case MemberMotion::kAxial:
      return std::sqrt((s.EA * k * k + s.kz) / s.m);
    case MemberMotion::kTorsion:
      return std::sqrt((s.GJ * k * k + s.krz) / s.Ip);
  }
  return 0.0;
}

/// The lowest n of each motion's pinned-line roots: torsion from 0, the others from 1.
int FirstRootIndex(MemberMotion motion) { return motion == MemberMotion::kTorsion ? 0 : 1; }

/// The pinned line's spectrum below max_omega (PinnedLineRoot, every motion).
std::vector<double> PinnedLineOnFoundation(const Section<double>& s, double L, double max_omega) {
  std::vector<double> w;
  for (int p = 0; p < kMemberMotions; ++p) {
    const auto motion = static_cast<MemberMotion>(p);
    for (int n = FirstRootIndex(motion);; ++n) {
      const double omega = PinnedLineRoot(s, motion, n * M_PI / L);
      if (omega >= max_omega) break;
      w.push_back(omega);
    }
  }
  return w;
}

TEST(NetworkFoundation, SkewPinnedLineHasTheSimplySupportedClosedForms) {
  const Section<double> s = FoundationSection();
  const SkewAxis skew;
  const double L = 1.7, max_omega = 600.0;
  const std::vector<double> expected = PinnedLineOnFoundation(s, L, max_omega);
  ASSERT_GT(expected.size(), 25u);
  // One member, and three unequal members meeting at two interior nodes.
  for (const std::vector<double>& cuts : {std::vector<double>{}, std::vector<double>{0.3, 0.75}}) {
    const Network<double> net = PinnedLine(skew.from, skew.To(L), cuts, skew.ref, s);
    EXPECT_EQ(NetworkRigidBodyModeCount(net), 0);
    FrequencyRequest request;
    request.max_omega = max_omega;
    const FrequencyResult r = NetworkNaturalFrequencies(net, request);
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    EXPECT_EQ(r.rigid_body_modes, 0);
    const double worst = WorstRelativeError(r, expected, kClosedForm);
    std::printf("%zu members, %zu roots: worst relative error %.2e\n", cuts.size() + 1,
                expected.size(), worst);
  }
}

TEST(NetworkFoundation, ModesAreNamedByTheMotionWhoseFoundationAndStrainHoldTheirEnergy) {
  // The pinned line's roots each belong to one motion's closed form; the torsion root held by
  // krz alone (uniform twist, no GJ strain) is torsion by its foundation's energy.
  const Section<double> s = FoundationSection();
  const SkewAxis skew;
  const double L = 1.7;
  const Network<double> net = PinnedLine(skew.from, skew.To(L), {0.45}, skew.ref, s);
  FrequencyRequest request;
  request.max_omega = 100.0;
  const NetworkModes modes = ComputeNetworkModes(net, request);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  auto kind_of = [&](double w) {
    for (int p = 0; p < kMemberMotions; ++p) {
      const auto motion = static_cast<MemberMotion>(p);
      for (int n = FirstRootIndex(motion); n < 30; ++n)
        if (std::abs(w / PinnedLineRoot(s, motion, n * M_PI / L) - 1.0) < 1e-9)
          return static_cast<ModeKind>(p);  // ModeKind lists the motions in MemberMotion's order
    }
    return ModeKind::kCoupled;
  };
  ASSERT_GT(modes.modes.size(), 8u);
  for (const NetworkMode& mode : modes.modes) {
    EXPECT_EQ(ToString(mode.kind), std::string(ToString(kind_of(mode.omega)))) << mode.omega;
    // Rayleigh: a mode of unit generalised mass stores w^2 / 2 of potential energy, strain and
    // foundation together, summed over the motions.
    const Network<double> structure = SubdivideNetwork(net, mode.counts);
    const std::array<Eigen::MatrixXd, 4> S = MotionStrainEnergies(
        structure, NumberNetworkDofs(structure), mode.omega, Eigen::MatrixXd(mode.u));
    const double potential = S[0](0, 0) + S[1](0, 0) + S[2](0, 0) + S[3](0, 0);
    EXPECT_NEAR(potential / (0.5 * mode.omega * mode.omega), 1.0, 1e-9) << mode.omega;
  }
}

TEST(NetworkFoundation, FullFoundationTurnsTheSixRigidModesIntoItsOwnFrequencies) {
  // A free-free member on Winkler foundations in every motion: its free-free modes keep their
  // shapes and gain k_f / m (k_f / Ip) in omega^2, the rigid translations and rotations
  // included: sqrt(kx / m) and sqrt(ky / m) are double roots (translation and rotation in the
  // plane), sqrt(kz / m) and sqrt(krz / Ip) simple.
  Section<double> s{2.0e3, 50.0, 1.0, 2.3, 1.0, 0.05};
  s.kx = 40.0, s.ky = 90.0, s.kz = 250.0, s.krz = 3.2;
  const Eigen::Vector3d to(0.4, 1.0, 0.3);
  const double L = to.norm();
  Network<double> net;
  net.nodes = {{"a", Eigen::Vector3d::Zero()}, {"b", to}};
  net.members.push_back(
      {"beam", 0, 1, s, {0.0, 0.0, 1.0}, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  EXPECT_EQ(NetworkRigidBodyModeCount(net), 0);
  Network<double> bare = net;
  bare.members[0].section.kx = bare.members[0].section.ky = 0.0;
  bare.members[0].section.kz = bare.members[0].section.krz = 0.0;
  EXPECT_EQ(NetworkRigidBodyModeCount(bare), 6);
  auto bending = [&](double x, double EI, double k) {
    return std::sqrt((EI * std::pow(x / L, 4) + k) / s.m);
  };
  std::vector<double> expected = {std::sqrt(s.krz / s.Ip),  // 8
                                  std::sqrt(s.kx / s.m),
                                  std::sqrt(s.kx / s.m),  // 6.32
                                  std::sqrt(s.ky / s.m),
                                  std::sqrt(s.ky / s.m),                  // 9.49
                                  std::sqrt(s.kz / s.m),                  // 15.8
                                  bending(kFreeFreeRoot1, s.EIx, s.kx),   // 19.0
                                  bending(kFreeFreeRoot1, s.EIy, s.ky),   // 28.8
                                  bending(kFreeFreeRoot2, s.EIx, s.kx)};  // 49.7
  FrequencyRequest request;
  request.max_omega = 52.0;  // below the second EIy root (75.4) and the rods' first (89, 127)
  const FrequencyResult r = NetworkNaturalFrequencies(net, request);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  EXPECT_EQ(r.rigid_body_modes, 0);
  WorstRelativeError(r, expected, kClosedForm);
  ASSERT_EQ(r.omega.size(), expected.size());
  for (size_t i = 0; i < r.omega.size(); ++i) {
    const double w = r.omega[i];
    const bool doubled = std::abs(w / std::sqrt(s.kx / s.m) - 1.0) < 1e-8 ||
                         std::abs(w / std::sqrt(s.ky / s.m) - 1.0) < 1e-8;
    EXPECT_EQ(r.multiplicity[i], doubled ? 2 : 1) << "root " << i << " at " << w;
  }
}

TEST(NetworkFoundation, HetenyiInfiniteBeamRodAndShaftUnderAPointLoadInEitherPlane) {
  // A free-free oblique member of length 2a on foundations in every motion, loaded at its
  // middle node: with beta a = 30 (and the rods' decay lengths as short) the free ends are
  // invisible, and the middle deflects as the infinite member (Hetenyi 1946; seed 002):
  //   w = P beta / (2 k), beta = (k / 4 EI)^(1/4)   (either bending plane),
  //   u = P / (2 sqrt(kz EA)),  phi = T / (2 sqrt(krz GJ))   (rod and shaft).
  Section<double> s{2.0e3, 50.0, 1.0, 2.3, 1.0, 0.05};
  const double a = 3.0, decay = 10.0;  // beta a = 30
  s.kx = 4.0 * s.EIx * std::pow(decay, 4), s.ky = 4.0 * s.EIy * std::pow(decay, 4);
  s.kz = s.EA * decay * decay, s.krz = s.GJ * decay * decay;
  const SkewAxis skew;
  Network<double> net;
  net.nodes = {{"a", skew.from}, {"mid", skew.To(a)}, {"b", skew.To(2.0 * a)}};
  for (int i = 0; i < 2; ++i)
    net.members.push_back({"half" + std::to_string(i), i, i + 1, s, skew.ref,
                           Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  const Eigen::Matrix3d R = Geometry(net, 0).R;  // rows e_x, e_y, e_z
  const Eigen::Vector3d force_local(3.0, -2.0, 5.0);
  const double torque = 0.7;
  NodeLoad load;
  load.node = 1;
  load.load.head<3>() = R.transpose() * force_local;
  load.load.tail<3>() = R.transpose() * Eigen::Vector3d(0.0, 0.0, torque);
  const NetworkResponse st = NetworkStaticDeflection(net, {load});
  ASSERT_EQ(st.status, ComputationStatus::kSuccess) << st.message;
  const Eigen::Vector3d u = R * st.node_displacements.row(1).head<3>().transpose();
  const Eigen::Vector3d rot = R * st.node_displacements.row(1).tail<3>().transpose();
  const double wx = force_local(0) * decay / (2.0 * s.kx);
  const double wy = force_local(1) * decay / (2.0 * s.ky);
  const double uz = force_local(2) / (2.0 * std::sqrt(s.kz * s.EA));
  const double phi = torque / (2.0 * std::sqrt(s.krz * s.GJ));
  EXPECT_NEAR(u(0) / wx, 1.0, kHetenyi);
  EXPECT_NEAR(u(1) / wy, 1.0, kHetenyi);
  EXPECT_NEAR(u(2) / uz, 1.0, kHetenyi);
  EXPECT_NEAR(rot(2) / phi, 1.0, kHetenyi);
  // By symmetry the slopes at the load vanish.
  EXPECT_LT(std::abs(rot(0)), kHetenyi * std::abs(wy) * decay);
  EXPECT_LT(std::abs(rot(1)), kHetenyi * std::abs(wx) * decay);
}

TEST(NetworkFoundation, FrequencyDerivativesAreTheClosedFormsAndCentralDifferences) {
  // On the pinned line, m w^2 = EI k^4 + G k^2 + k_f: d w / d k_f = 1 / (2 m w) and
  // d w / d G = k^2 / (2 m w) for the plane's roots, 0 for the others; Ip w^2 = GJ k^2 + krz:
  // d w / d krz = 1 / (2 Ip w).
  const Section<double> s = FoundationSection();
  const SkewAxis skew;
  const double L = 1.7;
  const Network<double> net = PinnedLine(skew.from, skew.To(L), {0.4}, skew.ref, s);
  FrequencyRequest request;
  request.count = 8;
  const NetworkModes modes = ComputeNetworkModes(net, request);
  ASSERT_EQ(modes.frequencies.status, ComputationStatus::kSuccess) << modes.frequencies.message;
  const std::vector<std::string> names = {"m0.kx",  "m1.kx", "m0.ky", "m0.kz",
                                          "m0.krz", "m0.Gx", "m1.Gy"};
  const NetworkFrequencyGradients g = NetworkFrequencyDerivatives(net, modes, names);
  const std::vector<double>& w = modes.frequencies.omega;
  ASSERT_EQ(w.size(), 8u);
  // Which closed form each root is: the torsion roots are w^2 = (GJ k^2 + krz) / Ip.
  int checked = 0;
  for (size_t i = 0; i < w.size(); ++i) {
    for (int n = 1; n < 20; ++n) {
      const double x = PinnedLineRoot(s, MemberMotion::kBendingX, n * M_PI / L);
      if (std::abs(w[i] / x - 1.0) > 1e-9) continue;
      // Both members carry the foundation over their lengths 0.4 L and 0.6 L: the mode's
      // sin^2 shares of the energy split d w / d kx between them.
      const double total = 1.0 / (2.0 * s.m * w[i]);
      EXPECT_NEAR((g.d_omega(i, 0) + g.d_omega(i, 1)) / total, 1.0, kGradientForm) << i;
      EXPECT_NEAR(g.d_omega(i, 2), 0.0, kGradientForm * total) << i;
      EXPECT_NEAR(g.d_omega(i, 6), 0.0, kGradientForm * total) << i;
      ++checked;
    }
    const double t = PinnedLineRoot(s, MemberMotion::kTorsion, 0.0);
    if (std::abs(w[i] / t - 1.0) < 1e-9) {
      // The rigid rotation about the axis on its torsional foundation: uniform twist, so the
      // two members share d w / d krz in proportion to their lengths.
      const double total = 1.0 / (2.0 * s.Ip * w[i]);
      EXPECT_NEAR(g.d_omega(i, 4) / (0.4 * total), 1.0, kGradientForm) << i;
      ++checked;
    }
  }
  EXPECT_GE(checked, 3);
  // Every entry against central differences of re-solved roots.
  for (size_t j = 0; j < names.size(); ++j) {
    Network<double> hi = net, lo = net;
    const double p = net.Parameter(names[j]);
    const double h = kRelativeStep * std::max(p, 1.0);
    hi.Parameter(names[j]) = p + h;
    lo.Parameter(names[j]) = p - h;
    const FrequencyResult rh = NetworkNaturalFrequencies(hi, request);
    const FrequencyResult rl = NetworkNaturalFrequencies(lo, request);
    ASSERT_EQ(rh.omega.size(), w.size());
    ASSERT_EQ(rl.omega.size(), w.size());
    for (size_t i = 0; i < w.size(); ++i) {
      const double fd = (rh.omega[i] - rl.omega[i]) / (2.0 * h);
      EXPECT_NEAR(g.d_omega(i, j), fd, kDifference * std::abs(fd) + kRootNoise * w[i] / h)
          << names[j] << " root " << i;
    }
  }
}

TEST(NetworkFoundation, FoundationsWithTimoshenkoShearOrNegativeModuliAreRefused) {
  const SkewAxis skew;
  Section<double> s = FoundationSection();
  s.kGAx = 1e4;
  const Network<double> shear = PinnedLine(skew.from, skew.To(1.0), {}, skew.ref, s);
  try {
    shear.Validate();
    ADD_FAILURE() << "a Winkler foundation with Timoshenko shear was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("foundation kx / Gx with Timoshenko shear kGAx"),
              std::string::npos)
        << e.what();
  }
  for (const char* key : {"kx", "ky", "kz", "krz", "Gx", "Gy"}) {
    Network<double> bad = PinnedLine(skew.from, skew.To(1.0), {}, skew.ref, FoundationSection());
    bad.Parameter(std::string("m0.") + key) = -1.0;
    try {
      bad.Validate();
      ADD_FAILURE() << key << " < 0 was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("expected ") + key + " >= 0"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace holzer
