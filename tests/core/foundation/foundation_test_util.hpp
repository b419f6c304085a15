// Shared helpers of the foundation tests: scalar seeding for typed tests and a Gauss-Legendre
// quadrature on panels.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <functional>

#include "core/quadrature.hpp"
#include "core/scalars.hpp"

namespace holzer {
namespace test {

/// The rail and ballast of the foundation tests (seed 002): EI of a UIC60 rail [N m^2], the
/// foundation modulus k [N/m^2] and a wheel load P [N].
inline constexpr double kEI = 6.4e6, kK = 4e7, kP = 1e5;

/// Tolerances shared by the foundation tests.
inline constexpr double kDualVsDouble = 1e-14;  // value of a Dual against the double evaluation
inline constexpr double kGradient = 1e-7;       // AD against central differences, relative
inline constexpr double kFiniteDifferenceOde = 1e-7;  // slope, M, V, ODE by central FD
inline constexpr double kEquilibrium = 1e-10;  // quadrature of the foundation reaction, relative

/// Number of derivative directions every Dual of a typed test carries.
inline constexpr int kDirections = 5;

/// Input number k of a typed test: a plain double, or a Dual seeded in direction k of
/// kDirections (every input of one expression carries the same derivative length).
template <class T>
T Input(double v, int k);
template <>
inline double Input<double>(double v, int) {
  return v;
}
template <>
inline Dual Input<Dual>(double v, int k) {
  return MakeVariable(v, kDirections, k);
}

/// A constant input of a typed test (zero derivatives of length kDirections).
template <class T>
T Constant(double v);
template <>
inline double Constant<double>(double v) {
  return v;
}
template <>
inline Dual Constant<Dual>(double v) {
  return MakeConstant(v, kDirections);
}

/// Integral of f over [a, b] by 10-point Gauss-Legendre on n equal panels.
inline double Integrate(const std::function<double(double)>& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double c = a + (i + 0.5) * h;
    for (int j = 0; j < kGaussPoints; ++j) sum += kGaussW[j] * f(c + 0.5 * h * kGaussX[j]);
  }
  return 0.5 * h * sum;
}

using Scalars = ::testing::Types<double, Dual>;

}  // namespace test
}  // namespace holzer
