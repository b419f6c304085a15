// Test support: the one check of damped roots' gradients (core/network/damped_network.hpp)
// against central differences of re-solved roots, shared by the damped-root, appendage and
// loop tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "core/network/damped_network.hpp"

namespace holzer::test {

/// For every simple root of r that is off the real axis and every parameter of `names`:
/// DampedRootDerivatives against (s(p + h) - s(p - h)) / 2h, h = 1e-5 |p| (1e-5 at p = 0), the
/// roots re-solved by RefineDampedRoot from r's; within tolerance |s| / |p| (an elasticity's
/// units; 1 / 1 at p = 0). Returns the number of comparisons.
inline int ExpectRootGradientsAreCentralDifferences(const Network<double>& net,
                                                    const DampedRoots& r,
                                                    const std::vector<std::string>& names,
                                                    double tolerance = 1e-7) {
  const Eigen::MatrixXcd d = DampedRootDerivatives(net, r, names);
  int compared = 0;
  for (size_t j = 0; j < names.size(); ++j) {
    const double p = net.Parameter(names[j]), scale = p != 0.0 ? std::abs(p) : 1.0;
    const double h = 1e-5 * scale;
    Network<double> up = net, down = net;
    up.Parameter(names[j]) += h, down.Parameter(names[j]) -= h;
    for (size_t i = 0; i < r.roots.size(); ++i) {
      const DampedRoot& root = r.roots[i];
      if (root.multiplicity != 1 || std::abs(root.s.imag()) < 1e-6) continue;
      ComputationStatus su, sd;
      const std::complex<double> fd = (RefineDampedRoot(up, r.region, root, &su).s -
                                       RefineDampedRoot(down, r.region, root, &sd).s) /
                                      (2.0 * h);
      EXPECT_EQ(su, ComputationStatus::kSuccess) << names[j] << " root " << root.s;
      EXPECT_EQ(sd, ComputationStatus::kSuccess) << names[j] << " root " << root.s;
      const std::complex<double> exact =
          d(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      EXPECT_LT(std::abs(exact - fd), tolerance * std::abs(root.s) / scale)
          << names[j] << " root " << root.s << " exact " << exact << " fd " << fd;
      ++compared;
    }
  }
  return compared;
}

}  // namespace holzer::test
