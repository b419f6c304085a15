// The Euler-Bernoulli member (core/euler_beam.hpp) and the member with an axial force
// (core/axial_beam.hpp) on double, instantiated once. The Dual instances are in
// core/euler_beam_dual.cpp.
#include "core/euler_beam.hpp"

namespace holzer {

HOLZER_INSTANTIATE(HOLZER_EULER_BEAM_INSTANCES, double)
HOLZER_INSTANTIATE(HOLZER_AXIAL_BEAM_INSTANCES, double)

}  // namespace holzer
