// The tails' end stiffness (core/network/network_tails.hpp), instantiated once per scalar.
#include "core/network/network_tails.hpp"

namespace holzer {

bool NetworkTailRadiates(const Network<double>& net, int tail, double omega) {
  const auto [re, im] = LocalTailStiffness(net.tails[tail], omega, TailSolvedMotions(net, tail));
  return im.cwiseAbs().maxCoeff() > 0.0;
}

std::string NetworkTailAtCutOff(const Network<double>& net, int tail, double omega) {
  const MotionSet motions = TailSolvedMotions(net, tail);
  const Section<double>& s = net.tails[tail].section;
  for (const MemberMotion p : {MemberMotion::kBendingX, MemberMotion::kBendingY}) {
    if (!motions[static_cast<int>(p)]) continue;
    const BendingPlane<double> plane = PlaneOf(s, p);
    if (plane.m * omega * omega - plane.k == 0.0)
      return "network '" + net.name + "': tail '" + net.tails[tail].name + "' is at its cut-off " +
             "sqrt(k / m) = " + std::to_string(omega) + " rad/s in bending (" +
             (p == MemberMotion::kBendingX ? "EIx" : "EIy") +
             "): there is no bounded response at that frequency";
  }
  return "";
}

HOLZER_INSTANTIATE(HOLZER_NETWORK_TAIL_INSTANCES, double)
HOLZER_INSTANTIATE(HOLZER_NETWORK_TAIL_INSTANCES, Dual)

}  // namespace holzer
