// Roots of long chains of distinct members against an independent 50-digit reference (issue 13):
// a cantilever of 1000 members whose EI, m and length all differ, with a body and a spring at
// every node. The reference assembles the same model in 50-digit arithmetic (Boost's
// cpp_bin_float_50) from the textbook closed forms of the Euler member's dynamic stiffness
// (f1..f6 in cos, sin, cosh, sinh), and counts the roots below omega by the inertia of its
// block LDL^T (Wittrick-Williams with J0 = 0: every member has beta l < 4.73). Each root of the
// double-precision engine is certified by the counts at omega (1 -+ 1e-10), and a few are
// located by bisection on the 50-digit count to compare their stated precision with the error.
#include <gtest/gtest.h>

#include <array>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "core/frequencies.hpp"
#include "core/model.hpp"
#include "core/reference_models.hpp"

namespace holzer {
namespace {

using Real = boost::multiprecision::cpp_bin_float_50;

/// The test model: members i = 0..n-1 from node i to i + 1, clamped at node 0; at every node
/// j = 1..n a body (m_j, J_j at the node) with a grounding spring kw_j on w.
Model<double> DistinctChain(int n) {
  Model<double> model;
  model.name = "distinct chain";
  for (int i = 0; i <= n; ++i) model.AddNode("n" + std::to_string(i));
  for (int i = 0; i < n; ++i) {
    const BeamProperties<double> beam{(1.0 + 0.2 * std::sin(i)) / n, 1.0 + 0.3 * std::sin(1.7 * i),
                                      1.0 + 0.25 * std::cos(2.3 * i)};
    model.members.push_back({"b" + std::to_string(i), i, i + 1, beam});
  }
  for (int j = 1; j <= n; ++j) {
    BodyProperties<double> body{1e-3 * (1.0 + 0.5 * std::sin(3.1 * j)),
                                1e-9 * (1.0 + 0.5 * std::cos(double(j))), 0.0, 0.0};
    body.kw = 10.0 * (1.0 + 0.5 * std::cos(0.7 * j));
    model.bodies.push_back({"p" + std::to_string(j), j, body});
  }
  model.supports.push_back({0, SupportKind::kClamped});
  return model;
}

using Block = std::array<Real, 4>;  // a 2x2 block (a, b; c, d)

/// 50-digit dynamic stiffness of an Euler member, end forces on (w_a, theta_a, w_b, theta_b):
/// EI / L^3 [f1, L f2, -f4, L f5; L f2, L^2 f3, -L f5, L^2 f6; -f4, -L f5, f1, -L f2;
/// L f5, L^2 f6, -L f2, L^2 f3], delta = 1 - cos l cosh l,
/// f1 = l^3 (cos sinh + sin cosh) / delta, f2 = l^2 sin sinh / delta,
/// f3 = l (sin cosh - cos sinh) / delta, f4 = l^3 (sin + sinh) / delta,
/// f5 = l^2 (cosh - cos) / delta, f6 = l (sinh - sin) / delta (l = beta L).
struct MemberBlocks {
  Block aa, ab, bb;
};
MemberBlocks Stiffness(const BeamProperties<double>& p, const Real& omega) {
  const Real L = p.L, EI = p.EI, m = p.m;
  const Real l = L * sqrt(sqrt(m * omega * omega / EI));
  const Real c = cos(l), s = sin(l), ch = cosh(l), sh = sinh(l);
  const Real delta = 1 - c * ch;
  const Real f1 = l * l * l * (c * sh + s * ch) / delta, f2 = l * l * s * sh / delta;
  const Real f3 = l * (s * ch - c * sh) / delta, f4 = l * l * l * (s + sh) / delta;
  const Real f5 = l * l * (ch - c) / delta, f6 = l * (sh - s) / delta;
  const Real k = EI / (L * L * L);
  MemberBlocks out;
  out.aa = {k * f1, k * L * f2, k * L * f2, k * L * L * f3};
  out.ab = {-k * f4, k * L * f5, -k * L * f5, k * L * L * f6};
  out.bb = {k * f1, -k * L * f2, -k * L * f2, k * L * L * f3};
  return out;
}

/// Roots of the model below omega: negative eigenvalues of the 50-digit K (nodes 1..n, block
/// tridiagonal) by block LDL^T.
int ReferenceCount(const Model<double>& model, const Real& omega) {
  const int n = static_cast<int>(model.members.size());
  int count = 0;
  Block previous_inverse{}, coupling{};
  MemberBlocks current = Stiffness(model.members[0].beam, omega);
  for (int j = 1; j <= n; ++j) {
    const BodyProperties<double>& b = model.bodies[j - 1].body;
    Block D = current.bb;
    D[0] += Real(b.kw) - omega * omega * Real(b.m);
    D[3] -= omega * omega * Real(b.J);
    MemberBlocks next;
    if (j < n) {
      next = Stiffness(model.members[j].beam, omega);
      for (int e = 0; e < 4; ++e) D[e] += next.aa[e];
    }
    if (j > 1) {
      // D -= C^T P^-1 C with C the coupling of node j - 1 to node j.
      const Block& C = coupling;
      const Block& P = previous_inverse;
      const Real pc0 = P[0] * C[0] + P[1] * C[2], pc1 = P[0] * C[1] + P[1] * C[3];
      const Real pc2 = P[2] * C[0] + P[3] * C[2], pc3 = P[2] * C[1] + P[3] * C[3];
      D[0] -= C[0] * pc0 + C[2] * pc2;
      D[1] -= C[0] * pc1 + C[2] * pc3;
      D[2] -= C[1] * pc0 + C[3] * pc2;
      D[3] -= C[1] * pc1 + C[3] * pc3;
    }
    const Real det = D[0] * D[3] - D[1] * D[2], trace = D[0] + D[3];
    count += det < 0 ? 1 : (trace < 0 ? 2 : 0);
    previous_inverse = {D[3] / det, -D[1] / det, -D[2] / det, D[0] / det};
    coupling = next.ab;
    current = next;
  }
  return count;
}

TEST(ChainReference, ThousandDistinctMembersWithBodiesAndSpringsHaveTheir100RootsTo1eMinus10) {
  const Model<double> model = DistinctChain(1000);
  const FrequencyResult r = NaturalFrequencies(model, {100});
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  ASSERT_EQ(r.omega.size(), 100u);
  for (const Member<double>& m : model.members)
    ASSERT_LT(std::sqrt(std::sqrt(BeamFrequencyParameter(m.beam, r.omega.back()))), 4.0);
  // Certificate: exactly i - 1 roots below omega_i (1 - 1e-10), at least i below (1 + 1e-10).
  for (int i = 1; i <= 100; ++i) {
    const Real w = r.omega[i - 1];
    EXPECT_EQ(ReferenceCount(model, w * (1 - Real(1e-10))), i - 1) << "root " << i;
    EXPECT_GE(ReferenceCount(model, w * (1 + Real(1e-10))), i) << "root " << i;
  }
  // A few roots located in 50 digits (bisection on the count to 1e-15): the stated precision b
  // covers the error, and is not far above it (b <= 10 max(err, 10 u), u = eps / 2).
  double worst_ratio = 0.0, worst_error = 0.0;
  for (int i : {1, 2, 10, 50, 100}) {
    Real lo = r.omega[i - 1] * (1 - Real(1e-9)), hi = r.omega[i - 1] * (1 + Real(1e-9));
    ASSERT_EQ(ReferenceCount(model, lo), i - 1);
    ASSERT_EQ(ReferenceCount(model, hi), i);
    while ((hi - lo) / hi > Real(1e-16)) {
      const Real mid = (lo + hi) / 2;
      (ReferenceCount(model, mid) < i ? lo : hi) = mid;
    }
    const double exact = static_cast<double>((lo + hi) / 2);
    const double error = std::abs(r.omega[i - 1] - exact) / exact;
    const double stated = r.relative_precision[i - 1];
    const double u = 0.5 * std::numeric_limits<double>::epsilon();
    EXPECT_LE(error, stated) << "root " << i;
    EXPECT_LE(stated, 10.0 * std::max(error, 10.0 * u)) << "root " << i;
    worst_ratio = std::max(worst_ratio, stated / std::max(error, 10.0 * u));
    worst_error = std::max(worst_error, error);
    std::printf("root %3d: %.15g rad/s, error %.2e, stated %.2e\n", i, exact, error, stated);
  }
  std::printf("worst error %.2e, worst stated / max(error, 10 u) %.2f, %d evaluations\n",
              worst_error, worst_ratio, r.evaluations);
}

TEST(ChainReference, HundredThousandMembersStillAnswer) {
  // EI alternating 1 and 1 + 1e-9 (no uniform merge): the cantilever with the harmonic mean
  // of EI, to the homogenisation error 1e-9 l / L = 1e-14, and of the length the model has:
  // its nodes lie at the running sums of the members' lengths 1e-5, whose total misses 1 by
  // -1.9e-12 (and the roots, as L^-2, by 3.8e-12).
  const int n = 100000;
  Model<double> model = UniformCantilever(n, 1.0, 1.0, 1.0);
  for (int i = 1; i < n; i += 2) model.members[i].beam.EI = 1.0 + 1e-9;
  const double EI = 2.0 / (1.0 + 1.0 / (1.0 + 1e-9));
  double L = 0.0;
  for (const Member<double>& m : model.members) L += m.beam.L;
  const FrequencyResult r = NaturalFrequencies(model, {5});
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  const double roots[] = {1.8751040687119611, 4.6940911329741745, 7.8547574382376126,
                          10.995540734875467, 14.137168391046471};
  for (int k = 0; k < 5; ++k) {
    const double exact = roots[k] * roots[k] * std::sqrt(EI) / (L * L);
    EXPECT_LT(std::abs(r.omega[k] / exact - 1.0), 1e-8) << k;   // the goal
    EXPECT_LT(std::abs(r.omega[k] / exact - 1.0), 1e-13) << k;  // measured
    std::printf("root %d: error %.2e, stated %.2e\n", k + 1, std::abs(r.omega[k] / exact - 1.0),
                r.relative_precision[k]);
  }
}

}  // namespace
}  // namespace holzer
