#include "core/network/network_response.hpp"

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

}  // namespace holzer
