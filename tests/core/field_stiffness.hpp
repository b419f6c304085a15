// Test helper: the member dynamic stiffness recovered from the field matrix, an independent
// route to K (solve z(L) = F z(0) for the end forces of unit end displacements).
#pragma once

#include <Eigen/LU>

#include "core/euler_beam.hpp"

namespace holzer::testing {

inline Matrix4<double> StiffnessFromField(const BeamProperties<double>& p, double omega) {
  const Matrix4<double> F = FieldMatrix(p, omega, p.L);
  Matrix4<double> K;
  for (int c = 0; c < 4; ++c) {
    Vector4<double> d = Vector4<double>::Zero();
    d(c) = 1.0;
    // (wL, thL) = Fdd (w0, th0) + Fdf (M0, V0)
    const Eigen::Vector2d rhs = d.tail<2>() - F.block<2, 2>(0, 0) * d.head<2>();
    const Eigen::Vector2d mv = F.block<2, 2>(0, 2).partialPivLu().solve(rhs);
    const Eigen::Vector2d end = F.block<2, 2>(2, 0) * d.head<2>() + F.block<2, 2>(2, 2) * mv;
    K.col(c) << mv(1), -mv(0), -end(1), end(0);
  }
  return K;
}

}  // namespace holzer::testing
