// Exact derivatives of natural frequencies and mass-normalised mode shapes at a sensor with
// respect to physical parameters, by implicit differentiation of K(omega; p) u = 0.
#pragma once

#include <string>
#include <vector>

#include "core/modes.hpp"
#include "core/scalars.hpp"
#include "core/transient.hpp"

namespace holzer {

/// A point on the structure: member index and distance x from its first end.
struct SensorLocation {
  int member = 0;
  double x = 0.0;
};

/// w_i and Y_i(sensor) of the given simple natural frequencies as Duals whose derivative
/// directions are the named parameters (at most kMaxDerivatives names). Y_i is normalised to
/// unit generalised mass; its derivative includes the change of the normalisation.
SensorModes<Dual> SensorModesWithDerivatives(DynamicStiffnessOperator& op,
                                             const std::vector<double>& omega,
                                             const SensorLocation& sensor,
                                             const std::vector<std::string>& names);

/// The same values in double (no derivatives).
SensorModes<double> SensorModeValues(DynamicStiffnessOperator& op, const std::vector<double>& omega,
                                     const SensorLocation& sensor);

}  // namespace holzer
