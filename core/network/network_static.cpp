#include "core/network/network_static.hpp"

#include <Eigen/SparseLU>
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

NetworkStatics NetworkStaticDeflection(const Network<double>& net,
                                       const std::vector<NodeLoad>& loads) {
  NetworkOperator op(net);
  const int rigid = NetworkRigidBodyModeCount(net);
  if (rigid > 0)
    throw std::invalid_argument("network '" + net.name + "' has " + std::to_string(rigid) +
                                " rigid-body modes: a static deflection needs supports that "
                                "hold every rigid motion");
  NetworkStatics out;
  const NetworkOperator::Structure& s = op.StructureAt(0.0);
  // The first nodes of the subdivided structure are the network's own (SubdivideNetwork).
  const Eigen::VectorXd f = NetworkLoadVector(s.net, s.dofs, loads);
  out.counts = s.counts;
  out.node_displacements = Eigen::MatrixXd::Zero(net.nodes.size(), 6);
  out.u = Eigen::VectorXd::Zero(s.dofs.n_dofs);
  if (s.dofs.n_dofs > 0) {
    op.Factor(0.0, s.counts);  // assembles K(0)
    Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu(op.Matrix());
    if (lu.info() != Eigen::Success) {
      out.status = ComputationStatus::kNumericalIssue;
      out.message = "network '" + net.name + "': K(0) is singular (" + lu.lastErrorMessage() + ")";
      return out;
    }
    out.u = lu.solve(f);
    const double residual = (op.Matrix() * out.u - f).norm();
    if (!out.u.allFinite() || residual > 1e-8 * (f.norm() + 1e-300)) {
      out.status = ComputationStatus::kNumericalIssue;
      out.message = "network '" + net.name + "': K(0) u = f solved only to a relative residual " +
                    std::to_string(residual / (f.norm() + 1e-300));
    }
  }
  for (size_t n = 0; n < net.nodes.size(); ++n)
    out.node_displacements.row(n) =
        NodeDisplacements(s.dofs, static_cast<int>(n), out.u).transpose();
  return out;
}

}  // namespace holzer
