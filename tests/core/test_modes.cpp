// Mode shapes of planar models (answered by the one engine), normalisation, orthogonality and
// generalised stiffness by quadrature of the exact fields.
#include <gtest/gtest.h>

#include <cmath>

#include "core/reference_models.hpp"
#include "tests/support/planar_modes.hpp"

namespace holzer {
namespace {

constexpr double kShapeTolerance = 1e-9;
constexpr double kOrthogonality = 1e-8;  // off-diagonal / diagonal generalised mass

using test::PlanarModalProducts;
using test::PlanarModelModes;
using test::PlanarModeState;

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
  const NetworkModes modes = PlanarModelModes(model, 6);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  for (int n = 0; n < 6; ++n) {
    const NetworkMode& mode = modes.modes[n];
    const double omega = mode.omega;
    const test::ModalProducts self = PlanarModalProducts(model, mode, mode);
    EXPECT_NEAR(self.mass, 1.0, 1e-12);
    EXPECT_NEAR(self.stiffness, omega * omega, 1e-9 * omega * omega);
    const double beta = std::sqrt(omega);
    // |phi(L)| = 2 for every mode of the uniform cantilever (normalised int phi^2 = L).
    const Eigen::Vector4d tip = PlanarModeState(model, mode, 2, 1.0 / 3.0);
    EXPECT_NEAR(std::abs(tip(0)), 2.0, kShapeTolerance);
    const double sign = tip(0) > 0 ? 1.0 : -1.0;
    const double tip_ref = CantileverShape(beta, 1.0);
    for (int member = 0; member < 3; ++member)
      for (double s : {0.0, 0.37, 0.81, 1.0}) {
        const double x = (member + s) / 3.0;
        const double ref = CantileverShape(beta, x) * sign * (tip_ref > 0 ? 1 : -1);
        EXPECT_NEAR(PlanarModeState(model, mode, member, s / 3.0)(0), ref, kShapeTolerance)
            << n << " " << x;
      }
    // Free end: moment and shear vanish.
    EXPECT_NEAR(tip(2), 0.0, 1e-8 * omega);
    EXPECT_NEAR(tip(3), 0.0, 1e-8 * omega * beta);
  }
}

TEST(Modes, DistinctModesAreOrthogonalIncludingBodies) {
  const Model<double> model = MiniMastPlanarWithOffsets();
  const NetworkModes modes = PlanarModelModes(model, 12);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  double worst = 0;
  for (size_t i = 0; i < modes.modes.size(); ++i) {
    const double wi = modes.modes[i].omega;
    const test::ModalProducts self = PlanarModalProducts(model, modes.modes[i], modes.modes[i]);
    EXPECT_NEAR(self.mass, 1.0, 1e-12);
    EXPECT_NEAR(self.stiffness, wi * wi, 1e-8 * wi * wi);
    for (size_t j = 0; j < i; ++j) {
      const double wj = modes.modes[j].omega;
      const test::ModalProducts ij = PlanarModalProducts(model, modes.modes[i], modes.modes[j]);
      worst = std::max(worst, std::abs(ij.mass));
      EXPECT_LT(std::abs(ij.mass), kOrthogonality) << i << "," << j;
      EXPECT_LT(std::abs(ij.stiffness), kOrthogonality * wi * wj) << i << "," << j;
    }
  }
  RecordProperty("worst_off_diagonal_mass", std::to_string(worst));
}

TEST(Modes, BodyFollowsTheMemberEnds) {
  // The beam end at the tip body lies rL before its c.g.: w_end = w_cg - rL theta.
  const Model<double> model = MiniMastPlanarWithOffsets();
  const NetworkModes modes = PlanarModelModes(model, 2);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  const NetworkMode& mode = modes.modes[1];
  const int node = model.bodies[1].node;
  const Eigen::Vector2d body(mode.node_displacements(node, 1), mode.node_displacements(node, 5));
  const Eigen::Vector4d end = PlanarModeState(model, mode, 1, model.members[1].beam.L);
  EXPECT_NEAR(end(0), body(0) - 0.8 * body(1), 1e-12 * std::abs(body(0)));
  EXPECT_NEAR(end(1), body(1), 1e-12 * std::abs(body(1)));
}

}  // namespace
}  // namespace holzer
