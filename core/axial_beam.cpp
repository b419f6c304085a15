// The member with an axial force (core/axial_beam.hpp) on double, instantiated once, and its
// member count. The Dual instances are in core/euler_beam_dual.cpp.
#include "core/axial_beam.hpp"

#include <cmath>

namespace holzer {

HOLZER_INSTANTIATE(HOLZER_AXIAL_BEAM_INSTANCES, double)

int AxialClampedEndCount(const BeamProperties<double>& p, double omega) {
  double q = BeamFrequencyParameter(p, omega), n = AxialParameter(p);
  long long count = 0, weight = 1;
  for (int level = 0; level < 40; ++level) {  // 16^40: |s| L up to 1e12
    const double bound = ClampedEigenvalueLowerBound(n);
    if (q < bound - 1e-9 * std::abs(bound)) break;
    q /= 16.0;
    n /= 4.0;
    const StiffnessCoefficients<double> f = AxialStiffnessCoefficients(q, n);
    count += weight * ((f.f1 < 0.0 ? 1 : 0) + (f.f3 < 0.0 ? 1 : 0));
    weight *= 2;
  }
  return static_cast<int>(count);
}

double AxialWavenumberLength(const BeamProperties<double>& p, double omega) {
  return std::sqrt(
      axial_detail::MaxRootSquared(BeamFrequencyParameter(p, omega), AxialParameter(p)));
}

}  // namespace holzer
