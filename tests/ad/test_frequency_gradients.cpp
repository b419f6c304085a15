// Exact frequency gradients (implicit differentiation) against central differences of
// re-solved roots, and against the exact scaling laws omega ~ sqrt(EI / m) / L^2.
#include <gtest/gtest.h>

#include <cmath>

#include "ad/network_gradients.hpp"
#include "core/network/network_assembly.hpp"
#include "core/network/planar_network.hpp"
#include "core/reference_models.hpp"
#include "tests/support/finite_difference.hpp"
#include "tests/support/planar_gradients.hpp"

namespace holzer {
namespace {

constexpr double kGradientVsDifference = 2e-6;  // central differences carry O(h^2) ~ 4e-11 and
                                                // root noise / h ~ 1e-15 / 6e-6 relative
constexpr double kScalingLaw = 1e-9;
// Roots are reproducible to ~1e-14 relative, so a central difference of omega / omega0 with
// step 6e-6 carries ~2e-9 of noise: the absolute tolerance on dimensionless sensitivities.
constexpr double kSensitivityNoise = 5e-8;

Model<double> TwoBeamsWithBodies(double scale) {
  Model<double> model;
  model.name = "two beams";
  model.AddNode("base");
  model.AddNode("mid");
  model.AddNode("tip");
  model.members.push_back({"beam1", 0, 1, {0.6 * scale, 2.0, 0.9}});
  model.members.push_back({"beam2", 1, 2, {0.5 * scale, 1.1, 0.7}});
  model.bodies.push_back({"mid", 1, {0.3, 0.02, 0.05, 0.04}});
  model.bodies.push_back({"tip", 2, {0.8, 0.05, 0.1, 0.0}});
  model.supports.push_back({0, SupportKind::kClamped});
  return model;
}

const std::vector<std::string> kTwoSpanParameters = {
    "beam1.L", "beam1.EI", "beam1.m", "beam2.L", "beam2.EI", "beam2.m", "mid.m",
    "mid.J",   "mid.rL",   "mid.rR",  "tip.m",   "tip.J",    "tip.rL"};

TEST(FrequencyGradients, MatchCentralDifferencesOfResolvedRoots) {
  // Tiny, ordinary and large lengths run the series, the closed-form and the subdivided
  // branches (beta L from ~1e-2 to ~40 over the first 8 modes).
  for (double scale : {0.05, 1.0, 20.0}) {
    const Model<double> model = TwoBeamsWithBodies(scale);
    const FrequencyResult r = NaturalFrequencies(model, {8});
    ASSERT_EQ(r.status, ComputationStatus::kSuccess);
    Eigen::VectorXd p0(kTwoSpanParameters.size());
    for (size_t k = 0; k < kTwoSpanParameters.size(); ++k)
      p0(k) = model.Parameter(kTwoSpanParameters[k]);
    for (int mode : {0, 3, 7}) {
      // Dimensionless sensitivities s_k = (p_k / omega) domega/dp_k, differenced in y with
      // p = p0 (1 + y): the root noise (~1e-16 omega) then enters as 1e-16 / 6e-6 ~ 2e-11.
      const double w0 = r.omega[mode];
      const Eigen::VectorXd exact =
          p0.cwiseProduct(FrequencyGradient(model, w0, kTwoSpanParameters)) / w0;
      auto relative_omega = [&](const Eigen::VectorXd& y) {
        Model<double> m = model;
        for (size_t k = 0; k < kTwoSpanParameters.size(); ++k)
          m.Parameter(kTwoSpanParameters[k]) = p0(k) * (1.0 + y(k));
        return NaturalFrequencies(m, {mode + 1}).omega[mode] / w0;
      };
      const GradientCheck check = CheckGradient(relative_omega, Eigen::VectorXd::Zero(p0.size()),
                                                exact, kGradientVsDifference, kSensitivityNoise);
      EXPECT_TRUE(check.ok) << "scale " << scale << " mode " << mode + 1 << "\n" << check.report;
    }
  }
}

TEST(FrequencyGradients, ExactScalingLaws) {
  // omega ~ sqrt(EI/m) / L^2 for a uniform cantilever of any subdivision:
  // EI domega/dEI = omega / 2, m domega/dm = -omega / 2, L domega/dL = -2 omega.
  const Model<double> model = UniformCantilever(1, 1.7, 2.3, 0.4);
  const FrequencyResult r = NaturalFrequencies(model, {40});
  for (int mode : {0, 1, 9, 39}) {
    const double w = r.omega[mode];
    const Eigen::VectorXd g = FrequencyGradient(model, w, {"m0.EI", "m0.m", "m0.L"});
    EXPECT_NEAR(2.3 * g(0), 0.5 * w, kScalingLaw * w) << mode;
    EXPECT_NEAR(0.4 * g(1), -0.5 * w, kScalingLaw * w) << mode;
    EXPECT_NEAR(1.7 * g(2), -2.0 * w, kScalingLaw * w) << mode;
  }
}

TEST(FrequencyGradients, ChunksBeyondTheDualWidth) {
  // 40 names (> kMaxDerivatives) in one call equal the same names one at a time.
  const Model<double> model = UniformCantilever(14, 1.0, 1.0, 1.0);
  const double w = NaturalFrequencies(model, {3}).omega[2];
  std::vector<std::string> names;
  for (int i = 0; i < 14; ++i)
    for (const char* p : {".L", ".EI", ".m"}) names.push_back("m" + std::to_string(i) + p);
  const Eigen::VectorXd all = FrequencyGradient(model, w, names);
  for (size_t k = 0; k < names.size(); k += 7)
    EXPECT_NEAR(all(k), FrequencyGradient(model, w, {names[k]})(0),
                1e-12 * std::abs(all(k)) + 1e-15);
  // Sum over members of EI domega/dEI = omega / 2 (Euler homogeneity).
  double sum = 0;
  for (int i = 0; i < 14; ++i) sum += all(3 * i + 1);
  EXPECT_NEAR(sum, 0.5 * w, 1e-10 * w);
}

TEST(FrequencyGradients, UnknownNameThrows) {
  const Model<double> model = UniformCantilever(1, 1.0, 1.0, 1.0);
  EXPECT_THROW(FrequencyGradient(model, 3.5, {"m0.GJ"}), std::invalid_argument);
}

TEST(GeneralizedMass, FromStiffnessDerivativeOfUniformCantilever) {
  // The mass-normalised cantilever mode has int m phi^2 = 1 with phi(L) = 2 (-1)^(n+1) for
  // every mode of the uniform cantilever (|phi(L)| = 2 in the textbook normalisation
  // int phi^2 = L): so m_gen / w_tip^2 = m L / 4. The one engine normalises by
  // -u^T K_omega u / (2 omega) (eq. (3) of frequency_gradients.cpp); the kinetic mass of the
  // same shape, integrated over the exact fields, is 1 as well.
  const Model<double> model = UniformCantilever(1, 1.0, 1.0, 1.0);
  const Network<double> net = PlanarModelNetwork(model);
  FrequencyRequest request;
  request.count = 20;
  const NetworkModes modes = ComputeNetworkModes(net, request);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  const int tip = static_cast<int>(model.nodes.size()) - 1;
  for (int i : {0, 1, 5, 19}) {
    const NetworkMode& mode = modes.modes[i];
    const double w_tip = mode.node_displacements(tip, 1);
    EXPECT_NEAR(1.0 / (w_tip * w_tip), 0.25, 1e-9) << i;
    const Network<double> structure = SubdivideNetwork(net, mode.counts);
    EXPECT_NEAR(NetworkKineticMass(structure, NumberNetworkDofs(structure), mode.omega, mode.u),
                1.0, 1e-9)
        << i;
  }
}

}  // namespace
}  // namespace holzer
