// Implicit differentiation of a response (derivation).
//
// The response solves K(omega; p) u = f(p) on the pieces of core/response.cpp. Along a
// parameter p (a model property, a load value or a load position):
//   K u' = f' - K' u,                                                                   (1)
// solved with the LU of K in double. K' and f' come from one Dual assembly of K and f in which
// the pieces' properties are functions of the seeded model (member L / n, EI, m, k; bodies)
// and of the loads (a load's position x moves the cut: the pieces on either side have lengths
// (x - x_left) / n and (x_right - x) / n). The state at the point is then evaluated once on
// Duals with u + u' eps.
//
// Above a tail's cut-off K = K_r + i K_i (the tails' radiation, eq. (6) of
// core/semi_infinite.hpp) and u = u_r + i u_i, f real. (1) holds in complex arithmetic:
//   K u' = f' - (K_r' u_r - K_i' u_i) - i (K_r' u_i + K_i' u_r),                          (2)
// K_r' and K_i' from one Dual assembly of both parts, solved with the complex LU of K. The
// members are real at any omega, so the state is linear in u with the real distributed load
// in the real part only:
//   z = PieceState(u_r + u_r' eps; q) + i PieceState(u_i + u_i' eps; 0).                  (3)
// Amplitude and phase follow by the chain rule: d|z| = (Re z d Re z + Im z d Im z) / |z|,
// d arg z = (Re z d Im z - Im z d Re z) / |z|^2.                                           (4)
#include "ad/response_gradients.hpp"

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

#include "core/tails.hpp"

namespace holzer {

namespace {

/// Direction of each parameter (-1: not seeded).
struct LoadSeeds {
  std::vector<std::array<int, 3>> point;  // force, moment, x
  std::vector<int> distributed;           // q
};

}  // namespace

namespace {

/// ResponseStateGradient on a model whose loaded tails are already expanded into members
/// (core/tails.hpp): those members take the seeded properties of their tails.
StateGradient ExpandedStateGradient(const TailExpansion& expansion, double omega, int member,
                                    double x, const std::vector<std::string>& names, int at_load) {
  const Model<double>& model = expansion.model;
  const LoadSet& loads = expansion.loads;
  const int n = static_cast<int>(names.size());
  if (n > kMaxDerivatives)
    throw std::invalid_argument("ResponseStateGradient: expected at most " +
                                std::to_string(kMaxDerivatives) + " names, got " +
                                std::to_string(n));
  if (at_load >= static_cast<int>(loads.points.size()))
    throw std::invalid_argument("ResponseStateGradient: no point load " + std::to_string(at_load));
  // Seeds: model parameters directly; load parameters by name.
  Model<Dual> md = SeedParameters(model, {}, n);
  LoadSeeds seeds;
  seeds.point.assign(loads.points.size(), {-1, -1, -1});
  seeds.distributed.assign(loads.distributed.size(), -1);
  for (int k = 0; k < n; ++k) {
    const std::string& name = names[k];
    const size_t dot = name.rfind('.');
    const std::string owner = dot == std::string::npos ? name : name.substr(0, dot);
    const std::string property = dot == std::string::npos ? "" : name.substr(dot + 1);
    auto index_after = [&](const std::string& prefix, size_t count) -> int {
      if (owner.rfind(prefix, 0) != 0) return -1;
      const std::string digits = owner.substr(prefix.size());
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return -1;
      const int j = std::stoi(digits);
      return j < static_cast<int>(count) ? j : -2;
    };
    const int pj = index_after("load", loads.points.size());
    const int dj = index_after("dload", loads.distributed.size());
    if (pj >= 0 && (property == "force" || property == "moment" || property == "x")) {
      seeds.point[pj][property == "force" ? 0 : property == "moment" ? 1 : 2] = k;
    } else if (dj >= 0 && property == "q") {
      seeds.distributed[dj] = k;
    } else if (pj == -2 || dj == -2) {
      throw std::invalid_argument("unknown load in parameter '" + name + "'");
    } else {
      md.Parameter(name).derivatives()(k) = 1.0;  // throws with the known names if absent
    }
  }
  for (size_t t = 0; t < expansion.parts.size(); ++t) {
    if (expansion.parts[t].member < 0) continue;
    BeamProperties<Dual>& beam = md.members[expansion.parts[t].member].beam;
    beam.EI = md.tails[t].EI;
    beam.m = md.tails[t].m;
    beam.k = md.tails[t].k;
  }
  StateGradient out;
  out.d_state = Eigen::Matrix<double, 4, Eigen::Dynamic>::Zero(4, n);
  const Response r = SolveResponse(model, loads, omega);
  if (r.status != ComputationStatus::kSuccess) {
    out.status = r.status;
    out.message = r.message;
    return out;
  }
  auto seeded = [n](double v, int direction) {
    Dual d = MakeConstant(v, n);
    if (direction >= 0) d.derivatives()(direction) = 1.0;
    return d;
  };
  std::vector<Dual> force, moment, position, q_load;
  for (size_t j = 0; j < loads.points.size(); ++j) {
    force.push_back(seeded(loads.points[j].force, seeds.point[j][0]));
    moment.push_back(seeded(loads.points[j].moment, seeds.point[j][1]));
    position.push_back(seeded(loads.points[j].x, seeds.point[j][2]));
    if (expansion.flipped[j]) position.back().derivatives() = -position.back().derivatives();
  }
  std::vector<Dual> q_member(model.members.size(), MakeConstant(0.0, n));
  for (size_t j = 0; j < loads.distributed.size(); ++j)
    q_member[loads.distributed[j].member] += seeded(loads.distributed[j].q, seeds.distributed[j]);
  // The pieces on Duals: lengths from the seeded member lengths and load positions.
  Model<Dual> pd = SeedParameters(r.pieces, {}, n);
  for (size_t b = 0; b < pd.bodies.size(); ++b) pd.bodies[b].body = md.bodies[b].body;
  for (size_t t = 0; t < pd.tails.size(); ++t) {
    pd.tails[t].EI = md.tails[t].EI;
    pd.tails[t].m = md.tails[t].m;
    pd.tails[t].k = md.tails[t].k;
  }
  std::vector<Dual> start(r.pieces.members.size());
  for (size_t p = 0; p < r.pieces.members.size(); ++p) {
    const PieceOrigin& o = r.origin[p];
    const Dual left = o.left_load < 0 ? MakeConstant(0.0, n) : position[o.left_load];
    const Dual right = o.right_load < 0 ? md.members[o.member].beam.L : position[o.right_load];
    BeamProperties<Dual> beam = md.members[o.member].beam;
    beam.L = (right - left) / double(o.n);
    start[p] = left + double(o.k) * beam.L;
    pd.members[p].beam = beam;
  }
  const Dual w = MakeConstant(omega, n);
  // f on Duals (point loads, end-offset moments, distributed loads by eq. (2) of response.cpp).
  Eigen::Matrix<Dual, Eigen::Dynamic, 1> f(r.dofs.n_dofs);
  for (int i = 0; i < r.dofs.n_dofs; ++i) f(i) = MakeConstant(0.0, n);
  auto add = [&](int node, const Dual& fw, const Dual& ft) {
    const int iw = r.dofs.node_dof[node][0], it = r.dofs.node_dof[node][1];
    if (iw >= 0) f(iw) += fw;
    if (it >= 0) f(it) += ft;
  };
  for (size_t j = 0; j < loads.points.size(); ++j) {
    const PointLoad& load = loads.points[j];
    Dual c = moment[j];
    const double L = model.members[load.member].beam.L;
    if (load.x == 0.0 || load.x == L) {
      const bool at_a = load.x == 0.0;
      const int piece =
          at_a ? r.parts[load.member].front().second : r.parts[load.member].back().second;
      c += EndOffset(pd, r.dofs, piece, at_a ? 0 : 1) * force[j];
    }
    add(r.load_node[j], force[j], c);
  }
  for (size_t p = 0; p < pd.members.size(); ++p) {
    const Dual& q = q_member[r.origin[p].member];
    if (q.value() == 0.0 && q.derivatives().isZero()) continue;
    const Vector4<Dual> feq = DistributedLoadNodalForces(pd, r.dofs, static_cast<int>(p), w, q);
    add(pd.members[p].node_a, feq(0), feq(1));
    add(pd.members[p].node_b, feq(2), feq(3));
  }
  // (1), or (2) when a tail radiates: K u' = f' - K' u with K from the double values of the
  // Dual assembly.
  const bool complex = r.IsComplex();
  Eigen::Matrix<Dual, Eigen::Dynamic, Eigen::Dynamic> Kid;
  const Eigen::Matrix<Dual, Eigen::Dynamic, Eigen::Dynamic> Kd =
      DenseDynamicStiffness(pd, r.dofs, w, complex ? &Kid : nullptr);
  const int m = r.dofs.n_dofs;
  // Entries K never touches keep empty derivative vectors: read derivatives only where
  // present (AutoDiff cannot mix lengths inside one expression).
  auto minus_dk_times = [n](const Dual& k, double u, Eigen::VectorXd* row) {
    if (u != 0.0 && k.derivatives().size() == n) *row -= k.derivatives() * u;
  };
  const Eigen::VectorXd zero_u = Eigen::VectorXd::Zero(m);
  const Eigen::VectorXd& ui = complex ? r.u_imag : zero_u;
  Eigen::MatrixXd K(m, m), Ki = Eigen::MatrixXd::Zero(m, m), residual(m, n), residual_i(m, n);
  for (int i = 0; i < m; ++i) {
    Eigen::VectorXd ri = f(i).derivatives().size() == n ? Eigen::VectorXd(f(i).derivatives())
                                                        : Eigen::VectorXd::Zero(n);
    Eigen::VectorXd ii = Eigen::VectorXd::Zero(n);
    for (int j = 0; j < m; ++j) {
      K(i, j) = Kd(i, j).value();
      minus_dk_times(Kd(i, j), r.u(j), &ri);
      if (!complex) continue;
      Ki(i, j) = Kid(i, j).value();
      minus_dk_times(Kid(i, j), -ui(j), &ri);
      minus_dk_times(Kd(i, j), ui(j), &ii);
      minus_dk_times(Kid(i, j), r.u(j), &ii);
    }
    residual.row(i) = ri.transpose();
    residual_i.row(i) = ii.transpose();
  }
  Eigen::MatrixXd du, du_i;
  if (!complex) {
    du = Eigen::PartialPivLU<Eigen::MatrixXd>(K).solve(residual);
  } else {
    const Eigen::MatrixXcd Kc = K.cast<std::complex<double>>() + std::complex<double>(0, 1) * Ki;
    const Eigen::MatrixXcd rc =
        residual.cast<std::complex<double>>() + std::complex<double>(0, 1) * residual_i;
    const Eigen::MatrixXcd duc = Eigen::PartialPivLU<Eigen::MatrixXcd>(Kc).solve(rc);
    du = duc.real();
    du_i = duc.imag();
  }
  Eigen::Matrix<Dual, Eigen::Dynamic, 1> ud(m), ud_i(complex ? m : 0);
  for (int i = 0; i < m; ++i) {
    ud(i) = Dual(r.u(i), DualVector(du.row(i).transpose()));
    if (complex) ud_i(i) = Dual(ui(i), DualVector(du_i.row(i).transpose()));
  }
  // The state at the point on Duals.
  const int target_member = at_load >= 0 ? loads.points[at_load].member : member;
  const double xv = at_load >= 0 ? loads.points[at_load].x : x;
  const auto& list = r.parts.at(target_member);
  size_t k = 0;
  while (k + 1 < list.size() && xv >= list[k + 1].first) ++k;
  const int p = list[k].second;
  const Dual xd = at_load >= 0 ? position[at_load] : MakeConstant(x, n);
  const Dual local = xd - start[p];
  const Vector4<Dual> z = PieceState(pd, r.dofs, ud, w, q_member[r.origin[p].member], p, local);
  for (int i = 0; i < 4; ++i) {
    out.state(i) = z(i).value();
    if (z(i).derivatives().size() == n) out.d_state.row(i) = z(i).derivatives().transpose();
  }
  out.is_complex = complex;
  out.d_state_imag = Eigen::Matrix<double, 4, Eigen::Dynamic>::Zero(4, n);
  if (complex) {  // (3)
    const Vector4<Dual> zi = PieceState(pd, r.dofs, ud_i, w, MakeConstant(0.0, n), p, local);
    for (int i = 0; i < 4; ++i) {
      out.state_imag(i) = zi(i).value();
      if (zi(i).derivatives().size() == n)
        out.d_state_imag.row(i) = zi(i).derivatives().transpose();
    }
  }
  return out;
}

}  // namespace

Vector4<double> StateGradient::Amplitude() const {
  Vector4<double> a;
  for (int i = 0; i < 4; ++i) a(i) = std::hypot(state(i), state_imag(i));
  return a;
}

Eigen::Matrix<double, 4, Eigen::Dynamic> StateGradient::DAmplitude() const {  // (4)
  const Vector4<double> a = Amplitude();
  Eigen::Matrix<double, 4, Eigen::Dynamic> d(4, d_state.cols());
  for (int i = 0; i < 4; ++i) {
    if (a(i) == 0.0) {
      d.row(i).setConstant(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    d.row(i) = (state(i) * d_state.row(i) + state_imag(i) * d_state_imag.row(i)) / a(i);
  }
  return d;
}

Vector4<double> StateGradient::Phase() const {
  Vector4<double> phase;
  for (int i = 0; i < 4; ++i) phase(i) = std::atan2(state_imag(i), state(i));
  return phase;
}

Eigen::Matrix<double, 4, Eigen::Dynamic> StateGradient::DPhase() const {  // (4)
  Eigen::Matrix<double, 4, Eigen::Dynamic> d(4, d_state.cols());
  for (int i = 0; i < 4; ++i) {
    const double a2 = state(i) * state(i) + state_imag(i) * state_imag(i);
    if (a2 == 0.0) {
      d.row(i).setConstant(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    d.row(i) = (state(i) * d_state_imag.row(i) - state_imag(i) * d_state.row(i)) / a2;
  }
  return d;
}

StateGradient ResponseStateGradient(const Model<double>& model, const LoadSet& loads, double omega,
                                    int member, double x, const std::vector<std::string>& names,
                                    int at_load) {
  model.Validate();
  return ExpandedStateGradient(ExpandLoadedTails(model, loads, omega), omega, member, x, names,
                               at_load);
}

StateGradient TailStateGradient(const Model<double>& model, const LoadSet& loads, double omega,
                                int tail, double s, const std::vector<std::string>& names) {
  model.Validate();
  if (tail < 0 || tail >= static_cast<int>(model.tails.size()))
    throw std::invalid_argument("TailStateGradient: tail index " + std::to_string(tail) +
                                " out of range");
  // A zero force at the point makes the stretch up to it a member (core/tails.hpp).
  LoadSet with_point = loads;
  PointLoad marker;
  marker.tail = tail;
  marker.x = s;
  with_point.points.push_back(marker);
  const TailExpansion e = ExpandLoadedTails(model, with_point, omega);
  const PointLoad& at = e.loads.points.back();
  return ExpandedStateGradient(e, omega, at.member, at.x, names, -1);
}

}  // namespace holzer
