#include "core/network/network_operator.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "core/root_finder.hpp"

namespace holzer {

NetworkOperator::NetworkOperator(const Network<double>& net) : net_(net) {
  net_.Validate();
  frames_ = MemberFrames(net_);
}

std::vector<int> NetworkOperator::SolverCounts(double omega) const {
  return NetworkSubdivisionCounts(net_, frames_, omega);
}

const NetworkOperator::Structure& NetworkOperator::StructureAt(double omega) {
  Rebuild(SolverCounts(omega));
  return plan_.structure;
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
    cache_.push_back(std::move(plan_));
    if (cache_.size() > kCachedPlans) cache_.erase(cache_.begin());
    plan_ = Plan();
  }
  plan_.structure.counts = counts;
  plan_.structure.net = SubdivideNetwork(net_, counts);
  plan_.structure.dofs = NumberNetworkDofs(plan_.structure.net);
  PlanAssembly();
  built_ = true;
}

namespace {

/// The position of entry (row, col) among the values of the compressed column-major K.
int SlotOf(const Eigen::SparseMatrix<double>& K, int row, int col) {
  const int* begin = K.innerIndexPtr() + K.outerIndexPtr()[col];
  const int* end = K.innerIndexPtr() + K.outerIndexPtr()[col + 1];
  return static_cast<int>(std::lower_bound(begin, end, row) - K.innerIndexPtr());
}

}  // namespace

void NetworkOperator::PlanAssembly() {
  const Network<double>& s = plan_.structure.net;
  const NetworkDofMap& dofs = plan_.structure.dofs;
  // Per piece the (global DOF, T entry) terms of each local end displacement of its solved
  // motions, then every product pair within a motion's block.
  struct Pending {
    int row, col, local;
    double c;
  };
  std::vector<std::vector<Pending>> pending(s.members.size());
  std::vector<Eigen::Triplet<double>> pattern;
  plan_.frames.resize(s.members.size());
  for (size_t m = 0; m < s.members.size(); ++m) {
    const int i = static_cast<int>(m);
    const MemberGeometry<double> geometry = Geometry(s, i);
    const Matrix12<double> Tm = MemberTransformation(s, i, geometry);
    plan_.frames[m] = {geometry.L, SolvedMotions(s, Tm)};
    const std::array<int, 12> g = MemberDofIndices(s, dofs, i);
    std::array<std::vector<std::pair<int, double>>, 12> terms;
    for (int p = 0; p < kMemberMotions; ++p) {
      if (!plan_.frames[m].motions[p]) continue;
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
  plan_.matrix = Eigen::SparseMatrix<double>(dofs.n_dofs, dofs.n_dofs);
  plan_.matrix.setFromTriplets(pattern.begin(), pattern.end());
  plan_.matrix.makeCompressed();
  plan_.updates.assign(s.members.size(), {});
  for (size_t m = 0; m < s.members.size(); ++m) {
    plan_.updates[m].reserve(pending[m].size());
    for (const Pending& p : pending[m])
      plan_.updates[m].push_back({SlotOf(plan_.matrix, p.row, p.col), p.local, p.c, p.row, p.col});
  }
  plan_.ground.clear();
  for (const PendingGround& p : ground)
    plan_.ground.push_back({SlotOf(plan_.matrix, p.row, p.col), p.k, p.m, p.row, p.col});
}

void NetworkOperator::Assemble(double omega) {
  double* values = plan_.matrix.valuePtr();
  std::fill(values, values + plan_.matrix.nonZeros(), 0.0);
  const Network<double>& s = plan_.structure.net;
  for (size_t m = 0; m < s.members.size(); ++m) {
    if (plan_.updates[m].empty()) continue;
    const Matrix12<double> K = LocalDynamicStiffness(s.members[m].section, plan_.frames[m].L, omega,
                                                     plan_.frames[m].motions);
    const double* k = K.data();
    for (const MemberUpdate& u : plan_.updates[m]) values[u.slot] += u.c * k[u.local];
  }
  const double w2 = omega * omega;
  for (const GroundUpdate& u : plan_.ground) values[u.slot] += u.k - w2 * u.m;
}

const Eigen::SparseMatrix<double>& NetworkOperator::AssembleAt(double omega,
                                                               const std::vector<int>& counts) {
  Rebuild(counts);
  Assemble(omega);
  return plan_.matrix;
}

Inertia NetworkOperator::Factor(double omega) { return Factor(omega, SolverCounts(omega)); }

Inertia NetworkOperator::Factor(double omega, const std::vector<int>& counts) {
  Rebuild(counts);
  Assemble(omega);
  Inertia inertia;
  for (size_t m = 0; m < plan_.structure.net.members.size(); ++m)
    inertia.clamped_count += LocalClampedEndCount(
        plan_.structure.net.members[m].section, plan_.frames[m].L, omega, plan_.frames[m].motions);
  // The roots accumulated below each appendage frequency, once per member of the model (not per
  // piece: the offset must not depend on the subdivision).
  for (const NetworkMember<double>& m : net_.members)
    for (double w0 : {m.section.omega_a, m.section.omega_t})
      if (w0 > 0.0 && omega > w0) inertia.clamped_count += kAppendageAccumulatedRoots;
  // The determinant reported is det K times the rods' clamped-clamped determinants (no rod
  // poles), as StableDeterminant's.
  const auto [rod_sign, rod_log] = NetworkRodDeterminant(plan_.structure.net, plan_.frames, omega);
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
  const auto [rod_sign, rod_log] = NetworkRodDeterminant(plan_.structure.net, plan_.frames, omega);
  if (rod_sign == 0) return {0, -std::numeric_limits<double>::infinity()};
  return {sign * rod_sign, log_abs + rod_log};
}

std::pair<int, double> NetworkOperator::StableDeterminantOfK(double omega,
                                                             const std::vector<int>& counts) {
  Rebuild(counts);
  Assemble(omega);
  const int n = plan_.structure.dofs.n_dofs;
  if (n == 0) return {1, 0.0};
  if (n <= kDenseLuLimit) {
    const Eigen::MatrixXd dense = Eigen::MatrixXd(plan_.matrix);
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(dense);
    const Eigen::MatrixXd& LU = lu.matrixLU();
    int sign = static_cast<int>(lu.permutationP().determinant());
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
  const int n = plan_.structure.dofs.n_dofs;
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
  double shift = omega;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  for (int attempt = 0; attempt < 4; ++attempt) {
    Assemble(shift);
    lu.compute(plan_.matrix);
    if (lu.info() == Eigen::Success) break;
    shift = omega * (1.0 + 1e-13 * std::pow(10.0, attempt));
  }
  if (lu.info() != Eigen::Success) {
    // K exactly singular at and beside the root to rounding (e.g. a root at omega -> 0, where
    // the shifts vanish): no inverse iteration; reported, never a solve on a failed LU.
    if (relative_residual) *relative_residual = std::numeric_limits<double>::infinity();
    return Eigen::MatrixXd::Constant(n, dimension, std::numeric_limits<double>::quiet_NaN());
  }
  for (int it = 0; it < 4; ++it) {
    X = lu.solve(X);
    if (!X.allFinite()) {
      // No usable factorisation beside the root: report, do not iterate on NaNs.
      if (relative_residual) *relative_residual = std::numeric_limits<double>::infinity();
      return X;
    }
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(X);
    X = qr.householderQ() * Eigen::MatrixXd::Identity(n, dimension);
  }
  Assemble(omega);
  // Rayleigh-Ritz in the subspace.
  const Eigen::MatrixXd H = X.transpose() * (plan_.matrix * X);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (H + H.transpose()));
  X = X * eig.eigenvectors();
  if (relative_residual) {
    const double scale = plan_.matrix.coeffs().cwiseAbs().maxCoeff();
    const Eigen::MatrixXd R = plan_.matrix * X;
    *relative_residual = R.cwiseAbs().maxCoeff() / scale;
  }
  return X;
}

double NetworkOperator::RootConditioning(double omega) {
  constexpr double kRoundingFactor = 2.0;
  const Eigen::MatrixXd u = NullSpace(omega, 1);
  if (u.size() == 0) return 0.0;
  const double derivative = std::abs(FrequencySlopes(omega, u)(0, 0));
  Assemble(omega);
  const Eigen::VectorXd abs_u = u.col(0).cwiseAbs();
  const double scale = abs_u.dot(plan_.matrix.cwiseAbs() * abs_u);
  const double bound =
      kRoundingFactor * std::numeric_limits<double>::epsilon() * scale / (derivative * omega);
  return std::isfinite(bound) ? bound : 1.0;
}

Eigen::MatrixXd NetworkOperator::FrequencySlopes(double omega, const Eigen::MatrixXd& U) {
  Rebuild(SolverCounts(omega));
  const int r = static_cast<int>(U.cols());
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(r, r);
  const Dual w = MakeVariable(omega, 1, 0);
  auto constant = [](double v) { return MakeConstant(v, 1); };
  const Network<double>& s = plan_.structure.net;
  for (size_t m = 0; m < s.members.size(); ++m) {
    if (plan_.updates[m].empty()) continue;
    const Matrix12<Dual> K =
        LocalDynamicStiffness(MapSection<Dual>(s.members[m].section, constant),
                              constant(plan_.frames[m].L), w, plan_.frames[m].motions);
    for (const MemberUpdate& u : plan_.updates[m]) {
      const auto& d = K.data()[u.local].derivatives();
      if (d.size() == 0 || d(0) == 0.0) continue;
      S.noalias() += (u.c * d(0)) * U.row(u.row).transpose() * U.row(u.col);
    }
  }
  for (const GroundUpdate& u : plan_.ground)
    if (u.m != 0.0) S.noalias() += (-2.0 * omega * u.m) * U.row(u.row).transpose() * U.row(u.col);
  return S;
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

FrequencyResult NetworkNaturalFrequencies(NetworkOperator& op, const FrequencyRequest& request) {
  if (!op.network().tails.empty())
    throw std::invalid_argument(
        "model '" + op.network().name + "' has semi-infinite members (tails, e.g. '" +
        op.network().tails.front().name +
        "'): its spectrum is continuous above their cut-off, so natural frequencies are not "
        "defined; compute its static and harmonic responses instead");
  CheckAppendageWindow(op.network(), request);
  return FindNaturalFrequencies(op, request, NetworkCharacteristicFrequency(op.network()),
                                NetworkRigidBodyModeCount(op.network()));
}

FrequencyResult NetworkNaturalFrequencies(const Network<double>& net,
                                          const FrequencyRequest& request) {
  NetworkOperator op(net);
  return NetworkNaturalFrequencies(op, request);
}

}  // namespace holzer
