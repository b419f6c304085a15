// Euler-Bernoulli members with an axial force N = F0 + G (preload, Pasternak layer) on a
// Winkler foundation k (core/axial_beam.hpp): closed forms in every regime of the roots, the
// N -> 0 limit, branch continuity, the Wittrick-Williams count J0 against an independent
// sign count, Dual against central differences, and the planar model: frequencies, buckling,
// the taut string, static responses, Pasternak's infinite beam, modes and gradients.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include "core/frequencies.hpp"
#include "core/io/model_file.hpp"
#include "core/network/planar_network.hpp"
#include "core/quadrature.hpp"
#include "core/reference_models.hpp"
#include "core/response.hpp"
#include "tests/core/field_stiffness.hpp"
#include "tests/support/finite_difference.hpp"
#include "tests/support/planar_gradients.hpp"
#include "tests/support/planar_modes.hpp"

namespace holzer {
namespace {

constexpr double kClosedForm = 1e-12;     // relative, member coefficients vs closed forms
constexpr double kEulerLimit = 1e-12;     // relative, N = +-1e-12 vs the Euler member
constexpr double kRootTolerance = 1e-10;  // relative, natural frequencies (issue requirement)
constexpr double kResponse = 1e-10;       // relative, static and harmonic responses
constexpr double kContinuity = 1e-12;     // relative jump across a branch switch per unit step
constexpr double kFieldRoute = 1e-9;      // relative: K from the field matrix (cosh-sized terms)
constexpr double kDerivative = 1e-6;      // relative, Dual vs central differences

using Coefficients = StiffnessCoefficients<double>;

std::string Scientific(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2e", v);
  return text;
}

std::array<double, 6> AsArray(const Coefficients& f) {
  return {f.f1, f.f2, f.f3, f.f4, f.f5, f.f6};
}

/// max_i |a_i - b_i| / max_i |b_i|.
double RelativeDifference(const Coefficients& a, const Coefficients& b) {
  const std::array<double, 6> x = AsArray(a), y = AsArray(b);
  double scale = 0.0, diff = 0.0;
  for (int i = 0; i < 6; ++i) {
    scale = std::max(scale, std::abs(y[i]));
    diff = std::max(diff, std::abs(x[i] - y[i]));
  }
  return diff / scale;
}

// ---------------------------------------------------------------------------------------
// The member on its own.

TEST(AxialMember, StaticStabilityFunctionsInTensionAndCompression) {
  // Beam-column at omega = 0, k = 0 (u^2 = |n|): tension
  //   f3 = u (u cosh u - sinh u) / D, f6 = u (sinh u - u) / D, D = 2 - 2 cosh u + u sinh u,
  // compression: cosh -> cos, sinh -> sin, D = 2 - 2 cos u - u sin u; and f1 = 2 (f3 + f6) + n,
  // f2 = f3 + f6 (equilibrium of a member without transverse load: V = -(M_a + M_b) / L
  // including the N w' part); at n = 0: (12, 6, 4, 12, 6, 2).
  const Coefficients zero = AxialStiffnessCoefficients(0.0, 0.0);
  EXPECT_NEAR(RelativeDifference(zero, {12.0, 6.0, 4.0, 12.0, 6.0, 2.0}), 0.0, kClosedForm);
  for (double u : {0.3, 1.0, 2.0, 3.5, 6.0, 18.4, 100.0, 600.0}) {
    const double n = u * u;
    const double D = 2.0 - 2.0 * std::cosh(u) + u * std::sinh(u);
    const double f3 = u * (u * std::cosh(u) - std::sinh(u)) / D, f6 = u * (std::sinh(u) - u) / D;
    const Coefficients ref{2.0 * (f3 + f6) + n, f3 + f6, f3, 2.0 * (f3 + f6) + n, f3 + f6, f6};
    EXPECT_LT(RelativeDifference(AxialStiffnessCoefficients(0.0, n), ref), 1e-11) << "u " << u;
  }
  for (double u : {0.3, 1.0, 2.0, 3.5, 6.0, 8.0}) {  // through the pole at u = 2 pi
    const double n = -u * u;
    const double D = 2.0 - 2.0 * std::cos(u) - u * std::sin(u);
    const double f3 = u * (std::sin(u) - u * std::cos(u)) / D, f6 = u * (u - std::sin(u)) / D;
    const Coefficients ref{2.0 * (f3 + f6) + n, f3 + f6, f3, 2.0 * (f3 + f6) + n, f3 + f6, f6};
    EXPECT_LT(RelativeDifference(AxialStiffnessCoefficients(0.0, n), ref), 1e-11) << "u " << u;
  }
}

TEST(AxialMember, AgreesWithTheEulerMemberAsNVanishes) {
  double worst = 0.0;
  for (double lambda : {0.1, 0.7, 1.4, 1.6, 2.0, 2.5, 3.3, 4.9, 7.3, 10.0, 33.3, 100.0, 1e3, 1e4}) {
    for (double sign : {1.0, -1.0}) {
      const double q = sign * std::pow(lambda, 4);
      const Coefficients euler = DynamicStiffnessCoefficients(q);
      for (double n : {1e-12, -1e-12}) {
        const double d = RelativeDifference(AxialStiffnessCoefficients(q, n), euler);
        worst = std::max(worst, d);
        EXPECT_LT(d, kEulerLimit) << "q " << q << " n " << n;
      }
    }
  }
  RecordProperty("worst_relative_difference", Scientific(worst));
}

TEST(AxialMember, SemiInfiniteLimitAtHugeArgumentsWithoutOverflow) {
  // Below the cut-off a long member decouples into two semi-infinite ones: with the decaying
  // roots r1, r2 (r1 r2 = sqrt(-q), (r1 + r2)^2 = n + 2 sqrt(-q), real or complex pairs),
  // w = A e^{-r1 x} + B e^{-r2 x} gives V(0) = EI r1 r2 ((r1 + r2) w + theta) and
  // -M(0) = EI (r1 r2 w + (r1 + r2) theta): f1 = r1 r2 (r1 + r2), f2 = r1 r2, f3 = r1 + r2,
  // f4 = f5 = f6 = 0 (e^{-1e4}).
  for (double q : {-1e16, -1e20}) {
    for (double n : {0.0, 1e6, -1e6, 1e8, -1.9e8, 1e10}) {
      const double rr = std::sqrt(-q), sum = std::sqrt(n + 2.0 * rr);
      const Coefficients f = AxialStiffnessCoefficients(q, n + 1e-300);
      EXPECT_NEAR(f.f1, rr * sum, 1e-13 * rr * sum) << q << " " << n;
      EXPECT_NEAR(f.f2, rr, 1e-13 * rr) << q << " " << n;
      EXPECT_NEAR(f.f3, sum, 1e-13 * sum) << q << " " << n;
      EXPECT_EQ(f.f4, 0.0);
      EXPECT_EQ(f.f5, 0.0);
      EXPECT_EQ(f.f6, 0.0);
    }
  }
  // Above the cut-off and in strong tension or compression: finite at |s| L up to 1e5.
  for (double q : {1e16, 1e20}) {
    for (double n : {1e-9, 1e8, -1e8, 1e10, -1e10}) {
      for (double v : AsArray(AxialStiffnessCoefficients(q, n)))
        EXPECT_TRUE(std::isfinite(v)) << q << " " << n;
    }
  }
}

TEST(AxialMember, AgreesWithTheFieldMatrixRouteAndIsSymmetric) {
  // K from z(L) = F z(0) (tests/core/field_stiffness.hpp): independent of the basis fit.
  double worst = 0.0;
  for (double F0 : {-30.0, -5.0, 3.0, 50.0}) {
    for (double G : {0.0, 7.0}) {
      for (double k : {0.0, 100.0, 1e4}) {
        for (double w : {0.0, 1.0, 5.0, 30.0, 100.0}) {
          const BeamProperties<double> p{1.3, 2.0, 0.8, k, F0, G};
          const Matrix4<double> K = DynamicStiffness(p, w);
          const Matrix4<double> Kf = testing::StiffnessFromField(p, w);
          const double d = (K - Kf).cwiseAbs().maxCoeff() / K.cwiseAbs().maxCoeff();
          worst = std::max(worst, d);
          EXPECT_LT(d, kFieldRoute) << F0 << " " << G << " " << k << " " << w;
          EXPECT_EQ((K - K.transpose()).cwiseAbs().maxCoeff(), 0.0);
        }
      }
    }
  }
  RecordProperty("worst_relative_difference", Scientific(worst));
}

TEST(AxialMember, ContinuousAcrossEveryBranchSwitch) {
  // At each switch (series limit, separated/coupled pairs q = -n^2/8, real/complex roots
  // q = -n^2/4, exponential/cosh pairs p = 1, a^2 = 1, b^2 = -1) the jump over (1 -+ e) is the
  // derivative times 2e: jump / (2e) stays O(1) and falls with e (no discontinuity).
  struct Point {
    double q, n;
  };
  std::vector<Point> points = {{16.0, 0.0},    {-16.0, 0.0},  {0.0, 4.0},    {0.0, -4.0},
                               {4.5, -3.5},    {11.0, -10.0}, {-9.0, 10.0},  {11.0, 10.0},
                               {-49.0, -10.0}, {-64.0, 20.0}, {-529.0, 50.0}};
  for (double n : {10.0, -10.0, 100.0, -100.0, 1000.0}) {
    points.push_back({-n * n / 8.0, n});
    points.push_back({-n * n / 4.0, n});
  }
  for (const Point& p : points) {
    const Coefficients f = AxialStiffnessCoefficients(p.q, p.n);
    double scale = 0.0;
    for (double v : AsArray(f)) scale = std::max(scale, std::abs(v));
    for (double e : {1e-8, 1e-10}) {
      const Coefficients a = AxialStiffnessCoefficients(p.q * (1 + e), p.n * (1 + e));
      const Coefficients b = AxialStiffnessCoefficients(p.q * (1 - e), p.n * (1 - e));
      const Coefficients c = AxialStiffnessCoefficients(p.q * (1 + 2 * e), p.n * (1 + 2 * e));
      // Second difference: a smooth function gives O(e^2), a jump gives O(jump).
      const std::array<double, 6> x = AsArray(a), y = AsArray(b), z = AsArray(c), m = AsArray(f);
      for (int i = 0; i < 6; ++i) {
        const double second =
            std::abs(z[i] - 2.0 * x[i] + m[i]) + std::abs(x[i] - 2.0 * m[i] + y[i]);
        EXPECT_LT(second, kContinuity * scale) << p.q << " " << p.n << " e " << e << " f" << i + 1;
      }
    }
  }
}

TEST(AxialMember, DualDerivativesMatchCentralDifferencesInEveryRegime) {
  // d K / d (omega, L, EI, m, k, F0, G) from one Dual evaluation, against central differences.
  struct Case {
    const char* regime;
    double L, EI, m, k, F0, G, omega;
  };
  const std::vector<Case> cases = {
      {"series, tension", 1.0, 2.0, 0.8, 0.0, 1.5, 0.0, 2.0},
      {"series, N = 0 seeded", 1.0, 2.0, 0.8, 3.0, 0.0, 0.0, 1.0},
      {"hyperbolic + trig (q > 0)", 2.0, 1.0, 1.0, 0.0, 30.0, 5.0, 40.0},
      {"compression, q > 0", 2.0, 1.0, 1.0, 0.0, -12.0, 0.0, 40.0},
      {"beyond buckling", 1.0, 1.0, 1.0, 0.0, -60.0, 0.0, 3.0},
      {"two hyperbolic pairs", 1.0, 1.0, 1.0, 50.0, 0.0, 40.0, 1.0},
      {"two trig pairs", 1.0, 1.0, 1.0, 60.0, -30.0, 0.0, 2.0},
      {"complex roots, scaled", 3.0, 1.0, 1.0, 1e4, 0.0, 10.0, 5.0},
      {"complex roots, cosh", 1.0, 1.0, 1.0, 30.0, -6.0, 0.0, 1.0},
      {"near the transition", 1.0, 1.0, 1.0, 2500.0, 0.0, 99.0, 1.0},
      {"high frequency", 1.0, 1.0, 1.0, 0.0, 100.0, 20.0, 3000.0},
  };
  for (const Case& c : cases) {
    const int n = 7;
    Eigen::VectorXd x(n);
    x << c.omega, c.L, c.EI, c.m, c.k, c.F0, c.G;
    const BeamProperties<Dual> pd{MakeVariable(c.L, n, 1),  MakeVariable(c.EI, n, 2),
                                  MakeVariable(c.m, n, 3),  MakeVariable(c.k, n, 4),
                                  MakeVariable(c.F0, n, 5), MakeVariable(c.G, n, 6)};
    const Matrix4<Dual> K = DynamicStiffness(pd, MakeVariable(c.omega, n, 0));
    for (int r = 0; r < 4; ++r) {
      for (int s = r; s < 4; ++s) {
        auto f = [&](const Eigen::VectorXd& v) {
          return DynamicStiffness(BeamProperties<double>{v(1), v(2), v(3), v(4), v(5), v(6)}, v(0))(
              r, s);
        };
        const Eigen::VectorXd fd = CentralDifferenceGradient(f, x, 1e-6);
        const double scale = std::max(1.0, fd.cwiseAbs().maxCoeff());
        for (int j = 0; j < n; ++j)
          EXPECT_NEAR(K(r, s).derivatives()(j), fd(j), kDerivative * scale)
              << c.regime << " K(" << r << "," << s << ") d/dx" << j;
      }
    }
  }
}

TEST(AxialMember, FieldMatrixAndStateInsideTheMember) {
  // det F = 1; z(x) of the bounded basis (beyond the series) equals F(x) z(0) of the Cauchy
  // functions; the state satisfies z' = A z (central differences in x).
  for (const BeamProperties<double>& p : {BeamProperties<double>{2.0, 1.0, 1.0, 0.0, 20.0, 0.0},
                                          BeamProperties<double>{2.0, 1.0, 1.0, 400.0, -3.0, 2.0},
                                          BeamProperties<double>{1.5, 2.0, 0.5, 5e3, 0.0, 60.0}}) {
    for (double w : {0.0, 3.0, 25.0}) {
      // det F = 1 to the rounding of a 4x4 determinant (Hadamard: product of row norms).
      const Matrix4<double> F = FieldMatrix(p, w, p.L);
      const double hadamard = F.row(0).norm() * F.row(1).norm() * F.row(2).norm() * F.row(3).norm();
      EXPECT_NEAR(F.determinant(), 1.0, 1e-14 * hadamard);
      Vector4<double> d;
      d << 0.3, -0.7, 1.1, 0.4;
      const Vector4<double> f = DynamicStiffness(p, w) * d;
      Vector4<double> z0;
      z0 << d(0), d(1), -f(1), f(0);
      for (double x : {0.0, 0.31, 0.9, 1.4, p.L}) {
        const Vector4<double> z = BeamStateAt(p, w, d, x);
        const Vector4<double> zf = FieldMatrix(p, w, x) * z0;
        EXPECT_LT((z - zf).cwiseAbs().maxCoeff(), 1e-9 * zf.cwiseAbs().maxCoeff()) << x;
      }
      const double x = 0.77, h = 1e-5, N = p.F0 + p.G, mw2 = p.m * w * w - p.k;
      const Vector4<double> dz =
          (BeamStateAt(p, w, d, x + h) - BeamStateAt(p, w, d, x - h)) / (2 * h);
      const Vector4<double> z = BeamStateAt(p, w, d, x);
      const Vector4<double> Az(z(1), z(2) / p.EI, N * z(1) + z(3), mw2 * z(0));
      EXPECT_LT((dz - Az).cwiseAbs().maxCoeff(), 1e-6 * Az.cwiseAbs().maxCoeff());
    }
  }
}

/// Independent clamped-clamped count: sign changes of det F12 = phi'^2 - phi phi'' (the
/// clamped-clamped frequency determinant of the Cauchy function) on a fine grid in q from below
/// every eigenvalue (q_j >= -n^2/4).
TEST(AxialMember, ClampedEndCountEqualsTheSignChangesOfTheDeterminant) {
  auto det = [](double q, double n) {
    const std::array<double, 5> c = axial_detail::MaxRootSquared(q, n) <= kAxialSeriesLimitS2
                                        ? axial_detail::CauchySeries(q, n)
                                        : axial_detail::CauchyClosedForm(q, n);
    return c[2] * c[2] - c[1] * c[3];
  };
  int checked = 0;
  for (double n : {-200.0, -80.0, -40.0, -39.0, -10.0, 0.001, 5.0, 50.0, 300.0}) {
    const double t0 = -std::pow(0.25 * n * n + 1.0, 0.25);  // q = sign(t) t^4
    int changes = 0;
    double previous = det(-std::pow(t0, 4), n);
    const double step = 2e-4;
    for (int i = 1; t0 + i * step < 25.0; ++i) {
      const double t = t0 + i * step, q = t >= 0 ? std::pow(t, 4) : -std::pow(t, 4);
      const double d = det(q, n);
      if ((d > 0) != (previous > 0)) ++changes;
      previous = d;
      if (i % 1250 != 0) continue;
      // omega from q on a member with k = 1e6 (so q < 0 is reachable): q = omega^2 - 1e6.
      const BeamProperties<double> p{1.0, 1.0, 1.0, 1e6, n, 0.0};
      EXPECT_EQ(ClampedEndCount(p, std::sqrt(q + 1e6)), changes) << "n " << n << " q " << q;
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(AxialMember, ClampedEndCountAtHighFrequency) {
  // Pinned-pinned member, unsplit: J = J0 + s{K_theta theta} counts omega_j < omega with
  // omega_j^2 = (EI a^4 + N a^2 + k) / m, a = j pi / L (Wittrick-Williams on one member, its
  // J0 up to several hundred).
  for (double F0 : {-5.0, 0.0, 300.0}) {
    const BeamProperties<double> p{1.0, 1.0, 1.0, 50.0, F0, 40.0};
    const double N = F0 + 40.0;
    for (double w : {1.0, 70.0, 1e3, 3.3e4, 1e6}) {
      const Matrix4<double> K = DynamicStiffness(p, w);
      Eigen::Matrix2d Kt;
      Kt << K(1, 1), K(1, 3), K(3, 1), K(3, 3);
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(Kt);
      int negative = 0;
      for (int i = 0; i < 2; ++i) negative += es.eigenvalues()(i) < 0 ? 1 : 0;
      int expected = 0;
      for (int j = 1;; ++j) {
        const double a = j * M_PI, wj2 = a * a * a * a + N * a * a + 50.0;
        if (wj2 >= w * w) break;
        ++expected;
      }
      EXPECT_EQ(ClampedEndCount(p, w) + negative, expected) << F0 << " " << w;
    }
  }
}

// ---------------------------------------------------------------------------------------
// The planar model.

Model<double> PinnedPinned(int members, double L, double EI, double m, double k, double F0,
                           double G) {
  Model<double> model = UniformCantilever(members, L, EI, m);
  for (Member<double>& mem : model.members) {
    mem.beam.L = L / members;
    mem.beam.k = k;
    mem.beam.F0 = F0;
    mem.beam.G = G;
  }
  model.supports = {{0, SupportKind::kPinned}, {members, SupportKind::kPinned}};
  return model;
}

TEST(AxialModel, PinnedPinnedFrequenciesWithAxialForceAndFoundation) {
  // omega_n^2 = (EI a^4 + N a^2 + k) / m, a = n pi / L, n = 1..50.
  const double L = 2.0, EI = 3.0, m = 0.5, Pcr = M_PI * M_PI * EI / (L * L);
  struct Case {
    double k, F0, G;
  };
  double worst = 0.0;
  for (const Case& c : {Case{0.0, 40.0, 0.0}, Case{0.0, -0.6 * Pcr, 0.0}, Case{1e3, 0.0, 25.0},
                        Case{200.0, -2.0 * Pcr, 5.0}, Case{1e4, 1e3, 1e2}}) {
    const Model<double> model = PinnedPinned(3, L, EI, m, c.k, c.F0, c.G);
    const FrequencyResult r = NaturalFrequencies(model, {50});
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    ASSERT_EQ(r.omega.size(), 50u);
    EXPECT_EQ(r.rigid_body_modes, 0);
    for (int n = 1; n <= 50; ++n) {
      const double a = n * M_PI / L, N = c.F0 + c.G;
      const double w = std::sqrt((EI * a * a * a * a + N * a * a + c.k) / m);
      worst = std::max(worst, std::abs(r.omega[n - 1] - w) / w);
      EXPECT_NEAR(r.omega[n - 1], w, kRootTolerance * w) << c.F0 << " " << c.G << " n " << n;
    }
  }
  RecordProperty("worst_relative_error", Scientific(worst));
}

TEST(AxialModel, FirstFrequencyVanishesAtEulerBuckling) {
  // omega_1^2 = (EI a^2 / m) a^2 (1 - F0 / -Pcr): F0 = -(1 - eps) Pcr gives
  // omega_1 = a^2 sqrt(EI eps / m) -> 0. The root is conditioned like 1 / eps (EI a^2 + F0
  // cancels): the solver reports the precision it reached, and the root meets it.
  const double L = 1.5, EI = 2.0, m = 0.7, Pcr = M_PI * M_PI * EI / (L * L), a = M_PI / L;
  for (double eps : {1e-1, 1e-2, 1e-3, 1e-4, 1e-6, 1e-8}) {
    const Model<double> model = PinnedPinned(2, L, EI, m, 0.0, -(1.0 - eps) * Pcr, 0.0);
    const FrequencyResult r = NaturalFrequencies(model, {2});
    ASSERT_FALSE(r.omega.empty()) << r.message;
    const double w1 = a * a * std::sqrt(EI * eps / m);
    if (eps >= 1e-4) {
      EXPECT_EQ(r.status, ComputationStatus::kSuccess) << eps << " " << r.message;
      EXPECT_NEAR(r.omega[0], w1, kRootTolerance * w1) << eps;
    } else {
      EXPECT_EQ(r.status, ComputationStatus::kNumericalIssue) << eps;
      EXPECT_NEAR(r.omega[0], w1, 10.0 * r.relative_precision[0] * w1) << eps;
    }
  }
}

TEST(AxialModel, TautStringLimit) {
  // EI -> 0 under tension T: omega_n -> (n pi / L) sqrt(T / m) (the string), with the exact
  // beam correction sqrt(1 + EI a^2 / T).
  const double L = 1.0, T = 100.0, m = 0.01, EI = 1e-6;
  const Model<double> model = PinnedPinned(1, L, EI, m, 0.0, T, 0.0);
  const FrequencyResult r = NaturalFrequencies(model, {10});
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  for (int n = 1; n <= 10; ++n) {
    const double a = n * M_PI / L, string = a * std::sqrt(T / m);
    const double beam = string * std::sqrt(1.0 + EI * a * a / T);
    EXPECT_NEAR(r.omega[n - 1], beam, kRootTolerance * beam) << n;
    EXPECT_NEAR(r.omega[n - 1] / string - 1.0, 0.0, EI * a * a / T) << n;
  }
}

TEST(AxialModel, NoAxialForceKeepsTheEulerMember) {
  // F0 = G = 0 takes the Euler code path bit for bit; F0 = -G != 0 cancels to N = 0 too.
  const BeamProperties<double> euler{1.3, 2.0, 0.8, 5.0};
  const BeamProperties<double> cancelled{1.3, 2.0, 0.8, 5.0, -4.0, 4.0};
  for (double w : {0.0, 2.0, 50.0}) {
    EXPECT_EQ((DynamicStiffness(euler, w) - DynamicStiffness(cancelled, w)).cwiseAbs().maxCoeff(),
              0.0);
  }
  const BeamProperties<double> tiny{1.3, 2.0, 0.8, 5.0, 2e-12, 0.0};
  for (double w : {0.0, 2.0, 50.0, 500.0}) {
    const Matrix4<double> K0 = DynamicStiffness(euler, w), K1 = DynamicStiffness(tiny, w);
    EXPECT_LT((K0 - K1).cwiseAbs().maxCoeff(), kEulerLimit * K0.cwiseAbs().maxCoeff()) << w;
  }
}

TEST(AxialModel, CantileverInTensionUnderATipLoad) {
  // EI w'''' - T w'' = 0, w(0) = w'(0) = 0, M(L) = 0, -V(L) = P (V = EI w''' - T w'):
  //   w(L) = (P / T) (L - tanh(alpha L) / alpha), theta(L) = (P / T) (1 - sech(alpha L)),
  //   w(x) = (P / T) (x - sinh(alpha x) / alpha + tanh(alpha L) (cosh(alpha x) - 1) / alpha),
  // alpha^2 = T / EI; compression: tanh(alpha L) / alpha -> tan(beta L) / beta.
  const double L = 2.0, EI = 3.0, P = 5.0;
  for (double T : {0.7, 20.0, 800.0, -1.1}) {
    Model<double> model = UniformCantilever(2, L, EI, 1.0);
    for (Member<double>& mem : model.members) mem.beam.F0 = T;
    const Response r = SolveResponse(model, {{1, L / 2, P, 0.0}});
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    double wL, thL, wx;
    const double x = 0.6;
    if (T > 0) {
      const double a = std::sqrt(T / EI);
      wL = P / T * (L - std::tanh(a * L) / a);
      thL = P / T * (1.0 - 1.0 / std::cosh(a * L));
      wx = P / T * (x - std::sinh(a * x) / a + std::tanh(a * L) * (std::cosh(a * x) - 1.0) / a);
    } else {
      const double b = std::sqrt(-T / EI);
      wL = P / T * (L - std::tan(b * L) / b);
      thL = P / T * (1.0 - 1.0 / std::cos(b * L));
      wx = P / T * (x - std::sin(b * x) / b + std::tan(b * L) * (std::cos(b * x) - 1.0) / b);
    }
    const Vector4<double> tip = r.StateAt(1, L / 2);
    EXPECT_NEAR(tip(0), wL, kResponse * std::abs(wL)) << T;
    EXPECT_NEAR(tip(1), thL, kResponse * std::abs(thL)) << T;
    EXPECT_NEAR(tip(2), 0.0, kResponse * P * L) << T;
    EXPECT_NEAR(tip(3), -P, kResponse * P) << T;
    EXPECT_NEAR(r.StateAt(0, x)(0), wx, kResponse * std::abs(wL)) << T;
  }
}

TEST(AxialModel, SimplySupportedBeamInTensionUnderUniformLoad) {
  // EI w'''' - T w'' = q, pinned ends: w(L/2) = q L^2 / (8T) + q (sech(alpha L / 2) - 1) /
  // (T alpha^2); the k = 0, N != 0 particular solution of the distributed load.
  const double L = 3.0, EI = 2.0, q = 1.5;
  for (double T : {0.5, 10.0, 300.0}) {
    const Model<double> model = PinnedPinned(2, L, EI, 1.0, 0.0, T, 0.0);
    LoadSet loads;
    loads.distributed = {{0, q}, {1, q}};
    const Response r = SolveResponse(model, loads);
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    const double a = std::sqrt(T / EI);
    const double mid =
        q * L * L / (8.0 * T) + q / (T * a * a) * (1.0 / std::cosh(0.5 * a * L) - 1.0);
    EXPECT_NEAR(r.StateAt(1, 0.0)(0), mid, kResponse * mid) << T;
    EXPECT_NEAR(r.StateAt(0, 0.0)(2), 0.0, kResponse * q * L * L) << T;
  }
}

TEST(AxialModel, InfiniteBeamOnAPasternakFoundationUnderAPointLoad) {
  // EI w'''' - G w'' + k w = P delta(x): with the decaying roots r1, r2 of EI s^4 - G s^2 + k
  // (complex for G^2 < 4 EI k, real above), w'(0) = 0 and EI w'''(0+) - G w'(0+) = P/2:
  //   w(x) = P / (2 EI (r1^2 - r2^2)) (e^{-r2 x} / r2 - e^{-r1 x} / r1),
  //   w(0) = P / (2 EI r1 r2 (r1 + r2)), M(0) = -P / (2 (r1 + r2)).
  const double EI = 2.0, k = 800.0, P = 10.0;
  for (double G : {10.0, 70.0, 200.0}) {
    using C = std::complex<double>;
    const C disc = std::sqrt(C(G * G - 4.0 * EI * k));
    const C r1 = std::sqrt((G + disc) / (2.0 * EI)), r2 = std::sqrt((G - disc) / (2.0 * EI));
    const double decay = std::min(r1.real(), r2.real());
    const double half = 40.0 / decay;  // 40 decay lengths each side: e^-40
    Model<double> model = UniformCantilever(2, half, EI, 1.0);
    for (Member<double>& mem : model.members) {
      mem.beam.L = half;
      mem.beam.k = k;
      mem.beam.G = G;
    }
    model.supports.clear();
    const Response r = SolveResponse(model, {{1, 0.0, P, 0.0}});
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    auto w = [&](double x) {
      return (P / (2.0 * EI * (r1 * r1 - r2 * r2)) *
              (std::exp(-r2 * x) / r2 - std::exp(-r1 * x) / r1))
          .real();
    };
    const double w0 = (P / (2.0 * EI * r1 * r2 * (r1 + r2))).real();
    const double M0 = (-P / (2.0 * (r1 + r2))).real();
    EXPECT_NEAR(w(0.0), w0, 1e-14 * w0);
    const Vector4<double> z0 = r.StateAt(1, 0.0);
    EXPECT_NEAR(z0(0), w0, kResponse * w0) << G;
    EXPECT_NEAR(z0(2), M0, kResponse * std::abs(M0)) << G;
    for (double x : {0.05, 0.2, 0.7}) {
      EXPECT_NEAR(r.StateAt(1, x)(0), w(x), kResponse * w0) << G << " " << x;
      EXPECT_NEAR(r.StateAt(0, half - x)(0), w(x), kResponse * w0) << G << " " << x;
    }
    // The foundation carries the load: int (k w - G w'') dx = P (w'' = M / EI), by
    // Gauss-Legendre panels (the kink under the load is a panel end).
    double carried = 0.0;
    const int panels = 400;
    const double h = half / panels;
    for (int side = 0; side < 2; ++side)
      for (int i = 0; i < panels; ++i)
        for (int g = 0; g < kGaussPoints; ++g)
          carried +=
              0.5 * h * kGaussW[g] * r.FoundationPressure(side, h * (i + 0.5 * (1.0 + kGaussX[g])));
    EXPECT_NEAR(carried, P, 1e-10 * P) << G;
  }
}

TEST(AxialModel, UniformLoadOnWinklerAndPasternakSettlesByQOverK) {
  // Far from the ends of a long beam on k and G under uniform q: w = q / k.
  const double EI = 2.0, k = 800.0, G = 30.0, q = 4.0;
  Model<double> model = UniformCantilever(3, 3.0, EI, 1.0);
  for (Member<double>& mem : model.members) mem.beam.L = 9.0, mem.beam.k = k, mem.beam.G = G;
  model.supports.clear();
  LoadSet loads;
  loads.distributed = {{0, q}, {1, q}, {2, q}};
  const Response r = SolveResponse(model, loads);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  EXPECT_NEAR(r.StateAt(1, 4.5)(0), q / k, kResponse * q / k);
  EXPECT_NEAR(r.StateAt(1, 4.5)(2), 0.0, kResponse * q);
}

TEST(AxialModel, HarmonicReciprocity) {
  // Maxwell-Betti at omega on a beam with tension, Pasternak and Winkler: w_A(F at B) =
  // w_B(F at A) (K symmetric).
  Model<double> model = PinnedPinned(2, 2.0, 3.0, 0.5, 40.0, 12.0, 6.0);
  model.supports = {{0, SupportKind::kClamped}, {2, SupportKind::kPinned}};
  for (double w : {0.0, 9.0, 31.0}) {
    const Response a = SolveResponse(model, {{0, 0.3, 1.0, 0.0}}, w);
    const Response b = SolveResponse(model, {{1, 0.6, 1.0, 0.0}}, w);
    ASSERT_EQ(a.status, ComputationStatus::kSuccess);
    ASSERT_EQ(b.status, ComputationStatus::kSuccess);
    const double ab = a.StateAt(1, 0.6)(0), ba = b.StateAt(0, 0.3)(0);
    EXPECT_NEAR(ab, ba, kResponse * std::abs(ab)) << w;
  }
}

TEST(AxialModel, ModesAreSinesWithGeneralisedStiffnessOmegaSquared) {
  // Pinned-pinned: w_n = sqrt(2 / (m L)) sin(n pi x / L) (unit generalised mass), and
  // int (M^2 / EI + k w^2 + N w'^2) = omega_n^2.
  const double L = 2.0, EI = 3.0, m = 0.5;
  const Model<double> model = PinnedPinned(2, L, EI, m, 100.0, 15.0, 8.0);
  const NetworkModes modes = test::PlanarModelModes(model, 4);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  for (int n = 1; n <= 4; ++n) {
    const NetworkMode& mode = modes.modes[n - 1];
    const double w2 = mode.omega * mode.omega;
    const test::ModalProducts self = test::PlanarModalProducts(model, mode, mode);
    EXPECT_NEAR(self.stiffness, w2, 1e-9 * w2) << n;
    EXPECT_NEAR(self.mass, 1.0, 1e-9);
    const double x = 0.37;
    const double ref = std::sqrt(2.0 / (m * L)) * std::sin(n * M_PI * x / L);
    const double got = test::PlanarModeState(model, mode, 0, x)(0);
    EXPECT_NEAR(std::abs(got), std::abs(ref), 1e-8) << n;
  }
}

TEST(AxialModel, FrequencyGradientsInF0AndG) {
  // d omega_n / d F0 = d omega_n / d G = a^2 / (2 m omega_n), also at F0 = G = 0 (the Euler
  // member seeded in F0), and equal to central differences of re-solved roots.
  const double L = 2.0, EI = 3.0, m = 0.5;
  for (double F0 : {0.0, 20.0}) {
    const Model<double> model = PinnedPinned(2, L, EI, m, 50.0, F0, F0 > 0 ? 4.0 : 0.0);
    const FrequencyResult r = NaturalFrequencies(model, {3});
    ASSERT_EQ(r.status, ComputationStatus::kSuccess);
    const std::vector<std::string> names = {"m0.F0", "m1.F0", "m0.G", "m1.G"};
    const Eigen::MatrixXd g = FrequencyGradients(model, r, names);
    for (int n = 1; n <= 3; ++n) {
      const double a = n * M_PI / L, exact = a * a / (2.0 * m * r.omega[n - 1]);
      EXPECT_NEAR(g(n - 1, 0) + g(n - 1, 1), exact, 1e-8 * exact) << n;
      EXPECT_NEAR(g(n - 1, 2) + g(n - 1, 3), exact, 1e-8 * exact) << n;
      const double h = 1e-4;
      Model<double> up = model, down = model;
      up.Parameter("m0.F0") += h;
      down.Parameter("m0.F0") -= h;
      const double fd =
          (NaturalFrequencies(up, {3}).omega[n - 1] - NaturalFrequencies(down, {3}).omega[n - 1]) /
          (2.0 * h);
      EXPECT_NEAR(g(n - 1, 0), fd, 1e-6 * std::abs(fd)) << n;
    }
  }
}

TEST(AxialModel, RigidModesUnderAxialForceAndAPasternakLayer) {
  // Free-free: G (or F0) alone restrains the rotation, not the translation; with k none remain.
  Model<double> model = UniformCantilever(2, 1.0, 1.0, 1.0);
  model.supports.clear();
  EXPECT_EQ(NetworkRigidBodyModeCount(PlanarModelNetwork(model)), 2);
  for (Member<double>& mem : model.members) mem.beam.G = 5.0;
  EXPECT_EQ(NetworkRigidBodyModeCount(PlanarModelNetwork(model)), 1);
  const FrequencyResult r = NaturalFrequencies(model, {3});
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  EXPECT_EQ(r.rigid_body_modes, 1);
  EXPECT_GT(r.omega[1], 0.0);
  for (Member<double>& mem : model.members) mem.beam.k = 3.0;
  EXPECT_EQ(NetworkRigidBodyModeCount(PlanarModelNetwork(model)), 0);
}

TEST(AxialModel, ParametersAndValidation) {
  Model<double> model = PinnedPinned(1, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0);
  const std::vector<std::string> names = model.ParameterNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "m0.F0"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "m0.G"), names.end());
  model.Parameter("m0.F0") = -3.0;
  model.Parameter("m0.G") = 2.0;
  EXPECT_EQ(model.members[0].beam.F0, -3.0);
  const Model<Dual> seeded = SeedParameters(model, {"m0.G"}, 2);
  EXPECT_EQ(seeded.members[0].beam.G.derivatives()(0), 1.0);
  EXPECT_EQ(seeded.members[0].beam.F0.value(), -3.0);
  EXPECT_EQ(model.Cast<Dual>().Cast<double>().members[0].beam.G, 2.0);
  model.Parameter("m0.G") = -1.0;
  EXPECT_THROW(model.Validate(), std::invalid_argument);
  model.Parameter("m0.G") = 0.0;
  model.Parameter("m0.F0") = std::nan("");
  EXPECT_THROW(model.Validate(), std::invalid_argument);
}

const char* const kYaml = R"(holzer: 1
members:
  - name: beam
    from: a
    to: b
    L: 2
    EI: 3
    m: 0.5
    k: 100
    F0: -4.5
    G: "2*4"
supports:
  - at: a
    type: pinned
  - at: b
    type: pinned
)";

TEST(AxialModel, ModelFileKeysF0AndG) {
  const Model<double> model = ParseModel(kYaml, "axial.yaml");
  ASSERT_EQ(model.members.size(), 1u);
  EXPECT_EQ(model.members[0].beam.F0, -4.5);
  EXPECT_EQ(model.members[0].beam.G, 8.0);
  EXPECT_EQ(model.Parameter("beam.G"), 8.0);
  // The same model in code gives the same frequencies.
  const FrequencyResult from_file = NaturalFrequencies(model, {5});
  const FrequencyResult in_code =
      NaturalFrequencies(PinnedPinned(1, 2.0, 3.0, 0.5, 100.0, -4.5, 8.0), {5});
  ASSERT_EQ(from_file.status, ComputationStatus::kSuccess);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(from_file.omega[i], in_code.omega[i]);
  // Without the keys: no axial force.
  std::string plain = kYaml;
  plain.replace(plain.find("    F0: -4.5\n"), 13, "");
  plain.replace(plain.find("    G: \"2*4\"\n"), 13, "");
  EXPECT_EQ(ParseModel(plain, "plain.yaml").members[0].beam.G, 0.0);
  // Bad input: negative G, a non-number F0, each reported at its line and key.
  std::string bad = kYaml;
  bad.replace(bad.find("\"2*4\""), 5, "-1");
  try {
    ParseModel(bad, "bad.yaml");
    ADD_FAILURE() << "no error for G: -1";
  } catch (const ModelFileError& e) {
    EXPECT_EQ(e.line(), 11) << e.what();
    EXPECT_NE(std::string(e.what()).find("members[0].G"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(">= 0"), std::string::npos) << e.what();
  }
  bad = kYaml;
  bad.replace(bad.find("-4.5"), 4, "tension");
  try {
    ParseModel(bad, "bad.yaml");
    ADD_FAILURE() << "no error for F0: tension";
  } catch (const ModelFileError& e) {
    EXPECT_EQ(e.line(), 10) << e.what();
    EXPECT_NE(std::string(e.what()).find("F0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace holzer
