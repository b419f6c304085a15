// Krylov functions of the Euler-Bernoulli beam, scalar-generic, in the variable q = (beta L)^4.
//
// Seed 000 eq. (2.4) writes the bending solution in sin, cos, sinh, cosh; seed 002 eq. (10)
// uses the equivalent Krylov basis
//   S(x) = (cosh x + cos x)/2,  T(x) = (sinh x + sin x)/2,
//   U(x) = (cosh x - cos x)/2,  V(x) = (sinh x - sin x)/2,
// with S' = V, T' = S, U' = T, V' = U and S(0) = 1, T(0) = U(0) = V(0) = 0.
// They are carried here reduced by their leading power so that every quantity is an entire
// function of q = x^4 (no fractional power of q, hence smooth derivatives at omega = 0):
//   S = sum q^k/(4k)!,  Tr = T/x = sum q^k/(4k+1)!,  Ur = U/x^2 = sum q^k/(4k+2)!,
//   Vr = V/x^3 = sum q^k/(4k+3)!,
//   Dr = (1 - cos x cosh x)/x^4 = -sum_{k>=1} (-4)^k q^(k-1)/(4k)!.
// Below x = kKrylovSeriesLimit the series are summed (no cancellation in U, V, 1 - cos cosh);
// above, the closed forms are used.
#pragma once

#include <cmath>
#include <complex>

#include "core/scalars.hpp"

namespace holzer {

/// beta L below which Krylov functions and the beam matrices are summed as series in q.
inline constexpr double kKrylovSeriesLimit = 1.5;
/// The same limit on q = (beta L)^4.
inline constexpr double kKrylovSeriesLimitQ =
    kKrylovSeriesLimit * kKrylovSeriesLimit * kKrylovSeriesLimit * kKrylovSeriesLimit;

/// Reduced Krylov functions at one argument (see file comment).
template <class T>
struct Krylov {
  T S, Tr, Ur, Vr;  ///< S, T/x, U/x^2, V/x^3
  T Dr;             ///< (1 - cos x cosh x) / x^4
};

namespace detail {
inline constexpr int kSeriesTerms = 11;  // last term q^10/40! < 1e-40 relative for q <= 5.1

/// Series coefficients: row r < 4 holds 1/(4k + r)!, row 4 holds -(-4)^(k+1)/(4k + 4)!.
struct KrylovCoefficients {
  double c[5][kSeriesTerms];
  constexpr KrylovCoefficients() : c{} {
    for (int r = 0; r < 5; ++r) {
      for (int k = 0; k < kSeriesTerms; ++k) {
        const int n = r < 4 ? 4 * k + r : 4 * k + 4;
        double f = 1.0;
        for (int i = 2; i <= n; ++i) f /= i;
        if (r == 4) {
          double p = 1.0;
          for (int i = 0; i <= k; ++i) p *= -4.0;
          f *= -p;
        }
        c[r][k] = f;
      }
    }
  }
};
inline constexpr KrylovCoefficients kKrylovCoefficients{};

/// Horner sum of row r of kKrylovCoefficients in q.
template <class T>
T KrylovSeries(const T& q, int r) {
  const double* c = kKrylovCoefficients.c[r];
  T sum(c[kSeriesTerms - 1]);
  for (int k = kSeriesTerms - 2; k >= 0; --k) sum = sum * q + c[k];
  return sum;
}
}  // namespace detail

/// A value v of a function of q with derivative dv_dq, on the scalar of q: v + dv_dq (q - q0)
/// carries q's derivatives (for double it is v).
template <class T>
T ChainInQ(double v, double dv_dq, const T& q) {
  return T(v) + dv_dq * (q - T(Value(q)));
}

/// Reduced Krylov functions below the foundation cut-off for large |q| (q < 0): with
/// q = -4 mu^4, x = mu (1 + i) is a fourth root of q and the functions are real. Every value
/// is multiplied by e^-mu (Dr by e^-2mu), so they stay bounded for any mu; `scale` = e^-mu.
/// Derivatives in q follow from S' = V, T' = S, U' = T, V' = U in x and x^4 = q:
///   dS/dq = Vr / 4, dTr/dq = (S - Tr) / 4q, dUr/dq = (Tr - 2 Ur) / 4q,
///   dVr/dq = (Ur - 3 Vr) / 4q, d(delta)/dq = (Ur Tr - S Vr) / 2 with delta = q Dr,
/// and d(e^-mu)/dq = -e^-mu mu / 4q.
template <class T>
Krylov<T> ScaledKrylovBelowCutoff(const T& q, T* scale) {
  using std::exp;
  using std::sqrt;
  const double qv = Value(q);
  const double mu = std::sqrt(std::sqrt(-qv / 4.0));
  const std::complex<double> x(mu, mu), i(0.0, 1.0);
  const std::complex<double> e_iu = std::exp(i * mu), e_miu = std::exp(-i * mu);
  const double e2 = std::exp(-2.0 * mu);
  // e^-mu cosh x, e^-mu sinh x, e^-mu cos x, e^-mu sin x
  const std::complex<double> ch = 0.5 * (e_iu + e2 * e_miu), sh = 0.5 * (e_iu - e2 * e_miu);
  const std::complex<double> c = 0.5 * (e2 * e_iu + e_miu), sn = (e2 * e_iu - e_miu) / (2.0 * i);
  const double S = (0.5 * (ch + c)).real();
  const double Tr = (0.5 * (sh + sn) / x).real();
  const double Ur = (0.5 * (ch - c) / (x * x)).real();
  const double Vr = (0.5 * (sh - sn) / (x * x * x)).real();
  // delta e^-2mu = e^-2mu - (S^2 - q Ur^2) e^-2mu with the scaled S, Ur.
  const double delta = e2 - (S * S - qv * Ur * Ur);
  const double d_mu = mu / (4.0 * qv);  // d mu / dq
  Krylov<T> k;
  k.S = ChainInQ(S, Vr / 4.0 - S * d_mu, q);
  k.Tr = ChainInQ(Tr, (S - Tr) / (4.0 * qv) - Tr * d_mu, q);
  k.Ur = ChainInQ(Ur, (Tr - 2.0 * Ur) / (4.0 * qv) - Ur * d_mu, q);
  k.Vr = ChainInQ(Vr, (Ur - 3.0 * Vr) / (4.0 * qv) - Vr * d_mu, q);
  const double d_delta = 0.5 * (Ur * Tr - S * Vr) - 2.0 * delta * d_mu;
  k.Dr = ChainInQ(delta / qv, (d_delta - delta / qv) / qv, q);
  *scale = ChainInQ(std::exp(-mu), -std::exp(-mu) * d_mu, q);
  return k;
}

/// Reduced Krylov functions at x = q^(1/4), any real q (q < 0: below a foundation's cut-off
/// frequency, x complex). Closed forms beyond kKrylovSeriesLimit grow like cosh and overflow
/// near |x| = 710: the beam matrices use scaled forms there.
template <class T>
Krylov<T> KrylovFunctions(const T& q) {
  using std::cos;
  using std::cosh;
  using std::sin;
  using std::sinh;
  using std::sqrt;
  Krylov<T> k;
  if (std::abs(Value(q)) <= kKrylovSeriesLimitQ) {
    k.S = detail::KrylovSeries(q, 0);
    k.Tr = detail::KrylovSeries(q, 1);
    k.Ur = detail::KrylovSeries(q, 2);
    k.Vr = detail::KrylovSeries(q, 3);
    k.Dr = detail::KrylovSeries(q, 4);
    return k;
  }
  if (Value(q) < 0.0) {
    T scale;
    k = ScaledKrylovBelowCutoff(q, &scale);
    const T grow = 1.0 / scale;
    k.S = k.S * grow, k.Tr = k.Tr * grow, k.Ur = k.Ur * grow, k.Vr = k.Vr * grow;
    k.Dr = k.Dr * grow * grow;
    return k;
  }
  const T x = sqrt(sqrt(q));
  const T c = cos(x), s = sin(x), ch = cosh(x), sh = sinh(x);
  k.S = (ch + c) * 0.5;
  k.Tr = (sh + s) / (2.0 * x);
  k.Ur = (ch - c) / (2.0 * x * x);
  k.Vr = (sh - s) / (2.0 * q / x);
  k.Dr = (1.0 - c * ch) / q;
  return k;
}

}  // namespace holzer
