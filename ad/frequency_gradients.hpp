// Exact gradients of natural frequencies by implicit differentiation at the converged root
// (no dual numbers inside the root finder). See frequency_gradients.cpp for the derivation.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/frequencies.hpp"

namespace holzer {

/// d omega / d p_k (rad/s per unit of p_k) of the simple natural frequency omega for the named
/// parameters (NAME.PROPERTY). One Dual evaluation of u^T K u per chunk of
/// kMaxDerivatives - 1 parameters. Throws std::invalid_argument for an unknown name.
Eigen::VectorXd FrequencyGradient(DynamicStiffnessOperator& op, double omega,
                                  const std::vector<std::string>& names);

/// Gradients of every frequency of a result (rows: modes, columns: names). Repeated roots
/// (multiplicity > 1) and zero frequencies get NaN rows: their derivatives are directional and
/// not defined by a single vector.
Eigen::MatrixXd FrequencyGradients(DynamicStiffnessOperator& op, const FrequencyResult& result,
                                   const std::vector<std::string>& names);

/// Generalised mass of the mode at omega for the unit null vector u of the subdivided
/// structure: m = -u^T (dK/domega) u / (2 omega) (= the integral of m w^2 plus the bodies).
double GeneralizedMassFromStiffness(DynamicStiffnessOperator& op, double omega,
                                    const Eigen::VectorXd& u_structure);

}  // namespace holzer
