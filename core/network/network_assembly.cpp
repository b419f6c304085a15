#include "core/network/network_assembly.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace holzer {

NetworkDofMap NumberNetworkDofs(const Network<double>& net) {
  NetworkDofMap dofs;
  const int n = static_cast<int>(net.nodes.size());
  dofs.node_dof.assign(n, {-1, -1, -1, -1, -1, -1});
  std::vector<std::array<bool, 6>> fixed(n, std::array<bool, 6>{});
  for (const NetworkSupport& s : net.supports) fixed[s.node] = s.fixed;
  int next = 0;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 6; ++k)
      if (!fixed[i][k]) dofs.node_dof[i][k] = next++;
  dofs.n_dofs = next;
  return dofs;
}

double NetworkBendingWaveLength(const Section<double>& s, double L, double omega) {
  const double w2 = omega * omega;
  // As MemberWaveLength (core/network/member3d.hpp) without the rods: the larger root k^2 of
  // EI k^4 - F0 k^2 - m w^2 = 0 (Euler with preload), and for Timoshenko planes the largest of
  // the Euler, shear and rotary wavenumbers (m w^2 / EI)^(1/4), w sqrt(m / kGA),
  // w sqrt(rI / EI), which bound both of its spectra's.
  auto bending = [&](double EI, double kGA, double rI) {
    if (IsTimoshenko(kGA))
      return std::max(
          {std::pow(s.m * w2 / EI, 0.25), std::sqrt(s.m * w2 / kGA), std::sqrt(rI * w2 / EI)});
    const double k2 = (s.F0 + std::sqrt(s.F0 * s.F0 + 4.0 * EI * s.m * w2)) / (2.0 * EI);
    return std::sqrt(std::abs(k2));
  };
  return L * std::max(bending(s.EIx, s.kGAx, s.rIx), bending(s.EIy, s.kGAy, s.rIy));
}

std::vector<int> NetworkSubdivisionCounts(const Network<double>& net, double omega) {
  std::vector<int> counts;
  counts.reserve(net.members.size());
  for (size_t i = 0; i < net.members.size(); ++i) {
    const MemberGeometry<double> g = Geometry(net, static_cast<int>(i));
    const double lambda = NetworkBendingWaveLength(net.members[i].section, g.L, omega);
    const double pieces = std::ceil(lambda / kNetworkSubdivisionLambda);
    counts.push_back(static_cast<int>(std::clamp(pieces, 1.0, double(kNetworkMaxSubdivisions))));
  }
  return counts;
}

std::pair<int, double> NetworkRodDeterminant(const Network<double>& net, double omega) {
  int sign = 1;
  double log_abs = 0.0;
  for (size_t i = 0; i < net.members.size(); ++i) {
    const Section<double>& s = net.members[i].section;
    const double L = Geometry(net, static_cast<int>(i)).L;
    for (const double x : {std::abs(omega) * L * std::sqrt(s.m / s.EA),
                           std::abs(omega) * L * std::sqrt(s.Ip / s.GJ)}) {
      if (x < 1e-4) continue;  // sin x / x = 1 - x^2 / 6 + ...: log below 2e-9, positive
      const double f = std::sin(x) / x;
      if (f == 0.0) return {0, -std::numeric_limits<double>::infinity()};
      if (f < 0.0) sign = -sign;
      log_abs += std::log(std::abs(f));
    }
  }
  return {sign, log_abs};
}

std::array<int, 12> MemberDofIndices(const Network<double>& net, const NetworkDofMap& dofs,
                                     int member) {
  std::array<int, 12> g;
  for (int k = 0; k < 6; ++k) {
    g[k] = dofs.node_dof[net.members[member].node_a][k];
    g[6 + k] = dofs.node_dof[net.members[member].node_b][k];
  }
  return g;
}

int NetworkRigidBodyModeCount(const Network<double>& net) {
  const int n = static_cast<int>(net.nodes.size());
  // Connected parts by union-find over the members.
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& m : net.members) parent[find(m.node_a)] = find(m.node_b);
  std::vector<std::array<bool, 6>> held(n, std::array<bool, 6>{});
  for (const auto& s : net.supports)
    for (int k = 0; k < 6; ++k) held[s.node][k] = held[s.node][k] || s.fixed[k];
  for (const auto& s : net.springs)
    for (int k = 0; k < 6; ++k) held[s.node][k] = held[s.node][k] || s.k(k) > 0.0;
  int rigid = 0;
  for (int root = 0; root < n; ++root) {
    if (find(root) != root) continue;
    // Rows: each held DOF of a node of this part, as a function of the rigid motion
    // (a, theta): u = a + theta x x, r = theta.
    std::vector<Eigen::Matrix<double, 1, 6>> rows;
    double scale = 1.0;
    for (int i = 0; i < n; ++i)
      if (find(i) == root) scale = std::max(scale, net.nodes[i].x.cwiseAbs().maxCoeff());
    for (int i = 0; i < n; ++i) {
      if (find(i) != root) continue;
      Eigen::Matrix<double, 6, 6> map = Eigen::Matrix<double, 6, 6>::Identity();
      map.topRightCorner<3, 3>() = -Skew(Eigen::Vector3d(net.nodes[i].x / scale));
      for (int k = 0; k < 6; ++k)
        if (held[i][k]) rows.push_back(map.row(k));
    }
    int rank = 0;
    if (!rows.empty()) {
      Eigen::MatrixXd C(rows.size(), 6);
      for (size_t r = 0; r < rows.size(); ++r) C.row(r) = rows[r];
      Eigen::FullPivLU<Eigen::MatrixXd> lu(C);
      lu.setThreshold(1e-12);
      rank = static_cast<int>(lu.rank());
    }
    rigid += 6 - rank;
  }
  return rigid;
}

double NetworkCharacteristicFrequency(const Network<double>& net) {
  double w = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < net.members.size(); ++i) {
    const Section<double>& s = net.members[i].section;
    const double L = Geometry(net, static_cast<int>(i)).L;
    const double bend = std::sqrt(std::min(s.EIx, s.EIy) / s.m) / (L * L);
    const double axial = std::sqrt(s.EA / s.m) / L, torsion = std::sqrt(s.GJ / s.Ip) / L;
    w = std::min({w, bend, axial, torsion});
  }
  return w;
}

}  // namespace holzer
