#include "optim/report.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace holzer::optim {
namespace {

/// A parameter whose row in the orthonormal null-space basis of J D is longer than this is
/// unidentifiable (dimensionless; ~sqrt(machine epsilon)).
constexpr double kNullSpaceRowTolerance = 1.5e-8;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

CovarianceResult Undefined(int n, CovarianceStatus status, std::string message) {
  CovarianceResult result;
  result.covariance = Eigen::MatrixXd::Constant(n, n, kNaN);
  result.standard_deviation = Eigen::VectorXd::Constant(n, kNaN);
  result.status = status;
  result.message = std::move(message);
  return result;
}

}  // namespace

const char* ToString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kConverged:
      return "converged";
    case SolveStatus::kMaxIterations:
      return "max iterations";
    case SolveStatus::kNumericalFailure:
      return "numerical failure";
    case SolveStatus::kInvalidProblem:
      return "invalid problem";
    case SolveStatus::kSolverFailure:
      return "solver failure";
  }
  return "unknown";
}

const char* ToString(CovarianceStatus status) {
  switch (status) {
    case CovarianceStatus::kOk:
      return "ok";
    case CovarianceStatus::kRankDeficient:
      return "rank deficient";
    case CovarianceStatus::kNoDegreesOfFreedom:
      return "no degrees of freedom";
    case CovarianceStatus::kNonFinite:
      return "non-finite";
    case CovarianceStatus::kNotComputed:
      return "not computed";
  }
  return "unknown";
}

std::string SolveReport::Summary() const {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer),
                ": %s, %d iterations, %d evaluations, cost %.6g -> %.6g, %.3g s", ToString(status),
                iterations, residual_evaluations + jacobian_evaluations, initial_cost, final_cost,
                seconds);
  return solver + buffer;
}

// Covariance of a whitened least-squares estimate.
//
//   (1) C = (J^T J)^-1                       inverse Fisher information
//   (2) J D = U S V^T, D = diag(1 / |J_:,j|)  equilibrate columns, then thin SVD
//   (3) C = D V_r S_r^-2 V_r^T D              keep the r singular values > tol * s_max
//   (4) C <- s^2 C, s^2 = 2 cost / (m - n)    when the noise level is unknown
// (3) is the pseudo-inverse when r < n; then the columns n-r..n of V span the directions the
// data do not determine and every parameter with a component along them gets std = +inf.
CovarianceResult CovarianceFromJacobian(const Eigen::MatrixXd& J, const CovarianceOptions& options,
                                        double cost) {
  if (!(options.rank_tolerance >= 0.0 && options.rank_tolerance < 1.0)) {
    throw std::invalid_argument("CovarianceFromJacobian: expected 0 <= rank_tolerance < 1, got " +
                                std::to_string(options.rank_tolerance));
  }
  const int m = static_cast<int>(J.rows());
  const int n = static_cast<int>(J.cols());
  if (!J.allFinite()) {
    return Undefined(n, CovarianceStatus::kNonFinite, "Jacobian has non-finite entries");
  }
  double residual_variance = 1.0;
  if (options.scale_by_residual_variance) {
    if (!(std::isfinite(cost) && cost >= 0.0)) {
      return Undefined(n, CovarianceStatus::kNonFinite,
                       "expected a finite cost >= 0 to scale by the residual variance, got " +
                           std::to_string(cost));
    }
    if (m <= n) {
      return Undefined(n, CovarianceStatus::kNoDegreesOfFreedom,
                       "residual variance needs m > n, got m = " + std::to_string(m) +
                           ", n = " + std::to_string(n));
    }
    residual_variance = 2.0 * cost / (m - n);  // (4)
  }

  CovarianceResult result;
  result.residual_variance = residual_variance;
  if (n == 0) {
    result.covariance.resize(0, 0);
    result.standard_deviation.resize(0);
    result.status = CovarianceStatus::kOk;
    return result;
  }

  // (2)
  Eigen::VectorXd d(n);
  for (int j = 0; j < n; ++j) {
    const double norm = J.col(j).norm();
    d(j) = norm > 0.0 ? 1.0 / norm : 1.0;
  }
  const Eigen::MatrixXd jd = J * d.asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jd, Eigen::ComputeFullV);
  const Eigen::VectorXd& s = svd.singularValues();  // min(m, n) entries, descending
  const Eigen::MatrixXd& v = svd.matrixV();         // n x n
  const double s_max = s.size() > 0 ? s(0) : 0.0;
  int rank = 0;
  while (rank < s.size() && s(rank) > options.rank_tolerance * s_max && s(rank) > 0.0) ++rank;
  result.rank = rank;
  result.condition_number = (s.size() == n && s(n - 1) > 0.0) ? s_max / s(n - 1) : kInf;

  // (3)
  const Eigen::MatrixXd v_r = v.leftCols(rank);
  const Eigen::VectorXd inverse_s2 = s.head(rank).array().square().inverse();
  result.covariance = residual_variance * d.asDiagonal() * v_r * inverse_s2.asDiagonal() *
                      v_r.transpose() * d.asDiagonal();
  result.standard_deviation = result.covariance.diagonal().array().max(0.0).sqrt();

  if (rank == n) {
    result.status = CovarianceStatus::kOk;
    return result;
  }
  result.status = CovarianceStatus::kRankDeficient;
  const Eigen::MatrixXd null_space = v.rightCols(n - rank);
  std::string unidentifiable;
  for (int i = 0; i < n; ++i) {
    if (null_space.row(i).norm() > kNullSpaceRowTolerance) {
      result.standard_deviation(i) = kInf;
      unidentifiable += (unidentifiable.empty() ? "" : ", ") + std::to_string(i);
    }
  }
  result.message = "Jacobian has rank " + std::to_string(rank) + " of " + std::to_string(n) +
                   "; unidentifiable parameter indices: " + unidentifiable;
  return result;
}

}  // namespace holzer::optim
