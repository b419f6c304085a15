#include "core/network/network_modes.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <tuple>

#include "core/network/network_assembly.hpp"
#include "core/network/network_response.hpp"
#include "core/quadrature.hpp"

namespace holzer {

const char* ToString(ModeKind kind) {
  switch (kind) {
    case ModeKind::kBendingX:
      return "bending-x";
    case ModeKind::kBendingY:
      return "bending-y";
    case ModeKind::kTorsion:
      return "torsion";
    case ModeKind::kAxial:
      return "axial";
    case ModeKind::kCoupled:
      return "coupled";
    case ModeKind::kRigid:
      return "rigid";
  }
  return "?";
}

std::array<Eigen::MatrixXd, 4> MotionStrainEnergies(const Network<double>& structure,
                                                    const NetworkDofMap& dofs, double omega,
                                                    const Eigen::MatrixXd& U) {
  const int r = static_cast<int>(U.cols());
  std::array<Eigen::MatrixXd, 4> S;
  for (auto& s : S) s = Eigen::MatrixXd::Zero(r, r);
  const Dual w = MakeVariable(omega, 1, 0);
  auto c = [](double v) { return MakeConstant(v, 1); };
  for (size_t m = 0; m < structure.members.size(); ++m) {
    const MemberGeometry<double> g = Geometry(structure, static_cast<int>(m));
    const Matrix12<double> Tm = MemberTransformation(structure, static_cast<int>(m), g);
    std::vector<Vector12<double>> d(r);
    for (int i = 0; i < r; ++i)
      d[i] = Tm * MemberNodeDisplacements(structure, dofs, static_cast<int>(m), U.col(i));
    // Every property (foundations and appendages included) as a constant of one direction.
    const Section<Dual> s1 = MapSection<Dual>(structure.members[m].section, c);
    const MotionSet solved = SolvedMotions(structure, Tm);
    for (int p = 0; p < kMemberMotions; ++p) {
      if (!solved[p]) continue;
      const auto motion = static_cast<MemberMotion>(p);
      const Matrix4<Dual> K = MotionDynamicStiffness(s1, c(g.L), w, motion);
      Matrix4<double> E;
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
          E(a, b) = 0.5 * K(a, b).value() -
                    0.25 * omega * (K(a, b).derivatives().size() ? K(a, b).derivatives()(0) : 0.0);
      for (int i = 0; i < r; ++i) {
        const Vector4<double> di = MotionDisplacements(motion, d[i]);
        for (int j = 0; j < r; ++j) S[p](i, j) += di.dot(E * MotionDisplacements(motion, d[j]));
      }
    }
  }
  return S;
}

Eigen::MatrixXd GeneralisedMass(const Network<double>& structure, const NetworkDofMap& dofs,
                                double omega, const Eigen::MatrixXd& U) {
  const Network<Dual> seeded = SeedParameters(structure, {}, 1);
  const auto Q = NetworkBilinearForms(seeded, dofs, MakeVariable(omega, 1, 0), U);
  Eigen::MatrixXd B(U.cols(), U.cols());
  for (int i = 0; i < B.rows(); ++i)
    for (int j = 0; j < B.cols(); ++j) {
      const auto& d = Q(i, j).derivatives();
      B(i, j) = -(d.size() ? d(0) : 0.0) / (2.0 * omega);
    }
  return B;
}

namespace {

/// The modes of one root of multiplicity r at omega (omega_eval: where K is evaluated; for
/// the rigid modes a frequency far below every elastic one).
std::vector<NetworkMode> RootModes(NetworkOperator& op, double omega, double omega_eval, int r,
                                   bool rigid, double* residual) {
  // Rigid modes: their exact geometric basis (inverse iteration at a frequency far below every
  // elastic one would divide by eigenvalues -omega^2 m that are below the rounding of K).
  Eigen::MatrixXd U;
  if (rigid) {
    const NetworkOperator::Structure& s = op.StructureAt(omega_eval);
    U = NetworkRigidMotions(s.net, s.dofs);
    *residual = 0.0;
  } else {
    U = op.NullSpace(omega_eval, r, residual);
  }
  const NetworkOperator::Structure& s = op.StructureAt(omega_eval);
  if (!U.allFinite()) {
    // No null space found (*residual is infinite, the status says so): NaN shapes.
    std::vector<NetworkMode> failed(r);
    for (NetworkMode& mode : failed) {
      mode.omega = omega;
      mode.multiplicity = r;
      mode.u = Eigen::VectorXd::Constant(s.dofs.n_dofs, std::nan(""));
      mode.counts = s.counts;
      mode.node_displacements =
          Eigen::MatrixXd::Constant(op.network().nodes.size(), 6, std::nan(""));
    }
    return failed;
  }
  const Eigen::MatrixXd B = -op.FrequencySlopes(omega_eval, U) / (2.0 * omega_eval);
  const std::array<Eigen::MatrixXd, 4> S = MotionStrainEnergies(s.net, s.dofs, omega_eval, U);
  // A basis of the subspace that diagonalises a weighted sum of the motions' energies
  // (distinct weights) with respect to the generalised mass: where the subspace holds pure
  // motions (bending in x and in y of a symmetric member), each basis vector is one of them.
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(r, r);
  for (int p = 0; p < 4; ++p) C += double(p + 1) * S[p];
  Eigen::MatrixXd X;
  if (r == 1) {
    X = Eigen::MatrixXd::Constant(1, 1, 1.0 / std::sqrt(std::abs(B(0, 0))));
  } else {
    // B = L L^T; the eigenvectors Y of L^-1 C L^-T are orthonormal, so X = L^-T Y is
    // B-orthonormal (also where C's eigenvalues coincide).
    const Eigen::LLT<Eigen::MatrixXd> llt(0.5 * (B + B.transpose()));
    const Eigen::MatrixXd Linv = llt.matrixL().solve(Eigen::MatrixXd::Identity(r, r));
    const Eigen::MatrixXd Cs = Linv * C * Linv.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (Cs + Cs.transpose()));
    X = Linv.transpose() * eig.eigenvectors();
  }
  std::vector<NetworkMode> modes;
  const Network<double>& net = op.network();
  for (int k = 0; k < r; ++k) {
    NetworkMode mode;
    mode.omega = omega;
    mode.multiplicity = r;
    mode.u = U * X.col(k);
    // A sign convention: the largest entry positive.
    Eigen::Index imax;
    mode.u.cwiseAbs().maxCoeff(&imax);
    if (mode.u(imax) < 0.0) mode.u = -mode.u;
    mode.counts = s.counts;
    mode.node_displacements.resize(net.nodes.size(), 6);
    for (size_t n = 0; n < net.nodes.size(); ++n)
      mode.node_displacements.row(n) =
          NodeDisplacements(s.dofs, static_cast<int>(n), mode.u).transpose();
    double total = 0.0;
    std::array<double, 4> e{};
    for (int p = 0; p < 4; ++p) {
      const Eigen::VectorXd x = X.col(k);
      e[p] = std::max(0.0, x.dot(S[p] * x));
      total += e[p];
    }
    mode.kind = ModeKind::kCoupled;
    if (rigid || !(total > 0.0)) {
      mode.kind = ModeKind::kRigid;
    } else {
      for (int p = 0; p < 4; ++p) {
        mode.energy_share[p] = e[p] / total;
        if (mode.energy_share[p] >= kDominantEnergyShare) {
          const ModeKind kinds[] = {ModeKind::kBendingX, ModeKind::kBendingY, ModeKind::kTorsion,
                                    ModeKind::kAxial};
          mode.kind = kinds[p];
        }
      }
    }
    if (rigid) mode.energy_share.fill(0.0);
    modes.push_back(std::move(mode));
  }
  return modes;
}

}  // namespace

NetworkModes ComputeNetworkModes(NetworkOperator& op, const FrequencyRequest& request) {
  NetworkModes out;
  out.frequencies = NetworkNaturalFrequencies(op, request);
  out.status = out.frequencies.status;
  out.message = out.frequencies.message;
  out.parts = op.Parts();
  out.note = NetworkTopologyNote(op.network(), out.parts);
  const FrequencyResult& f = out.frequencies;
  const double w_low = 1e-6 * NetworkCharacteristicFrequency(op.network());
  double worst = 0.0;
  for (size_t i = 0; i < f.omega.size();) {
    const int r = std::max(1, f.multiplicity[i]);
    const bool rigid = f.omega[i] == 0.0;
    double residual = 0.0;
    std::vector<NetworkMode> modes =
        RootModes(op, f.omega[i], rigid ? w_low : f.omega[i], r, rigid, &residual);
    worst = std::max(worst, rigid ? 0.0 : residual);
    for (int k = 0; k < r && i + k < f.omega.size(); ++k) out.modes.push_back(modes[k]);
    i += r;
  }
  // A null vector must make K u vanish to rounding (a root and its shape agree).
  if (worst > 1e-8 && out.status == ComputationStatus::kSuccess) {
    out.status = ComputationStatus::kNumericalIssue;
    out.message = "a mode shape leaves a relative residual |K u| / max|K| of " +
                  std::to_string(worst) + " (expected below 1e-8)";
  }
  return out;
}

NetworkMode NetworkModeAt(NetworkOperator& op, double omega, double* relative_residual) {
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw std::invalid_argument("network '" + op.network().name + "': a mode at omega = " +
                                std::to_string(omega) + ", expected a root omega > 0 (rad/s)");
  double residual = 0.0;
  const NetworkMode mode = RootModes(op, omega, omega, 1, false, &residual).front();
  if (relative_residual != nullptr) *relative_residual = residual;
  return mode;
}

NetworkModes ComputeNetworkModes(const Network<double>& net, const FrequencyRequest& request) {
  NetworkOperator op(net);
  return ComputeNetworkModes(op, request);
}

ModePointPiece LocateModePoint(const Network<double>& net, const std::vector<int>& counts,
                               const NetworkMemberPoint& point) {
  if (point.member < 0)
    throw std::invalid_argument("network '" + net.name +
                                "': a mode at a point on a tail (a network with tails has no "
                                "modes)");
  CheckMemberPoint(net, point);
  // The member's pieces are consecutive and equal (SubdivideNetwork).
  ModePointPiece out;
  out.piece = 0;
  for (int i = 0; i < point.member; ++i) out.piece += std::max(1, counts[i]);
  const int n = std::max(1, counts[point.member]);
  out.h = Geometry(net, point.member).L / n;
  const double s = std::max(0.0, point.s);
  out.k = std::min(n - 1, static_cast<int>(std::floor(s / out.h)));
  out.piece += out.k;
  out.z = std::clamp(s - out.k * out.h, 0.0, out.h);
  return out;
}

Eigen::MatrixXd NetworkModeAtPoints(const Network<double>& net, const NetworkMode& mode,
                                    const std::vector<NetworkMemberPoint>& points) {
  const Network<double> structure = SubdivideNetwork(net, mode.counts);
  const NetworkDofMap dofs = NumberNetworkDofs(structure);
  Eigen::MatrixXd out(points.size(), 12);
  for (size_t p = 0; p < points.size(); ++p) {
    const ModePointPiece at = LocateModePoint(net, mode.counts, points[p]);
    Vector6<double> u, R;
    StructurePointState(structure, dofs, at.piece, mode.omega, mode.u,
                        Vector3<double>(Vector3<double>::Zero()), at.z, &u, &R);
    out.row(p) << u.transpose(), R.transpose();
  }
  return out;
}

Eigen::Vector3d UnitDirection(const Eigen::Vector3d& direction, const std::string& where) {
  const double norm = direction.norm();
  if (!(norm > 0.0) || !std::isfinite(norm))
    throw std::invalid_argument(where + ": a sensor direction (" + std::to_string(direction(0)) +
                                ", " + std::to_string(direction(1)) + ", " +
                                std::to_string(direction(2)) +
                                "), expected a nonzero finite vector");
  return direction / norm;
}

SensorModes<double> NetworkSensorModes(const Network<double>& net,
                                       const std::vector<NetworkMode>& modes,
                                       const NetworkMemberPoint& point,
                                       const Eigen::Vector3d& direction) {
  const Eigen::Vector3d e = UnitDirection(direction, "network '" + net.name + "'");
  SensorModes<double> out;
  for (const NetworkMode& mode : modes) {
    out.omega.push_back(mode.omega);
    out.shape.push_back(
        e.dot(NetworkModeAtPoints(net, mode, {point}).row(0).head<3>().transpose()));
  }
  return out;
}

}  // namespace holzer

namespace holzer {

namespace {

/// Rigid motion k of the whole network at position p (global): 0..2 the unit translation along
/// axis k, 3..5 the unit rotation about axis k - 3 through `about` (displacement, rotation).
Eigen::Matrix<double, 6, 1> RigidMotion(int k, const Eigen::Vector3d& p,
                                        const Eigen::Vector3d& about) {
  Eigen::Matrix<double, 6, 1> r = Eigen::Matrix<double, 6, 1>::Zero();
  const Eigen::Vector3d e = Eigen::Vector3d::Unit(k % 3);
  if (k < 3) {
    r.head<3>() = e;
  } else {
    r.head<3>() = e.cross(p - about);
    r.tail<3>() = e;
  }
  return r;
}

/// Sum over the members of `structure`, each split into n Gauss intervals, of the Gauss points'
/// f(member, geometry, z, position), times the weight and length.
template <class F>
void AlongMembers(const Network<double>& structure, const std::function<int(int)>& intervals,
                  F&& f) {
  for (size_t m = 0; m < structure.members.size(); ++m) {
    const Section<double>& s = structure.members[m].section;
    if (s.omega_a != 0.0 || s.omega_t != 0.0)
      throw std::invalid_argument("network '" + structure.name + "': member '" +
                                  structure.members[m].name +
                                  "' carries an appendage, whose mass depends on omega: no "
                                  "participation factors or rigid masses for it");
    const MemberGeometry<double> g = Geometry(structure, static_cast<int>(m));
    const int n = intervals(static_cast<int>(m));
    for (int j = 0; j < n; ++j)
      for (int q = 0; q < kGaussPoints; ++q) {
        const double z = g.L * ((j + 0.5 * (1.0 + kGaussX[q])) / n);
        const Eigen::Vector3d p = g.end_a + (g.end_b - g.end_a) * (z / g.L);
        f(static_cast<int>(m), g, z, p, (0.5 * kGaussW[q] / n) * g.L);
      }
  }
}

Vector6<double> Local(const MemberGeometry<double>& g, const Eigen::Matrix<double, 6, 1>& r) {
  Vector6<double> out;
  out << g.R * r.head<3>(), g.R * r.tail<3>();
  return out;
}

}  // namespace

int ModalQuadratureIntervals(const Section<double>& s, double L, double omega) {
  double x = 0.0;
  for (const auto& [S, mu, k] :
       {std::make_tuple(s.EA, s.m, s.kz), std::make_tuple(s.GJ, s.Ip, s.krz)})
    if (S > 0.0) x = std::max(x, std::sqrt(std::abs(RodFrequencyParameter(S, mu, k, L, omega))));
  return std::max(1, static_cast<int>(std::ceil(x / 2.5)));
}

Eigen::Matrix<double, 6, 1> NetworkParticipationFactors(const Network<double>& net,
                                                        const NetworkMode& mode,
                                                        const Eigen::Vector3d& about) {
  const Network<double> structure = SubdivideNetwork(net, mode.counts);
  const NetworkDofMap dofs = NumberNetworkDofs(structure);
  Eigen::Matrix<double, 6, 1> gamma = Eigen::Matrix<double, 6, 1>::Zero();
  std::vector<Vector12<double>> ends(structure.members.size());
  std::vector<MotionSet> motions(structure.members.size());
  for (size_t m = 0; m < structure.members.size(); ++m) {
    const int i = static_cast<int>(m);
    const Matrix12<double> Tm = MemberTransformation(structure, i, Geometry(structure, i));
    motions[m] = SolvedMotions(structure, Tm);
    ends[m] = Tm * MemberNodeDisplacements(structure, dofs, i, mode.u);
  }
  const auto intervals = [&](int m) {
    return ModalQuadratureIntervals(structure.members[m].section, Geometry(structure, m).L,
                                    mode.omega);
  };
  AlongMembers(structure, intervals,
               [&](int m, const MemberGeometry<double>& g, double z, const Eigen::Vector3d& p,
                   double weight) {
                 const Section<double>& s = structure.members[m].section;
                 Vector6<double> w, resultant;
                 PieceStateAt(s, g.L, mode.omega, motions[m], ends[m],
                              Vector3<double>(Vector3<double>::Zero()), z, &w, &resultant);
                 for (int k = 0; k < 6; ++k)
                   gamma(k) +=
                       weight * SectionMassDensity(s, w, Local(g, RigidMotion(k, p, about)));
               });
  for (const NetworkBody<double>& b : structure.bodies) {
    const Vector6<double> x = NodeDisplacements(dofs, b.node, mode.u);
    const Matrix6<double> M = BodyMassMatrix(b);
    for (int k = 0; k < 6; ++k)
      gamma(k) += x.dot(M * RigidMotion(k, structure.nodes[b.node].x, about));
  }
  return gamma;
}

Eigen::Matrix<double, 6, 1> NetworkRigidMasses(const Network<double>& net,
                                               const Eigen::Vector3d& about) {
  Eigen::Matrix<double, 6, 1> mass = Eigen::Matrix<double, 6, 1>::Zero();
  AlongMembers(
      net, [](int) { return 1; },
      [&](int m, const MemberGeometry<double>& g, double, const Eigen::Vector3d& p, double weight) {
        for (int k = 0; k < 6; ++k) {
          const Vector6<double> r = Local(g, RigidMotion(k, p, about));
          mass(k) += weight * SectionMassDensity(net.members[m].section, r, r);
        }
      });
  for (const NetworkBody<double>& b : net.bodies) {
    const Matrix6<double> M = BodyMassMatrix(b);
    for (int k = 0; k < 6; ++k) {
      const Eigen::Matrix<double, 6, 1> r = RigidMotion(k, net.nodes[b.node].x, about);
      mass(k) += r.dot(M * r);
    }
  }
  return mass;
}

}  // namespace holzer
