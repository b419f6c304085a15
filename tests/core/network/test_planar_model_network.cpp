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
#include "core/response.hpp"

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
  model.bodies.push_back({"b1", model.FindNode("b"), {0.3, 0.02, 0.1, 0.05, 2000.0, 50.0}});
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

/// The largest |z_network - z_planar| over the points, per state component, relative to the
/// largest |z_planar| of that component.
Vector4<double> WorstStateDifference(const Model<double>& model, const LoadSet& loads, double omega,
                                     const std::vector<PlanarPoint>& points) {
  const Response planar = SolveResponse(model, loads, omega);
  const PlanarResponse network = PlanarResponseOnNetwork(model, loads, omega, points);
  EXPECT_EQ(planar.status, ComputationStatus::kSuccess) << planar.message;
  EXPECT_EQ(network.status, ComputationStatus::kSuccess) << network.message;
  EXPECT_EQ(network.complex, planar.IsComplex());
  Vector4<double> scale = Vector4<double>::Zero(), worst = Vector4<double>::Zero();
  std::vector<Vector4C> reference;
  for (const PlanarPoint& p : points)
    reference.push_back(p.tail >= 0 ? planar.ComplexTailStateAt(p.tail, p.x)
                                    : planar.ComplexStateAt(p.member, p.x));
  for (size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 4; ++k) {
      scale(k) = std::max(scale(k), std::abs(reference[i](k)));
      worst(k) = std::max(worst(k), std::abs(network.states[i](k) - reference[i](k)));
    }
  return worst.cwiseQuotient(scale);
}

TEST(PlanarModelNetwork, HasThePlanarEnginesResponseEverywhere) {
  // Every feature, static and harmonic: forces, moments and uniform loads; w, theta, M, V at
  // three points of every member, one of them 0.004 from a load (the network splits members
  // at loads only and reads points from the exact fields: no short pieces, no lost digits).
  const Model<double> model = EveryPlanarFeature();
  LoadSet loads;
  loads.points.push_back({1, 0.3, 2.0, 0.0});
  loads.points.push_back({2, 1.1, -0.7, 0.4});
  loads.points.push_back({4, 0.7, 0.0, 0.9});  // at the end of the branch
  loads.distributed.push_back({0, 1.3});
  loads.distributed.push_back({3, -0.6});
  std::vector<PlanarPoint> points;
  for (size_t m = 0; m < model.members.size(); ++m)
    for (double t : {0.0, 0.37, 1.0})
      points.push_back({static_cast<int>(m), -1, t * model.members[m].beam.L});
  for (double omega : {0.0, 1.7, 9.0}) {
    SCOPED_TRACE("omega " + std::to_string(omega));
    const Vector4<double> worst = WorstStateDifference(model, loads, omega, points);
    for (int k = 0; k < 4; ++k) EXPECT_LT(worst(k), 1e-10) << "component " << k;
  }
  // The infinite rail of rail_tails.yaml, statically and radiating, loads and points on the
  // tails too.
  const Model<double> rail = LoadModelFile(std::string(HOLZER_MODELS_DIR) + "/rail_tails.yaml");
  LoadSet on_rail;
  on_rail.points.push_back({0, 1.0, 1e5, 0.0});
  PointLoad on_tail;
  on_tail.tail = 1;
  on_tail.x = 0.4;
  on_tail.force = -3e4;
  on_rail.points.push_back(on_tail);
  const std::vector<PlanarPoint> rail_points = {
      {0, -1, 0.5}, {0, -1, 1.0}, {-1, 0, 2.0}, {-1, 1, 0.4}, {-1, 1, 3.0}};
  for (double omega : {0.0, 300.0, 1500.0}) {
    SCOPED_TRACE("rail, omega " + std::to_string(omega));
    const Vector4<double> worst = WorstStateDifference(rail, on_rail, omega, rail_points);
    for (int k = 0; k < 4; ++k) EXPECT_LT(worst(k), 1e-10) << "component " << k;
  }
}

TEST(PlanarModelNetwork, HasThePlanarEnginesInfluenceLine) {
  const Model<double> model = EveryPlanarFeature();
  std::vector<MemberPoint> positions;
  std::vector<PlanarPoint> planar_positions;
  for (size_t m = 0; m < model.members.size(); ++m)
    for (int i = 0; i <= 4; ++i) {
      const double x = model.members[m].beam.L * i / 4.0;
      positions.push_back({static_cast<int>(m), x});
      planar_positions.push_back({static_cast<int>(m), -1, x});
    }
  std::string message;
  const std::vector<Vector4<double>> planar =
      InfluenceLine(model, {2, 0.6}, positions, 0.0, {}, &message);
  const std::vector<Vector4<double>> network =
      PlanarInfluenceLineOnNetwork(model, {2, -1, 0.6}, planar_positions, 0.0, {}, &message);
  ASSERT_EQ(network.size(), planar.size());
  for (int k = 0; k < 4; ++k) {
    double scale = 0.0, worst = 0.0;
    for (size_t i = 0; i < planar.size(); ++i) {
      scale = std::max(scale, std::abs(planar[i](k)));
      worst = std::max(worst, std::abs(network[i](k) - planar[i](k)));
    }
    EXPECT_LT(worst, 1e-10 * scale) << "component " << k;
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
