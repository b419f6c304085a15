#include "core/network/planar_network.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/network/network_response.hpp"

namespace holzer {

namespace {

/// The number of derivative directions of the model's parameters (0 on double).
template <class T>
int DerivativeDirections(const Model<T>& model) {
  int n = 0;
  if constexpr (std::is_same_v<T, Dual>) {
    for (const Member<T>& m : model.members)
      for (const T* v : {&m.beam.L, &m.beam.EI, &m.beam.m, &m.beam.k, &m.beam.F0, &m.beam.G})
        n = std::max(n, static_cast<int>(v->derivatives().size()));
    for (const Body<T>& b : model.bodies)
      for (const T* v : {&b.body.m, &b.body.J, &b.body.rL, &b.body.rR, &b.body.kw, &b.body.kt})
        n = std::max(n, static_cast<int>(v->derivatives().size()));
    for (const Tail<T>& t : model.tails)
      for (const T* v : {&t.EI, &t.m, &t.k})
        n = std::max(n, static_cast<int>(v->derivatives().size()));
  }
  return n;
}

/// Positions along x of the model's nodes: x_b = x_a + rR(a) + L + rL(b) over every member, by
/// a sweep from each part's first node (at 0). Throws where a loop of members does not close.
template <class T>
std::vector<T> NodePositions(const Model<T>& model, const std::vector<int>& body_at,
                             const T& zero) {
  const int n = static_cast<int>(model.nodes.size());
  auto after = [&](int node) {
    return body_at[node] < 0 ? zero : model.bodies[body_at[node]].body.rR;
  };
  auto before = [&](int node) {
    return body_at[node] < 0 ? zero : model.bodies[body_at[node]].body.rL;
  };
  std::vector<T> x(n, zero);
  std::vector<bool> placed(n, false);
  std::vector<std::vector<int>> members_at(n);
  for (size_t i = 0; i < model.members.size(); ++i) {
    members_at[model.members[i].node_a].push_back(static_cast<int>(i));
    members_at[model.members[i].node_b].push_back(static_cast<int>(i));
  }
  for (int start = 0; start < n; ++start) {
    if (placed[start]) continue;
    placed[start] = true;
    std::vector<int> stack = {start};
    while (!stack.empty()) {
      const int node = stack.back();
      stack.pop_back();
      for (const int i : members_at[node]) {
        const Member<T>& m = model.members[i];
        const T span = after(m.node_a) + m.beam.L + before(m.node_b);
        const int other = node == m.node_a ? m.node_b : m.node_a;
        const T x_other = node == m.node_a ? T(x[node] + span) : T(x[node] - span);
        if (!placed[other]) {
          placed[other] = true;
          x[other] = x_other;
          stack.push_back(other);
          continue;
        }
        const double gap = std::abs(Value(x_other) - Value(x[other]));
        if (gap > 1e-12 * std::max(1.0, std::abs(Value(x[other])))) {
          char text[300];
          std::snprintf(text, sizeof(text),
                        "planar model '%s': the members around node '%s' do not close: member "
                        "'%s' puts it at x = %.17g, another path at x = %.17g (a loop of members "
                        "on one line needs lengths that add up)",
                        model.name.c_str(), model.nodes[other].c_str(), m.name.c_str(),
                        Value(x_other), Value(x[other]));
          throw std::invalid_argument(text);
        }
      }
    }
  }
  return x;
}

}  // namespace

template <class T>
Network<T> PlanarModelNetwork(const Model<T>& model) {
  model.Validate();
  const int directions = DerivativeDirections(model);
  T zero(0.0);
  if constexpr (std::is_same_v<T, Dual>) zero = MakeConstant(0.0, directions);
  const int n = static_cast<int>(model.nodes.size());
  std::vector<int> body_at(n, -1);
  for (size_t b = 0; b < model.bodies.size(); ++b)
    body_at[model.bodies[b].node] = static_cast<int>(b);
  const std::vector<T> x = NodePositions(model, body_at, zero);

  Network<T> net;
  net.name = model.name;
  net.units = model.units;
  net.solved = kPlanarModelDofs;
  auto along_x = [&](const T& v) { return Vector3<T>(v, zero, zero); };
  // Reserved: an entity on duals is kilobytes, a reallocation copies them all.
  net.nodes.reserve(n);
  net.members.reserve(model.members.size());
  net.bodies.reserve(model.bodies.size());
  net.springs.reserve(model.bodies.size());
  net.tails.reserve(model.tails.size());
  for (int i = 0; i < n; ++i) net.nodes.push_back({model.nodes[i], along_x(x[i])});
  for (const Member<T>& m : model.members) {
    Section<T> s{zero, zero, m.beam.EI, zero, m.beam.m, zero};
    s.F0 = m.beam.F0;
    s.kx = m.beam.k;
    s.Gx = m.beam.G;
    for (T* v : {&s.kGAx, &s.kGAy, &s.rIx, &s.rIy, &s.phi_a, &s.omega_a, &s.phi_t, &s.omega_t,
                 &s.ky, &s.kz, &s.krz, &s.Gy})
      *v = zero;
    const int ba = body_at[m.node_a], bb = body_at[m.node_b];
    net.members.push_back({m.name, m.node_a, m.node_b, s, Vector3<T>(zero, zero + 1.0, zero),
                           along_x(ba < 0 ? zero : T(model.bodies[ba].body.rR)),
                           along_x(bb < 0 ? zero : T(-model.bodies[bb].body.rL))});
  }
  for (const Body<T>& b : model.bodies) {
    NetworkBody<T> body;
    body.name = b.name;
    body.node = b.node;
    body.m = b.body.m;
    body.Jxx = body.Jyy = body.Jxy = body.Jxz = body.Jyz = zero;
    body.Jzz = b.body.J;
    body.c = along_x(zero);
    net.bodies.push_back(body);
    Vector6<T> k;
    k << zero, b.body.kw, zero, zero, zero, b.body.kt;
    net.springs.push_back({b.name + "#spring", b.node, k});
  }
  for (const Tail<T>& t : model.tails) {
    Section<T> s{zero, zero, t.EI, zero, t.m, zero};
    s.kx = t.k;
    for (T* v : {&s.F0, &s.kGAx, &s.kGAy, &s.rIx, &s.rIy, &s.phi_a, &s.omega_a, &s.phi_t,
                 &s.omega_t, &s.ky, &s.kz, &s.krz, &s.Gx, &s.Gy})
      *v = zero;
    const int b = body_at[t.node];
    const T offset = b < 0             ? zero
                     : t.direction > 0 ? T(model.bodies[b].body.rR)
                                       : T(-model.bodies[b].body.rL);
    net.tails.push_back({t.name, t.node, along_x(zero + double(t.direction)), s,
                         Vector3<T>(zero, zero + 1.0, zero), along_x(offset)});
  }
  for (const Support& s : model.supports) {
    if (s.kind == SupportKind::kFree) continue;
    NetworkSupport support;
    support.node = s.node;
    support.fixed[1] = s.kind == SupportKind::kClamped || s.kind == SupportKind::kPinned;
    support.fixed[5] = s.kind == SupportKind::kClamped || s.kind == SupportKind::kSliding;
    net.supports.push_back(support);
  }
  return net;
}

NetworkSeeder PlanarModelSeeder(const Model<double>& model) {
  return [model](const std::vector<std::string>& names, int n_directions, int first_direction) {
    return PlanarModelNetwork(SeedParameters(model, names, n_directions, first_direction));
  };
}

void SignAsPlanarMode(NetworkMode* mode) {
  Eigen::Index largest = 0;
  mode->node_displacements.col(1).cwiseAbs().maxCoeff(&largest);
  if (mode->node_displacements(largest, 1) < 0.0) {
    mode->u = -mode->u;
    mode->node_displacements = -mode->node_displacements;
  }
}

NetworkMemberPoint PlanarPointOnNetwork(const Model<double>& model, const PlanarPoint& p) {
  if (p.tail >= 0) {
    if (p.tail >= static_cast<int>(model.tails.size()))
      throw std::invalid_argument("planar model '" + model.name + "': tail index " +
                                  std::to_string(p.tail) + " out of range");
    return {-1, p.x, p.tail};
  }
  if (p.member < 0 || p.member >= static_cast<int>(model.members.size()))
    throw std::invalid_argument("planar model '" + model.name + "': member index " +
                                std::to_string(p.member) + " out of range");
  return {p.member, p.x, -1};
}

PlanarLoadsOnNetwork PlanarLoadsOf(const Model<double>& model, const LoadSet& loads) {
  PlanarLoadsOnNetwork out;
  for (const PointLoad& l : loads.points) {
    MemberPointLoad load;
    load.at = PlanarPointOnNetwork(model, {l.tail >= 0 ? -1 : l.member, l.tail, l.x});
    load.load(1) = l.force;
    load.load(5) = l.moment;
    out.points.push_back(load);
  }
  for (const DistributedLoad& l : loads.distributed) {
    PlanarPointOnNetwork(model, {l.member, -1, 0.0});  // checks the index
    out.distributed.push_back({l.member, Eigen::Vector3d(0.0, l.q, 0.0)});
  }
  return out;
}

Eigen::Matrix<double, 4, 12> PlanarStateRows(double direction) {
  Eigen::Matrix<double, 4, 12> S = Eigen::Matrix<double, 4, 12>::Zero();
  S(0, 1) = 1.0;             // w = uy
  S(1, 5) = 1.0;             // theta = rz
  S(2, 6 + 4) = 1.0;         // M = R_My
  S(3, 6 + 0) = -direction;  // V = -d R_Fx
  return S;
}

double PlanarPointDirection(const Model<double>& model, const PlanarPoint& p) {
  return p.tail >= 0 ? model.tails[p.tail].direction : 1.0;
}

namespace {

/// The planar state (w, theta, M, V) of a point's displacements u (global) and resultants R
/// (local), d its member's (+1) or tail's direction along x.
Vector4<double> PlanarState(const Vector6<double>& u, const Vector6<double>& R, double d) {
  Vector12<double> y;
  y << u, R;
  return PlanarStateRows(d) * y;
}

}  // namespace

PlanarResponse PlanarResponseOnNetwork(const Model<double>& model, const LoadSet& loads,
                                       double omega, const std::vector<PlanarPoint>& at) {
  const Network<double> net = PlanarModelNetwork(model);
  const PlanarLoadsOnNetwork mapped = PlanarLoadsOf(model, loads);
  std::vector<NetworkMemberPoint> points;
  for (const PlanarPoint& p : at) points.push_back(PlanarPointOnNetwork(model, p));
  const NetworkPointResponse r =
      NetworkResponseAtPoints(net, omega, {}, mapped.points, points, mapped.distributed);
  PlanarResponse out;
  out.status = r.status;
  out.message = r.message;
  out.complex = r.complex;
  if (r.status != ComputationStatus::kSuccess) return out;
  for (size_t i = 0; i < at.size(); ++i) {
    const double d = PlanarPointDirection(model, at[i]);
    const Vector4<double> re = PlanarState(r.point_displacements.row(i).transpose(),
                                           r.point_resultants.row(i).transpose(), d);
    const Vector4<double> im = PlanarState(r.point_displacements_imag.row(i).transpose(),
                                           r.point_resultants_imag.row(i).transpose(), d);
    Vector4C z;
    for (int k = 0; k < 4; ++k) z(k) = {re(k), im(k)};
    out.states.push_back(z);
  }
  return out;
}

std::vector<Vector4<double>> PlanarInfluenceLineOnNetwork(const Model<double>& model,
                                                          const PlanarPoint& point,
                                                          const std::vector<PlanarPoint>& positions,
                                                          double omega, const LoadSet& loads,
                                                          std::string* message) {
  const PlanarLoadsOnNetwork mapped = PlanarLoadsOf(model, loads);
  std::vector<NetworkMemberPoint> at;
  for (const PlanarPoint& p : positions) at.push_back(PlanarPointOnNetwork(model, p));
  const std::vector<Vector12<double>> line = NetworkInfluenceLine(
      PlanarModelNetwork(model), PlanarPointOnNetwork(model, point), at, Eigen::Vector3d::UnitY(),
      omega, mapped.points, mapped.distributed, message);
  std::vector<Vector4<double>> out;
  const double d = PlanarPointDirection(model, point);
  for (const Vector12<double>& row : line)
    out.push_back(PlanarState(row.head<6>(), row.tail<6>(), d));
  return out;
}

template Network<double> PlanarModelNetwork(const Model<double>&);
template Network<Dual> PlanarModelNetwork(const Model<Dual>&);

}  // namespace holzer
