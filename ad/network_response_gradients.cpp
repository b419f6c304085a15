#include "ad/network_response_gradients.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/network/network_assembly.hpp"

namespace holzer {

NetworkResponseGradients NetworkResponseDerivativesSeeded(const NetworkResponseSolver& solver,
                                                          const Network<Dual>& seeded, int np,
                                                          const std::vector<NodeLoad>& loads,
                                                          const std::vector<NodeDof>& outputs) {
  const NetworkOperator::Structure& structure = solver.structure();
  const int n_out = static_cast<int>(outputs.size());
  NetworkResponseGradients out;
  out.values = Eigen::VectorXd::Zero(n_out);
  out.d_values = Eigen::MatrixXd::Zero(n_out, np);
  out.d_omega = Eigen::VectorXd::Zero(n_out);
  for (const NodeDof& o : outputs)
    if (o.node < 0 || o.node >= static_cast<int>(seeded.nodes.size()) || o.dof < 0 || o.dof > 5)
      throw std::invalid_argument("network '" + seeded.name + "': output at node index " +
                                  std::to_string(o.node) + ", dof " + std::to_string(o.dof) +
                                  ", expected a node 0.." +
                                  std::to_string(seeded.nodes.size() - 1) + " and a dof 0..5");
  Eigen::VectorXd u;
  out.status =
      solver.Solve(NetworkLoadVector(structure.net, structure.dofs, loads), &u, &out.message);
  if (out.status != ComputationStatus::kSuccess) return out;
  // Every output's adjoint v_k (K v_k = e_k), then one pass over the members on duals for all
  // the bilinear forms u^T K v_k (columns [u, v_1, ..., v_n] of NetworkBilinearFormsOfColumns).
  std::vector<int> column(n_out, -1);
  Eigen::MatrixXd UV(structure.dofs.n_dofs, 1 + n_out);
  UV.col(0) = u;
  int n_cols = 1;
  for (int k = 0; k < n_out; ++k) {
    const int g = structure.dofs.node_dof[outputs[k].node][outputs[k].dof];
    if (g < 0) continue;  // a supported DOF does not move
    out.values(k) = u(g);
    Eigen::VectorXd e = Eigen::VectorXd::Zero(structure.dofs.n_dofs), v;
    e(g) = 1.0;
    out.status = solver.Solve(e, &v, &out.message);
    if (out.status != ComputationStatus::kSuccess) return out;
    UV.col(n_cols) = v;
    column[k] = n_cols++;
  }
  if (n_cols == 1) return out;
  const Eigen::Matrix<Dual, Eigen::Dynamic, Eigen::Dynamic> Q =
      NetworkBilinearFormsOfColumns(SubdivideNetwork(seeded, structure.counts), structure.dofs,
                                    MakeVariable(solver.omega(), np + 1, np), UV.leftCols(n_cols));
  for (int k = 0; k < n_out; ++k) {
    if (column[k] < 0) continue;
    const DualVector& d = Q(0, column[k]).derivatives();
    if (d.size() == 0) continue;
    out.d_values.row(k) = -d.head(np).transpose();
    out.d_omega(k) = -d(np);
  }
  return out;
}

NetworkResponseGradients NetworkResponseDerivatives(const Network<double>& net, double omega,
                                                    const std::vector<NodeLoad>& loads,
                                                    const std::vector<NodeDof>& outputs,
                                                    const std::vector<std::string>& names,
                                                    const NetworkSeeder& seed) {
  const NetworkSeeder seeder = seed ? seed : OwnParameters(net);
  seeder(names, static_cast<int>(names.size()), 0);  // throws on an unknown name
  const NetworkResponseSolver solver(net, omega);
  NetworkResponseGradients out;
  const int chunk = kMaxDerivatives - 1;
  for (size_t c0 = 0; c0 == 0 || c0 < names.size(); c0 += chunk) {
    const std::vector<std::string> part(names.begin() + std::min(names.size(), c0),
                                        names.begin() + std::min(names.size(), c0 + chunk));
    const int np = static_cast<int>(part.size());
    const NetworkResponseGradients g =
        NetworkResponseDerivativesSeeded(solver, seeder(part, np + 1, 0), np, loads, outputs);
    if (c0 == 0) {
      out = g;
      out.d_values = Eigen::MatrixXd::Zero(outputs.size(), names.size());
    }
    if (g.status != ComputationStatus::kSuccess) return g;
    out.d_values.middleCols(c0, np) = g.d_values;
  }
  out.names = names;
  return out;
}

}  // namespace holzer
