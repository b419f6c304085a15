// Transfer functions of a network between its actuators and sensors (issue 16): the response
// of sensor y to a harmonic input u e^(i omega t) at actuator b, G(i omega) = (i omega)^k c^T
// D(i omega)^-1 b (k the sensor's derivative, c its vector and b the actuator's on the node
// DOFs), every member exact at s = i omega with its damping, the loop closed (D with the
// controllers' terms, core/network/damped_network.hpp) or open (without them). Derivatives
// by the adjoint: dG/dp = -z^T D_p q with D q = b and D^T z = (i omega)^k c, one factorisation
// per frequency for all parameters (DampedOperator::ParameterForm).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/network/damped_network.hpp"
#include "core/status.hpp"

namespace holzer {

struct NetworkTransfer {
  ComputationStatus status = ComputationStatus::kSuccess;
  std::string message;
  std::vector<double> omega;     ///< rad/s, as asked
  Eigen::VectorXcd value;        ///< G(i omega) per omega (NaN where D is singular)
  Eigen::MatrixXcd derivatives;  ///< dG/dp: a row per omega, a column per parameter
};

/// G(i omega) from actuator `actuator` to sensor `sensor` (indices into net.actuators,
/// net.sensors) at each omega > 0 (finite), the loop closed or open, with dG/dp for `names`
/// (any of net.ParameterNames(); a controller's gain and delay have dG/dp = 0 in the open
/// loop). Throws std::invalid_argument for a bad network, an index out
/// of range, an omega that is not finite and positive, or an unknown parameter; a frequency
/// where D(i omega) is singular (an undamped root) gives NaN there and kNumericalIssue.
NetworkTransfer NetworkTransferFunction(const Network<double>& net, int actuator, int sensor,
                                        const std::vector<double>& omega, bool open_loop,
                                        const std::vector<std::string>& names = {});

}  // namespace holzer
