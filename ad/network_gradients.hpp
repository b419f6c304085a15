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
/// direction is reserved for omega); `net` is its value. d_omega is n_modes x np.
Eigen::MatrixXd NetworkFrequencyDerivativesSeeded(const Network<double>& net,
                                                  const Network<Dual>& seeded, int np,
                                                  const NetworkModes& modes,
                                                  std::vector<bool>* directional = nullptr);

}  // namespace holzer
