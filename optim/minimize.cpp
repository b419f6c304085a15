// Ipopt and NLopt adapters for ObjectiveProblem (optim/minimize.hpp).
//
// Both solvers see phi(z) = f(S z) / c with S = diag(scale), c = ObjectiveScale(), so
// grad phi = S g / c. The final point is tested by the projected gradient of phi on z,
// |z - P(z - grad phi)|_inf (zero exactly at a bound-constrained stationary point).
#include "optim/minimize.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <nlopt.hpp>
#include <stdexcept>
#include <utility>

#include "optim/detail/evaluation.hpp"

namespace holzer::optim {
namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kIpoptInfinity = 2e19;

/// The problem's description, read once.
struct Layout {
  int n = 0;
  Eigen::VectorXd lower, upper, scale, initial;
  double objective_scale = 1.0;
};

bool ReadLayout(const ObjectiveProblem& problem, Layout* layout, std::string* error) {
  if (!ValidateObjectiveProblem(problem, error)) return false;
  const std::vector<Parameter>& p = problem.parameters();
  layout->n = static_cast<int>(p.size());
  layout->lower.resize(layout->n);
  layout->upper.resize(layout->n);
  layout->scale.resize(layout->n);
  layout->initial.resize(layout->n);
  for (int j = 0; j < layout->n; ++j) {
    layout->lower(j) = p[j].lower;
    layout->upper(j) = p[j].upper;
    layout->scale(j) = p[j].scale;
    layout->initial(j) = std::min(std::max(p[j].initial, p[j].lower), p[j].upper);
  }
  layout->objective_scale = problem.ObjectiveScale();
  return true;
}

/// Calls into the problem that never throw: counts, checks finiteness, keeps the best point.
class Evaluator {
 public:
  Evaluator(const ObjectiveProblem& problem, int n) : problem_(problem), n_(n) {}

  bool Value(const Eigen::VectorXd& x, double* f) {
    ++values_;
    const auto result = Call([&](std::string* e) { return problem_.Value(x, f, e); });
    return Check("Value", result, x, *f, nullptr);
  }
  bool Gradient(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* g) {
    ++gradients_;
    const auto result = Call([&](std::string* e) { return problem_.Gradient(x, f, g, e); });
    return Check("Gradient", result, x, *f, g);
  }

  int values() const { return values_; }
  int gradients() const { return gradients_; }
  int failures() const { return failures_; }
  const std::string& last_error() const { return last_error_; }
  bool has_best() const { return has_best_; }
  const Eigen::VectorXd& best_x() const { return best_x_; }

 private:
  template <class F>
  std::pair<bool, std::string> Call(F&& f) {
    std::string message;
    try {
      return {f(&message), message};
    } catch (const std::exception& e) {
      return {false, std::string("threw: ") + e.what()};
    } catch (...) {
      return {false, "threw an unknown exception"};
    }
  }
  bool Check(const char* what, const std::pair<bool, std::string>& result, const Eigen::VectorXd& x,
             double f, const Eigen::VectorXd* g) {
    const std::string where =
        std::string(what) + " at evaluation " + std::to_string(values_ + gradients_) + ": ";
    if (!result.first) return Fail(where + (result.second.empty() ? "failed" : result.second));
    if (!std::isfinite(f)) return Fail(where + "non-finite objective");
    if (g != nullptr && (g->size() != n_ || !g->allFinite()))
      return Fail(where + "expected a finite gradient of " + std::to_string(n_) + " entries");
    if (!has_best_ || f < best_f_) {
      has_best_ = true;
      best_f_ = f;
      best_x_ = x;
    }
    return true;
  }
  bool Fail(std::string message) {
    ++failures_;
    last_error_ = std::move(message);
    return false;
  }

  const ObjectiveProblem& problem_;
  int n_;
  int values_ = 0, gradients_ = 0, failures_ = 0;
  std::string last_error_;
  bool has_best_ = false;
  double best_f_ = 0.0;
  Eigen::VectorXd best_x_;
};

void ValidateOptions(const MinimizeOptions& o) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("MinimizeOptions: expected " + what);
  };
  require(o.max_iterations >= 0, "max_iterations >= 0, got " + std::to_string(o.max_iterations));
  require(o.tolerance > 0.0, "tolerance > 0, got " + std::to_string(o.tolerance));
  require(o.max_seconds > 0.0 && std::isfinite(o.max_seconds),
          "finite max_seconds > 0, got " + std::to_string(o.max_seconds));
  require(o.projected_gradient_tolerance > 0.0, "projected_gradient_tolerance > 0, got " +
                                                    std::to_string(o.projected_gradient_tolerance));
  require(o.print_level >= 0 && o.print_level <= 12,
          "0 <= print_level <= 12, got " + std::to_string(o.print_level));
  require(UsesGradient(o.nlopt_algorithm),
          std::string("a gradient NLopt algorithm (LD_SLSQP, LD_MMA, LD_LBFGS), got ") +
              ToString(o.nlopt_algorithm));
}

/// Evaluates f and g at the final point, fills the result and classifies it: with `verify`
/// (the solver claimed convergence, or stopped on rounding) the projected-gradient test decides
/// between converged and failed (a solver failure if it had claimed success); otherwise the
/// status is failed_status.
void Finish(const Layout& layout, Evaluator& evaluator, const Eigen::VectorXd& x, bool claimed,
            bool verify, SolveStatus failed_status, std::string message, int iterations,
            const MinimizeOptions& options, const detail::Stopwatch& clock, Minimum* out) {
  out->x = x;
  double f = 0.0;
  Eigen::VectorXd g;
  SolveStatus status = failed_status;
  if (evaluator.Gradient(x, &f, &g)) {
    out->f = f;
    out->gradient = g;
    const Eigen::VectorXd z = x.cwiseQuotient(layout.scale);
    const Eigen::VectorXd gz = layout.scale.cwiseProduct(g) / layout.objective_scale;
    out->projected_gradient = detail::ProjectedGradientNorm(
        z, gz, layout.lower.cwiseQuotient(layout.scale), layout.upper.cwiseQuotient(layout.scale));
    const bool stationary = out->projected_gradient <= options.projected_gradient_tolerance;
    if (verify && stationary) status = SolveStatus::kConverged;
    if (verify && !stationary && claimed) status = SolveStatus::kSolverFailure;
    char note[160];
    std::snprintf(note, sizeof(note), "projected gradient %.3g (%s %.3g)", out->projected_gradient,
                  stationary ? "<=" : ">", options.projected_gradient_tolerance);
    detail::AppendMessage(&message, note);
  } else {
    status = SolveStatus::kNumericalFailure;
    detail::AppendMessage(&message, "no gradient at the final point: " + evaluator.last_error());
  }
  if (evaluator.failures() > 0)
    detail::AppendMessage(&message, std::to_string(evaluator.failures()) +
                                        " failed evaluations; last: " + evaluator.last_error());
  SolveReport& r = out->report;
  r.status = status;
  r.message = message;
  r.iterations = iterations;
  r.residual_evaluations = evaluator.values();
  r.jacobian_evaluations = evaluator.gradients();
  r.final_cost = out->f;
  r.seconds = clock.Seconds();
}

/// One solve's state: clock, layout, evaluator and result.
struct Session {
  detail::Stopwatch clock;
  Layout layout;
  std::unique_ptr<Evaluator> evaluator;
  Minimum out;

  /// Validation and the objective at the start. False: out is final (invalid problem, or the
  /// start cannot be evaluated).
  bool Start(const ObjectiveProblem& problem, const std::string& solver,
             const MinimizeOptions& options) {
    ValidateOptions(options);
    out.report.solver = solver;
    std::string error;
    if (!ReadLayout(problem, &layout, &error)) {
      out.report.status = SolveStatus::kInvalidProblem;
      out.report.message = error;
      out.report.seconds = clock.Seconds();
      return false;
    }
    evaluator = std::make_unique<Evaluator>(problem, layout.n);
    double f0 = 0.0;
    if (!evaluator->Value(layout.initial, &f0)) {
      out.x = layout.initial;
      out.report.status = SolveStatus::kNumericalFailure;
      out.report.message = "at the initial point: " + evaluator->last_error();
      out.report.residual_evaluations = 1;
      out.report.seconds = clock.Seconds();
      return false;
    }
    out.report.initial_cost = f0;
    return true;
  }
};

// --- Ipopt -----------------------------------------------------------------------------------

/// minimise phi(z) = f(S z) / c, lz <= z <= uz, no constraints, L-BFGS Hessian.
class ObjectiveNlp final : public Ipopt::TNLP {
 public:
  ObjectiveNlp(const Layout& layout, Evaluator& evaluator, double stop_at_projected_gradient)
      : layout_(layout),
        evaluator_(evaluator),
        stop_at_(stop_at_projected_gradient),
        lz_(layout.lower.cwiseQuotient(layout.scale)),
        uz_(layout.upper.cwiseQuotient(layout.scale)) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = layout_.n;
    m = 0;
    nnz_jac_g = 0;
    nnz_h_lag = 0;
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
    for (Index j = 0; j < n; ++j) x[j] = layout_.initial(j) / layout_.scale(j);
    return true;
  }
  bool eval_f(Index n, const Number* z, bool, Number& obj_value) override {
    double f = 0.0;
    if (!evaluator_.Value(X(n, z), &f)) return false;
    obj_value = f / layout_.objective_scale;
    return true;
  }
  bool eval_grad_f(Index n, const Number* z, bool, Number* grad_f) override {
    double f = 0.0;
    Eigen::VectorXd g;
    const Eigen::VectorXd x = X(n, z);
    if (!evaluator_.Gradient(x, &f, &g)) return false;
    for (Index j = 0; j < n; ++j) grad_f[j] = layout_.scale(j) * g(j) / layout_.objective_scale;
    if (stop_at_ > 0.0 && !stationary_) {
      const Eigen::VectorXd zx = x.cwiseQuotient(layout_.scale);
      const Eigen::VectorXd gz = layout_.scale.cwiseProduct(g) / layout_.objective_scale;
      if (detail::ProjectedGradientNorm(zx, gz, lz_, uz_) <= stop_at_) {
        stationary_ = true;
        stationary_x_ = x;
      }
    }
    return true;
  }
  // Returning false ends the solve (User_Requested_Stop) once an iterate is stationary.
  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number,
                             Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    return !stationary_;
  }
  bool eval_g(Index, const Number*, bool, Index, Number*) override { return true; }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) override {
    return true;
  }
  bool eval_h(Index, const Number*, bool, Number, Index, const Number*, bool, Index, Index*, Index*,
              Number*) override {
    return false;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* z, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    final_x_ = X(n, z);
    finalized_ = final_x_.allFinite();
  }

  bool finalized() const { return finalized_; }
  bool stationary() const { return stationary_; }
  const Eigen::VectorXd& stationary_x() const { return stationary_x_; }
  const Eigen::VectorXd& final_x() const { return final_x_; }

 private:
  Eigen::VectorXd X(Index n, const Number* z) const {
    const Eigen::Map<const Eigen::VectorXd> zm(z, n);
    return detail::Clamp(zm.cwiseProduct(layout_.scale), layout_.lower, layout_.upper);
  }

  const Layout& layout_;
  Evaluator& evaluator_;
  double stop_at_ = 0.0;
  Eigen::VectorXd lz_, uz_;
  bool finalized_ = false;
  Eigen::VectorXd final_x_;
  bool stationary_ = false;
  Eigen::VectorXd stationary_x_;
};

}  // namespace

bool ValidateObjectiveProblem(const ObjectiveProblem& problem, std::string* error) {
  const auto fail = [&](const std::string& message) {
    if (error != nullptr) *error = message;
    return false;
  };
  try {
    const std::vector<Parameter>& parameters = problem.parameters();
    if (parameters.empty()) return fail("expected at least one parameter, got none");
    for (std::size_t j = 0; j < parameters.size(); ++j) {
      const Parameter& p = parameters[j];
      const std::string where = "parameter " + std::to_string(j) + " '" + p.name + "': ";
      if (!std::isfinite(p.initial)) return fail(where + "expected a finite initial value");
      if (!(std::isfinite(p.scale) && p.scale > 0.0))
        return fail(where + "expected a finite scale > 0");
      if (std::isnan(p.lower) || std::isnan(p.upper) || !(p.lower <= p.upper) ||
          p.lower == std::numeric_limits<double>::infinity() ||
          p.upper == -std::numeric_limits<double>::infinity())
        return fail(where + "expected lower <= upper admitting a finite value");
    }
    const double c = problem.ObjectiveScale();
    if (!(std::isfinite(c) && c > 0.0))
      return fail("expected a finite ObjectiveScale() > 0, got " + std::to_string(c));
  } catch (const std::exception& e) {
    return fail(std::string("problem description threw: ") + e.what());
  } catch (...) {
    return fail("problem description threw an unknown exception");
  }
  return true;
}

Minimum MinimizeIpopt(const ObjectiveProblem& problem, const MinimizeOptions& options) {
  Session session;
  if (!session.Start(problem, "ipopt", options)) return session.out;
  const Layout& layout = session.layout;
  Evaluator& evaluator = *session.evaluator;

  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& list = *app->Options();
  const auto set = [](bool ok, const char* name) {
    if (!ok) throw std::invalid_argument(std::string("MinimizeIpopt: Ipopt rejected ") + name);
  };
  set(list.SetIntegerValue("print_level", options.print_level), "print_level");
  set(list.SetStringValue("sb", options.print_level > 0 ? "no" : "yes"), "sb");
  set(list.SetIntegerValue("max_iter", options.max_iterations), "max_iter");
  set(list.SetNumericValue("tol", options.tolerance), "tol");
  set(list.SetNumericValue("max_cpu_time", options.max_seconds), "max_cpu_time");
  set(list.SetStringValue("hessian_approximation", "limited-memory"), "hessian_approximation");
  set(list.SetNumericValue("bound_relax_factor", 0.0), "bound_relax_factor");
  // The objective is scaled by the problem; Ipopt's own gradient-based scaling would undo it.
  set(list.SetStringValue("nlp_scaling_method", "none"), "nlp_scaling_method");

  auto* nlp = new ObjectiveNlp(
      layout, evaluator,
      options.ipopt_stop_when_stationary ? options.projected_gradient_tolerance : 0.0);
  const Ipopt::SmartPtr<Ipopt::TNLP> nlp_holder = nlp;
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  std::string message;
  try {
    status = app->Initialize("");
    if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(nlp_holder);
  } catch (const std::exception& e) {
    status = Ipopt::NonIpopt_Exception_Thrown;
    message = std::string("Ipopt threw: ") + e.what();
  } catch (...) {
    status = Ipopt::NonIpopt_Exception_Thrown;
    message = "Ipopt threw an unknown exception";
  }
  detail::AppendMessage(&message, "Ipopt status " + std::to_string(static_cast<int>(status)));
  const bool claimed =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  const SolveStatus failed =
      status == Ipopt::Maximum_Iterations_Exceeded || status == Ipopt::Maximum_CpuTime_Exceeded
          ? SolveStatus::kMaxIterations
      : status == Ipopt::Search_Direction_Becomes_Too_Small ||
              status == Ipopt::Restoration_Failed || status == Ipopt::Error_In_Step_Computation ||
              status == Ipopt::Invalid_Number_Detected
          ? SolveStatus::kNumericalFailure
          : SolveStatus::kSolverFailure;
  int iterations = 0;
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> statistics = app->Statistics();
  if (Ipopt::IsValid(statistics)) iterations = statistics->IterationCount();
  // Stopped at a stationary iterate (ipopt_stop_when_stationary): that iterate, verified.
  const bool stopped = status == Ipopt::User_Requested_Stop && nlp->stationary();
  const Eigen::VectorXd x = stopped                ? nlp->stationary_x()
                            : nlp->finalized()     ? nlp->final_x()
                            : evaluator.has_best() ? evaluator.best_x()
                                                   : layout.initial;
  if (stopped) detail::AppendMessage(&message, "stopped at the first stationary iterate");
  const bool verify = claimed || stopped || failed == SolveStatus::kNumericalFailure;
  Finish(layout, evaluator, x, claimed, verify, failed, message, iterations, options, session.clock,
         &session.out);
  return session.out;
}

namespace {

nlopt::algorithm ToNlopt(NloptAlgorithm a) {
  switch (a) {
    case NloptAlgorithm::kMma:
      return nlopt::LD_MMA;
    case NloptAlgorithm::kLbfgs:
      return nlopt::LD_LBFGS;
    default:
      return nlopt::LD_SLSQP;
  }
}

struct NloptContext {
  const Layout* layout = nullptr;
  Evaluator* evaluator = nullptr;
  int calls = 0;
  bool failed = false;
};

// phi(z) = f(S z) / c, grad phi = S g / c; a failure stops NLopt with forced_stop.
double NloptObjective(const std::vector<double>& z, std::vector<double>& grad, void* data) {
  NloptContext& c = *static_cast<NloptContext*>(data);
  ++c.calls;
  const Layout& layout = *c.layout;
  const Eigen::Map<const Eigen::VectorXd> zm(z.data(), layout.n);
  const Eigen::VectorXd x =
      detail::Clamp(zm.cwiseProduct(layout.scale), layout.lower, layout.upper);
  double f = 0.0;
  bool ok = false;
  if (grad.empty()) {
    ok = c.evaluator->Value(x, &f);
  } else {
    Eigen::VectorXd g;
    ok = c.evaluator->Gradient(x, &f, &g);
    if (ok)
      for (int j = 0; j < layout.n; ++j) grad[j] = layout.scale(j) * g(j) / layout.objective_scale;
  }
  if (!ok) {
    c.failed = true;
    throw nlopt::forced_stop();
  }
  return f / layout.objective_scale;
}

}  // namespace

Minimum MinimizeNlopt(const ObjectiveProblem& problem, const MinimizeOptions& options) {
  Session session;
  if (!session.Start(problem, std::string("nlopt ") + ToString(options.nlopt_algorithm), options))
    return session.out;
  const Layout& layout = session.layout;
  Evaluator& evaluator = *session.evaluator;
  NloptContext context;
  context.layout = &layout;
  context.evaluator = &evaluator;
  bool claimed = false, verify = false;
  SolveStatus failed = SolveStatus::kSolverFailure;
  std::string message;
  try {
    nlopt::opt opt(ToNlopt(options.nlopt_algorithm), static_cast<unsigned>(layout.n));
    const Eigen::VectorXd lz = layout.lower.cwiseQuotient(layout.scale);
    const Eigen::VectorXd uz = layout.upper.cwiseQuotient(layout.scale);
    opt.set_lower_bounds(std::vector<double>(lz.data(), lz.data() + layout.n));
    opt.set_upper_bounds(std::vector<double>(uz.data(), uz.data() + layout.n));
    opt.set_min_objective(NloptObjective, &context);
    opt.set_xtol_rel(options.tolerance);
    opt.set_ftol_rel(1e-15);
    opt.set_maxeval(std::max(1, 20 * options.max_iterations));
    opt.set_maxtime(options.max_seconds);
    const Eigen::VectorXd z0 = layout.initial.cwiseQuotient(layout.scale);
    std::vector<double> z(z0.data(), z0.data() + layout.n);
    double phi = 0.0;
    const nlopt::result result = opt.optimize(z, phi);
    message = "NLopt result " + std::to_string(static_cast<int>(result));
    claimed = result == nlopt::SUCCESS || result == nlopt::FTOL_REACHED ||
              result == nlopt::XTOL_REACHED || result == nlopt::STOPVAL_REACHED;
    verify = claimed;
    if (result == nlopt::MAXEVAL_REACHED || result == nlopt::MAXTIME_REACHED)
      failed = SolveStatus::kMaxIterations;
  } catch (const nlopt::roundoff_limited&) {
    failed = SolveStatus::kNumericalFailure;  // accepted if the projected gradient is small
    verify = true;
    message = "NLopt: ROUNDOFF_LIMITED";
  } catch (const nlopt::forced_stop&) {
    failed = context.failed ? SolveStatus::kNumericalFailure : SolveStatus::kSolverFailure;
    message = "NLopt: FORCED_STOP";
  } catch (const std::exception& e) {
    failed = SolveStatus::kNumericalFailure;  // e.g. a line search that cannot improve
    verify = true;
    message = std::string("NLopt failed: ") + e.what();
  }
  if (context.failed) {
    failed = SolveStatus::kNumericalFailure;  // an evaluation failure is never "converged"
    claimed = verify = false;
    detail::AppendMessage(&message, "stopped by a failed evaluation");
  }
  const Eigen::VectorXd x = evaluator.has_best() ? evaluator.best_x() : layout.initial;
  Finish(layout, evaluator, x, claimed, verify, failed, message, context.calls, options,
         session.clock, &session.out);
  return session.out;
}

}  // namespace holzer::optim
