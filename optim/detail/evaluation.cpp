#include "optim/detail/evaluation.hpp"

#include <Eigen/QR>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <vector>

namespace holzer::optim::detail {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Number(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

}  // namespace

bool ReadLayout(const LeastSquaresProblem& problem, ProblemLayout* layout, std::string* error) {
  if (!ValidateProblem(problem, error)) return false;
  try {
    const std::vector<Parameter>& parameters = problem.parameters();
    layout->n = static_cast<int>(parameters.size());
    layout->m = problem.NumResiduals();
    layout->lower.resize(layout->n);
    layout->upper.resize(layout->n);
    layout->scale.resize(layout->n);
    for (int j = 0; j < layout->n; ++j) {
      layout->lower(j) = parameters[j].lower;
      layout->upper(j) = parameters[j].upper;
      layout->scale(j) = parameters[j].scale;
    }
    layout->initial = InitialPoint(problem);
  } catch (const std::exception& e) {
    if (error != nullptr) *error = std::string("problem description threw: ") + e.what();
    return false;
  } catch (...) {
    if (error != nullptr) *error = "problem description threw an unknown exception";
    return false;
  }
  return true;
}

bool GuardedEvaluator::Failure(std::string message) {
  ++failures_;
  last_error_ = std::move(message);
  return false;
}

bool GuardedEvaluator::Check(const char* what, int count, bool ok, const std::string& message,
                             const Eigen::VectorXd& x, const Eigen::VectorXd& r,
                             const Eigen::MatrixXd* J) {
  const std::string where = std::string(what) + " (evaluation " + std::to_string(count) + ")";
  if (!ok) {
    return Failure(where + " failed: " + (message.empty() ? "no message" : message));
  }
  if (r.size() != m_) {
    return Failure(where + ": expected " + std::to_string(m_) + " residuals, got " +
                   std::to_string(r.size()));
  }
  for (int i = 0; i < m_; ++i) {
    if (!std::isfinite(r(i))) {
      return Failure(where + ": non-finite residual r(" + std::to_string(i) +
                     ") = " + Number(r(i)));
    }
  }
  if (J != nullptr) {
    if (J->rows() != m_ || J->cols() != n_) {
      return Failure(where + ": expected a " + std::to_string(m_) + " x " + std::to_string(n_) +
                     " Jacobian, got " + std::to_string(J->rows()) + " x " +
                     std::to_string(J->cols()));
    }
    if (!J->allFinite()) return Failure(where + ": non-finite Jacobian entries");
  }
  const double cost = Cost(r);
  if (!has_best_ || cost < best_cost_) {
    has_best_ = true;
    best_cost_ = cost;
    best_x_ = x;
  }
  return true;
}

bool GuardedEvaluator::Residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r) {
  const int count = ++residual_evaluations_;
  std::string message;
  bool ok = false;
  try {
    ok = problem_.Residuals(x, r, &message);
  } catch (const std::exception& e) {
    return Failure("Residuals (evaluation " + std::to_string(count) + ") threw: " + e.what());
  } catch (...) {
    return Failure("Residuals (evaluation " + std::to_string(count) +
                   ") threw an unknown exception");
  }
  return Check("Residuals", count, ok, message, x, r, nullptr);
}

bool GuardedEvaluator::Jacobian(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd& J) {
  const int count = ++jacobian_evaluations_;
  std::string message;
  bool ok = false;
  try {
    ok = problem_.Jacobian(x, r, J, &message);
  } catch (const std::exception& e) {
    return Failure("Jacobian (evaluation " + std::to_string(count) + ") threw: " + e.what());
  } catch (...) {
    return Failure("Jacobian (evaluation " + std::to_string(count) +
                   ") threw an unknown exception");
  }
  return Check("Jacobian", count, ok, message, x, r, &J);
}

double GaussNewtonStepInSigmas(const Eigen::MatrixXd& jz, const Eigen::VectorXd& r,
                               const Eigen::VectorXd& z, const Eigen::VectorXd& lower,
                               const Eigen::VectorXd& upper) {
  const Eigen::VectorXd g = jz.transpose() * r;
  std::vector<Eigen::Index> free_set;
  for (Eigen::Index j = 0; j < z.size(); ++j)
    if (!HeldByBound(z(j), g(j), lower(j), upper(j), kActiveBoundGap)) free_set.push_back(j);
  if (free_set.empty()) return 0.0;
  Eigen::MatrixXd jf(jz.rows(), static_cast<Eigen::Index>(free_set.size()));
  for (std::size_t k = 0; k < free_set.size(); ++k) {
    jf.col(static_cast<Eigen::Index>(k)) = jz.col(free_set[k]);
  }
  const Eigen::VectorXd step = jf.completeOrthogonalDecomposition().solve(-r);
  return (jf * step).norm();
}

SolveStatus VerifyStationary(SolveStatus status, const Eigen::MatrixXd& jz,
                             const Eigen::VectorXd& r, const Eigen::VectorXd& z,
                             const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                             double tolerance, SolveStatus otherwise, std::string* message) {
  if (status != SolveStatus::kConverged) return status;
  const double distance = GaussNewtonStepInSigmas(jz, r, z, lower, upper);
  const bool accepted = distance <= tolerance;
  char note[200];
  std::snprintf(note, sizeof(note),
                "%sbest point is %.3g standard deviations from the linearised optimum (%s %.0e)",
                accepted ? "" : "not converged: ", distance, accepted ? "<=" : ">", tolerance);
  AppendMessage(message, note);
  return accepted ? SolveStatus::kConverged : otherwise;
}

void AppendMessage(std::string* message, const std::string& note) {
  if (note.empty()) return;
  if (!message->empty()) *message += "; ";
  *message += note;
}

void AttachCovariance(const Eigen::MatrixXd* J, double cost, const CovarianceOptions& options,
                      Estimate* estimate) {
  const Eigen::Index n = estimate->x.size();
  if (J == nullptr) {
    estimate->covariance = Eigen::MatrixXd::Constant(n, n, kNaN);
    estimate->standard_deviation = Eigen::VectorXd::Constant(n, kNaN);
    estimate->covariance_status = CovarianceStatus::kNotComputed;
    return;
  }
  CovarianceResult result = CovarianceFromJacobian(*J, options, cost);
  estimate->covariance = std::move(result.covariance);
  estimate->standard_deviation = std::move(result.standard_deviation);
  estimate->covariance_status = result.status;
  if (result.status != CovarianceStatus::kOk) {
    AppendMessage(&estimate->report.message,
                  "covariance " + std::string(ToString(result.status)) + ": " + result.message);
  }
}

Estimate EarlyExit(std::string solver, SolveStatus status, std::string message,
                   const Eigen::VectorXd& x, double seconds) {
  Estimate estimate;
  estimate.x = x;
  estimate.report.solver = std::move(solver);
  estimate.report.status = status;
  estimate.report.message = std::move(message);
  estimate.report.seconds = seconds;
  AttachCovariance(nullptr, kNaN, CovarianceOptions{}, &estimate);
  return estimate;
}

bool StartEstimate(const std::string& solver, const ProblemLayout& layout,
                   GuardedEvaluator& evaluator, const Stopwatch& clock, Estimate* estimate) {
  *estimate = Estimate();
  estimate->report.solver = solver;
  Eigen::VectorXd r;
  if (!evaluator.Residuals(layout.initial, r)) {
    *estimate = EarlyExit(solver, SolveStatus::kNumericalFailure,
                          "at the initial point: " + evaluator.last_error(), layout.initial,
                          clock.Seconds());
    estimate->report.residual_evaluations = evaluator.residual_evaluations();
    return false;
  }
  estimate->report.initial_cost = Cost(r);
  return true;
}

void FinishEstimate(SolveStatus status, const std::string& message, int iterations,
                    const GuardedEvaluator& evaluator, const Eigen::MatrixXd* J,
                    const CovarianceOptions& covariance, const Stopwatch& clock,
                    Estimate* estimate) {
  SolveReport& report = estimate->report;
  report.status = status;
  report.message = message;
  report.iterations = iterations;
  report.residual_evaluations = evaluator.residual_evaluations();
  report.jacobian_evaluations = evaluator.jacobian_evaluations();
  AttachCovariance(J, report.final_cost, covariance, estimate);
  report.seconds = clock.Seconds();
}

}  // namespace holzer::optim::detail
