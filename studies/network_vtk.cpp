#include "studies/network_vtk.hpp"

#include <fmt/format.h>

#include <vector>

#include "core/network/network_response.hpp"

namespace holzer {

MemberSamples SampleMembers(const Network<double>& net, int per_member) {
  MemberSamples out;
  out.per_member = per_member;
  const int k = per_member;
  for (int m = 0; m < static_cast<int>(net.members.size()); ++m) {
    const MemberGeometry<double> g = Geometry(net, m);
    for (int i = 0; i < k; ++i) {
      out.points.push_back({m, g.L * i / (k - 1), -1});
      out.positions.push_back(g.end_a + (g.end_b - g.end_a) * (static_cast<double>(i) / (k - 1)));
    }
  }
  return out;
}

void WriteNetworkVtk(std::ostream& out, const Network<double>& net, const std::string& title,
                     const NetworkMode* mode) {
  constexpr int k = kVtkMemberSamples;
  const int n_members = static_cast<int>(net.members.size());
  const MemberSamples samples = SampleMembers(net);
  const std::vector<NetworkMemberPoint>& points = samples.points;
  const std::vector<Eigen::Vector3d>& positions = samples.positions;
  // The title line of the format holds at most 256 characters and no newline.
  std::string line = title.substr(0, 250);
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  out << "# vtk DataFile Version 3.0\n" << line << "\nASCII\nDATASET POLYDATA\n";
  out << fmt::format("POINTS {} double\n", positions.size());
  for (const Eigen::Vector3d& p : positions)
    out << fmt::format("{:.17g} {:.17g} {:.17g}\n", p.x(), p.y(), p.z());
  out << fmt::format("LINES {} {}\n", n_members, n_members * (k + 1));
  for (int m = 0; m < n_members; ++m) {
    out << k;
    for (int i = 0; i < k; ++i) out << " " << m * k + i;
    out << "\n";
  }
  if (!mode) return;
  const Eigen::MatrixXd q = NetworkModeAtPoints(net, *mode, points);
  out << fmt::format("POINT_DATA {}\n", positions.size());
  for (const auto& [name, column] : {std::pair{"displacement", 0}, std::pair{"rotation", 3}}) {
    out << "VECTORS " << name << " double\n";
    for (Eigen::Index r = 0; r < q.rows(); ++r)
      out << fmt::format("{:.17g} {:.17g} {:.17g}\n", q(r, column), q(r, column + 1),
                         q(r, column + 2));
  }
}

}  // namespace holzer
