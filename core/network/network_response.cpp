#include "core/network/network_response.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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
      const int g = dofs.node_dof[load.node][k];
      if (g >= 0) f(g) += load.load(k);
    }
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
  if (structure_.dofs.n_dofs > 0) {
    op_.Factor(omega, structure_.counts);  // assembles K(omega)
    lu_.compute(op_.Matrix());
  }
}

ComputationStatus NetworkResponseSolver::Solve(const Eigen::VectorXd& f, Eigen::VectorXd* x,
                                               std::string* message) const {
  *x = Eigen::VectorXd::Zero(structure_.dofs.n_dofs);
  if (structure_.dofs.n_dofs == 0) return ComputationStatus::kSuccess;
  const std::string at = "K(" + std::to_string(omega_) + " rad/s)";
  if (lu_.info() != Eigen::Success) {
    *message = "network '" + name_ + "': " + at +
               " is singular (at omega > 0: a natural frequency of the network)";
    return ComputationStatus::kNumericalIssue;
  }
  *x = lu_.solve(f);
  const double scale = f.norm() + 1e-300;
  const double residual = (op_.Matrix() * *x - f).norm() / scale;
  if (!x->allFinite() || residual > 1e-8) {
    *message = "network '" + name_ + "': " + at + " u = f solved only to a relative residual " +
               std::to_string(residual) + " (omega at or near a natural frequency?)";
    return ComputationStatus::kNumericalIssue;
  }
  return ComputationStatus::kSuccess;
}

NetworkResponse NetworkHarmonicResponse(const Network<double>& net, double omega,
                                        const std::vector<NodeLoad>& loads) {
  const NetworkResponseSolver solver(net, omega);
  const NetworkOperator::Structure& s = solver.structure();
  NetworkResponse out;
  Eigen::VectorXd u;
  out.status = solver.Solve(NetworkLoadVector(s.net, s.dofs, loads), &u, &out.message);
  out.node_displacements = Eigen::MatrixXd::Zero(net.nodes.size(), 6);
  if (out.status != ComputationStatus::kSuccess) return out;
  for (size_t n = 0; n < net.nodes.size(); ++n)
    out.node_displacements.row(n) = NodeDisplacements(s.dofs, static_cast<int>(n), u).transpose();
  return out;
}

NetworkResponse NetworkStaticDeflection(const Network<double>& net,
                                        const std::vector<NodeLoad>& loads) {
  return NetworkHarmonicResponse(net, 0.0, loads);
}

NetworkWithPoints InsertMemberPoints(const Network<double>& net,
                                     const std::vector<NetworkMemberPoint>& points) {
  NetworkWithPoints out;
  out.net = net;
  out.net.members.clear();
  out.node.assign(points.size(), -1);
  out.offset.assign(points.size(), Eigen::Vector3d::Zero());
  out.piece.assign(points.size(), -1);
  out.end.assign(points.size(), 0);
  std::vector<int> first_piece(net.members.size()), last_piece(net.members.size());
  std::vector<std::vector<size_t>> on_member(net.members.size());
  for (size_t p = 0; p < points.size(); ++p) {
    const NetworkMemberPoint& q = points[p];
    if (q.member < 0 || q.member >= static_cast<int>(net.members.size()))
      throw std::invalid_argument("network '" + net.name + "': point on member index " +
                                  std::to_string(q.member) + ", expected 0.." +
                                  std::to_string(net.members.size() - 1));
    const NetworkMember<double>& m = net.members[q.member];
    const double L = Geometry(net, q.member).L;
    if (!(q.s >= 0.0 && q.s <= L))
      throw std::invalid_argument("network '" + net.name + "': point " + m.name + "@" +
                                  std::to_string(q.s) +
                                  ", expected 0 <= s <= L = " + std::to_string(L));
    if (q.s == 0.0) {
      out.node[p] = m.node_a, out.offset[p] = m.offset_a;
    } else if (q.s == L) {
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
      out.net.members.push_back(m);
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
      out.net.members.push_back(part);
      out.node[p] = previous = node;
      out.piece[p] = static_cast<int>(out.net.members.size());  // the next piece starts here
      previous_s = points[p].s;
    }
    NetworkMember<double> last = m;
    last.name = m.name + "@" + std::to_string(piece);
    last.node_a = previous;
    last.offset_a.setZero();
    last_piece[i] = static_cast<int>(out.net.members.size());
    out.net.members.push_back(last);
  }
  for (size_t p = 0; p < points.size(); ++p) {
    if (out.piece[p] >= 0) continue;
    const bool at_b = points[p].s > 0.0;  // end points: s = 0 or s = L
    out.piece[p] = at_b ? last_piece[points[p].member] : first_piece[points[p].member];
    out.end[p] = at_b ? 1 : 0;
  }
  return out;
}

NetworkPointResponse NetworkResponseAtPoints(const Network<double>& net, double omega,
                                             const std::vector<NodeLoad>& node_loads,
                                             const std::vector<MemberPointLoad>& member_loads,
                                             const std::vector<NetworkMemberPoint>& at) {
  std::vector<NetworkMemberPoint> points = at;
  for (const MemberPointLoad& l : member_loads) points.push_back(l.at);
  const NetworkWithPoints split = InsertMemberPoints(net, points);
  // A load (F, M) at a point o from its node is (F, M + o x F) at the node.
  std::vector<NodeLoad> loads = node_loads;
  for (size_t k = 0; k < member_loads.size(); ++k) {
    const size_t p = at.size() + k;
    NodeLoad l;
    l.node = split.node[p];
    l.load = member_loads[k].load;
    l.load.tail<3>() += split.offset[p].cross(Eigen::Vector3d(member_loads[k].load.head<3>()));
    loads.push_back(l);
  }
  const NetworkResponse r = NetworkHarmonicResponse(split.net, omega, loads);
  NetworkPointResponse out;
  out.status = r.status;
  out.message = r.message;
  out.point_displacements = Eigen::MatrixXd::Zero(at.size(), 6);
  out.node_displacements = r.node_displacements.topRows(net.nodes.size());
  if (r.status != ComputationStatus::kSuccess) return out;
  out.point_resultants = Eigen::MatrixXd::Zero(at.size(), 6);
  for (size_t p = 0; p < at.size(); ++p) {
    const Eigen::Matrix<double, 6, 1> u = r.node_displacements.row(split.node[p]).transpose();
    out.point_displacements.row(p) = (RigidLink(split.offset[p]) * u).transpose();
    // The end forces the nodes apply to the piece, K_local T u (local axes): at its end a they
    // are the part before the point acting on the part beyond, so the resultant is minus
    // them; at end b they are the resultant itself.
    const int m = split.piece[p];
    const MemberGeometry<double> g = Geometry(split.net, m);
    Eigen::Matrix<double, 12, 1> nodes;
    nodes << r.node_displacements.row(split.net.members[m].node_a).transpose(),
        r.node_displacements.row(split.net.members[m].node_b).transpose();
    const Eigen::Matrix<double, 12, 1> f =
        LocalDynamicStiffness(split.net.members[m].section, g.L, omega) *
        (MemberTransformation(split.net, m, g) * nodes);
    const Eigen::Matrix<double, 6, 1> resultant = split.end[p] == 0
                                                      ? Eigen::Matrix<double, 6, 1>(-f.head<6>())
                                                      : Eigen::Matrix<double, 6, 1>(f.tail<6>());
    out.point_resultants.row(p) = resultant.transpose();
  }
  return out;
}

}  // namespace holzer
