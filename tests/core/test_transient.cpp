// Damped transient response (seed 000 eqs. 4.5-4.8) and its theta-derivatives (eq. 5.3).
#include <gtest/gtest.h>

#include <cmath>

#include "core/transient.hpp"
#include "tests/support/finite_difference.hpp"

namespace holzer {
namespace {

TEST(Transient, SingleModeIsADampedOscillator) {
  const SensorModes<double> modes{{10.0}, {0.5}};
  const double b = 0.3, A = 2.0, B = -1.0;
  const std::vector<double> times = {0.0, 0.1, 0.77, 3.0};
  const std::vector<double> y = TransientResponse(modes, b, {A}, {B}, times);
  const double wd = std::sqrt(100.0 - b * b);
  for (size_t k = 0; k < times.size(); ++k) {
    const double t = times[k];
    EXPECT_NEAR(y[k], 0.5 * std::exp(-b * t) * (A * std::cos(wd * t) + B * std::sin(wd * t)),
                1e-15);
  }
  // It satisfies T'' + 2 xi w T' + w^2 T = 0 (eq. 4.3) with 2 xi w = 2b: check by differences.
  const double t = 0.9, h = 1e-4;
  auto T = [&](double s) { return TransientResponse(modes, b, {A}, {B}, {s})[0]; };
  const double d2 = (T(t + h) - 2 * T(t) + T(t - h)) / (h * h),
               d1 = (T(t + h) - T(t - h)) / (2 * h);
  EXPECT_NEAR(d2 + 2 * b * d1 + 100.0 * T(t), 0.0, 1e-5);
}

TEST(Transient, OverdampedOrMismatchedInputThrows) {
  EXPECT_THROW(TransientResponse<double>({{1.0}, {1.0}}, 2.0, {1.0}, {0.0}, {0.0}),
               std::invalid_argument);
  EXPECT_THROW(TransientResponse<double>({{1.0}, {1.0}}, 0.1, {1.0, 2.0}, {0.0}, {0.0}),
               std::invalid_argument);
}

TEST(Transient, ThetaGradientMatchesSeedClosedFormAndDifferences) {
  // Eq. (5.3): dy/da, dy/db, dy/dA_i, dy/dB_i in closed form, for a three-mode sensor.
  const std::vector<double> kappa = {0.3, 1.9, 5.2}, shape = {1.2, -0.7, 0.4};
  Eigen::VectorXd theta(8);
  theta << 15.0, 0.4, 0.1, -0.05, 0.02, 0.03, 0.01, -0.02;
  for (double t : {0.0, 0.35, 2.5}) {
    Eigen::Matrix<Dual, Eigen::Dynamic, 1> td(8);
    for (int k = 0; k < 8; ++k) td(k) = MakeVariable(theta(k), 8, k);
    const Dual y = SeedTransientResponse(kappa, shape, td, {t})[0];
    EXPECT_NEAR(y.value(), SeedTransientResponse(kappa, shape, theta, {t})[0], 1e-15);
    const double a = theta(0), b = theta(1);
    Eigen::VectorXd closed = Eigen::VectorXd::Zero(8);
    for (int i = 0; i < 3; ++i) {
      const double w = a * kappa[i], wd = std::sqrt(w * w - b * b), e = std::exp(-b * t);
      const double Ai = theta(2 + i), Bi = theta(5 + i), c = std::cos(wd * t), s = std::sin(wd * t);
      // d wd / da = kappa w / wd (the seed prints beta^2 a t / wd with w = a beta^2).
      closed(0) += shape[i] * e * (kappa[i] * w * t / wd) * (-Ai * s + Bi * c);
      closed(1) += shape[i] * t * e * (-Ai * c - Bi * s + (b / wd) * (Ai * s - Bi * c));
      closed(2 + i) = shape[i] * e * c;
      closed(5 + i) = shape[i] * e * s;
    }
    for (int k = 0; k < 8; ++k)
      EXPECT_NEAR(y.derivatives()(k), closed(k), 1e-12 * (1 + std::abs(closed(k))))
          << k << " t " << t;
    const GradientCheck check = CheckGradient(
        [&](const Eigen::VectorXd& p) { return SeedTransientResponse(kappa, shape, p, {t})[0]; },
        theta, y.derivatives(), 1e-6, 1e-12);  // O(h^2) truncation of the phase a kappa t
    EXPECT_TRUE(check.ok) << check.report;
  }
}

}  // namespace
}  // namespace holzer
