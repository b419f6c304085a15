// The study damped_minimast: Rayleigh damping written into the exact 3-D Mini-MAST is classical,
// so every complex root is s = -zeta_n omega_n + i omega_n sqrt(1 - zeta_n^2) with omega_n the
// undamped root and zeta_n = alpha / 2 omega_n + beta omega_n / 2; a lateral tip dashpot
// splits the first bending pair (the x plane gains damping, the y plane keeps its Rayleigh
// value); with the damped absorbers (the study's default) the damping ratios' rates in the
// study's two options are central differences of re-solved roots; every count closes.
#include <gtest/gtest.h>

#include <algorithm>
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
  o.absorber_phi = 0.0;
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
    // Classical damping keeps every mode's (real) shape.
    EXPECT_NEAR(q.mac_undamped, 1.0, 1e-9) << q.s;
  }
}

TEST(DampedMiniMast, ATipDamperSplitsTheFirstBendingPair) {
  studies::DampedMiniMastOptions o;
  o.fmax_hz = 10.0;
  o.tip_damper = 0.5;  // lbf s / ft
  o.absorber_phi = 0.0;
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

TEST(DampedMiniMast, ARepeatedPairHasTheBranchRatesOfItsSplit) {
  // The first bending pair (x and y planes, equal sections): beam1.cx damps the x plane only,
  // so it splits the pair into a branch moving at the x mode's rate and one that stays; the
  // directional derivatives are those rates, as central differences of the split roots say.
  studies::DampedMiniMastOptions o;
  o.fmax_hz = 1.0;
  const Network<double> net = studies::DampedMiniMast(o);
  const DampedRegion region = DefaultDampedRegion(2.0 * M_PI * o.fmax_hz);
  const DampedRoots r = DampedNetworkRoots(net, region);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  ASSERT_EQ(r.roots.size(), 1u);
  ASSERT_EQ(r.roots[0].multiplicity, 2);
  const std::vector<std::string> names = {"beam1.cx", "beam1.eta", "beam2.EIy"};
  const Eigen::MatrixXcd mu = DampedRepeatedRootDerivatives(net, r, 0, names);
  for (size_t j = 0; j < names.size(); ++j) {
    const double p = net.Parameter(names[j]), h = 1e-6 * std::abs(p);
    Network<double> up = net, down = net;
    up.Parameter(names[j]) += h, down.Parameter(names[j]) -= h;
    const DampedRoots ru = DampedNetworkRoots(up, region), rd = DampedNetworkRoots(down, region);
    ASSERT_EQ(ru.status, ComputationStatus::kSuccess) << ru.message;
    ASSERT_EQ(rd.status, ComputationStatus::kSuccess) << rd.message;
    // The branches in the pencil's order (Im, then Re), paired across the two sides.
    std::vector<Complex> a, b;
    for (const DampedRoot& q : ru.roots)
      for (int k = 0; k < q.multiplicity; ++k) a.push_back(q.s);
    for (const DampedRoot& q : rd.roots)
      for (int k = 0; k < q.multiplicity; ++k) b.push_back(q.s);
    ASSERT_EQ(a.size(), 2u);
    ASSERT_EQ(b.size(), 2u);
    const auto order = [](const Complex& x, const Complex& y) {
      return x.imag() != y.imag() ? x.imag() < y.imag() : x.real() < y.real();
    };
    std::sort(a.begin(), a.end(), order);
    std::sort(b.begin(), b.end(), order);
    // A rate that lowers Im s on the + side raises it on the - side: pair the + side's k-th
    // branch with the - side's branch of the opposite order when the rates' Im parts differ.
    for (int k = 0; k < 2; ++k) {
      const Complex fd_same = (a[k] - b[k]) / (2.0 * h), fd_swap = (a[k] - b[1 - k]) / (2.0 * h);
      const Complex exact = mu(k, static_cast<Eigen::Index>(j));
      const double tol = 1e-5 * std::abs(r.roots[0].s) / std::abs(p);
      EXPECT_LT(std::min(std::abs(fd_same - exact), std::abs(fd_swap - exact)), tol)
          << names[j] << " branch " << k << " exact " << exact << " fd " << fd_same << " / "
          << fd_swap;
    }
  }
  // beam1.cx: one branch (the y plane) does not move.
  EXPECT_LT(std::min(std::abs(mu(0, 0)), std::abs(mu(1, 0))), 1e-9 * std::abs(mu(0, 0) + mu(1, 0)));
}

TEST(DampedMiniMast, DampingRatioRatesInTheOptionsAreCentralDifferences) {
  // d zeta_n / d zeta (Rayleigh) and d zeta_n / d zeta_a (absorbers) through the parameters'
  // directions (DampingOptionDirections): against re-solved roots of the study's model with
  // each option moved by +-h, root by root (a repeated pair stays repeated: both branches).
  studies::DampedMiniMastOptions o;
  o.fmax_hz = 20.0;
  const Network<double> net = studies::DampedMiniMast(o);
  const DampedRegion region = DefaultDampedRegion(2.0 * M_PI * o.fmax_hz);
  const DampedRoots r = DampedNetworkRoots(net, region);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  ASSERT_EQ(r.excluded.size(), 1u);
  const std::vector<std::string> names = studies::DampingParameters(net);
  const Eigen::MatrixXd directions = studies::DampingOptionDirections(net, names, o.zeta);
  const Eigen::MatrixXcd d = DampedRootDerivatives(net, r, names) * directions.cast<Complex>();
  for (int option = 0; option < 2; ++option) {
    const double h = 1e-5;
    studies::DampedMiniMastOptions up = o, down = o;
    (option == 0 ? up.zeta : up.absorber_zeta) += h;
    (option == 0 ? down.zeta : down.absorber_zeta) -= h;
    const DampedRoots ru = DampedNetworkRoots(studies::DampedMiniMast(up), region);
    const DampedRoots rd = DampedNetworkRoots(studies::DampedMiniMast(down), region);
    ASSERT_EQ(ru.roots.size(), r.roots.size());
    ASSERT_EQ(rd.roots.size(), r.roots.size());
    for (size_t i = 0; i < r.roots.size(); ++i) {
      const DampedRoot& q = r.roots[i];
      ASSERT_EQ(ru.roots[i].multiplicity, q.multiplicity);
      const double fd = (ru.roots[i].zeta - rd.roots[i].zeta) / (2.0 * h);
      const auto near = [&](double exact) {
        EXPECT_NEAR(exact, fd, 1e-6 * std::abs(fd) + 1e-8)
            << "option " << option << " root " << q.s << " exact " << exact << " fd " << fd;
      };
      if (q.multiplicity == 1) {
        near(DampingRatioRate(q.s, d(static_cast<Eigen::Index>(i), option)));
      } else {
        const Eigen::MatrixXcd b = DampedRepeatedRootDerivatives(net, r, i, names, &directions);
        for (Eigen::Index k = 0; k < b.rows(); ++k) near(DampingRatioRate(q.s, b(k, option)));
      }
    }
  }
}

TEST(DampedMiniMast, TheStudyRunsAndRejectsBadOptions) {
  const char* argv[] = {"damped_minimast", "--fmax", "20", "--output", "damped_minimast_test"};
  std::ostringstream out, err;
  EXPECT_EQ(studies::RunDampedMiniMast(5, argv, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("left out: |Re, Im (s - s_a)|"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("absorbers phi = 0.375 at 15 Hz"), std::string::npos) << out.str();
  const char* classical[] = {
      "damped_minimast", "--fmax", "20", "--absorber-phi", "0", "--output", "damped_minimast_test"};
  std::ostringstream out1, err1;
  EXPECT_EQ(studies::RunDampedMiniMast(7, classical, out1, err1), 0) << err1.str();
  EXPECT_NE(out1.str().find("largest |zeta - Rayleigh zeta(|s|)|"), std::string::npos);
  const char* bad[] = {"damped_minimast", "--f1", "60", "--f2", "50"};
  std::ostringstream out2, err2;
  EXPECT_EQ(studies::RunDampedMiniMast(5, bad, out2, err2), 2);
  EXPECT_NE(err2.str().find("--f1 < --f2"), std::string::npos) << err2.str();
}

}  // namespace
}  // namespace holzer
