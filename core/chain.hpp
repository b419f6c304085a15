// Holzer's transfer-matrix chain for a planar chain of members and bodies (seed 000 sections
// 2-3): the chain product (eq. 2.20), the boundary conditions (eqs. 3.2-3.4) and the
// characteristic function (eq. 3.6 / 3.7). Exact but limited to moderate beta L (products of
// cosh lose digits and overflow); the root finder uses the dynamic stiffness instead, and this
// serves as an independent check of it.
#pragma once

#include <stdexcept>
#include <string>

#include "core/model.hpp"

namespace holzer {

/// Transfer matrix from the left end of a chain (node 0) to its right end: the product of the
/// point matrices of bodies and the field matrices of members in chain order (eq. 2.20).
/// Requires members i from node i to node i + 1; throws std::invalid_argument otherwise.
/// A body at the first or last node is included (its outer offset is irrelevant there).
template <class T>
Matrix4<T> ChainTransferMatrix(const Model<T>& model, const T& omega) {
  const int n = static_cast<int>(model.members.size());
  for (int i = 0; i < n; ++i)
    if (model.members[i].node_a != i || model.members[i].node_b != i + 1)
      throw std::invalid_argument("ChainTransferMatrix: model '" + model.name +
                                  "' is not a chain (member " + model.members[i].name +
                                  " is not from node " + std::to_string(i) + " to node " +
                                  std::to_string(i + 1) + ")");
  auto body_at = [&](int node) -> const Body<T>* {
    for (const Body<T>& b : model.bodies)
      if (b.node == node) return &b;
    return nullptr;
  };
  // A body's point matrix maps the state just after the incoming member's end to the state
  // at the outgoing member's start; at the chain ends only the half on the member side exists.
  Matrix4<T> phi = Matrix4<T>::Identity();
  for (int node = 0; node <= n; ++node) {
    if (const Body<T>* b = body_at(node)) {
      BodyProperties<T> props = b->body;
      if (node == 0) props.rL = T(0.0);
      if (node == n) props.rR = T(0.0);
      phi = PointMatrix(props, omega) * phi;
    }
    if (node < n) {
      const BeamProperties<T>& beam = model.members[node].beam;
      phi = FieldMatrix(beam, omega, beam.L) * phi;
    }
  }
  return phi;
}

/// Indices into z = (w, theta, M, V) that a boundary condition leaves unknown (free) and
/// those it sets to zero (held).
inline void BoundaryIndices(SupportKind kind, int unknown[2], int zero[2]) {
  switch (kind) {
    case SupportKind::kClamped:
      unknown[0] = 2, unknown[1] = 3, zero[0] = 0, zero[1] = 1;
      return;
    case SupportKind::kPinned:
      unknown[0] = 1, unknown[1] = 3, zero[0] = 0, zero[1] = 2;
      return;
    case SupportKind::kSliding:
      unknown[0] = 0, unknown[1] = 2, zero[0] = 1, zero[1] = 3;
      return;
    case SupportKind::kFree:
      unknown[0] = 0, unknown[1] = 1, zero[0] = 2, zero[1] = 3;
      return;
  }
}

/// Characteristic function of a chain with supports `left` at node 0 and `right` at the last
/// node (eq. 3.6): the 2x2 determinant of the rows of Phi that the right condition holds at
/// zero and the columns of the left state that the left condition leaves unknown. For the
/// cantilever it is proportional to 1 + cos(bL) cosh(bL).
template <class T>
T CharacteristicFunction(const Model<T>& model, const T& omega, SupportKind left,
                         SupportKind right) {
  const Matrix4<T> phi = ChainTransferMatrix(model, omega);
  int lu[2] = {2, 3}, lz[2] = {0, 1}, ru[2] = {0, 1}, rz[2] = {2, 3};
  BoundaryIndices(left, lu, lz);
  BoundaryIndices(right, ru, rz);
  return phi(rz[0], lu[0]) * phi(rz[1], lu[1]) - phi(rz[0], lu[1]) * phi(rz[1], lu[0]);
}

}  // namespace holzer
