// Implicit differentiation of a natural frequency.
//
// At a simple root omega of the dynamic stiffness, K(omega; p) u = 0 with u != 0 and K
// symmetric. Differentiating u^T K(omega(p); p) u = 0 along p_k with K u = 0 = u^T K:
//   u^T (dK/domega) u * domega/dp_k + u^T (dK/dp_k) u = 0,                          (1)
//   domega/dp_k = -(u^T dK/dp_k u) / (u^T dK/domega u).                             (2)
// Both quadratic forms come from one evaluation of u^T K u on Dual numbers seeded in omega
// (direction 0) and the parameters (directions 1..n). u is the null vector of the subdivided
// structure (pieces with beta L <= 2.5): its condensed matrices are the members' own, so (2)
// is the same, but no near-pole entries of size 1/delta enter the products.
// Also, u^T dK/d(omega^2) u = -(kinetic energy coefficient) for exact members, so
//   m_gen = -u^T (dK/domega) u / (2 omega).                                         (3)
#include "ad/frequency_gradients.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/scalars.hpp"

namespace holzer {

namespace {

/// Directions of the named parameters: per member (L, EI, m, k, F0, G), per body (m, J, rL, rR,
/// kw, kt);
/// -1 for parameters that are not seeded. Direction k + 1 belongs to names[k] (0 is omega).
struct Seeds {
  std::vector<std::array<int, 6>> member;
  std::vector<std::array<int, 6>> body;
};

Seeds SeedDirections(const Model<double>& model, const std::vector<std::string>& names) {
  Seeds seeds;
  seeds.member.assign(model.members.size(), {-1, -1, -1, -1, -1, -1});
  seeds.body.assign(model.bodies.size(), {-1, -1, -1, -1, -1, -1});
  for (size_t k = 0; k < names.size(); ++k) {
    const size_t dot = names[k].rfind('.');
    const std::string owner = names[k].substr(0, dot), property = names[k].substr(dot + 1);
    const int direction = static_cast<int>(k) + 1;
    for (size_t i = 0; i < model.members.size(); ++i) {
      if (model.members[i].name != owner) continue;
      const char* props[6] = {"L", "EI", "m", "k", "F0", "G"};
      for (int j = 0; j < 6; ++j)
        if (property == props[j]) seeds.member[i][j] = direction;
    }
    for (size_t i = 0; i < model.bodies.size(); ++i) {
      if (model.bodies[i].name != owner) continue;
      const char* props[6] = {"m", "J", "rL", "rR", "kw", "kt"};
      for (int j = 0; j < 6; ++j)
        if (property == props[j]) seeds.body[i][j] = direction;
    }
  }
  return seeds;
}

/// A scalar of value v, derivative `slope` in `direction` (none if direction < 0), n directions.
Dual Seeded(double v, int direction, double slope, int n) {
  Dual x = MakeConstant(v, n);
  if (direction >= 0) x.derivatives()(direction) = slope;
  return x;
}

/// u^T K(omega; p) u of the user-facing structure at omega with its derivatives in omega
/// (direction 0) and the named parameters (1..n), assembled piece by piece without copying the
/// model: a piece whose member and end bodies carry no seeded parameter needs only
/// d/domega, taken with the one-direction Dual1; bodies' -omega^2 (m w^2 + J theta^2) is
/// differentiated by hand.
Dual SeededQuadraticForm(DynamicStiffnessOperator& op, double omega,
                         const std::vector<std::string>& names, const Eigen::VectorXd& u) {
  const int n = static_cast<int>(names.size()) + 1;
  const DynamicStiffnessOperator::Structure& s = op.StructureAt(omega);
  const Model<double>& model = op.model();
  const Seeds seeds = SeedDirections(model, names);
  DualVector total = DualVector::Zero(n);
  double value = 0.0;
  auto node_motion = [&](int node) -> Eigen::Vector2d {
    const int iw = s.dofs.node_dof[node][0], it = s.dofs.node_dof[node][1];
    return {iw >= 0 ? u(iw) : 0.0, it >= 0 ? u(it) : 0.0};
  };
  auto body_seeded = [&](int node, int offset_property) {
    const int b = s.dofs.body_at_node[node];
    return b >= 0 && seeds.body[b][offset_property] >= 0;
  };
  int piece = 0;
  for (size_t i = 0; i < model.members.size(); ++i) {
    const int pieces = std::max(1, s.counts[i]);
    const bool member_seeded =
        *std::max_element(seeds.member[i].begin(), seeds.member[i].end()) >= 0;
    for (int k = 0; k < pieces; ++k, ++piece) {
      const Member<double>& pm = s.model.members[piece];
      const Eigen::Vector2d ua = node_motion(pm.node_a), ub = node_motion(pm.node_b);
      const double ea = EndOffset(s.model, s.dofs, piece, 0),
                   eb = EndOffset(s.model, s.dofs, piece, 1);
      if (!member_seeded && !body_seeded(pm.node_a, 3) && !body_seeded(pm.node_b, 2)) {
        const Vector4<double> d(ua(0) + ea * ua(1), ua(1), ub(0) + eb * ub(1), ub(1));
        const Eigen::Matrix<double, 1, 1> zero = Eigen::Matrix<double, 1, 1>::Zero();
        const BeamProperties<Dual1> beam{Dual1(pm.beam.L, zero),  Dual1(pm.beam.EI, zero),
                                         Dual1(pm.beam.m, zero),  Dual1(pm.beam.k, zero),
                                         Dual1(pm.beam.F0, zero), Dual1(pm.beam.G, zero)};
        const Matrix4<Dual1> K = DynamicStiffness(beam, Dual1(omega, 1, 0));
        Dual1 q(0.0, Eigen::Matrix<double, 1, 1>::Zero());
        for (int r = 0; r < 4; ++r)
          for (int c = 0; c < 4; ++c) q += K(r, c) * (d(r) * d(c));
        value += q.value();
        total(0) += q.derivatives()(0);
        continue;
      }
      // The piece's L is the member's L / pieces: d(piece L) / d(member L) = 1 / pieces.
      const BeamProperties<Dual> beam{Seeded(pm.beam.L, seeds.member[i][0], 1.0 / pieces, n),
                                      Seeded(pm.beam.EI, seeds.member[i][1], 1.0, n),
                                      Seeded(pm.beam.m, seeds.member[i][2], 1.0, n),
                                      Seeded(pm.beam.k, seeds.member[i][3], 1.0, n),
                                      Seeded(pm.beam.F0, seeds.member[i][4], 1.0, n),
                                      Seeded(pm.beam.G, seeds.member[i][5], 1.0, n)};
      const int ba = s.dofs.body_at_node[pm.node_a], bb = s.dofs.body_at_node[pm.node_b];
      // Offsets +rR at a body on end a, -rL at a body on end b (EndOffset); pieces inside a
      // member have none.
      const Dual dea = Seeded(ea, ba >= 0 ? seeds.body[ba][3] : -1, 1.0, n);
      const Dual deb = Seeded(eb, bb >= 0 ? seeds.body[bb][2] : -1, -1.0, n);
      Vector4<Dual> d;
      d << ua(0) + dea * ua(1), MakeConstant(ua(1), n), ub(0) + deb * ub(1), MakeConstant(ub(1), n);
      const Matrix4<Dual> K = DynamicStiffness(beam, MakeVariable(omega, n, 0));
      const Vector4<Dual> Kd = K * d;
      const Dual q = d.dot(Kd);
      value += q.value();
      total += q.derivatives();
    }
  }
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    const Eigen::Vector2d wt = node_motion(s.model.bodies[b].node);
    const BodyProperties<double>& body = model.bodies[b].body;
    const double w2 = wt(0) * wt(0), t2 = wt(1) * wt(1);
    value += (body.kw - omega * omega * body.m) * w2 + (body.kt - omega * omega * body.J) * t2;
    total(0) -= 2.0 * omega * (body.m * w2 + body.J * t2);
    if (seeds.body[b][0] >= 0) total(seeds.body[b][0]) -= omega * omega * w2;
    if (seeds.body[b][1] >= 0) total(seeds.body[b][1]) -= omega * omega * t2;
    if (seeds.body[b][4] >= 0) total(seeds.body[b][4]) += w2;
    if (seeds.body[b][5] >= 0) total(seeds.body[b][5]) += t2;
  }
  return Dual(value, total);
}

}  // namespace

Eigen::VectorXd FrequencyGradient(DynamicStiffnessOperator& op, double omega,
                                  const std::vector<std::string>& names) {
  for (const std::string& name : names) (void)op.model().Parameter(name);  // validates names
  const Eigen::VectorXd u = op.NullVector(omega);
  Eigen::VectorXd gradient(names.size());
  constexpr size_t kChunk = kMaxDerivatives - 1;
  for (size_t first = 0; first < names.size() || first == 0; first += kChunk) {
    const std::vector<std::string> chunk(names.begin() + first,
                                         names.begin() + std::min(names.size(), first + kChunk));
    const Dual q = SeededQuadraticForm(op, omega, chunk, u);
    const double dq_domega = q.derivatives()(0);  // eq. (2), denominator
    for (size_t k = 0; k < chunk.size(); ++k)
      gradient(first + k) = -q.derivatives()(k + 1) / dq_domega;
    if (names.empty()) break;
  }
  return gradient;
}

Eigen::MatrixXd FrequencyGradients(DynamicStiffnessOperator& op, const FrequencyResult& result,
                                   const std::vector<std::string>& names) {
  const int modes = static_cast<int>(result.omega.size());
  Eigen::MatrixXd g(modes, names.size());
  for (int i = 0; i < modes; ++i) {
    if (result.multiplicity[i] > 1 || result.omega[i] == 0.0) {
      g.row(i).setConstant(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    g.row(i) = FrequencyGradient(op, result.omega[i], names).transpose();
  }
  return g;
}

double GeneralizedMassFromStiffness(DynamicStiffnessOperator& op, double omega,
                                    const Eigen::VectorXd& u_structure) {
  const Dual q = SeededQuadraticForm(op, omega, {}, u_structure);
  return -q.derivatives()(0) / (2.0 * omega);  // eq. (3)
}

}  // namespace holzer
