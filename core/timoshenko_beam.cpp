// The Timoshenko member (core/timoshenko_beam.hpp) on double, instantiated once (Dual's in
// core/timoshenko_beam_dual.cpp), and its Wittrick-Williams member count.
#include "core/timoshenko_beam.hpp"

namespace holzer {

HOLZER_INSTANTIATE(HOLZER_TIMOSHENKO_BEAM_INSTANCES, double)

namespace timoshenko_detail {
namespace {

/// Sign (+1 / -1) of the clamped-end determinants of the half member [0, L/2] clamped at 0
/// (own derivation): den_anti = det [F_wM F_wV; F_MM F_MV], its zeros the antisymmetric
/// clamped-clamped frequencies (pinned at L/2), and den_sym = det [F_psiM F_psiV; F_VM F_VV],
/// the symmetric ones (sliding at L/2), F the field matrix over L/2. Both are entire in
/// omega^2 and equal xi^3/3 + sigma xi, xi > 0 at omega = 0 (positive). In the scaled regime
/// the 4x4 boundary matrix C of the scaled basis gives den = det C / (det Ph det W(0)), with
/// det Ph = -q (the potential map) and the Wronskian det W(0) = e^-gamma 2 alpha gamma
/// (alpha^2 + gamma^2)^2 > 0, so sgn den = -sgn det C.
void HalfMemberSigns(double q, double rho, double sigma, int* sign_anti, int* sign_sym) {
  const SpectrumValues v = Spectrum(rho, q * sigma, q);
  auto sgn = [](double d) { return d >= 0.0 ? 1 : -1; };
  if (v.alpha2 <= kSeriesAlpha2 || v.eps <= kScaledEps) {
    const Matrix4<double> F = ReducedFieldMatrix(q, rho, sigma, 1.0);
    *sign_anti = sgn(F(0, 2) * F(2, 3) - F(0, 3) * F(2, 2));
    *sign_sym = sgn(F(1, 2) * F(3, 3) - F(1, 3) * F(3, 2));
    return;
  }
  double alpha, gamma;
  ScaledWavenumbers(q, rho, sigma, &alpha, &gamma);
  const Matrix4<double> Z0 = ScaledBasisState(q, sigma, alpha, gamma, 0.0);
  const Matrix4<double> Z1 = ScaledBasisState(q, sigma, alpha, gamma, 1.0);
  auto det = [](Matrix4<double> C) {
    for (int i = 0; i < 4; ++i) C.row(i) /= C.row(i).cwiseAbs().maxCoeff();
    return C.partialPivLu().determinant();
  };
  Matrix4<double> C;
  C << Z0.row(0), Z0.row(1), Z1.row(0), Z1.row(2);
  *sign_anti = -sgn(det(C));
  C << Z0.row(0), Z0.row(1), Z1.row(1), Z1.row(3);
  *sign_sym = -sgn(det(C));
}

}  // namespace
}  // namespace timoshenko_detail

int TimoshenkoClampedEndCount(const TimoshenkoProperties<double>& p, double omega) {
  using namespace timoshenko_detail;
  CheckProperties(p, omega, "TimoshenkoClampedEndCount");
  if (omega == 0.0) return 0;
  const double w2 = omega * omega, L2 = p.L * p.L;
  const double q = p.m * w2 * L2 * L2 / p.EI, rho = p.rI * w2 * L2 / p.EI;
  const double sigma = p.EI / (p.kGA * L2);
  const SpectrumValues v = Spectrum(rho, q * sigma, q);
  const double alpha = std::sqrt(v.alpha2);
  int n_sym = CountMultiplesOfPiBelow(alpha, 1);
  int n_anti = CountMultiplesOfPiBelow(alpha, 2);
  const bool above_cutoff = rho * sigma > 1.0;  // b < 0
  if (above_cutoff) {
    // sqrt(-eps), -eps = a - alpha^2
    const double gamma = std::sqrt(std::max(0.0, rho + q * sigma - v.alpha2));
    n_sym += CountMultiplesOfPiBelow(gamma, 1);
    n_anti += CountMultiplesOfPiBelow(gamma, 2) + 1;
  }
  // Half member: L/2 scales q by 1/16, rho by 1/4, sigma by 4.
  int s_anti, s_sym;
  HalfMemberSigns(q / 16.0, rho / 4.0, 4.0 * sigma, &s_anti, &s_sym);
  auto class_count = [](int n, int sign) {
    const int parity = n % 2 == 0 ? 1 : -1;
    return n - (1 - parity * sign) / 2;
  };
  return class_count(n_sym, s_sym) + class_count(n_anti, s_anti);
}

}  // namespace holzer
