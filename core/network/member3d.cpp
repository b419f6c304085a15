// The 3-D member's motions (core/network/member3d.hpp), instantiated once for every scalar.
#include "core/network/member3d.hpp"

namespace holzer {

HOLZER_INSTANTIATE(HOLZER_MEMBER3D_INSTANCES, double)
HOLZER_INSTANTIATE(HOLZER_MEMBER3D_INSTANCES, Dual)

}  // namespace holzer
