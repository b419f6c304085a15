// The Euler-Bernoulli member and the member with an axial force on Dual, instantiated once (a
// unit per scalar: the two halves, about 30 s and 9 s, compile side by side).
#include "core/euler_beam.hpp"

namespace holzer {

StiffnessCoefficients<Dual> DynamicStiffnessCoefficients(const Dual& q) {
  const StiffnessCoefficients<Dual1> f =
      DynamicStiffnessCoefficients<Dual1>(Dual1(q.value(), 1, 0));
  auto chain = [&q](const Dual1& v) {
    return Dual(v.value(), DualVector(q.derivatives() * v.derivatives()(0)));
  };
  return {chain(f.f1), chain(f.f2), chain(f.f3), chain(f.f4), chain(f.f5), chain(f.f6)};
}

HOLZER_INSTANTIATE(HOLZER_EULER_BEAM_INSTANCES, Dual)
HOLZER_INSTANTIATE(HOLZER_AXIAL_BEAM_INSTANCES, Dual)

}  // namespace holzer
