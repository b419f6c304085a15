// MinimizeIpopt and MinimizeNlopt on closed forms: the scaled Rosenbrock function (optimum
// (1, 1)), a bound-active quadratic (optimum on the bound, known projected point), a model
// that fails to evaluate, an invalid description and rejected options.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "optim/minimize.hpp"

namespace holzer::optim {
namespace {

constexpr double kRosenbrockTolerance = 1e-5;  // |x - (1, 1)|_inf
constexpr double kBoundTolerance = 1e-9;       // distance of the active variable from its bound
constexpr double kFreeTolerance = 1e-6;        // the free variable of the quadratic

/// f(x) = c [ (1 - x0)^2 + 100 (x1 - x0^2)^2 ] with the objective scale c = 1e-4 (the size of
/// a design objective in rad): the solvers must see f / c.
class Rosenbrock : public ObjectiveProblem {
 public:
  explicit Rosenbrock(std::vector<Parameter> p) : parameters_(std::move(p)) {}
  const std::vector<Parameter>& parameters() const override { return parameters_; }
  double ObjectiveScale() const override { return kC; }
  bool Value(const Eigen::VectorXd& x, double* f, std::string*) const override {
    *f = kC * (std::pow(1 - x(0), 2) + 100 * std::pow(x(1) - x(0) * x(0), 2));
    return true;
  }
  bool Gradient(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* g,
                std::string* e) const override {
    Value(x, f, e);
    g->resize(2);
    (*g)(0) = kC * (-2 * (1 - x(0)) - 400 * x(0) * (x(1) - x(0) * x(0)));
    (*g)(1) = kC * 200 * (x(1) - x(0) * x(0));
    return true;
  }

 private:
  static constexpr double kC = 1e-4;
  std::vector<Parameter> parameters_;
};

/// f = (x0 - 3)^2 + (x1 + 2)^2 + x0 x1 with x0 <= 1: optimum x0 = 1 (active), x1 = -2.5.
class BoundQuadratic : public ObjectiveProblem {
 public:
  const std::vector<Parameter>& parameters() const override { return parameters_; }
  bool Value(const Eigen::VectorXd& x, double* f, std::string*) const override {
    *f = std::pow(x(0) - 3, 2) + std::pow(x(1) + 2, 2) + x(0) * x(1);
    return true;
  }
  bool Gradient(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* g,
                std::string* e) const override {
    Value(x, f, e);
    g->resize(2);
    (*g)(0) = 2 * (x(0) - 3) + x(1);
    (*g)(1) = 2 * (x(1) + 2) + x(0);
    return true;
  }

 private:
  std::vector<Parameter> parameters_ = {{"a", 0.0, -5.0, 1.0, 1.0}, {"b", 0.0, -10.0, 10.0, 1.0}};
};

/// Fails everywhere.
class Failing : public BoundQuadratic {
 public:
  bool Value(const Eigen::VectorXd&, double*, std::string* e) const override {
    *e = "model cannot be evaluated";
    return false;
  }
};

using Solve = std::function<Minimum(const ObjectiveProblem&, const MinimizeOptions&)>;

struct Case {
  const char* name;
  Solve solve;
  NloptAlgorithm algorithm;
};

std::vector<Case> Cases() {
  return {{"ipopt", MinimizeIpopt, NloptAlgorithm::kSlsqp},
          {"nlopt_slsqp", MinimizeNlopt, NloptAlgorithm::kSlsqp},
          {"nlopt_mma", MinimizeNlopt, NloptAlgorithm::kMma},
          {"nlopt_lbfgs", MinimizeNlopt, NloptAlgorithm::kLbfgs}};
}

TEST(OptimMinimize, RosenbrockReachesItsMinimumWithEverySolver) {
  for (const Case& c : Cases()) {
    MinimizeOptions o;
    o.nlopt_algorithm = c.algorithm;
    o.max_iterations = 2000;
    const Rosenbrock problem({{"x0", -1.2, -5, 5, 1}, {"x1", 1.0, -5, 5, 1}});
    const Minimum m = c.solve(problem, o);
    EXPECT_TRUE(m.report.Converged()) << c.name << ": " << m.report.message;
    ASSERT_EQ(m.x.size(), 2) << c.name;
    EXPECT_NEAR(m.x(0), 1.0, kRosenbrockTolerance) << c.name;
    EXPECT_NEAR(m.x(1), 1.0, kRosenbrockTolerance) << c.name;
    EXPECT_LE(m.projected_gradient, o.projected_gradient_tolerance) << c.name;
    EXPECT_DOUBLE_EQ(m.report.initial_cost, 1e-4 * (4.84 + 100 * std::pow(1 - 1.44, 2)));
    EXPECT_GT(m.report.jacobian_evaluations, 0) << c.name;
  }
}

TEST(OptimMinimize, ActiveBoundIsHeldAndTheFreeVariableIsOptimal) {
  for (const Case& c : Cases()) {
    MinimizeOptions o;
    o.nlopt_algorithm = c.algorithm;
    const Minimum m = c.solve(BoundQuadratic(), o);
    EXPECT_TRUE(m.report.Converged()) << c.name << ": " << m.report.message;
    EXPECT_NEAR(m.x(0), 1.0, kBoundTolerance) << c.name;
    EXPECT_NEAR(m.x(1), -2.5, kFreeTolerance) << c.name;
    EXPECT_NEAR(m.f, 4.0 + 0.25 - 2.5, 1e-10) << c.name;  // (1-3)^2 + (-0.5)^2 + 1 (-2.5)
  }
}

TEST(OptimMinimize, AFailingModelIsANumericalFailureNotAThrow) {
  for (const Case& c : Cases()) {
    MinimizeOptions o;
    o.nlopt_algorithm = c.algorithm;
    const Minimum m = c.solve(Failing(), o);
    EXPECT_EQ(m.report.status, SolveStatus::kNumericalFailure) << c.name;
    EXPECT_NE(m.report.message.find("model cannot be evaluated"), std::string::npos)
        << m.report.message;
  }
}

TEST(OptimMinimize, InvalidProblemsAndOptionsAreReported) {
  const Rosenbrock bad({{"x0", 0.0, 1.0, -1.0, 1.0}});
  const Minimum m = MinimizeIpopt(bad);
  EXPECT_EQ(m.report.status, SolveStatus::kInvalidProblem);
  EXPECT_NE(m.report.message.find("lower <= upper"), std::string::npos) << m.report.message;
  std::string error;
  EXPECT_FALSE(ValidateObjectiveProblem(bad, &error));
  MinimizeOptions derivative_free;
  derivative_free.nlopt_algorithm = NloptAlgorithm::kBobyqa;
  EXPECT_THROW(MinimizeNlopt(BoundQuadratic(), derivative_free), std::invalid_argument);
  MinimizeOptions negative;
  negative.tolerance = -1.0;
  EXPECT_THROW(MinimizeIpopt(BoundQuadratic(), negative), std::invalid_argument);
}

TEST(OptimMinimize, IpoptStoppedWhenStationaryIsConvergedAtTheMinimum) {
  // With tol out of reach, Ipopt stopped at the first iterate that passes the projected-gradient
  // test ends converged there: the bound-constrained quadratic's minimum, and Rosenbrock's.
  MinimizeOptions o;
  o.tolerance = 1e-14;
  o.projected_gradient_tolerance = 1e-7;
  o.ipopt_stop_when_stationary = true;
  const Minimum m = MinimizeIpopt(BoundQuadratic(), o);
  EXPECT_TRUE(m.report.Converged()) << m.report.message;
  EXPECT_NEAR(m.x(0), 1.0, kBoundTolerance);
  EXPECT_NEAR(m.x(1), -2.5, kFreeTolerance);
  EXPECT_LE(m.projected_gradient, o.projected_gradient_tolerance);
  o.max_iterations = 2000;
  const Rosenbrock problem({{"x0", -1.2, -5, 5, 1}, {"x1", 1.0, -5, 5, 1}});
  const Minimum r = MinimizeIpopt(problem, o);
  EXPECT_TRUE(r.report.Converged()) << r.report.message;
  EXPECT_NE(r.report.message.find("stationary"), std::string::npos) << r.report.message;
  EXPECT_NEAR(r.x(0), 1.0, kRosenbrockTolerance);
  EXPECT_NEAR(r.x(1), 1.0, kRosenbrockTolerance);
}

}  // namespace
}  // namespace holzer::optim
