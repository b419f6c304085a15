#include "core/network/network_transfer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace holzer {

namespace {

/// The unit vector of a node's translations (or rotations) along `direction` on the DOFs.
Eigen::VectorXcd PointVector(const NetworkDofMap& dofs, int node, const Eigen::Vector3d& direction,
                             bool rotational) {
  Eigen::VectorXcd v = Eigen::VectorXcd::Zero(dofs.n_dofs);
  for (const auto& [dof, e] : NodeDirectionDofs(dofs, node, direction, rotational))
    if (dof >= 0) v(dof) = e;
  return v;
}

/// True for a controller's gain or delay (which an open loop does not see).
bool IsControllerParameter(const Network<double>& net, const std::string& name) {
  for (const NetworkController<double>& c : net.controllers)
    if (name == c.name + ".gain" || name == c.name + ".tau") return true;
  return false;
}

}  // namespace

NetworkTransfer NetworkTransferFunction(const Network<double>& net, int actuator, int sensor,
                                        const std::vector<double>& omega, bool open_loop,
                                        const std::vector<std::string>& names) {
  net.Validate();
  if (actuator < 0 || actuator >= static_cast<int>(net.actuators.size()) || sensor < 0 ||
      sensor >= static_cast<int>(net.sensors.size()))
    throw std::invalid_argument("network '" + net.name +
                                "': transfer function: actuator or sensor index out of range");
  double top = 0.0;
  for (const double w : omega) {
    if (!(w > 0.0) || !std::isfinite(w))
      throw std::invalid_argument("network '" + net.name + "': transfer function at omega = " +
                                  std::to_string(w) + ", expected finite omega > 0 (rad/s)");
    top = std::max(top, w);
  }
  for (const std::string& name : names) net.Parameter(name);  // throws naming the known ones
  Network<double> loop = net;
  if (open_loop) loop.controllers.clear();
  NetworkTransfer out;
  out.omega = omega;
  out.value = Eigen::VectorXcd::Constant(static_cast<Eigen::Index>(omega.size()),
                                         Complex(std::numeric_limits<double>::quiet_NaN()));
  out.derivatives = Eigen::MatrixXcd::Constant(static_cast<Eigen::Index>(omega.size()),
                                               static_cast<Eigen::Index>(names.size()),
                                               out.value.size() ? out.value(0) : Complex(0.0));
  if (omega.empty()) return out;
  // One subdivision for the whole band (a thin region around the imaginary axis up to the
  // highest frequency), D(i omega) factorised per frequency.
  const DampedOperator op(loop, DampedRegion{-0.01 * top, 0.01 * top, top}, nullptr, true);
  const NetworkActuator& a = loop.actuators[actuator];
  const NetworkSensor& y = loop.sensors[sensor];
  const Eigen::VectorXcd b = PointVector(op.dofs(), a.node, a.direction, a.torque);
  const Eigen::VectorXcd c = PointVector(op.dofs(), y.node, y.direction, y.rotation);
  for (size_t i = 0; i < omega.size(); ++i) {
    const Complex s(0.0, omega[i]);
    const Complex sk = y.derivative == 0 ? Complex(1.0) : (y.derivative == 1 ? s : s * s);
    const Eigen::VectorXcd out_c = sk * c;
    Eigen::VectorXcd q, z;
    if (!op.Solve(s, b, &q, &out_c, &z)) {
      out.status = ComputationStatus::kNumericalIssue;
      out.message = "network '" + net.name +
                    "': D(i omega) is singular at omega = " + std::to_string(omega[i]) +
                    " rad/s (an undamped root): G is infinite there";
      continue;
    }
    out.value(static_cast<Eigen::Index>(i)) = (sk * c).transpose() * q;
    for (size_t j = 0; j < names.size(); ++j)
      out.derivatives(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          open_loop && IsControllerParameter(net, names[j]) ? Complex(0.0)
                                                            : -op.ParameterForm(s, names[j], q, z);
  }
  return out;
}

}  // namespace holzer
