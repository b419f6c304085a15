// The condensed chains of core/network/network_chains.hpp against the member matrices they
// replace: one part is the member's own dynamic stiffness; parts with a body between them are
// the static condensation of the assembled members (where that is still accurate); the
// clamped count is the number of sign changes of the pole factor; the interior displacement
// is the condensed problem's.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/network/network_chains.hpp"

namespace holzer {
namespace {

/// A section with every motion's stiffness and inertia, a Winkler foundation in x and under the
/// rods, and (optionally) a tensile preload.
Section<double> Sample(double scale, double F0 = 0.0) {
  Section<double> s{2.0e3 * scale, 50.0 * scale, 1.0 * scale, 2.3 * scale, 1.0, 0.05};
  s.kx = 3.0;
  s.kz = 2.0;
  s.krz = 0.1;
  s.F0 = F0;
  return s;
}

double RelativeDifference(const Matrix12<double>& a, const Matrix12<double>& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

// Segments are kept to beta L <= 2.5 (kNetworkSubdivisionLambda), where the transfer product
// is of order one; the frequencies below stay there (beta L = 2.4 at the highest).
TEST(NetworkChains, OnePartIsTheMembersOwnDynamicStiffness) {
  for (double F0 : {0.0, 40.0})
    for (double omega : {0.0, 1.0, 5.0, 9.0}) {
      const Section<double> s = Sample(1.0, F0);
      Chain chain;
      chain.parts = {{s, 0.0, 0.8}};
      chain.length = 0.8;
      const Matrix12<double> K = ChainSegmentStiffness(chain, 0.0, 0.8, omega, kAllMotions);
      const Matrix12<double> expected = LocalDynamicStiffness(s, 0.8, omega);
      EXPECT_LT(RelativeDifference(K, expected), 1e-11) << "F0 " << F0 << " omega " << omega;
      // A part cut at 0.3 is the same member.
      Chain cut = chain;
      cut.parts = {{s, 0.0, 0.3}, {s, 0.3, 0.5}};
      EXPECT_LT(
          RelativeDifference(ChainSegmentStiffness(cut, 0.0, 0.8, omega, kAllMotions), expected),
          1e-11)
          << "cut, F0 " << F0 << " omega " << omega;
    }
}

/// The assembled 18 x 18 K of two members (local axes, collinear) and a point element at their
/// joint; DOFs: end a (0..5), joint (6..11), end b (12..17).
Eigen::Matrix<double, 18, 18> Assembled(const Section<double>& a, double la,
                                        const Section<double>& b, double lb,
                                        const ChainPoint& point, double omega) {
  Eigen::Matrix<double, 18, 18> K = Eigen::Matrix<double, 18, 18>::Zero();
  K.block<12, 12>(0, 0) += LocalDynamicStiffness(a, la, omega);
  K.block<12, 12>(6, 6) += LocalDynamicStiffness(b, lb, omega);
  K.block<6, 6>(6, 6) += point.K - omega * omega * point.M;
  return K;
}

/// The same condensed onto the outer nodes: K_oo - K_oi K_ii^-1 K_io.
Matrix12<double> Condensed(const Section<double>& a, double la, const Section<double>& b, double lb,
                           const ChainPoint& point, double omega) {
  const Eigen::Matrix<double, 18, 18> K = Assembled(a, la, b, lb, point, omega);
  std::vector<int> outer, inner;
  for (int i = 0; i < 6; ++i) outer.push_back(i), inner.push_back(6 + i);
  for (int i = 12; i < 18; ++i) outer.push_back(i);
  Eigen::MatrixXd Koo(12, 12), Koi(12, 6), Kii(6, 6);
  for (int r = 0; r < 12; ++r) {
    for (int c = 0; c < 12; ++c) Koo(r, c) = K(outer[r], outer[c]);
    for (int c = 0; c < 6; ++c) Koi(r, c) = K(outer[r], inner[c]);
  }
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) Kii(r, c) = K(inner[r], inner[c]);
  return Koo - Koi * Kii.lu().solve(Koi.transpose());
}

ChainPoint Body(double s) {
  ChainPoint point;
  point.s = s;
  point.M.diagonal() << 0.7, 0.7, 0.7, 0.02, 0.03, 0.04;
  point.K.diagonal() << 5.0, 0.0, 8.0, 0.0, 1.0, 0.5;
  return point;
}

/// Parts a (0.6) and b (0.9) with a body at their joint.
Chain TwoPartsWithABody(const Section<double>& a, const Section<double>& b) {
  Chain chain;
  chain.parts = {{a, 0.0, 0.6}, {b, 0.6, 0.9}};
  chain.points = {Body(0.6)};
  chain.length = 1.5;
  return chain;
}

TEST(NetworkChains, TwoPartsAndABodyAreTheCondensedAssembly) {
  const Section<double> a = Sample(1.0), b = Sample(1.7, 25.0);
  const Chain chain = TwoPartsWithABody(a, b);
  for (double omega : {0.0, 0.5, 1.5, 2.5}) {  // beta L up to 2.37
    const Matrix12<double> K = ChainSegmentStiffness(chain, 0.0, 1.5, omega, kAllMotions);
    EXPECT_LT(RelativeDifference(K, Condensed(a, 0.6, b, 0.9, chain.points[0], omega)), 1e-10)
        << omega;
    // Symmetric, as a stiffness must be.
    EXPECT_LT(RelativeDifference(K, K.transpose()), 1e-11) << omega;
  }
}

TEST(NetworkChains, ClampedCountIsTheSignChangesOfThePoleFactor) {
  // A heavy body between two short parts: the clamped segment has low roots of its own (the
  // body's six motions on the parts' stiffness), where det B changes sign (simple roots), and
  // the count must step there. Up to omega = 8 (beta L = 4.2: beyond the solver's 2.5, still
  // where the transfer is accurate).
  const Section<double> a = Sample(1.0), b = Sample(1.7);
  Chain chain;
  chain.parts = {{a, 0.0, 0.6}, {b, 0.6, 0.9}};
  ChainPoint heavy = Body(0.6);
  heavy.M *= 400.0;
  chain.points = {heavy};
  chain.length = 1.5;
  int changes = 0, steps = 0;
  int previous_sign = ChainSegmentPoleFactor(chain, 0.0, 1.5, 1e-6, kAllMotions).first;
  int previous_count = ChainSegmentClampedCount(chain, 0.0, 1.5, 1e-6, kAllMotions);
  EXPECT_EQ(previous_count, 0);
  for (double omega = 0.01; omega < 8.0; omega += 0.01) {
    const int sign = ChainSegmentPoleFactor(chain, 0.0, 1.5, omega, kAllMotions).first;
    const int count = ChainSegmentClampedCount(chain, 0.0, 1.5, omega, kAllMotions);
    changes += sign != previous_sign;
    steps += count - previous_count;
    EXPECT_GE(count, previous_count) << omega;
    previous_sign = sign;
    previous_count = count;
  }
  EXPECT_GE(changes, 4);
  EXPECT_EQ(steps, changes);
}

TEST(NetworkChains, InteriorDisplacementIsTheCondensedProblems) {
  const Section<double> a = Sample(1.0), b = Sample(1.7, 25.0);
  const Chain chain = TwoPartsWithABody(a, b);
  const double omega = 2.0;
  Vector12<double> d;
  d << 0.1, -0.2, 0.3, 0.05, -0.07, 0.02, -0.1, 0.4, 0.2, -0.03, 0.06, 0.01;
  // The joint's displacement that the condensation eliminated: -K_ii^-1 K_io d.
  const Eigen::Matrix<double, 18, 18> K = Assembled(a, 0.6, b, 0.9, chain.points[0], omega);
  const Eigen::Matrix<double, 6, 6> Kii = K.block<6, 6>(6, 6);
  Eigen::Matrix<double, 6, 12> Kio;
  Kio << K.block<6, 6>(6, 0), K.block<6, 6>(6, 12);
  const Vector6<double> joint = -Kii.lu().solve(Kio * d);
  const Vector6<double> at = ChainSegmentDisplacement(chain, 0.0, 1.5, omega, kAllMotions, d, 0.6);
  EXPECT_LT((at - joint).cwiseAbs().maxCoeff(), 1e-11 * joint.cwiseAbs().maxCoeff())
      << at.transpose() << "\n"
      << joint.transpose();
  // At the ends, the end displacements.
  const Vector6<double> start =
      ChainSegmentDisplacement(chain, 0.0, 1.5, omega, kAllMotions, d, 0.0);
  const Vector6<double> end = ChainSegmentDisplacement(chain, 0.0, 1.5, omega, kAllMotions, d, 1.5);
  EXPECT_LT((start - d.head<6>()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((end - d.tail<6>()).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace holzer
