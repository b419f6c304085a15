// Closed-form frequency parameters of the uniform Euler-Bernoulli beam (x = beta L, omega =
// x^2 sqrt(EI / (m L^4))), in long double, for the tests of every engine.
#pragma once

#include <cmath>

namespace holzer {
namespace test {

inline constexpr long double kPiLong = 3.141592653589793238462643383279502884L;

/// n-th root of cos x cosh x = -1 (cantilever) by Newton on cos x + sech x from the
/// asymptote (2n - 1) pi / 2.
inline long double CantileverRoot(int n) {
  long double x = (2 * n - 1) * kPiLong / 2;
  for (int it = 0; it < 60; ++it) {
    const long double f = std::cos(x) + 1 / std::cosh(x);
    const long double df = -std::sin(x) - std::tanh(x) / std::cosh(x);
    x -= f / df;
  }
  return x;
}

/// n-th root of cos x cosh x = 1 (clamped-clamped, free-free elastic) by Newton on
/// cos x - sech x from the asymptote (2n + 1) pi / 2.
inline long double ClampedClampedRoot(int n) {
  long double x = (2 * n + 1) * kPiLong / 2;
  for (int it = 0; it < 60; ++it) {
    const long double f = std::cos(x) - 1 / std::cosh(x);
    const long double df = -std::sin(x) + std::tanh(x) / std::cosh(x);
    x -= f / df;
  }
  return x;
}

}  // namespace test
}  // namespace holzer
