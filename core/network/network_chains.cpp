#include "core/network/network_chains.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/euler_beam.hpp"
#include "core/network/network_assembly.hpp"

namespace holzer {

namespace {

/// The first part that reaches beyond s0 (parts are in order along the chain): segments read
/// only their own parts, so a chain costs its parts once per evaluation, not once per segment.
size_t FirstPart(const Chain& chain, double s0) {
  const auto it = std::upper_bound(
      chain.parts.begin(), chain.parts.end(), s0,
      [](double s, const ChainPart& part) { return s < part.start + part.length; });
  return std::min(static_cast<size_t>(it - chain.parts.begin()), chain.parts.size() - 1);
}

/// The first point at or after s0.
size_t FirstPoint(const Chain& chain, double s0) {
  return static_cast<size_t>(
      std::lower_bound(chain.points.begin(), chain.points.end(), s0,
                       [](const ChainPoint& point, double s) { return point.s < s; }) -
      chain.points.begin());
}

/// cos(sqrt q) and sin(sqrt q) / sqrt q (cosh and sinh / for q < 0), by their series near 0
/// (exact and smooth through q = 0, the static rod).
template <class T>
void RodFunctions(const T& q, T* c, T* sn) {
  using std::cos;
  using std::cosh;
  using std::sin;
  using std::sinh;
  using std::sqrt;
  if (std::abs(Value(q)) < 1e-2) {
    T term_c = q * 0.0 + 1.0, term_s = q * 0.0 + 1.0;
    *c = term_c;
    *sn = term_s;
    for (int k = 1; k <= 8; ++k) {
      term_c = term_c * (-q) / double((2 * k - 1) * (2 * k));
      term_s = term_s * (-q) / double((2 * k) * (2 * k + 1));
      *c += term_c;
      *sn += term_s;
    }
    return;
  }
  if (Value(q) > 0.0) {
    const T r = sqrt(q);
    *c = cos(r);
    *sn = sin(r) / r;
  } else {
    const T r = sqrt(-q);
    *c = cosh(r);
    *sn = sinh(r) / r;
  }
}

/// Field matrix of one motion over length x of a part (rods in the top-left 2x2 of an
/// identity): bending FieldMatrix (seed 000 eq. 2.7, with foundation and preload), a rod
/// S u'' + (mu omega^2 - k) u = 0 in (u, N): [c, x sn / S; -S a x sn, c] with a = (mu omega^2 -
/// k) / S and c, sn of q = a x^2 (RodFunctions).
template <class T>
Matrix4<T> PartTransfer(const Section<double>& s, MemberMotion p, double x, const T& omega) {
  const T zero = omega * 0.0;
  if (!IsRodMotion(p)) {
    const BendingPlane<double> plane = PlaneOf(s, p);
    const BeamProperties<T> beam{zero + x,       zero + plane.EI, zero + plane.m,
                                 zero + plane.k, zero + plane.F0, zero + plane.G};
    const T length = zero + x;
    return FieldMatrix(beam, omega, length);
  }
  const auto [S, mu, k] = RodOf(s, p);
  const T a = (mu * omega * omega - k) / S;
  T c, sn;
  const T q = a * (x * x);
  RodFunctions(q, &c, &sn);
  Matrix4<T> F;
  for (int r = 0; r < 4; ++r)
    for (int q = 0; q < 4; ++q) F(r, q) = zero + (r == q ? 1.0 : 0.0);
  F(0, 0) = c;
  F(0, 1) = sn * (x / S);
  F(1, 0) = -S * a * x * sn;
  F(1, 1) = c;
  return F;
}

/// P_e = K - omega^2 M of a point in one motion's (w, theta) (rods: (u)), with the selection's
/// signs of end a.
template <class T>
Eigen::Matrix<T, 2, 2> PointBlock(const ChainPoint& point, MemberMotion p, const T& omega) {
  const MotionDofs sel = MotionSelection(p);
  const int n = IsRodMotion(p) ? 1 : 2;
  const T zero = omega * 0.0;
  Eigen::Matrix<T, 2, 2> P;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      if (a >= n || b >= n) {
        P(a, b) = zero;
        continue;
      }
      const int i = sel.index[a], j = sel.index[b];
      P(a, b) = (sel.sign[a] * sel.sign[b]) * (point.K(i, j) - omega * omega * point.M(i, j));
    }
  return P;
}

/// P <- (point matrix) P: the forces jump by the node's point element (see the header).
template <class T>
void ApplyPoint(const ChainPoint& point, MemberMotion p, const T& omega, Matrix4<T>* P) {
  const Eigen::Matrix<T, 2, 2> E = PointBlock(point, p, omega);
  if (IsRodMotion(p)) {
    P->row(1) += E(0, 0) * P->row(0);
    return;
  }
  const Eigen::Matrix<T, 1, 4> w = P->row(0), theta = P->row(1);
  P->row(2) += E(1, 0) * w + E(1, 1) * theta;
  P->row(3) -= E(0, 0) * w + E(0, 1) * theta;
}

/// The transfer of one motion over [s0, s) of the chain: parts and points in order.
template <class T>
Matrix4<T> MotionTransfer(const Chain& chain, double s0, double s, const T& omega, MemberMotion p) {
  const T zero = omega * 0.0;
  Matrix4<T> P;
  for (int r = 0; r < 4; ++r)
    for (int q = 0; q < 4; ++q) P(r, q) = zero + (r == q ? 1.0 : 0.0);
  size_t next = FirstPoint(chain, s0);
  for (size_t i = FirstPart(chain, s0); i < chain.parts.size(); ++i) {
    const ChainPart& part = chain.parts[i];
    if (part.start > s) break;
    const double a = std::max(part.start, s0), b = std::min(part.start + part.length, s);
    if (b < a) continue;
    for (; next < chain.points.size() && chain.points[next].s <= a && chain.points[next].s < s;
         ++next)
      ApplyPoint(chain.points[next], p, omega, &P);
    if (b > a) P = Matrix4<T>(PartTransfer(part.section, p, b - a, omega) * P);
  }
  return P;
}

/// Per motion, the segment's end-force block from its transfer P (see the header): 4x4 in
/// (w_a, theta_a, w_b, theta_b), rods 2x2 in the top-left.
template <class T>
Matrix4<T> StiffnessFromTransfer(const Matrix4<T>& P, MemberMotion p, const T& zero) {
  Matrix4<T> K;
  for (int r = 0; r < 4; ++r)
    for (int q = 0; q < 4; ++q) K(r, q) = zero;
  if (IsRodMotion(p)) {
    const T a = P(0, 0), b = P(0, 1), c = P(1, 0), d = P(1, 1);
    K(0, 0) = a / b;
    K(0, 1) = -1.0 / b;
    K(1, 0) = c - d * a / b;
    K(1, 1) = d / b;
    return K;
  }
  using M2 = Eigen::Matrix<T, 2, 2>;
  const M2 A = P.template topLeftCorner<2, 2>(), B = P.template topRightCorner<2, 2>();
  const M2 C = P.template bottomLeftCorner<2, 2>(), D = P.template bottomRightCorner<2, 2>();
  const T det = B(0, 0) * B(1, 1) - B(0, 1) * B(1, 0);
  M2 Binv;
  Binv << B(1, 1) / det, -B(0, 1) / det, -B(1, 0) / det, B(0, 0) / det;
  // (M, V) -> (V, -M) at end a, (M, V) -> (-V, M) at end b.
  const M2 fa_ua = -(Binv * A), fa_ub = Binv;
  const M2 fb_ua = C + D * fa_ua, fb_ub = D * Binv;
  for (int c = 0; c < 2; ++c) {
    K(0, c) = fa_ua(1, c);
    K(1, c) = -fa_ua(0, c);
    K(0, c + 2) = fa_ub(1, c);
    K(1, c + 2) = -fa_ub(0, c);
    K(2, c) = -fb_ua(1, c);
    K(3, c) = fb_ua(0, c);
    K(2, c + 2) = -fb_ub(1, c);
    K(3, c + 2) = fb_ub(0, c);
  }
  return K;
}

/// The parts' overlaps with [s0, s1] in order: (part index, length).
std::vector<std::pair<int, double>> Overlaps(const Chain& chain, double s0, double s1) {
  std::vector<std::pair<int, double>> out;
  for (size_t i = FirstPart(chain, s0); i < chain.parts.size(); ++i) {
    const ChainPart& part = chain.parts[i];
    if (part.start > s1) break;
    const double a = std::max(part.start, s0), b = std::min(part.start + part.length, s1);
    if (b > a) out.push_back({static_cast<int>(i), b - a});
  }
  return out;
}

}  // namespace

bool ChainableSection(const Section<double>& s, const MotionSet& motions) {
  if (s.omega_a != 0.0 || s.omega_t != 0.0) return false;
  if (motions[static_cast<int>(MemberMotion::kBendingX)] && s.kGAx > 0.0) return false;
  if (motions[static_cast<int>(MemberMotion::kBendingY)] && s.kGAy > 0.0) return false;
  return true;
}

bool PointDecouplesMotions(const Matrix6<double>& K, const Matrix6<double>& M,
                           const MotionSet& motions) {
  // End a's DOFs of the solved motions (-1: a DOF no solved motion moves).
  const std::array<MemberMotion, 12> of = LocalDofMotions();
  std::array<int, 6> motion_of;
  for (int i = 0; i < 6; ++i) motion_of[i] = motions[static_cast<int>(of[i])] ? int(of[i]) : -1;
  const double scale_k = K.cwiseAbs().maxCoeff(), scale_m = M.cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      if (motion_of[i] < 0 || motion_of[j] < 0 || motion_of[i] == motion_of[j]) continue;
      if (std::abs(K(i, j)) > 1e-12 * scale_k || std::abs(M(i, j)) > 1e-12 * scale_m) return false;
    }
  return true;
}

namespace {

/// The index of the part that holds all of [s0, s1] when no point lies in [s0, s1), else -1.
int SinglePart(const Chain& chain, double s0, double s1) {
  const size_t point = FirstPoint(chain, s0);
  if (point < chain.points.size() && chain.points[point].s < s1) return -1;
  const size_t i = FirstPart(chain, s0);
  const ChainPart& part = chain.parts[i];
  return part.start <= s0 && part.start + part.length >= s1 ? static_cast<int>(i) : -1;
}

}  // namespace

template <class T>
Matrix12<T> ChainSegmentStiffness(const Chain& chain, double s0, double s1, const T& omega,
                                  const MotionSet& motions) {
  const T zero = omega * 0.0;
  if (const int part = SinglePart(chain, s0, s1); part >= 0) {
    const auto constant = [&zero](double v) { return T(zero + v); };
    const T length = constant(s1 - s0);
    return LocalDynamicStiffness(MapSection<T>(chain.parts[part].section, constant), length, omega,
                                 motions);
  }
  Matrix12<T> K;
  for (int r = 0; r < 12; ++r)
    for (int c = 0; c < 12; ++c) K(r, c) = zero;
  for (int p = 0; p < kMemberMotions; ++p) {
    if (!motions[p]) continue;
    const auto motion = static_cast<MemberMotion>(p);
    const Matrix4<T> P = MotionTransfer(chain, s0, s1, omega, motion);
    AddMotionBlock(motion, StiffnessFromTransfer(P, motion, zero), &K);
  }
  return K;
}

namespace {

/// Conjugate points in (g0, g1) of one motion, no point element inside (Morse's index theorem:
/// the clamped-clamped frequencies below omega of [g0, g1]): zeros of det B(s) of the solution
/// clamped at g0, B from the transfer (no assembled short member rounds it), sampled at steps
/// of (wave number) x step <= 0.5, far below the distance between conjugate points of a part
/// (at least pi / wave number). *transfer receives the transfer over [g0, g1] (its product of
/// the steps), from which the group's end-force blocks come.
int ConjugatePoints(const Chain& chain, double g0, double g1, double omega, MemberMotion motion,
                    const MotionSet& motions, Matrix4<double>* transfer) {
  int count = 0;
  Matrix4<double> P = Matrix4<double>::Identity();
  int sign = 1;  // det B > 0 just after g0 (x^4 / (12 EI^2), or x / S for a rod)
  for (size_t i = FirstPart(chain, g0); i < chain.parts.size(); ++i) {
    const ChainPart& part = chain.parts[i];
    if (part.start > g1) break;
    const double a = std::max(part.start, g0), b = std::min(part.start + part.length, g1);
    if (b <= a) continue;
    double wave;
    if (IsRodMotion(motion)) {
      const auto [S, mu, k] = RodOf(part.section, motion);
      wave = std::sqrt(std::abs(mu * omega * omega - k) / S);
    } else {
      wave = NetworkBendingWaveLength(part.section, 1.0, omega, motions);
    }
    const int steps = std::max(1, static_cast<int>(std::ceil(wave * (b - a) / 0.5)));
    const Matrix4<double> F = PartTransfer(part.section, motion, (b - a) / steps, omega);
    for (int k = 0; k < steps; ++k) {
      P = F * P;
      const double det = IsRodMotion(motion) ? P(0, 1) : P(0, 2) * P(1, 3) - P(0, 3) * P(1, 2);
      if ((det < 0.0) != (sign < 0)) ++count, sign = -sign;
    }
  }
  *transfer = P;
  return count;
}

/// Negative eigenvalues of the symmetric n x n (n = 1, 2) top-left block of D.
int NegativeEigenvalues(const Eigen::Matrix2d& D, int n) {
  if (n == 1) return D(0, 0) < 0.0 ? 1 : 0;
  const double det = D(0, 0) * D(1, 1) - D(0, 1) * D(1, 0), trace = D(0, 0) + D(1, 1);
  if (det < 0.0) return 1;
  return det > 0.0 && trace < 0.0 ? 2 : 0;
}

}  // namespace

int ChainSegmentClampedCount(const Chain& chain, double s0, double s1, double omega,
                             const MotionSet& motions) {
  if (const int part = SinglePart(chain, s0, s1); part >= 0)
    return LocalClampedEndCount(chain.parts[part].section, s1 - s0, omega, motions);
  // Wittrick-Williams within the segment: the groups between its interior nodes with point
  // elements, each clamped (ConjugatePoints), plus the inertia of those nodes' stiffness with
  // the segment's ends clamped (block LDL^T over the nodes, each group's end-force blocks from
  // its transfer). The nodes with points are the only ones assembled: a run of short members
  // between them is one group.
  std::vector<double> cuts{s0};
  for (size_t k = FirstPoint(chain, s0); k < chain.points.size() && chain.points[k].s < s1; ++k)
    if (chain.points[k].s > s0) cuts.push_back(chain.points[k].s);
  cuts.push_back(s1);
  int count = 0;
  for (int p = 0; p < kMemberMotions; ++p) {
    if (!motions[p]) continue;
    const auto motion = static_cast<MemberMotion>(p);
    const int n = IsRodMotion(motion) ? 1 : 2;
    std::vector<Matrix4<double>> group;
    for (size_t g = 0; g + 1 < cuts.size(); ++g) {
      Matrix4<double> P;
      count += ConjugatePoints(chain, cuts[g], cuts[g + 1], omega, motion, motions, &P);
      group.push_back(StiffnessFromTransfer(P, motion, 0.0));
    }
    Eigen::Matrix2d previous_inverse = Eigen::Matrix2d::Zero(), coupling = Eigen::Matrix2d::Zero();
    size_t point = FirstPoint(chain, s0);
    for (size_t j = 1; j + 1 < cuts.size(); ++j) {
      // Node j between group j - 1 (its end b) and group j (its end a), with its point.
      while (chain.points[point].s < cuts[j]) ++point;
      Eigen::Matrix2d D = Eigen::Matrix2d::Zero();
      D.topLeftCorner(n, n) = group[j - 1].block(n, n, n, n) + group[j].block(0, 0, n, n) +
                              PointBlock(chain.points[point], motion, omega).topLeftCorner(n, n);
      if (j > 1)
        D.topLeftCorner(n, n) -= coupling.topLeftCorner(n, n).transpose() *
                                 previous_inverse.topLeftCorner(n, n) *
                                 coupling.topLeftCorner(n, n);
      count += NegativeEigenvalues(D, n);
      previous_inverse.setZero();
      previous_inverse.topLeftCorner(n, n) = D.topLeftCorner(n, n).inverse();
      coupling.setZero();
      coupling.topLeftCorner(n, n) = group[j].block(0, n, n, n);
    }
  }
  return count;
}

std::pair<int, double> ChainSegmentPoleFactor(const Chain& chain, double s0, double s1,
                                              double omega, const MotionSet& motions) {
  if (const int part = SinglePart(chain, s0, s1); part >= 0)
    return MemberRodDeterminant(chain.parts[part].section, MemberFrame{s1 - s0, motions}, omega);
  const std::vector<std::pair<int, double>> overlaps = Overlaps(chain, s0, s1);
  if (overlaps.empty()) return {1, 0.0};
  const Section<double>& first = chain.parts[overlaps[0].first].section;
  const double L = s1 - s0;
  int sign = 1;
  double log_abs = 0.0;
  for (int p = 0; p < kMemberMotions; ++p) {
    if (!motions[p]) continue;
    const auto motion = static_cast<MemberMotion>(p);
    const Matrix4<double> P = MotionTransfer(chain, s0, s1, omega, motion);
    double value;
    if (IsRodMotion(motion)) {
      value = P(0, 1) * RodOf(first, motion).S / L;
    } else {
      const double EI = PlaneOf(first, motion).EI;
      value = (P(0, 2) * P(1, 3) - P(0, 3) * P(1, 2)) * 12.0 * EI * EI / (L * L * L * L);
    }
    if (value == 0.0 || !std::isfinite(value)) return {0, -INFINITY};
    if (value < 0.0) sign = -sign;
    log_abs += std::log(std::abs(value));
  }
  return {sign, log_abs};
}

Vector6<double> ChainSegmentDisplacement(const Chain& chain, double s0, double s1, double omega,
                                         const MotionSet& motions, const Vector12<double>& d_local,
                                         double s) {
  Vector6<double> out = Vector6<double>::Zero();
  for (int p = 0; p < kMemberMotions; ++p) {
    if (!motions[p]) continue;
    const auto motion = static_cast<MemberMotion>(p);
    const MotionDofs sel = MotionSelection(motion);
    const Matrix4<double> P = MotionTransfer(chain, s0, s1, omega, motion);
    const Matrix4<double> Ps = MotionTransfer(chain, s0, s, omega, motion);
    const Vector4<double> d = MotionDisplacements(motion, d_local);
    if (IsRodMotion(motion)) {
      const double N = (d(1) - P(0, 0) * d(0)) / P(0, 1);
      out(sel.index[0]) = Ps(0, 0) * d(0) + Ps(0, 1) * N;
      continue;
    }
    const Eigen::Vector2d ua = d.head<2>(), ub = d.tail<2>();
    const Eigen::Vector2d fa =
        P.topRightCorner<2, 2>().inverse() * (ub - P.topLeftCorner<2, 2>() * ua);
    Vector4<double> za;
    za << ua, fa;
    const Vector4<double> z = Ps * za;
    for (int a = 0; a < 2; ++a) out(sel.index[a]) = sel.sign[a] * z(a);
  }
  return out;
}

HOLZER_INSTANTIATE(HOLZER_NETWORK_CHAIN_INSTANCES, double)
HOLZER_INSTANTIATE(HOLZER_NETWORK_CHAIN_INSTANCES, Dual)
// The extended-precision quotient of NetworkOperator::StrainFormQuotient.
template Matrix12<long double> ChainSegmentStiffness(const Chain&, double, double,
                                                     const long double&, const MotionSet&);

}  // namespace holzer
