// The one finite-difference recipe every gradient test uses (STYLE.md, item 9): central
// differences with step h = cbrt(eps) * |x| (cbrt(eps) at x = 0), compared component by
// component. The step is relative rather than cbrt(eps) * max(1, |x|): holzer's parameters
// span 1e-3 (offsets in m) to 1e8 (EI in lb ft^2), and an absolute step of 6e-6 on L = 0.03
// leaves an O(h^2) truncation error of 1e-6 in a high mode's derivative.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace holzer {

/// The default relative step, cbrt(machine epsilon) ~ 6e-6: balances O(h^2) truncation and
/// eps / h rounding for functions that vary on the scale of x. A function oscillating with
/// period P in x (a member matrix at beta L = 1e3 has P / x ~ 3e-3) needs h << P instead.
inline const double kDefaultRelativeStep = std::cbrt(std::numeric_limits<double>::epsilon());

/// Step of the central difference at x: relative_step |x| (relative_step at x = 0).
inline double CentralDifferenceStep(double x, double relative_step = kDefaultRelativeStep) {
  return x != 0.0 ? relative_step * std::abs(x) : relative_step;
}

/// (f(x + h) - f(x - h)) / (2h) for a scalar function of a scalar.
template <class F>
double CentralDifference(F&& f, double x, double relative_step = kDefaultRelativeStep) {
  const double h = CentralDifferenceStep(x, relative_step);
  return (f(x + h) - f(x - h)) / (2.0 * h);
}

/// Central-difference gradient of f: R^n -> R at x.
template <class F>
Eigen::VectorXd CentralDifferenceGradient(F&& f, const Eigen::VectorXd& x,
                                          double relative_step = kDefaultRelativeStep) {
  Eigen::VectorXd g(x.size());
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    g(k) = CentralDifference(
        [&](double v) {
          Eigen::VectorXd y = x;
          y(k) = v;
          return f(y);
        },
        x(k), relative_step);
  }
  return g;
}

/// Outcome of comparing an exact gradient with central differences.
struct GradientCheck {
  bool ok = true;
  double worst_excess = 0.0;  ///< max_k |a_k - d_k| / (rtol |d_k| + atol); <= 1 passes
  std::string report;         ///< one line per component
};

/// Compares analytic with the central differences d of f at x: component k passes when
/// |a_k - d_k| <= relative_tolerance |d_k| + absolute_tolerance. The absolute part is the
/// noise floor of the difference itself: (error of f) / h.
template <class F>
GradientCheck CheckGradient(F&& f, const Eigen::VectorXd& x, const Eigen::VectorXd& analytic,
                            double relative_tolerance, double absolute_tolerance = 0.0,
                            double relative_step = kDefaultRelativeStep) {
  const Eigen::VectorXd fd = CentralDifferenceGradient(f, x, relative_step);
  GradientCheck check;
  std::ostringstream os;
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const double error = std::abs(analytic(k) - fd(k));
    const double allowed = relative_tolerance * std::abs(fd(k)) + absolute_tolerance;
    const double excess = allowed > 0 ? error / allowed : (error > 0 ? INFINITY : 0.0);
    check.worst_excess = std::max(check.worst_excess, excess);
    const bool ok = error <= allowed;
    check.ok = check.ok && ok;
    os << "  [" << k << "] exact " << analytic(k) << " central difference " << fd(k) << " error "
       << error << (ok ? "" : "  <-- exceeds tolerance") << '\n';
  }
  check.report = os.str();
  return check;
}

}  // namespace holzer
