// Assembly of a network's global dynamic stiffness K(omega) (seed 001, "Equations of motion":
// the members' end forces and the bodies' inertia forces balanced at every node, each member
// through its rigid end links and its local frame), written once for the scalar.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/network/network.hpp"

namespace holzer {

/// Global DOFs of a network: node i's (ux, uy, uz, rx, ry, rz) are node_dof[i][0..5], -1 where
/// a support holds them.
struct NetworkDofMap {
  std::vector<std::array<int, 6>> node_dof;
  int n_dofs = 0;
};

NetworkDofMap NumberNetworkDofs(const Network<double>& net);

/// beta L above which a member is split into equal pieces for the factorisation, and the most
/// pieces per member.
///
/// Only bending decides the pieces. The split keeps every piece below its first clamped-clamped
/// bending frequency (beta L = 4.73), where cantilever-like roots come within e^-(beta L) of a
/// member pole and a near-pole impedance would make the unpivoted count unreliable. The rods
/// (axial, torsion) are left whole: their stiffness (S / L) [x cot x, -x csc x; ...] is exact at
/// any x = k L, J0 counts their poles x = n pi, their roots keep away from those poles (no
/// exponential approach: cantilever roots lie half-way between them), and det K loses the poles
/// once multiplied by their clamped-clamped determinants (MemberRodDeterminant). Splitting the
/// rods too (k L <= 2.5) made members with fast torsion reach the cap, after which the capped
/// pieces all crossed their first pole together: det K got a pole of order 256 next to the
/// roots, regula falsi stalled and roots came out 0.4 % wrong (a cantilever with 578 torsion
/// roots below 4000 rad/s, root 314 onwards).
inline constexpr double kNetworkSubdivisionLambda = 2.5;
inline constexpr int kNetworkMaxSubdivisions = 256;

/// The largest bending wavenumber times length of a member at omega (of its solved bending
/// planes, the effective section with an appendage; rods are not split: their matrices are
/// exact at any length).
double NetworkBendingWaveLength(const Section<double>& s, double L, double omega,
                                const MotionSet& motions = kAllMotions);

/// What the solver needs of a member's geometry at every omega, computed once: its length and
/// the motions the network solves (SolvedMotions).
struct MemberFrame {
  double L = 0.0;
  MotionSet motions = kAllMotions;
};
std::vector<MemberFrame> MemberFrames(const Network<double>& net);

/// Pieces per member at omega: every piece has NetworkBendingWaveLength <=
/// kNetworkSubdivisionLambda (at most kNetworkMaxSubdivisions pieces); frames: MemberFrames(net).
std::vector<int> NetworkSubdivisionCounts(const Network<double>& net,
                                          const std::vector<MemberFrame>& frames, double omega);

/// The product over the members' solved rods (axial and torsion, x^2 = RodFrequencyParameter
/// with the effective m and Ip of an appendage and the foundation kz, krz; sinh x / x where
/// x^2 < 0) of their clamped-clamped determinants sin x / x, as (sign, log|.|); sign 0 at a
/// zero. Each rod's K = (S / L) / sin x [x cos x, -x; -x, x cos x] has a simple pole there whose
/// residue has rank 1 (det of the bracket = -x^2 sin^2 x), so it raises the order of det K's
/// pole by one at most: det K times this product has no rod poles (the Wittrick-Williams
/// frequency determinant, up to the bending factors, which are positive on pieces with
/// beta L <= 2.5). Its sign is (-1)^(rod J0). Of one member (piece) of the given frame.
std::pair<int, double> MemberRodDeterminant(const Section<double>& section,
                                            const MemberFrame& frame, double omega);

/// The network with member i split into counts[i] equal pieces "name#k" along the straight
/// line between its end points; the new nodes "name#k" (k = 1..n-1) are appended after the
/// network's nodes (indices of nodes, bodies, springs and supports are unchanged). The first
/// piece keeps offset_a, the last offset_b. Exact: the pieces condense to the member.
template <class T>
Network<T> SubdivideNetwork(const Network<T>& net, const std::vector<int>& counts) {
  Network<T> out = WithoutMembers(net);
  size_t pieces = 0;
  for (size_t i = 0; i < net.members.size(); ++i) pieces += std::max(1, counts[i]);
  out.members.reserve(pieces);  // no reallocation: a member on duals is kilobytes
  out.nodes.reserve(net.nodes.size() + pieces - net.members.size());
  for (size_t i = 0; i < net.members.size(); ++i) {
    const NetworkMember<T>& m = net.members[i];
    const int n = counts[i];
    if (n <= 1) {
      out.members.push_back(m);
      continue;
    }
    const MemberGeometry<T> g = Geometry(net, static_cast<int>(i));
    int previous = m.node_a;
    for (int k = 0; k < n; ++k) {
      int next = m.node_b;
      if (k + 1 < n) {
        const T t = T(double(k + 1) / n);
        const Vector3<T> x = g.end_a + t * (g.end_b - g.end_a);
        out.nodes.push_back({m.name + "#" + std::to_string(k + 1), x});
        next = static_cast<int>(out.nodes.size()) - 1;
      }
      NetworkMember<T> piece = m;
      piece.name = m.name + "#" + std::to_string(k);
      piece.node_a = previous;
      piece.node_b = next;
      // Interior ends have no offset (0 * offset keeps a dual's derivative length).
      if (k > 0) piece.offset_a = m.offset_a * 0.0;
      if (k + 1 < n) piece.offset_b = m.offset_b * 0.0;
      out.members.push_back(piece);
      previous = next;
    }
  }
  return out;
}

/// The 12 global DOF indices of member i's nodes (-1 where held), on any scalar.
template <class T>
std::array<int, 12> MemberDofIndices(const Network<T>& net, const NetworkDofMap& dofs, int member) {
  std::array<int, 12> g;
  for (int k = 0; k < 6; ++k) {
    g[k] = dofs.node_dof[net.members[member].node_a][k];
    g[6 + k] = dofs.node_dof[net.members[member].node_b][k];
  }
  return g;
}

/// A point actuator's or sensor's unit direction on its node's translations (or rotations): the
/// three (global DOF, component) pairs, DOF -1 where the node is held there.
inline std::array<std::pair<int, double>, 3> NodeDirectionDofs(const NetworkDofMap& dofs, int node,
                                                               const Eigen::Vector3d& direction,
                                                               bool rotational) {
  const Eigen::Vector3d e = direction.normalized();
  std::array<std::pair<int, double>, 3> out;
  for (int k = 0; k < 3; ++k) out[k] = {dofs.node_dof[node][(rotational ? 3 : 0) + k], e(k)};
  return out;
}

/// The 6 DOF values of node i from a global vector, or a column of a matrix (0 where held).
template <class Vector>
Eigen::Matrix<typename Vector::Scalar, 6, 1> NodeDisplacements(const NetworkDofMap& dofs, int node,
                                                               const Vector& u) {
  using U = typename Vector::Scalar;
  Eigen::Matrix<U, 6, 1> d;
  for (int k = 0; k < 6; ++k) {
    const int g = dofs.node_dof[node][k];
    d(k) = g >= 0 ? u(g) : U(0.0);
  }
  return d;
}

/// The 12 global DOF values of member i's nodes from a global vector or a column of a matrix.
template <class T, class Vector>
Eigen::Matrix<double, 12, 1> MemberNodeDisplacements(const Network<T>& net,
                                                     const NetworkDofMap& dofs, int member,
                                                     const Vector& u) {
  Eigen::Matrix<double, 12, 1> d;
  d.head<6>() = NodeDisplacements(dofs, net.members[member].node_a, u);
  d.tail<6>() = NodeDisplacements(dofs, net.members[member].node_b, u);
  return d;
}

/// The bodies and the springs at each node of a network (indices into its lists).
struct NodeAttachments {
  std::vector<std::vector<int>> bodies, springs;
};
template <class T>
NodeAttachments AttachmentsAtNodes(const Network<T>& net) {
  NodeAttachments at;
  at.bodies.resize(net.nodes.size());
  at.springs.resize(net.nodes.size());
  for (size_t b = 0; b < net.bodies.size(); ++b)
    at.bodies[net.bodies[b].node].push_back(static_cast<int>(b));
  for (size_t s = 0; s < net.springs.size(); ++s)
    at.springs[net.springs[s].node].push_back(static_cast<int>(s));
  return at;
}

/// The 6x6 ground matrix of node n at omega: its springs minus omega^2 times its bodies' mass
/// matrices.
template <class T>
Matrix6<T> NodeGroundMatrix(const Network<T>& net, const NodeAttachments& at, int n,
                            const T& omega) {
  Matrix6<T> G;
  const T zero = omega * 0.0;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) G(r, c) = zero;
  for (const int b : at.bodies[n]) G -= omega * omega * BodyMassMatrix(net.bodies[b]);
  for (const int s : at.springs[n])
    for (int k = 0; k < 6; ++k) G(k, k) += net.springs[s].k(k);
  return G;
}

/// The bilinear forms U_i^T K(omega; p) U_j (i, j < U.cols()) summed member by member and node
/// by node on the scalar T: with T = Dual seeded in omega and parameters they give
/// U^T dK/domega U and U^T dK/dp U in one pass (implicit derivatives of roots, seed 000's
/// sensitivity functions).
template <class T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> NetworkBilinearFormsOfColumns(
    const Network<T>& net, const NetworkDofMap& dofs, const T& omega, const Eigen::MatrixXd& U) {
  const int r = static_cast<int>(U.cols());
  const T zero = omega * 0.0;  // every accumulator carries omega's derivative length
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> Q(r, r);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < r; ++j) Q(i, j) = zero;
  std::vector<Vector12<T>> dl(r), Kd(r);
  for (size_t m = 0; m < net.members.size(); ++m) {
    // Local end displacements d = T u (vectors, not T^T K T: 12 x cheaper on duals).
    const MemberGeometry<T> g = Geometry(net, static_cast<int>(m));
    if constexpr (!std::is_same_v<T, double>) {
      // A frame and offsets without derivatives give d in double: K d and d^T (K d) then cost
      // a dual times a double per entry, not a dual times a dual.
      const NetworkMember<T>& mem = net.members[m];
      Matrix12<double> Td;
      if (ValueTransformation(net, static_cast<int>(m), g, &Td)) {
        Matrix12<T> K =
            LocalDynamicStiffness(mem.section, g.L, omega, SolvedMotions(net.solved, Td));
        MakeCoherent(K, zero);
        std::vector<Vector12<double>> d(r);
        for (int i = 0; i < r; ++i) {
          d[i] = Td * MemberNodeDisplacements(net, dofs, static_cast<int>(m), U.col(i));
          for (int a = 0; a < 12; ++a) {
            Kd[i](a) = zero;
            for (int b = 0; b < 12; ++b)
              if (d[i](b) != 0.0 && !IsStructuralZero(K(a, b))) Kd[i](a) += K(a, b) * d[i](b);
          }
        }
        for (int i = 0; i < r; ++i)
          for (int j = i; j < r; ++j) {
            T sum = zero;
            for (int a = 0; a < 12; ++a)
              if (d[j](a) != 0.0) sum += d[j](a) * Kd[i](a);
            Q(i, j) += sum;
          }
        continue;
      }
    }
    const Matrix12<T> Tm = MemberTransformation(net, static_cast<int>(m), g);
    Matrix12<T> K =
        LocalDynamicStiffness(net.members[m].section, g.L, omega, SolvedMotions(net, Tm));
    MakeCoherent(K, zero);
    for (int i = 0; i < r; ++i) {
      const Eigen::Matrix<double, 12, 1> u =
          MemberNodeDisplacements(net, dofs, static_cast<int>(m), U.col(i));
      for (int a = 0; a < 12; ++a) {
        dl[i](a) = zero;
        for (int b = 0; b < 12; ++b)
          if (u(b) != 0.0) dl[i](a) += Tm(a, b) * u(b);
      }
      for (int a = 0; a < 12; ++a) {
        Kd[i](a) = zero;
        for (int b = 0; b < 12; ++b) Kd[i](a) += K(a, b) * dl[i](b);
      }
    }
    for (int i = 0; i < r; ++i)
      for (int j = i; j < r; ++j) {
        T sum = zero;
        for (int a = 0; a < 12; ++a) sum += dl[j](a) * Kd[i](a);
        Q(i, j) += sum;
      }
  }
  const NodeAttachments at = AttachmentsAtNodes(net);
  for (size_t n = 0; n < net.nodes.size(); ++n) {
    if (at.bodies[n].empty() && at.springs[n].empty()) continue;
    const Matrix6<T> G = NodeGroundMatrix(net, at, static_cast<int>(n), omega);
    for (int i = 0; i < r; ++i) {
      const Eigen::Matrix<double, 6, 1> di = NodeDisplacements(dofs, static_cast<int>(n), U.col(i));
      for (int j = i; j < r; ++j) {
        const Eigen::Matrix<double, 6, 1> dj =
            NodeDisplacements(dofs, static_cast<int>(n), U.col(j));
        T s = zero;
        for (int a = 0; a < 6; ++a)
          for (int b = 0; b < 6; ++b)
            if (dj(a) != 0.0 && di(b) != 0.0) s += dj(a) * G(a, b) * di(b);
        Q(i, j) += s;
      }
    }
  }
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < i; ++j) Q(i, j) = Q(j, i);
  return Q;
}

/// The bilinear forms U_i^T K U_j from quadratic forms only (polarisation,
/// U_i^T K U_j = (q(U_i + U_j) - q(U_i - U_j)) / 4 with q(v) = v^T K v), so that every entry
/// comes from the one-vector evaluation.
template <class T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> NetworkBilinearForms(const Network<T>& net,
                                                                      const NetworkDofMap& dofs,
                                                                      const T& omega,
                                                                      const Eigen::MatrixXd& U) {
  const int r = static_cast<int>(U.cols());
  if (r <= 1) return NetworkBilinearFormsOfColumns(net, dofs, omega, U);
  auto q = [&](const Eigen::VectorXd& v) {
    return NetworkBilinearFormsOfColumns(net, dofs, omega, Eigen::MatrixXd(v))(0, 0);
  };
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> Q(r, r);
  for (int i = 0; i < r; ++i) {
    Q(i, i) = q(U.col(i));
    for (int j = 0; j < i; ++j) {
      Q(i, j) = 0.25 * (q(U.col(i) + U.col(j)) - q(U.col(i) - U.col(j)));
      Q(j, i) = Q(i, j);
    }
  }
  return Q;
}

/// The templates above instantiated once, in core/network/network_assembly.cpp
/// (core/scalars.hpp).
#define HOLZER_NETWORK_ASSEMBLY_INSTANCES(EXTERN, T)                                              \
  EXTERN template Network<T> SubdivideNetwork(const Network<T>&, const std::vector<int>&);        \
  EXTERN template Matrix6<T> NodeGroundMatrix(const Network<T>&, const NodeAttachments&, int,     \
                                              const T&);                                          \
  EXTERN template Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> NetworkBilinearFormsOfColumns( \
      const Network<T>&, const NetworkDofMap&, const T&, const Eigen::MatrixXd&);                 \
  EXTERN template Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> NetworkBilinearForms(          \
      const Network<T>&, const NetworkDofMap&, const T&, const Eigen::MatrixXd&);
HOLZER_EXTERN_INSTANCES(HOLZER_NETWORK_ASSEMBLY_INSTANCES)

/// A connected part of a network: nodes joined by members (supports and springs hold a part to
/// the ground; they join no parts).
struct NetworkPart {
  std::vector<int> nodes;    ///< ascending
  int rigid_body_modes = 0;  ///< 6 - rank of the part's held DOFs on its rigid motions
};

/// The connected parts of the network (union-find over the members), ordered by their first
/// node, each with the dimension of the rigid motions u = a + theta x x, r = theta that its
/// supports, springs (stiffness > 0) and member foundations leave free: 6 for a free part, 0
/// for a held one.
std::vector<NetworkPart> NetworkParts(const Network<double>& net);

/// An orthonormal basis (columns, on the DOFs of dofs) of the network's free rigid motions:
/// per part the motions u = a + theta x x, r = theta of NetworkParts, exact null vectors of
/// K(0) (members and springs do not strain under them, the held DOFs do not move). Its
/// columns number NetworkRigidBodyModeCount.
Eigen::MatrixXd NetworkRigidMotions(const Network<double>& net, const NetworkDofMap& dofs);

/// Number of rigid-body modes of the network: the sum of its parts' (NetworkParts).
int NetworkRigidBodyModeCount(const Network<double>& net);

/// What the user should know about the network's topology, empty for a connected network
/// without rigid-body modes. Information, not an error: such a model still computes, with its
/// rigid-body modes as zero frequencies. For example
///   "the network is under-constrained: 1 rigid-body mode (a zero frequency)"
///   "the network has 2 disconnected parts; part 1 (nodes a0, a1) is held; part 2 (nodes b0,
///    b1) is free: 6 rigid-body modes (zero frequencies)"
/// (at most 8 node names per part, then "... (n nodes)").
std::string NetworkTopologyNote(const Network<double>& net);
/// The same from the network's parts (NetworkParts(net)).
std::string NetworkTopologyNote(const Network<double>& net, const std::vector<NetworkPart>& parts);

/// A frequency scale of the network: the smallest of its members' first clamped-clamped
/// bending, torsion and axial frequency scales (rad/s), of the solved motions; for a massless
/// motion its stiffness against the heaviest body (infinite when nothing has mass).
double NetworkCharacteristicFrequency(const Network<double>& net);

}  // namespace holzer
