// Grounding springs at nodes (bodies with kw, kt; m = 0 makes a pure spring: a sleeper).
#include <gtest/gtest.h>

#include <cmath>

#include "core/chain.hpp"
#include "core/network/planar_network.hpp"
#include "core/reference_models.hpp"
#include "core/response.hpp"
#include "tests/support/finite_difference.hpp"
#include "tests/support/planar_gradients.hpp"

namespace holzer {
namespace {

TEST(Springs, StaticTipSpringOfACantilever) {
  // w_tip = P / (3 EI / L^3 + kw): the beam and the spring share the load.
  const double L = 2.0, EI = 3.0, kw = 5.0, P = 1.7;
  Model<double> model = UniformCantilever(1, L, EI, 1.0);
  model.bodies.push_back({"spring", 1, {0.0, 0.0, 0.0, 0.0, kw, 0.0}});
  const Response r = SolveResponse(model, {{0, L, P, 0.0}});
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  EXPECT_NEAR(r.StateAt(0, L)(0), P / (3 * EI / (L * L * L) + kw), 1e-13);
}

TEST(Springs, RailOnSleepersCarriesTheLoadThroughThem) {
  // A free rail on 41 sleepers (springs 0.6 apart) under a wheel load: the sleeper forces sum
  // to the load, and the deflection is symmetric about the load.
  const double spacing = 0.6, EI = 6.4e6, kw = 6e7, P = 1e5;
  const int sleepers = 41;
  Model<double> model = UniformCantilever(sleepers - 1, spacing * (sleepers - 1), EI, 60.0);
  model.supports.clear();
  for (int i = 0; i < sleepers; ++i)
    model.bodies.push_back({"s" + std::to_string(i), i, {0.0, 0.0, 0.0, 0.0, kw, 0.0}});
  const int middle = (sleepers - 1) / 2;
  const Response r = SolveResponse(model, {{middle, 0.3, P, 0.0}});
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  double carried = 0.0;
  for (int i = 0; i < sleepers; ++i) {
    const double w = i < sleepers - 1 ? r.StateAt(i, 0.0)(0) : r.StateAt(i - 1, spacing)(0);
    carried += kw * w;
  }
  EXPECT_NEAR(carried, P, 1e-9 * P);
  EXPECT_NEAR(r.StateAt(middle, 0.0)(0), r.StateAt(middle, spacing)(0),
              1e-12 * r.StateAt(middle, 0.3)(0));
}

TEST(Springs, RigidModesLeftBySprings) {
  Model<double> model = UniformCantilever(2, 1.0, 1.0, 1.0);
  model.supports.clear();
  EXPECT_EQ(NetworkRigidBodyModeCount(PlanarModelNetwork(model)), 2);
  model.bodies.push_back({"s0", 0, {0.0, 0.0, 0.0, 0.0, 10.0, 0.0}});
  EXPECT_EQ(NetworkRigidBodyModeCount(PlanarModelNetwork(model)),
            1);  // rotation about the spring remains
  model.bodies.push_back({"s2", 2, {0.0, 0.0, 0.0, 0.0, 10.0, 0.0}});
  EXPECT_EQ(NetworkRigidBodyModeCount(PlanarModelNetwork(model)), 0);
  const FrequencyResult r = NaturalFrequencies(model, {3});
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  EXPECT_GT(r.omega[0], 0.0);
}

TEST(Springs, TransferMatrixAgreesWithTheDynamicStiffness) {
  // The point matrix with springs (m omega^2 - kw, J omega^2 - kt) is a separate derivation:
  // the chain's characteristic function changes sign at every root the W-W solver finds.
  Model<double> model = MiniMastPlanar();
  model.bodies[0].body.kw = 2e4;
  model.bodies[0].body.kt = 5e5;
  model.bodies[0].body.rL = 0.4;
  model.bodies[1].body.kw = 300.0;
  const FrequencyResult r = NaturalFrequencies(model, {5});
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  for (double w : r.omega) {
    const double fm =
        CharacteristicFunction(model, w * (1 - 1e-7), SupportKind::kClamped, SupportKind::kFree);
    const double fp =
        CharacteristicFunction(model, w * (1 + 1e-7), SupportKind::kClamped, SupportKind::kFree);
    EXPECT_LT(fm * fp, 0.0) << w;
  }
}

TEST(Springs, FrequencyGradientWithRespectToSpringsMatchesDifferences) {
  Model<double> model = MiniMastPlanar();
  model.bodies[0].body.kw = 2e4;
  model.bodies[1].body.kt = 5e5;
  const std::vector<std::string> names = {"bay10.kw", "tip.kt", "tip.m"};
  const FrequencyResult r = NaturalFrequencies(model, {3});
  Eigen::VectorXd p0(3);
  for (int k = 0; k < 3; ++k) p0(k) = model.Parameter(names[k]);
  for (int mode = 0; mode < 3; ++mode) {
    const double w0 = r.omega[mode];
    const Eigen::VectorXd exact = p0.cwiseProduct(FrequencyGradient(model, w0, names)) / w0;
    auto relative = [&](const Eigen::VectorXd& y) {
      Model<double> m = model;
      for (int k = 0; k < 3; ++k) m.Parameter(names[k]) = p0(k) * (1 + y(k));
      return NaturalFrequencies(m, {mode + 1}).omega[mode] / w0;
    };
    const GradientCheck check =
        CheckGradient(relative, Eigen::VectorXd::Zero(3), exact, 2e-6, 5e-8);
    EXPECT_TRUE(check.ok) << "mode " << mode + 1 << "\n" << check.report;
  }
}

}  // namespace
}  // namespace holzer
