// Test-analysis correlation of mode shapes at sensors (NODE.DOF of a network, global axes):
// the MAC between measured and model shapes, the pairing of each measured mode with the model
// mode of largest MAC, COMAC per sensor, and the cross-orthogonality of the pairs with the
// model's mass condensed to the sensors by SEREP (M_s = pinv(Phi_s)^T pinv(Phi_s), Phi_s the
// paired model modes at the sensors, unit generalised mass: Phi_s^T M_s Phi_s = I).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/network/network_modes.hpp"

namespace holzer {

/// The largest coordinate range of the network's nodes (1 for a single node): a length scale.
double NetworkExtent(const Network<double>& net);

/// A mode's motion at `nodes` (all when empty) as one vector for the MAC: each node's
/// translations, then its rotations times `length` (e.g. NetworkExtent), so that every entry is
/// a length and torsion modes, which move nodes on their axis by rotation only, are seen.
Eigen::VectorXd MacVector(const NetworkMode& mode, double length,
                          const std::vector<int>& nodes = {});

/// (a . b)^2 / (|a|^2 |b|^2); NaN when either is zero.
double Mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

struct ModeCorrelation {
  /// Model modes (columns) at the sensors (rows).
  Eigen::MatrixXd model_at_sensors;
  /// MAC_ij between measured mode i and model mode j (rigid modes: 0).
  Eigen::MatrixXd mac;
  /// Per measured mode the model mode paired with it (largest MAC first, each model mode at
  /// most once, elastic modes only), -1 when none is left.
  std::vector<int> pair;
  /// COMAC per sensor over the pairs: (sum |phi_t phi_a|)^2 / (sum phi_t^2 sum phi_a^2), each
  /// measured shape scaled to its pair by the modal scale factor.
  Eigen::VectorXd comac;
  /// Cross-orthogonality phi_t,i^T M_s phi_a,pair(j) of the measured shapes (unit mass in M_s,
  /// sign of their pair) against the paired model modes; empty when there are fewer sensors
  /// than pairs (M_s not defined).
  Eigen::MatrixXd cross_orthogonality;
};

/// The correlation of measured shapes (sensors x measured modes) with the modes of net. Throws
/// std::invalid_argument naming a sensor whose node is not in the network.
ModeCorrelation CorrelateModes(const Network<double>& net, const std::vector<NetworkMode>& modes,
                               const std::vector<std::string>& sensors,
                               const Eigen::MatrixXd& measured);

}  // namespace holzer
