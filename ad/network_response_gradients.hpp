// Exact derivatives of a network's static and harmonic response at nodes (seed 000's
// sensitivity functions, for K(omega) u = f): an output y = e^T u has
//   dy/dp = -v^T (dK/dp) u,  dy/domega = -v^T (dK/domega) u,  K v = e,
// one adjoint solve per output on the factorisation of the response, and dK/dp u from one
// pass over the pieces on dual numbers (NetworkStiffnessTimes: members, bodies, springs and
// tails), never a dual number through a solve.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/network/network_response.hpp"

namespace holzer {

/// One displacement of a node: dof 0..5 = (ux, uy, uz, rx, ry, rz), global axes.
struct NodeDof {
  int node = -1;
  int dof = 0;
};

struct NetworkResponseGradients {
  ComputationStatus status = ComputationStatus::kSuccess;
  std::string message;
  std::vector<std::string> names;
  Eigen::VectorXd values;    ///< each output (0 where a support holds it)
  Eigen::MatrixXd d_values;  ///< outputs x parameters
  Eigen::VectorXd d_omega;   ///< d output / d omega (the slope of the frequency response)
};

/// The outputs and their derivatives with respect to np directions carried by `seeded`, the
/// solver's network on Dual of width np + 1 (the last direction is reserved for omega; any
/// functions of np unknowns). Throws std::invalid_argument on an output node or dof out of
/// range; the solver's statuses come back in the result.
NetworkResponseGradients NetworkResponseDerivativesSeeded(const NetworkResponseSolver& solver,
                                                          const Network<Dual>& seeded, int np,
                                                          const std::vector<NodeLoad>& loads,
                                                          const std::vector<NodeDof>& outputs);

/// The response of `net` at omega to `loads` at `outputs`, with the derivatives with respect to
/// `names` (any of net.ParameterNames(), or with `seed` the names it seeds; in chunks of
/// kMaxDerivatives - 1) and omega. Throws std::invalid_argument on an unknown name and as
/// NetworkResponseSolver does.
NetworkResponseGradients NetworkResponseDerivatives(const Network<double>& net, double omega,
                                                    const std::vector<NodeLoad>& loads,
                                                    const std::vector<NodeDof>& outputs,
                                                    const std::vector<std::string>& names,
                                                    const NetworkSeeder& seed = nullptr);

/// A point where a response and its derivatives are wanted: `at` on a member or a tail, or,
/// with load >= 0, the point under member load `load` (NetworkPointResponseDerivatives' loads),
/// which moves with that load when its position is differentiated.
struct NetworkResponsePoint {
  NetworkMemberPoint at;
  int load = -1;
};

/// The response at points and its derivatives. Per point (rows of values): the six
/// displacements (ux, uy, uz, rx, ry, rz, global axes) and the six stress resultants (Fx, Fy,
/// Fz, Mx, My, Mz, the member's axes) of NetworkResponseAtPoints; d_values[p](i, k) is
/// d values(p, i) / d names_k, d_omega(p, i) the slope in omega. Above a tail's cut-off the
/// response is complex (complex true): the *_imag parts are the imaginary parts of the complex
/// amplitudes and of their derivatives (zero otherwise).
struct NetworkPointGradients {
  ComputationStatus status = ComputationStatus::kSuccess;
  std::string message;
  std::vector<std::string> names;
  bool complex = false;
  Eigen::MatrixXd values, values_imag;                   ///< points x 12
  std::vector<Eigen::MatrixXd> d_values, d_values_imag;  ///< per point, 12 x names
  Eigen::MatrixXd d_omega, d_omega_imag;                 ///< points x 12
};

/// The response of `net` at omega to node loads, member point loads `loads` and uniform loads
/// `distributed` at the points `at`, with its derivatives with respect to `names` and omega:
/// the network's parameters (net.ParameterNames(), or those `seed` seeds: a planar file's
/// names) and the loads': "load<j>.s" (the position of loads[j] along its member or tail),
/// "load<j>.Fx" .. "load<j>.Mz" (its components), "dload<j>.qx" .. "dload<j>.qz" (those of
/// distributed[j]). Forward derivatives at the solution (seed 000's sensitivity functions):
/// du/dp = K^-1 (df/dp - dK/dp u) on the response's factorisation (one solve per direction, in
/// complex arithmetic when a tail radiates), df/dp - dK/dp u in one pass over the pieces on
/// dual numbers, then the state at each point from the exact field on dual numbers (so that a
/// point between two nodes, the resultants and a point under a moving load are exact too);
/// never a dual number through a solve. Throws std::invalid_argument on an unknown name and as
/// NetworkResponseAtPoints does; a failed solve is a status.
NetworkPointGradients NetworkPointResponseDerivatives(
    const Network<double>& net, double omega, const std::vector<NodeLoad>& node_loads,
    const std::vector<MemberPointLoad>& loads, const std::vector<NetworkResponsePoint>& at,
    const std::vector<MemberDistributedLoad>& distributed, const std::vector<std::string>& names,
    const NetworkSeeder& seed = nullptr);

}  // namespace holzer
