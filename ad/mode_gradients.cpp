// Natural frequencies and mass-normalised mode shapes of a planar model at a sensor, and their
// exact derivatives, answered by the one engine: the model's plane network, NetworkModeAt at
// each root and NetworkModePointDerivatives (Nelson's bordered system, the normalisation by
// the kinetic mass on the exact fields), in the model's own names (PlanarModelSeeder); the
// planar sign convention (the largest node deflection w positive) and w = uy at the sensor.
#include "ad/mode_gradients.hpp"

#include <stdexcept>

#include "ad/network_gradients.hpp"
#include "core/network/planar_network.hpp"

namespace holzer {

namespace {

void CheckSensor(const Model<double>& model, const SensorLocation& sensor) {
  if (sensor.member < 0 || sensor.member >= static_cast<int>(model.members.size()))
    throw std::invalid_argument("sensor: member index " + std::to_string(sensor.member) +
                                " out of range");
  const double L = model.members[sensor.member].beam.L;
  if (!(sensor.x >= 0.0 && sensor.x <= L))
    throw std::invalid_argument("sensor: expected 0 <= x <= L = " + std::to_string(L) +
                                " on member " + model.members[sensor.member].name + ", got " +
                                std::to_string(sensor.x));
}

/// The network mode at the root omega with the planar sign (the largest node w positive);
/// throws std::runtime_error where omega is not a converged simple root.
NetworkMode PlanarSignedMode(NetworkOperator& op, double omega) {
  double residual = 0.0;
  NetworkMode mode = NetworkModeAt(op, omega, &residual);
  if (!(residual <= 1e-8))
    throw std::runtime_error("null vector of K(omega) not found at omega = " +
                             std::to_string(omega) + " rad/s (relative residual " +
                             std::to_string(residual) + "): is omega a converged simple root?");
  SignAsPlanarMode(&mode);
  return mode;
}

}  // namespace

SensorModes<double> SensorModeValues(DynamicStiffnessOperator& op, const std::vector<double>& omega,
                                     const SensorLocation& sensor) {
  CheckSensor(op.model(), sensor);
  const Network<double> net = PlanarModelNetwork(op.model());
  NetworkOperator network_op(net);
  std::vector<NetworkMode> modes;
  for (double w : omega) modes.push_back(PlanarSignedMode(network_op, w));
  return NetworkSensorModes(net, modes, {sensor.member, sensor.x, -1}, Eigen::Vector3d::UnitY());
}

SensorModes<Dual> SensorModesWithDerivatives(DynamicStiffnessOperator& op,
                                             const std::vector<double>& omega,
                                             const SensorLocation& sensor,
                                             const std::vector<std::string>& names) {
  CheckSensor(op.model(), sensor);
  if (names.size() + 1 > kMaxDerivatives)
    throw std::invalid_argument("SensorModesWithDerivatives: expected at most " +
                                std::to_string(kMaxDerivatives - 1) + " parameters, got " +
                                std::to_string(names.size()));
  const Network<double> net = PlanarModelNetwork(op.model());
  NetworkOperator network_op(net);
  std::vector<NetworkMode> modes;
  for (double w : omega) modes.push_back(PlanarSignedMode(network_op, w));
  return NetworkSensorModesWithDerivatives(net, modes, {sensor.member, sensor.x, -1},
                                           Eigen::Vector3d::UnitY(), names,
                                           PlanarModelSeeder(op.model()));
}

}  // namespace holzer
