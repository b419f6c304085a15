// Planar models answered by the network engine (PlanarModelNetwork): the same natural
// frequencies as the planar engine, and the same derivatives with respect to the planar
// parameter names (member.L and body offsets move nodes), on the reference models, the model
// files of the studies and a model with every planar feature.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ad/frequency_gradients.hpp"
#include "ad/network_gradients.hpp"
#include "core/frequencies.hpp"
#include "core/io/model_file.hpp"
#include "core/network/network_modes.hpp"
#include "core/network/planar_network.hpp"
#include "core/reference_models.hpp"

namespace holzer {
namespace {

constexpr double kSameRoots = 2e-10;    // both engines locate each root to 1e-10 relative
constexpr double kSameGradient = 1e-8;  // relative to the largest entry of the row

/// Every planar feature: members with foundations (k, G) and preloads (tension and
/// compression), a branch at node c (members c-d and c-f overlap on the line), bodies with c.g.
/// offsets, rotary inertia and grounding springs, pinned and sliding supports.
Model<double> EveryPlanarFeature() {
  Model<double> model;
  model.name = "every_feature";
  auto member = [&](const char* name, const char* a, const char* b, BeamProperties<double> p) {
    model.members.push_back({name, model.AddNode(a), model.AddNode(b), p});
  };
  member("m1", "a", "b", {1.2, 3.0, 0.7});
  member("m2", "b", "c", {0.8, 2.2, 0.9, 5.0, 1.5, 0.3});
  member("m3", "c", "d", {1.5, 4.0, 0.5, 0.0, -0.8, 0.0});
  member("m4", "d", "e", {0.6, 2.5, 1.1});
  member("m5", "c", "f", {0.7, 1.8, 0.6});
  model.bodies.push_back({"b1", model.FindNode("b"), {0.3, 0.02, 0.1, 0.05, 20.0, 1.0}});
  model.bodies.push_back({"b2", model.FindNode("d"), {0.5, 0.01, 0.0, 0.12}});
  model.bodies.push_back({"b3", model.FindNode("e"), {0.2, 0.005, 0.07, 0.0}});
  model.supports.push_back({model.FindNode("a"), SupportKind::kPinned});
  model.supports.push_back({model.FindNode("e"), SupportKind::kSliding});
  model.supports.push_back({model.FindNode("f"), SupportKind::kFree});
  return model;
}

struct Case {
  std::string label;
  Model<double> model;
};

std::vector<Case> Cases() {
  std::vector<Case> cases = {{"uniform cantilever", UniformCantilever(12, 2.0, 3.0, 0.4)},
                             {"Mini-MAST planar", MiniMastPlanar()},
                             {"Mini-MAST planar, offsets", MiniMastPlanarWithOffsets()},
                             {"every feature", EveryPlanarFeature()}};
  for (const char* file : {"cantilever", "cantilever_tip_mass", "minimast_planar"})
    cases.push_back({file, LoadModelFile(std::string(HOLZER_MODELS_DIR) + "/" + file + ".yaml")});
  return cases;
}

TEST(PlanarModelNetwork, HasThePlanarEnginesNaturalFrequencies) {
  FrequencyRequest request;
  request.count = 30;
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.label);
    const FrequencyResult planar = NaturalFrequencies(c.model, request);
    const Network<double> net = PlanarModelNetwork(c.model);
    const FrequencyResult network = NetworkNaturalFrequencies(net, request);
    ASSERT_EQ(planar.status, ComputationStatus::kSuccess) << planar.message;
    ASSERT_EQ(network.status, ComputationStatus::kSuccess) << network.message;
    ASSERT_EQ(network.omega.size(), planar.omega.size());
    EXPECT_EQ(network.rigid_body_modes, planar.rigid_body_modes);
    double worst = 0.0;
    for (size_t i = 0; i < planar.omega.size(); ++i) {
      if (planar.omega[i] == 0.0) {
        EXPECT_EQ(network.omega[i], 0.0);
        continue;
      }
      const double e = std::abs(network.omega[i] / planar.omega[i] - 1.0);
      worst = std::max(worst, e);
      EXPECT_LT(e, kSameRoots) << "root " << i + 1;
    }
    char text[32];
    std::snprintf(text, sizeof(text), "%.2e", worst);
    RecordProperty(c.label, text);
  }
}

TEST(PlanarModelNetwork, HasThePlanarDerivativesUnderThePlanarNames) {
  const Model<double> model = EveryPlanarFeature();
  const std::vector<std::string> names = {"m1.L",  "m2.EI", "m2.k",  "m2.G",  "m3.F0",
                                          "m5.m",  "b1.m",  "b1.J",  "b1.rL", "b1.rR",
                                          "b1.kw", "b1.kt", "b2.rR", "b3.rL"};
  FrequencyRequest request;
  request.count = 12;
  DynamicStiffnessOperator op(model);
  const FrequencyResult planar = NaturalFrequencies(op, request);
  ASSERT_EQ(planar.status, ComputationStatus::kSuccess) << planar.message;
  const Eigen::MatrixXd expected = FrequencyGradients(op, planar, names);

  const Network<double> net = PlanarModelNetwork(model);
  const NetworkModes modes = ComputeNetworkModes(net, request);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  const int np = static_cast<int>(names.size());
  const Network<Dual> seeded = PlanarModelNetwork(SeedParameters(model, names, np + 1));
  const Eigen::MatrixXd d = NetworkFrequencyDerivativesSeeded(net, seeded, np, modes);
  ASSERT_EQ(d.rows(), expected.rows());
  for (int i = 0; i < d.rows(); ++i) {
    const double scale = expected.row(i).cwiseAbs().maxCoeff();
    for (int j = 0; j < np; ++j)
      EXPECT_NEAR(d(i, j), expected(i, j), kSameGradient * scale)
          << "mode " << i + 1 << ", " << names[j];
  }
}

TEST(PlanarModelNetwork, PlacesNodesOnTheLineAndRefusesLoopsThatDoNotClose) {
  const Network<double> net = PlanarModelNetwork(MiniMastPlanarWithOffsets());
  // base, bay10, tip: x = 0, L1 + rL(bay10), x_bay10 + rR(bay10) + L2 + rL(tip).
  const double L1 = 66.24 * 10 / 18, L2 = 66.24 * 8 / 18;
  EXPECT_NEAR(net.nodes[1].x(0), L1 + 0.4, 1e-12);
  EXPECT_NEAR(net.nodes[2].x(0), L1 + 0.4 + 0.3 + L2 + 0.8, 1e-12);
  EXPECT_EQ(net.solved, kPlanarModelDofs);

  Model<double> loop;
  loop.name = "loop";
  loop.members.push_back({"p", loop.AddNode("a"), loop.AddNode("b"), {1.0, 1.0, 1.0}});
  loop.members.push_back({"q", loop.FindNode("a"), loop.FindNode("b"), {1.5, 1.0, 1.0}});
  try {
    PlanarModelNetwork(loop);
    ADD_FAILURE() << "a loop that does not close was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("do not close"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace holzer
