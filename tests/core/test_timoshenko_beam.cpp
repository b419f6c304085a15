// Timoshenko member (core/timoshenko_beam.hpp): statics, the Euler limit, simply supported
// closed forms on both spectra, clamped-clamped and cantilever against a converged finite-element
// model written here from the interdependent (Friedman-Kosmatka) shape functions, J0 against
// independent counts, Duals against central differences below, at and above the cut-off.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "core/timoshenko_beam.hpp"
#include "tests/support/finite_difference.hpp"

namespace holzer {
namespace {

using Props = TimoshenkoProperties<double>;

// A steel bar of rectangular section b x h (E = 210 GPa, nu = 0.3, kappa = 5/6, rho = 7850),
// rotary inertia rho I.
Props Rectangular(double L, double h, double b = 0.05) {
  const double E = 210e9, G = E / 2.6, kappa = 5.0 / 6.0, rho = 7850.0;
  const double A = b * h, I = b * h * h * h / 12.0;
  return {L, E * I, kappa * G * A, rho * A, rho * I};
}

// The reduced parameters (q, rho, sigma) of the header's file comment.
void Reduced(const Props& p, double omega, double* q, double* rho, double* sigma) {
  *q = p.m * omega * omega * std::pow(p.L, 4) / p.EI;
  *rho = p.rI * omega * omega * p.L * p.L / p.EI;
  *sigma = p.EI / (p.kGA * p.L * p.L);
}

// omega at which alpha L reaches a given value (alpha grows with omega: bisection).
double OmegaForAlpha(const Props& p, double alpha) {
  auto alpha_of = [&](double w) {
    double q, r, s;
    Reduced(p, w, &q, &r, &s);
    return std::sqrt(timoshenko_detail::Spectrum(r, q * s, q).alpha2);
  };
  double lo = 0.0, hi = 1.0;
  while (alpha_of(hi) < alpha) hi *= 2.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (alpha_of(mid) < alpha ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

int NegativeEigenvalues(const Eigen::MatrixXd& K) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(K, Eigen::EigenvaluesOnly);
  return static_cast<int>((es.eigenvalues().array() < 0.0).count());
}

// Wittrick-Williams count of one member with some of its end freedoms free (the others fixed):
// J0 + negative eigenvalues of the free block of K.
int MemberCount(const Props& p, double omega, const std::vector<int>& free) {
  const Matrix4<double> K = TimoshenkoDynamicStiffness(p, omega);
  Eigen::MatrixXd Kf(free.size(), free.size());
  for (size_t i = 0; i < free.size(); ++i)
    for (size_t j = 0; j < free.size(); ++j) Kf(i, j) = K(free[i], free[j]);
  return TimoshenkoClampedEndCount(p, omega) + (free.empty() ? 0 : NegativeEigenvalues(Kf));
}

// The k-th root (1-based) of a non-decreasing root count, by bisection to full precision.
double KthRoot(const std::function<int(double)>& count, int k, double guess) {
  double lo = 0.0, hi = guess;
  while (count(hi) < k) lo = hi, hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 4e-16 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (count(mid) >= k ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// ---- finite elements (Friedman & Kosmatka 1993 interdependent interpolation: cubic w,
// quadratic psi, exact for the static homogeneous equations), integrated here by Gauss.
struct FeMatrices {
  Eigen::MatrixXd K, M;
};

FeMatrices AssembleFe(const Props& p, int elements) {
  const double l = p.L / elements, Phi = 12.0 * p.EI / (p.kGA * l * l), c = 1.0 / (1.0 + Phi);
  // Gauss-Legendre 5 points on [0, 1] (exact to degree 9).
  const double gx[5] = {0.046910077030668, 0.230765344947158, 0.5, 0.769234655052842,
                        0.953089922969332};
  const double gw[5] = {0.118463442528095, 0.239314335249683, 0.284444444444444, 0.239314335249683,
                        0.118463442528095};
  Eigen::Matrix4d ke = Eigen::Matrix4d::Zero(), me = Eigen::Matrix4d::Zero();
  for (int g = 0; g < 5; ++g) {
    const double x = gx[g], x2 = x * x, x3 = x2 * x;
    Eigen::Vector4d Nw, dNw, Np, dNp;  // dN: d/dxi
    Nw << c * (2 * x3 - 3 * x2 - Phi * x + 1 + Phi),
        c * l * (x3 - (2 + Phi / 2) * x2 + (1 + Phi / 2) * x), -c * (2 * x3 - 3 * x2 - Phi * x),
        c * l * (x3 - (1 - Phi / 2) * x2 - Phi / 2 * x);
    dNw << c * (6 * x2 - 6 * x - Phi), c * l * (3 * x2 - (4 + Phi) * x + 1 + Phi / 2),
        -c * (6 * x2 - 6 * x - Phi), c * l * (3 * x2 - (2 - Phi) * x - Phi / 2);
    Np << 6 * c / l * (x2 - x), c * (3 * x2 - (4 + Phi) * x + 1 + Phi), -6 * c / l * (x2 - x),
        c * (3 * x2 - (2 - Phi) * x);
    dNp << 6 * c / l * (2 * x - 1), c * (6 * x - (4 + Phi)), -6 * c / l * (2 * x - 1),
        c * (6 * x - (2 - Phi));
    const Eigen::Vector4d curvature = dNp / l, shear = dNw / l - Np;
    ke +=
        gw[g] * l * (p.EI * curvature * curvature.transpose() + p.kGA * shear * shear.transpose());
    me += gw[g] * l * (p.m * Nw * Nw.transpose() + p.rI * Np * Np.transpose());
  }
  const int n = 2 * (elements + 1);
  FeMatrices fe{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n)};
  for (int e = 0; e < elements; ++e) {
    fe.K.block<4, 4>(2 * e, 2 * e) += ke;
    fe.M.block<4, 4>(2 * e, 2 * e) += me;
  }
  return fe;
}

// FE natural frequencies (rad/s, ascending) with the freedoms `fixed` removed.
Eigen::VectorXd FeFrequencies(const Props& p, int elements, const std::vector<int>& fixed) {
  const FeMatrices fe = AssembleFe(p, elements);
  std::vector<int> keep;
  for (int i = 0; i < fe.K.rows(); ++i)
    if (std::find(fixed.begin(), fixed.end(), i) == fixed.end()) keep.push_back(i);
  const int n = static_cast<int>(keep.size());
  Eigen::MatrixXd K(n, n), M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) K(i, j) = fe.K(keep[i], keep[j]), M(i, j) = fe.M(keep[i], keep[j]);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M, Eigen::EigenvaluesOnly);
  return es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
}

std::vector<int> ClampedClampedFixed(int elements) {
  return {0, 1, 2 * elements, 2 * elements + 1};
}

// ---------------------------------------------------------------------------------------------

TEST(TimoshenkoBeam, StaticStiffnessIsTheClassicalMatrix) {
  for (double h : {0.02, 0.3, 1.5}) {
    const Props p = Rectangular(1.7, h);
    const double L = p.L, Phi = 12.0 * p.EI / (p.kGA * L * L), k = p.EI / ((1 + Phi) * L * L * L);
    Matrix4<double> K0;
    K0 << 12, 6 * L, -12, 6 * L,                              //
        6 * L, (4 + Phi) * L * L, -6 * L, (2 - Phi) * L * L,  //
        -12, -6 * L, 12, -6 * L,                              //
        6 * L, (2 - Phi) * L * L, -6 * L, (4 + Phi) * L * L;
    K0 *= k;
    const Matrix4<double> K = TimoshenkoDynamicStiffness(p, 0.0);
    EXPECT_LT((K - K0).cwiseAbs().maxCoeff(), 1e-14 * K0.cwiseAbs().maxCoeff()) << h;
  }
}

TEST(TimoshenkoBeam, StaticCantileverTipDeflection) {
  // Clamped at a, tip force P at b: w_b = P L^3 / (3 EI) + P L / kGA, psi_b = P L^2 / (2 EI).
  for (double h : {0.01, 0.2, 2.0}) {
    const Props p = Rectangular(1.3, h);
    const double P = 1e3;
    const Matrix4<double> K = TimoshenkoDynamicStiffness(p, 0.0);
    const Eigen::Vector2d d = K.block<2, 2>(2, 2).partialPivLu().solve(Eigen::Vector2d(P, 0.0));
    const double w = P * std::pow(p.L, 3) / (3 * p.EI) + P * p.L / p.kGA;
    EXPECT_NEAR(d(0), w, 1e-13 * w) << h;
    EXPECT_NEAR(d(1), P * p.L * p.L / (2 * p.EI), 1e-13 * P * p.L * p.L / (2 * p.EI)) << h;
    // The state along the member: M = P (L - x), Q = P, w from the two flexibilities.
    const Vector4<double> ends(0.0, 0.0, d(0), d(1));
    for (double x : {0.0, 0.3 * p.L, p.L}) {
      const Vector4<double> z = TimoshenkoStateAt(p, 0.0, ends, x);
      const double wx = P * x * x * (3 * p.L - x) / (6 * p.EI) + P * x / p.kGA;
      EXPECT_NEAR(z(0), wx, 1e-12 * w) << x;
      EXPECT_NEAR(z(2), P * (p.L - x), 1e-11 * P * p.L) << x;
      EXPECT_NEAR(z(3), P, 1e-11 * P) << x;
    }
  }
}

// Frequencies that put the member in each evaluation: series, closed below / at / above the
// cut-off, scaled (slender member, gamma L up to 1e3), high above the cut-off.
struct Case {
  Props p;
  double omega;
  const char* what;
  double step = kDefaultRelativeStep;  // central-difference step: << the period in omega
};
std::vector<Case> Cases() {
  std::vector<Case> c;
  const Props stubby = Rectangular(1.0, 0.25), slender = Rectangular(2.0, 0.002);
  const double wc = TimoshenkoCutoffFrequency(stubby);
  c.push_back({stubby, 0.3 * OmegaForAlpha(stubby, 2.0), "series"});
  c.push_back({stubby, OmegaForAlpha(stubby, 2.0) * 1.5, "closed below the cut-off"});
  c.push_back({stubby, 0.9 * wc, "just below the cut-off"});
  c.push_back({stubby, wc, "at the cut-off"});
  c.push_back({stubby, 1.1 * wc, "above the cut-off"});
  c.push_back({stubby, 7.3 * wc, "high above the cut-off", 1e-7});
  c.push_back({slender, OmegaForAlpha(slender, 12.0), "scaled, gamma L ~ 12"});
  c.push_back({slender, OmegaForAlpha(slender, 900.0), "scaled, gamma L ~ 900", 1e-7});
  Props no_rotary = slender;
  no_rotary.rI = 0.0;
  c.push_back(
      {no_rotary, OmegaForAlpha(no_rotary, 3000.0), "scaled, rI = 0, alpha L ~ 3000", 1e-7});
  return c;
}

TEST(TimoshenkoBeam, SymmetricAndFiniteInEveryRange) {
  for (const Case& c : Cases()) {
    const Matrix4<double> K = TimoshenkoDynamicStiffness(c.p, c.omega);
    EXPECT_TRUE(K.allFinite()) << c.what;
    EXPECT_EQ((K - K.transpose()).cwiseAbs().maxCoeff(), 0.0) << c.what;
  }
}

// exp(A) in long double: Taylor series of A / 2^s (norm <= 1/2, 30 terms) squared s times.
Eigen::Matrix4d ExpLongDouble(const Eigen::Matrix4d& A) {
  using M = Eigen::Matrix<long double, 4, 4>;
  M B = A.cast<long double>();
  int s = 0;
  const long double norm = B.cwiseAbs().rowwise().sum().maxCoeff();
  while (norm / std::ldexp(1.0L, s) > 0.5L) ++s;
  B /= std::ldexp(1.0L, s);
  M E = M::Identity(), term = M::Identity();
  for (int n = 1; n < 30; ++n) {
    term = term * B / static_cast<long double>(n);
    E += term;
  }
  for (int i = 0; i < s; ++i) E = E * E;
  return E.cast<double>();
}

TEST(TimoshenkoBeam, FieldMatrixIsTheMatrixExponential) {
  // exp(xi Ah) from the phi_j (series, closed through eps = 0, the scaled range's moderate end)
  // against a long-double scaling-and-squaring Taylor exponential.
  for (double sigma : {1e-4, 0.02, 0.4})
    for (double q : {0.0, 0.5, 30.0, 400.0, 5e3})
      for (double rho_over_q : {0.0, 0.01, 1.0 / (sigma * std::max(q, 1.0)), 0.3}) {
        const double rho = rho_over_q * q;
        for (double xi : {1.0, 0.37}) {
          Eigen::Matrix4d A;
          A << 0, 1, 0, -sigma, 0, 0, 1, 0, 0, -rho, 0, 1, q, 0, 0, 0;
          const Eigen::Matrix4d E = ExpLongDouble(A * xi);
          const Eigen::Matrix4d F = timoshenko_detail::ReducedFieldMatrix(q, rho, sigma, xi);
          EXPECT_LT((F - E).cwiseAbs().maxCoeff(), 1e-13 * E.cwiseAbs().maxCoeff())
              << "q " << q << " rho " << rho << " sigma " << sigma << " xi " << xi;
        }
      }
}

TEST(TimoshenkoBeam, ScaledAndFieldRoutesAgreeWhereBothAreExact) {
  // eps between 4 and 40: the scaled basis (used above 4) against the field-matrix route.
  const double sigma = 1e-3;
  for (double q : {100.0, 400.0, 2000.0}) {
    const double rho = 0.0;
    Matrix4<double> Db, Fb;
    timoshenko_detail::ScaledEndMatrices(q, rho, sigma, &Db, &Fb);
    const Matrix4<double> Ks = Fb * Db.inverse();
    const Matrix4<double> Kf = timoshenko_detail::StiffnessFromReducedField(
        timoshenko_detail::ReducedFieldMatrix(q, rho, sigma, 1.0));
    EXPECT_LT((Ks - Kf).cwiseAbs().maxCoeff(), 1e-10 * Kf.cwiseAbs().maxCoeff()) << q;
  }
}

TEST(TimoshenkoBeam, ContinuousAcrossTheSwitchesAndTheCutoff) {
  const Props p = Rectangular(1.0, 0.25);
  const double w_series = OmegaForAlpha(p, 2.0), wc = TimoshenkoCutoffFrequency(p);
  const Props slender = Rectangular(2.0, 0.002);
  // the closed/scaled switch: eps = 4
  auto eps_of = [&](double w) {
    double q, r, s;
    Reduced(slender, w, &q, &r, &s);
    return timoshenko_detail::Spectrum(r, q * s, q).eps;
  };
  double lo = 0.0, hi = OmegaForAlpha(slender, 5.0);
  for (int i = 0; i < 200; ++i) (eps_of(0.5 * (lo + hi)) < 4.0 ? lo : hi) = 0.5 * (lo + hi);
  const std::vector<std::pair<Props, double>> points = {{p, w_series}, {p, wc}, {slender, lo}};
  auto spectrum = [](const Props& pp, double w) {
    double q, r, s;
    Reduced(pp, w, &q, &r, &s);
    return timoshenko_detail::Spectrum(r, q * s, q);
  };
  // the points straddle the switches: alpha^2 = 4, eps = 0, eps = 4
  EXPECT_LT(spectrum(p, w_series * (1 - 1e-14)).alpha2, 4.0);
  EXPECT_GT(spectrum(p, w_series * (1 + 1e-14)).alpha2, 4.0);
  EXPECT_GT(spectrum(p, wc * (1 - 1e-14)).eps, 0.0);
  EXPECT_LT(spectrum(p, wc * (1 + 1e-14)).eps, 0.0);
  EXPECT_LT(spectrum(slender, lo * (1 - 1e-14)).eps, 4.0);
  EXPECT_GT(spectrum(slender, lo * (1 + 1e-14)).eps, 4.0);
  for (const auto& [pp, w] : points) {
    const Matrix4<double> a = TimoshenkoDynamicStiffness(pp, w * (1 - 1e-14));
    const Matrix4<double> b = TimoshenkoDynamicStiffness(pp, w * (1 + 1e-14));
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-11 * a.cwiseAbs().maxCoeff()) << w;
  }
}

TEST(TimoshenkoBeam, EulerLimit) {
  // kGA -> infinity, rI = 0: the Euler DynamicStiffness, in the series, closed and scaled ranges.
  for (double lambda : {0.7, 3.0, 17.0, 300.0}) {
    BeamProperties<double> e{1.3, 2.0e5, 0.9};
    const double omega = lambda * lambda * std::sqrt(e.EI / e.m) / (e.L * e.L);
    // sigma lambda^2 ~ 1e-14: the shear correction below the tolerance.
    const double kGA = e.EI / (e.L * e.L) * lambda * lambda * 1e14;
    const Props p{e.L, e.EI, kGA, e.m, 0.0};
    const Matrix4<double> K = TimoshenkoDynamicStiffness(p, omega);
    const Matrix4<double> Ke = DynamicStiffness(e, omega);
    EXPECT_LT((K - Ke).cwiseAbs().maxCoeff(), 1e-9 * Ke.cwiseAbs().maxCoeff()) << lambda;
  }
  // J0 equals the Euler count over 60 clamped-clamped roots.
  BeamProperties<double> e{1.0, 1.0, 1.0};
  const Props p{1.0, 1.0, 1e12, 1.0, 0.0};
  for (double lambda = 0.1; lambda < 190.0; lambda += 0.173) {
    const double omega = lambda * lambda;
    EXPECT_EQ(TimoshenkoClampedEndCount(p, omega), ClampedEndCount(e, omega)) << lambda;
  }
}

// Simply supported frequencies, closed form: with k = n pi / L, omega^2 = Omega solves
//   m rI Omega^2 - (m (EI k^2 + kGA) + rI kGA k^2) Omega + kGA EI k^4 = 0
// (w = sin kx, psi = cos kx in the two equations of motion), two roots per n, plus
// omega_c = sqrt(kGA / rI) (w = 0, psi = const).
std::vector<double> SimplySupportedClosedForm(const Props& p, int n_max) {
  std::vector<double> w;
  for (int n = 1; n <= n_max; ++n) {
    const double k = n * M_PI / p.L, k2 = k * k;
    const double B = p.m * (p.EI * k2 + p.kGA) + p.rI * p.kGA * k2;
    const double C = p.kGA * p.EI * k2 * k2, A = p.m * p.rI;
    const double s = std::sqrt(B * B - 4 * A * C);
    w.push_back(std::sqrt(2 * C / (B + s)));
    w.push_back(std::sqrt((B + s) / (2 * A)));
  }
  w.push_back(TimoshenkoCutoffFrequency(p));
  std::sort(w.begin(), w.end());
  return w;
}

TEST(TimoshenkoBeam, SimplySupportedBothSpectra) {
  // Roots of J0 + s{K_psi psi} (the member with w fixed at both ends) against the closed form:
  // both sequences, the cut-off mode and roots far above omega_c, to 1e-10.
  for (double h : {0.35, 0.1}) {
    const Props p = Rectangular(1.0, h);
    const std::vector<double> exact = SimplySupportedClosedForm(p, 60);
    const double wc = TimoshenkoCutoffFrequency(p);
    auto count = [&](double w) { return MemberCount(p, w, {1, 3}); };
    int above = 0, second = 0;
    const int roots = 40;
    for (int k = 1; k <= roots; ++k) {
      const double w = KthRoot(count, k, exact[0]);
      EXPECT_NEAR(w, exact[k - 1], 1e-10 * exact[k - 1]) << "h " << h << " root " << k;
      above += w > wc * (1 + 1e-9);
      second += std::abs(w - wc) < 1e-9 * wc;
    }
    EXPECT_EQ(second, 1);
    EXPECT_GE(above, h > 0.3 ? 15 : 2) << h;  // both spectra well above the cut-off
  }
}

// FE frequencies on two meshes (n and 2n elements) and their Richardson extrapolation for the
// observed O(h^2) error of the interdependent element with consistent mass.
struct FeSequence {
  Eigen::VectorXd coarse, fine, extrapolated;
};
FeSequence FeRichardson(const Props& p, int n, bool cantilever) {
  FeSequence s;
  s.coarse = FeFrequencies(p, n, cantilever ? std::vector<int>{0, 1} : ClampedClampedFixed(n));
  s.fine =
      FeFrequencies(p, 2 * n, cantilever ? std::vector<int>{0, 1} : ClampedClampedFixed(2 * n));
  const Eigen::Index k = s.coarse.size();
  s.extrapolated = (4.0 * s.fine.head(k) - s.coarse) / 3.0;
  return s;
}

TEST(TimoshenkoBeam, ClampedClampedAndCantileverAgainstFiniteElements) {
  // Exact roots (bisection on the W-W count) against FE with 200 and 400 elements: FE lies above
  // them (Rayleigh-Ritz), its error falls by 4.00 per halving of h, and the extrapolated FE
  // frequencies agree with the exact roots to 1e-6 (measured 3e-7 at root 16).
  const Props p = Rectangular(1.0, 0.2);
  double max_fe_error = 0.0, max_extrapolated_error = 0.0;
  for (int cantilever = 0; cantilever <= 1; ++cantilever) {
    const FeSequence fe = FeRichardson(p, 200, cantilever);
    auto count = [&](double w) {
      return cantilever ? MemberCount(p, w, {2, 3}) : TimoshenkoClampedEndCount(p, w);
    };
    const char* what = cantilever ? "cantilever" : "clamped-clamped";
    for (int k = 1; k <= 16; ++k) {
      const double w = KthRoot(count, k, fe.fine(0));
      const double e1 = fe.coarse(k - 1) - w, e2 = fe.fine(k - 1) - w;
      EXPECT_GT(e2, 0.0) << what << ": FE is an upper bound, root " << k;
      EXPECT_NEAR(e1 / e2, 4.0, 0.1) << what << ": h^2 convergence, root " << k;
      // The extrapolation removes all but 1 % of the FE error (the rest is O(h^4)), down to
      // the dense eigensolver's rounding of the lowest roots, eps ||K|| / omega_1^2 ~ 1e-9.
      EXPECT_LT(std::abs(fe.extrapolated(k - 1) - w), 0.01 * e2 + 1e-9 * w)
          << what << " root " << k << " FE error " << e2 / w;
      max_fe_error = std::max(max_fe_error, e2 / w);
      max_extrapolated_error =
          std::max(max_extrapolated_error, std::abs(fe.extrapolated(k - 1) - w) / w);
    }
  }
  std::printf("[ measured ] 400-element FE error <= %.2e, extrapolated <= %.2e (relative)\n",
              max_fe_error, max_extrapolated_error);
  EXPECT_LT(max_extrapolated_error, 1e-6);
}

TEST(TimoshenkoBeam, ClampedEndCountAgainstFiniteElementsOverSeveralCutoffCrossings) {
  // Stubby members up to 4 omega_c: the count of the extrapolated FE frequencies equals J0 at
  // every omega of a fine grid farther than 1e-6 omega from them.
  for (double h : {0.5, 0.25}) {
    const Props p = Rectangular(1.0, h);
    const Eigen::VectorXd fe = FeRichardson(p, 150, false).extrapolated;
    const double wc = TimoshenkoCutoffFrequency(p);
    int checked = 0;
    for (double w = 0.01 * wc; w < 4.0 * wc; w += 0.0037 * wc) {
      const double nearest = (fe.array() - w).abs().minCoeff();
      if (nearest < 1e-6 * w) continue;
      const int fe_count = static_cast<int>((fe.array() < w).count());
      EXPECT_EQ(TimoshenkoClampedEndCount(p, w), fe_count) << "h " << h << " omega / wc " << w / wc;
      ++checked;
    }
    EXPECT_GT(checked, 1000);
    EXPECT_GT((fe.array() < 4.0 * wc).count(), 8) << h;
  }
}

// Clamped-clamped determinant, an independent route: det of the 2x2 block of exp(Ah) that
// maps (M, V)(0) to (w, psi)(L), from Eigen's Pade matrix exponential of the reduced matrix
// (a positive multiple of the dimensional determinant).
double ClampedClampedDeterminantByExp(const Props& p, double omega) {
  double q, rho, sigma;
  Reduced(p, omega, &q, &rho, &sigma);
  Eigen::Matrix4d A;
  A << 0, 1, 0, -sigma, 0, 0, 1, 0, 0, -rho, 0, 1, q, 0, 0, 0;
  const Eigen::Matrix4d F = A.exp();
  return F.block<2, 2>(0, 2).determinant();
}

// Clamped-clamped determinant of a member below the cut-off written in the basis cos, sin,
// e^{-gamma x}, e^{-gamma (L - x)} of w, with psi from the transverse equation
// psi' = w'' + m omega^2 w / kGA (bounded at any gamma L: for slender members).
double ClampedClampedDeterminantBelowCutoff(const Props& p, double omega) {
  const double mu = p.m * omega * omega, R = p.rI * omega * omega;
  const double a = R / p.EI + mu / p.kGA, b = mu / p.EI * (1 - R / p.kGA);
  const double al2 = 0.5 * (a + std::sqrt(a * a + 4 * b)), al = std::sqrt(al2);
  const double ga = std::sqrt(b / al2), L = p.L, c = mu / p.kGA;
  Eigen::Matrix4d D;  // rows w(0), psi(0), w(L), psi(L)
  const double e = std::exp(-ga * L);
  D << 1, 0, 1, e,                                                      //
      0, -(c - al2) / al, -(ga * ga + c) / ga, (ga * ga + c) / ga * e,  //
      std::cos(al * L), std::sin(al * L), e, 1,                         //
      (c - al2) / al * std::sin(al * L), -(c - al2) / al * std::cos(al * L),
      -(ga * ga + c) / ga * e, (ga * ga + c) / ga;
  return D.determinant();
}

int SignChangesBelow(const std::vector<double>& grid, const std::vector<double>& values,
                     double omega) {
  int changes = 0;
  for (size_t i = 1; i < grid.size() && grid[i] < omega; ++i)
    changes += (values[i] > 0) != (values[i - 1] > 0);
  return changes;
}

TEST(TimoshenkoBeam, ClampedEndCountEqualsSignChangesOfTheDeterminant) {
  {  // stubby: through several cut-off crossings, by the matrix exponential
    const Props p = Rectangular(1.0, 0.4);
    const double wc = TimoshenkoCutoffFrequency(p);
    std::vector<double> grid, det;
    for (double w = 1e-3 * wc; w < 6.0 * wc; w += 2e-4 * wc) {
      grid.push_back(w);
      det.push_back(ClampedClampedDeterminantByExp(p, w));
    }
    int max_count = 0;
    for (size_t i = 5; i < grid.size(); i += 97) {
      const double w = grid[i] + 1e-4 * wc;  // between grid points
      const int j0 = TimoshenkoClampedEndCount(p, w);
      EXPECT_EQ(j0, SignChangesBelow(grid, det, w)) << "omega / wc " << w / wc;
      max_count = std::max(max_count, j0);
    }
    EXPECT_GE(max_count, 10);
  }
  {  // slender: the scaled range up to gamma L ~ 150, by the bounded basis
    const Props p = Rectangular(2.0, 0.01);
    const double w_max = OmegaForAlpha(p, 150.0);
    std::vector<double> grid, det;
    for (double w = 1e-4 * w_max; w < w_max; w += 2e-5 * w_max) {
      grid.push_back(w);
      det.push_back(ClampedClampedDeterminantBelowCutoff(p, w));
    }
    int max_count = 0;
    for (size_t i = 3; i < grid.size(); i += 113) {
      const double w = grid[i] + 1e-5 * w_max;
      const int j0 = TimoshenkoClampedEndCount(p, w);
      EXPECT_EQ(j0, SignChangesBelow(grid, det, w)) << "omega / w_max " << w / w_max;
      max_count = std::max(max_count, j0);
    }
    EXPECT_GE(max_count, 40);
  }
}

TEST(TimoshenkoBeam, ClampedEndCountAtVeryHighFrequencyStepsByOneAndFollowsTheAsymptote) {
  // Slender members below their cut-off, alpha L up to 3000 (scaled basis, gamma L up to 2000):
  // on a geometric grid finer than the root spacing (alpha L moves < pi / 4 per step), J0 never
  // decreases, steps by at most one, and ends within one of the one-branch asymptote
  // alpha L / pi - 1/2 (the gamma waves decay: no second branch below omega_c).
  for (double rI_scale : {1.0, 0.0}) {
    Props p = Rectangular(2.0, 0.002);
    p.rI *= rI_scale;
    const double w_max = OmegaForAlpha(p, 3000.0);
    ASSERT_LT(w_max, TimoshenkoCutoffFrequency(p));
    int previous = 0, steps = 0;
    for (double w = 1e-6 * w_max; w < w_max; w *= 1.0 + 2e-4) {
      const int j0 = TimoshenkoClampedEndCount(p, w);
      EXPECT_GE(j0, previous) << w;
      EXPECT_LE(j0, previous + 1) << w;
      previous = j0;
      ++steps;
    }
    EXPECT_NEAR(previous, 3000.0 / M_PI - 0.5, 1.0) << rI_scale;
    EXPECT_GT(steps, 60000);
  }
}

TEST(TimoshenkoBeam, ClampedEndCountIsUnambiguousAtTheCutoffAndSimplySupportedRoots) {
  // J0 does not jump at the simply supported frequencies (omega_c among them).
  const Props p = Rectangular(1.0, 0.3);
  for (double w : SimplySupportedClosedForm(p, 10)) {
    const int j = TimoshenkoClampedEndCount(p, w);
    EXPECT_EQ(TimoshenkoClampedEndCount(p, w * (1 - 1e-12)), j) << w;
    EXPECT_EQ(TimoshenkoClampedEndCount(p, w * (1 + 1e-12)), j) << w;
  }
}

// ---- derivatives

TEST(TimoshenkoBeam, DualMatchesCentralDifferencesInEveryRange) {
  for (const Case& c : Cases()) {
    Eigen::VectorXd x(6);
    x << c.omega, c.p.L, c.p.EI, c.p.kGA, c.p.m, c.p.rI;
    const int n = 6;
    TimoshenkoProperties<Dual> pd{MakeVariable(x(1), n, 1), MakeVariable(x(2), n, 2),
                                  MakeVariable(x(3), n, 3), MakeVariable(x(4), n, 4),
                                  MakeVariable(x(5), n, 5)};
    const Matrix4<Dual> Kd = TimoshenkoDynamicStiffness(pd, MakeVariable(x(0), n, 0));
    const Matrix4<double> K = TimoshenkoDynamicStiffness(c.p, c.omega);
    const double scale = K.cwiseAbs().maxCoeff();
    for (int i = 0; i < 4; ++i)
      for (int j = i; j < 4; ++j) {
        auto f = [&](const Eigen::VectorXd& y) {
          const Props p{y(1), y(2), y(3), y(4), y(5)};
          return TimoshenkoDynamicStiffness(p, y(0))(i, j);
        };
        EXPECT_EQ(Kd(i, j).value(), K(i, j));
        // In the unit parameters u = y / x: every component is x_k dK/dx_k, of the scale of K.
        // rI = 0 has no central difference (rI < 0 is invalid): that direction is left out.
        Eigen::VectorXd analytic = Kd(i, j).derivatives().cwiseProduct(x);
        if (c.p.rI == 0.0) analytic(5) = 0.0;
        auto g = [&](const Eigen::VectorXd& u) { return f(u.cwiseProduct(x)); };
        const GradientCheck check =
            CheckGradient(g, Eigen::VectorXd::Ones(6), analytic, 1e-6, 1e-7 * scale, c.step);
        EXPECT_TRUE(check.ok) << c.what << " K(" << i << "," << j << ")\n" << check.report;
      }
  }
}

TEST(TimoshenkoBeam, DualAtZeroFrequencyIsTheStaticDerivative) {
  // d K / d omega = 0 at omega = 0; d K / d kGA from the classical matrix.
  const Props p = Rectangular(1.0, 0.3);
  const int n = 2;
  TimoshenkoProperties<Dual> pd{MakeConstant(p.L, n), MakeConstant(p.EI, n),
                                MakeVariable(p.kGA, n, 1), MakeConstant(p.m, n),
                                MakeConstant(p.rI, n)};
  const Matrix4<Dual> K = TimoshenkoDynamicStiffness(pd, MakeVariable(0.0, n, 0));
  const double L = p.L, Phi = 12 * p.EI / (p.kGA * L * L), dPhi = -Phi / p.kGA;
  // K(0,0) = 12 EI / ((1 + Phi) L^3)
  const double d00 = -12 * p.EI / (L * L * L) * dPhi / ((1 + Phi) * (1 + Phi));
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_EQ(K(i, j).derivatives()(0), 0.0);
  EXPECT_NEAR(K(0, 0).derivatives()(1), d00, 1e-13 * std::abs(d00));
}

TEST(TimoshenkoBeam, StateSatisfiesTheEquationsAndTheEnds) {
  // With x a Dual, z' is exact: w' = psi + Q / kGA, psi' = M / EI, M' = -Q - rI w^2 psi,
  // Q' = -m w^2 w. At the ends: (w, psi) = d and (-Q(0), -M(0), Q(L), M(L)) = K d.
  for (const Case& c : Cases()) {
    const Props& p = c.p;
    const Vector4<double> d(0.3, -1.2 / p.L, -0.7, 0.4 / p.L);
    const Matrix4<double> K = TimoshenkoDynamicStiffness(p, c.omega);
    const Vector4<double> f = K * d;
    const Vector4<double> za = TimoshenkoStateAt(p, c.omega, d, 0.0);
    const Vector4<double> zb = TimoshenkoStateAt(p, c.omega, d, p.L);
    const double fs = f.cwiseAbs().maxCoeff();
    EXPECT_NEAR(za(0), d(0), 1e-10) << c.what;
    EXPECT_NEAR(za(1), d(1), 1e-10 * std::abs(d(1))) << c.what;
    EXPECT_NEAR(zb(0), d(2), 1e-10) << c.what;
    EXPECT_NEAR(zb(1), d(3), 1e-10 * std::abs(d(3))) << c.what;
    EXPECT_NEAR(-za(3), f(0), 1e-9 * fs) << c.what;
    EXPECT_NEAR(-za(2) / p.L, f(1) / p.L, 1e-9 * fs) << c.what;
    EXPECT_NEAR(zb(3), f(2), 1e-9 * fs) << c.what;
    EXPECT_NEAR(zb(2) / p.L, f(3) / p.L, 1e-9 * fs) << c.what;
    const double w2 = c.omega * c.omega;
    for (double xi : {0.13, 0.5, 0.91}) {
      TimoshenkoProperties<Dual> pd{MakeConstant(p.L, 1), MakeConstant(p.EI, 1),
                                    MakeConstant(p.kGA, 1), MakeConstant(p.m, 1),
                                    MakeConstant(p.rI, 1)};
      Vector4<Dual> dd;
      for (int i = 0; i < 4; ++i) dd(i) = MakeConstant(d(i), 1);
      const Vector4<Dual> z =
          TimoshenkoStateAt(pd, MakeConstant(c.omega, 1), dd, MakeVariable(xi * p.L, 1, 0));
      const double w = z(0).value(), psi = z(1).value(), M = z(2).value(), Q = z(3).value();
      // Residuals relative to the size of each derivative's terms.
      const double r1 = z(0).derivatives()(0) - (psi + Q / p.kGA);
      const double r2 = z(1).derivatives()(0) - M / p.EI;
      const double r3 = z(2).derivatives()(0) - (-Q - p.rI * w2 * psi);
      const double r4 = z(3).derivatives()(0) - (-p.m * w2 * w);
      EXPECT_LT(std::abs(r1), 1e-9 * (std::abs(psi) + std::abs(Q / p.kGA) + fs / p.kGA))
          << c.what << " xi " << xi;
      EXPECT_LT(std::abs(r2), 1e-9 * (fs / p.EI + std::abs(M / p.EI))) << c.what << " xi " << xi;
      EXPECT_LT(std::abs(r3), 1e-9 * (std::abs(Q) + p.rI * w2 * std::abs(psi) + fs))
          << c.what << " xi " << xi;
      EXPECT_LT(std::abs(r4), 1e-9 * (p.m * w2 * std::abs(w) + fs / p.L)) << c.what << " xi " << xi;
    }
  }
}

TEST(TimoshenkoBeam, StateDualMatchesCentralDifferences) {
  // d (w, psi, M, Q)(x) / d (omega, L, EI, kGA, m, rI, x) at fixed end displacements.
  for (const Case& c : Cases()) {
    if (c.p.rI == 0.0) continue;
    Eigen::VectorXd y(7);
    y << c.omega, c.p.L, c.p.EI, c.p.kGA, c.p.m, c.p.rI, 0.37 * c.p.L;
    const Vector4<double> d(0.3, -1.2 / c.p.L, -0.7, 0.4 / c.p.L);
    const int n = 7;
    TimoshenkoProperties<Dual> pd{MakeVariable(y(1), n, 1), MakeVariable(y(2), n, 2),
                                  MakeVariable(y(3), n, 3), MakeVariable(y(4), n, 4),
                                  MakeVariable(y(5), n, 5)};
    Vector4<Dual> dd;
    for (int i = 0; i < 4; ++i) dd(i) = MakeConstant(d(i), n);
    const Vector4<Dual> z =
        TimoshenkoStateAt(pd, MakeVariable(y(0), n, 0), dd, MakeVariable(y(6), n, 6));
    for (int i = 0; i < 4; ++i) {
      auto f = [&](const Eigen::VectorXd& u) {
        const Eigen::VectorXd v = u.cwiseProduct(y);
        const Props p{v(1), v(2), v(3), v(4), v(5)};
        return TimoshenkoStateAt(p, v(0), d, v(6))(i);
      };
      const double scale = std::abs(z(i).value()) + 1e-3 * (i < 2 ? 1.0 : 0.0);
      const GradientCheck check = CheckGradient(
          f, Eigen::VectorXd::Ones(7), z(i).derivatives().cwiseProduct(y), 1e-6,
          1e-7 * std::max(scale, (z(i).derivatives().cwiseProduct(y)).cwiseAbs().maxCoeff()),
          c.step);
      EXPECT_TRUE(check.ok) << c.what << " state " << i << "\n" << check.report;
    }
  }
}

TEST(TimoshenkoBeam, BadInputThrows) {
  const Props p = Rectangular(1.0, 0.1);
  Props bad = p;
  bad.kGA = 0.0;
  EXPECT_THROW(TimoshenkoDynamicStiffness(bad, 1.0), std::invalid_argument);
  bad = p;
  bad.rI = -1.0;
  EXPECT_THROW(TimoshenkoClampedEndCount(bad, 1.0), std::invalid_argument);
  bad = p;
  bad.L = std::nan("");
  EXPECT_THROW(TimoshenkoDynamicStiffness(bad, 1.0), std::invalid_argument);
  EXPECT_THROW(TimoshenkoDynamicStiffness(p, -1.0), std::invalid_argument);
  EXPECT_THROW(TimoshenkoStateAt(p, 1.0, Vector4<double>::Zero().eval(), 2.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace holzer
