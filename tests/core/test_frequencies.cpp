// Natural frequencies: closed forms, the seed's special cases, Wittrick-Williams counts against
// an independent sign-change count, and the transfer-matrix characteristic function.
#include <gtest/gtest.h>

#include <cmath>

#include "core/chain.hpp"
#include "core/frequencies.hpp"
#include "core/network/network_operator.hpp"
#include "core/network/planar_network.hpp"
#include "core/reference_models.hpp"
#include "tests/support/beam_roots.hpp"

namespace holzer {
namespace {

constexpr double kRootTolerance = 1e-10;  // relative, modes 1..100 (issue requirement)

using test::CantileverRoot;

/// Roots of 1 + cos x cosh x + mu x (cos x sinh x - sin x cosh x) = 0 (tip mass ratio mu),
/// divided by cosh for scale, by bisection on a fine grid in long double.
std::vector<double> TipMassRoots(double mu, int count) {
  auto f = [mu](long double x) {
    return 1 / std::cosh(x) + std::cos(x) + mu * x * (std::cos(x) * std::tanh(x) - std::sin(x));
  };
  std::vector<double> roots;
  long double a = 1e-3, fa = f(a);
  for (long double b = a + 0.01; roots.size() < static_cast<size_t>(count); b += 0.01) {
    const long double fb = f(b);
    if ((fa < 0) != (fb < 0)) {
      long double lo = a, hi = b;
      for (int it = 0; it < 200; ++it) {
        const long double mid = 0.5 * (lo + hi);
        ((f(mid) < 0) == (f(lo) < 0) ? lo : hi) = mid;
      }
      roots.push_back(static_cast<double>(0.5 * (lo + hi)));
    }
    a = b;
    fa = fb;
  }
  return roots;
}

TEST(Frequencies, UniformCantileverFirstHundredModes) {
  for (int members : {1, 7}) {
    // With 7 members, EI alternates 1 and 1 + 1e-13 so that the solver cannot merge them and
    // the multi-member assembly is what gets tested (the roots move by < 1e-13).
    Model<double> model = UniformCantilever(members, 1.0, 1.0, 1.0);
    for (int i = 1; i < members; i += 2) model.members[i].beam.EI = 1.0 + 1e-13;
    const FrequencyResult r = NaturalFrequencies(model, {100});
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    ASSERT_EQ(r.omega.size(), 100u);
    double worst = 0;
    for (int n = 1; n <= 100; ++n) {
      const double x = CantileverRoot(n);
      const double err = std::abs(r.omega[n - 1] - x * x) / (x * x);
      worst = std::max(worst, err);
      EXPECT_LT(err, kRootTolerance) << "mode " << n << " with " << members << " members";
    }
    RecordProperty("worst_relative_error_" + std::to_string(members), std::to_string(worst));
  }
}

TEST(Frequencies, ScaleAsSqrtEIOverMAndInverseSquareLength) {
  const FrequencyResult base = NaturalFrequencies(UniformCantilever(3, 1.0, 1.0, 1.0), {5});
  const FrequencyResult scaled = NaturalFrequencies(UniformCantilever(3, 2.0, 9.0, 4.0), {5});
  for (int i = 0; i < 5; ++i)  // omega ~ sqrt(EI/m)/L^2 = 1.5/4
    EXPECT_NEAR(scaled.omega[i], base.omega[i] * 1.5 / 4.0, 1e-13 * base.omega[i]);
}

TEST(Frequencies, CantileverWithTipBodyMatchesClosedForm) {
  // Seed 000 section 3: 1 + cos cosh = -(W/Wb) bL (cos sinh - sin cosh).
  for (double mu : {0.2, 1.0, 5.0}) {
    Model<double> model = UniformCantilever(1, 1.0, 1.0, 1.0);
    model.bodies.push_back({"tip", 1, {mu, 0.0, 0.0, 0.0}});
    const FrequencyResult r = NaturalFrequencies(model, {12});
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    const std::vector<double> x = TipMassRoots(mu, 12);
    for (int n = 0; n < 12; ++n)
      EXPECT_NEAR(r.omega[n], x[n] * x[n], kRootTolerance * x[n] * x[n])
          << "mu " << mu << " mode " << n + 1;
  }
}

TEST(Frequencies, SupportsOfTheUniformBeam) {
  // Pinned-pinned: (n pi)^2; clamped-clamped and free-free: cos x cosh x = 1; sliding-pinned:
  // ((n - 1/2) pi)^2.
  Model<double> pp = UniformCantilever(4, 1.0, 1.0, 1.0);
  pp.supports = {{0, SupportKind::kPinned}, {4, SupportKind::kPinned}};
  const FrequencyResult r = NaturalFrequencies(pp, {30});
  for (int n = 1; n <= 30; ++n)
    EXPECT_NEAR(r.omega[n - 1], std::pow(n * M_PI, 2), 1e-11 * std::pow(n * M_PI, 2));
  Model<double> sp = pp;
  sp.supports = {{0, SupportKind::kSliding}, {4, SupportKind::kPinned}};
  const FrequencyResult rs = NaturalFrequencies(sp, {10});
  for (int n = 1; n <= 10; ++n)
    EXPECT_NEAR(rs.omega[n - 1], std::pow((n - 0.5) * M_PI, 2), 1e-11 * std::pow(n * M_PI, 2));
  // Free-free: two rigid-body modes at zero, then the roots of cos x cosh x = 1.
  Model<double> ff = pp;
  ff.supports.clear();
  const FrequencyResult rf = NaturalFrequencies(ff, {4});
  EXPECT_EQ(rf.rigid_body_modes, 2);
  EXPECT_EQ(rf.omega[0], 0.0);
  EXPECT_EQ(rf.omega[1], 0.0);
  EXPECT_NEAR(rf.omega[2], 4.730040744862704 * 4.730040744862704, 1e-10 * 22.4);
  EXPECT_NEAR(rf.omega[3], 7.853204624095838 * 7.853204624095838, 1e-10 * 61.7);
}

TEST(Frequencies, FmaxReturnsAllBelowAndOnlyThose) {
  const Model<double> model = UniformCantilever(2, 1.0, 1.0, 1.0);
  const double x5 = CantileverRoot(5), x6 = CantileverRoot(6);
  const FrequencyResult r = NaturalFrequencies(model, {0, 0.5 * (x5 * x5 + x6 * x6)});
  ASSERT_EQ(r.omega.size(), 5u);
  EXPECT_NEAR(r.omega[4], x5 * x5, 1e-10 * x5 * x5);
}

TEST(Frequencies, BadRequestThrows) {
  const Model<double> model = UniformCantilever(1, 1.0, 1.0, 1.0);
  EXPECT_THROW(NaturalFrequencies(model, {0, 0.0}), std::invalid_argument);
  EXPECT_THROW(NaturalFrequencies(model, {3, 10.0}), std::invalid_argument);
}

/// Sign changes of the pole-free determinant det K(omega) * prod_m delta_m(omega) / cosh on a
/// grid uniform in sqrt(omega): an independent count of the (simple) roots in (a, b]. It uses
/// a pivoted LU of K with the pieces of a fixed subdivision, not the Wittrick-Williams count.
int SignChangeCount(NetworkOperator& op, double a, double b, int points) {
  const std::vector<int> counts = op.SolverCounts(b);
  auto g = [&](double omega) {
    const int sign = op.StableDeterminant(omega, counts).first;
    // det K changes sign at each pole (a piece's clamped-clamped frequency): undo them.
    return op.Factor(omega, counts).clamped_count % 2 == 0 ? sign : -sign;
  };
  int changes = 0;
  int previous = g(a);
  const double sa = std::sqrt(a), sb = std::sqrt(b);
  for (int i = 1; i <= points; ++i) {
    const double s = sa + (sb - sa) * i / points;
    const int current = g(s * s);
    if (current != previous) ++changes;
    previous = current;
  }
  return changes;
}

TEST(Frequencies, ShortStiffMemberCarryingLongSoftOneSpansLambda1eMinus3To1e4) {
  // Member A (L = 1e-3, EI = 1e8, m = 1e-8) clamped, carrying member B (L = 1, EI = m = 1).
  // At omega = 1e8: lambda_B = 1e4 and lambda_A = 1e-3 * (1e-8 * 1e16 / 1e8)^(1/4) = 1e-3.
  Model<double> model;
  model.AddNode("root");
  model.AddNode("joint");
  model.AddNode("tip");
  model.members.push_back({"A", 0, 1, {1e-3, 1e8, 1e-8}});
  model.members.push_back({"B", 1, 2, {1.0, 1.0, 1.0}});
  model.supports.push_back({0, SupportKind::kClamped});
  NetworkOperator op(PlanarModelNetwork(model));
  const double top = 1e8;
  for (const Member<double>& m : model.members) {
    const double l = std::sqrt(std::sqrt(BeamFrequencyParameter(m.beam, top)));
    EXPECT_NEAR(l, m.name == "A" ? 1e-3 : 1e4, 1e-9 * l);
  }
  // Independent counts: the cantilever's asymptotic count floor(lambda_B / pi + 1/2) in all,
  // and sign changes (~20 grid points per root spacing) in a window at each end of the range.
  const int total = CountBelow(op, top);
  EXPECT_EQ(total, static_cast<int>(std::floor(1e4 / M_PI + 0.5)));
  EXPECT_EQ(CountBelow(op, 1e4), SignChangeCount(op, 1e-6, 1e4, 640));
  const double window = 0.99 * top;  // lambda_B from 9950 to 1e4: ~16 roots
  EXPECT_EQ(total - CountBelow(op, window), SignChangeCount(op, window, top, 320));
  // The lowest roots and a window at the top: all finite, as many as the count says.
  const FrequencyResult low = NaturalFrequencies(model, {10});
  const FrequencyResult high = NaturalFrequencies(model, {0, top, 0.999 * top});
  ASSERT_EQ(low.status, ComputationStatus::kSuccess) << low.message;
  ASSERT_EQ(high.status, ComputationStatus::kSuccess) << high.message;
  EXPECT_EQ(static_cast<int>(high.omega.size()), total - CountBelow(op, 0.999 * top));
  for (double w : high.omega) ASSERT_TRUE(std::isfinite(w));
  // A is almost rigid (its root rotation ~ 1e-17 of B's): B is a clamped unit cantilever.
  for (int n = 1; n <= 10; ++n) {
    const double x = CantileverRoot(n);
    EXPECT_NEAR(low.omega[n - 1], x * x, 1e-9 * x * x) << n;
  }
  for (double w : high.omega) {  // asymptote (n - 1/2) pi, n from the count
    const int n = CountBelow(op, w * (1 + 1e-9));
    const double x = (n - 0.5) * M_PI;
    EXPECT_NEAR(w, x * x, 1e-9 * x * x) << n;
  }
}

TEST(Frequencies, CharacteristicFunctionVanishesAtTheRoots) {
  // Seed 000 eq. (3.6) from the chain product, at the roots the dynamic stiffness finds.
  for (double offset : {0.0, 0.3}) {
    Model<double> model = MiniMastPlanar();
    for (Body<double>& b : model.bodies) b.body.rL = offset;  // c.g. beyond the attachment
    const FrequencyResult r = NaturalFrequencies(model, {4});
    ASSERT_EQ(r.status, ComputationStatus::kSuccess);
    for (double w : r.omega) {
      // The chain product loses digits like cosh^2: measure f against its own terms.
      const Matrix4<double> phi = ChainTransferMatrix(model, w);
      const double scale = std::abs(phi(2, 2) * phi(3, 3)) + std::abs(phi(2, 3) * phi(3, 2));
      const double f0 = CharacteristicFunction(model, w, SupportKind::kClamped, SupportKind::kFree);
      const double fm =
          CharacteristicFunction(model, w * (1 - 1e-6), SupportKind::kClamped, SupportKind::kFree);
      const double fp =
          CharacteristicFunction(model, w * (1 + 1e-6), SupportKind::kClamped, SupportKind::kFree);
      EXPECT_LT(fm * fp, 0.0) << w;
      EXPECT_LT(std::abs(f0), 1e-11 * scale) << w;
    }
  }
}

TEST(Frequencies, CharacteristicFunctionOfCantileverIsOnePlusCosCosh) {
  const Model<double> model = UniformCantilever(3, 1.0, 1.0, 1.0);
  for (double x : {0.5, 1.9, 4.0, 8.0}) {
    const double f =
        CharacteristicFunction(model, x * x, SupportKind::kClamped, SupportKind::kFree);
    // Phi33 Phi44 - Phi34 Phi43 with F = exp(A L): the (M, V) block is (1 + cos cosh)/2 times
    // (EI beta^2 ... ) -> compare up to a positive constant: the ratio to 1 + cos cosh.
    const double g = 1 + std::cos(x) * std::cosh(x);
    EXPECT_NEAR(f / g,
                CharacteristicFunction(model, 1.0, SupportKind::kClamped, SupportKind::kFree) /
                    (1 + std::cos(1.0) * std::cosh(1.0)),
                1e-9 * std::abs(f / g));
  }
}

}  // namespace
}  // namespace holzer

namespace holzer {
namespace {

TEST(Frequencies, CharacteristicFunctionOfEverySupportPairAgreesWithTheCount) {
  // For each pair of end conditions, the chain's characteristic function (eq. 3.6) changes
  // sign at every root the dynamic stiffness finds, and nowhere else on a fine grid.
  const SupportKind kinds[] = {SupportKind::kClamped, SupportKind::kPinned, SupportKind::kSliding,
                               SupportKind::kFree};
  for (SupportKind left : kinds)
    for (SupportKind right : kinds) {
      Model<double> model = MiniMastPlanar();
      model.supports = {{0, left}, {2, right}};
      const int rigid = NetworkRigidBodyModeCount(PlanarModelNetwork(model));
      const FrequencyResult r = NaturalFrequencies(model, {0, 400.0});
      ASSERT_EQ(r.status, ComputationStatus::kSuccess) << ToString(left) << "-" << ToString(right);
      int changes = 0;
      double previous = CharacteristicFunction(model, 1e-3, left, right);
      for (int i = 1; i <= 4000; ++i) {
        const double w = 400.0 * i / 4000.0;
        const double f = CharacteristicFunction(model, w, left, right);
        if ((f < 0) != (previous < 0)) ++changes;
        previous = f;
      }
      EXPECT_EQ(changes, static_cast<int>(r.omega.size()) - rigid)
          << ToString(left) << "-" << ToString(right);
    }
}

TEST(Frequencies, ManyEqualMembersAreMergedAndExact) {
  // A uniform cantilever cut into 1000 members is one beam: the operator merges the run, so
  // the roots keep full accuracy (unmerged, the short members' stiffness 12 EI / l^3 = 1.2e10
  // would round the root away at 1e-4).
  const Model<double> model = UniformCantilever(1000, 1.0, 1.0, 1.0);
  const FrequencyResult r = NaturalFrequencies(model, {10});
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  for (int n = 1; n <= 10; ++n) {
    const double x = CantileverRoot(n);
    EXPECT_NEAR(r.omega[n - 1], x * x, kRootTolerance * x * x) << n;
  }
}

TEST(Frequencies, ManyShortUnequalMembersAreAChainAndKeepFullPrecision) {
  // EI alternating 1 and 1 + 1e-9 prevents merging: assembled, the 400 short members' stiffness
  // 12 EI / l^3 = 7.7e8 rounded the roots away at ~1e-6. As a chain (transfer matrices,
  // core/network/network_chains.hpp) they keep full precision: the roots are the uniform
  // cantilever's with the harmonic mean of EI up to the homogenisation error, ~1e-9 l / L =
  // 2.5e-12 (measured 1.23e-12 on each root; the 50-digit reference of test_network_chains
  // checks the precision itself).
  Model<double> model = UniformCantilever(400, 1.0, 1.0, 1.0);
  for (size_t i = 1; i < model.members.size(); i += 2) model.members[i].beam.EI = 1.0 + 1e-9;
  const double EI = 2.0 / (1.0 + 1.0 / (1.0 + 1e-9));
  const FrequencyResult r = NaturalFrequencies(model, {3});
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  for (int n = 1; n <= 3; ++n) {
    const double x = CantileverRoot(n), exact = x * x * std::sqrt(EI);
    const double error = std::abs(r.omega[n - 1] - exact) / exact;
    EXPECT_LT(error, 5e-12) << n;
    EXPECT_LE(r.relative_precision[n - 1], kRootTolerance) << n;
  }
}

}  // namespace
}  // namespace holzer
