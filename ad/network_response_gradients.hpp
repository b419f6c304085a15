// Exact derivatives of a network's static and harmonic response at nodes (seed 000's
// sensitivity functions, for K(omega) u = f): an output y = e^T u has
//   dy/dp = -v^T (dK/dp) u,  dy/domega = -v^T (dK/domega) u,  K v = e,
// one adjoint solve per output on the factorisation of the response, and every v_k^T K u
// contracted in one pass over the members on dual numbers (NetworkBilinearFormsOfColumns),
// never a dual number through a solve. Measured (tests/bench/bench_network): 3 outputs in 10
// parameters and omega cost 4.0 x (5 bays) and 6.9 x (25 bays) the response alone.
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

}  // namespace holzer
