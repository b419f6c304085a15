#include "optim/nlopt_solver.hpp"

#include <cmath>
#include <cstdio>
#include <exception>
#include <new>
#include <nlopt.hpp>
#include <stdexcept>
#include <vector>

#include "optim/detail/evaluation.hpp"

namespace holzer::optim {
namespace {

nlopt::algorithm ToNlopt(NloptAlgorithm algorithm) {
  switch (algorithm) {
    case NloptAlgorithm::kLbfgs:
      return nlopt::LD_LBFGS;
    case NloptAlgorithm::kSlsqp:
      return nlopt::LD_SLSQP;
    case NloptAlgorithm::kMma:
      return nlopt::LD_MMA;
    case NloptAlgorithm::kBobyqa:
      return nlopt::LN_BOBYQA;
    case NloptAlgorithm::kNelderMead:
      return nlopt::LN_NELDERMEAD;
    case NloptAlgorithm::kCobyla:
      return nlopt::LN_COBYLA;
  }
  throw std::invalid_argument("NloptOptions: unknown algorithm " +
                              std::to_string(static_cast<int>(algorithm)));
}

const char* ToString(nlopt::result result) {
  switch (result) {
    case nlopt::FAILURE:
      return "FAILURE";
    case nlopt::INVALID_ARGS:
      return "INVALID_ARGS";
    case nlopt::OUT_OF_MEMORY:
      return "OUT_OF_MEMORY";
    case nlopt::ROUNDOFF_LIMITED:
      return "ROUNDOFF_LIMITED";
    case nlopt::FORCED_STOP:
      return "FORCED_STOP";
    case nlopt::SUCCESS:
      return "SUCCESS";
    case nlopt::STOPVAL_REACHED:
      return "STOPVAL_REACHED";
    case nlopt::FTOL_REACHED:
      return "FTOL_REACHED";
    case nlopt::XTOL_REACHED:
      return "XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED:
      return "MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED:
      return "MAXTIME_REACHED";
    default:
      return "unknown";
  }
}

void ValidateOptions(const NloptOptions& o) {
  const auto require = [](bool ok, const std::string& what, double got) {
    if (!ok) {
      throw std::invalid_argument("NloptOptions: expected " + what + ", got " +
                                  std::to_string(got));
    }
  };
  ToNlopt(o.algorithm);
  require(o.max_evaluations > 0, "max_evaluations > 0", o.max_evaluations);
  require(o.max_seconds > 0.0 && std::isfinite(o.max_seconds), "finite max_seconds > 0",
          o.max_seconds);
  require(o.relative_x_tolerance >= 0.0, "relative_x_tolerance >= 0", o.relative_x_tolerance);
  require(o.relative_f_tolerance >= 0.0, "relative_f_tolerance >= 0", o.relative_f_tolerance);
  require(o.absolute_f_tolerance >= 0.0, "absolute_f_tolerance >= 0", o.absolute_f_tolerance);
  require(o.initial_step >= 0.0 && std::isfinite(o.initial_step), "finite initial_step >= 0",
          o.initial_step);
  require(o.roundoff_tolerance >= 0.0, "roundoff_tolerance >= 0", o.roundoff_tolerance);
}

/// What the objective callback needs and what it leaves behind.
struct Context {
  const detail::ProblemLayout* layout = nullptr;
  detail::GuardedEvaluator* evaluator = nullptr;
  int calls = 0;
  bool failed = false;
  std::string error;
  Eigen::VectorXd x;
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
};

// f(z) = 0.5 |r(S z)|^2, grad f = S J^T r. A failure is recorded and stops NLopt through
// nlopt::forced_stop (caught by nlopt.hpp's wrapper, rethrown by optimize()).
double Objective(const std::vector<double>& z, std::vector<double>& grad, void* data) {
  Context& context = *static_cast<Context*>(data);
  bool ok = false;
  double value = 0.0;
  try {
    ++context.calls;
    const detail::ProblemLayout& layout = *context.layout;
    const Eigen::Map<const Eigen::VectorXd> zm(z.data(), layout.n);
    context.x = detail::Clamp(zm.cwiseProduct(layout.scale), layout.lower, layout.upper);
    if (grad.empty()) {
      ok = context.evaluator->Residuals(context.x, context.r);
    } else {
      ok = context.evaluator->Jacobian(context.x, context.r, context.J);
      if (ok) {
        const Eigen::VectorXd g = layout.scale.cwiseProduct(context.J.transpose() * context.r);
        for (int j = 0; j < layout.n; ++j) grad[j] = g(j);
      }
    }
    if (ok) value = detail::Cost(context.r);
    if (!ok) context.error = context.evaluator->last_error();
  } catch (const std::exception& e) {
    ok = false;
    context.error = std::string("objective callback threw: ") + e.what();
  } catch (...) {
    ok = false;
    context.error = "objective callback threw an unknown exception";
  }
  if (!ok) {
    context.failed = true;
    throw nlopt::forced_stop();
  }
  return value;
}

std::vector<double> ToStd(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

}  // namespace

const char* ToString(NloptAlgorithm algorithm) {
  switch (algorithm) {
    case NloptAlgorithm::kLbfgs:
      return "LD_LBFGS";
    case NloptAlgorithm::kSlsqp:
      return "LD_SLSQP";
    case NloptAlgorithm::kMma:
      return "LD_MMA";
    case NloptAlgorithm::kBobyqa:
      return "LN_BOBYQA";
    case NloptAlgorithm::kNelderMead:
      return "LN_NELDERMEAD";
    case NloptAlgorithm::kCobyla:
      return "LN_COBYLA";
  }
  return "unknown";
}

bool UsesGradient(NloptAlgorithm algorithm) {
  return algorithm == NloptAlgorithm::kLbfgs || algorithm == NloptAlgorithm::kSlsqp ||
         algorithm == NloptAlgorithm::kMma;
}

Estimate SolveNlopt(const LeastSquaresProblem& problem, const NloptOptions& options) {
  ValidateOptions(options);
  const detail::Stopwatch clock;
  const std::string solver = std::string("nlopt ") + ToString(options.algorithm);

  detail::ProblemLayout layout;
  std::string error;
  if (!detail::ReadLayout(problem, &layout, &error)) {
    return detail::EarlyExit(solver, SolveStatus::kInvalidProblem, error, Eigen::VectorXd(),
                             clock.Seconds());
  }
  const Eigen::VectorXd lz = layout.lower.cwiseQuotient(layout.scale);
  const Eigen::VectorXd uz = layout.upper.cwiseQuotient(layout.scale);

  detail::GuardedEvaluator evaluator(problem, layout.n, layout.m);
  // The start is evaluated here so that initial_cost is known and a model that cannot be
  // evaluated at all is reported before NLopt starts.
  Estimate estimate;
  if (!detail::StartEstimate(solver, layout, evaluator, clock, &estimate)) return estimate;
  SolveReport& report = estimate.report;
  Eigen::VectorXd r;

  Context context;
  context.layout = &layout;
  context.evaluator = &evaluator;
  SolveStatus status = SolveStatus::kSolverFailure;
  std::string message;
  bool roundoff_limited = false;
  bool generic_failure = false;
  try {
    nlopt::opt opt(ToNlopt(options.algorithm), static_cast<unsigned>(layout.n));
    opt.set_lower_bounds(ToStd(lz));
    opt.set_upper_bounds(ToStd(uz));
    opt.set_min_objective(Objective, &context);
    opt.set_xtol_rel(options.relative_x_tolerance);
    opt.set_ftol_rel(options.relative_f_tolerance);
    if (options.absolute_f_tolerance > 0.0) opt.set_ftol_abs(options.absolute_f_tolerance);
    opt.set_maxeval(options.max_evaluations);
    opt.set_maxtime(options.max_seconds);
    if (options.initial_step > 0.0 && !UsesGradient(options.algorithm)) {
      opt.set_initial_step(options.initial_step);
    }
    std::vector<double> z =
        ToStd(detail::Clamp(layout.initial.cwiseQuotient(layout.scale), lz, uz));
    double f = 0.0;
    const nlopt::result result = opt.optimize(z, f);
    message = std::string("NLopt: ") + ToString(result);
    switch (result) {
      case nlopt::SUCCESS:
      case nlopt::STOPVAL_REACHED:
      case nlopt::FTOL_REACHED:
      case nlopt::XTOL_REACHED:
        status = SolveStatus::kConverged;
        break;
      case nlopt::MAXEVAL_REACHED:
      case nlopt::MAXTIME_REACHED:
        status = SolveStatus::kMaxIterations;
        break;
      default:
        status = SolveStatus::kSolverFailure;
        break;
    }
  } catch (const nlopt::roundoff_limited&) {
    roundoff_limited = true;
    status = SolveStatus::kNumericalFailure;
    message = "NLopt: ROUNDOFF_LIMITED";
  } catch (const nlopt::forced_stop&) {
    status = context.failed ? SolveStatus::kNumericalFailure : SolveStatus::kSolverFailure;
    message = "NLopt: FORCED_STOP";
  } catch (const std::invalid_argument& e) {
    status = SolveStatus::kSolverFailure;
    message = std::string("NLopt rejected the problem: ") + e.what();
  } catch (const std::bad_alloc&) {
    status = SolveStatus::kSolverFailure;
    message = "NLopt: out of memory";
  } catch (const std::exception& e) {
    // NLopt's generic NLOPT_FAILURE (std::runtime_error "nlopt failure") is what L-BFGS
    // raises when its line search cannot improve a point that is already optimal to rounding:
    // verified below like roundoff_limited.
    generic_failure = true;
    status = SolveStatus::kSolverFailure;
    message = std::string("NLopt failed: ") + e.what();
  } catch (...) {
    status = SolveStatus::kSolverFailure;
    message = "NLopt failed with an unknown exception";
  }
  if (context.failed) {  // the evaluation failure first: it is the cause
    status = SolveStatus::kNumericalFailure;
    message = context.error + "; stopped " + message;
  }

  // Best point evaluated (NLopt's answer for the successful codes, and after roundoff).
  const Eigen::VectorXd x = evaluator.has_best() ? evaluator.best_x() : layout.initial;
  estimate.x = x;
  Eigen::MatrixXd J;
  const bool have_jacobian = evaluator.Jacobian(x, r, J);
  report.final_cost = have_jacobian ? detail::Cost(r) : evaluator.best_cost();
  if (!have_jacobian) {
    detail::AppendMessage(&message, "no Jacobian at the solution: " + evaluator.last_error());
  }
  // NLopt's xtol/ftol stops say the steps became small, not that the point is optimal (a
  // derivative-free method can stall far from it): verify every claimed success the same way.
  if (roundoff_limited || generic_failure || status == SolveStatus::kConverged) {
    if (have_jacobian) {
      const SolveStatus otherwise =
          roundoff_limited ? SolveStatus::kNumericalFailure : SolveStatus::kSolverFailure;
      status = detail::VerifyStationary(
          context.failed ? status : SolveStatus::kConverged, J * layout.scale.asDiagonal(), r,
          x.cwiseQuotient(layout.scale), lz, uz, options.roundoff_tolerance, otherwise, &message);
    } else {
      detail::AppendMessage(&message, "best point kept, not verified");
    }
  }

  detail::FinishEstimate(status, message, context.calls, evaluator, have_jacobian ? &J : nullptr,
                         options.covariance, clock, &estimate);
  return estimate;
}

}  // namespace holzer::optim
