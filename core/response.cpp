#include "core/response.hpp"

#include <algorithm>
#include <stdexcept>

namespace holzer {

Vector4<double> Response::StateAt(int member, double x) const {
  if (member < 0 || member >= static_cast<int>(parts.size()))
    throw std::invalid_argument("Response::StateAt: member index " + std::to_string(member) +
                                " out of range");
  const auto& pieces = parts[member];
  size_t k = 0;
  while (k + 1 < pieces.size() && x >= pieces[k + 1].first) ++k;
  return ModeStateAt(field, pieces[k].second, x - pieces[k].first);
}

double Response::FoundationPressure(int member, double x) const {
  const int m = parts.at(member).front().second;
  return loaded_model.members[m].beam.k * StateAt(member, x)(0);
}

Response SolveResponse(const Model<double>& model, const std::vector<PointLoad>& loads,
                       double omega) {
  model.Validate();
  Response r;
  Model<double>& lm = r.loaded_model;
  lm.name = model.name;
  lm.units = model.units;
  lm.nodes = model.nodes;
  lm.bodies = model.bodies;
  lm.supports = model.supports;
  // Cut points of each member (interior load positions), and the nodal loads.
  std::vector<std::vector<double>> cuts(model.members.size());
  for (const PointLoad& load : loads) {
    if (load.member < 0 || load.member >= static_cast<int>(model.members.size()))
      throw std::invalid_argument("load: member index " + std::to_string(load.member) +
                                  " out of range (the model has " +
                                  std::to_string(model.members.size()) + " members)");
    const double L = model.members[load.member].beam.L;
    if (!(load.x >= 0.0 && load.x <= L))
      throw std::invalid_argument("load on member " + model.members[load.member].name +
                                  ": expected 0 <= x <= L = " + std::to_string(L) + ", got " +
                                  std::to_string(load.x));
    if (load.x > 0.0 && load.x < L) cuts[load.member].push_back(load.x);
  }
  r.parts.resize(model.members.size());
  std::vector<std::vector<std::pair<double, int>>> cut_nodes(model.members.size());
  for (size_t i = 0; i < model.members.size(); ++i) {
    std::vector<double>& c = cuts[i];
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    const Member<double>& m = model.members[i];
    int previous = m.node_a;
    double start = 0.0;
    for (size_t k = 0; k <= c.size(); ++k) {
      const bool last = k == c.size();
      const double end = last ? m.beam.L : c[k];
      const int next = last ? m.node_b : lm.AddNode(m.name + "@" + std::to_string(k + 1));
      Member<double> piece = m;
      piece.name = c.empty() ? m.name : m.name + "@" + std::to_string(k);
      piece.node_a = previous;
      piece.node_b = next;
      piece.beam.L = end - start;
      r.parts[i].emplace_back(start, static_cast<int>(lm.members.size()));
      lm.members.push_back(piece);
      if (!last) cut_nodes[i].emplace_back(end, next);
      previous = next;
      start = end;
    }
  }
  // Nodal loads on the loaded model's DOFs; every loaded node is kept by the solver.
  DofMap dofs = NumberDofs(lm);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs.n_dofs);
  std::vector<int> kept;
  for (const PointLoad& load : loads) {
    const Member<double>& m = model.members[load.member];
    int node = -1;
    double moment = load.moment;
    if (load.x == 0.0 || load.x == m.beam.L) {
      node = load.x == 0.0 ? m.node_a : m.node_b;
      // An end load acts at the member end, offset from the body's c.g.: moment e F there.
      const int part =
          load.x == 0.0 ? r.parts[load.member].front().second : r.parts[load.member].back().second;
      moment += EndOffset(lm, dofs, part, load.x == 0.0 ? 0 : 1) * load.force;
    } else {
      for (const auto& [x, n] : cut_nodes[load.member])
        if (x == load.x) node = n;
    }
    kept.push_back(node);
    const int iw = dofs.node_dof[node][0], it = dofs.node_dof[node][1];
    if (iw >= 0) f(iw) += load.force;
    if (it >= 0) f(it) += moment;
  }
  DynamicStiffnessOperator op(lm, kept);
  r.field.omega = omega;
  r.field.generalized_mass = 0.0;
  Eigen::VectorXd u;
  if (!op.SolveLoads(omega, f, &u)) {
    r.status = ComputationStatus::kNumericalIssue;
    r.message = "K(omega) is singular at omega = " + std::to_string(omega) +
                " rad/s: a natural frequency (resonance) or an under-constrained model";
    return r;
  }
  r.field.u = u;
  r.field.structure =
      std::make_shared<const DynamicStiffnessOperator::Structure>(op.StructureAt(omega));
  return r;
}

}  // namespace holzer
