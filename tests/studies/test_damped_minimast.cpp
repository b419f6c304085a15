// The study damped_minimast: Rayleigh damping written into the exact 3-D Mini-MAST is classical,
// so every complex root is s = -zeta_n omega_n + i omega_n sqrt(1 - zeta_n^2) with omega_n the
// undamped root and zeta_n = alpha / 2 omega_n + beta omega_n / 2; a lateral tip dashpot
// splits the first bending pair (the x plane gains damping, the y plane keeps its Rayleigh
// value); every count closes.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/network/network_operator.hpp"
#include "core/network/reference_networks.hpp"
#include "studies/damped_minimast.hpp"

namespace holzer {
namespace {

TEST(DampedMiniMast, RayleighDampingIsClassicalRootByRoot) {
  studies::DampedMiniMastOptions o;
  o.fmax_hz = 60.0;
  double alpha = 0.0, beta = 0.0;
  const Network<double> net = studies::DampedMiniMast(o, &alpha, &beta);
  const DampedRoots r = DampedNetworkRoots(net, DefaultDampedRegion(2.0 * M_PI * o.fmax_hz));
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  EXPECT_EQ(r.count, r.found);
  FrequencyRequest request;
  request.max_omega = 2.0 * M_PI * o.fmax_hz;
  const FrequencyResult undamped = NetworkNaturalFrequencies(ClampedMiniMastNetwork(), request);
  int roots = 0;
  for (const DampedRoot& q : r.roots) roots += q.multiplicity;
  EXPECT_EQ(roots, static_cast<int>(undamped.omega.size()));
  for (const DampedRoot& q : r.roots) {
    double wn = 0.0;
    for (double w : undamped.omega)
      if (std::abs(w - std::abs(q.s)) < std::abs(wn - std::abs(q.s))) wn = w;
    EXPECT_NEAR(std::abs(q.s), wn, 1e-10 * wn);
    EXPECT_NEAR(q.zeta, alpha / (2.0 * wn) + beta * wn / 2.0, 1e-12) << q.s;
  }
}

TEST(DampedMiniMast, ATipDamperSplitsTheFirstBendingPair) {
  studies::DampedMiniMastOptions o;
  o.fmax_hz = 10.0;
  o.tip_damper = 0.5;  // lbf s / ft
  double alpha = 0.0, beta = 0.0;
  const DampedRoots r = DampedNetworkRoots(studies::DampedMiniMast(o, &alpha, &beta),
                                           DefaultDampedRegion(2.0 * M_PI * o.fmax_hz));
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  EXPECT_EQ(r.count, r.found);
  ASSERT_GE(r.roots.size(), 2u);
  const DampedRoot &a = r.roots[0], &b = r.roots[1];
  EXPECT_EQ(a.multiplicity, 1);
  EXPECT_EQ(b.multiplicity, 1);
  const double rayleigh = alpha / (2.0 * std::abs(a.s)) + beta * std::abs(a.s) / 2.0;
  // One of the pair keeps the Rayleigh value (the y plane, which the dashpot does not see).
  EXPECT_NEAR(std::min(a.zeta, b.zeta), rayleigh, 1e-6);
  EXPECT_GT(std::max(a.zeta, b.zeta), rayleigh + 1e-3);
}

TEST(DampedMiniMast, TheStudyRunsAndRejectsBadOptions) {
  const char* argv[] = {"damped_minimast", "--fmax", "20", "--output", "damped_minimast_test"};
  std::ostringstream out, err;
  EXPECT_EQ(studies::RunDampedMiniMast(5, argv, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("largest |zeta - Rayleigh zeta(|s|)|"), std::string::npos);
  const char* bad[] = {"damped_minimast", "--f1", "60", "--f2", "50"};
  std::ostringstream out2, err2;
  EXPECT_EQ(studies::RunDampedMiniMast(5, bad, out2, err2), 2);
  EXPECT_NE(err2.str().find("--f1 < --f2"), std::string::npos) << err2.str();
}

}  // namespace
}  // namespace holzer
