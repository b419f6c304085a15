#include "ad/network_gradients.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "core/network/network_assembly.hpp"
#include "core/network/network_response.hpp"
#include "core/quadrature.hpp"

namespace holzer {

namespace {

template <class Values>
bool Varies(const Values& values) {
  return std::any_of(values.begin(), values.end(), [](const Dual& v) { return !IsConstant(v); });
}

/// Per member of a seeded network: whether its K carries a derivative (its section, length,
/// frame or offsets; a member that a parameter only moves rigidly keeps its K). Its pieces
/// share the answer.
std::vector<bool> MembersWithDerivatives(const Network<Dual>& net) {
  std::vector<bool> out(net.members.size());
  for (size_t i = 0; i < net.members.size(); ++i) {
    const MemberGeometry<Dual> g = Geometry(net, static_cast<int>(i));
    Matrix12<double> T;
    out[i] = !IsConstant(g.L) || !ValueTransformation(net, static_cast<int>(i), g, &T) ||
             !IsConstantSection(net.members[i].section);
  }
  return out;
}

/// The pieces (of the members marked in `active`, counts per member as SubdivideNetwork),
/// bodies and springs of a subdivided seeded network that carry a derivative, every node kept
/// (a DOF map of the network is one of the part).
Network<Dual> ActivePart(const Network<Dual>& pieces, const std::vector<bool>& active,
                         const std::vector<int>& counts) {
  Network<Dual> out = WithoutMembers(pieces);
  out.bodies.clear();
  out.springs.clear();
  for (size_t i = 0, piece = 0; i < active.size(); ++i)
    for (int k = 0; k < std::max(1, counts[i]); ++k, ++piece)
      if (active[i]) out.members.push_back(pieces.members[piece]);
  for (const NetworkBody<Dual>& b : pieces.bodies) {
    const std::array<Dual, 7> inertia{b.m, b.Jxx, b.Jyy, b.Jzz, b.Jxy, b.Jxz, b.Jyz};
    if (Varies(inertia) || Varies(b.c)) out.bodies.push_back(b);
  }
  for (const NetworkSpring<Dual>& sp : pieces.springs)
    if (Varies(sp.k)) out.springs.push_back(sp);
  return out;
}

}  // namespace

Eigen::MatrixXd NetworkFrequencyDerivativesSeeded(const Network<double>& net,
                                                  const Network<Dual>& seeded, int np,
                                                  const NetworkModes& modes,
                                                  std::vector<bool>* directional) {
  const int n_modes = static_cast<int>(modes.modes.size());
  Eigen::MatrixXd d_omega = Eigen::MatrixXd::Zero(n_modes, np);
  if (directional) directional->assign(n_modes, false);
  const std::vector<bool> active = MembersWithDerivatives(seeded);
  const bool all_active = std::all_of(active.begin(), active.end(), [](bool a) { return a; });
  std::vector<int> counts;
  NetworkDofMap dofs;
  Network<Dual> pieces;
  for (int i = 0; i < n_modes;) {
    const NetworkMode& first = modes.modes[i];
    const int r = std::min(std::max(1, first.multiplicity), n_modes - i);
    if (first.kind == ModeKind::kRigid || first.omega == 0.0) {
      i += r;
      continue;
    }
    if (r < first.multiplicity) {
      // The request cut a repeated root: its subspace is incomplete, so no derivative.
      d_omega.middleRows(i, r).setConstant(std::numeric_limits<double>::quiet_NaN());
      if (directional)
        for (int k = 0; k < r; ++k) (*directional)[i + k] = true;
      i += r;
      continue;
    }
    Eigen::MatrixXd U(first.u.size(), r);
    for (int k = 0; k < r; ++k) U.col(k) = modes.modes[i + k].u;
    if (first.counts != counts) {  // roots on one discretisation share its structure
      counts = first.counts;
      dofs = NumberNetworkDofs(SubdivideNetwork(net, counts));
      pieces = SubdivideNetwork(seeded, counts);
      // Where every member carries a derivative (a few members, all seeded) the whole network.
      if (!all_active) pieces = ActivePart(pieces, active, counts);
    }
    // U^T K_p U from the members, bodies and springs whose K carries a derivative (the others
    // add none), omega held; -U^T K_omega U = 2 omega U^T M U = 2 omega I at unit generalised
    // mass.
    const auto Q = NetworkBilinearForms(pieces, dofs, MakeConstant(first.omega, np + 1), U);
    auto derivative = [&](int a, int b, int direction) {
      const auto& d = Q(a, b).derivatives();
      return d.size() ? d(direction) : 0.0;
    };
    const Eigen::MatrixXd B = 2.0 * first.omega * Eigen::MatrixXd::Identity(r, r);
    for (int p = 0; p < np; ++p) {
      Eigen::MatrixXd A(r, r);
      for (int a = 0; a < r; ++a)
        for (int b = 0; b < r; ++b) A(a, b) = derivative(a, b, p);
      if (r == 1) {
        d_omega(i, p) = A(0, 0) / B(0, 0);
        continue;
      }
      // Repeated root: its directional derivatives, the eigenvalues of A x = lambda B x.
      Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(
          0.5 * (A + A.transpose()), 0.5 * (B + B.transpose()), Eigen::EigenvaluesOnly);
      for (int k = 0; k < r; ++k) d_omega(i + k, p) = eig.eigenvalues()(k);
    }
    if (directional)
      for (int k = 0; k < r; ++k) (*directional)[i + k] = r > 1;
    i += r;
  }
  return d_omega;
}

NetworkFrequencyGradients NetworkFrequencyDerivatives(const Network<double>& net,
                                                      const NetworkModes& modes,
                                                      const std::vector<std::string>& names,
                                                      const NetworkSeeder& seed) {
  const NetworkSeeder seeder = CheckedSeeder(net, seed, names);
  NetworkFrequencyGradients out;
  out.names = names;
  const int n_modes = static_cast<int>(modes.modes.size());
  out.d_omega = Eigen::MatrixXd::Zero(n_modes, static_cast<int>(names.size()));
  out.directional.assign(n_modes, false);
  for (int i = 0; i < n_modes; ++i)
    out.directional[i] = modes.modes[i].multiplicity > 1 && modes.modes[i].kind != ModeKind::kRigid;
  // One Dual pass per root and chunk of parameters; np + 1 directions, the last unused.
  const int chunk = kMaxDerivatives - 1;
  for (size_t c0 = 0; c0 < names.size(); c0 += chunk) {
    const std::vector<std::string> part(names.begin() + c0,
                                        names.begin() + std::min(names.size(), c0 + chunk));
    const int np = static_cast<int>(part.size());
    out.d_omega.middleCols(c0, np) = NetworkFrequencyDerivativesSeeded(net, seeder(part, np + 1, 0),
                                                                       np, modes, &out.directional);
  }
  return out;
}

template <class T, class Vector>
T NetworkKineticMass(const Network<T>& structure, const NetworkDofMap& dofs, const T& omega,
                     const Vector& u) {
  using std::sqrt;
  const T zero = omega * 0.0;
  T mass = zero;
  for (size_t m = 0; m < structure.members.size(); ++m) {
    const int piece = static_cast<int>(m);
    const Section<T>& s = structure.members[m].section;
    if (Value(s.omega_a) != 0.0 || Value(s.omega_t) != 0.0)
      throw std::invalid_argument("network '" + structure.name + "': member '" +
                                  structure.members[m].name +
                                  "' carries an appendage, whose mass depends on omega: mode "
                                  "shape derivatives are not provided for it");
    const MemberGeometry<T> g = Geometry(structure, piece);
    const Matrix12<T> Tm = MemberTransformation(structure, piece, g);
    const MotionSet motions = SolvedMotions(structure, Tm);
    Vector12<T> nodal;
    nodal << NodeDisplacements(dofs, structure.members[m].node_a, u),
        NodeDisplacements(dofs, structure.members[m].node_b, u);
    MakeCoherent(nodal, zero);
    const Vector12<T> d = Tm * nodal;
    const int n = ModalQuadratureIntervals(
        MapSection<double>(s, [](const T& v) { return Value(v); }), Value(g.L), Value(omega));
    const Vector3<T> no_load(zero, zero, zero);
    for (int j = 0; j < n; ++j)
      for (int q = 0; q < kGaussPoints; ++q) {
        const T z = g.L * ((j + 0.5 * (1.0 + kGaussX[q])) / n);
        Vector6<T> w, R;
        PieceStateAt(s, g.L, omega, motions, d, no_load, z, &w, &R);
        mass += (0.5 * kGaussW[q] / n) * g.L * SectionMassDensity(s, w, w);
      }
  }
  for (const NetworkBody<T>& b : structure.bodies) {
    Vector6<T> x = NodeDisplacements(dofs, b.node, u);
    MakeCoherent(x, zero);
    mass += x.dot(BodyMassMatrix(b) * x);
  }
  return mass;
}

template double NetworkKineticMass(const Network<double>&, const NetworkDofMap&, const double&,
                                   const Eigen::VectorXd&);
template Dual NetworkKineticMass(const Network<Dual>&, const NetworkDofMap&, const Dual&,
                                 const Eigen::Matrix<Dual, Eigen::Dynamic, 1>&);

NetworkModePointGradients NetworkModePointDerivatives(const Network<double>& net,
                                                      const NetworkMode& mode,
                                                      const std::vector<NetworkMemberPoint>& points,
                                                      const std::vector<std::string>& names,
                                                      const NetworkSeeder& seed) {
  const NetworkSeeder seeder = CheckedSeeder(net, seed, names);
  NetworkModePointGradients out;
  out.names = names;
  out.omega = mode.omega;
  const int n_names = static_cast<int>(names.size()), n_points = static_cast<int>(points.size());
  out.d_omega = Eigen::RowVectorXd::Zero(n_names);
  out.values = NetworkModeAtPoints(net, mode, points);
  out.d_values.assign(n_points, Eigen::MatrixXd::Zero(12, n_names));
  if (mode.kind == ModeKind::kRigid || !(mode.omega > 0.0) || mode.multiplicity != 1) {
    out.status = ComputationStatus::kNumericalIssue;
    out.message = "network '" + net.name + "': the mode at " + std::to_string(mode.omega) +
                  " rad/s is " + (mode.multiplicity != 1 ? "repeated" : "a rigid-body mode") +
                  ": its shape has no unique derivative (only the subspace does)";
    return out;
  }
  const Network<double> structure = SubdivideNetwork(net, mode.counts);
  const NetworkDofMap dofs = NumberNetworkDofs(structure);
  const int n = dofs.n_dofs;
  const Eigen::VectorXd& u = mode.u;
  out.generalised_mass = NetworkKineticMass(structure, dofs, mode.omega, u);
  NetworkOperator op(net);
  const Eigen::SparseMatrix<double>& K = op.AssembleAt(mode.omega, mode.counts);
  const int chunk = kMaxDerivatives - 1;  // the last direction is omega
  for (int c0 = 0; c0 == 0 || c0 < n_names; c0 += chunk) {
    const int np = std::min(n_names, c0 + chunk) - c0, width = np + 1;
    const std::vector<std::string> part(names.begin() + c0, names.begin() + c0 + np);
    const Network<Dual> pieces = SubdivideNetwork(seeder(part, width, 0), mode.counts);
    const Dual omega_d = MakeVariable(mode.omega, width, np);
    // K_p u (columns 0..np-1) and K_omega u (column np).
    const Eigen::MatrixXd dKu =
        DerivativeColumns(NetworkStiffnessTimes(pieces, dofs, omega_d, u), width);
    const Eigen::VectorXd Ku_omega = dKu.col(np), Mu = -Ku_omega / (2.0 * mode.omega);
    const Eigen::RowVectorXd d_omega = -(u.transpose() * dKu.leftCols(np)) / u.dot(Ku_omega);
    out.d_omega.segment(c0, np) = d_omega;
    // Nelson: the bordered matrix [K, M u; (M u)^T, 0] is regular at a simple root.
    std::vector<Eigen::Triplet<double>> t;
    for (int k = 0; k < K.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(K, k); it; ++it)
        t.emplace_back(it.row(), it.col(), it.value());
    for (int i = 0; i < n; ++i)
      if (Mu(i) != 0.0) t.emplace_back(i, n, Mu(i)), t.emplace_back(n, i, Mu(i));
    Eigen::SparseMatrix<double> B(n + 1, n + 1);
    B.setFromTriplets(t.begin(), t.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu(B);
    if (lu.info() != Eigen::Success) {
      out.status = ComputationStatus::kNumericalIssue;
      out.message = "network '" + net.name + "': the bordered matrix of the mode at " +
                    std::to_string(mode.omega) + " rad/s is singular (a repeated root?)";
      return out;
    }
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n + 1, width);
    for (int k = 0; k < np; ++k) rhs.col(k).head(n) = -(dKu.col(k) + Ku_omega * d_omega(k));
    const Eigen::MatrixXd du = lu.solve(rhs).topRows(n);  // column np (omega) stays 0
    if (!du.allFinite()) {
      out.status = ComputationStatus::kNumericalIssue;
      out.message = "network '" + net.name + "': the shape derivative at " +
                    std::to_string(mode.omega) + " rad/s is not finite";
      return out;
    }
    // omega moves with p: a dual omega carrying omega' (and none of its own direction).
    DualVector w_dir = DualVector::Zero(width);
    w_dir.head(np) = d_omega.transpose();
    const Dual omega_p(mode.omega, w_dir);
    const Eigen::Matrix<Dual, Eigen::Dynamic, 1> u_d = [&] {
      Eigen::Matrix<Dual, Eigen::Dynamic, 1> v(n);
      for (int i = 0; i < n; ++i) v(i) = Dual(u(i), DualVector(du.row(i).transpose()));
      return v;
    }();
    const Dual mass = NetworkKineticMass(pieces, dofs, omega_p, u_d);
    using std::sqrt;
    const Dual scale = 1.0 / sqrt(mass);
    for (int p = 0; p < n_points; ++p) {
      const ModePointPiece at = LocateModePoint(net, mode.counts, points[p]);
      // The point stays at s from the member's end a while the pieces' length L / n moves;
      // a point at end b moves with it.
      const Dual piece_length = Geometry(pieces, at.piece).L;
      const bool end_b = AtMemberEndB(net, points[p]);
      const Dual z =
          end_b ? piece_length : MakeConstant(at.z, width) + double(at.k) * (at.h - piece_length);
      Vector6<Dual> w, R;
      StructurePointState(pieces, dofs, at.piece, omega_p, u_d,
                          Vector3<Dual>(omega_p * 0.0, omega_p * 0.0, omega_p * 0.0), z, &w, &R);
      for (int i = 0; i < 12; ++i) {
        const Dual y = (i < 6 ? w(i) : R(i - 6)) * scale;
        if (y.derivatives().size() == width)
          out.d_values[p].block(i, c0, 1, np) = y.derivatives().head(np).transpose();
      }
    }
  }
  return out;
}

SensorModes<Dual> NetworkSensorModesWithDerivatives(const Network<double>& net,
                                                    const std::vector<NetworkMode>& modes,
                                                    const NetworkMemberPoint& point,
                                                    const Eigen::Vector3d& direction,
                                                    const std::vector<std::string>& names,
                                                    const NetworkSeeder& seed) {
  const int n = static_cast<int>(names.size());
  if (n > kMaxDerivatives)
    throw std::invalid_argument("NetworkSensorModesWithDerivatives: expected at most " +
                                std::to_string(kMaxDerivatives) + " parameters, got " +
                                std::to_string(n));
  const Eigen::Vector3d e = UnitDirection(direction, "network '" + net.name + "'");
  SensorModes<Dual> out;
  for (const NetworkMode& mode : modes) {
    const NetworkModePointGradients g =
        NetworkModePointDerivatives(net, mode, {point}, names, seed);
    if (g.status != ComputationStatus::kSuccess) throw std::runtime_error(g.message);
    const Eigen::RowVectorXd d_shape = e.transpose() * g.d_values[0].topRows(3);
    out.omega.push_back(Dual(mode.omega, DualVector(g.d_omega.transpose())));
    out.shape.push_back(
        Dual(e.dot(g.values.row(0).head<3>().transpose()), DualVector(d_shape.transpose())));
  }
  return out;
}

}  // namespace holzer
