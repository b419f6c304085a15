// Semi-infinite Euler-Bernoulli members on a Winkler foundation ("tails", seed 002 eqs. 18-21):
// the end dynamic stiffness on (w, theta) of the node they hang from, and the field along them.
//
// Derivation (own; the seed's printed eqs. 18-21 are only the static decaying pair). A tail of
// bending stiffness EI, mass per length m and foundation modulus k leaves its node at x0 in the
// direction d = +1 (it occupies x = x0 + s, s >= 0) or d = -1 (x = x0 - s). In its own
// coordinate s, harmonic motion at omega obeys EI W'''' - (m omega^2 - k) W = 0, so
// W = c1 e^(r1 s) + c2 e^(r2 s) with r^4 = b4 = (m omega^2 - k) / EI and the two roots kept by
// the condition at infinity:
//   below the cut-off (b4 < 0, static included): decay, r = beta (-1 +- i),
//     beta^4 = (k - m omega^2) / (4 EI);                                               (1)
//   above it (b4 > 0): one decaying and one outgoing wave (radiation condition for time
//     factor e^(i omega t): e^(i (omega t - kappa s)) travels away from the node),
//     r1 = -kappa, r2 = -i kappa, kappa^4 = b4.                                       (2)
// With sigma = r1 + r2, p = r1 r2 (sigma^2 = 2 p in both cases) and W0 = W(0), W0' = W'(0):
//   c1 = (r2 W0 - W0') / (r2 - r1), c2 = (W0' - r1 W0) / (r2 - r1),
//   EI W'''(0) = EI (-p sigma W0 + p W0'),  -EI W''(0) = EI (p W0 - sigma W0').          (3)
// For d = +1 the node is the member start of core/euler_beam.hpp (end forces (V(0), -M(0))),
// theta = W', so K = EI [[-p sigma, p], [p, -sigma]]; for d = -1 the node is a member end
// (end forces (-V, M)), theta = -W', w''' = -W''', so the off-diagonal terms change sign:
//   K_d = EI [[-p sigma, d p], [d p, -sigma]].                                           (4)
// Below the cut-off -p sigma = 4 beta^3, p = 2 beta^2, -sigma = 2 beta (real, symmetric,
// positive definite); above it K_d = EI [[kappa^3 (i - 1), d i kappa^2],
// [d i kappa^2, kappa (1 + i)]]: the positive imaginary parts are the radiation damping.
// The foundation's share on the tail, int_0^inf k W ds = -k (c1 / r1 + c2 / r2)
//   = k (W0' - sigma W0) / p,  below the cut-off k (W0' + 2 beta W0) / (2 beta^2).       (5)
// Every function is templated on T (double or Dual) on the real branch (1); the complex
// branch (2) is double only (std::complex<double>), except TailStiffnessParts: the real and
// imaginary parts of (4) on T, so that Duals differentiate the radiating stiffness too:
//   Re K_d = EI [[-kappa^3, 0], [0, kappa]],  Im K_d = EI [[kappa^3, d kappa^2],
//   [d kappa^2, kappa]],  kappa = b4^(1/4).                                             (6)
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/euler_beam.hpp"
#include "core/scalars.hpp"

namespace holzer {

/// A semi-infinite member attached at `node`: direction +1 extends to x -> +inf, -1 to
/// x -> -inf; bending stiffness EI, mass per length m, Winkler modulus k (parameters NAME.EI,
/// NAME.m, NAME.k).
template <class T>
struct Tail {
  std::string name;
  int node = -1;
  int direction = 1;
  T EI = T(1.0);
  T m = T(1.0);
  T k = T(0.0);
};

template <class T>
using TailMatrix = Eigen::Matrix<T, 2, 2>;
using TailMatrixC = Eigen::Matrix<std::complex<double>, 2, 2>;
using Vector4C = Eigen::Matrix<std::complex<double>, 4, 1>;

/// b4 = (m omega^2 - k) / EI: < 0 below the tail's cut-off sqrt(k / m) (decay), > 0 above.
template <class T>
T TailB4(const Tail<T>& tail, const T& omega) {
  return (tail.m * omega * omega - tail.k) / tail.EI;
}

/// True when omega lies strictly above the tail's cut-off (the response is complex there).
inline bool TailRadiates(const Tail<double>& tail, double omega) {
  return TailB4(tail, omega) > 0.0;
}

/// beta = ((k - m omega^2) / (4 EI))^(1/4) of eq. (1); throws std::invalid_argument above the
/// cut-off. (At the cut-off beta = 0 and its derivative is infinite.)
template <class T>
T TailBeta(const Tail<T>& tail, const T& omega) {
  using std::sqrt;
  const T b4 = TailB4(tail, omega);
  if (Value(b4) > 0.0)
    throw std::invalid_argument("tail " + tail.name +
                                ": omega above the cut-off sqrt(k / m): the end stiffness is "
                                "complex (use TailStiffnessComplex)");
  return sqrt(sqrt(-0.25 * b4));
}

/// End dynamic stiffness of the tail on (w, theta) of its node, eq. (4) below the cut-off
/// (static included): EI [[4 beta^3, d 2 beta^2], [d 2 beta^2, 2 beta]], d = direction.
template <class T>
TailMatrix<T> TailStiffness(const Tail<T>& tail, const T& omega) {
  const T beta = TailBeta(tail, omega);
  const T b2 = beta * beta;
  const double d = tail.direction;
  TailMatrix<T> K;
  K << 4.0 * tail.EI * b2 * beta, d * 2.0 * tail.EI * b2,  //
      d * 2.0 * tail.EI * b2, 2.0 * tail.EI * beta;
  return K;
}

/// The two roots (r1, r2) kept by the condition at infinity, eqs. (1), (2).
inline std::pair<std::complex<double>, std::complex<double>> TailRoots(const Tail<double>& tail,
                                                                       double omega) {
  const double b4 = TailB4(tail, omega);
  if (b4 > 0.0) {
    const double kappa = std::sqrt(std::sqrt(b4));
    return {std::complex<double>(-kappa, 0.0), std::complex<double>(0.0, -kappa)};
  }
  const double beta = std::sqrt(std::sqrt(-0.25 * b4));
  return {std::complex<double>(-beta, beta), std::complex<double>(-beta, -beta)};
}

/// End dynamic stiffness in any regime, eq. (4) with the roots of TailRoots (complex above
/// the cut-off; equal to TailStiffness below it).
inline TailMatrixC TailStiffnessComplex(const Tail<double>& tail, double omega) {
  const auto [r1, r2] = TailRoots(tail, omega);
  const std::complex<double> sigma = r1 + r2, p = r1 * r2;
  const double d = tail.direction;
  TailMatrixC K;
  K << -p * sigma, d * p, d * p, -sigma;
  return tail.EI * K;
}

/// Real and imaginary parts (re, im) of the end dynamic stiffness in any regime on the scalar
/// T: below the cut-off (TailStiffness, 0), above it eq. (6). Throws std::invalid_argument at
/// the cut-off itself (b4 = 0: no bounded response).
template <class T>
std::pair<TailMatrix<T>, TailMatrix<T>> TailStiffnessParts(const Tail<T>& tail, const T& omega) {
  using std::sqrt;
  const T b4 = TailB4(tail, omega);
  if (Value(b4) == 0.0)
    throw std::invalid_argument("tail " + tail.name +
                                ": omega at the cut-off sqrt(k / m): no bounded response");
  const T zero = 0.0 * b4;  // carries b4's derivative length
  TailMatrix<T> re, im;
  if (Value(b4) < 0.0) {
    re = TailStiffness(tail, omega);
    im << zero, zero, zero, zero;
    return {re, im};
  }
  const T kappa = sqrt(sqrt(b4));
  const T k2 = kappa * kappa;
  const double d = tail.direction;
  re << -tail.EI * k2 * kappa, zero, zero, tail.EI * kappa;
  im << tail.EI * k2 * kappa, d * tail.EI * k2, d * tail.EI * k2, tail.EI * kappa;
  return {re, im};
}

/// State (w, theta, M, V) at distance s >= 0 along the tail from its node (at x0 + d s), in
/// the global convention of core/euler_beam.hpp (theta = dw/dx, M = EI w'', V = EI w'''), for
/// node displacements (w0, theta0); real branch, below the cut-off:
/// W = e^-u (c1 cos u + c2 sin u), u = beta s, c1 = w0, c2 = w0 + d theta0 / beta.
template <class T>
Vector4<T> TailStateAt(const Tail<T>& tail, const T& omega, const T& w0, const T& theta0,
                       const T& s) {
  using std::cos;
  using std::exp;
  using std::sin;
  const T beta = TailBeta(tail, omega);
  const double d = tail.direction;
  const T c1 = w0;
  const T c2 = w0 + d * theta0 / beta;
  // d/du of e^-u (p cos u + q sin u) is e^-u ((q - p) cos u - (p + q) sin u).
  const T p1 = c2 - c1, q1 = -(c1 + c2);
  const T p2 = q1 - p1, q2 = -(p1 + q1);
  const T p3 = q2 - p2, q3 = -(p2 + q2);
  const T u = beta * s;
  const T e = exp(-u), cs = cos(u), sn = sin(u);
  const T b2 = beta * beta;
  Vector4<T> z;
  z(0) = e * (c1 * cs + c2 * sn);
  z(1) = d * beta * e * (p1 * cs + q1 * sn);
  z(2) = tail.EI * b2 * e * (p2 * cs + q2 * sn);
  z(3) = d * tail.EI * b2 * beta * e * (p3 * cs + q3 * sn);
  return z;
}

/// The same in any regime with complex node displacements (the field of eq. (3)).
inline Vector4C TailStateComplex(const Tail<double>& tail, double omega, std::complex<double> w0,
                                 std::complex<double> theta0, double s) {
  const auto [r1, r2] = TailRoots(tail, omega);
  const double d = tail.direction;
  const std::complex<double> w0p = d * theta0;
  const std::complex<double> c1 = (r2 * w0 - w0p) / (r2 - r1), c2 = (w0p - r1 * w0) / (r2 - r1);
  const std::complex<double> e1 = c1 * std::exp(r1 * s), e2 = c2 * std::exp(r2 * s);
  Vector4C z;
  z(0) = e1 + e2;
  z(1) = d * (r1 * e1 + r2 * e2);
  z(2) = tail.EI * (r1 * r1 * e1 + r2 * r2 * e2);
  z(3) = d * tail.EI * (r1 * r1 * r1 * e1 + r2 * r2 * r2 * e2);
  return z;
}

/// Foundation reaction carried by the whole tail, int_0^inf k w ds, eq. (5), below the cut-off:
/// k (2 beta w0 + d theta0) / (2 beta^2).
template <class T>
T TailFoundationResultant(const Tail<T>& tail, const T& omega, const T& w0, const T& theta0) {
  const T beta = TailBeta(tail, omega);
  return tail.k * (2.0 * beta * w0 + double(tail.direction) * theta0) / (2.0 * beta * beta);
}

/// The same in any regime (complex node displacements): k (d theta0 - sigma w0) / p.
inline std::complex<double> TailFoundationResultantComplex(const Tail<double>& tail, double omega,
                                                           std::complex<double> w0,
                                                           std::complex<double> theta0) {
  const auto [r1, r2] = TailRoots(tail, omega);
  return tail.k * (double(tail.direction) * theta0 - (r1 + r2) * w0) / (r1 * r2);
}

}  // namespace holzer
