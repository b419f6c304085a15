// Mode-shape and transient-response derivatives with respect to physical parameters.
#include <gtest/gtest.h>

#include <cmath>

#include "core/reference_models.hpp"
#include "tests/support/finite_difference.hpp"
#include "tests/support/planar_gradients.hpp"

namespace holzer {
namespace {

// Shapes are reproducible to ~1e-12 (root ~1e-14, normalisation by quadrature), so a relative
// step of 6e-6 leaves ~2e-7 of noise in a difference of a dimensionless sensitivity.
constexpr double kRelative = 1e-5;
constexpr double kNoise = 1e-6;

const std::vector<std::string> kMiniMastParameters = {"beam1.EI", "beam1.m", "beam1.L",
                                                      "beam2.EI", "beam2.L", "bay10.m",
                                                      "bay10.rR", "tip.m",   "tip.J"};

TEST(ModeGradients, FrequencyPartEqualsFrequencyGradient) {
  const Model<double> model = MiniMastPlanarWithOffsets();
  const FrequencyResult r = NaturalFrequencies(model, {5});
  const SensorModes<Dual> modes =
      SensorModesWithDerivatives(model, r.omega, {1, 20.0}, kMiniMastParameters);
  for (size_t i = 0; i < r.omega.size(); ++i) {
    const Eigen::VectorXd g = FrequencyGradient(model, r.omega[i], kMiniMastParameters);
    for (size_t k = 0; k < kMiniMastParameters.size(); ++k)
      EXPECT_NEAR(modes.omega[i].derivatives()(k), g(k), 1e-9 * g.cwiseAbs().maxCoeff())
          << i << " " << kMiniMastParameters[k];
  }
}

TEST(ModeGradients, ShapeAtSensorMatchesDifferencesOfResolvedModes) {
  const Model<double> model = MiniMastPlanarWithOffsets();
  const FrequencyResult r = NaturalFrequencies(model, {4});
  const SensorLocation sensor{1, 29.0};  // near the tip on beam2
  const SensorModes<Dual> modes =
      SensorModesWithDerivatives(model, r.omega, sensor, kMiniMastParameters);
  Eigen::VectorXd p0(kMiniMastParameters.size());
  for (size_t k = 0; k < kMiniMastParameters.size(); ++k)
    p0(k) = model.Parameter(kMiniMastParameters[k]);
  for (int i = 0; i < 4; ++i) {
    const double y0 = modes.shape[i].value();
    auto shape_of = [&](const Eigen::VectorXd& y) {
      Model<double> m = model;
      for (size_t k = 0; k < kMiniMastParameters.size(); ++k)
        m.Parameter(kMiniMastParameters[k]) = p0(k) * (1.0 + y(k));
      const double w = NaturalFrequencies(m, {i + 1}).omega[i];
      return SensorModeValues(m, {w}, sensor).shape[0] / y0;
    };
    const Eigen::VectorXd exact =
        p0.cwiseProduct(modes.shape[i].derivatives().head(kMiniMastParameters.size())) / y0;
    const GradientCheck check =
        CheckGradient(shape_of, Eigen::VectorXd::Zero(p0.size()), exact, kRelative, kNoise);
    EXPECT_TRUE(check.ok) << "mode " << i + 1 << "\n" << check.report;
  }
}

TEST(ModeGradients, TransientResponseWithRespectToPhysicalParameters) {
  const Model<double> model = MiniMastPlanarWithOffsets();
  const FrequencyResult r = NaturalFrequencies(model, {3});
  const SensorLocation sensor{1, 29.0};
  const std::vector<std::string> names = {"beam1.EI", "tip.m", "beam2.L"};
  const SensorModes<Dual> modes = SensorModesWithDerivatives(model, r.omega, sensor, names);
  const std::vector<Dual> A = {MakeConstant(0.1, 3), MakeConstant(0.01, 3),
                               MakeConstant(-0.002, 3)};
  const std::vector<Dual> B = {MakeConstant(0.0, 3), MakeConstant(0.005, 3),
                               MakeConstant(0.001, 3)};
  const double t = 1.3;
  const Dual y = TransientResponse(modes, MakeConstant(0.05, 3), A, B, {t})[0];
  Eigen::VectorXd p0(3);
  for (int k = 0; k < 3; ++k) p0(k) = model.Parameter(names[k]);
  auto y_of = [&](const Eigen::VectorXd& s) {
    Model<double> m = model;
    for (int k = 0; k < 3; ++k) m.Parameter(names[k]) = p0(k) * (1.0 + s(k));
    const SensorModes<double> v = SensorModeValues(m, NaturalFrequencies(m, {3}).omega, sensor);
    return TransientResponse(v, 0.05, {0.1, 0.01, -0.002}, {0.0, 0.005, 0.001}, {t})[0] / y.value();
  };
  const Eigen::VectorXd exact = p0.cwiseProduct(y.derivatives()) / y.value();
  const GradientCheck check =
      CheckGradient(y_of, Eigen::VectorXd::Zero(3), exact, kRelative, kNoise);
  EXPECT_TRUE(check.ok) << check.report;
}

TEST(ModeGradients, BadSensorThrows) {
  const Model<double> model = MiniMastPlanarWithOffsets();
  EXPECT_THROW(SensorModeValues(model, {1.0}, {2, 0.0}), std::invalid_argument);
  EXPECT_THROW(SensorModeValues(model, {1.0}, {0, -1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace holzer
