// SolveReport::Summary, status names and CovarianceFromJacobian.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "optim/report.hpp"
#include "tests/optim/test_problems.hpp"

namespace holzer::optim {
namespace {

/// Covariance against the closed form (A^T A)^-1, relative (max-norm).
constexpr double kCovarianceTolerance = 1e-8;

TEST(optim_SolveReport, SummaryIsOneLine) {
  SolveReport report;
  report.solver = "levenberg_marquardt";
  report.status = SolveStatus::kConverged;
  report.iterations = 12;
  report.residual_evaluations = 15;
  report.jacobian_evaluations = 10;
  report.initial_cost = 1234.5;
  report.final_cost = 45.25;
  report.seconds = 0.0125;
  EXPECT_EQ(report.Summary(),
            "levenberg_marquardt: converged, 12 iterations, 25 evaluations, cost 1234.5 -> "
            "45.25, 0.0125 s");
  EXPECT_EQ(report.Summary().find('\n'), std::string::npos);
}

TEST(optim_SolveStatus, Names) {
  EXPECT_STREQ(ToString(SolveStatus::kConverged), "converged");
  EXPECT_STREQ(ToString(SolveStatus::kMaxIterations), "max iterations");
  EXPECT_STREQ(ToString(SolveStatus::kNumericalFailure), "numerical failure");
  EXPECT_STREQ(ToString(SolveStatus::kInvalidProblem), "invalid problem");
  EXPECT_STREQ(ToString(SolveStatus::kSolverFailure), "solver failure");
  EXPECT_STREQ(ToString(CovarianceStatus::kRankDeficient), "rank deficient");
}

double RelativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

TEST(optim_Covariance, FullRankEqualsClosedForm) {
  const testing::LinearData data = testing::MakeLinearData(11);
  const CovarianceResult result = CovarianceFromJacobian(data.A / data.sigma);
  EXPECT_EQ(result.status, CovarianceStatus::kOk);
  EXPECT_EQ(result.rank, 3);
  EXPECT_TRUE(result.message.empty());
  EXPECT_LE(RelativeError(result.covariance, data.covariance), kCovarianceTolerance);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(result.standard_deviation(j), std::sqrt(data.covariance(j, j)),
                kCovarianceTolerance * std::sqrt(data.covariance(j, j)));
  }
  EXPECT_GT(result.condition_number, 1.0);
  EXPECT_EQ(result.residual_variance, 1.0);
}

TEST(optim_Covariance, ScalesByResidualVariance) {
  const testing::LinearData data = testing::MakeLinearData(11);
  const Eigen::MatrixXd J = data.A / data.sigma;
  const double cost = 0.5 * ((data.A * data.solution - data.y) / data.sigma).squaredNorm();
  CovarianceOptions options;
  options.scale_by_residual_variance = true;
  const CovarianceResult result = CovarianceFromJacobian(J, options, cost);
  const double s2 = 2.0 * cost / (30 - 3);
  EXPECT_EQ(result.status, CovarianceStatus::kOk);
  EXPECT_DOUBLE_EQ(result.residual_variance, s2);
  EXPECT_LE(RelativeError(result.covariance, s2 * data.covariance), kCovarianceTolerance);

  const CovarianceResult square = CovarianceFromJacobian(J.topRows(3), options, cost);
  EXPECT_EQ(square.status, CovarianceStatus::kNoDegreesOfFreedom);
  EXPECT_TRUE(std::isnan(square.covariance(0, 0)));
  const CovarianceResult no_cost = CovarianceFromJacobian(J, options);
  EXPECT_EQ(no_cost.status, CovarianceStatus::kNonFinite);
}

TEST(optim_Covariance, RankDeficiencyIsReported) {
  // Columns 0 and 1 enter only as their sum; column 2 is independent.
  Eigen::MatrixXd J(4, 3);
  // clang-format off
  J << 1, 1, 0,
       2, 2, 1,
       3, 3, 0,
       1, 1, 5;
  // clang-format on
  const CovarianceResult result = CovarianceFromJacobian(J);
  EXPECT_EQ(result.status, CovarianceStatus::kRankDeficient);
  EXPECT_EQ(result.rank, 2);
  EXPECT_TRUE(std::isinf(result.standard_deviation(0)));
  EXPECT_TRUE(std::isinf(result.standard_deviation(1)));
  EXPECT_TRUE(std::isfinite(result.standard_deviation(2)));
  EXPECT_TRUE(result.covariance.allFinite());  // the pseudo-inverse
  EXPECT_NE(result.message.find("rank 2 of 3"), std::string::npos) << result.message;

  Eigen::MatrixXd zero_column = Eigen::MatrixXd::Identity(3, 2);
  zero_column.col(1).setZero();
  const CovarianceResult zero = CovarianceFromJacobian(zero_column);
  EXPECT_EQ(zero.status, CovarianceStatus::kRankDeficient);
  EXPECT_DOUBLE_EQ(zero.standard_deviation(0), 1.0);
  EXPECT_TRUE(std::isinf(zero.standard_deviation(1)));

  const CovarianceResult wide = CovarianceFromJacobian(Eigen::MatrixXd::Ones(1, 2));
  EXPECT_EQ(wide.status, CovarianceStatus::kRankDeficient);
  EXPECT_TRUE(std::isinf(wide.condition_number));
}

TEST(optim_Covariance, NonFiniteJacobian) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Identity(3, 2);
  J(1, 1) = std::numeric_limits<double>::quiet_NaN();
  const CovarianceResult result = CovarianceFromJacobian(J);
  EXPECT_EQ(result.status, CovarianceStatus::kNonFinite);
  EXPECT_TRUE(std::isnan(result.standard_deviation(0)));
}

}  // namespace
}  // namespace holzer::optim
