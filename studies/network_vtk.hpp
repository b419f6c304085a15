// A network and its mode shapes as VTK legacy files (ASCII POLYDATA) that ParaView opens and
// animates (Warp By Vector on "displacement"): each member a polyline of points sampled along
// it (its ends with their offsets, and samples - 1 interior points), the same points for every
// mode; a mode's file carries the displacement and rotation (global axes, unit generalised
// mass) at each point from the member's exact field (NetworkModeAtPoints).
#pragma once

#include <ostream>
#include <string>

#include "core/network/network_modes.hpp"

namespace holzer {

/// Points per member in the files (ends included).
inline constexpr int kVtkMemberSamples = 9;

/// The network's geometry; with mode (not null), its shape as point data.
void WriteNetworkVtk(std::ostream& out, const Network<double>& net, const std::string& title,
                     const NetworkMode* mode = nullptr);

}  // namespace holzer
