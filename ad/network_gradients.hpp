// Exact derivatives of a network's natural frequencies with respect to named parameters, by
// implicit differentiation at each root (seed 000's sensitivity functions; DESIGN "The
// scalar"): for a simple root with unit-mass shape u,
//   d omega / d p = -(u^T K_p u) / (u^T K_omega u);
// for a root of multiplicity r with basis U the derivative is not one number but r
// directional derivatives: the eigenvalues lambda of U^T K_p U x = lambda (-U^T K_omega U) x
// (the rates of the r branches split off by a change of p alone), ascending.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/network/network_modes.hpp"
#include "core/status.hpp"

namespace holzer {

struct NetworkFrequencyGradients {
  std::vector<std::string> names;
  /// d omega_i / d p_j (rad/s per unit of p_j); for a repeated root, its modes carry the
  /// directional derivatives in ascending order (see `directional`); rigid modes: 0.
  Eigen::MatrixXd d_omega;
  /// Per mode: true when the root is repeated and the entries are directional derivatives.
  std::vector<bool> directional;
};

/// Derivatives of every mode in `modes` (computed on `net`) with respect to `names`: any of
/// net.ParameterNames(), or with `seed` the names it seeds (a planar file's: LoadedModel::Seeder).
/// Throws std::invalid_argument on an unknown name.
NetworkFrequencyGradients NetworkFrequencyDerivatives(const Network<double>& net,
                                                      const NetworkModes& modes,
                                                      const std::vector<std::string>& names,
                                                      const NetworkSeeder& seed = nullptr);

/// The same for np directions carried by a network whose parameters are Duals of width np + 1
/// (any functions of np unknowns, e.g. several members sharing one estimated EI; the last
/// direction is not used); `net` is its value; the modes at unit generalised mass
/// (ComputeNetworkModes, NetworkModeAt). d_omega is n_modes x np. Only the members, bodies and
/// springs whose K carries a derivative are evaluated on duals.
Eigen::MatrixXd NetworkFrequencyDerivativesSeeded(const Network<double>& net,
                                                  const Network<Dual>& seeded, int np,
                                                  const NetworkModes& modes,
                                                  std::vector<bool>* directional = nullptr);

/// A mode's twelve quantities at points (NetworkModeAtPoints) and their exact derivatives.
struct NetworkModePointGradients {
  ComputationStatus status = ComputationStatus::kSuccess;
  std::string message;
  std::vector<std::string> names;
  double omega = 0.0;
  Eigen::RowVectorXd d_omega;             ///< d omega / d names
  Eigen::MatrixXd values;                 ///< points x 12, unit generalised mass
  std::vector<Eigen::MatrixXd> d_values;  ///< per point, 12 x names
  double generalised_mass = 1.0;          ///< of the shape, by the kinetic energy (check: 1)
};

/// The kinetic-energy mass of a shape u (on the DOFs of dofs) of a structure at omega: the sum
/// over its pieces of int (m |u|^2 + Ip rz^2 + rIx ry^2 + rIy rx^2) dz (local axes; 8-point
/// Gauss-Legendre on the exact field of each piece, PieceStateAt: pieces of bending wavenumber
/// x length <= 2.5 make it exact to rounding) plus u^T M u of the bodies. For a network
/// without appendages it equals the generalised mass -u^T K_omega u / (2 omega) at a root.
/// Throws std::invalid_argument for a member with an appendage (its mass depends on omega).
template <class T, class Vector>
T NetworkKineticMass(const Network<T>& structure, const NetworkDofMap& dofs, const T& omega,
                     const Vector& u);

/// The derivatives of the simple mode `mode` of `net` (ComputeNetworkModes) at `points` with
/// respect to `names` (network parameters, or those `seed` seeds), the shape kept at unit
/// generalised mass and its sign: implicit differentiation of K(omega; p) u = 0 (Nelson's
/// method with a bordered matrix: [K, M u; (M u)^T, 0] [u'; c] = [-(K_p + K_omega omega') u; 0]
/// with omega' = -(u^T K_p u) / (u^T K_omega u) and M u = -K_omega u / (2 omega)), the
/// normalisation differentiated through NetworkKineticMass on dual numbers, then the points'
/// states on dual numbers from the exact fields (a point stays at its distance s from the
/// member's end a as lengths change, except a point at end b, s = L, which moves with that
/// end: the member's end node). A rigid or repeated mode (no unique shape
/// derivative), or a network with appendages, gives a status and a message.
NetworkModePointGradients NetworkModePointDerivatives(const Network<double>& net,
                                                      const NetworkMode& mode,
                                                      const std::vector<NetworkMemberPoint>& points,
                                                      const std::vector<std::string>& names,
                                                      const NetworkSeeder& seed = nullptr);

/// NetworkSensorModes with the frequencies' and shapes' derivatives with respect to `names`
/// (network parameters, or those `seed` seeds; at most kMaxDerivatives) as Duals, from
/// NetworkModePointDerivatives: the transient response (core/transient.hpp) evaluated on them
/// is differentiated exactly. Throws std::runtime_error with the message where a mode has no
/// shape derivative (rigid, repeated) and std::invalid_argument on bad input.
SensorModes<Dual> NetworkSensorModesWithDerivatives(const Network<double>& net,
                                                    const std::vector<NetworkMode>& modes,
                                                    const NetworkMemberPoint& point,
                                                    const Eigen::Vector3d& direction,
                                                    const std::vector<std::string>& names,
                                                    const NetworkSeeder& seed = nullptr);

}  // namespace holzer
