// Damped transient response by modal superposition (seed 000 eqs. 4.1-4.8).
//
// With proportional damping c = 2 b m (eq. 4.1), every mode decays at the same rate b:
//   y(z, t) = sum_i Y_i(z) e^{-b t} (A_i cos(wd_i t) + B_i sin(wd_i t)),             (4.5)
//   wd_i = sqrt(w_i^2 - b^2),  xi_i = b / w_i,                                         (4.7)
// and in the seed's parameters theta = [a, b, A_1..A_n, B_1..B_n] (eq. 5.2) the undamped
// frequencies are w_i = a beta_i^2 (eq. 4.6), i.e. proportional to a = sqrt(EI / m).
// Everything here is scalar-generic: with T = Dual, derivatives with respect to theta (eq. 5.3)
// or to physical parameters (through w_i and Y_i) come out of the same code.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/scalars.hpp"

namespace holzer {

/// Modal data of a response location: undamped frequencies w_i (rad/s) and mode shape
/// values Y_i(z) at the sensor (unit generalised mass).
template <class T>
struct SensorModes {
  std::vector<T> omega;
  std::vector<T> shape;
};

/// y(z, t) at each time of `times` (eq. 4.5) for damping rate b (1/s) and amplitudes A_i, B_i.
/// Throws std::invalid_argument if sizes differ or a mode is overdamped (b >= w_i).
template <class T>
std::vector<T> TransientResponse(const SensorModes<T>& modes, const T& b, const std::vector<T>& A,
                                 const std::vector<T>& B, const std::vector<double>& times) {
  using std::cos;
  using std::exp;
  using std::sin;
  using std::sqrt;
  const size_t n = modes.omega.size();
  if (modes.shape.size() != n || A.size() != n || B.size() != n)
    throw std::invalid_argument("TransientResponse: expected " + std::to_string(n) +
                                " shapes and amplitudes, got " +
                                std::to_string(modes.shape.size()) + ", " +
                                std::to_string(A.size()) + ", " + std::to_string(B.size()));
  std::vector<T> wd(n);
  for (size_t i = 0; i < n; ++i) {
    if (!(Value(b) < Value(modes.omega[i])))
      throw std::invalid_argument(
          "TransientResponse: mode " + std::to_string(i + 1) +
          " is not underdamped: expected b < omega_i = " + std::to_string(Value(modes.omega[i])) +
          ", got b = " + std::to_string(Value(b)));
    wd[i] = sqrt(modes.omega[i] * modes.omega[i] - b * b);
  }
  std::vector<T> y;
  y.reserve(times.size());
  for (double t : times) {
    T sum(0.0);
    for (size_t i = 0; i < n; ++i) {
      const T phase = wd[i] * t;
      sum += modes.shape[i] * (A[i] * cos(phase) + B[i] * sin(phase));
    }
    const T decay = exp(-b * t);
    y.push_back(sum * decay);
  }
  return y;
}

/// The seed's parameterisation theta = [a, b, A_1..A_n, B_1..B_n] (eq. 5.2): w_i = a kappa_i
/// with kappa_i = beta_i^2 (the nominal model's w_i / a). Returns y at `times`.
template <class T>
std::vector<T> SeedTransientResponse(const std::vector<double>& kappa,
                                     const std::vector<double>& shape,
                                     const Eigen::Matrix<T, Eigen::Dynamic, 1>& theta,
                                     const std::vector<double>& times) {
  const size_t n = kappa.size();
  if (static_cast<size_t>(theta.size()) != 2 + 2 * n)
    throw std::invalid_argument("SeedTransientResponse: expected theta of size " +
                                std::to_string(2 + 2 * n) + ", got " +
                                std::to_string(theta.size()));
  SensorModes<T> modes;
  std::vector<T> A(n), B(n);
  for (size_t i = 0; i < n; ++i) {
    modes.omega.push_back(theta(0) * kappa[i]);
    modes.shape.push_back(T(shape[i]));
    A[i] = theta(2 + i);
    B[i] = theta(2 + n + i);
  }
  return TransientResponse(modes, T(theta(1)), A, B, times);
}

}  // namespace holzer
