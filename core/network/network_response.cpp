#include "core/network/network_response.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/network/network_assembly.hpp"
#include "core/network/network_tails.hpp"

namespace holzer {

Eigen::VectorXd NetworkLoadVector(const Network<double>& structure, const NetworkDofMap& dofs,
                                  const std::vector<NodeLoad>& loads) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs.n_dofs);
  for (const NodeLoad& load : loads) {
    if (load.node < 0 || load.node >= static_cast<int>(structure.nodes.size()))
      throw std::invalid_argument("network '" + structure.name + "': load at node index " +
                                  std::to_string(load.node) + ", expected 0.." +
                                  std::to_string(structure.nodes.size() - 1));
    if (!load.load.allFinite())
      throw std::invalid_argument("network '" + structure.name + "': load at node '" +
                                  structure.nodes[load.node].name + "' is not finite");
    for (int k = 0; k < 6; ++k) {
      if (!structure.solved[k] && load.load(k) != 0.0)
        throw std::invalid_argument("network '" + structure.name + "': a load on " +
                                    kNodeDofNames[k] + " at node '" +
                                    structure.nodes[load.node].name +
                                    "', which the network does not solve (it is a plane network)");
      const int g = dofs.node_dof[load.node][k];
      if (g >= 0) f(g) += load.load(k);
    }
  }
  return f;
}

namespace {

/// (1 - cos x) / x^2 and sin x / x as functions of s = x^2 (s < 0: cosh and sinh of
/// sqrt(-s)), by their series near 0.
void RodParticularFactors(double s, double* c, double* sn) {
  if (std::abs(s) < 1e-3) {
    *c = 0.5 - s * (1.0 / 24.0 - s * (1.0 / 720.0 - s / 40320.0));
    *sn = 1.0 - s * (1.0 / 6.0 - s * (1.0 / 120.0 - s / 5040.0));
    return;
  }
  if (s > 0.0) {
    const double x = std::sqrt(s);
    *c = (1.0 - std::cos(x)) / s;
    *sn = std::sin(x) / x;
    return;
  }
  const double y = std::sqrt(-s);
  *c = (std::cosh(y) - 1.0) / -s;
  *sn = std::sinh(y) / y;
}

/// cos of sqrt(s) (cosh of sqrt(-s) for s < 0).
double CosOfRoot(double s) { return s >= 0.0 ? std::cos(std::sqrt(s)) : std::cosh(std::sqrt(-s)); }

/// sin(sqrt(s)) / sqrt(s) (sinh for s < 0), 1 at s = 0.
double SincOfRoot(double s) {
  double c, sn;
  RodParticularFactors(s, &c, &sn);
  return sn;
}

/// A rod's (u, S u') at z in [0, L] from its end displacements (u_a, u_b) and a uniform load q
/// along it: S u'' + (mu omega^2 - k) u = -q (own derivation: u = u_a sin(x (1 - zeta)) / sin x +
/// u_b sin(x zeta) / sin x, zeta = z / L, x^2 = RodFrequencyParameter, written with
/// sin(x y) / sin x = y SincOfRoot(x^2 y^2) / SincOfRoot(x^2); the particular solution of zero
/// state at z = 0 is u_p = -(q z^2 / S) C(x^2 zeta^2), S u_p' = -q z Sn(x^2 zeta^2), and the
/// homogeneous part takes the end displacements less u_p's).
Eigen::Vector2d RodStateAt(double S, double mu, double k, double L, double omega, double u_a,
                           double u_b, double q, double z) {
  const double s = RodFrequencyParameter(S, mu, k, L, omega), zeta = z / L;
  double c_end = 0.0, sn_end = 1.0, c_z = 0.0, sn_z = 1.0;
  if (q != 0.0) {
    RodParticularFactors(s, &c_end, &sn_end);
    RodParticularFactors(s * zeta * zeta, &c_z, &sn_z);
  }
  const double ub = u_b + (q != 0.0 ? q * L * L / S * c_end : 0.0);  // less u_p(L)
  const double den = SincOfRoot(s), a = 1.0 - zeta;
  const double u =
      (u_a * a * SincOfRoot(s * a * a) + ub * zeta * SincOfRoot(s * zeta * zeta)) / den;
  const double du = (-u_a * CosOfRoot(s * a * a) + ub * CosOfRoot(s * zeta * zeta)) / (L * den);
  if (q == 0.0) return {u, S * du};
  return {u - q * z * z / S * c_z, S * du - q * z * sn_z};
}

}  // namespace

void PieceStateAt(const Section<double>& section, double L, double omega, const MotionSet& motions,
                  const Eigen::Matrix<double, 12, 1>& d, const Eigen::Vector3d& q_local, double z,
                  Vector6<double>* u, Vector6<double>* resultant) {
  const Section<double> s = EffectiveSection(section, omega);
  u->setZero();
  resultant->setZero();
  for (const MemberMotion p : {MemberMotion::kBendingX, MemberMotion::kBendingY}) {
    if (!motions[static_cast<int>(p)]) continue;
    const BendingPlane<double> plane = PlaneOf(s, p);
    const Vector4<double> dp = MotionDisplacements(p, Vector12<double>(d));
    const double q = q_local(p == MemberMotion::kBendingX ? 0 : 1);
    Vector4<double> state;  // (w, theta, M, V)
    if (IsTimoshenko(plane.kGA)) {
      if (q != 0.0)
        throw std::invalid_argument(
            "a distributed load across a Timoshenko bending plane (kGAx, kGAy > 0) is not "
            "provided");
      state = TimoshenkoStateAt(
          TimoshenkoProperties<double>{L, plane.EI, plane.kGA, plane.m, plane.rI}, omega, dp, z);
      state(3) = -state(3);  // V = -Q
    } else {
      const BeamProperties<double> beam{L, plane.EI, plane.m, plane.k, plane.F0, plane.G};
      Vector4<double> dh = dp;
      Vector4<double> particular = Vector4<double>::Zero();
      if (q != 0.0) {
        const Vector4<double> end = AxialParticularState(beam, omega, q, L);
        dh(2) -= end(0);
        dh(3) -= end(1);
        particular = AxialParticularState(beam, omega, q, z);
      }
      state = BeamStateAt(beam, omega, dh, z) + particular;
    }
    // The part beyond the point acting on the part before: the moment EI w'' about the
    // plane's rotation axis and the force -EI w''' along w (PlanarResponseOnNetwork's rule in
    // the local frame; bending along e_y turns about -e_x).
    if (p == MemberMotion::kBendingX) {
      (*u)(0) = state(0), (*u)(4) = state(1);
      (*resultant)(0) = -state(3), (*resultant)(4) = state(2);
    } else {
      (*u)(1) = state(0), (*u)(3) = -state(1);
      (*resultant)(1) = -state(3), (*resultant)(3) = -state(2);
    }
  }
  if (motions[static_cast<int>(MemberMotion::kAxial)]) {
    const Eigen::Vector2d r = RodStateAt(s.EA, s.m, s.kz, L, omega, d(2), d(8), q_local(2), z);
    (*u)(2) = r(0), (*resultant)(2) = r(1);
  }
  if (motions[static_cast<int>(MemberMotion::kTorsion)]) {
    const Eigen::Vector2d r = RodStateAt(s.GJ, s.Ip, s.krz, L, omega, d(5), d(11), 0.0, z);
    (*u)(5) = r(0), (*resultant)(5) = r(1);
  }
}

namespace {}  // namespace

Eigen::Matrix<double, 12, 1> DistributedLoadEndForces(const Section<double>& section, double L,
                                                      double omega, const Eigen::Vector3d& q_local,
                                                      const MotionSet& motions) {
  const Section<double> s = EffectiveSection(section, omega);
  Eigen::Matrix<double, 12, 1> f = Eigen::Matrix<double, 12, 1>::Zero();
  auto scatter = [&f](MemberMotion motion, const Vector4<double>& fp) {
    const MotionDofs sel = MotionSelection(motion);
    for (int r = 0; r < sel.size; ++r) f(sel.index[r]) += sel.sign[r] * fp(r);
  };
  for (const MemberMotion motion : {MemberMotion::kBendingX, MemberMotion::kBendingY}) {
    const double q = q_local(motion == MemberMotion::kBendingX ? 0 : 1);
    if (q == 0.0 || !motions[static_cast<int>(motion)]) continue;
    const BendingPlane<double> p = PlaneOf(s, motion);
    if (IsTimoshenko(p.kGA))
      throw std::invalid_argument(
          "a distributed load across a Timoshenko bending plane (kGAx, kGAy > 0) is not "
          "provided");
    const BeamProperties<double> beam{L, p.EI, p.m, p.k, p.F0, p.G};
    // Zero state at x = 0: d_p = (0, 0, w(L), theta(L)); its end forces (V(0), -M(0), -V(L),
    // M(L)) = (0, 0, -V(L), M(L)).
    const Vector4<double> z = AxialParticularState(beam, omega, q, L);
    Vector4<double> dp, Fp;
    dp << 0.0, 0.0, z(0), z(1);
    Fp << 0.0, 0.0, -z(3), z(2);
    scatter(motion, BendingDynamicStiffness(L, p, omega) * dp - Fp);
  }
  if (q_local(2) != 0.0 && motions[static_cast<int>(MemberMotion::kAxial)]) {
    // S u'' + (m w^2 - k) u = -q: u_p(L) = -(q L^2 / S) C, S u_p'(L) = -q L Sn, end forces
    // (-S u'(0), S u'(L)) = (0, -q L Sn).
    const double q = q_local(2), x2 = RodFrequencyParameter(s.EA, s.m, s.kz, L, omega);
    double c, sn;
    RodParticularFactors(x2, &c, &sn);
    Vector4<double> dp = Vector4<double>::Zero(), Fp = Vector4<double>::Zero();
    dp(1) = -q * L * L / s.EA * c;
    Fp(1) = -q * L * sn;
    Vector4<double> fp = Vector4<double>::Zero();
    fp.head<2>() = RodDynamicStiffness(s.EA, s.m, s.kz, L, omega) * dp.head<2>() - Fp.head<2>();
    scatter(MemberMotion::kAxial, fp);
  }
  return f;
}

NetworkResponseSolver::NetworkResponseSolver(const Network<double>& net, double omega)
    : name_(net.name), omega_(omega), op_(net) {
  if (!(omega >= 0.0) || !std::isfinite(omega))
    throw std::invalid_argument("network '" + net.name + "': response at omega = " +
                                std::to_string(omega) + ", expected a finite omega >= 0 (rad/s)");
  if (omega == 0.0) {
    const int rigid = NetworkRigidBodyModeCount(net);
    if (rigid > 0)
      throw std::invalid_argument("network '" + net.name + "' has " + std::to_string(rigid) +
                                  " rigid-body modes: a static deflection needs supports (or "
                                  "foundations) that hold every rigid motion");
  }
  structure_ = op_.StructureAt(omega);
  first_piece_.assign(1, 0);
  for (size_t i = 0; i < net.members.size(); ++i) {
    first_piece_.push_back(first_piece_.back() + std::max(1, structure_.counts[i]));
    member_axes_.push_back(Geometry(net, static_cast<int>(i)).R);
  }
  const int n = structure_.dofs.n_dofs;
  if (n == 0) return;
  matrix_ = op_.AssembleAt(omega, structure_.counts);
  // The tails' end stiffnesses on their nodes' DOFs: real parts into K, imaginary apart.
  std::vector<Eigen::Triplet<double>> re, im;
  for (size_t t = 0; t < structure_.net.tails.size(); ++t) {
    const int tail = static_cast<int>(t);
    const auto [kr, ki] =
        TailGlobalStiffness(structure_.net, tail, omega, TailSolvedMotions(structure_.net, tail));
    const std::array<int, 6>& g = structure_.dofs.node_dof[structure_.net.tails[t].node];
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) {
        if (g[r] < 0 || g[c] < 0) continue;
        if (kr(r, c) != 0.0) re.emplace_back(g[r], g[c], kr(r, c));
        if (ki(r, c) != 0.0) im.emplace_back(g[r], g[c], ki(r, c));
      }
  }
  Eigen::SparseMatrix<double> tails(n, n);
  tails.setFromTriplets(re.begin(), re.end());
  matrix_ += tails;
  imag_.resize(n, n);
  imag_.setFromTriplets(im.begin(), im.end());
  radiating_ = imag_.nonZeros() > 0;
  if (!radiating_) {
    lu_.compute(matrix_);
    return;
  }
  const Eigen::SparseMatrix<std::complex<double>> K =
      matrix_.cast<std::complex<double>>() +
      std::complex<double>(0.0, 1.0) * imag_.cast<std::complex<double>>();
  complex_lu_.compute(K);
}

ComputationStatus NetworkResponseSolver::CheckResidual(double residual, bool finite,
                                                       std::string* message) const {
  if (finite && residual <= 1e-8) return ComputationStatus::kSuccess;
  char text[200];
  std::snprintf(text, sizeof(text),
                "': K(%.9g rad/s) u = f solved only to a relative residual %.3g (omega at or "
                "near a natural frequency?)",
                omega_, residual);
  *message = "network '" + name_ + text;
  return ComputationStatus::kNumericalIssue;
}

ComputationStatus NetworkResponseSolver::Solve(const Eigen::VectorXd& f, Eigen::VectorXd* x,
                                               std::string* message) const {
  *x = Eigen::VectorXd::Zero(structure_.dofs.n_dofs);
  if (structure_.dofs.n_dofs == 0) return ComputationStatus::kSuccess;
  if (radiating_)
    throw std::invalid_argument("network '" + name_ + "': at " + std::to_string(omega_) +
                                " rad/s a tail radiates, so the response is complex: a real "
                                "solve (and its derivatives) is not defined there");
  if (lu_.info() != Eigen::Success) {
    *message = "network '" + name_ + "': K(" + std::to_string(omega_) +
               " rad/s) is singular (at omega > 0: a natural frequency of the network)";
    return ComputationStatus::kNumericalIssue;
  }
  *x = lu_.solve(f);
  const double residual = (matrix_ * *x - f).norm() / (f.norm() + 1e-300);
  return CheckResidual(residual, x->allFinite(), message);
}

ComputationStatus NetworkResponseSolver::SolveComplex(const Eigen::VectorXd& f, Eigen::VectorXd* re,
                                                      Eigen::VectorXd* im,
                                                      std::string* message) const {
  *im = Eigen::VectorXd::Zero(structure_.dofs.n_dofs);
  if (!radiating_) return Solve(f, re, message);
  *re = Eigen::VectorXd::Zero(structure_.dofs.n_dofs);
  if (complex_lu_.info() != Eigen::Success) {
    *message =
        "network '" + name_ + "': the complex K(" + std::to_string(omega_) + " rad/s) is singular";
    return ComputationStatus::kNumericalIssue;
  }
  const Eigen::VectorXcd x = complex_lu_.solve(f.cast<std::complex<double>>());
  *re = x.real();
  *im = x.imag();
  const Eigen::VectorXd r_re = matrix_ * *re - imag_ * *im - f, r_im = matrix_ * *im + imag_ * *re;
  const double residual = std::sqrt(r_re.squaredNorm() + r_im.squaredNorm()) / (f.norm() + 1e-300);
  return CheckResidual(residual, re->allFinite() && im->allFinite(), message);
}

Eigen::VectorXd NetworkResponseSolver::LoadVector(
    const std::vector<NodeLoad>& node_loads,
    const std::vector<MemberDistributedLoad>& distributed) const {
  Eigen::VectorXd f = NetworkLoadVector(structure_.net, structure_.dofs, node_loads);
  for (const MemberDistributedLoad& load : distributed) {
    if (load.member < 0 || load.member >= static_cast<int>(member_axes_.size()))
      throw std::invalid_argument("network '" + name_ + "': distributed load on member index " +
                                  std::to_string(load.member) + ", expected 0.." +
                                  std::to_string(member_axes_.size() - 1));
    if (!load.q.allFinite())
      throw std::invalid_argument("network '" + name_ + "': distributed load on member '" +
                                  structure_.net.members[FirstPiece(load.member)].name +
                                  "' is not finite");
    const Eigen::Vector3d q_local = member_axes_[load.member] * load.q;
    const MotionSet solved = SolvedMotions(structure_.net, FirstPiece(load.member));
    const MemberMotion carried[3] = {MemberMotion::kBendingX, MemberMotion::kBendingY,
                                     MemberMotion::kAxial};
    for (int k = 0; k < 3; ++k)
      if (std::abs(q_local(k)) > 1e-12 * q_local.norm() && !solved[static_cast<int>(carried[k])])
        throw std::invalid_argument(
            "network '" + name_ + "': a distributed load on member '" +
            structure_.net.members[FirstPiece(load.member)].name +
            "' along a motion the network does not solve (it is a plane network)");
    for (int j = FirstPiece(load.member); j < first_piece_[load.member + 1]; ++j) {
      const MemberGeometry<double> g = Geometry(structure_.net, j);
      const Eigen::Matrix<double, 12, 1> fe =
          MemberTransformation(structure_.net, j, g).transpose() *
          DistributedLoadEndForces(structure_.net.members[j].section, g.L, omega_, q_local, solved);
      const std::array<int, 12> index = MemberDofIndices(structure_.net, structure_.dofs, j);
      for (int k = 0; k < 12; ++k)
        if (index[k] >= 0) f(index[k]) += fe(k);
    }
  }
  return f;
}

Eigen::Matrix<double, 12, 1> NetworkResponseSolver::PieceEndForces(
    int piece, const Eigen::VectorXd& u,
    const std::vector<MemberDistributedLoad>& distributed) const {
  const Network<double>& net = structure_.net;
  const MemberGeometry<double> g = Geometry(net, piece);
  const Matrix12<double> Tm = MemberTransformation(net, piece, g);
  const Eigen::Matrix<double, 12, 1> f =
      LocalDynamicStiffness(net.members[piece].section, g.L, omega_, SolvedMotions(net, Tm)) *
      (Tm * MemberNodeDisplacements(net, structure_.dofs, piece, u));
  Eigen::Matrix<double, 12, 1> fe = Eigen::Matrix<double, 12, 1>::Zero();
  for (const MemberDistributedLoad& load : distributed)
    if (load.member >= 0 && load.member + 1 < static_cast<int>(first_piece_.size()) &&
        piece >= first_piece_[load.member] && piece < first_piece_[load.member + 1])
      fe += DistributedLoadEndForces(net.members[piece].section, g.L, omega_,
                                     member_axes_[load.member] * load.q, SolvedMotions(net, Tm));
  return f - fe;
}

NetworkResponse NetworkHarmonicResponse(const Network<double>& net, double omega,
                                        const std::vector<NodeLoad>& loads,
                                        const std::vector<MemberDistributedLoad>& distributed) {
  const NetworkPointResponse r = NetworkResponseAtPoints(net, omega, loads, {}, {}, distributed);
  return {r.status, r.message, r.node_displacements, r.complex, r.node_displacements_imag};
}

NetworkResponse NetworkStaticDeflection(const Network<double>& net,
                                        const std::vector<NodeLoad>& loads) {
  return NetworkHarmonicResponse(net, 0.0, loads);
}

namespace {

/// A point this close (relative to L) to a member end is the end.
constexpr double kEndTolerance = 1e-12;

}  // namespace

void CheckMemberPoint(const Network<double>& net, const NetworkMemberPoint& q) {
  if (q.member < 0 || q.member >= static_cast<int>(net.members.size()))
    throw std::invalid_argument("network '" + net.name + "': point on member index " +
                                std::to_string(q.member) + ", expected 0.." +
                                std::to_string(net.members.size() - 1));
  const double L = Geometry(net, q.member).L;
  if (!(q.s >= -kEndTolerance * L && q.s <= L * (1.0 + kEndTolerance)))
    throw std::invalid_argument("network '" + net.name + "': point " + net.members[q.member].name +
                                "@" + std::to_string(q.s) +
                                ", expected 0 <= s <= L = " + std::to_string(L));
}

NetworkWithPoints InsertMemberPoints(const Network<double>& net,
                                     const std::vector<NetworkMemberPoint>& points) {
  NetworkWithPoints out;
  out.net = net;
  out.net.members.clear();
  auto add_member = [&out](const NetworkMember<double>& m, int origin) {
    out.net.members.push_back(m);
    out.origin.push_back(origin);
  };
  out.node.assign(points.size(), -1);
  out.offset.assign(points.size(), Eigen::Vector3d::Zero());
  out.piece.assign(points.size(), -1);
  out.end.assign(points.size(), 0);
  std::vector<int> first_piece(net.members.size()), last_piece(net.members.size());
  std::vector<std::vector<size_t>> on_member(net.members.size());
  for (size_t p = 0; p < points.size(); ++p) {
    const NetworkMemberPoint& q = points[p];
    CheckMemberPoint(net, q);
    const NetworkMember<double>& m = net.members[q.member];
    const double L = Geometry(net, q.member).L;
    // Within rounding of an end (a length given as arithmetic, a length computed from the
    // nodes) the point is the end: a piece of zero length has no stiffness.
    const double tolerance = kEndTolerance * L;
    if (q.s <= tolerance) {
      out.node[p] = m.node_a, out.offset[p] = m.offset_a;
    } else if (q.s >= L - tolerance) {
      out.node[p] = m.node_b, out.offset[p] = m.offset_b;
    } else {
      on_member[q.member].push_back(p);
    }
  }
  for (size_t i = 0; i < net.members.size(); ++i) {
    const NetworkMember<double>& m = net.members[i];
    std::vector<size_t>& here = on_member[i];
    first_piece[i] = static_cast<int>(out.net.members.size());
    if (here.empty()) {
      add_member(m, static_cast<int>(i));
      last_piece[i] = first_piece[i];
      continue;
    }
    std::sort(here.begin(), here.end(),
              [&](size_t a, size_t b) { return points[a].s < points[b].s; });
    const MemberGeometry<double> g = Geometry(net, static_cast<int>(i));
    const Eigen::Vector3d ez = g.R.row(2).transpose();
    int previous = m.node_a, piece = 0;
    double previous_s = -1.0;
    for (size_t p : here) {
      if (points[p].s == previous_s) {  // the same point twice: the same node and piece
        out.node[p] = previous;
        out.piece[p] = static_cast<int>(out.net.members.size());
        continue;
      }
      out.net.nodes.push_back({m.name + "@" + std::to_string(points[p].s),
                               Eigen::Vector3d(g.end_a + points[p].s * ez)});
      const int node = static_cast<int>(out.net.nodes.size()) - 1;
      NetworkMember<double> part = m;
      part.name = m.name + "@" + std::to_string(piece++);
      part.node_a = previous;
      part.node_b = node;
      if (previous != m.node_a) part.offset_a.setZero();
      part.offset_b.setZero();
      add_member(part, static_cast<int>(i));
      out.node[p] = previous = node;
      out.piece[p] = static_cast<int>(out.net.members.size());  // the next piece starts here
      previous_s = points[p].s;
    }
    NetworkMember<double> last = m;
    last.name = m.name + "@" + std::to_string(piece);
    last.node_a = previous;
    last.offset_a.setZero();
    last_piece[i] = static_cast<int>(out.net.members.size());
    add_member(last, static_cast<int>(i));
  }
  for (size_t p = 0; p < points.size(); ++p) {
    if (out.piece[p] >= 0) continue;
    // End points: s = 0 or s = L (within rounding).
    const bool at_b = points[p].s > 0.5 * Geometry(net, points[p].member).L;
    out.piece[p] = at_b ? last_piece[points[p].member] : first_piece[points[p].member];
    out.end[p] = at_b ? 1 : 0;
  }
  return out;
}

namespace {

/// The network with every tail that carries points made a member up to beyond its farthest
/// point (length 2 s_max; the mean member length when all its points are at s = 0) followed by
/// the tail from the member's far end, and the points on tails made points on those members.
/// Exact: the tail's field is the member's up to the new node and the tail's beyond it.
struct TailsExpanded {
  Network<double> net;
  std::vector<NetworkMemberPoint> points;
};

TailsExpanded ExpandTailsAt(const Network<double>& net,
                            const std::vector<NetworkMemberPoint>& points) {
  TailsExpanded out{net, points};
  std::vector<double> farthest(net.tails.size(), -1.0);
  for (const NetworkMemberPoint& p : points) {
    if (p.member >= 0 || p.tail < 0) continue;
    if (p.tail >= static_cast<int>(net.tails.size()))
      throw std::invalid_argument("network '" + net.name + "': point on tail index " +
                                  std::to_string(p.tail) + ", expected 0.." +
                                  std::to_string(static_cast<int>(net.tails.size()) - 1));
    if (!(p.s >= 0.0) || !std::isfinite(p.s))
      throw std::invalid_argument("network '" + net.name + "': point " + net.tails[p.tail].name +
                                  "@" + std::to_string(p.s) +
                                  ", expected s >= 0 (finite) along the tail");
    farthest[p.tail] = std::max(farthest[p.tail], p.s);
  }
  // Only for a tail whose points are all at its start (any length is exact).
  auto mean_length = [&net] {
    double sum = 0.0;
    for (size_t i = 0; i < net.members.size(); ++i) sum += Geometry(net, static_cast<int>(i)).L;
    return sum / net.members.size();
  };
  std::vector<int> member_of(net.tails.size(), -1);
  for (size_t t = 0; t < net.tails.size(); ++t) {
    if (farthest[t] < 0.0) continue;
    NetworkTail<double>& tail = out.net.tails[t];
    const TailGeometry<double> g = TailFrame(net, static_cast<int>(t));
    const double length = farthest[t] > 0.0 ? 2.0 * farthest[t] : mean_length();
    out.net.nodes.push_back(
        {tail.name + "#far", Eigen::Vector3d(g.start + length * g.R.row(2).transpose())});
    const int far = static_cast<int>(out.net.nodes.size()) - 1;
    out.net.members.push_back({tail.name + "#near", tail.node, far, tail.section, tail.ref,
                               tail.offset, Eigen::Vector3d::Zero()});
    member_of[t] = static_cast<int>(out.net.members.size()) - 1;
    tail.node = far;
    tail.offset.setZero();
  }
  for (NetworkMemberPoint& p : out.points)
    if (p.member < 0 && p.tail >= 0) p = {member_of[p.tail], p.s, -1};
  return out;
}

}  // namespace

NetworkPointResponse NetworkResponseAtPoints(
    const Network<double>& net, double omega, const std::vector<NodeLoad>& node_loads,
    const std::vector<MemberPointLoad>& member_loads, const std::vector<NetworkMemberPoint>& at,
    const std::vector<MemberDistributedLoad>& distributed) {
  std::vector<NetworkMemberPoint> points = at;
  for (const MemberPointLoad& l : member_loads) points.push_back(l.at);
  for (const MemberDistributedLoad& l : distributed)
    if (l.member < 0 || l.member >= static_cast<int>(net.members.size()))
      throw std::invalid_argument("network '" + net.name + "': distributed load on member index " +
                                  std::to_string(l.member) + ", expected 0.." +
                                  std::to_string(net.members.size() - 1));
  // Tails with points become members; the members are split at the loads only (the requested
  // points are read from the exact field of the piece they fall in: no short pieces).
  const TailsExpanded expanded = ExpandTailsAt(net, points);
  const std::vector<NetworkMemberPoint> load_points(expanded.points.begin() + at.size(),
                                                    expanded.points.end());
  const NetworkWithPoints split = InsertMemberPoints(expanded.net, load_points);
  // The requested points must lie on their members (InsertMemberPoints checks the loads').
  for (size_t p = 0; p < at.size(); ++p) CheckMemberPoint(expanded.net, expanded.points[p]);
  // A load (F, M) at a point o from its node is (F, M + o x F) at the node.
  std::vector<NodeLoad> loads = node_loads;
  for (size_t k = 0; k < member_loads.size(); ++k) {
    NodeLoad l;
    l.node = split.node[k];
    l.load = member_loads[k].load;
    l.load.tail<3>() += split.offset[k].cross(Eigen::Vector3d(member_loads[k].load.head<3>()));
    loads.push_back(l);
  }
  // A uniform load on a member loads every piece it was split into.
  std::vector<MemberDistributedLoad> pieces;
  for (size_t m = 0; m < split.net.members.size(); ++m)
    for (const MemberDistributedLoad& l : distributed)
      if (l.member == split.origin[m]) pieces.push_back({static_cast<int>(m), l.q});
  const NetworkResponseSolver solver(split.net, omega);
  const NetworkOperator::Structure& structure = solver.structure();
  NetworkPointResponse out;
  out.complex = solver.radiating();
  for (Eigen::MatrixXd* M : {&out.point_displacements, &out.point_resultants,
                             &out.point_displacements_imag, &out.point_resultants_imag})
    *M = Eigen::MatrixXd::Zero(at.size(), 6);
  out.node_displacements = out.node_displacements_imag = Eigen::MatrixXd::Zero(net.nodes.size(), 6);
  Eigen::VectorXd u, ui;
  out.status = solver.SolveComplex(solver.LoadVector(loads, pieces), &u, &ui, &out.message);
  if (out.status != ComputationStatus::kSuccess) return out;
  for (size_t n = 0; n < net.nodes.size(); ++n) {
    out.node_displacements.row(n) =
        NodeDisplacements(structure.dofs, static_cast<int>(n), u).transpose();
    out.node_displacements_imag.row(n) =
        NodeDisplacements(structure.dofs, static_cast<int>(n), ui).transpose();
  }
  // The split members of each member, in order along it.
  std::vector<std::vector<int>> parts_of(expanded.net.members.size());
  for (size_t m = 0; m < split.net.members.size(); ++m)
    parts_of[split.origin[m]].push_back(static_cast<int>(m));
  for (size_t p = 0; p < at.size(); ++p) {
    // The split member (of the point's member) that starts at or before s and reaches it (the
    // one beyond a load point at s; the last one at s = L), then its solver piece.
    const NetworkMemberPoint& q = expanded.points[p];
    const std::vector<int>& parts = parts_of[q.member];
    int member = parts.back();
    double start = 0.0;
    for (const int m : parts) {
      const double length = Geometry(split.net, m).L;
      if (q.s < start + length || m == parts.back()) {
        member = m;
        break;
      }
      start += length;
    }
    const double length = Geometry(split.net, member).L;
    const double local = std::clamp(q.s - start, 0.0, length);
    const int n = solver.PieceCount(member);
    const double h = length / n;
    const int k = std::min(n - 1, static_cast<int>(std::floor(local / h)));
    const int piece = solver.FirstPiece(member) + k;
    const double z = std::clamp(local - k * h, 0.0, h);
    const MemberGeometry<double> g = Geometry(structure.net, piece);
    const Matrix12<double> Tm = MemberTransformation(structure.net, piece, g);
    const MotionSet motions = SolvedMotions(structure.net, Tm);
    Eigen::Vector3d q_local = Eigen::Vector3d::Zero();
    for (const MemberDistributedLoad& l : distributed)
      if (l.member == q.member) q_local += g.R * l.q;
    Matrix6<double> to_global = Matrix6<double>::Zero();
    to_global.topLeftCorner<3, 3>() = g.R.transpose();
    to_global.bottomRightCorner<3, 3>() = g.R.transpose();
    // The imaginary part carries no load (the loads are real).
    for (const bool imaginary : {false, true}) {
      const Eigen::Matrix<double, 12, 1> d =
          Tm * MemberNodeDisplacements(structure.net, structure.dofs, piece, imaginary ? ui : u);
      Vector6<double> displacement, resultant;
      PieceStateAt(structure.net.members[piece].section, g.L, omega, motions, d,
                   imaginary ? Eigen::Vector3d::Zero() : q_local, z, &displacement, &resultant);
      (imaginary ? out.point_displacements_imag : out.point_displacements).row(p) =
          (to_global * displacement).transpose();
      (imaginary ? out.point_resultants_imag : out.point_resultants).row(p) = resultant.transpose();
    }
  }
  return out;
}

std::vector<Vector12<double>> NetworkInfluenceLine(
    const Network<double>& net, const NetworkMemberPoint& at,
    const std::vector<NetworkMemberPoint>& positions, const Eigen::Vector3d& direction,
    double omega, const std::vector<MemberPointLoad>& loads,
    const std::vector<MemberDistributedLoad>& distributed, std::string* message) {
  std::vector<Vector12<double>> line;
  line.reserve(positions.size());
  for (const NetworkMemberPoint& position : positions) {
    std::vector<MemberPointLoad> with_unit = loads;
    MemberPointLoad unit;
    unit.at = position;
    unit.load.head<3>() = direction;
    with_unit.push_back(unit);
    const NetworkPointResponse r =
        NetworkResponseAtPoints(net, omega, {}, with_unit, {at}, distributed);
    if (r.status != ComputationStatus::kSuccess) {
      if (message != nullptr) *message = r.message;
      line.push_back(Vector12<double>::Constant(std::nan("")));
      continue;
    }
    Vector12<double> row;
    row << r.point_displacements.row(0).transpose(), r.point_resultants.row(0).transpose();
    line.push_back(row);
  }
  return line;
}

}  // namespace holzer
