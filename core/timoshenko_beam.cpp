// The Timoshenko member (core/timoshenko_beam.hpp) on double, instantiated once (Dual's in
// core/timoshenko_beam_dual.cpp).
#include "core/timoshenko_beam.hpp"

namespace holzer {

HOLZER_INSTANTIATE(HOLZER_TIMOSHENKO_BEAM_INSTANCES, double)

}  // namespace holzer
