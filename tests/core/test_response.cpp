// Static and harmonic response to point loads: closed forms, Hetenyi's infinite beam,
// reciprocity, and the modal expansion as an independent method.
#include <gtest/gtest.h>

#include <cmath>

#include "core/frequencies.hpp"
#include "core/reference_models.hpp"
#include "core/response.hpp"
#include "tests/support/planar_modes.hpp"

namespace holzer {
namespace {

constexpr double kClosedForm = 1e-12;
constexpr double kReciprocity = 1e-11;

TEST(Response, CantileverUnderATipForce) {
  // w = P x^2 (3L - x) / (6 EI), theta = P x (2L - x) / (2 EI), M = EI w'' = P (L - x),
  // V = EI w''' = -P (the force the root side exerts on the part beyond x, see notation).
  const double L = 2.0, EI = 3.0, P = 0.7;
  const Model<double> model = UniformCantilever(1, L, EI, 1.0);
  const Response r = SolveResponse(model, {{0, L, P, 0.0}});
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  for (double x : {0.0, 0.3, 1.1, 2.0}) {
    const Vector4<double> z = r.StateAt(0, x);
    EXPECT_NEAR(z(0), P * x * x * (3 * L - x) / (6 * EI), kClosedForm);
    EXPECT_NEAR(z(1), P * x * (2 * L - x) / (2 * EI), kClosedForm);
    EXPECT_NEAR(z(2), P * (L - x), kClosedForm);
    EXPECT_NEAR(z(3), -P, kClosedForm);
  }
}

TEST(Response, SimplySupportedBeamUnderAnInteriorForceAndMoment) {
  // Force P at a: w(a) = P a^2 b^2 / (3 EI L) (b = L - a); moment C at midspan: w(L/2) = 0 and
  // theta(L/2) = C L / (12 EI).
  const double L = 3.0, EI = 2.0, P = 1.3, a = 1.0, b = L - a, C = 0.4;
  Model<double> model = UniformCantilever(2, L, EI, 1.0);
  model.supports = {{0, SupportKind::kPinned}, {2, SupportKind::kPinned}};
  const Response r = SolveResponse(model, {{0, a, P, 0.0}});
  EXPECT_NEAR(r.StateAt(0, a)(0), P * a * a * b * b / (3 * EI * L), kClosedForm);
  const Response rc = SolveResponse(model, {{1, 0.0, 0.0, C}});
  EXPECT_NEAR(rc.StateAt(1, 0.0)(0), 0.0, kClosedForm);
  EXPECT_NEAR(rc.StateAt(1, 0.0)(1), C * L / (12 * EI), kClosedForm);
  EXPECT_NEAR(rc.StateAt(0, L / 2)(1), C * L / (12 * EI), kClosedForm);  // same point
}

TEST(Response, LongBeamOnWinklerIsHetenyisInfiniteBeam) {
  // w = P beta / (2k) e^{-beta|x|} (cos beta|x| + sin beta|x|), beta = (k / 4EI)^(1/4);
  // M = EI w'' = -P / (4 beta) e^{-beta|x|} (cos - sin) under an upward P (hogging, w'' < 0).
  // A free beam of length 60 / beta with the load in the middle: the ends are e^-30 away.
  const double EI = 6.4e6, k = 4e7, P = 1e5, beta = std::pow(k / (4 * EI), 0.25);
  const double L = 60.0 / beta;
  Model<double> model = UniformCantilever(1, L, EI, 60.0);
  model.members[0].beam.k = k;
  model.supports.clear();
  const Response r = SolveResponse(model, {{0, L / 2, P, 0.0}});
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  double reaction = 0.0;
  for (double s : {0.0, 0.3, 1.0, 2.5, 6.0}) {
    const double x = s / beta, e = std::exp(-s);
    const Vector4<double> z = r.StateAt(0, L / 2 + x);
    EXPECT_NEAR(z(0), P * beta / (2 * k) * e * (std::cos(s) + std::sin(s)), 1e-10 * P * beta / k);
    EXPECT_NEAR(z(2), -P / (4 * beta) * e * (std::cos(s) - std::sin(s)), 1e-9 * P / beta);
    EXPECT_NEAR(r.FoundationPressure(0, L / 2 + x), k * z(0), 1e-6);
  }
  // Equilibrium: the foundation carries the load (Simpson over 12000 intervals).
  const int n = 12000;
  for (int i = 0; i <= n; ++i) {
    const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    reaction += w * r.FoundationPressure(0, L * i / n);
  }
  EXPECT_NEAR(reaction * L / n / 3.0, P, 1e-8 * P);
}

TEST(Response, ReciprocityStaticAndHarmonic) {
  // Maxwell-Betti: w_A due to a unit force at B equals w_B due to a unit force at A, and the
  // rotation due to a unit force equals the deflection due to a unit moment.
  Model<double> model = MiniMastPlanar();
  model.bodies[0].body.rL = 0.4;
  model.bodies[1].body.rL = 0.8;
  for (double omega : {0.0, 3.0, 25.0}) {
    const Response a = SolveResponse(model, {{0, 11.0, 1.0, 0.0}}, omega);
    const Response b = SolveResponse(model, {{1, 20.0, 1.0, 0.0}}, omega);
    const Response c = SolveResponse(model, {{1, 20.0, 0.0, 1.0}}, omega);
    ASSERT_EQ(a.status, ComputationStatus::kSuccess) << a.message;
    const double wab = a.StateAt(1, 20.0)(0), wba = b.StateAt(0, 11.0)(0);
    EXPECT_NEAR(wab, wba, kReciprocity * std::abs(wab)) << omega;
    EXPECT_NEAR(b.StateAt(1, 20.0)(1), c.StateAt(1, 20.0)(0),
                kReciprocity * std::abs(c.StateAt(1, 20.0)(0)));
  }
}

TEST(Response, HarmonicResponseEqualsTheModalExpansion) {
  // An independent method: w_B = F sum_i phi_i(A) phi_i(B) / (omega_i^2 - omega^2), with unit
  // modal mass; 200 modes leave a tail below 1e-7 of the sum at these points.
  const Model<double> model = UniformCantilever(1, 1.0, 1.0, 1.0);
  const NetworkModes modes = test::PlanarModelModes(model, 200);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  const double omega = 10.0, xa = 0.3, xb = 0.85;
  double sum = 0.0;
  for (const NetworkMode& mode : modes.modes) {
    const double wi = mode.omega;
    sum += test::PlanarModeState(model, mode, 0, xa)(0) *
           test::PlanarModeState(model, mode, 0, xb)(0) / (wi * wi - omega * omega);
  }
  const Response h = SolveResponse(model, {{0, xa, 1.0, 0.0}}, omega);
  EXPECT_NEAR(h.StateAt(0, xb)(0), sum, 1e-7 * std::abs(sum));
}

TEST(Response, ResonanceAndBadLoadsAreReported) {
  const Model<double> model = UniformCantilever(1, 1.0, 1.0, 1.0);
  const double w1 = NaturalFrequencies(model, {1}).omega[0];
  EXPECT_EQ(SolveResponse(model, {{0, 1.0, 1.0, 0.0}}, w1).status,
            ComputationStatus::kNumericalIssue);
  EXPECT_THROW(SolveResponse(model, {{0, 1.5, 1.0, 0.0}}), std::invalid_argument);
  EXPECT_THROW(SolveResponse(model, {{3, 0.5, 1.0, 0.0}}), std::invalid_argument);
}

TEST(Response, UniformLoadOnACantileverAndASimplySupportedBeam) {
  // Cantilever: w = q x^2 (6L^2 - 4Lx + x^2) / (24 EI), M = q (L - x)^2 / 2, V = -q (L - x).
  const double L = 2.0, EI = 3.0, q = 0.9;
  const Model<double> cantilever = UniformCantilever(1, L, EI, 1.0);
  const Response c = SolveResponse(cantilever, LoadSet{{}, {{0, q}}});
  ASSERT_EQ(c.status, ComputationStatus::kSuccess) << c.message;
  for (double x : {0.0, 0.5, 1.3, 2.0}) {
    const Vector4<double> z = c.StateAt(0, x);
    EXPECT_NEAR(z(0), q * x * x * (6 * L * L - 4 * L * x + x * x) / (24 * EI), kClosedForm);
    EXPECT_NEAR(z(2), q * (L - x) * (L - x) / 2, kClosedForm);
    EXPECT_NEAR(z(3), -q * (L - x), kClosedForm);
  }
  // Simply supported in three members: w(L/2) = 5 q L^4 / (384 EI), M(L/2) = -q L^2 / 8.
  Model<double> ss = UniformCantilever(3, 3.0, EI, 1.0);
  for (int i = 1; i < 3; i += 2) ss.members[i].beam.EI = EI * (1 + 1e-15);  // keep 3 members
  ss.supports = {{0, SupportKind::kPinned}, {3, SupportKind::kPinned}};
  const Response s = SolveResponse(ss, LoadSet{{}, {{0, q}, {1, q}, {2, q}}});
  EXPECT_NEAR(s.StateAt(1, 0.5)(0), 5 * q * 81.0 / (384 * EI), 1e-12);
  EXPECT_NEAR(s.StateAt(1, 0.5)(2), -q * 9.0 / 8.0, 1e-12);
}

TEST(Response, UniformLoadOnALongBeamOnWinklerSettlesUniformly) {
  // Far from the free ends a uniformly loaded beam on a foundation settles by q / k without
  // bending; the distributed load and a point load superpose.
  const double EI = 6.4e6, k = 4e7, q = -2e4, P = 1e5, beta = std::pow(k / (4 * EI), 0.25);
  const double L = 60.0 / beta;
  Model<double> model = UniformCantilever(1, L, EI, 60.0);
  model.members[0].beam.k = k;
  model.supports.clear();
  const Response r = SolveResponse(model, LoadSet{{}, {{0, q}}});
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  for (double x : {L / 2, L / 3, 2 * L / 3}) {
    EXPECT_NEAR(r.StateAt(0, x)(0), q / k, 1e-12 * std::abs(q / k));
    EXPECT_NEAR(r.StateAt(0, x)(2), 0.0, 1e-9 * std::abs(q) / (beta * beta));
  }
  const Response both = SolveResponse(model, LoadSet{{{0, L / 2, P, 0.0}}, {{0, q}}});
  const Response point = SolveResponse(model, {{0, L / 2, P, 0.0}});
  for (double x : {L / 2, L / 2 + 1.0 / beta})
    EXPECT_NEAR(both.StateAt(0, x)(0), point.StateAt(0, x)(0) + r.StateAt(0, x)(0),
                1e-15 + 1e-12 * std::abs(q / k));
}

TEST(Response, InfluenceLineIsTheDeflectionLineOfAUnitLoadAtThePoint) {
  // Maxwell: the influence line of w at A (unit load moving) equals the deflection line of a
  // unit load standing at A.
  Model<double> model = MiniMastPlanar();
  model.bodies[1].body.kw = 500.0;
  const MemberPoint a{1, 12.0};
  std::vector<MemberPoint> positions;
  for (double x : {3.0, 20.0, 36.0}) positions.push_back({0, x});
  for (double x : {5.0, 12.0, 29.0}) positions.push_back({1, x});
  for (double omega : {0.0, 2.0}) {
    const std::vector<Vector4<double>> line = InfluenceLine(model, a, positions, omega);
    const Response at_a = SolveResponse(model, {{a.member, a.x, 1.0, 0.0}}, omega);
    for (size_t i = 0; i < positions.size(); ++i) {
      const double w = at_a.StateAt(positions[i].member, positions[i].x)(0);
      // A unit load 0.44 ft from the tip cuts a piece with 12 EI / l^3 ~ 4e9 beside O(1e3)
      // stiffness terms: the two solves (different cuts) carry ~1e-10 relative rounding.
      EXPECT_NEAR(line[i](0), w, 2e-9 * std::abs(w)) << i << " omega " << omega;
    }
  }
}

}  // namespace
}  // namespace holzer
