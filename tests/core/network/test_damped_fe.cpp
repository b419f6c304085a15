// The complex roots of non-classically damped 3-D networks (DampedNetworkRoots,
// core/network/damped_network.hpp) against an independent finite-element model of the same data:
// the conventional frame elements of tests/support/frame_fe.hpp (meshed by ToFe,
// tests/core/network/network_fe.hpp) with a damping matrix C built here from the network's
// damping (consistent viscous matrices of the members' cx, cy, cz, crz; eta K of their
// Kelvin-Voigt damping; the springs' dashpots; the dampers between nodes), solved as the
// quadratic eigenproblem (M s^2 + C s + K) x = 0 by a linearisation and Eigen's dense
// eigensolver. The FE roots and node shapes on three meshes are Richardson-extrapolated, and
// the FE's own convergence is checked (error ratio between meshes, and the gain of the
// extrapolated values from a coarser set of meshes to a finer one at the expected order), so
// that holzer is compared with a reference that is demonstrably converged past the tolerances.
// Models: a clamped 3-D frame of three members in three orientations with every kind of
// damping and a rigid body (its modes complex: MAC with the undamped modes down to 0.74), and
// a simply supported beam with a dashpot off mid-span (bending alone, FE order 4).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <utility>
#include <vector>

#include "core/network/damped_network.hpp"
#include "tests/core/network/network_fe.hpp"
#include "tests/support/frame_fe.hpp"

namespace holzer {
namespace {

using test::FeMatrix12;

// Local element DOFs of each motion (frame_fe.cpp's layout: per end u_x, u_y, u_z, r_x, r_y,
// r_z; end b adds 6): x-z bending (u_x, r_y), y-z bending (u_y, r_x), axial u_z, torsion r_z.
constexpr int kXZ[4] = {0, 4, 6, 10};
constexpr int kYZ[4] = {1, 3, 7, 9};
constexpr int kAxial[2] = {2, 8};
constexpr int kTorsion[2] = {5, 11};

// Copies the entries of `from` on the local DOFs idx (rows and columns) into `to`.
template <int N>
void AddMotionBlock(const FeMatrix12& from, const int (&idx)[N], FeMatrix12& to) {
  for (int a = 0; a < N; ++a)
    for (int b = 0; b < N; ++b) to(idx[a], idx[b]) += from(idx[a], idx[b]);
}

// The consistent viscous damping matrix of one element (local, 12x12) of a member with
// holzer's cx, cy, cz, crz. A distributed force -c_x du_x/dt per length along e_x does the
// virtual work -int du_x c_x d(u_x)/dt dz; with u_x = N_w q (the element's Hermite shape
// functions of the x-z plane) that is -dq^T (c_x int N_w^T N_w dz) dq/dt: the consistent mass
// matrix of that plane with m replaced by c_x and no rotary inertia (holzer's cx damps the
// deflection, not the section rotation). Likewise cy on the y-z plane, cz on the axial linear
// element and crz on the torsional one (Ip replaced by crz). frame_fe's FeFrameElementMass uses
// one m for every translation, so each block is taken from the mass of a section carrying only
// that damping coefficient as its m (or Ip), restricted to that motion's local DOFs (the
// element mass is block-diagonal in the four motions).
FeMatrix12 ViscousElementDamping(const Section<double>& s, double l) {
  const auto mass_with = [l](double m, double Ip) {
    test::FeSection f;  // Euler-Bernoulli (kGA = 0): the EI do not enter the mass
    f.m = m, f.Ip = Ip;
    return test::FeFrameElementMass(f, l);
  };
  FeMatrix12 c = FeMatrix12::Zero();
  AddMotionBlock(mass_with(s.cx, 0.0), kXZ, c);
  AddMotionBlock(mass_with(s.cy, 0.0), kYZ, c);
  AddMotionBlock(mass_with(s.cz, 0.0), kAxial, c);
  AddMotionBlock(mass_with(0.0, s.crz), kTorsion, c);
  return c;
}

// The Kelvin-Voigt damping of one element (local): holzer's EI (1 + eta s), and likewise GJ
// and EA, make the element's stiffness K_e (1 + eta s) = K_e + s (eta K_e): a damping matrix
// eta K_e, every stiffness of the member.
FeMatrix12 KelvinVoigtElementDamping(const test::FeSection& fs, double eta, double l) {
  return eta * test::FeFrameElementStiffness(fs, l);
}

// The FE damping matrix C of the network's damping (all DOFs, FeAssemble's numbering) on the
// mesh `fe` (ToFe(net, n)): per member the consistent viscous matrix (ViscousElementDamping)
// plus eta K_e (KelvinVoigtElementDamping); per spring its dashpots c on its node's six DOFs
// (global, diagonal: the force -c_k du_k/dt); per damper between nodes a and b with e the unit
// vector from a to b the force on a, c e (e . (v_b - v_a)), and its opposite on b (network.hpp):
// the dissipation (c / 2) (e . (v_b - v_a))^2 gives C += c [e e^T, -e e^T; -e e^T, e e^T] on
// the two nodes' translations.
Eigen::MatrixXd DampingMatrix(const Network<double>& net, const test::FeModel& fe) {
  Eigen::MatrixXd C = test::FeAssembleElements(fe, [&](int m, double l) {
    const Section<double>& s = net.members[m].section;
    return FeMatrix12(ViscousElementDamping(s, l) +
                      KelvinVoigtElementDamping(fe.members[m].s, s.eta, l));
  });
  for (const NetworkSpring<double>& sp : net.springs)
    for (int k = 0; k < 6; ++k) C(6 * sp.node + k, 6 * sp.node + k) += sp.c(k);
  for (const NetworkDamper<double>& d : net.dampers) {
    const Eigen::Vector3d e = (net.nodes[d.node_b].x - net.nodes[d.node_a].x).normalized();
    const Eigen::Matrix3d P = d.c * e * e.transpose();
    const int a = 6 * d.node_a, b = 6 * d.node_b;
    C.block<3, 3>(a, a) += P;
    C.block<3, 3>(b, b) += P;
    C.block<3, 3>(a, b) -= P;
    C.block<3, 3>(b, a) -= P;
  }
  return 0.5 * (C + C.transpose());
}

// The rows and columns `free` of A.
Eigen::MatrixXd Restrict(const Eigen::MatrixXd& A, const std::vector<int>& free) {
  const int n = static_cast<int>(free.size());
  Eigen::MatrixXd out(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) out(i, j) = A(free[i], free[j]);
  return out;
}

// One mesh's quadratic eigenproblem on its free DOFs and its roots in a region.
struct FeQuadratic {
  test::FeSystem sys;
  Eigen::MatrixXd Kf, Mf, Cf;
  std::vector<Complex> roots;  // in the region, Im s > 0, by increasing |s|
  int real = 0;                // roots in the region on the real axis
};

// The roots of (M s^2 + C s + K) x = 0 on the free DOFs of the mesh with n elements per
// member in the region (sigma_min <= Re s <= sigma_max, 0 < Im s <= omega_max; those on the
// real axis counted). Linearised in mu = 1 / s (the structure is held, so K is positive
// definite): with y = mu x, K mu^2 x + C mu x + M x = 0 reads [0 I; -K^-1 M, -K^-1 C] (x, y) =
// mu (x, y), whose largest |mu| are the lowest roots, so that these come to rounding relative
// to themselves (as frame_fe's shift-invert form), not to the mesh's highest root; on the
// Jacobi-scaled matrices (D = diag(1 / sqrt(K_ii)), x = D x~), which balance the translations
// against the rotations. Eigen's dense real EigenSolver, eigenvalues only.
FeQuadratic SolveFeQuadratic(const Network<double>& net, int n, const DampedRegion& region) {
  FeQuadratic q;
  const test::FeModel fe = ToFe(net, n);
  q.sys = test::FeAssemble(fe);
  q.Kf = Restrict(q.sys.K, q.sys.free);
  q.Mf = Restrict(q.sys.M, q.sys.free);
  q.Cf = Restrict(DampingMatrix(net, fe), q.sys.free);
  const Eigen::Index nf = q.Kf.rows();
  const Eigen::VectorXd d = q.Kf.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::LLT<Eigen::MatrixXd> llt(d.asDiagonal() * q.Kf * d.asDiagonal());
  EXPECT_EQ(llt.info(), Eigen::Success) << "K not positive definite, mesh " << n;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(2 * nf, 2 * nf);
  B.topRightCorner(nf, nf).setIdentity();
  B.bottomLeftCorner(nf, nf) = -llt.solve(Eigen::MatrixXd(d.asDiagonal() * q.Mf * d.asDiagonal()));
  B.bottomRightCorner(nf, nf) = -llt.solve(Eigen::MatrixXd(d.asDiagonal() * q.Cf * d.asDiagonal()));
  const Eigen::EigenSolver<Eigen::MatrixXd> es(B, false);
  EXPECT_EQ(es.info(), Eigen::Success) << "eigensolver, mesh " << n;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    const Complex mu = es.eigenvalues()(i);
    if (mu == 0.0) continue;
    const Complex s = 1.0 / mu;
    if (s.real() < region.sigma_min || s.real() > region.sigma_max) continue;
    if (std::abs(s.imag()) <= 1e-9 * std::abs(s))
      ++q.real;
    else if (s.imag() > 0.0 && s.imag() <= region.omega_max)
      q.roots.push_back(s);
  }
  std::sort(q.roots.begin(), q.roots.end(),
            [](Complex a, Complex b) { return std::abs(a) < std::abs(b); });
  return q;
}

// The FE mode at its root s (a root of mesh q) on the model nodes (rows; columns ux .. rz): the
// null vector of Q(s) = K + s C + s^2 M on the free DOFs by one step of inverse iteration
// (s is a root to rounding, so Q(s)^-1 b is the null vector to rounding for any b with a
// component along it), held DOFs zero.
Eigen::MatrixXcd FeNodeShape(const FeQuadratic& q, Complex s, int n_nodes) {
  const Eigen::MatrixXcd Q =
      q.Kf.cast<Complex>() + s * q.Cf.cast<Complex>() + (s * s) * q.Mf.cast<Complex>();
  const Eigen::VectorXcd b = q.Mf.cast<Complex>() * Eigen::VectorXcd::Ones(q.Kf.rows());
  const Eigen::VectorXcd x = Q.partialPivLu().solve(b);
  Eigen::MatrixXcd shape = Eigen::MatrixXcd::Zero(n_nodes, 6);
  for (size_t i = 0; i < q.sys.free.size(); ++i)
    if (q.sys.free[i] < 6 * n_nodes) shape(q.sys.free[i] / 6, q.sys.free[i] % 6) = x(i);
  return shape;
}

// The index of the root of `roots` nearest to s.
size_t Nearest(const std::vector<Complex>& roots, Complex s) {
  size_t best = 0;
  for (size_t i = 1; i < roots.size(); ++i)
    if (std::abs(roots[i] - s) < std::abs(roots[best] - s)) best = i;
  return best;
}

// Richardson extrapolation in two orders at once from three meshes of n[k] elements per member
// (h proportional to 1 / n[k]): the error model v_h = v + a h^p + b h^q fitted exactly, its
// residual of the next order (p, q = 2, 4 for networks whose modes stretch and twist members,
// linear elements, as well as bend them, cubic elements, so 6 next; 4, 6 for bending alone, 8
// next). Entry-wise for matrices.
template <class V>
V Extrapolate(const std::array<int, 3>& n, const std::array<V, 3>& v, double p, double q) {
  Eigen::Matrix3d A;
  for (int k = 0; k < 3; ++k) A.row(k) << 1.0, std::pow(1.0 / n[k], p), std::pow(1.0 / n[k], q);
  const Eigen::Vector3d w = A.transpose().partialPivLu().solve(Eigen::Vector3d::UnitX());
  // v = sum_k w_k v_k, with w the first row of A^-1 (A^T w = e_1).
  return V(w(0) * v[0] + w(1) * v[1] + w(2) * v[2]);
}

// The FE reference for the roots of a network in a region.
struct FeReference {
  std::vector<Complex> roots;   // extrapolated, in the finest mesh's order (by increasing |s|)
  std::vector<Complex> finest;  // the finest mesh's own
  std::vector<double> ratio;    // |s_n1 - s_n0| / |s_n2 - s_n1|: 2^order for n = (n, 2n, 4n)
  int real = 0;                 // the finest mesh's real roots in the region
  std::vector<Eigen::MatrixXcd> shapes;   // extrapolated node shapes, each 1 at its entry `peak`
  std::vector<std::pair<int, int>> peak;  // (node, DOF) of the finest mesh's largest entry
};

// The FE reference from the meshes n[0] < n[1] < n[2] elements per member: each root of the
// finest mesh in the region matched with the nearest root of each coarser mesh (solved on a
// region 10 % larger, since a coarse mesh's root may lie just outside it) and extrapolated with
// orders p, q (Extrapolate); with shapes, the node shapes of each mesh normalised to 1 at the
// finest one's largest entry (the same model-node DOF on every mesh) and extrapolated alike.
FeReference ExtrapolatedFe(const Network<double>& net, const DampedRegion& region,
                           const std::array<int, 3>& n, double p, double q, bool shapes) {
  DampedRegion wider = region;
  wider.sigma_min *= 1.1, wider.sigma_max *= 1.1, wider.omega_max *= 1.1;
  const std::array<FeQuadratic, 3> mesh = {SolveFeQuadratic(net, n[0], wider),
                                           SolveFeQuadratic(net, n[1], wider),
                                           SolveFeQuadratic(net, n[2], region)};
  FeReference ref;
  ref.real = mesh[2].real;
  const int n_nodes = static_cast<int>(net.nodes.size());
  for (const Complex s2 : mesh[2].roots) {
    const Complex s0 = mesh[0].roots.at(Nearest(mesh[0].roots, s2));
    const Complex s1 = mesh[1].roots.at(Nearest(mesh[1].roots, s2));
    ref.finest.push_back(s2);
    ref.roots.push_back(Extrapolate<Complex>(n, {s0, s1, s2}, p, q));
    ref.ratio.push_back(std::abs(s1 - s0) / std::abs(s2 - s1));
    if (!shapes) continue;
    std::array<Eigen::MatrixXcd, 3> x = {FeNodeShape(mesh[0], s0, n_nodes),
                                         FeNodeShape(mesh[1], s1, n_nodes),
                                         FeNodeShape(mesh[2], s2, n_nodes)};
    Eigen::Index row = 0, col = 0;
    x[2].cwiseAbs().maxCoeff(&row, &col);
    for (Eigen::MatrixXcd& v : x) v /= v(row, col);
    ref.shapes.push_back(Extrapolate<Eigen::MatrixXcd>(n, x, p, q));
    ref.peak.emplace_back(static_cast<int>(row), static_cast<int>(col));
  }
  return ref;
}

// Holzer's roots against an FE reference, each FE root paired with the nearest holzer root:
// per root the relative differences of the real part (to |Re s|) and of the imaginary part (to
// Im s), and, with the reference's shapes, the largest difference of the node shapes (holzer's
// normalised to 1 at the reference's peak entry, as the reference is).
struct Agreement {
  std::vector<size_t> holzer;  // the holzer root paired with each FE root
  std::vector<double> re, im, shape;
  double max_re = 0.0, max_im = 0.0, max_shape = 0.0;
};

Agreement Compare(const DampedRoots& r, const FeReference& fe) {
  Agreement a;
  std::vector<Complex> holzer;
  for (const DampedRoot& q : r.roots) holzer.push_back(q.s);
  for (size_t i = 0; i < fe.roots.size(); ++i) {
    const size_t j = Nearest(holzer, fe.roots[i]);
    const Complex s = holzer[j], d = s - fe.roots[i];
    a.holzer.push_back(j);
    a.re.push_back(std::abs(d.real()) / std::abs(s.real()));
    a.im.push_back(std::abs(d.imag()) / s.imag());
    a.max_re = std::max(a.max_re, a.re.back());
    a.max_im = std::max(a.max_im, a.im.back());
    if (fe.shapes.empty()) continue;
    const Eigen::MatrixXcd& x = r.roots[j].node_displacements;
    a.shape.push_back(
        (x / x(fe.peak[i].first, fe.peak[i].second) - fe.shapes[i]).cwiseAbs().maxCoeff());
    a.max_shape = std::max(a.max_shape, a.shape.back());
  }
  return a;
}

// The largest imaginary part of a node shape normalised to 1 at its largest entry: 0 for a
// classically damped (real) mode.
double Complexity(const Eigen::MatrixXcd& shape) { return shape.imag().cwiseAbs().maxCoeff(); }

// Prints the comparison, one line per root: holzer's root, its differences from the fine
// reference (and from the coarse one), the fine set's mesh ratio and the MAC with the undamped
// mode.
void Print(const char* label, const DampedRoots& r, const FeReference& fine, const Agreement& a,
           const Agreement& coarse) {
  for (size_t i = 0; i < fine.roots.size(); ++i) {
    const DampedRoot& q = r.roots[a.holzer[i]];
    std::printf(
        "%s root %2zu: s = %+.10f %+.10fi  Re %.1e Im %.1e shape %.1e (coarse set Re %.1e Im "
        "%.1e) mesh ratio %5.2f  MAC undamped %.3f\n",
        label, i, q.s.real(), q.s.imag(), a.re[i], a.im[i], a.shape[i], coarse.re[i], coarse.im[i],
        fine.ratio[i], q.mac_undamped);
  }
}

NetworkSupport Held(int node, std::array<bool, 6> fixed) {
  NetworkSupport s;
  s.node = node, s.fixed = fixed;
  return s;
}

const Eigen::Vector3d kNoOffset = Eigen::Vector3d::Zero();

// A 3-D frame clamped at its base: a column along z, a beam along x from its top, an arm from
// the beam's end slanting in y and down (three orientations, each member's own section and
// reference vector), with every kind of damping placed unevenly: viscous bending damping cx, cy
// on the column, viscous axial and torsional damping cz, crz on the beam, Kelvin-Voigt eta on
// the arm, a spring with dashpots on five of the six DOFs at the elbow (and stiffness on one),
// a damper from the knee to the tip (oblique), and a rigid body with an offset c.g. and a full
// inertia tensor at the tip. Its 13 roots below 30 rad/s are coupled modes of all three
// members (the torsion and axial wave numbers there are up to 3 and 0.5 per length).
Network<double> DampedFrame() {
  Network<double> net;
  net.name = "damped frame";
  net.nodes = {{"base", {0.0, 0.0, 0.0}},
               {"knee", {0.0, 0.0, 1.0}},
               {"elbow", {0.8, 0.0, 1.0}},
               {"tip", {0.8, 0.6, 0.7}}};
  Section<double> column{400.0, 0.9, 1.0, 1.6, 1.0, 0.005};
  Section<double> beam{300.0, 0.7, 0.8, 1.2, 0.8, 0.004};
  Section<double> arm{250.0, 0.5, 0.6, 0.9, 0.7, 0.003};
  column.cx = 0.4, column.cy = 0.25;
  beam.cz = 1.5, beam.crz = 0.01;
  arm.eta = 2e-3;
  net.members = {{"column", 0, 1, column, Eigen::Vector3d(1, 0, 0), kNoOffset, kNoOffset},
                 {"beam", 1, 2, beam, Eigen::Vector3d(0, 1, 1), kNoOffset, kNoOffset},
                 {"arm", 2, 3, arm, Eigen::Vector3d(0, 0, 1), kNoOffset, kNoOffset}};
  NetworkBody<double> body;
  body.name = "mass", body.node = 3, body.m = 0.3;
  body.Jxx = 0.004, body.Jyy = 0.005, body.Jzz = 0.006;
  body.Jxy = 0.001, body.Jxz = -0.0005, body.Jyz = 0.0008;
  body.c = Eigen::Vector3d(0.05, -0.03, 0.04);
  net.bodies = {body};
  NetworkSpring<double> mount;
  mount.name = "mount", mount.node = 2, mount.k.setZero();
  mount.k(1) = 20.0;
  mount.c << 0.3, 0.5, 0.2, 0.01, 0.0, 0.02;
  net.springs = {mount};
  net.dampers = {NetworkDamper<double>{"strut", 1, 3, 0.6}};
  net.supports = {Held(0, {true, true, true, true, true, true})};
  return net;
}

// A beam of length 2 along x, simply supported in both bending planes (ux, uy, uz and the
// twist rx held at x = 0; uy, uz, rx at x = 2), in two members joined at x = 0.8, where a
// spring carries dashpots along y and z (no stiffness); viscous damping cx (deflection along
// e_x = global z) on the right member only. The rods (axial 78, torsion 111 rad/s) lie above
// the region (omega_max 60): its roots are bending alone.
Network<double> BeamWithDashpot() {
  Network<double> net;
  net.name = "beam with dashpot";
  net.nodes = {{"left", {0.0, 0.0, 0.0}}, {"point", {0.8, 0.0, 0.0}}, {"right", {2.0, 0.0, 0.0}}};
  const Section<double> s{1e4, 50.0, 1.0, 1.7, 1.0, 0.01};
  Section<double> damped = s;
  damped.cx = 0.6;
  net.members = {{"a", 0, 1, s, Eigen::Vector3d(0, 0, 1), kNoOffset, kNoOffset},
                 {"b", 1, 2, damped, Eigen::Vector3d(0, 0, 1), kNoOffset, kNoOffset}};
  NetworkSpring<double> dashpot;
  dashpot.name = "dashpot", dashpot.node = 1, dashpot.k.setZero();
  dashpot.c << 0.0, 2.0, 1.2, 0.0, 0.0, 0.0;
  net.springs = {dashpot};
  net.supports = {Held(0, {true, true, true, true, false, false}),
                  Held(2, {false, true, true, true, false, false})};
  return net;
}

TEST(DampedFe, ViscousDampingOfMassCoefficientsIsTheElementMass) {
  // ViscousElementDamping with cx = cy = cz = m, crz = Ip is frame_fe's element mass: its four
  // motion blocks cover it all.
  const Network<double> net = DampedFrame();
  const test::FeModel fe = ToFe(net, 3);
  Section<double> s = net.members[0].section;
  s.cx = s.cy = s.cz = s.m, s.crz = s.Ip;
  const FeMatrix12 mass = test::FeFrameElementMass(fe.members[0].s, 0.3);
  EXPECT_LT((ViscousElementDamping(s, 0.3) - mass).cwiseAbs().maxCoeff(),
            1e-15 * mass.cwiseAbs().maxCoeff());
}

TEST(DampedFe, FrameRootsAreTheConvergedFiniteElementModel) {
  const Network<double> net = DampedFrame();
  const DampedRoots r = DampedNetworkRoots(net, DefaultDampedRegion(30.0));
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  EXPECT_EQ(r.count, r.found);
  // Networks: the linear axial and torsion elements' order 2 and the cubic bending elements'
  // order 4 both, extrapolated together (residual O(h^6)); the coarse set only to see that
  // order in the extrapolated values.
  const FeReference fine = ExtrapolatedFe(net, r.region, {6, 12, 24}, 2.0, 4.0, true);
  const FeReference coarse = ExtrapolatedFe(net, r.region, {4, 8, 16}, 2.0, 4.0, false);
  const Agreement a = Compare(r, fine), b = Compare(r, coarse);
  ASSERT_EQ(fine.roots.size(), 13u);
  ASSERT_EQ(coarse.roots.size(), fine.roots.size());
  Print("frame", r, fine, a, b);
  // The same roots: holzer's count of the region (both half-planes, argument principle) is the
  // FE's, and the pairing is one to one.
  EXPECT_EQ(fine.real, 0);
  EXPECT_EQ(r.count, 2 * static_cast<int>(fine.roots.size()));
  EXPECT_EQ(r.roots.size(), fine.roots.size());
  for (size_t i = 0; i < a.holzer.size(); ++i) EXPECT_EQ(a.holzer[i], i) << "root " << i;
  // The FE converges at its orders: the differences between meshes 6, 12, 24 fall by 3.75 ..
  // 8.3 per halving (measured; 4 for order 2, 16 for order 4, mixed in coupled modes), and the
  // extrapolated roots' distance from holzer falls from the coarse set (4, 8, 16) to the fine
  // one by 11.8 (Im) and 12.7 (Re) at its worst root (measured), as O(h^6) predicts (1.5^6 =
  // 11.4): the difference is the FE's error, converging onto holzer's roots.
  for (size_t i = 0; i < fine.ratio.size(); ++i) {
    EXPECT_GT(fine.ratio[i], 3.5) << "root " << i;
    EXPECT_LT(fine.ratio[i], 17.0) << "root " << i;
  }
  EXPECT_GT(b.max_im / a.max_im, 6.0);
  EXPECT_GT(b.max_re / a.max_re, 6.0);
  // Holzer against the fine reference, measured: Im within 7.1e-8 of Im s, Re within 1.8e-7
  // of |Re s| (both at the 13th root, 27.5 rad/s; below 4e-9 for the first 7 roots), node
  // shapes within 4.4e-7 (the 11th); the finest mesh alone is 9e-5 off at the 13th.
  EXPECT_LT(a.max_im, 2.5e-7);
  EXPECT_LT(a.max_re, 5e-7);
  EXPECT_LT(a.max_shape, 1.5e-6);
  // Non-classical: the modes are complex (the FE shapes' imaginary parts up to 0.37 of their
  // peak, measured; 0 for classical damping), and holzer's MAC with the undamped modes drops to
  // 0.738 (measured, root 1).
  double complexity = 0.0, mac = 1.0;
  for (size_t i = 0; i < fine.shapes.size(); ++i) {
    complexity = std::max(complexity, Complexity(fine.shapes[i]));
    mac = std::min(mac, r.roots[a.holzer[i]].mac_undamped);
  }
  std::printf("frame: complexity %.3f, MAC %.3f\n", complexity, mac);
  EXPECT_GT(complexity, 0.1);
  EXPECT_LT(mac, 0.8);
}

TEST(DampedFe, BeamWithADashpotIsTheConvergedFiniteElementModel) {
  const Network<double> net = BeamWithDashpot();
  const DampedRoots r = DampedNetworkRoots(net, DefaultDampedRegion(60.0));
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  EXPECT_EQ(r.count, r.found);
  // Bending alone: the cubic elements' orders 4 and 6 extrapolated (residual O(h^8)).
  const FeReference fine = ExtrapolatedFe(net, r.region, {4, 8, 16}, 4.0, 6.0, true);
  const FeReference coarse = ExtrapolatedFe(net, r.region, {2, 4, 8}, 4.0, 6.0, false);
  const Agreement a = Compare(r, fine), b = Compare(r, coarse);
  ASSERT_EQ(fine.roots.size(), 8u);
  ASSERT_EQ(coarse.roots.size(), fine.roots.size());
  Print("beam", r, fine, a, b);
  EXPECT_EQ(fine.real, 0);
  EXPECT_EQ(r.count, 2 * static_cast<int>(fine.roots.size()));
  EXPECT_EQ(r.roots.size(), fine.roots.size());
  for (size_t i = 0; i < a.holzer.size(); ++i) EXPECT_EQ(a.holzer[i], i) << "root " << i;
  // The FE converges at order 4: mesh ratios 14.4 .. 16.0 (measured; 16 asymptotically), and
  // the extrapolated roots gain 1190 (Im) and 1700 (Re) at the worst root from the set (2, 4, 8)
  // to (4, 8, 16) (measured; 2^8 = 256 for O(h^8), more since 2 elements are pre-asymptotic).
  for (size_t i = 0; i < fine.ratio.size(); ++i) {
    EXPECT_GT(fine.ratio[i], 13.0) << "root " << i;
    EXPECT_LT(fine.ratio[i], 17.0) << "root " << i;
  }
  EXPECT_GT(b.max_im / a.max_im, 100.0);
  EXPECT_GT(b.max_re / a.max_re, 100.0);
  // Holzer against the fine reference, measured: Im within 4.3e-8 of Im s, Re within 1.3e-7 of
  // |Re s| (the 8th root, 51.4 rad/s; below 1e-11 for the first two), node shapes within 9.9e-7
  // (the 7th and 8th); the finest mesh alone is 3.5e-5 off at the 8th.
  EXPECT_LT(a.max_im, 1.5e-7);
  EXPECT_LT(a.max_re, 4e-7);
  EXPECT_LT(a.max_shape, 3e-6);
  // Non-classical (a point dashpot and damping on one member only): FE shape imaginary parts up
  // to 0.128 of the peak (measured), holzer's MAC with the undamped modes down to 0.997.
  double complexity = 0.0;
  for (const Eigen::MatrixXcd& x : fine.shapes) complexity = std::max(complexity, Complexity(x));
  std::printf("beam: complexity %.3f\n", complexity);
  EXPECT_GT(complexity, 0.03);
}

}  // namespace
}  // namespace holzer
