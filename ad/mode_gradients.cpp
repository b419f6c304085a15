// Derivatives of a mode shape (Nelson-type bordered system, solved in double).
//
// At a simple root, K(omega) u = 0 with the structure's K symmetric. Along a parameter p:
//   K u' + (dK/domega u) omega' = -(dK/dp) u,                                        (1)
// which fixes u' up to multiples of u; the border u^T u' = 0 removes that freedom:
//   [ K       K_omega u ] [ u'     ]   [ -K_p u ]
//   [ u^T     0         ] [ omega' ] = [  0     ].                                   (2)
// (2) is nonsingular for a simple root because u^T K_omega u != 0. Its solution gives the
// Dual vector u + u' eps and omega + omega' eps; the shape at the sensor and the generalised
// mass m = int m w^2 + bodies are then evaluated on Duals, and Y = w / sqrt(m) carries the
// derivative of the normalisation as well. omega' equals FrequencyGradient's value (a test).
#include "ad/mode_gradients.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

#include "core/quadrature.hpp"

namespace holzer {

namespace {

/// Piece and local coordinate of the sensor in the subdivided model (scalar T: L may vary).
template <class T>
std::pair<int, T> SensorPiece(const Model<T>& sub_model, const std::vector<int>& counts,
                              const SensorLocation& sensor) {
  int first = 0;
  for (int j = 0; j < sensor.member; ++j) first += std::max(1, counts[j]);
  const int n = std::max(1, counts[sensor.member]);
  const T& h = sub_model.members[first].beam.L;
  const int k = std::clamp(static_cast<int>(std::floor(sensor.x / Value(h))), 0, n - 1);
  return {first + k, T(sensor.x) - double(k) * h};
}

/// Generalised mass of the shape u on the subdivided model (scalar T).
template <class T>
T GeneralizedMass(const Model<T>& sub_model, const DofMap& dofs, const VectorX<T>& u,
                  const T& omega) {
  T sum(0.0);
  for (size_t p = 0; p < sub_model.members.size(); ++p) {
    const T& h = sub_model.members[p].beam.L;
    for (int g = 0; g < kGaussPoints; ++g) {
      const T x = 0.5 * (1.0 + kGaussX[g]) * h;
      const Vector4<T> z = StructureStateAt(sub_model, dofs, u, omega, static_cast<int>(p), x);
      sum += 0.5 * kGaussW[g] * h * sub_model.members[p].beam.m * z(0) * z(0);
    }
  }
  for (const Body<T>& b : sub_model.bodies) {
    const int iw = dofs.node_dof[b.node][0], it = dofs.node_dof[b.node][1];
    const T w = iw >= 0 ? T(u(iw)) : T(0.0), th = it >= 0 ? T(u(it)) : T(0.0);
    sum += b.body.m * w * w + b.body.J * th * th;
  }
  return sum;
}

void CheckSensor(const Model<double>& model, const SensorLocation& sensor) {
  if (sensor.member < 0 || sensor.member >= static_cast<int>(model.members.size()))
    throw std::invalid_argument("sensor: member index " + std::to_string(sensor.member) +
                                " out of range");
  const double L = model.members[sensor.member].beam.L;
  if (!(sensor.x >= 0.0 && sensor.x <= L))
    throw std::invalid_argument("sensor: expected 0 <= x <= L = " + std::to_string(L) +
                                " on member " + model.members[sensor.member].name + ", got " +
                                std::to_string(sensor.x));
}

}  // namespace

SensorModes<double> SensorModeValues(DynamicStiffnessOperator& op, const std::vector<double>& omega,
                                     const SensorLocation& sensor) {
  CheckSensor(op.model(), sensor);
  SensorModes<double> out;
  for (double w : omega) {
    const Mode mode = ComputeMode(op, w);
    if (mode.status != ComputationStatus::kSuccess) throw std::runtime_error(mode.message);
    out.omega.push_back(w);
    out.shape.push_back(ModeStateAt(mode, sensor.member, sensor.x)(0));
  }
  return out;
}

SensorModes<Dual> SensorModesWithDerivatives(DynamicStiffnessOperator& op,
                                             const std::vector<double>& omega,
                                             const SensorLocation& sensor,
                                             const std::vector<std::string>& names) {
  CheckSensor(op.model(), sensor);
  const int n = static_cast<int>(names.size());
  if (n + 1 > kMaxDerivatives)
    throw std::invalid_argument("SensorModesWithDerivatives: expected at most " +
                                std::to_string(kMaxDerivatives - 1) + " parameters, got " +
                                std::to_string(n));
  SensorModes<Dual> out;
  for (double w : omega) {
    const Mode mode = ComputeMode(op, w);
    if (mode.status != ComputationStatus::kSuccess) throw std::runtime_error(mode.message);
    const DynamicStiffnessOperator::Structure& s = *mode.structure;
    // K, K_omega and K_p from one Dual assembly seeded in omega (0) and p (1..n).
    const Model<Dual> seeded = Subdivide(SeedParameters(op.model(), names, n + 1, 1), s.counts);
    const Eigen::Matrix<Dual, Eigen::Dynamic, Eigen::Dynamic> Kd =
        DenseDynamicStiffness(seeded, s.dofs, MakeVariable(w, n + 1, 0));
    const int m = s.dofs.n_dofs;
    Eigen::MatrixXd K(m, m);
    std::vector<Eigen::MatrixXd> dK(n + 1, Eigen::MatrixXd(m, m));
    for (int r = 0; r < m; ++r)
      for (int c = 0; c < m; ++c) {
        K(r, c) = Kd(r, c).value();
        for (int k = 0; k <= n; ++k)
          dK[k](r, c) = Kd(r, c).derivatives().size() > k ? Kd(r, c).derivatives()(k) : 0.0;
      }
    // Bordered system (2).
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(m + 1, m + 1);
    B.topLeftCorner(m, m) = K;
    B.block(0, m, m, 1) = dK[0] * mode.u;
    B.block(m, 0, 1, m) = mode.u.transpose();
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(B);
    VectorX<Dual> ud(m);
    for (int j = 0; j < m; ++j) ud(j) = MakeConstant(mode.u(j), n);
    Dual wd = MakeConstant(w, n);
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m + 1);
      rhs.head(m) = -dK[k + 1] * mode.u;
      const Eigen::VectorXd sol = lu.solve(rhs);
      for (int j = 0; j < m; ++j) ud(j).derivatives()(k) = sol(j);
      wd.derivatives()(k) = sol(m);
    }
    // The shape and its normalisation on Duals (directions 0..n-1 = parameters).
    const Model<Dual> sub = Subdivide(SeedParameters(op.model(), names, n, 0), s.counts);
    const auto [piece, x_local] = SensorPiece(sub, s.counts, sensor);
    const Dual raw = StructureStateAt(sub, s.dofs, ud, wd, piece, x_local)(0);
    const Dual mass = GeneralizedMass(sub, s.dofs, ud, wd);
    out.omega.push_back(wd);
    out.shape.push_back(raw / sqrt(mass));
  }
  return out;
}

}  // namespace holzer
