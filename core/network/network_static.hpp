// Static deflection of a 3-D network (omega = 0): K(0) u = f for forces and moments at nodes,
// each member exact (the omega -> 0 limits of its dynamic stiffness: EA / L, GJ / L, the
// Euler-Bernoulli or Timoshenko bending stiffness with its preload). Seed 001 uses static
// deflection tests of Mini-MAST beside its modal frequencies.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseLU>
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

/// K(0) of a supported network, factorised once (sparse LU) for any number of right-hand sides
/// (loads, and the adjoint unit vectors of derivatives).
class NetworkStaticSolver {
 public:
  /// Throws std::invalid_argument on a bad network and on one with rigid-body modes (not
  /// enough supports: no static solution for general loads).
  explicit NetworkStaticSolver(const Network<double>& net);
  NetworkStaticSolver(const NetworkStaticSolver&) = delete;
  NetworkStaticSolver& operator=(const NetworkStaticSolver&) = delete;

  /// The structure at omega = 0 the vectors live on (its first nodes are the network's).
  const NetworkOperator::Structure& structure() const { return structure_; }

  /// x with K(0) x = f (f on structure()'s DOFs); kNumericalIssue and a message when K(0) is
  /// singular or the solve leaves a relative residual above 1e-8.
  ComputationStatus Solve(const Eigen::VectorXd& f, Eigen::VectorXd* x, std::string* message) const;

 private:
  std::string name_;
  NetworkOperator op_;
  NetworkOperator::Structure structure_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu_;
};

struct NetworkStatics {
  ComputationStatus status = ComputationStatus::kSuccess;
  std::string message;
  /// (ux, uy, uz, rx, ry, rz) of every node (rows), global axes; supported DOFs are 0.
  Eigen::MatrixXd node_displacements;
};

/// The deflection under `loads` (NetworkStaticSolver). Throws std::invalid_argument on a load
/// at a node that does not exist and as NetworkStaticSolver does; a singular factorisation
/// comes back as kNumericalIssue.
NetworkStatics NetworkStaticDeflection(const Network<double>& net,
                                       const std::vector<NodeLoad>& loads);

/// The load vector of `loads` on a structure's DOFs (supported DOFs dropped).
Eigen::VectorXd NetworkLoadVector(const Network<double>& structure, const NetworkDofMap& dofs,
                                  const std::vector<NodeLoad>& loads);

}  // namespace holzer
