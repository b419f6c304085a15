// The Euler-Bernoulli member (core/euler_beam.hpp) on double, instantiated once. The Dual
// instances are in core/euler_beam_dual.cpp, the axial member's in core/axial_beam.cpp.
#include "core/euler_beam.hpp"

namespace holzer {

HOLZER_INSTANTIATE(HOLZER_EULER_BEAM_INSTANCES, double)

}  // namespace holzer
