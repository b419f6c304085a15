// Static deflection of a 3-D network (omega = 0): K(0) u = f for forces and moments at nodes,
// each member exact (the omega -> 0 limits of its dynamic stiffness: EA / L, GJ / L, the
// Euler-Bernoulli or Timoshenko bending stiffness with its preload). Seed 001 uses static
// deflection tests of Mini-MAST beside its modal frequencies.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/network/network_operator.hpp"
#include "core/status.hpp"

namespace holzer {

/// Force (Fx, Fy, Fz) and moment (Mx, My, Mz) applied at a node, global axes.
struct NodeLoad {
  int node = -1;
  Eigen::Matrix<double, 6, 1> load = Eigen::Matrix<double, 6, 1>::Zero();
};

struct NetworkStatics {
  ComputationStatus status = ComputationStatus::kSuccess;
  std::string message;
  /// (ux, uy, uz, rx, ry, rz) of every node (rows), global axes; supported DOFs are 0.
  Eigen::MatrixXd node_displacements;
  /// The solution on the solver's structure at omega = 0 (StructureAt(0)) and its
  /// discretisation, for derivatives.
  Eigen::VectorXd u;
  std::vector<int> counts;
};

/// K(0) u = f by sparse LU. Throws std::invalid_argument on a load at a node that does not
/// exist and on a network with rigid-body modes (not enough supports: no static solution for
/// general loads); a singular factorisation comes back as kNumericalIssue.
NetworkStatics NetworkStaticDeflection(const Network<double>& net,
                                       const std::vector<NodeLoad>& loads);

/// The load vector of `loads` on a structure's DOFs (supported DOFs dropped).
Eigen::VectorXd NetworkLoadVector(const Network<double>& structure, const NetworkDofMap& dofs,
                                  const std::vector<NodeLoad>& loads);

}  // namespace holzer
