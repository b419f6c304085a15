// The one list of scalars holzer is instantiated for (a leaf header: Eigen only).
//
//   double  - values.
//   Dual    - forward-mode dual number with a derivative vector of at most kMaxDerivatives
//             entries, stored inline (no heap allocation per temporary). Gradients with more
//             directions are computed in chunks of kMaxDerivatives.
//
// Measured (tests/bench/bench_frequencies): one 4x4 Euler-Bernoulli dynamic stiffness costs
// 29 ns (series branch) and 41 ns (scaled branch) in double. Dual evaluations of the stiffness
// coefficients are chained through a one-direction fixed-size dual in q (Dual1 below), which
// keeps Dual/double near the cost of the matrix products (see the closing notes for numbers).
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

namespace holzer {

/// Largest number of derivative directions carried by one Dual evaluation.
inline constexpr int kMaxDerivatives = 16;

/// Derivative vector of a Dual: dynamic size, fixed maximum, stored inline.
using DualVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDerivatives, 1>;

/// Forward-mode dual number (value + up to kMaxDerivatives partial derivatives).
using Dual = Eigen::AutoDiffScalar<DualVector>;

/// One-direction dual with a fixed-size derivative: the cheapest dual, used internally to
/// differentiate functions of one variable (e.g. of q = (beta L)^4) before chaining.
using Dual1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

/// Value part of any supported scalar.
inline double Value(double x) { return x; }
template <class Derivatives>
double Value(const Eigen::AutoDiffScalar<Derivatives>& x) {
  return x.value();
}

/// True when x is zero with no derivative (a structural zero: the terms it scales vanish, and
/// so do their derivatives).
inline bool IsStructuralZero(double x) { return x == 0.0; }
template <class Derivatives>
bool IsStructuralZero(const Eigen::AutoDiffScalar<Derivatives>& x) {
  return x.value() == 0.0 && (x.derivatives().size() == 0 || x.derivatives().isZero(0.0));
}

/// True when x carries no derivative (every direction zero, or none).
inline bool IsConstant(double) { return true; }
template <class Derivatives>
bool IsConstant(const Eigen::AutoDiffScalar<Derivatives>& x) {
  return x.derivatives().size() == 0 || x.derivatives().isZero(0.0);
}

/// A Dual with value v and no derivatives (n directions, all zero).
inline Dual MakeConstant(double v, int n) { return Dual(v, DualVector::Zero(n)); }

/// A Dual with value v seeded in direction k of n.
inline Dual MakeVariable(double v, int n, int k) { return Dual(v, n, k); }

/// The derivative columns (n x width) of a vector of Duals (zero where an entry carries none).
inline Eigen::MatrixXd DerivativeColumns(const Eigen::Matrix<Dual, Eigen::Dynamic, 1>& v,
                                         int width) {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(v.size(), width);
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (v(i).derivatives().size() == width) d.row(i) = v(i).derivatives().transpose();
  return d;
}

/// Casts a scalar to another supported scalar (values only; derivatives are dropped when the
/// target is double and set to empty when the source is double).
template <class To>
To ScalarCast(double x) {
  return To(x);
}
template <class To>
To ScalarCast(const Dual& x);
template <>
inline double ScalarCast<double>(const Dual& x) {
  return x.value();
}
template <>
inline Dual ScalarCast<Dual>(const Dual& x) {
  return x;
}

}  // namespace holzer

/// Explicit instantiation of a header's heavy templates, once for the whole library. A header
/// writes its list as a macro LIST(EXTERN, T) of explicit instantiations, each beginning with
/// EXTERN, and ends with HOLZER_EXTERN_INSTANCES(LIST): every other translation unit then links
/// to the one copy instead of instantiating the template again (on Dual that is seconds of
/// compile time per function and unit). The header's .cpp defines them with
/// HOLZER_INSTANTIATE(LIST, T) for each scalar T. The templates stay in the header, so scalars
/// outside the list (a test's own dual type) still instantiate there.
#define HOLZER_EXTERN_INSTANCES(LIST) \
  LIST(extern, double)                \
  LIST(extern, ::holzer::Dual)
#define HOLZER_INSTANTIATE(LIST, T) LIST(, T)
