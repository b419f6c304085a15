// Exact derivatives of static and harmonic responses (deflection, slope, moment, shear at a
// point) with respect to model parameters and to the loads themselves.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/response.hpp"

namespace holzer {

/// A response quantity's value and gradient: state = (w, theta, M, V); d_state(i, k) is
/// d state_i / d names_k. Above a tail's cut-off the response is complex (IsComplex()): state
/// and d_state are the real parts, state_imag and d_state_imag the imaginary parts of the
/// complex amplitudes (w(t) = Re((w + i w_imag) e^(i omega t)) for loads F cos(omega t)).
struct StateGradient {
  ComputationStatus status = ComputationStatus::kSuccess;
  std::string message;
  Vector4<double> state = Vector4<double>::Zero();
  Eigen::Matrix<double, 4, Eigen::Dynamic> d_state;
  Vector4<double> state_imag = Vector4<double>::Zero();
  Eigen::Matrix<double, 4, Eigen::Dynamic> d_state_imag;  ///< zero for a real response
  bool is_complex = false;

  bool IsComplex() const { return is_complex; }
  /// |state_i| and its gradient d|z| = (Re z d Re z + Im z d Im z) / |z| (NaN where z = 0:
  /// the amplitude is not differentiable there).
  Vector4<double> Amplitude() const;
  Eigen::Matrix<double, 4, Eigen::Dynamic> DAmplitude() const;
  /// arg(state_i) in (-pi, pi] against the load's cos(omega t), and its gradient
  /// d arg z = (Re z d Im z - Im z d Re z) / |z|^2 (NaN where z = 0).
  Vector4<double> Phase() const;
  Eigen::Matrix<double, 4, Eigen::Dynamic> DPhase() const;
};

/// The state at x along member `member` (or, with at_load = j >= 0, under point load j, which
/// moves with the load) and its derivatives with respect to `names` (at most kMaxDerivatives):
/// model parameters NAME.PROPERTY, and "load<j>.force", "load<j>.moment", "load<j>.x" of point
/// load j, "dload<j>.q" of distributed load j. Implicit differentiation of K u = f at the
/// solution: du/dp = K^-1 (df/dp - dK/dp u), then one Dual evaluation of the state; in
/// complex arithmetic when a tail radiates (StateGradient::IsComplex()).
/// Throws std::invalid_argument for an unknown name or too many names.
StateGradient ResponseStateGradient(const Model<double>& model, const LoadSet& loads, double omega,
                                    int member, double x, const std::vector<std::string>& names,
                                    int at_load = -1);

/// The same for the state at distance s >= 0 along tail `tail` from its node (core/model.hpp;
/// parameters TAIL.EI, TAIL.m, TAIL.k included), real or, above a tail's cut-off, complex.
StateGradient TailStateGradient(const Model<double>& model, const LoadSet& loads, double omega,
                                int tail, double s, const std::vector<std::string>& names);

}  // namespace holzer
