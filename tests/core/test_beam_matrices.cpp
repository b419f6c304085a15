// Euler-Bernoulli member matrices and the rigid-body point matrix: closed forms and identities.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "core/chain.hpp"
#include "core/euler_beam.hpp"
#include "core/krylov.hpp"
#include "core/rigid_body.hpp"
#include "tests/core/field_stiffness.hpp"
#include "tests/support/finite_difference.hpp"

namespace holzer {
namespace {

constexpr double kSeriesVsClosed = 2e-14;    // Krylov series vs closed form at the switch
constexpr double kDetOne = 1e-12;            // det F = 1, det P = 1
constexpr double kFieldVsStiffness = 1e-10;  // K from F against K formed directly
constexpr double kTaylor = 1e-11;            // K(q) against static + consistent mass at q ~ 1e-6
constexpr double kReference = 1e-11;         // against the textbook sin/cosh form (long double)

TEST(Krylov, SeriesAndClosedFormAgreeAtTheSwitch) {
  // Evaluate closed forms directly at q slightly above the limit and compare with the series
  // summed beyond its range (it converges everywhere): both must agree to ~1 ulp scale.
  for (double x : {1.2, 1.5, 1.6, 2.0}) {
    const double q = std::pow(x, 4);
    const Krylov<double> k = KrylovFunctions(q);
    const double S = detail::KrylovSeries(q, 0), Tr = detail::KrylovSeries(q, 1);
    const double Ur = detail::KrylovSeries(q, 2), Vr = detail::KrylovSeries(q, 3);
    const double Dr = detail::KrylovSeries(q, 4);
    EXPECT_NEAR(k.S, S, kSeriesVsClosed * std::abs(S)) << x;
    EXPECT_NEAR(k.Tr, Tr, kSeriesVsClosed * std::abs(Tr)) << x;
    EXPECT_NEAR(k.Ur, Ur, kSeriesVsClosed * std::abs(Ur)) << x;
    EXPECT_NEAR(k.Vr, Vr, 1e-12 * std::abs(Vr)) << x;  // sinh - sin cancels ~1e2
    EXPECT_NEAR(k.Dr, Dr, 1e-12 * std::abs(Dr)) << x;
  }
  const Krylov<double> k0 = KrylovFunctions(0.0);
  EXPECT_EQ(k0.S, 1.0);
  EXPECT_EQ(k0.Tr, 1.0);
  EXPECT_EQ(k0.Ur, 0.5);
  EXPECT_DOUBLE_EQ(k0.Vr, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(k0.Dr, 1.0 / 6.0);
}

TEST(FieldMatrix, DeterminantIsOne) {
  const BeamProperties<double> p{2.0, 3.0, 0.7};
  for (double omega : {0.0, 1e-4, 0.3, 2.0, 10.0, 40.0}) {
    const Matrix4<double> F = FieldMatrix(p, omega, p.L);
    EXPECT_NEAR(F.determinant(), 1.0, kDetOne * F.cwiseAbs().maxCoeff() * F.cwiseAbs().maxCoeff())
        << omega;
  }
  EXPECT_TRUE(FieldMatrix(p, 3.0, 0.0).isIdentity(0.0));
}

TEST(FieldMatrix, StaticCantileverDeflection) {
  // omega = 0: a tip load P on a cantilever gives w = P L^3 / (3 EI), theta = P L^2 / (2 EI).
  // In z = (w, theta, M, V): the free end has M = 0 and V = -P... read off z(L) = F z(0) with
  // z(0) = (0, 0, M0, V0) where equilibrium gives V = const = V0, M(L) = M0 + V0 L = 0.
  const BeamProperties<double> p{2.0, 5.0, 1.0};
  const double V0 = 1.5, M0 = -V0 * p.L;
  const Vector4<double> z = FieldMatrix(p, 0.0, p.L) * Vector4<double>(0, 0, M0, V0);
  EXPECT_NEAR(z(2), 0.0, 1e-15);
  EXPECT_NEAR(z(3), V0, 1e-15);
  // EI w'' = M0 + V0 x -> w(L) = (M0 L^2/2 + V0 L^3/6)/EI = -V0 L^3/(3 EI).
  EXPECT_NEAR(z(0), -V0 * std::pow(p.L, 3) / (3 * p.EI), 1e-14);
  EXPECT_NEAR(z(1), -V0 * p.L * p.L / (2 * p.EI), 1e-14);
}

using testing::StiffnessFromField;

TEST(DynamicStiffness, MatchesFieldMatrixInBothBranches) {
  const BeamProperties<double> p{1.3, 2.0, 0.8};
  for (double lambda : {1e-3, 0.1, 0.9, 1.49, 1.51, 3.0, 7.0}) {  // F loses digits beyond
    // lambda^4 = m omega^2 L^4 / EI
    const double omega = lambda * lambda * std::sqrt(p.EI / p.m) / (p.L * p.L);
    const Matrix4<double> K = DynamicStiffness(p, omega);
    const Matrix4<double> Kf = StiffnessFromField(p, omega);
    const double scale = K.cwiseAbs().maxCoeff();
    EXPECT_LT((K - Kf).cwiseAbs().maxCoeff(), kFieldVsStiffness * scale) << "lambda " << lambda;
    EXPECT_LT((K - K.transpose()).cwiseAbs().maxCoeff(), 1e-15 * scale);
  }
}

TEST(DynamicStiffness, StaticIsClassicalAndSmallQIsConsistentMass) {
  const BeamProperties<double> p{2.0, 3.0, 0.5};
  const double L = p.L, k3 = p.EI / (L * L * L);
  Matrix4<double> Ks;
  Ks << 12, 6 * L, -12, 6 * L, 6 * L, 4 * L * L, -6 * L, 2 * L * L, -12, -6 * L, 12, -6 * L, 6 * L,
      2 * L * L, -6 * L, 4 * L * L;
  Ks *= k3;
  EXPECT_LT((DynamicStiffness(p, 0.0) - Ks).cwiseAbs().maxCoeff(),
            1e-14 * Ks.cwiseAbs().maxCoeff());
  Matrix4<double> Mc;  // consistent mass m L / 420
  Mc << 156, 22 * L, 54, -13 * L, 22 * L, 4 * L * L, 13 * L, -3 * L * L, 54, 13 * L, 156, -22 * L,
      -13 * L, -3 * L * L, -22 * L, 4 * L * L;
  Mc *= p.m * L / 420.0;
  const double omega = 1e-3 * std::sqrt(p.EI / p.m) / (L * L);  // q = 1e-6
  const Matrix4<double> K = DynamicStiffness(p, omega);
  EXPECT_LT((K - (Ks - omega * omega * Mc)).cwiseAbs().maxCoeff(),
            kTaylor * Ks.cwiseAbs().maxCoeff());
}

TEST(DynamicStiffness, AgreesWithTextbookFormAndStaysFiniteAtHugeLambda) {
  for (double lambda : {0.05, 0.7, 2.0, 9.0, 40.0, 300.0}) {
    const long double l = lambda, c = std::cos(l), s = std::sin(l), C = std::cosh(l),
                      S = std::sinh(l);
    const long double d = 1 - c * C;
    const long double ref[6] = {
        l * l * l * (c * S + s * C) / d, l * l * s * S / d,   l * (s * C - c * S) / d,
        l * l * l * (s + S) / d,         l * l * (C - c) / d, l * (S - s) / d};
    const StiffnessCoefficients<double> f = DynamicStiffnessCoefficients(std::pow(lambda, 4));
    const double got[6] = {f.f1, f.f2, f.f3, f.f4, f.f5, f.f6};
    const double scale = std::abs(static_cast<double>(ref[0])) +
                         std::abs(static_cast<double>(ref[2])) * lambda * lambda;
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(got[i], static_cast<double>(ref[i]), kReference * scale)
          << lambda << " f" << i + 1;
  }
  for (double lambda : {710.0, 1e3, 1e4, 1e5}) {
    const StiffnessCoefficients<double> f = DynamicStiffnessCoefficients(std::pow(lambda, 4));
    for (double v : {f.f1, f.f2, f.f3, f.f4, f.f5, f.f6}) EXPECT_TRUE(std::isfinite(v)) << lambda;
    // Propagating waves keep the ends coupled: f4 / f1 = (s sech + tanh) / (c tanh + s) -> 1/(c+s).
    const double l = lambda, c = std::cos(l), s = std::sin(l);
    EXPECT_NEAR(f.f4 / f.f1, 1.0 / (c + s), 1e-9 * std::abs(1.0 / (c + s))) << lambda;
  }
}

TEST(PointMatrix, DeterminantOneAndRigidKinematics) {
  const BodyProperties<double> b{3.0, 0.7, 0.4, 0.9};
  const Matrix4<double> P = PointMatrix(b, 2.5);
  EXPECT_NEAR(P.determinant(), 1.0, kDetOne * 100);
  // A rigid translation w = 1 at rest-frequency 0 passes unchanged; a rotation shifts w by r.
  const Matrix4<double> P0 = PointMatrix(b, 0.0);
  const Vector4<double> z = P0 * Vector4<double>(0.0, 1.0, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(z(0), b.rL + b.rR);
  EXPECT_DOUBLE_EQ(z(1), 1.0);
}

TEST(PointMatrix, ChainThroughBodyEqualsEquilibriumOfBody) {
  // Body between two massless-in-limit members: the transfer across it must conserve
  // momentum: V jump = m omega^2 w_cg, M jump from moment balance about the c.g.
  const BodyProperties<double> b{2.0, 0.3, 0.25, 0.5};
  const double omega = 1.7;
  const Vector4<double> zl(0.2, -0.1, 0.4, 0.3);
  const Vector4<double> zr = PointMatrix(b, omega) * zl;
  const double w_cg = zl(0) + b.rL * zl(1), th = zl(1);
  // Force on body: +V^L at its left face, -V^R at its right face: -omega^2 m w_cg = V^L - V^R.
  EXPECT_NEAR(-omega * omega * b.m * w_cg, zl(3) - zr(3), 1e-15);
  // Moment about c.g.: -omega^2 J th = M^R - M^L - rL V^L - rR V^R.
  EXPECT_NEAR(-omega * omega * b.J * th, zr(2) - zl(2) - b.rL * zl(3) - b.rR * zr(3), 1e-15);
}

TEST(DynamicStiffness, DualDerivativesMatchCentralDifferencesInEveryBranch) {
  // Directions: omega, L, EI, m. lambda from 1e-3 (series) through 1.5 (switch) to 1e3 (scaled).
  // 28.3 lies midway between the member poles at 26.7 and 29.85 (a difference next to a pole
  // is dominated by truncation, (h lambda / distance)^2), 1e3 anywhere.
  const BeamProperties<double> p{1.3, 2.0, 0.8};
  for (double lambda : {1e-3, 0.5, 1.49, 1.51, 4.0, 28.3, 1e3}) {
    const double omega = lambda * lambda * std::sqrt(p.EI / p.m) / (p.L * p.L);
    const BeamProperties<Dual> pd{MakeVariable(p.L, 4, 1), MakeVariable(p.EI, 4, 2),
                                  MakeVariable(p.m, 4, 3)};
    const Matrix4<Dual> Kd = DynamicStiffness(pd, MakeVariable(omega, 4, 0));
    const Eigen::Vector4d x(omega, p.L, p.EI, p.m);
    const double L = p.L;
    Matrix4<double> Mc;  // consistent mass m L / 420: dK/domega -> -2 omega Mc as lambda -> 0
    Mc << 156, 22 * L, 54, -13 * L, 22 * L, 4 * L * L, 13 * L, -3 * L * L, 54, 13 * L, 156, -22 * L,
        -13 * L, -3 * L * L, -22 * L, 4 * L * L;
    Mc *= p.m * L / 420.0;
    const double scale = Kd.cwiseAbs().maxCoeff().value();
    for (int r = 0; r < 4; ++r)
      for (int c = r; c < 4; ++c) {
        auto entry = [&](const Eigen::VectorXd& v) {
          return DynamicStiffness(BeamProperties<double>{v(1), v(2), v(3)}, v(0))(r, c);
        };
        EXPECT_NEAR(Kd(r, c).value(), entry(x), 1e-14 * scale);
        // Below lambda ~ 0.1 a difference in omega is below the rounding of K (eps |K| / h):
        // there the omega-derivative is checked against -2 omega Mc (error O(lambda^4)).
        const bool tiny = lambda < 0.1;
        if (tiny) {
          EXPECT_NEAR(Kd(r, c).derivatives()(0), -2.0 * omega * Mc(r, c),
                      1e-6 * 2.0 * omega * Mc.cwiseAbs().maxCoeff());
        }
        const int first = tiny ? 1 : 0;
        auto partial = [&](const Eigen::VectorXd& y) {
          Eigen::VectorXd v = x;
          v.tail(4 - first) = y;
          return entry(v);
        };
        const Eigen::VectorXd exact = Kd(r, c).derivatives().tail(4 - first);
        // K oscillates with period pi in lambda: at lambda = 1e3 the default relative step
        // (6e-3 in lambda) truncates at 4e-5, so the step there is 1e-9 (1e-6 in lambda),
        // whose rounding eps / h = 2e-7 sets the tolerance.
        const bool high = lambda > 100;
        const GradientCheck check =
            CheckGradient(partial, Eigen::VectorXd(x.tail(4 - first)), exact, high ? 1e-6 : 1e-7,
                          1e-9 * scale, high ? 1e-9 : kDefaultRelativeStep);
        EXPECT_TRUE(check.ok) << "lambda " << lambda << " K(" << r << "," << c << ")\n"
                              << check.report;
      }
  }
  // omega = 0: dK/domega = 0 and dK/dEI = K/EI exactly (static stiffness is linear in EI).
  const BeamProperties<Dual> pd{MakeConstant(p.L, 2), MakeVariable(p.EI, 2, 1),
                                MakeConstant(p.m, 2)};
  const Matrix4<Dual> K0 = DynamicStiffness(pd, MakeVariable(0.0, 2, 0));
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(K0(r, c).derivatives()(0), 0.0);
      EXPECT_NEAR(K0(r, c).derivatives()(1), K0(r, c).value() / p.EI,
                  1e-15 * std::abs(K0(r, c).value()));
    }
}

}  // namespace
}  // namespace holzer
