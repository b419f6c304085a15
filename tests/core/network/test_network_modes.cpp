// Networks against an independent converged finite-element model built from the same data
// (tests/support/frame_fe.hpp), mode kinds and repeated roots, a space truss tower, and the 3-D
// Mini-MAST against seed 001 Table 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/network/network_modes.hpp"
#include "core/network/reference_networks.hpp"
#include "tests/core/network/line_networks.hpp"
#include "tests/core/network/network_fe.hpp"
#include "tests/support/beam_roots.hpp"

namespace holzer {
namespace {

const Eigen::Vector3d kZero = Eigen::Vector3d::Zero();

NetworkSupport Clamp(int node) {
  NetworkSupport s;
  s.node = node;
  s.fixed.fill(true);
  return s;
}

/// A planar star: a hub joined by three equal members at 120 degrees to clamped outer nodes,
/// a body on the hub. Its threefold symmetry makes the in-plane and the out-of-plane hub modes
/// double roots.
Network<double> Star() {
  Network<double> net;
  net.nodes.push_back({"hub", kZero});
  const Section<double> s{400.0, 0.9, 1.0, 1.6, 1.0, 0.06};
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0 * M_PI * k / 3.0;
    net.nodes.push_back({"end" + std::to_string(k), Eigen::Vector3d(std::cos(a), std::sin(a), 0)});
    net.members.push_back(
        {"arm" + std::to_string(k), 0, k + 1, s, Eigen::Vector3d::UnitZ(), kZero, kZero});
    net.supports.push_back(Clamp(k + 1));
  }
  NetworkBody<double> hub;
  hub.name = "mass";
  hub.node = 0;
  hub.m = 0.7;
  hub.Jxx = hub.Jyy = 0.02;
  hub.Jzz = 0.04;
  hub.c = kZero;
  net.bodies.push_back(hub);
  return net;
}

TEST(NetworkModes, BranchedStarAgreesWithConvergedFiniteElementsAndHasDoubleRoots) {
  const Network<double> net = Star();
  FrequencyRequest request;
  request.count = 12;
  const NetworkModes modes = ComputeNetworkModes(net, request);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  const Eigen::VectorXd fe = ExtrapolatedFe(net, 24, 12);
  int doubles = 0;
  for (int i = 0; i < 12; ++i) {
    EXPECT_NEAR(modes.modes[i].omega / fe(i), 1.0, 2e-6) << "mode " << i;
    doubles += modes.modes[i].multiplicity == 2;
  }
  EXPECT_GE(doubles, 4);  // at least two double roots among the first 12
  // Shapes of a double root: unit generalised mass and mutually orthogonal.
  NetworkOperator op(net);
  for (int i = 0; i + 1 < 12; ++i) {
    if (modes.modes[i].multiplicity != 2) continue;
    const NetworkOperator::Structure& s = op.StructureAt(modes.modes[i].omega);
    Eigen::MatrixXd U(modes.modes[i].u.size(), 2);
    U << modes.modes[i].u, modes.modes[i + 1].u;
    const Eigen::MatrixXd B = GeneralisedMass(s.net, s.dofs, modes.modes[i].omega, U);
    EXPECT_NEAR(B(0, 0), 1.0, 1e-9);
    EXPECT_NEAR(B(1, 1), 1.0, 1e-9);
    EXPECT_NEAR(B(0, 1), 0.0, 1e-9);
    ++i;
  }
}

TEST(NetworkModes, CantileverWithOffsetMassOnARigidArmAgreesWithFiniteElements) {
  // A skew cantilever whose tip carries, through a rigid arm (end offset), a body whose c.g.
  // is offset again: bending in both planes, torsion and axial motion all couple.
  Network<double> net;
  const Eigen::Vector3d tip(0.3, 0.4, 1.2);
  net.nodes = {{"root", kZero}, {"tip", tip}};
  const Section<double> s{900.0, 0.8, 1.0, 1.4, 1.0, 0.05};
  net.members.push_back(
      {"beam", 0, 1, s, Eigen::Vector3d::UnitX(), kZero, Eigen::Vector3d(0.05, -0.1, 0.15)});
  net.supports.push_back(Clamp(0));
  NetworkBody<double> b;
  b.name = "mass";
  b.node = 1;
  b.m = 0.4;
  b.Jxx = 0.01, b.Jyy = 0.012, b.Jzz = 0.008, b.Jxy = 0.002;
  b.c = Eigen::Vector3d(0.2, 0.1, -0.05);
  net.bodies.push_back(b);
  FrequencyRequest request;
  request.count = 10;
  const NetworkModes modes = ComputeNetworkModes(net, request);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  const Eigen::VectorXd fe = ExtrapolatedFe(net, 32, 10);
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(modes.modes[i].omega / fe(i), 1.0, 2e-6) << "mode " << i;
  // The coupling shows in the kinds: not every mode is a pure motion.
  int coupled = 0;
  for (const NetworkMode& m : modes.modes) coupled += m.kind == ModeKind::kCoupled;
  EXPECT_GT(coupled, 0);
}

TEST(NetworkModes, MiniMastMatchesSeed001Table1ByKind) {
  FrequencyRequest request;
  request.max_omega = 2.0 * M_PI * 100.0;
  const NetworkModes modes = ComputeNetworkModes(MiniMastNetwork(), request);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  // Seed 001 Table 1: bending pairs and torsion modes in ascending order.
  const std::vector<std::pair<ModeKind, double>> table = {
      {ModeKind::kBendingX, 0.7577}, {ModeKind::kTorsion, 3.941},  {ModeKind::kBendingX, 6.506},
      {ModeKind::kTorsion, 20.41},   {ModeKind::kBendingX, 28.05}, {ModeKind::kTorsion, 42.61},
      {ModeKind::kBendingX, 46.27},  {ModeKind::kTorsion, 60.30},  {ModeKind::kTorsion, 82.80},
      {ModeKind::kBendingX, 85.65}};
  std::vector<const NetworkMode*> bending, torsion;
  int rigid = 0, axial = 0;
  for (const NetworkMode& m : modes.modes) {
    if (m.kind == ModeKind::kRigid) ++rigid;
    if (m.kind == ModeKind::kAxial) ++axial;
    if (m.kind == ModeKind::kTorsion) torsion.push_back(&m);
    if (m.kind == ModeKind::kBendingX || m.kind == ModeKind::kBendingY) bending.push_back(&m);
  }
  EXPECT_EQ(rigid, 6);  // free-free: body 1 stands for the clamp
  EXPECT_GE(axial, 1);  // Table 1 omits the axial modes
  ASSERT_EQ(bending.size(), 10u);
  ASSERT_EQ(torsion.size(), 5u);
  size_t b = 0, t = 0;
  for (const auto& [kind, hz] : table) {
    if (kind == ModeKind::kTorsion) {
      EXPECT_NEAR(torsion[t]->omega / (2 * M_PI) / hz, 1.0, 1e-3) << "torsion " << t + 1;
      ++t;
    } else {
      // One x and one y mode at the same double root.
      EXPECT_EQ(bending[b]->multiplicity, 2);
      EXPECT_NE(bending[b]->kind, bending[b + 1]->kind);
      EXPECT_NEAR(bending[b]->omega / (2 * M_PI) / hz, 1.0, 1e-3) << "bending " << b / 2 + 1;
      EXPECT_EQ(bending[b]->omega, bending[b + 1]->omega);
      b += 2;
    }
  }
}

TEST(NetworkModes, MiniMastFreeFreeWithHeavyBaseEqualsTheClampedModel) {
  Network<double> clamped = MiniMastNetwork();
  clamped.bodies.erase(clamped.bodies.begin());
  clamped.supports.push_back(Clamp(0));
  FrequencyRequest request;
  request.max_omega = 2.0 * M_PI * 100.0;
  const FrequencyResult free_free = NetworkNaturalFrequencies(MiniMastNetwork(), request);
  const FrequencyResult fixed = NetworkNaturalFrequencies(clamped, request);
  ASSERT_EQ(free_free.status, ComputationStatus::kSuccess) << free_free.message;
  ASSERT_EQ(fixed.status, ComputationStatus::kSuccess) << fixed.message;
  ASSERT_EQ(free_free.omega.size(), fixed.omega.size() + 6);
  // The base body's 1e9 slug against the truss's 7 slug: the clamp to ~1e-8.
  for (size_t i = 0; i < fixed.omega.size(); ++i)
    EXPECT_NEAR(free_free.omega[i + 6] / fixed.omega[i], 1.0, 1e-7) << i;
}

}  // namespace
}  // namespace holzer

namespace holzer {
namespace {

/// NAFEMS FV5 (R0015, "deep simply-supported beam"): L = 10 m, 2 m x 2 m section, E = 200 GPa,
/// nu = 0.3, rho = 8000 kg/m^3, Timoshenko shear; end A holds ux, uy, uz and rx, end B uy, uz.
Network<double> NafemsFv5(double shear_coefficient) {
  // J = 0.1406 a^4, the torsion constant of a square section NAFEMS uses.
  const double E = 200e9, G = E / 2.6, rho = 8000.0, A = 4.0, I = 4.0 / 3.0, J = 0.1406 * 16.0;
  Section<double> s{E * A, G * J, E * I, E * I, rho * A, rho * 2.0 * I};
  s.kGAx = s.kGAy = shear_coefficient * G * A;
  s.rIx = s.rIy = rho * I;
  Network<double> net;
  net.nodes = {{"A", kZero}, {"B", Eigen::Vector3d(10.0, 0.0, 0.0)}};
  net.members.push_back({"beam", 0, 1, s, Eigen::Vector3d::UnitY(), kZero, kZero});
  NetworkSupport a, b;
  a.node = 0;
  a.fixed = {true, true, true, true, false, false};
  b.node = 1;
  b.fixed = {false, true, true, false, false, false};
  net.supports = {a, b};
  return net;
}

TEST(NetworkModes, NafemsFv5DeepBeamMatchesThePublishedClosedForms) {
  // Closed-form frequencies of the NAFEMS test (Hz), modes 1-9: flexural pairs, torsion
  // (fixed-free), extension (fixed-free).
  const Network<double> net = NafemsFv5(0.85);
  FrequencyRequest request;
  request.count = 9;
  const NetworkModes modes = ComputeNetworkModes(net, request);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  ASSERT_EQ(modes.modes.size(), 9u);
  auto hz = [&](int i) { return modes.modes[i].omega / (2.0 * M_PI); };
  // Extension and torsion do not depend on the shear coefficient.
  int axial = -1, torsion = -1;
  for (int i = 0; i < 9; ++i) {
    if (modes.modes[i].kind == ModeKind::kAxial) axial = i;
    if (modes.modes[i].kind == ModeKind::kTorsion && torsion < 0) torsion = i;
  }
  ASSERT_GE(axial, 0);
  ASSERT_GE(torsion, 0);
  EXPECT_NEAR(hz(axial), 125.00, 0.006);
  EXPECT_NEAR(hz(torsion), 71.20, 0.006);
  EXPECT_EQ(modes.modes[0].multiplicity, 2);
  EXPECT_NEAR(hz(0), 42.65, 0.01);
  // The same model as converged finite elements (Timoshenko elements converge at order 2).
  const Eigen::VectorXd fe = ExtrapolatedFe(net, 32, 9);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(modes.modes[i].omega / fe(i), 1.0, 2e-6) << i;
}

}  // namespace
}  // namespace holzer

namespace holzer {
namespace {

TEST(NetworkModes, SpaceTrussTowerAgreesWithConvergedFiniteElements) {
  // Two cubic bays, 28 rigid-jointed members that stretch, twist and bend together in every
  // mode; the square plan makes the sway and twist-free pairs double roots.
  const Network<double> net = SpaceTrussTower(2);
  FrequencyRequest request;
  request.count = 12;
  const NetworkModes modes = ComputeNetworkModes(net, request);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  ASSERT_EQ(modes.modes.size(), 12u);
  // The linear axial / torsion elements (order 2) and the cubic bending ones (order 4) both
  // matter here: three meshes remove both terms.
  const Eigen::VectorXd fe = ExtrapolatedFe3(net, {5, 6, 8}, 12);
  double worst = 0.0;
  for (int i = 0; i < 12; ++i) {
    const double e = std::abs(modes.modes[i].omega / fe(i) - 1.0);
    worst = std::max(worst, e);
    EXPECT_LT(e, 2e-6) << "mode " << i;
  }
  // The FE pair of each double root is equal too (symmetry, not the code under test).
  int doubles = 0;
  for (int i = 0; i + 1 < 12; ++i)
    if (modes.modes[i].multiplicity == 2) {
      EXPECT_EQ(modes.modes[i + 1].omega, modes.modes[i].omega);
      EXPECT_NEAR(fe(i + 1) / fe(i), 1.0, 1e-9) << "mode " << i;
      ++doubles;
      ++i;
    }
  EXPECT_GE(doubles, 3);
  std::printf(
      "space truss, 2 bays: 12 modes (%d double roots), worst relative difference to "
      "the extrapolated FE %.2e\n",
      doubles, worst);
}

TEST(NetworkModes, ModeAtPointsIsTheCantileverModeShape) {
  // A clamped-free Euler beam along an oblique axis, bending in e_x: mode n at s is
  // phi(s) / sqrt(m L) with phi = cosh - cos - sigma (sinh - sin) of beta s, sigma =
  // (cosh + cos) / (sinh + sin) of beta L (int_0^L phi^2 = L: unit generalised mass), and the
  // moment the part beyond s exerts is EI w'' about e_y; up to the mode's sign.
  const Section<double> s{3e6, 4e3, 2.0e3, 7.0e3, 1.3, 0.02};
  const double L = 2.4;
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.4, 0.866).normalized();
  const Network<double> net =
      test::Cantilever(Eigen::Vector3d::Zero(), L * axis, Eigen::Vector3d(1.0, 0.2, 0.0), s);
  FrequencyRequest request;
  request.count = 12;
  const NetworkModes modes = ComputeNetworkModes(net, request);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  const Eigen::Matrix3d R = Geometry(net, 0).R;
  int checked = 0;
  for (const NetworkMode& mode : modes.modes) {
    if (mode.kind != ModeKind::kBendingX) continue;
    ++checked;
    const long double bL = CantileverRoot(checked);
    ASSERT_NEAR(mode.omega, static_cast<double>(bL * bL) * std::sqrt(s.EIx / (s.m * L * L * L * L)),
                1e-10 * mode.omega);
    const double b = static_cast<double>(bL) / L;
    const double sigma =
        static_cast<double>((std::cosh(bL) + std::cos(bL)) / (std::sinh(bL) + std::sin(bL)));
    std::vector<NetworkMemberPoint> points;
    for (double f : {0.0, 0.17, 0.5, 0.83, 1.0}) points.push_back({0, f * L, -1});
    const Eigen::MatrixXd at = NetworkModeAtPoints(net, mode, points);
    // The sign: that of the tip deflection against phi(L) = 2 (-1)^(n+1).
    const double tip = (R.row(0) * at.row(4).head<3>().transpose())(0);
    const double sign = tip * (checked % 2 == 1 ? 1.0 : -1.0) > 0.0 ? 1.0 : -1.0;
    const double scale = 1.0 / std::sqrt(s.m * L);
    for (size_t p = 0; p < points.size(); ++p) {
      const double x = b * points[p].s;
      const double phi = std::cosh(x) - std::cos(x) - sigma * (std::sinh(x) - std::sin(x));
      const double phi2 =
          b * b * (std::cosh(x) + std::cos(x) - sigma * (std::sinh(x) + std::sin(x)));
      const double w = (R.row(0) * at.row(p).head<3>().transpose())(0);
      EXPECT_NEAR(sign * w, scale * phi, 1e-9 * scale)
          << "mode " << checked << " s " << points[p].s;
      EXPECT_NEAR(sign * at(p, 6 + 4), s.EIx * scale * phi2, 1e-8 * s.EIx * scale * b * b)
          << "moment, mode " << checked << " s " << points[p].s;
    }
  }
  EXPECT_GE(checked, 4);
}

TEST(NetworkBodies, MassMatrixIsTheKineticEnergyOfTheOffsetBody) {
  // 2 T = m |u + r x c|^2 + r^T J r for node motion (u, r), c.g. at offset c; on duals the
  // derivative in m is |u + r x c|^2 and in c_x that of the same expression.
  NetworkBody<Dual> b;
  b.m = MakeVariable(3.7, 2, 0);
  b.Jxx = MakeConstant(1.3, 2);
  b.Jyy = MakeConstant(2.1, 2);
  b.Jzz = MakeConstant(0.9, 2);
  b.Jxy = MakeConstant(0.2, 2);
  b.Jxz = MakeConstant(-0.15, 2);
  b.Jyz = MakeConstant(0.05, 2);
  b.c = Vector3<Dual>(MakeVariable(0.4, 2, 1), MakeConstant(-0.7, 2), MakeConstant(1.1, 2));
  const Matrix6<Dual> M = BodyMassMatrix(b);
  const Eigen::Vector3d c(0.4, -0.7, 1.1);
  Eigen::Matrix3d J;
  J << 1.3, 0.2, -0.15, 0.2, 2.1, 0.05, -0.15, 0.05, 0.9;
  for (int trial = 0; trial < 4; ++trial) {
    Eigen::Matrix<double, 6, 1> x;
    for (int k = 0; k < 6; ++k) x(k) = std::sin(1.7 * k + 2.3 * trial) + 0.3 * trial;
    const Eigen::Vector3d u = x.head<3>(), r = x.tail<3>();
    const Eigen::Vector3d v = u + r.cross(c);
    const double energy = 3.7 * v.squaredNorm() + r.dot(J * r);
    Dual form = MakeConstant(0.0, 2);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) form += x(i) * M(i, j) * x(j);
    EXPECT_NEAR(form.value(), energy, 1e-13 * energy) << trial;
    EXPECT_NEAR(form.derivatives()(0), v.squaredNorm(), 1e-13 * energy) << trial;
    // d/dc_x of m |u + r x c|^2 = 2 m v . (r x e_x).
    const double d_cx = 2.0 * 3.7 * v.dot(r.cross(Eigen::Vector3d::UnitX()));
    EXPECT_NEAR(form.derivatives()(1), d_cx, 1e-13 * energy) << trial;
  }
}

}  // namespace
}  // namespace holzer

namespace holzer {
namespace {

TEST(NetworkModes, CantileverEffectiveMassesAreTheClosedForms) {
  // A uniform cantilever along x (section x axis along global y): its bending-x modes move in
  // y with effective mass 4 sigma_n^2 / (beta_n L)^2 m L, sigma_n = (sinh - sin) / (cosh + cos)
  // at beta_n L (the integral of the unit-mass cantilever shape); its axial modes move in x
  // with 8 / ((2n - 1) pi)^2 m L; its torsion modes in the rotation about x with the same
  // fractions of Ip L. Every other participation is zero.
  const Section<double> s{2.0e3, 50.0, 1.0, 2.3, 1.3, 0.05};
  const double L = 1.7;
  const Network<double> net = test::Cantilever(Eigen::Vector3d::Zero(), Eigen::Vector3d(L, 0, 0),
                                               Eigen::Vector3d(0, 1, 0), s);
  FrequencyRequest request;
  request.count = 14;
  const NetworkModes modes = ComputeNetworkModes(net, request);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  int bending = 0, axial = 0, torsion = 0;
  for (const NetworkMode& mode : modes.modes) {
    const Eigen::Matrix<double, 6, 1> gamma = NetworkParticipationFactors(net, mode);
    Eigen::Matrix<double, 6, 1> expected = Eigen::Matrix<double, 6, 1>::Zero();
    int along = -1;
    if (mode.kind == ModeKind::kBendingX) {
      const double b = static_cast<double>(test::CantileverRoot(++bending));
      const double sigma = (std::sinh(b) - std::sin(b)) / (std::cosh(b) + std::cos(b));
      along = 1, expected(1) = 4.0 * sigma * sigma / (b * b) * s.m * L;
    } else if (mode.kind == ModeKind::kAxial) {
      const double n = ++axial;
      along = 0, expected(0) = 8.0 / std::pow((2 * n - 1) * M_PI, 2) * s.m * L;
    } else if (mode.kind == ModeKind::kTorsion) {
      const double n = ++torsion;
      along = 3, expected(3) = 8.0 / std::pow((2 * n - 1) * M_PI, 2) * s.Ip * L;
    } else {
      continue;  // bending-y: moves in z with a rotation about y through the origin
    }
    for (int k = 0; k < 6; ++k) {
      if (k == along) {
        EXPECT_NEAR(gamma(k) * gamma(k) / expected(k), 1.0, 1e-12) << ToString(mode.kind);
      } else if (!(along == 1 && k == 5)) {  // bending in y also rotates about z
        EXPECT_LT(std::abs(gamma(k)), 1e-13) << ToString(mode.kind) << " " << k;
      }
    }
  }
  EXPECT_GE(bending, 3);
  EXPECT_GE(axial, 1);
  EXPECT_GE(torsion, 1);
}

TEST(NetworkModes, FreeRigidModesCarryTheWholeMass) {
  // A free space truss with bodies: its six rigid modes (any orthonormal basis of them) carry
  // all of the mass in each translation, and all of the moments of inertia in each rotation;
  // the elastic modes none.
  Network<double> net = SpaceTrussTower(2, 1.0);
  net.supports.clear();
  net.bodies.push_back({"top", static_cast<int>(net.nodes.size()) - 1, 3.0, 0.2, 0.3, 0.4, 0.01,
                        0.02, 0.03, Eigen::Vector3d(0.1, -0.2, 0.05)});
  FrequencyRequest request;
  request.count = 10;
  const NetworkModes modes = ComputeNetworkModes(net, request);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  ASSERT_EQ(modes.frequencies.rigid_body_modes, 6);
  const Eigen::Vector3d about(0.3, 0.2, 0.5);
  const Eigen::Matrix<double, 6, 1> total = NetworkRigidMasses(net, about);
  Eigen::Matrix<double, 6, 1> rigid = Eigen::Matrix<double, 6, 1>::Zero();
  for (const NetworkMode& mode : modes.modes) {
    const Eigen::Matrix<double, 6, 1> gamma = NetworkParticipationFactors(net, mode, about);
    if (mode.omega == 0.0)
      rigid += gamma.cwiseProduct(gamma);
    else
      EXPECT_LT(gamma.cwiseAbs().maxCoeff(), 1e-10 * std::sqrt(total.maxCoeff()));
  }
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(rigid(k) / total(k), 1.0, 1e-10) << k;
  // The translations' rigid mass is the total mass: m L of every member plus the bodies.
  double mass = 3.0;
  for (int m = 0; m < static_cast<int>(net.members.size()); ++m)
    mass += net.members[m].section.m * Geometry(net, m).L;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(total(k) / mass, 1.0, 1e-14);
}

}  // namespace
}  // namespace holzer
