// Straight networks of the network tests: a skew axis, a pinned line of members along it, a
// cantilever, and the comparison of computed roots with a closed-form list.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "core/network/network_modes.hpp"

namespace holzer {
namespace test {

/// The skew axis of the network tests (neither the member nor its reference along a global
/// axis): a member of length L from (0.3, -0.2, 0.1) along (1, 2, -0.5), section x axis from
/// (0.2, 1, 3).
struct SkewAxis {
  Eigen::Vector3d from{0.3, -0.2, 0.1};
  Eigen::Vector3d dir = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
  Eigen::Vector3d ref{0.2, 1.0, 3.0};
  Eigen::Vector3d To(double L) const { return from + L * dir; }
};

/// A straight skew line of members from `from` to `to` split at the given fractions (empty: one
/// member), all with section s and reference vector ref, both end nodes pinned (ux, uy, uz held,
/// rotations free): in each bending plane simply supported, torsion free-free (one rigid mode,
/// the rotation about the axis), axial fixed-fixed.
inline Network<double> PinnedLine(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                  const std::vector<double>& cuts, const Eigen::Vector3d& ref,
                                  const Section<double>& s) {
  Network<double> net;
  std::vector<double> t = {0.0};
  t.insert(t.end(), cuts.begin(), cuts.end());
  t.push_back(1.0);
  for (size_t i = 0; i < t.size(); ++i)
    net.nodes.push_back({"n" + std::to_string(i), from + t[i] * (to - from)});
  for (size_t i = 0; i + 1 < t.size(); ++i)
    net.members.push_back({"m" + std::to_string(i), static_cast<int>(i), static_cast<int>(i + 1), s,
                           ref, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  NetworkSupport pin;
  pin.fixed = {true, true, true, false, false, false};
  pin.node = 0;
  net.supports.push_back(pin);
  pin.node = static_cast<int>(t.size()) - 1;
  net.supports.push_back(pin);
  return net;
}

/// A cantilever "beam" of section s from the clamped node "root" at `from` to the free node
/// "tip" at `to`, reference vector ref.
inline Network<double> Cantilever(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                  const Eigen::Vector3d& ref, const Section<double>& s) {
  Network<double> net;
  net.nodes = {{"root", from}, {"tip", to}};
  net.members.push_back({"beam", 0, 1, s, ref, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  NetworkSupport clamp;
  clamp.node = 0;
  clamp.fixed.fill(true);
  net.supports.push_back(clamp);
  return net;
}

/// A cantilever along the skew axis, clamped at "n0", cut into `members` equal members
/// "m0".."m<members-1>" of section s.
inline Network<double> CutCantilever(int members, double L, const Section<double>& s) {
  const SkewAxis skew;
  Network<double> net;
  for (int i = 0; i <= members; ++i)
    net.nodes.push_back({"n" + std::to_string(i), skew.To(L * i / members)});
  for (int i = 0; i < members; ++i)
    net.members.push_back({"m" + std::to_string(i), i, i + 1, s, skew.ref, Eigen::Vector3d::Zero(),
                           Eigen::Vector3d::Zero()});
  NetworkSupport clamp;
  clamp.node = 0;
  clamp.fixed.fill(true);
  net.supports.push_back(clamp);
  return net;
}

/// Compares a result with the sorted closed-form list: the count, then each root to tol
/// relative (zeros exactly), and each root's error against its stated precision (the closed
/// forms, evaluated in double, round to a few u themselves: 8 u allowed for that); returns the
/// worst relative error.
inline double WorstRelativeError(const FrequencyResult& r, std::vector<double> expected,
                                 double tol) {
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(r.omega.size(), expected.size());
  const double u = 0.5 * std::numeric_limits<double>::epsilon();
  double worst = 0.0, worst_ratio = 0.0;
  for (size_t i = 0; i < std::min(r.omega.size(), expected.size()); ++i) {
    if (expected[i] == 0.0) {
      EXPECT_EQ(r.omega[i], 0.0) << "root " << i;
      continue;
    }
    const double e = std::abs(r.omega[i] / expected[i] - 1.0);
    worst = std::max(worst, e);
    EXPECT_LT(e, tol) << "root " << i << ": " << r.omega[i] << " vs " << expected[i];
    EXPECT_LE(e, r.relative_precision[i] + 8.0 * u) << "root " << i;
    worst_ratio = std::max(worst_ratio, r.relative_precision[i] / std::max(e, 10.0 * u));
  }
  std::printf("worst stated precision / max(error, 10 u): %.2f\n", worst_ratio);
  return worst;
}

}  // namespace test
}  // namespace holzer
