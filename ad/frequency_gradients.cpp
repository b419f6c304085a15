// Implicit differentiation of a natural frequency.
//
// At a simple root omega of the dynamic stiffness, K(omega; p) u = 0 with u != 0 and K
// symmetric. Differentiating u^T K(omega(p); p) u = 0 along p_k with K u = 0 = u^T K:
//   u^T (dK/domega) u * domega/dp_k + u^T (dK/dp_k) u = 0,                          (1)
//   domega/dp_k = -(u^T dK/dp_k u) / (u^T dK/domega u).                             (2)
// Both quadratic forms come from one evaluation of u^T K u on Dual numbers seeded in omega
// (direction 0) and the parameters (directions 1..n). u is the null vector of the subdivided
// structure (pieces with beta L <= 2.5): its condensed matrices are the members' own, so (2)
// is the same, but no near-pole entries of size 1/delta enter the products.
// Also, u^T dK/d(omega^2) u = -(kinetic energy coefficient) for exact members, so
//   m_gen = -u^T (dK/domega) u / (2 omega).                                         (3)
#include "ad/frequency_gradients.hpp"

#include <cmath>
#include <limits>

#include "ad/scalars.hpp"

namespace holzer {

namespace {

/// The subdivided structure at omega seeded in omega (direction 0) and names (1..n).
Dual SeededQuadraticForm(DynamicStiffnessOperator& op, double omega,
                         const std::vector<std::string>& names, const Eigen::VectorXd& u) {
  const int n = static_cast<int>(names.size()) + 1;
  const DynamicStiffnessOperator::Structure& s = op.StructureAt(omega);
  const Model<Dual> seeded = Subdivide(SeedParameters(op.model(), names, n, 1), s.counts);
  const Dual w = MakeVariable(omega, n, 0);
  return DynamicStiffnessQuadraticForm(seeded, s.dofs, w, u);
}

}  // namespace

Eigen::VectorXd FrequencyGradient(DynamicStiffnessOperator& op, double omega,
                                  const std::vector<std::string>& names) {
  for (const std::string& name : names) (void)op.model().Parameter(name);  // validates names
  const Eigen::VectorXd u = op.NullVector(omega);
  Eigen::VectorXd gradient(names.size());
  constexpr size_t kChunk = kMaxDerivatives - 1;
  for (size_t first = 0; first < names.size() || first == 0; first += kChunk) {
    const std::vector<std::string> chunk(
        names.begin() + first, names.begin() + std::min(names.size(), first + kChunk));
    const Dual q = SeededQuadraticForm(op, omega, chunk, u);
    const double dq_domega = q.derivatives()(0);  // eq. (2), denominator
    for (size_t k = 0; k < chunk.size(); ++k)
      gradient(first + k) = -q.derivatives()(k + 1) / dq_domega;
    if (names.empty()) break;
  }
  return gradient;
}

Eigen::MatrixXd FrequencyGradients(DynamicStiffnessOperator& op, const FrequencyResult& result,
                                   const std::vector<std::string>& names) {
  const int modes = static_cast<int>(result.omega.size());
  Eigen::MatrixXd g(modes, names.size());
  for (int i = 0; i < modes; ++i) {
    if (result.multiplicity[i] > 1 || result.omega[i] == 0.0) {
      g.row(i).setConstant(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    g.row(i) = FrequencyGradient(op, result.omega[i], names).transpose();
  }
  return g;
}

double GeneralizedMassFromStiffness(DynamicStiffnessOperator& op, double omega,
                                    const Eigen::VectorXd& u_structure) {
  const Dual q = SeededQuadraticForm(op, omega, {}, u_structure);
  return -q.derivatives()(0) / (2.0 * omega);  // eq. (3)
}

}  // namespace holzer
