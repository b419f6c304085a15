#include "optim/ipopt_solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>

#include "optim/detail/evaluation.hpp"

namespace holzer::optim {
namespace {

using Ipopt::Index;
using Ipopt::Number;

/// Ipopt reads bounds at or beyond this magnitude as infinite.
constexpr double kIpoptInfinity = 2e19;

/// minimise f(z) = 0.5 |r(S z)|^2, lz <= z <= uz (no constraints g):
///   grad f = S J^T r,   Hessian (Gauss-Newton) H = S J^T J S, lower triangle, dense.
/// Every callback catches everything, records the message and returns false.
class LeastSquaresNlp final : public Ipopt::TNLP {
 public:
  LeastSquaresNlp(const detail::ProblemLayout& layout, detail::GuardedEvaluator& evaluator,
                  bool limited_memory)
      : layout_(layout),
        evaluator_(evaluator),
        limited_memory_(limited_memory),
        lz_(layout.lower.cwiseQuotient(layout.scale)),
        uz_(layout.upper.cwiseQuotient(layout.scale)) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = layout_.n;
    m = 0;
    nnz_jac_g = 0;
    nnz_h_lag = limited_memory_ ? 0 : layout_.n * (layout_.n + 1) / 2;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index, Number*, Number*) override {
    for (Index j = 0; j < n; ++j) {
      x_l[j] = std::isfinite(lz_(j)) ? lz_(j) : -kIpoptInfinity;
      x_u[j] = std::isfinite(uz_(j)) ? uz_(j) : kIpoptInfinity;
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    if (!init_x) return true;
    const Eigen::VectorXd z0 =
        detail::Clamp(layout_.initial.cwiseQuotient(layout_.scale), lz_, uz_);
    for (Index j = 0; j < n; ++j) x[j] = z0(j);
    return true;
  }

  bool eval_f(Index, const Number* z, bool, Number& obj_value) override {
    return Guard("eval_f", [&] {
      if (!UpdateResiduals(z)) return false;
      obj_value = detail::Cost(r_);
      return true;
    });
  }

  bool eval_grad_f(Index n, const Number* z, bool, Number* grad_f) override {
    return Guard("eval_grad_f", [&] {
      if (!UpdateJacobian(z)) return false;
      const Eigen::VectorXd g = jz_.transpose() * r_;
      for (Index j = 0; j < n; ++j) grad_f[j] = g(j);
      return true;
    });
  }

  bool eval_g(Index, const Number*, bool, Index, Number*) override { return true; }

  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) override {
    return true;
  }

  bool eval_h(Index n, const Number* z, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* i_row, Index* j_col, Number* values) override {
    if (limited_memory_) return false;
    return Guard("eval_h", [&] {
      if (values == nullptr) {
        Index k = 0;
        for (Index i = 0; i < n; ++i) {
          for (Index j = 0; j <= i; ++j, ++k) {
            i_row[k] = i;
            j_col[k] = j;
          }
        }
        return true;
      }
      if (!UpdateJacobian(z)) return false;
      Index k = 0;
      for (Index i = 0; i < n; ++i) {
        for (Index j = 0; j <= i; ++j, ++k) values[k] = obj_factor * hessian_(i, j);
      }
      return true;
    });
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* z, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    try {
      finalized_ = true;
      solver_return_ = status;
      final_objective_ = obj_value;
      final_z_ = Eigen::Map<const Eigen::VectorXd>(z, n);
    } catch (...) {
      finalized_ = false;
    }
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    if (iter > iterations_) iterations_ = iter;
    return true;
  }

  bool finalized() const { return finalized_; }
  Ipopt::SolverReturn solver_return() const { return solver_return_; }
  const Eigen::VectorXd& final_z() const { return final_z_; }
  double final_objective() const { return final_objective_; }
  int iterations() const { return iterations_; }
  const std::string& callback_error() const { return callback_error_; }

 private:
  template <class Body>
  bool Guard(const char* name, Body&& body) {
    try {
      return body();
    } catch (const std::exception& e) {
      callback_error_ = std::string(name) + " threw: " + e.what();
    } catch (...) {
      callback_error_ = std::string(name) + " threw an unknown exception";
    }
    return false;
  }

  void SetPoint(const Number* z) {
    const Eigen::Map<const Eigen::VectorXd> zm(z, layout_.n);
    if (has_point_ && (zm.array() == z_.array()).all()) return;
    has_point_ = true;
    z_ = zm;
    x_ = detail::Clamp(z_.cwiseProduct(layout_.scale), layout_.lower, layout_.upper);
    residuals_valid_ = false;
    jacobian_valid_ = false;
  }

  bool UpdateResiduals(const Number* z) {
    SetPoint(z);
    if (!residuals_valid_) residuals_valid_ = evaluator_.Residuals(x_, r_);
    return residuals_valid_;
  }

  bool UpdateJacobian(const Number* z) {
    SetPoint(z);
    if (jacobian_valid_) return true;
    jacobian_valid_ = evaluator_.Jacobian(x_, r_, J_);
    if (!jacobian_valid_) {
      residuals_valid_ = false;
      return false;
    }
    residuals_valid_ = true;
    jz_ = J_ * layout_.scale.asDiagonal();
    hessian_ = jz_.transpose() * jz_;
    return true;
  }

  const detail::ProblemLayout& layout_;
  detail::GuardedEvaluator& evaluator_;
  bool limited_memory_;
  Eigen::VectorXd lz_;
  Eigen::VectorXd uz_;

  bool has_point_ = false;
  bool residuals_valid_ = false;
  bool jacobian_valid_ = false;
  Eigen::VectorXd z_;
  Eigen::VectorXd x_;
  Eigen::VectorXd r_;
  Eigen::MatrixXd J_;
  Eigen::MatrixXd jz_;
  Eigen::MatrixXd hessian_;

  bool finalized_ = false;
  Ipopt::SolverReturn solver_return_ = Ipopt::UNASSIGNED;
  double final_objective_ = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd final_z_;
  int iterations_ = 0;
  std::string callback_error_;
};

std::string ToString(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "unknown";
}

SolveStatus Classify(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      return SolveStatus::kConverged;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded:
      return SolveStatus::kMaxIterations;
    case Ipopt::Search_Direction_Becomes_Too_Small:
    case Ipopt::Diverging_Iterates:
    case Ipopt::Restoration_Failed:
    case Ipopt::Error_In_Step_Computation:
    case Ipopt::Invalid_Number_Detected:
      return SolveStatus::kNumericalFailure;
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
    case Ipopt::Invalid_Problem_Definition:
      return SolveStatus::kInvalidProblem;
    default:
      return SolveStatus::kSolverFailure;
  }
}

void ValidateOptions(const IpoptOptions& o) {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("IpoptOptions: expected " + what);
  };
  if (o.max_iterations < 0) fail("max_iterations >= 0, got " + std::to_string(o.max_iterations));
  if (!(o.tolerance > 0.0)) fail("tolerance > 0, got " + std::to_string(o.tolerance));
  if (!(o.max_seconds > 0.0)) fail("max_seconds > 0, got " + std::to_string(o.max_seconds));
  if (!(o.stationarity_tolerance >= 0.0))
    fail("stationarity_tolerance >= 0, got " + std::to_string(o.stationarity_tolerance));
  if (o.print_level < 0 || o.print_level > 12) {
    fail("0 <= print_level <= 12, got " + std::to_string(o.print_level));
  }
}

void SetOptions(Ipopt::IpoptApplication& app, const IpoptOptions& o) {
  Ipopt::OptionsList& list = *app.Options();
  const auto check = [](bool ok, const std::string& name, const std::string& value) {
    if (!ok) {
      throw std::invalid_argument("IpoptOptions: Ipopt rejected option '" + name + "' = " + value);
    }
  };
  check(list.SetIntegerValue("print_level", o.print_level), "print_level",
        std::to_string(o.print_level));
  check(list.SetStringValue("sb", o.print_level > 0 ? "no" : "yes"), "sb", "yes");
  check(list.SetIntegerValue("max_iter", o.max_iterations), "max_iter",
        std::to_string(o.max_iterations));
  check(list.SetNumericValue("tol", o.tolerance), "tol", std::to_string(o.tolerance));
  check(list.SetNumericValue("max_cpu_time", o.max_seconds), "max_cpu_time",
        std::to_string(o.max_seconds));
  check(list.SetStringValue("hessian_approximation", o.limited_memory ? "limited-memory" : "exact"),
        "hessian_approximation", o.limited_memory ? "limited-memory" : "exact");
  // Stay inside the original bounds, where the problem is defined.
  check(list.SetNumericValue("bound_relax_factor", 0.0), "bound_relax_factor", "0");
  for (const auto& [name, value] : o.string_options) {
    check(list.SetStringValue(name, value), name, value);
  }
  for (const auto& [name, value] : o.numeric_options) {
    check(list.SetNumericValue(name, value), name, std::to_string(value));
  }
  for (const auto& [name, value] : o.integer_options) {
    check(list.SetIntegerValue(name, value), name, std::to_string(value));
  }
}

}  // namespace

Estimate SolveIpopt(const LeastSquaresProblem& problem, const IpoptOptions& options) {
  ValidateOptions(options);
  const detail::Stopwatch clock;
  const std::string solver = "ipopt";

  detail::ProblemLayout layout;
  std::string error;
  if (!detail::ReadLayout(problem, &layout, &error)) {
    return detail::EarlyExit(solver, SolveStatus::kInvalidProblem, error, Eigen::VectorXd(),
                             clock.Seconds());
  }
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  SetOptions(*app, options);  // throws std::invalid_argument for rejected options

  detail::GuardedEvaluator evaluator(problem, layout.n, layout.m);
  // The start is evaluated here so that initial_cost is known and a model that cannot be
  // evaluated at all is reported before Ipopt starts.
  Estimate estimate;
  if (!detail::StartEstimate(solver, layout, evaluator, clock, &estimate)) return estimate;
  SolveReport& report = estimate.report;
  Eigen::VectorXd r;

  auto* nlp = new LeastSquaresNlp(layout, evaluator, options.limited_memory);
  const Ipopt::SmartPtr<Ipopt::TNLP> nlp_holder = nlp;
  Ipopt::ApplicationReturnStatus ipopt_status = Ipopt::Internal_Error;
  std::string ipopt_error;
  try {
    ipopt_status = app->Initialize("");
    if (ipopt_status == Ipopt::Solve_Succeeded) ipopt_status = app->OptimizeTNLP(nlp_holder);
  } catch (const std::exception& e) {
    ipopt_status = Ipopt::NonIpopt_Exception_Thrown;
    ipopt_error = std::string("Ipopt threw: ") + e.what();
  } catch (...) {
    ipopt_status = Ipopt::NonIpopt_Exception_Thrown;
    ipopt_error = "Ipopt threw an unknown exception";
  }

  SolveStatus status = Classify(ipopt_status);
  std::string message = "Ipopt: " + ToString(ipopt_status) + " (" +
                        std::to_string(static_cast<int>(ipopt_status)) + ")";
  detail::AppendMessage(&message, ipopt_error);
  // Evaluation failures explain a failed solve; after a recovery they are only a note.
  const bool failed =
      status == SolveStatus::kNumericalFailure || status == SolveStatus::kSolverFailure;
  if (!nlp->callback_error().empty()) {
    if (failed) status = SolveStatus::kNumericalFailure;
    detail::AppendMessage(&message, nlp->callback_error());
  }
  if (evaluator.failures() > 0) {
    if (failed) {
      status = SolveStatus::kNumericalFailure;
      detail::AppendMessage(&message, evaluator.last_error());
    } else {
      detail::AppendMessage(&message, "recovered from " + std::to_string(evaluator.failures()) +
                                          " failed evaluations; last: " + evaluator.last_error());
    }
  }

  int iterations = nlp->iterations();
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> statistics = app->Statistics();
  if (Ipopt::IsValid(statistics)) iterations = statistics->IterationCount();

  // Final point: Ipopt's, clamped onto the original bounds; the start if Ipopt gave none.
  Eigen::VectorXd x = layout.initial;
  if (nlp->finalized() && nlp->final_z().size() == layout.n && nlp->final_z().allFinite()) {
    x = detail::Clamp(nlp->final_z().cwiseProduct(layout.scale), layout.lower, layout.upper);
  }
  estimate.x = x;
  Eigen::MatrixXd J;
  const bool have_jacobian = evaluator.Jacobian(x, r, J);
  report.final_cost = have_jacobian ? detail::Cost(r) : nlp->final_objective();
  if (!have_jacobian && status == SolveStatus::kConverged) {
    detail::AppendMessage(&message, "no Jacobian at the solution: " + evaluator.last_error());
  }
  if (have_jacobian)
    status = detail::VerifyStationary(
        status, J * layout.scale.asDiagonal(), r, x.cwiseQuotient(layout.scale),
        layout.lower.cwiseQuotient(layout.scale), layout.upper.cwiseQuotient(layout.scale),
        options.stationarity_tolerance, SolveStatus::kSolverFailure, &message);

  detail::FinishEstimate(status, message, iterations, evaluator, have_jacobian ? &J : nullptr,
                         options.covariance, clock, &estimate);
  return estimate;
}

}  // namespace holzer::optim
