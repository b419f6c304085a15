// Natural frequencies of planar models: NaturalFrequencies(model) answers on the one engine
// (the model's plane network, NetworkNaturalFrequencies); the overload on the planar
// DynamicStiffnessOperator (the Wittrick-Williams root finder of core/root_finder.hpp on the
// planar assembly) remains for the operator's own tests until it is deleted; the geometric
// count of rigid-body modes.
#include "core/frequencies.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "core/network/network_operator.hpp"
#include "core/network/planar_network.hpp"
#include "core/root_finder.hpp"

namespace holzer {

double CharacteristicFrequency(const Model<double>& model) {
  double w = std::numeric_limits<double>::infinity();
  for (const Member<double>& m : model.members) {
    const double L2 = m.beam.L * m.beam.L;
    w = std::min(w, std::sqrt(m.beam.EI / (m.beam.m * L2 * L2)));
  }
  return w;
}

int RigidBodyModeCount(const Model<double>& model) {
  const DofMap dofs = NumberDofs(model);
  const int n = static_cast<int>(model.nodes.size());
  // Positions along the axis of each connected part, by a walk over the members.
  std::vector<double> x(n, 0.0);
  std::vector<int> part(n, -1);
  int parts = 0;
  for (int start = 0; start < n; ++start) {
    if (part[start] >= 0) continue;
    part[start] = parts;
    std::vector<int> stack{start};
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (size_t i = 0; i < model.members.size(); ++i) {
        const Member<double>& m = model.members[i];
        const double span = EndOffset(model, dofs, static_cast<int>(i), 0) + m.beam.L -
                            EndOffset(model, dofs, static_cast<int>(i), 1);
        int w = -1;
        double xw = 0;
        if (m.node_a == v) w = m.node_b, xw = x[v] + span;
        if (m.node_b == v) w = m.node_a, xw = x[v] - span;
        if (w >= 0 && part[w] < 0) part[w] = parts, x[w] = xw, stack.push_back(w);
      }
    }
    ++parts;
  }
  // A Winkler foundation under any member of a part resists all its rigid motions. An axial
  // force N = F0 + G (preload or Pasternak layer) alone resists only rotation: a rigid
  // rotation b stores N b^2 L (negative in compression), a translation nothing.
  std::vector<bool> founded(parts, false), axial(parts, false);
  for (const Member<double>& m : model.members) {
    if (m.beam.k > 0.0) founded[part[m.node_a]] = true;
    if (m.beam.F0 + m.beam.G != 0.0) axial[part[m.node_a]] = true;
  }
  int rigid = 0;
  for (int p = 0; p < parts; ++p) {
    if (founded[p]) continue;
    // Constraint rows on (a, b): w = a + b x held -> [1 x]; theta = b held -> [0 1].
    Eigen::MatrixXd rows(0, 2);
    if (axial[p]) {
      rows.conservativeResize(rows.rows() + 1, 2);
      rows.row(rows.rows() - 1) << 0.0, 1.0;
    }
    for (const Body<double>& b : model.bodies) {  // grounding springs restrain like supports
      if (part[b.node] != p) continue;
      if (b.body.kw > 0.0) {
        rows.conservativeResize(rows.rows() + 1, 2);
        rows.row(rows.rows() - 1) << 1.0, x[b.node];
      }
      if (b.body.kt > 0.0) {
        rows.conservativeResize(rows.rows() + 1, 2);
        rows.row(rows.rows() - 1) << 0.0, 1.0;
      }
    }
    for (const Support& s : model.supports) {
      if (part[s.node] != p) continue;
      const bool hold_w = s.kind == SupportKind::kClamped || s.kind == SupportKind::kPinned;
      const bool hold_theta = s.kind == SupportKind::kClamped || s.kind == SupportKind::kSliding;
      if (hold_w) {
        rows.conservativeResize(rows.rows() + 1, 2);
        rows.row(rows.rows() - 1) << 1.0, x[s.node];
      }
      if (hold_theta) {
        rows.conservativeResize(rows.rows() + 1, 2);
        rows.row(rows.rows() - 1) << 0.0, 1.0;
      }
    }
    int rank = 0;
    if (rows.rows() > 0) {
      Eigen::FullPivLU<Eigen::MatrixXd> lu(rows);
      lu.setThreshold(1e-12);
      rank = static_cast<int>(lu.rank());
    }
    rigid += 2 - rank;
  }
  return rigid;
}

int CountBelow(DynamicStiffnessOperator& op, double omega) {
  FrequencyResult scratch;
  detail::RootFinder<DynamicStiffnessOperator> finder(op, scratch);
  return finder.Evaluate(omega).inertia.Count();
}

FrequencyResult NaturalFrequencies(DynamicStiffnessOperator& op, const FrequencyRequest& request) {
  if (!op.model().tails.empty())
    throw std::invalid_argument(
        "NaturalFrequencies: the model has semi-infinite members (tails): its spectrum is "
        "continuous above their cut-off, so Wittrick-Williams natural frequencies are not "
        "defined; use SolveResponse for harmonic responses");
  return FindNaturalFrequencies(op, request, CharacteristicFrequency(op.model()),
                                RigidBodyModeCount(op.model()));
}

FrequencyResult NaturalFrequencies(const Model<double>& model, const FrequencyRequest& request) {
  model.Validate();
  return NetworkNaturalFrequencies(PlanarModelNetwork(model), request);
}

}  // namespace holzer
