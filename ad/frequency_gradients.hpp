// Exact gradients of natural frequencies by implicit differentiation at the converged root
// (no dual numbers inside the root finder). See frequency_gradients.cpp for the derivation.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/frequencies.hpp"

namespace holzer {

/// d omega / d p_k (rad/s per unit of p_k) of the simple natural frequency omega of op's model
/// for the named parameters (NAME.PROPERTY), on the one engine (frequency_gradients.cpp).
/// Throws std::invalid_argument for an unknown name.
Eigen::VectorXd FrequencyGradient(DynamicStiffnessOperator& op, double omega,
                                  const std::vector<std::string>& names);

/// Gradients of every frequency of a result (rows: modes, columns: names). Repeated roots
/// (multiplicity > 1) and zero frequencies get NaN rows: their derivatives are directional and
/// not defined by a single vector.
Eigen::MatrixXd FrequencyGradients(DynamicStiffnessOperator& op, const FrequencyResult& result,
                                   const std::vector<std::string>& names);

}  // namespace holzer
