// The Wittrick-Williams root finder of the one engine (NetworkOperator, written against the
// operator's interface below).
//
// Root isolation and refinement (Wittrick & Williams, Q. J. Mech. Appl. Math. 24, 1971):
//   J(omega) = sum_members J0(omega) + s{K(omega)}                                  (1)
// counts the natural frequencies below omega exactly, whatever the determinant does (double
// roots, poles where a member's clamped-clamped frequency is crossed). Intervals are bisected
// on J until each holds one root and no member pole (J0 equal at both ends); there det K is
// continuous with one simple zero and Illinois regula falsi on
//   g(omega) = sign(det K) exp(log|det K| - c)                                       (2)
// converges superlinearly, every step checked against the count (the count decides which side
// of the root a trial point is on; g only proposes the point). The root so located is as
// accurate as the assembled K (its rounding, RootRounding::bound); a last Newton step on the
// Rayleigh quotient in strain form (Polish) then removes the rounding that stiff rods add.
//
// An Operator provides
//   Inertia Factor(double omega);                        // count at omega
//   std::vector<int> SolverCounts(double omega) const;   // its discretisation at omega
//   Inertia Factor(double omega, const std::vector<int>& counts);
//   std::pair<int, double> StableDeterminant(double omega, const std::vector<int>& counts);
//   RootRounding RootConditioning(double omega);         // rounding and step at a root
//   PrecisionIssue RoundingIssue(double omega);          // what that rounding comes from
// (NetworkOperator, core/network/network_operator.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/frequencies.hpp"

namespace holzer {

namespace detail {

inline constexpr double kRootFinderEps = std::numeric_limits<double>::epsilon();

/// A trial point with its factorisation summary; exact zero pivots are moved off by a relative
/// 1e-13 (the count of a point at a root is not defined).
struct Trial {
  double omega;
  Inertia inertia;
};

template <class Operator>
class RootFinder {
 public:
  RootFinder(Operator& op, FrequencyResult& result, double tolerance = 1e-10)
      : op_(op), result_(result), tolerance_(tolerance) {}

  Trial Evaluate(double omega, const std::vector<int>* counts = nullptr) {
    for (int attempt = 0;; ++attempt) {
      ++result_.evaluations;
      Inertia inertia = counts ? op_.Factor(omega, *counts) : op_.Factor(omega);
      if (!inertia.singular || attempt == 3) return {omega, inertia};
      omega *= 1.0 + 1e-13 * (attempt + 1);
    }
  }

  /// Appends the roots in (lo, hi) with index < limit (index = position in ascending order).
  /// An interval holding several roots is bisected until it is narrower than twice the
  /// rounding of K there (Rounding): its roots are then one cluster. Simple roots closer
  /// than their combined precision are merged afterwards (MergeClusters).
  void Isolate(const Trial& lo, const Trial& hi, int limit) {
    struct Interval {
      Trial lo, hi;
      double rounding = -1.0;  // of K in it, once its width is below kClusterCheck
    };
    std::vector<Interval> stack{{lo, hi}};
    std::vector<Root> roots;
    while (!stack.empty()) {
      const Interval iv = stack.back();
      stack.pop_back();
      const int jlo = iv.lo.inertia.Count(), jhi = iv.hi.inertia.Count();
      if (jhi <= jlo || jlo >= limit) continue;
      const bool one_root = jhi - jlo == 1;
      const bool no_pole = iv.lo.inertia.clamped_count == iv.hi.inertia.clamped_count;
      // Refine only in a bracket within a factor 2 (below, the rigid modes' det ~ omega^4 and
      // wide brackets slow regula falsi down; bisection on the count is cheap).
      const bool narrow = iv.hi.omega <= 2.0 * iv.lo.omega;
      if (one_root && no_pole && narrow) {
        const auto [omega, precision] = Polish(iv.lo, iv.hi, Refine(iv.lo, iv.hi));
        roots.push_back({omega, 1, precision});
        continue;
      }
      // Several roots in a bracket narrower than kClusterCheck: one cluster when the rounding
      // of K there cannot separate them (or cannot be judged), else bisect on.
      const double width = (iv.hi.omega - iv.lo.omega) / iv.hi.omega;
      double rounding = iv.rounding;
      if (width <= kClusterCheck && rounding < 0.0) rounding = Rounding(iv.lo.omega, iv.hi.omega);
      if (width <= kClusterCheck && (width <= 64.0 * kRootFinderEps || !(rounding < 0.5 * width))) {
        const double w = 0.5 * (iv.lo.omega + iv.hi.omega);
        roots.push_back({w, jhi - jlo, width});
        continue;
      }
      const double mid = iv.hi.omega > 4.0 * iv.lo.omega ? std::sqrt(iv.lo.omega * iv.hi.omega)
                                                         : 0.5 * (iv.lo.omega + iv.hi.omega);
      const Trial m = Evaluate(mid);
      // Push the upper half first so that the lower half is processed first.
      stack.push_back({m, iv.hi, rounding});
      stack.push_back({iv.lo, m, rounding});
    }
    std::sort(roots.begin(), roots.end());
    roots = MergeClusters(roots);
    for (const Root& root : roots)
      for (int k = 0; k < root.multiplicity; ++k) {
        result_.omega.push_back(root.omega);
        result_.multiplicity.push_back(root.multiplicity);
        result_.relative_precision.push_back(root.precision);
      }
  }

 private:
  struct Root {
    double omega;
    int multiplicity;
    double precision;
    bool operator<(const Root& other) const { return omega < other.omega; }
  };

  /// Below this relative width a bracket of several roots is checked against the rounding.
  static constexpr double kClusterCheck = 1e-11;

  /// The rounding of K in [lo, hi] (RootConditioning at its middle), computed once per
  /// bracket of several roots and kept by its halves. The roots in a bracket are one cluster
  /// when it is within twice that rounding (at least 32 eps), or when the rounding is no smaller
  /// than the bracket (off a root, e.g. beside a member's pole, the estimate says nothing, and
  /// the count's bracket is what is known).
  double Rounding(double lo, double hi) { return Conditioning(0.5 * (lo + hi)).bound; }

  /// Neighbouring roots (ascending) whose distance is within their combined precision are one
  /// cluster: its multiplicity the sum, omega the mean, precision covering every member.
  static std::vector<Root> MergeClusters(const std::vector<Root>& roots) {
    std::vector<Root> out;
    for (size_t i = 0; i < roots.size();) {
      size_t j = i + 1;
      while (j < roots.size() &&
             roots[j].omega - roots[j - 1].omega <=
                 roots[j].precision * roots[j].omega + roots[j - 1].precision * roots[j - 1].omega)
        ++j;
      if (j == i + 1) {
        out.push_back(roots[i++]);
        continue;
      }
      Root cluster{0.0, 0, 0.0};
      for (size_t k = i; k < j; ++k) {
        cluster.omega += roots[k].omega * roots[k].multiplicity;
        cluster.multiplicity += roots[k].multiplicity;
      }
      cluster.omega /= cluster.multiplicity;
      for (size_t k = i; k < j; ++k)
        cluster.precision =
            std::max(cluster.precision,
                     std::abs(roots[k].omega - cluster.omega) / cluster.omega + roots[k].precision);
      out.push_back(cluster);
      i = j;
    }
    return out;
  }

  /// Illinois iteration on (2) inside a bracket with exactly one simple root and no pole,
  /// then a check of the achieved precision: (omega, relative precision).
  /// det K comes from a pivoted LU here: the unpivoted LDL^T that counts is not backward
  /// stable and its sign is noise within ~1e-10 of some roots.
  std::pair<double, double> Refine(const Trial& lo_trial, const Trial& hi_trial) {
    // One subdivision for the whole bracket keeps det K one continuous function in it: the finer
    // of its ends' (the wave numbers are largest at an end: they grow with omega, or with an
    // appendage first fall and then grow).
    std::vector<int> counts = op_.SolverCounts(hi_trial.omega);
    const std::vector<int> lo_counts = op_.SolverCounts(lo_trial.omega);
    if (lo_counts.size() == counts.size())
      for (size_t i = 0; i < counts.size(); ++i) counts[i] = std::max(counts[i], lo_counts[i]);
    struct Point {
      double omega;
      int sign;
      double log_abs;
    };
    auto evaluate = [&](double omega) {
      ++result_.evaluations;
      const auto [sign, log_abs] = op_.StableDeterminant(omega, counts);
      return Point{omega, sign, log_abs};
    };
    Point lo = evaluate(lo_trial.omega), hi = evaluate(hi_trial.omega);
    const bool poles_differ =
        op_.Factor(lo.omega, counts).clamped_count != op_.Factor(hi.omega, counts).clamped_count;
    // The unpivoted count can be wrong within a tiny window around the root, so the bracket
    // may sit beside the root: widen it until the stable determinant changes sign.
    for (int k = 0; lo.sign == hi.sign && lo.sign != 0 && k < 8; ++k) {
      const double step = std::pow(10.0, k - 12) * hi.omega;
      lo = evaluate(lo.omega - step);
      hi = evaluate(hi.omega + step);
    }
    if (lo.sign == 0 || hi.sign == 0 || lo.sign == hi.sign || poles_differ) {
      const double w = Bisect(lo_trial, hi_trial, counts);
      return WithinBracket(lo_trial, hi_trial, w, Precision(w, counts, lo_trial.inertia.det_sign));
    }
    const int sign_lo = lo.sign;
    const double c = std::max(lo.log_abs, hi.log_abs);
    auto g = [c](const Point& p) { return p.sign * std::exp(p.log_abs - c); };
    double glo = g(lo), ghi = g(hi);
    double best = std::abs(glo) < std::abs(ghi) ? lo.omega : hi.omega;
    double best_abs = std::min(std::abs(glo), std::abs(ghi));
    int kept = 0;   // -1: lo replaced last time, +1: hi replaced last time
    int stall = 0;  // steps in a narrow bracket without a smaller |g|: the noise floor
    for (int it = 0; it < 200 && stall < 3; ++it) {
      const double width = hi.omega - lo.omega;
      if (width <= 4.0 * kRootFinderEps * hi.omega) break;
      double w = hi.omega - ghi * width / (ghi - glo);
      if (!std::isfinite(w) || w <= lo.omega || w >= hi.omega) w = 0.5 * (lo.omega + hi.omega);
      const Point t = evaluate(w);
      if (t.sign == 0)
        return WithinBracket(lo_trial, hi_trial, t.omega, Precision(t.omega, counts, sign_lo));
      const double gt = g(t);
      if (std::abs(gt) < best_abs) {
        best_abs = std::abs(gt), best = t.omega, stall = 0;
      } else if (width < 1e-6 * hi.omega) {
        ++stall;
      }
      if (t.sign == sign_lo) {
        lo = t;
        glo = gt;
        if (kept == -1) ghi *= 0.5;
        kept = -1;
      } else {
        hi = t;
        ghi = gt;
        if (kept == +1) glo *= 0.5;
        kept = +1;
      }
    }
    // The Illinois steps stop at the noise floor of |det K|, judged by |det K| not falling. A
    // root just outside the bracket (a nearly repeated pair, split by 1e-8 say) makes |det K|
    // small at that end and humped inside, so the steps may stop far from this root: then
    // bisection on the count, which the hump cannot mislead, locates it.
    double omega = best, precision = Precision(best, counts, sign_lo);
    if (precision > tolerance_) {
      const double w = Bisect(lo_trial, hi_trial, counts);
      const double p = Precision(w, counts, lo_trial.inertia.det_sign);
      if (p < precision) omega = w, precision = p;
    }
    return WithinBracket(lo_trial, hi_trial, omega, precision);
  }

  /// The counts put exactly one root in [lo, hi], so the bracket's width bounds the error too
  /// (with the rounding of K, within which the count is noise): two roots closer than a sign
  /// test can resolve (a double root split by rounding) are still each located, and
  /// MergeClusters then joins them.
  std::pair<double, double> WithinBracket(const Trial& lo, const Trial& hi, double omega,
                                          double precision) {
    const double bracket = (hi.omega - lo.omega) / hi.omega;
    if (bracket < precision && omega >= lo.omega && omega <= hi.omega) {
      precision = std::max(bracket, Conditioning(omega).bound);
    }
    return {omega, precision};
  }

  /// What is really known about the root's position: the smallest relative distance tau,
  /// from the rounding bound of K (NetworkOperator::RootConditioning: within it the signs of
  /// det K are noise) up by factors of 4, at which det K changes sign across
  /// [omega (1 - tau), omega (1 + tau)] as it must. Outside the rounding band the signs are
  /// right, so the root lies in that interval.
  double Precision(double omega, const std::vector<int>& counts, int sign_below) {
    double tau = std::max(Conditioning(omega).bound, 16.0 * kRootFinderEps);
    for (; tau < 1e-2; tau *= 4.0) {
      result_.evaluations += 2;
      const int below = op_.StableDeterminant(omega * (1.0 - tau), counts).first;
      const int above = op_.StableDeterminant(omega * (1.0 + tau), counts).first;
      if (below == sign_below && above == -sign_below) break;
    }
    return std::min(tau, 1e-2);
  }

  /// The operator's RootConditioning at omega, kept for the last omega asked (Precision, then
  /// Polish, ask at the same root).
  const RootRounding& Conditioning(double omega) {
    if (!(conditioned_omega_ == omega)) {
      ++result_.evaluations;
      conditioning_ = op_.RootConditioning(omega);
      conditioned_omega_ = omega;
    }
    return conditioning_;
  }

  /// A located simple root (omega, precision) moved by the Rayleigh step of the strain form
  /// (RootRounding::step), when the step stays inside the interval the sign test verified and
  /// inside the count's bracket [lo, hi], and states a smaller precision: step_precision plus
  /// (bound^2 + step^2) / separation, the bias of the quotient by the null vector's error and
  /// the step's linearisation error (other roots, and the members' poles, where the quotient's
  /// curvature is, lie no nearer than the bracket's ends).
  std::pair<double, double> Polish(const Trial& lo, const Trial& hi,
                                   std::pair<double, double> located) {
    const auto [omega, precision] = located;
    const RootRounding& r = Conditioning(omega);
    const double separation = std::min(omega - lo.omega, hi.omega - omega) / omega;
    const double polished = r.step_precision + (r.bound * r.bound + r.step * r.step) / separation;
    const double w = omega * (1.0 - r.step);
    if (!(polished < precision) || !(std::abs(r.step) <= precision + polished) ||
        !(w > lo.omega && w < hi.omega))
      return located;
    return {w, polished};
  }

  /// Plain bisection on the count to full precision (the fallback).
  double Bisect(Trial lo, Trial hi, const std::vector<int>& counts) {
    const int jlo = lo.inertia.Count();
    for (int it = 0; it < 200 && hi.omega - lo.omega > 4.0 * kRootFinderEps * hi.omega; ++it) {
      const Trial t = Evaluate(0.5 * (lo.omega + hi.omega), &counts);
      // Evaluate nudges a singular point up by ~1e-13: outside the bracket, nothing is left to
      // halve (and taking it would stop the bracket from shrinking).
      if (t.omega <= lo.omega || t.omega >= hi.omega) break;
      (t.inertia.Count() == jlo ? lo : hi) = t;
    }
    return 0.5 * (lo.omega + hi.omega);
  }

  Operator& op_;
  FrequencyResult& result_;
  double tolerance_;
  double conditioned_omega_ = std::numeric_limits<double>::quiet_NaN();
  RootRounding conditioning_;
};

/// True when another root lies within 1e-6 (relative) of root i: a near pair whose
/// rounding, not the members, limits it.
inline bool NearRepeated(const FrequencyResult& r, int i) {
  for (int j : {i - 1, i + 1})
    if (j >= 0 && j < static_cast<int>(r.omega.size()) && r.omega[j] != r.omega[i] &&
        std::abs(r.omega[j] - r.omega[i]) <= 1e-6 * r.omega[i])
      return true;
  return false;
}

/// What the user can do about an issue (the cause first).
inline const char* IssueAdvice(PrecisionIssue issue) {
  switch (issue) {
    case PrecisionIssue::kShortMembers:
      return "many members short against the wavelength (code short-members) at joints that "
             "are not condensed (a kink, another section frame, an end offset, a Timoshenko "
             "member or an absorber): their bending stiffness rounds K(omega); straight runs of "
             "Euler members are condensed exactly, else use fewer, longer members or a looser "
             "--tolerance";
    case PrecisionIssue::kStiffAxial:
      return "axial or torsional stiffness far above the bending the mode uses (code "
             "stiff-axial); the values are usually better than stated, a looser --tolerance "
             "accepts them";
    case PrecisionIssue::kNearRepeated:
      return "another root lies within 1e-6 (code near-repeated): the pair is split by "
             "rounding; treat it as a cluster or loosen --tolerance";
    default:
      return "K(omega) cancels at the root (code ill-conditioned, e.g. a preload near "
             "buckling or a very soft spring beside stiff members)";
  }
}

}  // namespace detail

/// Natural frequencies by (1)-(2) on any operator; w_ref is a frequency scale of the model
/// (where the upward search starts) and rigid_body_modes the number of zero frequencies,
/// counted from geometry. Throws std::invalid_argument on a bad request.
template <class Operator>
FrequencyResult FindNaturalFrequencies(Operator& op, const FrequencyRequest& request, double w_ref,
                                       int rigid_body_modes) {
  const bool by_count = request.count > 0;
  const bool by_limit = request.max_omega > 0.0;
  if (by_count == by_limit)
    throw std::invalid_argument(
        "frequency request: expected exactly one of count > 0 or max_omega > 0");
  if (request.min_omega < 0.0 ||
      (request.min_omega > 0.0 && !(by_limit && request.min_omega < request.max_omega)))
    throw std::invalid_argument("frequency request: expected 0 <= min_omega < max_omega");
  CheckRootTolerance(request.tolerance, "frequency request: tolerance");
  FrequencyResult result;
  result.tolerance = request.tolerance;
  detail::RootFinder<Operator> finder(op, result, request.tolerance);
  // Rigid-body modes are the eigenvalues counted below a frequency far under any elastic one.
  detail::Trial zero = finder.Evaluate(1e-9 * w_ref);
  result.rigid_body_modes = rigid_body_modes;
  // Below any elastic root the count is the rigid modes alone (their -omega^2 m pivots are
  // below rounding there, so the factorisation cannot see them).
  zero.inertia.negative_pivots = result.rigid_body_modes - zero.inertia.clamped_count;
  auto add_rigid_modes = [&result](int count) {
    result.omega.assign(count, 0.0);
    result.multiplicity.assign(count, result.rigid_body_modes);
    result.relative_precision.assign(count, 0.0);
  };
  int limit = 0;
  detail::Trial hi{0.0, {}};
  if (by_count) {
    limit = request.count;
    if (result.rigid_body_modes >= limit) {
      add_rigid_modes(limit);
      return result;
    }
    double w = w_ref;
    for (int doubling = 0;; ++doubling) {
      hi = finder.Evaluate(w);
      if (hi.inertia.Count() >= limit) break;
      if (doubling == 200 || !std::isfinite(w)) {
        result.status = ComputationStatus::kNoConvergence;
        result.issue = PrecisionIssue::kNoUpperBound;
        result.message =
            "no upper bound found for the first " + std::to_string(limit) + " natural frequencies";
        return result;
      }
      w *= 2.0;
    }
  } else {
    hi = finder.Evaluate(request.max_omega);
    limit = hi.inertia.Count();
  }
  // The roots wanted: indices [first, limit) in ascending order; zeros first.
  int first = 0;
  if (request.min_omega > 0.0) {
    const detail::Trial lo = finder.Evaluate(request.min_omega);
    first = std::max(lo.inertia.Count(), result.rigid_body_modes);
    if (lo.inertia.Count() >= result.rigid_body_modes)
      zero = lo;
    else
      add_rigid_modes(result.rigid_body_modes), first = 0;
  } else {
    add_rigid_modes(result.rigid_body_modes);
  }
  const int expected = limit - first;
  finder.Isolate(zero, hi, limit);
  if (static_cast<int>(result.omega.size()) > expected) {
    result.omega.resize(expected);
    result.multiplicity.resize(expected);
    result.relative_precision.resize(expected);
  }
  int missed = 0, worst_index = -1;
  for (size_t i = 0; i < result.relative_precision.size(); ++i) {
    const double p = result.relative_precision[i];
    if (p <= request.tolerance) continue;
    ++missed;
    if (worst_index < 0 || p > result.relative_precision[worst_index])
      worst_index = static_cast<int>(i);
  }
  if (missed > 0) {
    result.status = ComputationStatus::kNumericalIssue;
    result.issue = detail::NearRepeated(result, worst_index)
                       ? PrecisionIssue::kNearRepeated
                       : op.RoundingIssue(result.omega[worst_index]);
    char text[200];
    std::snprintf(text, sizeof(text),
                  "%d of %zu roots miss the tolerance %.0e (relative); the worst, root %d, is "
                  "located to %.1e: ",
                  missed, result.omega.size(), request.tolerance, worst_index + 1,
                  result.relative_precision[worst_index]);
    result.message = text + std::string(detail::IssueAdvice(result.issue));
  }
  if (static_cast<int>(result.omega.size()) != expected) {
    result.status = ComputationStatus::kNumericalIssue;
    result.issue = PrecisionIssue::kCountMismatch;
    result.message = "found " + std::to_string(result.omega.size()) + " roots, the count says " +
                     std::to_string(expected);
  }
  return result;
}

}  // namespace holzer
