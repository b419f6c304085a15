// Shared helpers of the foundation tests: scalar seeding for typed tests and a Gauss-Legendre
// quadrature on panels.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <functional>

#include "ad/scalars.hpp"
#include "core/quadrature.hpp"

namespace holzer {
namespace test {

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
