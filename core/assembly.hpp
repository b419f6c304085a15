// Assembly of the global dynamic stiffness K(omega) of a model, in double (the workspace
// used by the root finder) and as a scalar-generic quadratic form u^T K(omega; p) u (used once
// per root for exact derivatives).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <array>
#include <utility>
#include <vector>

#include "core/model.hpp"

namespace holzer {

/// Global degrees of freedom: node i has (w, theta) numbered dof[i][0], dof[i][1], or -1 where
/// a support holds it. At a node carrying a body these are the body's (w_cg, theta).
struct DofMap {
  std::vector<std::array<int, 2>> node_dof;
  std::vector<int> body_at_node;  ///< index into model.bodies, or -1
  int n_dofs = 0;
};

DofMap NumberDofs(const Model<double>& model);

/// Signed distance along the axis from the reference point of the node at end `end`
/// (0: node_a, 1: node_b) of member `member` to the member's end: +rR of a body at node_a,
/// -rL of a body at node_b, 0 without a body.
template <class T>
T EndOffset(const Model<T>& model, const DofMap& dofs, int member, int end) {
  const Member<T>& mem = model.members[member];
  const int node = end == 0 ? mem.node_a : mem.node_b;
  const int body = dofs.body_at_node[node];
  if (body < 0) return T(0.0);
  const BodyProperties<T>& b = model.bodies[body].body;
  return end == 0 ? T(b.rR) : T(-b.rL);
}

/// The member's end displacements (w_a, theta_a, w_b, theta_b) from the global vector u (of
/// double, or of the model's scalar when u carries derivatives too).
template <class T, class U = double>
Vector4<T> MemberEndDisplacements(const Model<T>& model, const DofMap& dofs, int member,
                                  const Eigen::Matrix<U, Eigen::Dynamic, 1>& u) {
  const Member<T>& mem = model.members[member];
  Vector4<T> d;
  for (int end = 0; end < 2; ++end) {
    const int node = end == 0 ? mem.node_a : mem.node_b;
    const int iw = dofs.node_dof[node][0], it = dofs.node_dof[node][1];
    const T w = iw >= 0 ? T(u(iw)) : T(0.0);
    const T th = it >= 0 ? T(u(it)) : T(0.0);
    d(2 * end) = w + EndOffset(model, dofs, member, end) * th;
    d(2 * end + 1) = th;
  }
  return d;
}

/// Kinematics of member i's ends on its nodes' DOFs: d = E u_nodes with
/// E = blockdiag([1 ea; 0 1], [1 eb; 0 1]), ea, eb the body offsets at its ends.
template <class T>
Matrix4<T> EndOffsetMatrix(const Model<T>& model, const DofMap& dofs, int i) {
  Matrix4<T> E = Matrix4<T>::Identity();
  E(0, 1) = EndOffset(model, dofs, i, 0);
  E(2, 3) = EndOffset(model, dofs, i, 1);
  return E;
}

/// u^T K(omega; p) u, summed member by member and body by body on the scalar T: with T = Dual
/// seeded in omega and parameters it gives u^T dK/domega u and u^T dK/dp u in one pass.
template <class T>
T DynamicStiffnessQuadraticForm(const Model<T>& model, const DofMap& dofs, const T& omega,
                                const Eigen::VectorXd& u) {
  T sum(0.0);
  for (size_t i = 0; i < model.members.size(); ++i) {
    const Vector4<T> d = MemberEndDisplacements(model, dofs, static_cast<int>(i), u);
    const Matrix4<T> K = DynamicStiffness(model.members[i].beam, omega);
    const Vector4<T> Kd = K * d;
    sum += d.dot(Kd);
  }
  for (size_t node = 0; node < dofs.body_at_node.size(); ++node) {
    const int b = dofs.body_at_node[node];
    if (b < 0) continue;
    const int iw = dofs.node_dof[node][0], it = dofs.node_dof[node][1];
    const double w = iw >= 0 ? u(iw) : 0.0;
    const double th = it >= 0 ? u(it) : 0.0;
    const BodyProperties<T>& body = model.bodies[b].body;
    sum += (body.kw - omega * omega * body.m) * (w * w) +
           (body.kt - omega * omega * body.J) * (th * th);
  }
  return sum;
}

/// The 4x4 block of member i at omega on its nodes' DOFs: with the body offsets at its ends,
/// d = E u_nodes and K_nodes = E^T K E, E = blockdiag([1 ea; 0 1], [1 eb; 0 1]).
template <class T>
Matrix4<T> MemberBlock(const Model<T>& model, const DofMap& dofs, int i, const T& omega) {
  const Matrix4<T> E = EndOffsetMatrix(model, dofs, i);
  return E.transpose() * DynamicStiffness(model.members[i].beam, omega) * E;
}

/// Offset from the node's reference point to where tail t attaches (like a member end: +rR
/// of a body for a tail leaving the node to +x, -rL for one arriving from -x), 0 without a body.
template <class T>
T TailOffset(const Model<T>& model, const DofMap& dofs, int t) {
  const Tail<T>& tail = model.tails[t];
  const int body = dofs.body_at_node[tail.node];
  if (body < 0) return T(0.0);
  const BodyProperties<T>& b = model.bodies[body].body;
  return tail.direction > 0 ? T(b.rR) : T(-b.rL);
}

/// The 2x2 block of tail t on its node's (w, theta), E^T K_tail E with E = [1 e; 0 1] (real
/// branch: omega at or below the tail's cut-off; core/semi_infinite.hpp).
template <class T>
TailMatrix<T> TailBlock(const Model<T>& model, const DofMap& dofs, int t, const T& omega) {
  TailMatrix<T> E = TailMatrix<T>::Identity();
  E(0, 1) = TailOffset(model, dofs, t);
  return E.transpose() * TailStiffness(model.tails[t], omega) * E;
}

/// Visits every entry of K(omega) of a model on scalar T as add(row, col, re, im): the members'
/// blocks (with the body offsets of their ends), omega^2 times the bodies' masses subtracted
/// from their springs, then the tails' blocks, each entry once per block it comes from (sum
/// them for K). With `complex` false the tails take the real branch (TailBlock, which throws
/// above a cut-off) and im is null throughout; with `complex` true the tails' entries carry
/// their imaginary parts (TailStiffnessParts: the radiation) in *im, and members and bodies a
/// null im (they are real at any omega).
template <class T, class Add>
void ForEachDynamicStiffnessEntry(const Model<T>& model, const DofMap& dofs, const T& omega,
                                  bool complex, Add&& add) {
  for (size_t i = 0; i < model.members.size(); ++i) {
    const Member<T>& m = model.members[i];
    const Matrix4<T> Kn = MemberBlock(model, dofs, static_cast<int>(i), omega);
    const int g[4] = {dofs.node_dof[m.node_a][0], dofs.node_dof[m.node_a][1],
                      dofs.node_dof[m.node_b][0], dofs.node_dof[m.node_b][1]};
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        if (g[r] >= 0 && g[c] >= 0) add(g[r], g[c], Kn(r, c), static_cast<const T*>(nullptr));
  }
  for (const Body<T>& b : model.bodies) {
    const int iw = dofs.node_dof[b.node][0], it = dofs.node_dof[b.node][1];
    if (iw >= 0)
      add(iw, iw, T(b.body.kw - omega * omega * b.body.m), static_cast<const T*>(nullptr));
    if (it >= 0)
      add(it, it, T(b.body.kt - omega * omega * b.body.J), static_cast<const T*>(nullptr));
  }
  for (size_t t = 0; t < model.tails.size(); ++t) {
    const std::array<int, 2>& g = dofs.node_dof[model.tails[t].node];
    TailMatrix<T> Kt, Ki;
    if (!complex) {
      Kt = TailBlock(model, dofs, static_cast<int>(t), omega);
    } else {
      // E^T (Re K + i Im K) E with the real E of TailBlock.
      TailMatrix<T> E = TailMatrix<T>::Identity();
      E(0, 1) = TailOffset(model, dofs, static_cast<int>(t));
      const auto [re, im] = TailStiffnessParts(model.tails[t], omega);
      Kt = E.transpose() * re * E;
      Ki = E.transpose() * im * E;
    }
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c)
        if (g[r] >= 0 && g[c] >= 0) add(g[r], g[c], Kt(r, c), complex ? &Ki(r, c) : nullptr);
  }
}

/// Dense K(omega) of a model on scalar T (ForEachDynamicStiffnessEntry summed). For small
/// models and tests. With `imag` null the tails take the real branch (throws above a
/// cut-off); otherwise K is complex in any regime, Re K returned and Im K in *imag.
template <class T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> DenseDynamicStiffness(
    const Model<T>& model, const DofMap& dofs, const T& omega,
    Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>* imag = nullptr) {
  const int n = dofs.n_dofs;
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> K(n, n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) K(r, c) = T(0.0);
  if (imag != nullptr) {
    imag->resize(n, n);
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) (*imag)(r, c) = T(0.0);
  }
  ForEachDynamicStiffnessEntry(model, dofs, omega, imag != nullptr,
                               [&](int r, int c, const T& re, const T* im) {
                                 K(r, c) += re;
                                 if (im != nullptr) (*imag)(r, c) += *im;
                               });
  return K;
}

/// Sign count and determinant of K(omega) from an LDL^T factorisation without pivoting
/// (Sylvester's law of inertia: the signs of D are the signs of K's eigenvalues).
struct Inertia {
  int negative_pivots = 0;  ///< s{K}: eigenvalues of K(omega) below zero
  int clamped_count = 0;    ///< sum of the members' J0(omega)
  int det_sign = 1;         ///< sign of det K(omega)
  double log_abs_det = 0;   ///< log |det K(omega)|
  bool singular = false;    ///< a pivot was exactly zero or not finite

  /// Wittrick-Williams count J(omega): natural frequencies strictly below omega.
  int Count() const { return negative_pivots + clamped_count; }
};

/// beta L above which a member is split into equal sub-members for the factorisation.
inline constexpr double kSubdivisionLambda = 2.5;
/// Largest number of sub-members one member is split into.
inline constexpr int kMaxSubdivisions = 256;

/// The model with member i split into n[i] equal sub-members "name#k" (k = 0..n-1); the new
/// interior nodes "name#k" (k = 1..n-1) are appended after the model's nodes, so node and body
/// indices are unchanged. Exact: the condensed stiffness of the pieces is the member's.
template <class T>
Model<T> Subdivide(const Model<T>& model, const std::vector<int>& n) {
  Model<T> out;
  out.name = model.name;
  out.units = model.units;
  out.nodes = model.nodes;
  out.bodies = model.bodies;
  out.supports = model.supports;
  out.tails = model.tails;
  for (size_t i = 0; i < model.members.size(); ++i) {
    const Member<T>& m = model.members[i];
    if (n[i] <= 1) {
      out.members.push_back(m);
      continue;
    }
    BeamProperties<T> piece = m.beam;
    piece.L = m.beam.L / double(n[i]);
    int previous = m.node_a;
    for (int k = 0; k < n[i]; ++k) {
      const int next = k + 1 == n[i] ? m.node_b : out.AddNode(m.name + "#" + std::to_string(k + 1));
      out.members.push_back({m.name + "#" + std::to_string(k), previous, next, piece});
      previous = next;
    }
  }
  return out;
}

/// Number of sub-members for each member of the model at omega.
std::vector<int> SubdivisionCounts(const Model<double>& model, double omega);

/// K(omega) of one model in double, factorised for Wittrick-Williams counting.
///
/// The solver works on its own exact discretisation of the model at each omega:
/// - runs of consecutive members with equal EI and m joined at plain nodes (two member ends,
///   no body, no support) are merged into one member: a uniform beam cut into many short
///   members is the same beam, and the short pieces' large stiffness would only add rounding
///   (its relative effect on a root grows like eps / (beta l)^4);
/// - then every (merged) member is split so that every piece has beta L <= kSubdivisionLambda
///   (at most kMaxSubdivisions pieces): the pieces have no clamped-end poles near the working
///   range, so no pivot is a near-pole impedance and the count stays exact next to roots that
///   lie within e^-(beta L) of a member's clamped-clamped frequency (the cantilever's modes
///   7-20).
/// DOFs are eliminated stiffest node first. Sparsity pattern and symbolic factorisations are
/// reused while the discretisation does not change. Mode vectors are handed out on the
/// user-facing structure of StructureAt (members split, never merged), so that every member's
/// parameters keep their own pieces for derivatives.
class DynamicStiffnessOperator {
 public:
  /// kept_nodes: nodes the solver must not merge away (e.g. where loads act).
  explicit DynamicStiffnessOperator(const Model<double>& model,
                                    const std::vector<int>& kept_nodes = {});

  const Model<double>& model() const { return model_; }
  /// DOFs of the model's own nodes (the numbering of mode vectors returned to users).
  const DofMap& dofs() const { return dofs_; }
  int n_dofs() const { return dofs_.n_dofs; }

  /// A subdivided model and its DOF map.
  struct Structure {
    std::vector<int> counts;
    Model<double> model;
    DofMap dofs;
  };
  /// The user-facing structure at omega: each member split into SubdivisionCounts pieces.
  const Structure& StructureAt(double omega);

  /// The solver's discretisation at omega (pieces per merged member); pass it to Factor and
  /// StableDeterminant to keep det K one continuous function across a bracket.
  std::vector<int> SolverCounts(double omega) const;

  /// Assembles and factorises K(omega); returns its inertia and the members' J0.
  Inertia Factor(double omega);
  Inertia Factor(double omega, const std::vector<int>& solver_counts);

  /// det K(omega) from a pivoted LU factorisation (backward stable, unlike the unpivoted
  /// LDL^T that counts): (sign, log|det|). Used to refine a bracketed root.
  std::pair<int, double> StableDeterminant(double omega, const std::vector<int>& solver_counts);

  /// A unit null vector of K(omega) at a natural frequency omega (inverse iteration), on the
  /// user-facing StructureAt(omega); relative_residual receives |K u| / max|K_ij| of the
  /// solver's K.
  Eigen::VectorXd NullVector(double omega, double* relative_residual = nullptr);

  /// Solves K(omega) u = f for nodal loads f on the model's own DOFs (force in +w, moment in
  /// +theta at each node; every loaded node must be kept, see the constructor). u is on
  /// StructureAt(omega). False when K(omega) is singular (omega a natural frequency).
  bool SolveLoads(double omega, const Eigen::VectorXd& f_model, Eigen::VectorXd* u_structure);

  /// How well a root at omega can be located at all in double: the shift of K's eigenvalue
  /// that crosses zero caused by rounding K's entries, over its rate of change,
  ///   2 eps |u|^T |K| |u| / |u^T (dK/domega) u| / omega  (u the unit null vector),
  /// an estimate (not a bound) of the relative error that the rounding of K's entries leaves.
  /// The assembled entries' rounding biases det K's zero by about this much; no
  /// factorisation or sign test can see it. Large for many short stiff unequal members.
  double RootConditioning(double omega);

  /// The entries of a vector of StructureAt(omega) on the model's own DOFs.
  Eigen::VectorXd RestrictToModelDofs(double omega, const Eigen::VectorXd& u_structure);

 private:
  void Rebuild(const std::vector<int>& solver_counts);
  void Assemble(double omega, const std::vector<int>& solver_counts);
  /// A solver-structure vector read back onto StructureAt(omega) from its exact field.
  Eigen::VectorXd ReadBack(double omega, const Eigen::VectorXd& u_solver);
  /// Unit null vector of the solver's K(omega) (its own DOF numbering).
  Eigen::VectorXd SolverNullVector(double omega, double* relative_residual);

  /// Factorises the assembled K with the pivoted LU (dense below kDenseLuLimit DOFs, else
  /// sparse with the symbolic analysis of the current pattern); false if it failed.
  bool FactorStable();

  static constexpr int kDenseLuLimit = 30;
  Model<double> model_;
  DofMap dofs_;
  Model<double> merged_;                 // the model with uniform runs merged
  std::vector<int> group_of_member_;     // member -> merged member
  std::vector<double> offset_in_group_;  // member start along its merged member
  std::vector<int> merged_node_;         // model node -> merged node, -1 inside a run
  Structure structure_;                  // solver structure (merged, then subdivided)
  Structure user_structure_;             // user-facing structure (subdivided only)
  std::vector<std::array<int, 4>> member_dofs_;
  Eigen::SparseMatrix<double> matrix_;                 // full symmetric pattern
  std::vector<std::array<double*, 16>> member_slots_;  // value slots of each member block
  std::vector<std::array<double*, 2>> body_slots_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>
      ldlt_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> sparse_lu_;
  Eigen::PartialPivLU<Eigen::MatrixXd> dense_lu_;
  bool lu_pattern_analyzed_ = false;
};

extern template double DynamicStiffnessQuadraticForm(const Model<double>&, const DofMap&,
                                                     const double&, const Eigen::VectorXd&);
extern template Dual DynamicStiffnessQuadraticForm(const Model<Dual>&, const DofMap&, const Dual&,
                                                   const Eigen::VectorXd&);

}  // namespace holzer
