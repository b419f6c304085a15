// Euler-Bernoulli members on a Winkler foundation in the network model: q = (m w^2 - k) L^4 / EI
// below (q < 0), at (q = 0) and above (q > 0) the cut-off frequency sqrt(k / m).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/frequencies.hpp"
#include "core/reference_models.hpp"
#include "tests/core/field_stiffness.hpp"
#include "tests/support/finite_difference.hpp"
#include "tests/support/planar_gradients.hpp"
#include "tests/support/planar_modes.hpp"

namespace holzer {
namespace {

constexpr double kRootTolerance = 1e-10;
constexpr double kBranchContinuity = 1e-11;  // the same K from both sides of a branch switch

Model<double> PinnedPinnedOnWinkler(int members, double k) {
  Model<double> model = UniformCantilever(members, 2.0, 3.0, 0.5);
  for (Member<double>& m : model.members) m.beam.k = k;
  model.supports = {{0, SupportKind::kPinned}, {members, SupportKind::kPinned}};
  return model;
}

TEST(WinklerMember, SimplySupportedBeamFrequencies) {
  // omega_n^2 = (EI (n pi / L)^4 + k) / m: the foundation shifts every omega^2 by k / m.
  for (double k : {0.0, 10.0, 1e4}) {
    const Model<double> model = PinnedPinnedOnWinkler(3, k);
    const FrequencyResult r = NaturalFrequencies(model, {20});
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    for (int n = 1; n <= 20; ++n) {
      const double a = n * M_PI / 2.0, w = std::sqrt((3.0 * a * a * a * a + k) / 0.5);
      EXPECT_NEAR(r.omega[n - 1], w, kRootTolerance * w) << "k " << k << " n " << n;
    }
  }
}

TEST(WinklerMember, FreeFreeBeamOnSpringsHasADoubleRootAtTheCutoff) {
  // The rigid translation and rotation ride on the foundation at omega^2 = k / m exactly:
  // a repeated root, found with its multiplicity; no zero frequencies remain.
  Model<double> model = UniformCantilever(2, 1.0, 1.0, 2.0);
  for (Member<double>& m : model.members) m.beam.k = 50.0;
  model.supports.clear();
  const FrequencyResult r = NaturalFrequencies(model, {3});
  EXPECT_EQ(r.rigid_body_modes, 0);
  const double cutoff = std::sqrt(50.0 / 2.0);
  ASSERT_GE(r.omega.size(), 2u);
  EXPECT_NEAR(r.omega[0], cutoff, 1e-9 * cutoff);
  EXPECT_NEAR(r.omega[1], cutoff, 1e-9 * cutoff);
  EXPECT_EQ(r.multiplicity[0], 2);
  // The next root: free-free elastic mode 4.730^2 shifted by k/m.
  const double x = 4.730040744862704, w3 = std::sqrt((x * x * x * x + 50.0) / 2.0);
  EXPECT_NEAR(r.omega[2], w3, 1e-10 * w3);
}

TEST(WinklerMember, StiffnessIsContinuousAcrossTheCutoffAndTheSeriesSwitch) {
  // q = 0 (at the cut-off), q = -+ kKrylovSeriesLimitQ (series against the closed forms).
  for (double q0 : {0.0, -kKrylovSeriesLimitQ, kKrylovSeriesLimitQ}) {
    const StiffnessCoefficients<double> a = DynamicStiffnessCoefficients(q0 * (1 - 1e-12) - 1e-14);
    const StiffnessCoefficients<double> b = DynamicStiffnessCoefficients(q0 * (1 + 1e-12) + 1e-14);
    const double fa[6] = {a.f1, a.f2, a.f3, a.f4, a.f5, a.f6};
    const double fb[6] = {b.f1, b.f2, b.f3, b.f4, b.f5, b.f6};
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(fa[i], fb[i], kBranchContinuity * std::abs(fa[i]) + 1e-13) << q0 << " f" << i + 1;
  }
}

TEST(WinklerMember, BelowCutoffStiffnessMatchesTheFieldMatrixAndDecays) {
  const BeamProperties<double> p{1.5, 2.0, 0.8, 400.0};
  for (double omega : {0.0, 5.0, 20.0}) {  // cut-off sqrt(k/m) = 22.4
    const double q = BeamFrequencyParameter(p, omega);
    ASSERT_LT(q, -kKrylovSeriesLimitQ);
    const Matrix4<double> K = DynamicStiffness(p, omega);
    // From the field matrix (exact at this moderate |q|): end forces of unit end displacements.
    const Matrix4<double> Kf = testing::StiffnessFromField(p, omega);
    EXPECT_LT((K - Kf).cwiseAbs().maxCoeff(), 1e-10 * K.cwiseAbs().maxCoeff()) << omega;
    // Static and below the cut-off K is positive definite (the foundation holds the beam).
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix4<double>>(K).eigenvalues().minCoeff(), 0.0);
  }
  // Very long member (mu = beta L = 300): finite, and the ends decouple like e^-mu.
  const BeamProperties<double> long_beam{300.0 * std::sqrt(2.0) * std::pow(2.0 / 400.0, 0.25), 2.0,
                                         0.8, 400.0};
  const Matrix4<double> K = DynamicStiffness(long_beam, 1.0);
  EXPECT_TRUE(K.allFinite());
  EXPECT_LT(std::abs(K(0, 2)), 1e-100 * std::abs(K(0, 0)));
}

TEST(WinklerMember, DualDerivativesBelowTheCutoffMatchCentralDifferences) {
  for (double k : {400.0, 1e9}) {
    const BeamProperties<double> p{1.5, 2.0, 0.8, k};
    const double omega = 7.0;
    const BeamProperties<Dual> pd{MakeVariable(p.L, 5, 1), MakeVariable(p.EI, 5, 2),
                                  MakeVariable(p.m, 5, 3), MakeVariable(p.k, 5, 4)};
    const Matrix4<Dual> Kd = DynamicStiffness(pd, MakeVariable(omega, 5, 0));
    const Eigen::Matrix<double, 5, 1> x(omega, p.L, p.EI, p.m, p.k);
    const double scale = Kd.cwiseAbs().maxCoeff().value();
    for (int r = 0; r < 4; ++r)
      for (int c = r; c < 4; ++c) {
        auto entry = [&](const Eigen::VectorXd& v) {
          return DynamicStiffness(BeamProperties<double>{v(1), v(2), v(3), v(4)}, v(0))(r, c);
        };
        const GradientCheck check =
            CheckGradient(entry, Eigen::VectorXd(x), Kd(r, c).derivatives(), 1e-7, 1e-10 * scale);
        EXPECT_TRUE(check.ok) << "k " << k << " K(" << r << "," << c << ")\n" << check.report;
      }
  }
}

TEST(WinklerMember, FrequencyGradientWithRespectToTheFoundation) {
  // omega_n^2 = (EI a^4 + k) / m: d omega / dk = 1 / (2 m omega) exactly.
  const Model<double> model = PinnedPinnedOnWinkler(2, 300.0);
  const FrequencyResult r = NaturalFrequencies(model, {5});
  for (int n = 0; n < 5; ++n) {
    const Eigen::VectorXd g = FrequencyGradient(model, r.omega[n], {"m0.k", "m1.k"});
    EXPECT_NEAR(g(0) + g(1), 1.0 / (2.0 * 0.5 * r.omega[n]), 1e-10 / r.omega[n]) << n;
  }
}

TEST(WinklerMember, ModesIncludeTheFoundationInTheGeneralisedStiffness) {
  const Model<double> model = PinnedPinnedOnWinkler(2, 300.0);
  const NetworkModes modes = test::PlanarModelModes(model, 4);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  for (const NetworkMode& mode : modes.modes) {
    const test::ModalProducts self = test::PlanarModalProducts(model, mode, mode);
    const double w2 = mode.omega * mode.omega;
    EXPECT_NEAR(self.mass, 1.0, 1e-12);
    EXPECT_NEAR(self.stiffness, w2, 1e-9 * w2);
  }
}

}  // namespace
}  // namespace holzer
