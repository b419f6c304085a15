// optim/multistart: the Latin-hypercube starts stratify every coordinate, and multistart finds
// the global minimum of a problem whose local minimum captures a start from the left.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "optim/multistart.hpp"

namespace holzer::optim {
namespace {

/// r = (x^2 - 1, a (x - 1)) on [-3, 3]: cost 0.5 ((x^2 - 1)^2 + a^2 (x - 1)^2) has its global
/// minimum 0 at x = 1 and, for small a, a local one near x = -1 (cost about 2 a^2), so a start
/// at x < 0 ends there.
class TwoWells : public LeastSquaresProblem {
 public:
  explicit TwoWells(double start, double lower = -3.0) {
    parameters_.push_back({"x", start, lower, 3.0, 1.0});
  }
  const std::vector<Parameter>& parameters() const override { return parameters_; }
  int NumResiduals() const override { return 2; }
  bool Residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r, std::string*) const override {
    r.resize(2);
    r << x(0) * x(0) - 1.0, kA * (x(0) - 1.0);
    return true;
  }
  bool Jacobian(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd& J,
                std::string* e) const override {
    J.resize(2, 1);
    J << 2.0 * x(0), kA;
    return Residuals(x, r, e);
  }
  static constexpr double kA = 0.3;

 private:
  std::vector<Parameter> parameters_;
};

TEST(OptimMultistart, LatinHypercubeHasOnePointPerStratum) {
  struct Box : TwoWells {
    Box() : TwoWells(0.0) {}
  } box;
  const int n = 16;
  const std::vector<Eigen::VectorXd> s = LatinHypercubeStarts(box, n, 3);
  ASSERT_EQ(s.size(), static_cast<size_t>(n));
  std::vector<int> count(n, 0);
  for (const Eigen::VectorXd& x : s) {
    ASSERT_GE(x(0), -3.0);
    ASSERT_LE(x(0), 3.0);
    ++count[static_cast<int>((x(0) + 3.0) / 6.0 * n)];
  }
  for (int c : count) EXPECT_EQ(c, 1);
  // Reproducible from the seed, different for another seed.
  EXPECT_EQ(LatinHypercubeStarts(box, n, 3)[5](0), s[5](0));
  EXPECT_NE(LatinHypercubeStarts(box, n, 4)[5](0), s[5](0));
}

TEST(OptimMultistart, FindsTheGlobalMinimumALocalStartMisses) {
  const TwoWells problem(-1.5);
  const Estimate local = SolveLevenbergMarquardt(problem);
  ASSERT_TRUE(local.report.Converged()) << local.report.message;
  EXPECT_LT(local.x(0), 0.0);  // the left well
  EXPECT_GT(local.report.final_cost, 0.1);

  MultistartOptions options;
  options.starts = 6;
  const MultistartResult m = SolveMultistart(problem, options);
  ASSERT_EQ(m.solves.size(), 7u);  // the initial point and 6 spread starts
  EXPECT_NEAR(m.solves[0].x(0), local.x(0), 1e-12);
  EXPECT_NEAR(m.best.x(0), 1.0, 1e-8);
  EXPECT_LT(m.best.report.final_cost, 1e-16);
  // Every solve ends in one of the two wells; each start at x > 0 (three of the six strata of
  // [-3, 3]) reaches x = 1, and reached_best counts the solves that did.
  int right = 0;
  for (size_t s = 0; s < m.solves.size(); ++s) {
    const double x = m.solves[s].x(0);
    EXPECT_TRUE(std::abs(x - 1.0) < 1e-6 || std::abs(x - local.x(0)) < 1e-6) << x;
    if (m.starts[s](0) > 0.0) {
      EXPECT_NEAR(x, 1.0, 1e-6);
    }
    right += std::abs(x - 1.0) < 1e-6;
  }
  EXPECT_GE(right, 3);
  EXPECT_EQ(m.reached_best, right);
}

TEST(OptimMultistart, RejectsInfiniteBoundsAndNoStarts) {
  const TwoWells unbounded(0.5, -std::numeric_limits<double>::infinity());
  EXPECT_THROW(SolveMultistart(unbounded), std::invalid_argument);
  EXPECT_THROW(LatinHypercubeStarts(TwoWells(0.5), 0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace holzer::optim
