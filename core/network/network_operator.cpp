#include "core/network/network_operator.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "core/network/network_response.hpp"
#include "core/root_finder.hpp"

namespace holzer {

namespace {

/// True when members a and b have equal sections (every property) without appendages.
bool SameUniformSection(const Section<double>& a, const Section<double>& b) {
  const auto fields = [](const Section<double>& s) {
    return std::array<double, 21>{s.EA,   s.GJ,   s.EIx, s.EIy, s.m,     s.Ip, s.F0,
                                  s.kGAx, s.kGAy, s.rIx, s.rIy, s.phi_a, 0.0,  s.phi_t,
                                  0.0,    s.kx,   s.ky,  s.kz,  s.krz,   s.Gx, s.Gy};
  };
  return a.omega_a == 0.0 && a.omega_t == 0.0 && b.omega_a == 0.0 && b.omega_t == 0.0 &&
         fields(a) == fields(b);
}

}  // namespace

MergedRuns MergeUniformRuns(const Network<double>& net) {
  constexpr double kFrameRounding = 256.0;
  const int n_nodes = static_cast<int>(net.nodes.size());
  const int n_members = static_cast<int>(net.members.size());
  // Per node: the member ends there, the member starting there and whether it is plain.
  std::vector<int> ends(n_nodes, 0), starting(n_nodes, -1), ending(n_nodes, -1);
  for (int i = 0; i < n_members; ++i) {
    const NetworkMember<double>& m = net.members[i];
    ++ends[m.node_a];
    ++ends[m.node_b];
    if (m.offset_a.isZero(0.0)) starting[m.node_a] = i;
    if (m.offset_b.isZero(0.0)) ending[m.node_b] = i;
  }
  std::vector<bool> held(n_nodes, false), attached(n_nodes, false);
  for (const NetworkSupport& s : net.supports) held[s.node] = true;
  for (const NetworkTail<double>& t : net.tails) held[t.node] = true;
  for (const NetworkBody<double>& b : net.bodies) attached[b.node] = true;
  for (const NetworkSpring<double>& s : net.springs) attached[s.node] = true;
  std::vector<MemberGeometry<double>> geometry;
  geometry.reserve(n_members);
  for (int i = 0; i < n_members; ++i) geometry.push_back(Geometry(net, i));
  // The bodies and springs of a node in a member's local axes.
  std::vector<std::vector<int>> bodies_at(n_nodes), springs_at(n_nodes);
  for (size_t b = 0; b < net.bodies.size(); ++b) bodies_at[net.bodies[b].node].push_back(int(b));
  for (size_t k = 0; k < net.springs.size(); ++k) springs_at[net.springs[k].node].push_back(int(k));
  const auto point_at = [&](int n, const Matrix3<double>& R) {
    Matrix6<double> T = Matrix6<double>::Zero();
    T.topLeftCorner<3, 3>() = T.bottomRightCorner<3, 3>() = R;
    ChainPoint point;
    for (const int b : bodies_at[n]) point.M += T * BodyMassMatrix(net.bodies[b]) * T.transpose();
    for (const int k : springs_at[n]) point.K += T * net.springs[k].k.asDiagonal() * T.transpose();
    return point;
  };
  // A node joins the member ending there to the one starting there: uniformly (equal sections,
  // nothing at the node) or as a chain.
  enum class Join { kNone, kUniform, kChain };
  std::vector<Join> joins(n_nodes, Join::kNone);
  for (int n = 0; n < n_nodes; ++n) {
    const int a = ending[n], b = starting[n];
    if (ends[n] != 2 || held[n] || a < 0 || b < 0 || a == b) continue;
    // The frames' difference against what the rounding of the coordinates leaves in them.
    const double scale =
        std::max({geometry[a].end_a.cwiseAbs().maxCoeff(), geometry[a].end_b.cwiseAbs().maxCoeff(),
                  geometry[b].end_b.cwiseAbs().maxCoeff()});
    const double tolerance = kFrameRounding * std::numeric_limits<double>::epsilon() * scale /
                             std::min(geometry[a].L, geometry[b].L);
    if ((geometry[a].R - geometry[b].R).cwiseAbs().maxCoeff() > tolerance) continue;
    if (!attached[n] && SameUniformSection(net.members[a].section, net.members[b].section)) {
      joins[n] = Join::kUniform;
      continue;
    }
    const MotionSet motions = SolvedMotions(net, a);
    const ChainPoint point = point_at(n, geometry[a].R);
    if (ChainableSection(net.members[a].section, motions) &&
        ChainableSection(net.members[b].section, motions) &&
        PointDecouplesMotions(point.K, point.M, motions))
      joins[n] = Join::kChain;
  }
  // A short run stays members joined at nodes: its few members are no rounding problem, and
  // their closed forms cost less than a chain's transfers, counts and pole factors (the
  // 2-member 3-D Mini-MAST: 1.8 ms assembled, 2.8 ms as a chain).
  for (int first = 0; first < n_members; ++first) {
    if (joins[net.members[first].node_a] != Join::kNone) continue;
    std::vector<int> chain_joints;
    size_t members = 1;
    for (int i = first; joins[net.members[i].node_b] != Join::kNone; ++members) {
      const int node = net.members[i].node_b;
      if (joins[node] == Join::kChain) chain_joints.push_back(node);
      i = starting[node];
    }
    if (members < kChainMinParts)
      for (const int node : chain_joints) joins[node] = Join::kNone;
  }
  MergedRuns out;
  out.net = WithoutMembers(net);
  out.net.nodes.clear();
  out.node.assign(n_nodes, -1);
  for (int n = 0; n < n_nodes; ++n)
    if (joins[n] == Join::kNone) {
      out.node[n] = static_cast<int>(out.net.nodes.size());
      out.net.nodes.push_back(net.nodes[n]);
    }
  // Bodies and springs inside a chain go into its points.
  const auto inside = [&](int node) { return out.node[node] < 0; };
  out.net.bodies.erase(std::remove_if(out.net.bodies.begin(), out.net.bodies.end(),
                                      [&](const NetworkBody<double>& b) { return inside(b.node); }),
                       out.net.bodies.end());
  out.net.springs.erase(
      std::remove_if(out.net.springs.begin(), out.net.springs.end(),
                     [&](const NetworkSpring<double>& s) { return inside(s.node); }),
      out.net.springs.end());
  for (NetworkBody<double>& b : out.net.bodies) b.node = out.node[b.node];
  for (NetworkSpring<double>& s : out.net.springs) s.node = out.node[s.node];
  for (NetworkSupport& s : out.net.supports) s.node = out.node[s.node];
  for (NetworkTail<double>& t : out.net.tails) t.node = out.node[t.node];
  out.group.assign(n_members, -1);
  out.start.assign(n_members, 0.0);
  // Every run starts at a member whose node a does not join (a closed loop of joins is
  // impossible for members along one direction).
  for (int first = 0; first < n_members; ++first) {
    if (joins[net.members[first].node_a] != Join::kNone) continue;
    NetworkMember<double> merged = net.members[first];
    const int g = static_cast<int>(out.net.members.size());
    Chain chain;
    bool condensed = false;
    double s = 0.0;
    int i = first;
    std::vector<int> run;  // the run's members, made parts only if it is a chain
    for (;;) {
      out.group[i] = g;
      out.start[i] = s;
      run.push_back(i);
      s += geometry[i].L;
      const int next_node = net.members[i].node_b;
      if (joins[next_node] == Join::kNone) break;
      if (joins[next_node] == Join::kChain) {
        condensed = true;
        if (attached[next_node]) {
          ChainPoint point = point_at(next_node, geometry[first].R);
          point.s = s;
          chain.points.push_back(point);
        }
      }
      i = starting[next_node];
      out.any = true;
    }
    merged.node_a = out.node[merged.node_a];
    merged.node_b = out.node[net.members[i].node_b];
    merged.offset_b = net.members[i].offset_b;
    out.net.members.push_back(merged);
    out.chain.push_back(-1);
    if (condensed) {
      chain.parts.reserve(run.size());
      for (const int k : run)
        chain.parts.push_back({net.members[k].section, out.start[k], geometry[k].L});
      chain.length = s;
      out.chain.back() = static_cast<int>(out.chains.size());
      out.chains.push_back(std::move(chain));
    }
  }
  for (int i = 0; i < n_members; ++i)
    if (out.group[i] < 0)
      throw std::logic_error("MergeUniformRuns: member '" + net.members[i].name +
                             "' lies on a closed run of joined members");
  return out;
}

NetworkOperator::NetworkOperator(const Network<double>& net) : net_(net) {
  net_.Validate();
  frames_ = MemberFrames(net_);
}

const MergedRuns& NetworkOperator::Runs() const {
  if (!runs_found_) {
    runs_ = MergeUniformRuns(net_);
    solver_frames_ = runs_.any ? MemberFrames(runs_.net) : frames_;
    runs_found_ = true;
  }
  return runs_;
}

const std::vector<NetworkPart>& NetworkOperator::Parts() {
  if (!parts_found_) parts_ = NetworkParts(net_);
  parts_found_ = true;
  return parts_;
}

int NetworkOperator::RigidBodyModes() {
  int rigid = 0;
  for (const NetworkPart& part : Parts()) rigid += part.rigid_body_modes;
  return rigid;
}

std::vector<int> NetworkOperator::SolverCounts(double omega) const {
  const MergedRuns& runs = Runs();
  std::vector<int> counts = NetworkSubdivisionCounts(runs.net, solver_frames_, omega);
  // A chain's segments: beta L <= kNetworkSubdivisionLambda with its parts' largest beta.
  for (size_t g = 0; g < counts.size(); ++g) {
    if (runs.chain[g] < 0) continue;
    const Chain& chain = runs.chains[runs.chain[g]];
    double beta = 0.0;
    for (const ChainPart& part : chain.parts)
      beta = std::max(
          beta, NetworkBendingWaveLength(part.section, 1.0, omega, solver_frames_[g].motions));
    const double n = std::ceil(beta * chain.length / kNetworkSubdivisionLambda);
    counts[g] = static_cast<int>(std::clamp(n, 1.0, double(kChainMaxSegments)));
  }
  return counts;
}

const NetworkOperator::Structure& NetworkOperator::StructureAt(double omega) {
  return UserPlan(NetworkSubdivisionCounts(net_, frames_, omega)).structure;
}

void NetworkOperator::Rebuild(const std::vector<int>& counts) {
  if (built_ && counts == plan_.structure.counts) return;
  ldlt_analyzed_ = lu_analyzed_ = false;
  if (built_) {
    for (Plan& cached : cache_)
      if (cached.structure.counts == counts) {
        std::swap(plan_, cached);
        return;
      }
    size_t updates = plan_.ground.size();
    for (const std::vector<MemberUpdate>& u : plan_.updates) updates += u.size();
    const size_t limit =
        std::clamp(kPlanCacheUpdates / std::max<size_t>(updates, 1), size_t(2), kCachedPlans);
    cache_.push_back(std::move(plan_));
    while (cache_.size() > limit) cache_.erase(cache_.begin());
    plan_ = Plan();
  }
  BuildPlan(Runs().net, counts, &plan_, &Runs());
  built_ = true;
}

NetworkOperator::Plan& NetworkOperator::UserPlan(const std::vector<int>& counts) {
  // Shared with the solver when it has merged no run (and not merged yet: built apart).
  if (runs_found_ && !runs_.any) {
    Rebuild(counts);
    return plan_;
  }
  if (!user_built_ || counts != user_plan_.structure.counts) {
    user_plan_ = Plan();
    BuildPlan(net_, counts, &user_plan_);
    user_built_ = true;
  }
  return user_plan_;
}

void NetworkOperator::BuildPlan(const Network<double>& base, const std::vector<int>& counts,
                                Plan* plan, const MergedRuns* runs) {
  plan->structure.counts = counts;
  plan->structure.net = SubdivideNetwork(base, counts);
  plan->structure.dofs = NumberNetworkDofs(plan->structure.net);
  // The pieces of member g are consecutive and equal (SubdivideNetwork).
  plan->chain_pieces.assign(plan->structure.net.members.size(), {});
  plan->chains = runs ? &runs->chains : nullptr;
  for (size_t g = 0, piece = 0; g < base.members.size(); ++g) {
    const int n = std::max(1, counts[g]);
    const int chain = runs ? runs->chain[g] : -1;
    for (int k = 0; k < n; ++k, ++piece) {
      if (chain < 0) continue;
      const double length = runs->chains[chain].length;
      plan->chain_pieces[piece] = {chain, length * k / n,
                                   k + 1 == n ? length : length * (k + 1) / n};
    }
  }
  PlanAssembly(plan);
}

template <class T>
Matrix12<T> NetworkOperator::PieceStiffness(const Plan& plan, size_t m, const T& omega) {
  const ChainPiece& c = plan.chain_pieces[m];
  const MemberFrame& frame = plan.frames[m];
  if (c.chain >= 0)
    return ChainSegmentStiffness((*plan.chains)[c.chain], c.s0, c.s1, omega, frame.motions);
  if constexpr (std::is_same_v<T, double>)
    return LocalDynamicStiffness(plan.structure.net.members[m].section, frame.L, omega,
                                 frame.motions);
  const T zero = omega * 0.0;
  const auto constant = [&zero](double v) { return T(zero + v); };
  const T length = constant(frame.L);
  return LocalDynamicStiffness(MapSection<T>(plan.structure.net.members[m].section, constant),
                               length, omega, frame.motions);
}

int NetworkOperator::PieceClampedCount(const Plan& plan, size_t m, double omega) {
  const ChainPiece& c = plan.chain_pieces[m];
  const MemberFrame& frame = plan.frames[m];
  if (c.chain >= 0)
    return ChainSegmentClampedCount((*plan.chains)[c.chain], c.s0, c.s1, omega, frame.motions);
  return LocalClampedEndCount(plan.structure.net.members[m].section, frame.L, omega, frame.motions);
}

std::pair<int, double> NetworkOperator::PoleFactor(const Plan& plan, double omega) {
  int sign = 1;
  double log_abs = 0.0;
  for (size_t m = 0; m < plan.structure.net.members.size(); ++m) {
    const ChainPiece& c = plan.chain_pieces[m];
    const auto [s, l] = c.chain >= 0 ? ChainSegmentPoleFactor((*plan.chains)[c.chain], c.s0, c.s1,
                                                              omega, plan.frames[m].motions)
                                     : MemberRodDeterminant(plan.structure.net.members[m].section,
                                                            plan.frames[m], omega);
    if (s == 0) return {0, -std::numeric_limits<double>::infinity()};
    sign *= s;
    log_abs += l;
  }
  return {sign, log_abs};
}

namespace {

/// The position of entry (row, col) among the values of the compressed column-major K.
int SlotOf(const Eigen::SparseMatrix<double>& K, int row, int col) {
  const int* begin = K.innerIndexPtr() + K.outerIndexPtr()[col];
  const int* end = K.innerIndexPtr() + K.outerIndexPtr()[col + 1];
  return static_cast<int>(std::lower_bound(begin, end, row) - K.innerIndexPtr());
}

}  // namespace

void NetworkOperator::PlanAssembly(Plan* plan) {
  const Network<double>& s = plan->structure.net;
  const NetworkDofMap& dofs = plan->structure.dofs;
  // Per piece the (global DOF, T entry) terms of each local end displacement of its solved
  // motions, then every product pair within a motion's block.
  struct Pending {
    int row, col, local;
    double c;
  };
  std::vector<std::vector<Pending>> pending(s.members.size());
  std::vector<Eigen::Triplet<double>> pattern;
  plan->frames.resize(s.members.size());
  for (size_t m = 0; m < s.members.size(); ++m) {
    const int i = static_cast<int>(m);
    const MemberGeometry<double> geometry = Geometry(s, i);
    const Matrix12<double> Tm = MemberTransformation(s, i, geometry);
    plan->frames[m] = {geometry.L, SolvedMotions(s, Tm)};
    const std::array<int, 12> g = MemberDofIndices(s, dofs, i);
    std::array<std::vector<std::pair<int, double>>, 12> terms;
    for (int p = 0; p < kMemberMotions; ++p) {
      if (!plan->frames[m].motions[p]) continue;
      const MotionDofs sel = MotionSelection(static_cast<MemberMotion>(p));
      for (int a = 0; a < sel.size; ++a)
        for (int c = 0; c < 12; ++c)
          if (g[c] >= 0 && Tm(sel.index[a], c) != 0.0)
            terms[sel.index[a]].emplace_back(g[c], Tm(sel.index[a], c));
      for (int a = 0; a < sel.size; ++a)
        for (int b = 0; b < sel.size; ++b)
          for (const auto& [ga, ta] : terms[sel.index[a]])
            for (const auto& [gb, tb] : terms[sel.index[b]]) {
              pending[m].push_back({ga, gb, sel.index[a] + 12 * sel.index[b], ta * tb});
              pattern.emplace_back(ga, gb, 0.0);
            }
    }
  }
  // The bodies' and springs' 6x6 blocks; every diagonal entry, so that the pattern does not
  // depend on the values.
  std::vector<Matrix6<double>> springs(s.nodes.size(), Matrix6<double>::Zero());
  std::vector<Matrix6<double>> masses(s.nodes.size(), Matrix6<double>::Zero());
  for (const NetworkBody<double>& b : s.bodies) masses[b.node] += BodyMassMatrix(b);
  for (const NetworkSpring<double>& sp : s.springs) springs[sp.node].diagonal() += sp.k;
  struct PendingGround {
    int row, col;
    double k, m;
  };
  std::vector<PendingGround> ground;
  for (size_t n = 0; n < s.nodes.size(); ++n)
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) {
        const int gr = dofs.node_dof[n][r], gc = dofs.node_dof[n][c];
        if (gr < 0 || gc < 0) continue;
        if (r != c && springs[n](r, c) == 0.0 && masses[n](r, c) == 0.0) continue;
        ground.push_back({gr, gc, springs[n](r, c), masses[n](r, c)});
        pattern.emplace_back(gr, gc, 0.0);
      }
  plan->matrix = Eigen::SparseMatrix<double>(dofs.n_dofs, dofs.n_dofs);
  plan->matrix.setFromTriplets(pattern.begin(), pattern.end());
  plan->matrix.makeCompressed();
  plan->updates.assign(s.members.size(), {});
  for (size_t m = 0; m < s.members.size(); ++m) {
    plan->updates[m].reserve(pending[m].size());
    for (const Pending& p : pending[m])
      plan->updates[m].push_back({SlotOf(plan->matrix, p.row, p.col), p.local, p.c, p.row, p.col});
  }
  plan->ground.clear();
  for (const PendingGround& p : ground)
    plan->ground.push_back({SlotOf(plan->matrix, p.row, p.col), p.k, p.m, p.row, p.col});
}

void NetworkOperator::Assemble(Plan& plan, double omega) {
  double* values = plan.matrix.valuePtr();
  std::fill(values, values + plan.matrix.nonZeros(), 0.0);
  const Network<double>& s = plan.structure.net;
  for (size_t m = 0; m < s.members.size(); ++m) {
    if (plan.updates[m].empty()) continue;
    const Matrix12<double> K = PieceStiffness(plan, m, omega);
    const double* k = K.data();
    for (const MemberUpdate& u : plan.updates[m]) values[u.slot] += u.c * k[u.local];
  }
  const double w2 = omega * omega;
  for (const GroundUpdate& u : plan.ground) values[u.slot] += u.k - w2 * u.m;
}

const Eigen::SparseMatrix<double>& NetworkOperator::AssembleAt(double omega,
                                                               const std::vector<int>& counts) {
  Plan& plan = UserPlan(counts);
  Assemble(plan, omega);
  return plan.matrix;
}

Inertia NetworkOperator::Factor(double omega) { return Factor(omega, SolverCounts(omega)); }

Inertia NetworkOperator::Factor(double omega, const std::vector<int>& counts) {
  Rebuild(counts);
  Assemble(plan_, omega);
  Inertia inertia;
  for (size_t m = 0; m < plan_.structure.net.members.size(); ++m)
    inertia.clamped_count += PieceClampedCount(plan_, m, omega);
  // The roots accumulated below each appendage frequency, once per member of the model (not per
  // piece: the offset must not depend on the subdivision).
  for (const NetworkMember<double>& m : net_.members)
    for (double w0 : {m.section.omega_a, m.section.omega_t})
      if (w0 > 0.0 && omega > w0) inertia.clamped_count += kAppendageAccumulatedRoots;
  // The determinant reported is det K times the rods' clamped-clamped determinants (no rod
  // poles) and the chains' segments' pole factors, as StableDeterminant's.
  const auto [rod_sign, rod_log] = PoleFactor(plan_, omega);
  if (rod_sign == 0) inertia.singular = true;
  inertia.det_sign *= rod_sign == 0 ? 1 : rod_sign;
  inertia.log_abs_det += rod_log;
  if (plan_.structure.dofs.n_dofs == 0) return inertia;
  if (!ldlt_analyzed_) {
    ldlt_.analyzePattern(plan_.matrix);
    ldlt_analyzed_ = true;
  }
  ldlt_.factorize(plan_.matrix);
  const Eigen::VectorXd D = ldlt_.vectorD();
  for (Eigen::Index i = 0; i < D.size(); ++i) {
    const double d = D(i);
    if (!(d != 0.0) || !std::isfinite(d)) {
      inertia.singular = true;
      continue;
    }
    if (d < 0.0) {
      ++inertia.negative_pivots;
      inertia.det_sign = -inertia.det_sign;
    }
    inertia.log_abs_det += std::log(std::abs(d));
  }
  return inertia;
}

std::pair<int, double> NetworkOperator::StableDeterminant(double omega,
                                                          const std::vector<int>& counts) {
  const auto [sign, log_abs] = StableDeterminantOfK(omega, counts);
  if (sign == 0) return {sign, log_abs};
  const auto [rod_sign, rod_log] = PoleFactor(plan_, omega);
  if (rod_sign == 0) return {0, -std::numeric_limits<double>::infinity()};
  return {sign * rod_sign, log_abs + rod_log};
}

std::pair<int, double> NetworkOperator::StableDeterminantOfK(double omega,
                                                             const std::vector<int>& counts) {
  Rebuild(counts);
  Assemble(plan_, omega);
  const int n = plan_.structure.dofs.n_dofs;
  if (n == 0) return {1, 0.0};
  if (n <= kDenseLuLimit) {
    dense_ = plan_.matrix;
    dense_lu_.compute(dense_);
    const Eigen::MatrixXd& LU = dense_lu_.matrixLU();
    int sign = static_cast<int>(dense_lu_.permutationP().determinant());
    double log_abs = 0.0;
    for (int i = 0; i < n; ++i) {
      const double d = LU(i, i);
      if (d == 0.0 || !std::isfinite(d)) return {0, -std::numeric_limits<double>::infinity()};
      if (d < 0.0) sign = -sign;
      log_abs += std::log(std::abs(d));
    }
    return {sign, log_abs};
  }
  if (!lu_analyzed_) {
    sparse_lu_.analyzePattern(plan_.matrix);
    lu_analyzed_ = true;
  }
  sparse_lu_.factorize(plan_.matrix);
  if (sparse_lu_.info() != Eigen::Success) return {0, -std::numeric_limits<double>::infinity()};
  return {static_cast<int>(sparse_lu_.signDeterminant()), sparse_lu_.logAbsDeterminant()};
}

Eigen::MatrixXd NetworkOperator::NullSpace(double omega, int dimension, double* relative_residual) {
  Rebuild(SolverCounts(omega));
  const Eigen::MatrixXd U = PlanNullSpace(plan_, omega, dimension, relative_residual);
  if (!runs_.any) return U;
  Plan& user = UserPlan(NetworkSubdivisionCounts(net_, frames_, omega));
  Eigen::MatrixXd read = ReadBack(omega, user, U);
  if (read.allFinite() || !U.allFinite()) return read;
  // A merged rod at its clamped-clamped frequency has no field from its end displacements:
  // the user-facing structure's own null space instead.
  return PlanNullSpace(user, omega, dimension, relative_residual);
}

Eigen::MatrixXd NetworkOperator::PlanNullSpace(Plan& plan, double omega, int dimension,
                                               double* relative_residual) {
  const int n = plan.structure.dofs.n_dofs;
  Eigen::MatrixXd X(n, dimension);
  if (n == 0 || dimension <= 0) return X;
  // Deterministic start vectors (a fixed linear congruential sequence).
  unsigned state = 12345u;
  for (int j = 0; j < dimension; ++j)
    for (int i = 0; i < n; ++i) {
      state = state * 1664525u + 1013904223u;
      X(i, j) = double(state >> 8) / double(1u << 24) - 0.5;
    }
  // K(omega) is singular at the root up to rounding; factorise just beside it if needed.
  // Small structures take the dense LU (no ordering and symbolic analysis per call).
  const bool dense = n <= kDenseLuLimit;
  double shift = omega;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  Eigen::PartialPivLU<Eigen::MatrixXd> dense_lu;
  bool factored = false;
  for (int attempt = 0; attempt < 4 && !factored; ++attempt) {
    Assemble(plan, shift);
    factored = FactoriseK(plan.matrix, dense, &dense_lu, &lu);
    shift = omega * (1.0 + 1e-13 * std::pow(10.0, attempt));
  }
  if (!factored) {
    // K exactly singular at and beside the root to rounding (e.g. a root at omega -> 0, where
    // the shifts vanish): no inverse iteration; reported, never a solve on a failed LU.
    if (relative_residual) *relative_residual = std::numeric_limits<double>::infinity();
    return Eigen::MatrixXd::Constant(n, dimension, std::numeric_limits<double>::quiet_NaN());
  }
  for (int it = 0; it < 4; ++it) {
    X = dense ? Eigen::MatrixXd(dense_lu.solve(X)) : Eigen::MatrixXd(lu.solve(X));
    if (!X.allFinite()) {
      // No usable factorisation beside the root: report, do not iterate on NaNs.
      if (relative_residual) *relative_residual = std::numeric_limits<double>::infinity();
      return X;
    }
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(X);
    X = qr.householderQ() * Eigen::MatrixXd::Identity(n, dimension);
  }
  Assemble(plan, omega);
  // Rayleigh-Ritz in the subspace.
  const Eigen::MatrixXd H = X.transpose() * (plan.matrix * X);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (H + H.transpose()));
  X = X * eig.eigenvectors();
  if (relative_residual) {
    const double scale = plan.matrix.coeffs().cwiseAbs().maxCoeff();
    const Eigen::MatrixXd R = plan.matrix * X;
    *relative_residual = R.cwiseAbs().maxCoeff() / scale;
  }
  return X;
}

Eigen::MatrixXd NetworkOperator::ReadBack(double omega, const Plan& user,
                                          const Eigen::MatrixXd& U) const {
  const Network<double>& solver = plan_.structure.net;
  const NetworkDofMap& solver_dofs = plan_.structure.dofs;
  const std::vector<int>& solver_counts = plan_.structure.counts;
  // The first piece of each merged member in the solver's structure.
  std::vector<int> first_piece(runs_.net.members.size());
  for (size_t g = 0, k = 0; g < runs_.net.members.size(); ++g) {
    first_piece[g] = static_cast<int>(k);
    k += std::max(1, solver_counts[g]);
  }
  const int n_nodes = static_cast<int>(net_.nodes.size());
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(user.structure.dofs.n_dofs, U.cols());
  const auto copy_node = [&](int user_node, int solver_node) {
    for (int c = 0; c < 6; ++c) {
      const int to = user.structure.dofs.node_dof[user_node][c];
      const int from = solver_dofs.node_dof[solver_node][c];
      if (to >= 0 && from >= 0) out.row(to) = U.row(from);
    }
  };
  const auto field_at = [&](int user_node, int group, double s) {
    const int n = std::max(1, solver_counts[group]);
    const int chain = runs_.chain[group];
    const double piece_length =
        chain >= 0 ? runs_.chains[chain].length / n : plan_.frames[first_piece[group]].L;
    const int k = std::min(n - 1, static_cast<int>(s / piece_length));
    const int piece = first_piece[group] + k;
    const double z = std::clamp(s - k * piece_length, 0.0, piece_length);
    const MemberGeometry<double> geometry = Geometry(solver, piece);
    const Matrix12<double> T = MemberTransformation(solver, piece, geometry);
    const std::array<int, 12> g = MemberDofIndices(solver, solver_dofs, piece);
    for (Eigen::Index j = 0; j < U.cols(); ++j) {
      const Eigen::VectorXd u = U.col(j);
      Vector6<double> displacement, resultant;
      if (chain >= 0) {
        // A chain's segment: the transfer from its end a (network_chains.hpp), to global axes.
        Vector12<double> ends;
        for (int c = 0; c < 12; ++c) ends(c) = g[c] >= 0 ? u(g[c]) : 0.0;
        const ChainPiece& c = plan_.chain_pieces[piece];
        const Vector6<double> local = ChainSegmentDisplacement(runs_.chains[chain], c.s0, c.s1,
                                                               omega, plan_.frames[piece].motions,
                                                               T * ends, std::clamp(s, c.s0, c.s1));
        displacement << geometry.R.transpose() * local.head<3>(),
            geometry.R.transpose() * local.tail<3>();
      } else {
        StructurePointState(solver, solver_dofs, piece, omega, u,
                            Vector3<double>(Vector3<double>::Zero()), z, &displacement, &resultant);
      }
      for (int c = 0; c < 6; ++c) {
        const int to = user.structure.dofs.node_dof[user_node][c];
        if (to >= 0) out(to, j) = displacement(c);
      }
    }
  };
  for (int n = 0; n < n_nodes; ++n)
    if (runs_.node[n] >= 0) copy_node(n, runs_.node[n]);
  // The members' interior nodes "name#k", appended in member order by SubdivideNetwork.
  int appended = n_nodes;
  for (size_t i = 0; i < net_.members.size(); ++i) {
    const int g = runs_.group[i];
    const int n = std::max(1, user.structure.counts[i]);
    const double L = frames_[i].L;
    if (runs_.node[net_.members[i].node_a] < 0) field_at(net_.members[i].node_a, g, runs_.start[i]);
    for (int k = 1; k < n; ++k) field_at(appended++, g, runs_.start[i] + L * double(k) / n);
  }
  return out;
}

RootRounding NetworkOperator::RootConditioning(double omega) {
  // 4 eps |u|^T |K| |u|: the entries' rounding, with a factor 2 for the factorisation's (2
  // alone was 1.25 times below the actual error of a root of the box frame in
  // tests/core/network/test_frame_reference.cpp).
  constexpr double kRoundingFactor = 4.0;
  constexpr double eps = std::numeric_limits<double>::epsilon();
  Rebuild(SolverCounts(omega));
  const Eigen::MatrixXd U = PlanNullSpace(plan_, omega, 1, nullptr);
  RootRounding out;
  if (U.size() == 0) {
    out.bound = 0.0;
    return out;
  }
  const auto [slope, length_sensitivity] = SlopeAndLengthSensitivity(plan_, omega, U.col(0));
  Assemble(plan_, omega);
  const Eigen::VectorXd abs_u = U.col(0).cwiseAbs();
  const double scale = abs_u.dot(plan_.matrix.cwiseAbs() * abs_u);
  const double bound = kRoundingFactor * eps * scale / std::abs(slope * omega);
  out.bound = std::isfinite(bound) ? bound : 1.0;
  // The step in extended precision (long double: 64-bit significands on x86-64): the pieces'
  // stiffness then rounds 2^11 times less than the assembled K's.
  const auto [q, rounding] = StrainFormQuotient<long double>(plan_, omega, U.col(0));
  const double step = q / (slope * omega);
  // Besides the quotient's rounding, the model's own: the pieces' lengths, computed in double
  // from the node coordinates, are off by up to 2 u (= eps) times max(1, |ends| / L) each,
  // which moves q by eps times the sum of those weights times |L dq/dL| (large where omega is
  // sensitive to the lengths, e.g. near buckling, or the coordinates large against short
  // pieces); their frames' rounding (2 eps, measured up to 3 eps with the lengths' on the
  // frames of tests/core/network/test_frame_reference.cpp) and that of omega (1 - step) (eps).
  const double precision =
      (rounding + eps * length_sensitivity) / std::abs(slope * omega) + 3.0 * eps;
  if (std::isfinite(step) && std::isfinite(precision))
    out.step = step, out.step_precision = precision;
  return out;
}

template <class T>
std::pair<double, double> NetworkOperator::StrainFormQuotient(const Plan& plan, double omega,
                                                              const Eigen::VectorXd& u) {
  constexpr double kRoundingFactor = 4.0;
  const double eps_t = std::numeric_limits<T>::epsilon();
  const double eps = std::numeric_limits<double>::epsilon();
  const Network<double>& s = plan.structure.net;
  const T w = omega;
  T q = 0.0;
  double rounding = 0.0;
  for (size_t m = 0; m < s.members.size(); ++m) {
    if (plan.updates[m].empty()) continue;
    const int i = static_cast<int>(m);
    const Matrix12<T> Tm = MemberTransformation(s, i, Geometry(s, i)).cast<T>();
    const std::array<int, 12> g = MemberDofIndices(s, plan.structure.dofs, i);
    Vector12<T> ends;
    for (int c = 0; c < 12; ++c) ends(c) = g[c] >= 0 ? T(u(g[c])) : T(0.0);
    const Vector12<T> d = Tm * ends;
    const Vector12<double> d_abs = (Tm.cwiseAbs() * ends.cwiseAbs()).template cast<double>();
    // A chain's segment from its transfer product in T, summed plainly; a member's piece in T,
    // its rods in strain form.
    const ChainPiece& piece = plan.chain_pieces[m];
    const bool chain = piece.chain >= 0;
    const Section<T> section = MapSection<T>(s.members[m].section, [](double v) { return T(v); });
    const T L = plan.frames[m].L;
    const Matrix12<T> K = chain ? ChainSegmentStiffness((*plan.chains)[piece.chain], piece.s0,
                                                        piece.s1, w, plan.frames[m].motions)
                                : LocalDynamicStiffness(section, L, w, plan.frames[m].motions);
    for (int p = 0; p < kMemberMotions; ++p) {
      if (!plan.frames[m].motions[p]) continue;
      const auto motion = static_cast<MemberMotion>(p);
      const MotionDofs sel = MotionSelection(motion);
      // Rods, Euler bending (with a preload, a foundation) and chains are evaluated in T
      // throughout; the Timoshenko planes (their wave numbers in double) only to double's
      // rounding.
      const bool in_t =
          IsRodMotion(motion) || !IsTimoshenko(PlaneOf(s.members[m].section, motion).kGA);
      const double eps_piece = in_t ? eps_t : eps;
      if (!chain && IsRodMotion(motion)) {
        const int a = sel.index[0], b = sel.index[1];
        const RodMotion<T> rod = RodOf(EffectiveSection(section, w), motion);
        const T t = RodTranslationStiffness(rod.S, rod.mu, rod.k, L, w);
        const T strain = d(a) - d(b);
        const T strained = K(a, a) * strain * strain, moved = 2.0 * t * d(a) * d(b);
        q += strained + moved;
        rounding += eps_piece * double(abs(strained) + abs(moved) +
                                       2.0 * abs(K(a, a) * strain) * T(d_abs(a) + d_abs(b)));
        continue;
      }
      for (int r = 0; r < sel.size; ++r)
        for (int c = 0; c < sel.size; ++c) {
          const int i1 = sel.index[r], i2 = sel.index[c];
          q += d(i1) * K(i1, i2) * d(i2);
          rounding += eps_piece * d_abs(i1) * std::abs(double(K(i1, i2))) * d_abs(i2);
        }
    }
  }
  const double w2 = omega * omega;
  for (const GroundUpdate& g : plan.ground) {
    const T term = (T(g.k) - T(w2) * g.m) * u(g.row) * u(g.col);
    q += term;
    rounding += eps_t * std::abs(double(term));
  }
  return {double(q), kRoundingFactor * rounding};
}

PrecisionIssue NetworkOperator::RoundingIssue(double omega) {
  // A compression near a member's Euler load cancels its bending stiffness, whatever else.
  for (size_t i = 0; i < net_.members.size(); ++i) {
    const Section<double>& s = net_.members[i].section;
    const double L = frames_[i].L;
    if (s.F0 < 0.0 && -s.F0 * L * L > kPreloadCancellation * M_PI * M_PI * std::min(s.EIx, s.EIy))
      return PrecisionIssue::kIllConditioned;
  }
  Rebuild(SolverCounts(omega));
  const Eigen::MatrixXd U = PlanNullSpace(plan_, omega, 1, nullptr);
  if (U.size() == 0 || !U.allFinite()) return PrecisionIssue::kIllConditioned;
  const Eigen::VectorXd u = U.col(0).cwiseAbs();
  const std::array<MemberMotion, 12> motion_of = LocalDofMotions();
  double rods = 0.0, short_bending = 0.0, total = 0.0;
  const Network<double>& s = plan_.structure.net;
  for (size_t m = 0; m < s.members.size(); ++m) {
    if (plan_.updates[m].empty()) continue;
    const Matrix12<double> K = PieceStiffness(plan_, m, omega);
    const bool short_piece =
        plan_.chain_pieces[m].chain < 0 &&
        NetworkBendingWaveLength(s.members[m].section, plan_.frames[m].L, omega,
                                 plan_.frames[m].motions) < kShortPieceBetaL;
    for (const MemberUpdate& up : plan_.updates[m]) {
      const double term = std::abs(up.c * K.data()[up.local]) * u(up.row) * u(up.col);
      total += term;
      if (IsRodMotion(motion_of[up.local % 12]))
        rods += term;
      else if (short_piece)
        short_bending += term;
    }
  }
  if (!(total > 0.0)) return PrecisionIssue::kIllConditioned;
  if (rods > 0.5 * total) return PrecisionIssue::kStiffAxial;
  if (short_bending > 0.5 * total) return PrecisionIssue::kShortMembers;
  return PrecisionIssue::kIllConditioned;
}

Eigen::MatrixXd NetworkOperator::FrequencySlopes(double omega, const Eigen::MatrixXd& U) {
  return Slopes(UserPlan(NetworkSubdivisionCounts(net_, frames_, omega)), omega, U);
}

Eigen::MatrixXd NetworkOperator::Slopes(const Plan& plan, double omega, const Eigen::MatrixXd& U) {
  const int r = static_cast<int>(U.cols());
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(r, r);
  const Dual w = MakeVariable(omega, 1, 0);
  const Network<double>& s = plan.structure.net;
  for (size_t m = 0; m < s.members.size(); ++m) {
    if (plan.updates[m].empty()) continue;
    const Matrix12<Dual> K = PieceStiffness(plan, m, w);
    for (const MemberUpdate& u : plan.updates[m]) {
      const auto& d = K.data()[u.local].derivatives();
      if (d.size() == 0 || d(0) == 0.0) continue;
      S.noalias() += (u.c * d(0)) * U.row(u.row).transpose() * U.row(u.col);
    }
  }
  for (const GroundUpdate& u : plan.ground)
    if (u.m != 0.0) S.noalias() += (-2.0 * omega * u.m) * U.row(u.row).transpose() * U.row(u.col);
  return S;
}

std::pair<double, double> NetworkOperator::SlopeAndLengthSensitivity(const Plan& plan, double omega,
                                                                     const Eigen::VectorXd& u) {
  const Network<double>& s = plan.structure.net;
  double slope = 0.0, sensitivity = 0.0;
  const auto quadratic = [&](size_t m, const Matrix12<Dual>& K, int direction) {
    double sum = 0.0;
    for (const MemberUpdate& up : plan.updates[m]) {
      const auto& d = K.data()[up.local].derivatives();
      if (d.size() > direction) sum += up.c * d(direction) * u(up.row) * u(up.col);
    }
    return sum;
  };
  for (size_t m = 0; m < s.members.size(); ++m) {
    if (plan.updates[m].empty()) continue;
    // The piece's length is as uncertain as its ends' coordinates: u of their magnitude (a
    // decimal in a file, a planar model's running sum of lengths), relative to L.
    const MemberGeometry<double> geometry = Geometry(s, static_cast<int>(m));
    const double weight = std::max(
        1.0,
        (geometry.end_a.cwiseAbs().maxCoeff() + geometry.end_b.cwiseAbs().maxCoeff()) / geometry.L);
    const ChainPiece& piece = plan.chain_pieces[m];
    if (piece.chain >= 0) {
      slope += quadratic(m, PieceStiffness(plan, m, MakeVariable(omega, 1, 0)), 0);
      // The segment's length by a central difference of its end (its parts' sections held).
      const Chain& chain = (*plan.chains)[piece.chain];
      const double length = piece.s1 - piece.s0, h = 1e-6 * length;
      const Matrix12<double> dK =
          (ChainSegmentStiffness(chain, piece.s0, piece.s1 + h, omega, plan.frames[m].motions) -
           ChainSegmentStiffness(chain, piece.s0, piece.s1 - h, omega, plan.frames[m].motions)) /
          (2.0 * h);
      double dq = 0.0;
      for (const MemberUpdate& up : plan.updates[m])
        dq += up.c * dK.data()[up.local] * u(up.row) * u(up.col);
      sensitivity += weight * std::abs(length * dq);
      continue;
    }
    // omega and the piece's length L as two directions.
    const auto constant = [](double v) { return MakeConstant(v, 2); };
    const double L = plan.frames[m].L;
    const Matrix12<Dual> K = LocalDynamicStiffness(MapSection<Dual>(s.members[m].section, constant),
                                                   MakeVariable(L, 2, 1), MakeVariable(omega, 2, 0),
                                                   plan.frames[m].motions);
    slope += quadratic(m, K, 0);
    sensitivity += weight * std::abs(L * quadratic(m, K, 1));
  }
  for (const GroundUpdate& g : plan.ground) slope += -2.0 * omega * g.m * u(g.row) * u(g.col);
  return {slope, sensitivity};
}

std::vector<double> AppendageFrequencies(const Network<double>& net) {
  std::vector<double> out;
  for (const NetworkMember<double>& m : net.members)
    for (double w0 : {m.section.omega_a, m.section.omega_t})
      if (w0 > 0.0) out.push_back(w0);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<AppendageBand> AppendageBands(const Network<double>& net) {
  std::vector<AppendageBand> out;
  for (const double w0 : AppendageFrequencies(net)) {
    AppendageBand band{w0, w0};
    for (const NetworkMember<double>& m : net.members) {
      const Section<double>& s = m.section;
      for (auto [phi, omega] : {std::pair{s.phi_a, s.omega_a}, std::pair{s.phi_t, s.omega_t}})
        if (omega == w0) band.gap_top = std::max(band.gap_top, w0 / std::sqrt(1.0 - phi));
    }
    out.push_back(band);
  }
  return out;
}

void CheckAppendageWindow(const Network<double>& net, const FrequencyRequest& request) {
  const std::vector<double> wa = AppendageFrequencies(net);
  if (wa.empty()) return;
  char text[400];
  if (!(request.max_omega > 0.0)) {
    std::snprintf(text, sizeof(text),
                  "network '%s' has appendages (roots accumulate at omega_a = %.6g rad/s): "
                  "request a window (max_omega, optionally min_omega) on one side of each "
                  "omega_a, not a number of roots",
                  net.name.c_str(), wa.front());
    throw std::invalid_argument(text);
  }
  for (const double w : wa)
    if (request.min_omega <= w * (1.0 + kAppendageWindowMargin) &&
        request.max_omega >= w * (1.0 - kAppendageWindowMargin)) {
      std::snprintf(text, sizeof(text),
                    "network '%s': the window [%.6g, %.6g] rad/s reaches the appendage frequency "
                    "omega_a = %.6g rad/s, where infinitely many roots accumulate: keep each "
                    "window at least %.0e relative away from it, on one side",
                    net.name.c_str(), request.min_omega, request.max_omega, w,
                    kAppendageWindowMargin);
      throw std::invalid_argument(text);
    }
}

int CountBelow(NetworkOperator& op, double omega) {
  FrequencyResult scratch;
  detail::RootFinder<NetworkOperator> finder(op, scratch);
  return finder.Evaluate(omega).inertia.Count();
}

FrequencyResult NetworkNaturalFrequencies(NetworkOperator& op, const FrequencyRequest& request) {
  if (const std::string damping = FirstDamping(op.network()); !damping.empty())
    throw std::invalid_argument("model '" + op.network().name + "' is damped (" + damping +
                                "): its roots are complex, s = sigma + i omega; compute them "
                                "with `holzer roots` (DampedNetworkRoots), not as natural "
                                "frequencies");
  if (!op.network().tails.empty())
    throw std::invalid_argument(
        "model '" + op.network().name + "' has semi-infinite members (tails, e.g. '" +
        op.network().tails.front().name +
        "'): its spectrum is continuous above their cut-off, so natural frequencies are not "
        "defined; compute its static and harmonic responses instead");
  CheckAppendageWindow(op.network(), request);
  // The scale of the solver's members: a run of many short members is one long one, whose
  // roots lie far below its pieces' (the rigid modes are probed at 1e-9 of it).
  const double w_ref = NetworkCharacteristicFrequency(op.solver_network());
  if (!std::isfinite(w_ref))
    throw std::invalid_argument("model '" + op.network().name +
                                "' has no mass in any motion it solves (massless members and no "
                                "body with mass or inertia): it has no natural frequencies");
  return FindNaturalFrequencies(op, request, w_ref, op.RigidBodyModes());
}

FrequencyResult NetworkNaturalFrequencies(const Network<double>& net,
                                          const FrequencyRequest& request) {
  NetworkOperator op(net);
  return NetworkNaturalFrequencies(op, request);
}

}  // namespace holzer
