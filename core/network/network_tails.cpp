// The tails' end stiffness (core/network/network_tails.hpp), instantiated once per scalar.
#include "core/network/network_tails.hpp"

namespace holzer {

bool NetworkTailRadiates(const Network<double>& net, int tail, double omega) {
  const auto [re, im] = LocalTailStiffness(net.tails[tail], omega, TailSolvedMotions(net, tail));
  return im.cwiseAbs().maxCoeff() > 0.0;
}

HOLZER_INSTANTIATE(HOLZER_NETWORK_TAIL_INSTANCES, double)
HOLZER_INSTANTIATE(HOLZER_NETWORK_TAIL_INSTANCES, Dual)

}  // namespace holzer
