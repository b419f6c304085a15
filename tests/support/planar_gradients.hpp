// Derivatives of planar models' natural frequencies and of their modes at a sensor in the
// planar model's own names, for the tests of planar capabilities: thin routes onto the one
// engine (the model's plane network: NetworkModeAt, NetworkFrequencyDerivatives and
// NetworkSensorModesWithDerivatives with PlanarModelSeeder), the planar sign convention (the
// largest node deflection w positive) and w = uy at the sensor. At a simple root omega,
// K(omega; p) u = 0 with K symmetric; differentiating u^T K(omega(p); p) u = 0 along p_k:
//   domega/dp_k = -(u^T dK/dp_k u) / (u^T dK/domega u),
// and the generalised mass is m_gen = -u^T (dK/domega) u / (2 omega).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "ad/network_gradients.hpp"
#include "core/frequencies.hpp"
#include "core/model.hpp"
#include "core/network/planar_network.hpp"
#include "core/scalars.hpp"
#include "core/transient.hpp"

namespace holzer {

/// d omega / d p_k (rad/s per unit of p_k) of the simple natural frequency omega of the model
/// for the named parameters (NAME.PROPERTY): FrequencyGradient; FrequencyGradients for every
/// frequency of a result (rows: modes; repeated and zero roots get NaN rows). Throws
/// std::invalid_argument for an unknown name.
inline Eigen::VectorXd FrequencyGradient(const Model<double>& model, double omega,
                                         const std::vector<std::string>& names) {
  const Network<double> net = PlanarModelNetwork(model);
  NetworkOperator network_op(net);
  NetworkModes modes;
  modes.frequencies.omega = {omega};
  modes.frequencies.multiplicity = {1};
  modes.modes = {NetworkModeAt(network_op, omega)};
  return NetworkFrequencyDerivatives(net, modes, names, PlanarModelSeeder(model))
      .d_omega.row(0)
      .transpose();
}

inline Eigen::MatrixXd FrequencyGradients(const Model<double>& model, const FrequencyResult& result,
                                          const std::vector<std::string>& names) {
  const int modes = static_cast<int>(result.omega.size());
  Eigen::MatrixXd g(modes, names.size());
  for (int i = 0; i < modes; ++i) {
    if (result.multiplicity[i] > 1 || result.omega[i] == 0.0) {
      g.row(i).setConstant(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    g.row(i) = FrequencyGradient(model, result.omega[i], names).transpose();
  }
  return g;
}

/// A point on the structure: member index and distance x from its first end.
struct SensorLocation {
  int member = 0;
  double x = 0.0;
};

/// w_i and Y_i(sensor) of the given simple natural frequencies as Duals whose derivative
/// directions are the named parameters (SensorModesWithDerivatives, fewer than
/// kMaxDerivatives names), Y_i at unit generalised mass with the change of the normalisation
/// included; SensorModeValues without derivatives.
namespace detail {

inline void CheckSensor(const Model<double>& model, const SensorLocation& sensor) {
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
inline NetworkMode PlanarSignedMode(NetworkOperator& op, double omega) {
  double residual = 0.0;
  NetworkMode mode = NetworkModeAt(op, omega, &residual);
  if (!(residual <= 1e-8))
    throw std::runtime_error("null vector of K(omega) not found at omega = " +
                             std::to_string(omega) + " rad/s (relative residual " +
                             std::to_string(residual) + "): is omega a converged simple root?");
  SignAsPlanarMode(&mode);
  return mode;
}

}  // namespace detail

inline SensorModes<double> SensorModeValues(const Model<double>& model,
                                            const std::vector<double>& omega,
                                            const SensorLocation& sensor) {
  detail::CheckSensor(model, sensor);
  const Network<double> net = PlanarModelNetwork(model);
  NetworkOperator network_op(net);
  std::vector<NetworkMode> modes;
  for (double w : omega) modes.push_back(detail::PlanarSignedMode(network_op, w));
  return NetworkSensorModes(net, modes, {sensor.member, sensor.x, -1}, Eigen::Vector3d::UnitY());
}

inline SensorModes<Dual> SensorModesWithDerivatives(const Model<double>& model,
                                                    const std::vector<double>& omega,
                                                    const SensorLocation& sensor,
                                                    const std::vector<std::string>& names) {
  detail::CheckSensor(model, sensor);
  if (names.size() + 1 > kMaxDerivatives)
    throw std::invalid_argument("SensorModesWithDerivatives: expected at most " +
                                std::to_string(kMaxDerivatives - 1) + " parameters, got " +
                                std::to_string(names.size()));
  const Network<double> net = PlanarModelNetwork(model);
  NetworkOperator network_op(net);
  std::vector<NetworkMode> modes;
  for (double w : omega) modes.push_back(detail::PlanarSignedMode(network_op, w));
  return NetworkSensorModesWithDerivatives(net, modes, {sensor.member, sensor.x, -1},
                                           Eigen::Vector3d::UnitY(), names,
                                           PlanarModelSeeder(model));
}

}  // namespace holzer
