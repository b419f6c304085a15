#include "core/network/network_assembly.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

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
      if (net.solved[k] && !fixed[i][k]) dofs.node_dof[i][k] = next++;
  dofs.n_dofs = next;
  return dofs;
}

double NetworkBendingWaveLength(const Section<double>& section, double L, double omega,
                                const MotionSet& motions) {
  // With an appendage: the effective section's |m| (negative in a band gap).
  Section<double> s = EffectiveSection(section, omega);
  s.m = std::abs(s.m);
  const double w2 = omega * omega;
  // The largest |k^2| of EI k^4 - N k^2 - (m w^2 - k_f) = 0 (Euler with preload and
  // foundation, N = F0 + G; |k^2| = sqrt((k_f - m w^2) / EI) for a complex pair), and for
  // Timoshenko planes the largest of the Euler, shear and rotary wavenumbers
  // (m w^2 / EI)^(1/4), w sqrt(m / kGA), w sqrt(rI / EI), which bound both of its spectra's.
  auto bending = [&](MemberMotion motion) {
    const BendingPlane<double> p = PlaneOf(s, motion);
    if (IsTimoshenko(p.kGA))
      return std::max({std::pow(p.m * w2 / p.EI, 0.25), std::sqrt(p.m * w2 / p.kGA),
                       std::sqrt(p.rI * w2 / p.EI)});
    const double N = p.F0 + p.G, a = p.m * w2 - p.k;
    const double disc = N * N + 4.0 * p.EI * a;
    const double k2 = disc >= 0.0 ? (N + std::sqrt(disc)) / (2.0 * p.EI) : std::sqrt(-a / p.EI);
    return std::sqrt(std::abs(k2));
  };
  double largest = 0.0;
  for (const MemberMotion p : {MemberMotion::kBendingX, MemberMotion::kBendingY})
    if (motions[static_cast<int>(p)]) largest = std::max(largest, bending(p));
  return L * largest;
}

std::vector<MemberFrame> MemberFrames(const Network<double>& net) {
  std::vector<MemberFrame> frames;
  frames.reserve(net.members.size());
  for (size_t i = 0; i < net.members.size(); ++i) {
    const int m = static_cast<int>(i);
    const MemberGeometry<double> g = Geometry(net, m);
    frames.push_back({g.L, SolvedMotions(net, MemberTransformation(net, m, g))});
  }
  return frames;
}

std::vector<int> NetworkSubdivisionCounts(const Network<double>& net,
                                          const std::vector<MemberFrame>& frames, double omega) {
  std::vector<int> counts;
  counts.reserve(net.members.size());
  for (size_t i = 0; i < net.members.size(); ++i) {
    const double lambda =
        NetworkBendingWaveLength(net.members[i].section, frames[i].L, omega, frames[i].motions);
    const double pieces = std::ceil(lambda / kNetworkSubdivisionLambda);
    counts.push_back(static_cast<int>(std::clamp(pieces, 1.0, double(kNetworkMaxSubdivisions))));
  }
  return counts;
}

std::pair<int, double> MemberRodDeterminant(const Section<double>& section,
                                            const MemberFrame& frame, double omega) {
  int sign = 1;
  double log_abs = 0.0;
  const Section<double> s = EffectiveSection(section, omega);
  for (const MemberMotion motion : {MemberMotion::kAxial, MemberMotion::kTorsion}) {
    if (!frame.motions[static_cast<int>(motion)]) continue;
    const auto [S, mu, k] = RodOf(s, motion);
    const double x2 = RodFrequencyParameter(S, mu, k, frame.L, omega);
    const double x = std::sqrt(std::abs(x2));
    if (x < 1e-4) continue;  // sin x / x = 1 - x^2 / 6 + ...: log below 2e-9, positive
    if (x2 < 0.0) {
      // Below the foundation's cut-off or in an appendage's band gap: the hyperbolic rod,
      // sinh x / x > 0 (log without overflow).
      log_abs += x - std::log(2.0 * x) + std::log1p(-std::exp(-2.0 * x));
      continue;
    }
    const double f = std::sin(x) / x;
    if (f == 0.0) return {0, -std::numeric_limits<double>::infinity()};
    if (f < 0.0) sign = -sign;
    log_abs += std::log(std::abs(f));
  }
  return {sign, log_abs};
}

namespace {

/// The parts' nodes by union-find over the members (ordered by first node) and, per node,
/// which DOFs supports or springs (stiffness > 0) hold.
struct Topology {
  std::vector<std::vector<int>> parts;
  std::vector<std::array<bool, 6>> held;
};

Topology FindTopology(const Network<double>& net) {
  const int n = static_cast<int>(net.nodes.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& m : net.members) parent[find(m.node_a)] = find(m.node_b);
  Topology t;
  t.held.assign(n, std::array<bool, 6>{});
  for (const auto& s : net.supports)
    for (int k = 0; k < 6; ++k) t.held[s.node][k] = t.held[s.node][k] || s.fixed[k];
  for (const auto& s : net.springs)
    for (int k = 0; k < 6; ++k) t.held[s.node][k] = t.held[s.node][k] || s.k(k) > 0.0;
  // A plane network's unsolved DOFs are zero: its rigid motions are the in-plane ones.
  for (auto& held : t.held)
    for (int k = 0; k < 6; ++k) held[k] = held[k] || !net.solved[k];
  std::vector<int> part_of_root(n, -1);
  for (int i = 0; i < n; ++i) {
    const int root = find(i);
    if (part_of_root[root] < 0) {
      part_of_root[root] = static_cast<int>(t.parts.size());
      t.parts.emplace_back();
    }
    t.parts[part_of_root[root]].push_back(i);
  }
  return t;
}

/// The rows (a, theta') that a member's foundation adds to FreeRigidMotions' constraints: the
/// rigid motion must not strain it. A Winkler foundation along e (kx, ky, kz) holds the
/// displacement e . (a + theta x p) at both end points p (it is linear along the member), a
/// torsional one (krz) the rotation theta . e_z, and a Pasternak layer the slope of its plane's
/// deflection, (theta x e_z) . e_x = theta . e_y for Gx and -theta . e_x for Gy.
using RigidRow = Eigen::Matrix<double, 1, 6>;

/// The row of (a, theta') that gives the displacement along e of the point p under the rigid
/// motion, e . (a + theta x p), with theta = theta' / scale.
RigidRow TranslationRow(const Eigen::Vector3d& e, const Eigen::Vector3d& p, double scale) {
  RigidRow row;
  row << e.transpose(), (p / scale).cross(e).transpose();
  return row;
}

/// The row that gives the rotation about e, theta . e.
RigidRow RotationRow(const Eigen::Vector3d& e) {
  RigidRow row;
  row << Eigen::RowVector3d::Zero(), e.transpose();
  return row;
}

void AddFoundationRows(const Network<double>& net, int member, double scale,
                       std::vector<RigidRow>* rows) {
  const Section<double>& s = net.members[member].section;
  const MemberGeometry<double> g = Geometry(net, member);
  auto translation = [&](const Eigen::Vector3d& e) {
    for (const Eigen::Vector3d& p : {g.end_a, g.end_b})
      rows->push_back(TranslationRow(e, p, scale));
  };
  const Eigen::Vector3d ex = g.R.row(0).transpose(), ey = g.R.row(1).transpose();
  const Eigen::Vector3d ez = g.R.row(2).transpose();
  if (s.kx > 0.0) translation(ex);
  if (s.ky > 0.0) translation(ey);
  if (s.kz > 0.0) translation(ez);
  if (s.krz > 0.0) rows->push_back(RotationRow(ez));
  if (s.Gx > 0.0) rows->push_back(RotationRow(ey));
  if (s.Gy > 0.0) rows->push_back(RotationRow(ex));
}

/// The rows a tail's foundations add: statically a tail on a Winkler foundation k along e_x
/// (e_y) holds its start's deflection along e_x and its slope, the rotation about e_y (e_x); kz
/// the axial displacement, krz the torsional rotation (its static end stiffness is positive
/// definite there, and zero without the foundation).
void AddTailFoundationRows(const Network<double>& net, int tail, double scale,
                           std::vector<RigidRow>* rows) {
  const Section<double>& s = net.tails[tail].section;
  const TailGeometry<double> g = TailFrame(net, tail);
  const Eigen::Vector3d ex = g.R.row(0).transpose(), ey = g.R.row(1).transpose();
  const Eigen::Vector3d ez = g.R.row(2).transpose();
  if (s.kx > 0.0) rows->insert(rows->end(), {TranslationRow(ex, g.start, scale), RotationRow(ey)});
  if (s.ky > 0.0) rows->insert(rows->end(), {TranslationRow(ey, g.start, scale), RotationRow(ex)});
  if (s.kz > 0.0) rows->push_back(TranslationRow(ez, g.start, scale));
  if (s.krz > 0.0) rows->push_back(RotationRow(ez));
}

/// The rigid motions of one part that its held DOFs and its members' foundations leave free,
/// as columns (a, theta) of a 6 x r matrix: node i moves by u = a + theta x x_i, r = theta.
/// The held DOFs and the foundations (AddFoundationRows) give the rows of C (a, theta') = 0
/// with theta' = s theta, s the part's size (rows of one scale); r = 6 - rank C, the kernel by
/// full-pivoting LU with threshold 1e-12.
Eigen::MatrixXd FreeRigidMotions(const Network<double>& net, const std::vector<int>& nodes,
                                 const std::vector<std::array<bool, 6>>& held) {
  double scale = 1.0;
  for (int i : nodes) scale = std::max(scale, net.nodes[i].x.cwiseAbs().maxCoeff());
  std::vector<Eigen::Matrix<double, 1, 6>> rows;
  for (int i : nodes) {
    Eigen::Matrix<double, 6, 6> map = Eigen::Matrix<double, 6, 6>::Identity();
    map.topRightCorner<3, 3>() = -Skew(Eigen::Vector3d(net.nodes[i].x / scale));
    for (int k = 0; k < 6; ++k)
      if (held[i][k]) rows.push_back(map.row(k));
  }
  for (size_t m = 0; m < net.members.size(); ++m)
    if (std::binary_search(nodes.begin(), nodes.end(), net.members[m].node_a))
      AddFoundationRows(net, static_cast<int>(m), scale, &rows);
  for (size_t t = 0; t < net.tails.size(); ++t)
    if (std::binary_search(nodes.begin(), nodes.end(), net.tails[t].node))
      AddTailFoundationRows(net, static_cast<int>(t), scale, &rows);
  Eigen::MatrixXd kernel = Eigen::MatrixXd::Identity(6, 6);
  if (!rows.empty()) {
    Eigen::MatrixXd C(rows.size(), 6);
    for (size_t r = 0; r < rows.size(); ++r) C.row(r) = rows[r];
    Eigen::FullPivLU<Eigen::MatrixXd> lu(C);
    lu.setThreshold(1e-12);
    kernel = lu.rank() == 6 ? Eigen::MatrixXd(6, 0) : Eigen::MatrixXd(lu.kernel());
  }
  kernel.bottomRows<3>() /= scale;  // theta = theta' / s
  return kernel;
}

}  // namespace

std::vector<NetworkPart> NetworkParts(const Network<double>& net) {
  const Topology t = FindTopology(net);
  std::vector<NetworkPart> parts;
  for (const std::vector<int>& nodes : t.parts)
    parts.push_back({nodes, static_cast<int>(FreeRigidMotions(net, nodes, t.held).cols())});
  return parts;
}

Eigen::MatrixXd NetworkRigidMotions(const Network<double>& net, const NetworkDofMap& dofs) {
  const Topology t = FindTopology(net);
  std::vector<Eigen::VectorXd> columns;
  for (const std::vector<int>& nodes : t.parts) {
    const Eigen::MatrixXd motions = FreeRigidMotions(net, nodes, t.held);
    for (Eigen::Index j = 0; j < motions.cols(); ++j) {
      const Eigen::Vector3d a = motions.col(j).head<3>(), theta = motions.col(j).tail<3>();
      Eigen::VectorXd u = Eigen::VectorXd::Zero(dofs.n_dofs);
      for (int i : nodes) {
        Eigen::Matrix<double, 6, 1> d;
        d << a + theta.cross(Eigen::Vector3d(net.nodes[i].x)), theta;
        for (int k = 0; k < 6; ++k)
          if (dofs.node_dof[i][k] >= 0) u(dofs.node_dof[i][k]) = d(k);
      }
      columns.push_back(u);
    }
  }
  Eigen::MatrixXd U(dofs.n_dofs, columns.size());
  for (size_t j = 0; j < columns.size(); ++j) U.col(j) = columns[j];
  if (U.cols() == 0) return U;
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(U);
  return qr.householderQ() * Eigen::MatrixXd::Identity(dofs.n_dofs, U.cols());
}

int NetworkRigidBodyModeCount(const Network<double>& net) {
  int rigid = 0;
  for (const NetworkPart& part : NetworkParts(net)) rigid += part.rigid_body_modes;
  return rigid;
}

std::string NetworkTopologyNote(const Network<double>& net) {
  return NetworkTopologyNote(net, NetworkParts(net));
}

std::string NetworkTopologyNote(const Network<double>& net, const std::vector<NetworkPart>& parts) {
  auto modes = [](int r) {
    return std::to_string(r) + (r == 1 ? " rigid-body mode (a zero frequency)"
                                       : " rigid-body modes (zero frequencies)");
  };
  auto state = [&](int r) {
    if (r == 0) return std::string("held");
    return std::string(r == 6 ? "free: " : "under-constrained: ") + modes(r);
  };
  if (parts.size() == 1) {
    const int r = parts[0].rigid_body_modes;
    return r == 0 ? std::string() : "the network is " + state(r);
  }
  constexpr size_t kNamesShown = 8;
  std::string note = "the network has " + std::to_string(parts.size()) + " disconnected parts";
  for (size_t p = 0; p < parts.size(); ++p) {
    const std::vector<int>& nodes = parts[p].nodes;
    std::string names;
    for (size_t k = 0; k < std::min(nodes.size(), kNamesShown); ++k)
      names += (k ? ", " : "") + net.nodes[nodes[k]].name;
    if (nodes.size() > kNamesShown) names += ", ... (" + std::to_string(nodes.size()) + " nodes)";
    note += "; part " + std::to_string(p + 1) + " (node" + (nodes.size() > 1 ? "s " : " ") + names +
            ") is " + state(parts[p].rigid_body_modes);
  }
  return note;
}

double NetworkCharacteristicFrequency(const Network<double>& net) {
  // A massless member's scale is that of its stiffness against the heaviest body instead.
  double body_m = 0.0, body_J = 0.0;
  for (const NetworkBody<double>& b : net.bodies) {
    body_m = std::max(body_m, b.m);
    body_J = std::max({body_J, b.Jxx, b.Jyy, b.Jzz});
  }
  const auto scale = [](double stiffness, double mass, double length, double other_mass,
                        double other_length) {
    if (mass > 0.0) return std::sqrt(stiffness / mass) / length;
    if (other_mass > 0.0) return std::sqrt(stiffness / (other_mass * other_length));
    return std::numeric_limits<double>::infinity();
  };
  double w = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < net.members.size(); ++i) {
    const Section<double>& s = net.members[i].section;
    const double L = Geometry(net, static_cast<int>(i)).L;
    const MotionSet motions = SolvedMotions(net, static_cast<int>(i));
    using M = MemberMotion;
    const std::pair<M, double> scales[] = {
        {M::kBendingX, scale(s.EIx, s.m, L * L, body_m, L * L * L)},
        {M::kBendingY, scale(s.EIy, s.m, L * L, body_m, L * L * L)},
        {M::kAxial, scale(s.EA, s.m, L, body_m, L)},
        {M::kTorsion, scale(s.GJ, s.Ip, L, body_J, L)}};
    for (const auto& [motion, value] : scales)
      if (motions[static_cast<int>(motion)]) w = std::min(w, value);
  }
  return w;
}

HOLZER_INSTANTIATE(HOLZER_NETWORK_ASSEMBLY_INSTANCES, double)
HOLZER_INSTANTIATE(HOLZER_NETWORK_ASSEMBLY_INSTANCES, Dual)

}  // namespace holzer
