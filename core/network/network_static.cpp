#include "core/network/network_static.hpp"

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

NetworkStaticSolver::NetworkStaticSolver(const Network<double>& net) : name_(net.name), op_(net) {
  const int rigid = NetworkRigidBodyModeCount(net);
  if (rigid > 0)
    throw std::invalid_argument("network '" + net.name + "' has " + std::to_string(rigid) +
                                " rigid-body modes: a static deflection needs supports that "
                                "hold every rigid motion");
  structure_ = op_.StructureAt(0.0);
  if (structure_.dofs.n_dofs > 0) {
    op_.Factor(0.0, structure_.counts);  // assembles K(0)
    lu_.compute(op_.Matrix());
  }
}

ComputationStatus NetworkStaticSolver::Solve(const Eigen::VectorXd& f, Eigen::VectorXd* x,
                                             std::string* message) const {
  *x = Eigen::VectorXd::Zero(structure_.dofs.n_dofs);
  if (structure_.dofs.n_dofs == 0) return ComputationStatus::kSuccess;
  if (lu_.info() != Eigen::Success) {
    *message = "network '" + name_ + "': K(0) is singular";
    return ComputationStatus::kNumericalIssue;
  }
  *x = lu_.solve(f);
  const double scale = f.norm() + 1e-300;
  const double residual = (op_.Matrix() * *x - f).norm() / scale;
  if (!x->allFinite() || residual > 1e-8) {
    *message = "network '" + name_ + "': K(0) u = f solved only to a relative residual " +
               std::to_string(residual);
    return ComputationStatus::kNumericalIssue;
  }
  return ComputationStatus::kSuccess;
}

NetworkStatics NetworkStaticDeflection(const Network<double>& net,
                                       const std::vector<NodeLoad>& loads) {
  const NetworkStaticSolver solver(net);
  const NetworkOperator::Structure& s = solver.structure();
  NetworkStatics out;
  Eigen::VectorXd u;
  out.status = solver.Solve(NetworkLoadVector(s.net, s.dofs, loads), &u, &out.message);
  out.node_displacements = Eigen::MatrixXd::Zero(net.nodes.size(), 6);
  if (out.status != ComputationStatus::kSuccess) return out;
  for (size_t n = 0; n < net.nodes.size(); ++n)
    out.node_displacements.row(n) = NodeDisplacements(s.dofs, static_cast<int>(n), u).transpose();
  return out;
}

}  // namespace holzer
