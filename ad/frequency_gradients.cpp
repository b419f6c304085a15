// Natural-frequency gradients of planar models, answered by the one engine: the mode at each
// simple root of the model's plane network (NetworkModeAt) and NetworkFrequencyDerivatives
// in the model's own names (PlanarModelSeeder). At a simple root omega of the dynamic
// stiffness, K(omega; p) u = 0 with u != 0 and K symmetric; differentiating
// u^T K(omega(p); p) u = 0 along p_k:
//   u^T (dK/domega) u * domega/dp_k + u^T (dK/dp_k) u = 0,                          (1)
//   domega/dp_k = -(u^T dK/dp_k u) / (u^T dK/domega u),                             (2)
// and for exact members u^T dK/d(omega^2) u = -(kinetic energy coefficient), so the
// generalised mass is m_gen = -u^T (dK/domega) u / (2 omega).                       (3)
#include "ad/frequency_gradients.hpp"

#include <limits>
#include <stdexcept>

#include "ad/network_gradients.hpp"
#include "core/network/planar_network.hpp"

namespace holzer {

Eigen::VectorXd FrequencyGradient(DynamicStiffnessOperator& op, double omega,
                                  const std::vector<std::string>& names) {
  const Network<double> net = PlanarModelNetwork(op.model());
  NetworkOperator network_op(net);
  NetworkModes modes;
  modes.frequencies.omega = {omega};
  modes.frequencies.multiplicity = {1};
  modes.modes = {NetworkModeAt(network_op, omega)};
  return NetworkFrequencyDerivatives(net, modes, names, PlanarModelSeeder(op.model()))
      .d_omega.row(0)
      .transpose();
}

Eigen::MatrixXd FrequencyGradients(DynamicStiffnessOperator& op, const FrequencyResult& result,
                                   const std::vector<std::string>& names) {
  const int modes = static_cast<int>(result.omega.size());
  Eigen::MatrixXd g(modes, names.size());
  for (int i = 0; i < modes; ++i) {
    if (result.multiplicity[i] > 1 || result.omega[i] == 0.0) {
      g.row(i).setConstant(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    g.row(i) = FrequencyGradient(op, result.omega[i], names).transpose();
  }
  return g;
}

}  // namespace holzer
