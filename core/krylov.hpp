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

#include "ad/scalars.hpp"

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

/// Reduced Krylov functions at x = q^(1/4) (q >= 0). Closed forms above kKrylovSeriesLimit
/// overflow near x = 710: use the exponentially scaled beam matrices for large arguments.
template <class T>
Krylov<T> KrylovFunctions(const T& q) {
  using std::cos;
  using std::cosh;
  using std::sin;
  using std::sinh;
  using std::sqrt;
  Krylov<T> k;
  if (Value(q) <= kKrylovSeriesLimitQ) {
    k.S = detail::KrylovSeries(q, 0);
    k.Tr = detail::KrylovSeries(q, 1);
    k.Ur = detail::KrylovSeries(q, 2);
    k.Vr = detail::KrylovSeries(q, 3);
    k.Dr = detail::KrylovSeries(q, 4);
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
