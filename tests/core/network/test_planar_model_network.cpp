// Planar models answered by the one engine (PlanarModelNetwork) on a model with every planar
// feature: frequency derivatives with respect to the planar parameter names (member.L and
// body offsets move nodes) against central differences, both routes to a response at points
// against each other, and the nodes' placement on the line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ad/network_gradients.hpp"
#include "core/frequencies.hpp"
#include "core/io/model_file.hpp"
#include "core/network/network_modes.hpp"
#include "core/network/planar_network.hpp"
#include "core/reference_models.hpp"
#include "core/response.hpp"
#include "tests/support/planar_gradients.hpp"

namespace holzer {
namespace {

// Central differences of re-solved roots (h = 1e-5 of each parameter) against the exact
// derivatives, relative to the largest entry of the row: the roots' rounding (~1e-12 relative
// here, 1e-10 at most) over 2h leaves up to ~1e-7 of omega / p; measured 2.5e-7 of the row.
constexpr double kFiniteDifference = 2e-6;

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

TEST(PlanarModelNetwork, HasThePlanarDerivativesUnderThePlanarNames) {
  const Model<double> model = EveryPlanarFeature();
  const std::vector<std::string> names = {"m1.L",  "m2.EI", "m2.k",  "m2.G",  "m3.F0",
                                          "m5.m",  "b1.m",  "b1.J",  "b1.rL", "b1.rR",
                                          "b1.kw", "b1.kt", "b2.rR", "b3.rL"};
  FrequencyRequest request;
  request.count = 12;
  const FrequencyResult planar = NaturalFrequencies(model, request);
  ASSERT_EQ(planar.status, ComputationStatus::kSuccess) << planar.message;
  const Eigen::MatrixXd adapter = FrequencyGradients(model, planar, names);

  const Network<double> net = PlanarModelNetwork(model);
  const NetworkModes modes = ComputeNetworkModes(net, request);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  const int np = static_cast<int>(names.size());
  const Network<Dual> seeded = PlanarModelNetwork(SeedParameters(model, names, np + 1));
  const Eigen::MatrixXd d = NetworkFrequencyDerivativesSeeded(net, seeded, np, modes);
  ASSERT_EQ(d.rows(), adapter.rows());
  // Both against central differences of re-solved roots (h = 1e-5 of the parameter, or 1e-5
  // where it is zero: truncation ~1e-10, root rounding ~1e-10 / 1e-5 of the slope).
  for (int j = 0; j < np; ++j) {
    const double value = model.Parameter(names[j]);
    const double h = 1e-5 * (value != 0.0 ? std::abs(value) : 1.0);
    Model<double> plus = model, minus = model;
    plus.Parameter(names[j]) = value + h;
    minus.Parameter(names[j]) = value - h;
    const FrequencyResult wp = NaturalFrequencies(plus, request);
    const FrequencyResult wm = NaturalFrequencies(minus, request);
    for (int i = 0; i < d.rows(); ++i) {
      const double fd = (wp.omega[i] - wm.omega[i]) / (2.0 * h);
      const double scale = std::max(d.row(i).cwiseAbs().maxCoeff(), planar.omega[i] * 1e-3);
      EXPECT_NEAR(d(i, j), fd, kFiniteDifference * scale) << "mode " << i + 1 << ", " << names[j];
      EXPECT_NEAR(adapter(i, j), d(i, j), 1e-12 * scale) << "mode " << i + 1 << ", " << names[j];
    }
  }
}

/// The largest difference between the two routes of the one engine to a planar response at
/// points, per state component, relative to the largest |z| of that component: SolveResponse
/// (one solve of the network split at the loads, states read from the exact fields of the
/// pieces and of the tails in closed form) and PlanarResponseOnNetwork (the tails carrying
/// points expanded into members, NetworkResponseAtPoints).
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

TEST(PlanarModelNetwork, BothRoutesToTheResponseAgreeEverywhere) {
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
