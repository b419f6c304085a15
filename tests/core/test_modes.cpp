// Mode shapes, normalisation, orthogonality and generalised stiffness.
#include <gtest/gtest.h>

#include <cmath>

#include "core/frequencies.hpp"
#include "core/modes.hpp"
#include "core/reference_models.hpp"

namespace holzer {
namespace {

constexpr double kShapeTolerance = 1e-9;
constexpr double kOrthogonality = 1e-8;  // off-diagonal / diagonal generalised mass

/// Normalised cantilever mode (int phi^2 = L, m = L = 1) at x: closed form.
double CantileverShape(double beta, double x) {
  const long double b = beta, L = 1.0L;
  const long double sigma =
      (std::cosh(b * L) + std::cos(b * L)) / (std::sinh(b * L) + std::sin(b * L));
  // Write cosh - sigma sinh stably as e^{-bx} terms: cosh bx - sigma sinh bx.
  return static_cast<double>(std::cosh(b * x) - std::cos(b * x) -
                             sigma * (std::sinh(b * x) - std::sin(b * x)));
}

TEST(Modes, UniformCantileverShapesMatchClosedForm) {
  // Three members: merged by the solver, read back member by member from its exact field.
  const Model<double> model = UniformCantilever(3, 1.0, 1.0, 1.0);
  DynamicStiffnessOperator op(model);
  const FrequencyResult r = NaturalFrequencies(op, {6});
  for (int n = 0; n < 6; ++n) {
    const Mode mode = ComputeMode(op, r.omega[n]);
    ASSERT_EQ(mode.status, ComputationStatus::kSuccess) << mode.message;
    EXPECT_NEAR(mode.generalized_mass, 1.0, 1e-12);
    EXPECT_NEAR(mode.generalized_stiffness, r.omega[n] * r.omega[n],
                1e-9 * r.omega[n] * r.omega[n]);
    const double beta = std::sqrt(r.omega[n]);
    // |phi(L)| = 2 for every mode of the uniform cantilever (normalised int phi^2 = L).
    const Vector4<double> tip = ModeStateAt(mode, 2, 1.0 / 3.0);
    EXPECT_NEAR(std::abs(tip(0)), 2.0, kShapeTolerance);
    const double sign = tip(0) > 0 ? 1.0 : -1.0;
    const double tip_ref = CantileverShape(beta, 1.0);
    for (int member = 0; member < 3; ++member)
      for (double s : {0.0, 0.37, 0.81, 1.0}) {
        const double x = (member + s) / 3.0;
        const double ref = CantileverShape(beta, x) * sign * (tip_ref > 0 ? 1 : -1);
        EXPECT_NEAR(ModeStateAt(mode, member, s / 3.0)(0), ref, kShapeTolerance) << n << " " << x;
      }
    // Free end: moment and shear vanish.
    EXPECT_NEAR(tip(2), 0.0, 1e-8 * r.omega[n]);
    EXPECT_NEAR(tip(3), 0.0, 1e-8 * r.omega[n] * beta);
  }
}

TEST(Modes, DistinctModesAreOrthogonalIncludingBodies) {
  const Model<double> model = MiniMastPlanarWithOffsets();
  DynamicStiffnessOperator op(model);
  const FrequencyResult r = NaturalFrequencies(op, {12});
  std::vector<Mode> modes;
  for (double w : r.omega) modes.push_back(ComputeMode(op, w));
  double worst = 0;
  for (size_t i = 0; i < modes.size(); ++i) {
    EXPECT_NEAR(ModalMassProduct(model, modes[i], modes[i]), 1.0, 1e-12);
    EXPECT_NEAR(modes[i].generalized_stiffness, r.omega[i] * r.omega[i],
                1e-8 * r.omega[i] * r.omega[i]);
    for (size_t j = 0; j < i; ++j) {
      const double mij = ModalMassProduct(model, modes[i], modes[j]);
      const double kij = ModalStiffnessProduct(model, modes[i], modes[j]);
      worst = std::max(worst, std::abs(mij));
      EXPECT_LT(std::abs(mij), kOrthogonality) << i << "," << j;
      EXPECT_LT(std::abs(kij), kOrthogonality * r.omega[i] * r.omega[j]) << i << "," << j;
    }
  }
  RecordProperty("worst_off_diagonal_mass", std::to_string(worst));
}

TEST(Modes, BodyFollowsTheMemberEnds) {
  // The beam end at the tip body lies rL before its c.g.: w_end = w_cg - rL theta.
  const Model<double> model = MiniMastPlanarWithOffsets();
  DynamicStiffnessOperator op(model);
  const double w = NaturalFrequencies(op, {2}).omega[1];
  const Mode mode = ComputeMode(op, w);
  const Eigen::Vector2d body = BodyMotion(mode, 1);
  const Vector4<double> end = ModeStateAt(mode, 1, model.members[1].beam.L);
  EXPECT_NEAR(end(0), body(0) - 0.8 * body(1), 1e-12 * std::abs(body(0)));
  EXPECT_NEAR(end(1), body(1), 1e-12 * std::abs(body(1)));
}

}  // namespace
}  // namespace holzer
