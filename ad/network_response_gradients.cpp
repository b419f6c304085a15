#include "ad/network_response_gradients.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/network/network_assembly.hpp"

namespace holzer {

NetworkResponseGradients NetworkResponseDerivativesSeeded(const NetworkResponseSolver& solver,
                                                          const Network<Dual>& seeded, int np,
                                                          const std::vector<NodeLoad>& loads,
                                                          const std::vector<NodeDof>& outputs) {
  const NetworkOperator::Structure& structure = solver.structure();
  const int n_out = static_cast<int>(outputs.size());
  NetworkResponseGradients out;
  out.values = Eigen::VectorXd::Zero(n_out);
  out.d_values = Eigen::MatrixXd::Zero(n_out, np);
  out.d_omega = Eigen::VectorXd::Zero(n_out);
  for (const NodeDof& o : outputs)
    if (o.node < 0 || o.node >= static_cast<int>(seeded.nodes.size()) || o.dof < 0 || o.dof > 5)
      throw std::invalid_argument("network '" + seeded.name + "': output at node index " +
                                  std::to_string(o.node) + ", dof " + std::to_string(o.dof) +
                                  ", expected a node 0.." +
                                  std::to_string(seeded.nodes.size() - 1) + " and a dof 0..5");
  Eigen::VectorXd u;
  out.status =
      solver.Solve(NetworkLoadVector(structure.net, structure.dofs, loads), &u, &out.message);
  if (out.status != ComputationStatus::kSuccess) return out;
  // Every output's adjoint v_k (K v_k = e_k), then one pass over the members on duals for all
  // the bilinear forms u^T K v_k (columns [u, v_1, ..., v_n] of NetworkBilinearFormsOfColumns).
  std::vector<int> column(n_out, -1);
  Eigen::MatrixXd UV(structure.dofs.n_dofs, 1 + n_out);
  UV.col(0) = u;
  int n_cols = 1;
  for (int k = 0; k < n_out; ++k) {
    const int g = structure.dofs.node_dof[outputs[k].node][outputs[k].dof];
    if (g < 0) continue;  // a supported DOF does not move
    out.values(k) = u(g);
    Eigen::VectorXd e = Eigen::VectorXd::Zero(structure.dofs.n_dofs), v;
    e(g) = 1.0;
    out.status = solver.Solve(e, &v, &out.message);
    if (out.status != ComputationStatus::kSuccess) return out;
    UV.col(n_cols) = v;
    column[k] = n_cols++;
  }
  if (n_cols == 1) return out;
  // dK/dp u in one pass over the pieces on duals (members, bodies, springs and tails), then
  // v_k^T (dK/dp u) per output.
  const Eigen::MatrixXd dKu = DerivativeColumns(
      NetworkStiffnessTimes(SubdivideNetwork(seeded, structure.counts), structure.dofs,
                            MakeVariable(solver.omega(), np + 1, np), u),
      np + 1);
  for (int k = 0; k < n_out; ++k) {
    if (column[k] < 0) continue;
    const Eigen::RowVectorXd d = UV.col(column[k]).transpose() * dKu;
    out.d_values.row(k) = -d.head(np);
    out.d_omega(k) = -d(np);
  }
  return out;
}

NetworkResponseGradients NetworkResponseDerivatives(const Network<double>& net, double omega,
                                                    const std::vector<NodeLoad>& loads,
                                                    const std::vector<NodeDof>& outputs,
                                                    const std::vector<std::string>& names,
                                                    const NetworkSeeder& seed) {
  const NetworkSeeder seeder = CheckedSeeder(net, seed, names);
  const NetworkResponseSolver solver(net, omega);
  NetworkResponseGradients out;
  const int chunk = kMaxDerivatives - 1;
  for (size_t c0 = 0; c0 == 0 || c0 < names.size(); c0 += chunk) {
    const std::vector<std::string> part(names.begin() + std::min(names.size(), c0),
                                        names.begin() + std::min(names.size(), c0 + chunk));
    const int np = static_cast<int>(part.size());
    const NetworkResponseGradients g =
        NetworkResponseDerivativesSeeded(solver, seeder(part, np + 1, 0), np, loads, outputs);
    if (c0 == 0) {
      out = g;
      out.d_values = Eigen::MatrixXd::Zero(outputs.size(), names.size());
    }
    if (g.status != ComputationStatus::kSuccess) return g;
    out.d_values.middleCols(c0, np) = g.d_values;
  }
  out.names = names;
  return out;
}

namespace {

/// What a load name addresses: kind 0 the position s of point load `index`, 1 its component
/// `component` (Fx .. Mz), 2 component `component` (qx, qy, qz) of distributed load `index`;
/// kind -1 a network parameter.
struct LoadName {
  int kind = -1;
  int index = -1;
  int component = -1;
};

LoadName ParseLoadName(const std::string& name, int n_loads, int n_distributed) {
  static const char* const kComponents[] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  static const char* const kQ[] = {"qx", "qy", "qz"};
  for (const bool dist : {false, true}) {
    const std::string prefix = dist ? "dload" : "load";
    const size_t dot = name.find('.');
    if (name.rfind(prefix, 0) != 0 || dot == std::string::npos) continue;
    const std::string digits = name.substr(prefix.size(), dot - prefix.size());
    if (digits.empty() || digits.size() > 9 ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    const std::string property = name.substr(dot + 1);
    LoadName parsed{-1, std::stoi(digits), -1};
    if (!dist && property == "s") parsed.kind = 0;
    for (int c = 0; c < 6 && !dist; ++c)
      if (property == kComponents[c]) parsed = {1, parsed.index, c};
    for (int c = 0; c < 3 && dist; ++c)
      if (property == kQ[c]) parsed = {2, parsed.index, c};
    if (parsed.kind < 0) continue;  // a network parameter of something called load<j>
    const int count = dist ? n_distributed : n_loads;
    if (parsed.index >= count)
      throw std::invalid_argument("response derivatives: '" + name + "' names " +
                                  (dist ? "distributed load " : "load ") + digits +
                                  ", expected an index 0.." + std::to_string(count - 1) + " (" +
                                  std::to_string(count) + " given)");
    return parsed;
  }
  return {};
}

/// A dual vector of values x and derivative columns dx.
Eigen::Matrix<Dual, Eigen::Dynamic, 1> DualOf(const Eigen::VectorXd& x, const Eigen::MatrixXd& dx) {
  Eigen::Matrix<Dual, Eigen::Dynamic, 1> v(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) v(i) = Dual(x(i), DualVector(dx.row(i).transpose()));
  return v;
}

}  // namespace

NetworkPointGradients NetworkPointResponseDerivatives(
    const Network<double>& net, double omega, const std::vector<NodeLoad>& node_loads,
    const std::vector<MemberPointLoad>& loads, const std::vector<NetworkResponsePoint>& at,
    const std::vector<MemberDistributedLoad>& distributed, const std::vector<std::string>& names,
    const NetworkSeeder& seed) {
  std::vector<NetworkMemberPoint> points;
  for (const NetworkResponsePoint& p : at) {
    if (p.load >= static_cast<int>(loads.size()))
      throw std::invalid_argument("network '" + net.name + "': a point under load " +
                                  std::to_string(p.load) + ", expected a load 0.." +
                                  std::to_string(static_cast<int>(loads.size()) - 1));
    points.push_back(p.load >= 0 ? loads[p.load].at : p.at);
  }
  std::vector<LoadName> parsed;
  std::vector<std::string> network_names;
  for (const std::string& name : names) {
    parsed.push_back(
        ParseLoadName(name, static_cast<int>(loads.size()), static_cast<int>(distributed.size())));
    if (parsed.back().kind < 0) network_names.push_back(name);
  }
  const NetworkSeeder seeder = CheckedSeeder(net, seed, network_names);
  const NetworkPointProblem problem(net, omega, node_loads, loads, points, distributed);
  const NetworkResponseSolver& solver = problem.solver();
  const NetworkOperator::Structure& structure = solver.structure();
  const int n_points = static_cast<int>(points.size()), n_names = static_cast<int>(names.size());
  const int n = structure.dofs.n_dofs;
  NetworkPointGradients out;
  out.names = names;
  out.complex = solver.radiating();
  out.values = out.values_imag = out.d_omega = out.d_omega_imag =
      Eigen::MatrixXd::Zero(n_points, 12);
  out.d_values.assign(n_points, Eigen::MatrixXd::Zero(12, n_names));
  out.d_values_imag = out.d_values;
  Eigen::VectorXd u, ui;
  out.status = solver.SolveComplex(problem.LoadVector(), &u, &ui, &out.message);
  if (out.status != ComputationStatus::kSuccess) return out;
  std::vector<NetworkMemberPoint> all_points = points;
  for (const MemberPointLoad& l : loads) all_points.push_back(l.at);
  const int chunk = kMaxDerivatives - 1;  // the last direction is omega
  for (int c0 = 0; c0 == 0 || c0 < n_names; c0 += chunk) {
    const int np = std::min(n_names, c0 + chunk) - c0, width = np + 1;
    // Directions: the chunk's network names first (the seeder's), then its load names.
    std::vector<std::string> network_part;
    std::vector<int> direction(np);
    for (int k = 0; k < np; ++k)
      if (parsed[c0 + k].kind < 0) {
        direction[k] = static_cast<int>(network_part.size());
        network_part.push_back(names[c0 + k]);
      }
    int next = static_cast<int>(network_part.size());
    for (int k = 0; k < np; ++k)
      if (parsed[c0 + k].kind >= 0) direction[k] = next++;
    auto seeded_value = [&](double v, int kind, int index, int component) {
      for (int k = 0; k < np; ++k) {
        const LoadName& l = parsed[c0 + k];
        if (l.kind == kind && l.index == index && l.component == component)
          return MakeVariable(v, width, direction[k]);
      }
      return MakeConstant(v, width);
    };
    const Dual omega_d = MakeVariable(omega, width, np), zero = omega_d * 0.0;
    std::vector<Dual> s_load;
    for (size_t j = 0; j < loads.size(); ++j)
      s_load.push_back(seeded_value(loads[j].at.s, 0, static_cast<int>(j), -1));
    // The problem's networks on duals: the same expansion, split and pieces.
    const NetworkTailsExpanded<Dual> expanded =
        ExpandTailsAt(seeder(network_part, width, 0), all_points);
    const NetworkWithPoints<Dual> split =
        InsertMemberPoints(expanded.net, problem.load_points(), s_load);
    const Network<Dual> pieces = SubdivideNetwork(split.net, structure.counts);
    if (pieces.nodes.size() != structure.net.nodes.size() ||
        pieces.members.size() != structure.net.members.size())
      throw std::logic_error("NetworkPointResponseDerivatives: the dual structure differs");
    // f(p) on duals.
    Eigen::Matrix<Dual, Eigen::Dynamic, 1> f(n);
    for (int i = 0; i < n; ++i) f(i) = zero;
    auto add_at_node = [&](int node, const Vector6<Dual>& load) {
      for (int c = 0; c < 6; ++c)
        if (structure.dofs.node_dof[node][c] >= 0) f(structure.dofs.node_dof[node][c]) += load(c);
    };
    for (const NodeLoad& l : node_loads) {
      Vector6<Dual> load;
      for (int c = 0; c < 6; ++c) load(c) = MakeConstant(l.load(c), width);
      add_at_node(l.node, load);
    }
    for (size_t j = 0; j < loads.size(); ++j) {
      Vector6<Dual> load;
      for (int c = 0; c < 6; ++c)
        load(c) = seeded_value(loads[j].load(c), 1, static_cast<int>(j), c);
      Vector3<Dual> o = split.offset[j];
      MakeCoherent(o, zero);
      load.tail<3>() += o.cross(Vector3<Dual>(load.head<3>()));
      add_at_node(split.node[j], load);
    }
    std::vector<Vector3<Dual>> q_of(distributed.size());
    for (size_t l = 0; l < distributed.size(); ++l)
      for (int c = 0; c < 3; ++c)
        q_of[l](c) = seeded_value(distributed[l].q(c), 2, static_cast<int>(l), c);
    auto q_on = [&](int member) {  // the uniform load on a member of the expanded network
      Vector3<Dual> q(zero, zero, zero);
      for (size_t l = 0; l < distributed.size(); ++l)
        if (distributed[l].member == member) q += q_of[l];
      return q;
    };
    for (size_t m = 0; m < split.net.members.size(); ++m) {
      const Vector3<Dual> q = q_on(split.origin[m]);
      if (std::all_of(q.begin(), q.end(), [](const Dual& x) { return IsStructuralZero(x); }))
        continue;
      for (int j = solver.FirstPiece(static_cast<int>(m));
           j < solver.FirstPiece(static_cast<int>(m)) + solver.PieceCount(static_cast<int>(m)); ++j)
        AddPieceDistributedLoad(pieces, structure.dofs, j, omega_d, q, &f);
    }
    // r = f - K u (complex: f - (Kr + i Ki)(u + i ui)); du = K^-1 dr per direction.
    Eigen::Matrix<Dual, Eigen::Dynamic, 1> ki_u, ki_ui;
    Eigen::Matrix<Dual, Eigen::Dynamic, 1> r_re =
        f - NetworkStiffnessTimes(pieces, structure.dofs, omega_d, u, &ki_u);
    Eigen::Matrix<Dual, Eigen::Dynamic, 1> r_im = -ki_u;
    if (out.complex) {
      const Eigen::Matrix<Dual, Eigen::Dynamic, 1> kr_ui =
          NetworkStiffnessTimes(pieces, structure.dofs, omega_d, ui, &ki_ui);
      r_re += ki_ui;
      r_im -= kr_ui;
    }
    const Eigen::MatrixXd dr_re = DerivativeColumns(r_re, width),
                          dr_im = DerivativeColumns(r_im, width);
    Eigen::MatrixXd du = Eigen::MatrixXd::Zero(n, width), dui = du;
    for (int k = 0; k < width; ++k) {
      Eigen::VectorXd a_re, a_im, b_re, b_im;
      out.status = solver.SolveComplex(dr_re.col(k), &a_re, &a_im, &out.message);
      if (out.status == ComputationStatus::kSuccess && out.complex)
        out.status = solver.SolveComplex(dr_im.col(k), &b_re, &b_im, &out.message);
      if (out.status != ComputationStatus::kSuccess) return out;
      du.col(k) = out.complex ? Eigen::VectorXd(a_re - b_im) : a_re;
      if (out.complex) dui.col(k) = a_im + b_re;
    }
    const Eigen::Matrix<Dual, Eigen::Dynamic, 1> u_d = DualOf(u, du), ui_d = DualOf(ui, dui);
    for (int p = 0; p < n_points; ++p) {
      const NetworkPointProblem::Location& loc = problem.located()[p];
      const NetworkMemberPoint& q = problem.expanded().points[p];
      // z along the piece on duals: the point's position on its member (moving with its load)
      // projected on the piece's axis from the piece's start; the value is the located one.
      const Dual s = at[p].load >= 0 ? s_load[at[p].load] : MakeConstant(q.s, width);
      const MemberGeometry<Dual> gm = Geometry(expanded.net, q.member),
                                 gp = Geometry(pieces, loc.piece);
      const Vector3<Dual> x = gm.end_a + s * gm.R.row(2).transpose();
      const Dual projected = (x - gp.end_a).dot(gp.R.row(2).transpose()) + zero;
      const Dual z(loc.z, projected.derivatives());
      for (const bool imaginary : {false, true}) {
        if (imaginary && !out.complex) continue;
        Vector6<Dual> displacement, resultant;
        StructurePointState(pieces, structure.dofs, loc.piece, omega_d, imaginary ? ui_d : u_d,
                            imaginary ? Vector3<Dual>(zero, zero, zero) : q_on(q.member), z,
                            &displacement, &resultant);
        Eigen::MatrixXd& values = imaginary ? out.values_imag : out.values;
        Eigen::MatrixXd& d_values = imaginary ? out.d_values_imag[p] : out.d_values[p];
        Eigen::MatrixXd& d_omega = imaginary ? out.d_omega_imag : out.d_omega;
        for (int i = 0; i < 12; ++i) {
          const Dual& y = i < 6 ? displacement(i) : resultant(i - 6);
          values(p, i) = y.value();
          if (y.derivatives().size() != width) continue;
          for (int k = 0; k < np; ++k) d_values(i, c0 + k) = y.derivatives()(direction[k]);
          d_omega(p, i) = y.derivatives()(np);
        }
      }
    }
  }
  return out;
}

}  // namespace holzer
