// The Levenberg-Marquardt standard deviations against a Monte Carlo over noise realisations.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "optim/levenberg_marquardt.hpp"
#include "tests/optim/test_problems.hpp"

namespace holzer::optim {
namespace {

using testing::Sci;

/// Number of noise realisations (fixed seeds 1000, 1001, ...).
constexpr int kReplicates = 200;
/// Empirical standard deviation against the mean reported one, relative. The sampling error of
/// a standard deviation from 200 samples is about 1 / sqrt(2 * 200) = 5 %.
constexpr double kStdTolerance = 0.20;
/// Mean of s^2 = 2 cost / (m - n) against 1 (its sampling error is sqrt(2 / 76) / sqrt(200)).
constexpr double kResidualVarianceTolerance = 0.02;
/// Mean estimate against the truth, in standard errors of the mean.
constexpr double kBiasInStandardErrors = 4.0;

TEST(optim_MonteCarlo, LevenbergMarquardtStandardDeviationsMatchTheSpread) {
  const int n = 4;
  Eigen::MatrixXd estimates(kReplicates, n);
  Eigen::VectorXd reported_std = Eigen::VectorXd::Zero(n);
  double residual_variance = 0.0;
  Eigen::VectorXd truth;
  int m = 0;
  for (int k = 0; k < kReplicates; ++k) {
    const testing::SinusoidData data = testing::MakeSinusoidData(1000 + k);
    truth = data.truth;
    m = static_cast<int>(data.t.size());
    const auto problem = testing::MakeSinusoidProblem(data);
    const Estimate estimate = SolveLevenbergMarquardt(*problem);
    ASSERT_EQ(estimate.report.status, SolveStatus::kConverged)
        << "replicate " << k << ": " << estimate.report.message;
    estimates.row(k) = estimate.x.transpose();
    reported_std += estimate.standard_deviation / kReplicates;
    residual_variance += 2.0 * estimate.report.final_cost / (m - n) / kReplicates;
  }
  const Eigen::RowVectorXd mean = estimates.colwise().mean();
  const Eigen::RowVectorXd empirical_std =
      ((estimates.rowwise() - mean).array().square().colwise().sum() / (kReplicates - 1)).sqrt();
  for (int j = 0; j < n; ++j) {
    const double ratio = empirical_std(j) / reported_std(j);
    EXPECT_NEAR(ratio, 1.0, kStdTolerance) << "parameter " << j;
    const double bias = (mean(j) - truth(j)) / (empirical_std(j) / std::sqrt(kReplicates));
    EXPECT_LE(std::abs(bias), kBiasInStandardErrors) << "parameter " << j;
    RecordProperty("std_ratio_" + std::to_string(j), Sci(ratio));
    RecordProperty("bias_in_standard_errors_" + std::to_string(j), Sci(bias));
  }
  EXPECT_NEAR(residual_variance, 1.0, kResidualVarianceTolerance);
  RecordProperty("mean_residual_variance", Sci(residual_variance));
}

}  // namespace
}  // namespace holzer::optim
