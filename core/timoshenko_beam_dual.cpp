// The Timoshenko member (core/timoshenko_beam.hpp) on Dual: its evaluations through fixed-size
// duals in the reduced parameters, and its templates instantiated once (double's are in
// core/timoshenko_beam.cpp, a unit per scalar as for the Euler member).
#include <algorithm>

#include "core/timoshenko_beam.hpp"

namespace holzer {
namespace timoshenko_detail {
namespace {

// The derivative vector of x with n entries (zeros for a constant without derivatives).
Eigen::VectorXd DerivativesOf(const Dual& x, Eigen::Index n) {
  if (x.derivatives().size() == 0) return Eigen::VectorXd::Zero(n);
  return x.derivatives();
}

}  // namespace

// Kh on Duals: one fixed-size Dual3 evaluation in (q, rho, sigma), chained.
Matrix4<Dual> ReducedStiffnessChained(const Dual& q, const Dual& rho, const Dual& sigma) {
  const Matrix4<Dual3> K = ReducedStiffness(Dual3(q.value(), 3, 0), Dual3(rho.value(), 3, 1),
                                            Dual3(sigma.value(), 3, 2));
  const Eigen::Index n =
      std::max({q.derivatives().size(), rho.derivatives().size(), sigma.derivatives().size()});
  const Eigen::VectorXd dq = DerivativesOf(q, n), dr = DerivativesOf(rho, n),
                        ds = DerivativesOf(sigma, n);
  Matrix4<Dual> R;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Eigen::Vector3d& g = K(i, j).derivatives();
      R(i, j) = Dual(K(i, j).value(), DualVector(dq * g(0) + dr * g(1) + ds * g(2)));
    }
  return R;
}

// The reduced state matrix on Duals: one Dual4 evaluation in (q, rho, sigma, xi), chained.
Matrix4<Dual> ReducedStateMatrixChained(const Dual& q, const Dual& rho, const Dual& sigma,
                                        const Dual& xi) {
  const Matrix4<Dual4> Z = ReducedStateMatrix(Dual4(q.value(), 4, 0), Dual4(rho.value(), 4, 1),
                                              Dual4(sigma.value(), 4, 2), Dual4(xi.value(), 4, 3));
  const Eigen::Index n = std::max({q.derivatives().size(), rho.derivatives().size(),
                                   sigma.derivatives().size(), xi.derivatives().size()});
  const Eigen::VectorXd dq = DerivativesOf(q, n), dr = DerivativesOf(rho, n),
                        ds = DerivativesOf(sigma, n), dx = DerivativesOf(xi, n);
  Matrix4<Dual> R;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Eigen::Vector4d& g = Z(i, j).derivatives();
      R(i, j) = Dual(Z(i, j).value(), DualVector(dq * g(0) + dr * g(1) + ds * g(2) + dx * g(3)));
    }
  return R;
}

}  // namespace timoshenko_detail

HOLZER_INSTANTIATE(HOLZER_TIMOSHENKO_BEAM_INSTANCES, Dual)

}  // namespace holzer
