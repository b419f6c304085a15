// A network and its mode shapes as VTK legacy files (ASCII POLYDATA) that ParaView opens and
// animates (Warp By Vector on "displacement"): each member a polyline of points sampled along
// it (its ends with their offsets, and samples - 1 interior points), the same points for every
// mode; a mode's file carries the displacement and rotation (global axes, unit generalised
// mass) at each point from the member's exact field (NetworkModeAtPoints).
#pragma once

#include <Eigen/Core>
#include <ostream>
#include <string>
#include <vector>

#include "core/network/network_modes.hpp"
#include "core/network/network_response.hpp"

namespace holzer {

/// Points per member in the files and drawings (ends included).
inline constexpr int kVtkMemberSamples = 9;

/// Each member's points at s = L i / (k - 1), i = 0..k-1 (member m's at m k .. m k + k - 1),
/// and their positions (between the ends, offsets included): where the files and the report's
/// drawings (studies/sensitivity_report.cpp) show the exact field.
struct MemberSamples {
  std::vector<NetworkMemberPoint> points;
  std::vector<Eigen::Vector3d> positions;
  int per_member = kVtkMemberSamples;
};
MemberSamples SampleMembers(const Network<double>& net, int per_member = kVtkMemberSamples);

/// The network's geometry; with mode (not null), its shape as point data.
void WriteNetworkVtk(std::ostream& out, const Network<double>& net, const std::string& title,
                     const NetworkMode* mode = nullptr);

}  // namespace holzer
