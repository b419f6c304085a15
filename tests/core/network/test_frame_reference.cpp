// The stated precision of every root against an independent 50-digit reference on 3-D frames
// (issue 13): a tripod, a box frame and small random frames of long slender members whose EA is
// far above EI / L^2, where the rounding of K(omega) is set by the axial terms. The reference
// assembles the same frames in 50-digit arithmetic (Boost's cpp_bin_float_50) from the textbook
// closed forms (rods: x cot x, x csc x; Euler bending: f1..f6 in cos, sin, cosh, sinh), counts
// the roots below omega by Wittrick-Williams (the members' clamped-clamped counts plus the
// negative pivots of its LDL^T), and locates each root by Illinois steps on det K inside a
// bracket the count certifies. Checked: the count of roots, each root's error err <= the stated
// precision b, and b <= 10 max(err, 10 u) (u = eps / 2), the worst ratio printed.
#include <gtest/gtest.h>

#include <array>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/network/network_operator.hpp"

namespace holzer {
namespace {

using Real = boost::multiprecision::cpp_bin_float_50;
using RealVector3 = std::array<Real, 3>;

/// The frame's free DOFs (node, component) -> index, -1 where a support holds it.
std::vector<std::array<int, 6>> FreeDofs(const Network<double>& net, int* n) {
  std::vector<std::array<int, 6>> dof(net.nodes.size());
  for (auto& d : dof) d.fill(0);
  for (const NetworkSupport& s : net.supports)
    for (int c = 0; c < 6; ++c)
      if (s.fixed[c]) dof[s.node][c] = -1;
  *n = 0;
  for (auto& d : dof)
    for (int& i : d) i = i < 0 ? -1 : (*n)++;
  return dof;
}

/// A rod's end stiffness S / L (x cot x, -x csc x), x = omega L sqrt(mu / S).
std::array<Real, 2> Rod(double S, double mu, double L, const Real& omega) {
  const Real x = omega * L * sqrt(Real(mu) / S);
  return {Real(S) / L * x * cos(x) / sin(x), -Real(S) / L * x / sin(x)};
}

/// Euler bending on (w_a, theta_a, w_b, theta_b), theta = dw/dz:
/// EI / L^3 [f1, L f2, -f4, L f5; L f2, L^2 f3, -L f5, L^2 f6; -f4, -L f5, f1, -L f2;
/// L f5, L^2 f6, -L f2, L^2 f3], delta = 1 - cos l cosh l, f1 = l^3 (c sh + s ch) / delta,
/// f2 = l^2 s sh / delta, f3 = l (s ch - c sh) / delta, f4 = l^3 (s + sh) / delta,
/// f5 = l^2 (ch - c) / delta, f6 = l (sh - s) / delta (l = beta L).
std::array<std::array<Real, 4>, 4> Bending(double EI, double m, double L, const Real& omega) {
  const Real l = L * sqrt(sqrt(m * omega * omega / EI));
  const Real c = cos(l), s = sin(l), ch = cosh(l), sh = sinh(l), delta = 1 - c * ch;
  const Real f1 = l * l * l * (c * sh + s * ch) / delta, f2 = l * l * s * sh / delta;
  const Real f3 = l * (s * ch - c * sh) / delta, f4 = l * l * l * (s + sh) / delta;
  const Real f5 = l * l * (ch - c) / delta, f6 = l * (sh - s) / delta;
  const Real k = Real(EI) / (Real(L) * L * L), Lr = L;
  return {{{k * f1, k * Lr * f2, -k * f4, k * Lr * f5},
           {k * Lr * f2, k * Lr * Lr * f3, -k * Lr * f5, k * Lr * Lr * f6},
           {-k * f4, -k * Lr * f5, k * f1, -k * Lr * f2},
           {k * Lr * f5, k * Lr * Lr * f6, -k * Lr * f2, k * Lr * Lr * f3}}};
}

/// Clamped-clamped roots below omega of one member: bending i - (1 - (-1)^i sgn(1 - cos l
/// cosh l)) / 2 per plane (i = floor(l / pi)), rods floor(x / pi).
int ClampedCount(const Section<double>& s, double L, const Real& omega) {
  int count = 0;
  for (double EI : {s.EIx, s.EIy}) {
    const Real l = L * sqrt(sqrt(s.m * omega * omega / EI));
    const int i = static_cast<int>(floor(l / boost::math::constants::pi<Real>()));
    const int sign = 1 - cos(l) * cosh(l) > 0 ? 1 : -1;
    count += i - (1 - (i % 2 == 0 ? 1 : -1) * sign) / 2;
  }
  for (auto [S, mu] : {std::pair{s.EA, s.m}, std::pair{s.GJ, s.Ip}})
    count += static_cast<int>(
        floor(omega * L * sqrt(Real(mu) / S) / boost::math::constants::pi<Real>()));
  return count;
}

/// The 50-digit frame: K(omega) on the free DOFs, its count and determinant.
class ReferenceFrame {
 public:
  explicit ReferenceFrame(const Network<double>& net) : net_(net), dof_(FreeDofs(net, &n_)) {}

  struct Evaluation {
    int count;  // roots below omega
    int clamped;
    Real det;
  };

  Evaluation Evaluate(const Real& omega) const {
    std::vector<Real> K(n_ * n_, Real(0));
    int clamped = 0;
    for (const NetworkMember<double>& m : net_.members) {
      const Eigen::Vector3d pa = net_.nodes[m.node_a].x, pb = net_.nodes[m.node_b].x;
      RealVector3 ez, ex, ey;
      Real L2 = 0, rz = 0;
      for (int c = 0; c < 3; ++c) ez[c] = Real(pb(c)) - pa(c), L2 += ez[c] * ez[c];
      const Real L = sqrt(L2);
      for (int c = 0; c < 3; ++c) ez[c] /= L, rz += ez[c] * m.ref(c);
      Real n2 = 0;
      for (int c = 0; c < 3; ++c) ex[c] = m.ref(c) - rz * ez[c], n2 += ex[c] * ex[c];
      for (int c = 0; c < 3; ++c) ex[c] /= sqrt(n2);
      ey = {ez[1] * ex[2] - ez[2] * ex[1], ez[2] * ex[0] - ez[0] * ex[2],
            ez[0] * ex[1] - ez[1] * ex[0]};
      const double Ld = static_cast<double>(L);
      clamped += ClampedCount(m.section, Ld, omega);
      // Local 12x12: (ux, uy, uz, rx, ry, rz) at a, then at b.
      std::array<std::array<Real, 12>, 12> k{};
      const auto rod = [&](double S, double mu, int i) {
        const std::array<Real, 2> r = Rod(S, mu, Ld, omega);
        k[i][i] += r[0], k[i + 6][i + 6] += r[0], k[i][i + 6] += r[1], k[i + 6][i] += r[1];
      };
      rod(m.section.EA, m.section.m, 2);
      rod(m.section.GJ, m.section.Ip, 5);
      // x-z plane: (w, theta) = (ux, +ry); y-z plane: (uy, -rx).
      const auto plane = [&](double EI, int w, int theta, int sign) {
        const auto b = Bending(EI, m.section.m, Ld, omega);
        const int idx[4] = {w, theta, w + 6, theta + 6};
        const int sg[4] = {1, sign, 1, sign};
        for (int i = 0; i < 4; ++i)
          for (int j = 0; j < 4; ++j) k[idx[i]][idx[j]] += sg[i] * sg[j] * b[i][j];
      };
      plane(m.section.EIx, 0, 4, 1);
      plane(m.section.EIy, 1, 3, -1);
      // Global: d_local = blockdiag(R, R, R, R) d_global, R's rows e_x, e_y, e_z.
      const RealVector3* R[3] = {&ex, &ey, &ez};
      std::array<std::array<Real, 12>, 12> kt{};  // k T
      for (int i = 0; i < 12; ++i)
        for (int j = 0; j < 12; ++j) {
          Real sum = 0;
          for (int c = 0; c < 3; ++c) sum += k[i][3 * (j / 3) + c] * (*R[c])[j % 3];
          kt[i][j] = sum;
        }
      int g[12];
      for (int c = 0; c < 6; ++c) g[c] = dof_[m.node_a][c], g[c + 6] = dof_[m.node_b][c];
      for (int i = 0; i < 12; ++i) {
        if (g[i] < 0) continue;
        for (int j = 0; j < 12; ++j) {
          if (g[j] < 0) continue;
          Real sum = 0;
          for (int c = 0; c < 3; ++c) sum += (*R[c])[i % 3] * kt[3 * (i / 3) + c][j];
          K[g[i] * n_ + g[j]] += sum;
        }
      }
    }
    // LDL^T without pivoting (50 digits: no pivot comes near the working precision's noise
    // away from a root): the negative pivots are the inertia, their product det K.
    int negative = 0;
    Real det = 1;
    for (int p = 0; p < n_; ++p) {
      const Real d = K[p * n_ + p];
      det *= d;
      if (d < 0) ++negative;
      for (int i = p + 1; i < n_; ++i) {
        const Real f = K[i * n_ + p] / d;
        if (f == 0) continue;
        for (int j = p + 1; j < n_; ++j) K[i * n_ + j] -= f * K[p * n_ + j];
      }
    }
    return {clamped + negative, clamped, det};
  }

  /// Root `index` (1-based, ascending) near omega: the count brackets it within
  /// omega (1 -+ width); Illinois steps on det K (no member pole inside: equal clamped counts)
  /// or bisection on the count narrow the bracket to 1e-24.
  Real Root(int index, double omega, double width) const {
    Real lo = Real(omega) * (1 - Real(width)), hi = Real(omega) * (1 + Real(width));
    Evaluation elo = Evaluate(lo), ehi = Evaluate(hi);
    EXPECT_EQ(elo.count, index - 1) << "below root " << index;
    EXPECT_GE(ehi.count, index) << "above root " << index;
    if (elo.count != index - 1 || ehi.count < index) return Real(0);
    const bool simple = ehi.count == index && elo.clamped == ehi.clamped;
    Real flo = elo.det, fhi = ehi.det;
    int side = 0;
    for (int it = 0; it < 400 && (hi - lo) / hi > Real(1e-24); ++it) {
      Real mid = (lo + hi) / 2;
      if (simple) {
        mid = hi - fhi * (hi - lo) / (fhi - flo);
        if (!(mid > lo && mid < hi)) mid = (lo + hi) / 2;
      }
      const Evaluation e = Evaluate(mid);
      if (e.count < index) {
        lo = mid, flo = e.det;
        if (side == -1) fhi /= 2;
        side = -1;
      } else {
        hi = mid, fhi = e.det;
        if (side == 1) flo /= 2;
        side = 1;
      }
    }
    return (lo + hi) / 2;
  }

  int Count(double omega) const { return Evaluate(Real(omega)).count; }

 private:
  const Network<double>& net_;
  int n_ = 0;
  std::vector<std::array<int, 6>> dof_;
};

/// A slender tube-like section: EI about 1, EA = ratio EI / L^2, GJ = 0.8 EI.
Section<double> Slender(double EI, double ratio, double L, double aspect) {
  return {ratio * EI / (L * L), 0.8 * EI, EI, aspect * EI, 1.0, 0.05};
}

NetworkSupport Clamp(int node) {
  NetworkSupport s;
  s.node = node;
  s.fixed.fill(true);
  return s;
}

void AddMember(Network<double>& net, int a, int b, const Section<double>& s,
               const Eigen::Vector3d& ref) {
  net.members.push_back({"m" + std::to_string(net.members.size()), a, b, s, ref,
                         Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
}

/// Three legs of unequal lengths from clamped feet to a free apex.
Network<double> Tripod(double ratio) {
  Network<double> net;
  net.nodes = {{"apex", {0.1, -0.05, 2.0}},
               {"f0", {1.0, 0.0, 0.0}},
               {"f1", {-0.6, 0.9, 0.05}},
               {"f2", {-0.45, -1.1, -0.1}}};
  for (int f = 1; f <= 3; ++f) {
    const double L = (net.nodes[f].x - net.nodes[0].x).norm();
    AddMember(net, f, 0, Slender(1.0 + 0.13 * f, ratio, L, 1.0 + 0.4 * f), {0.3, 1.0, 0.2 * f});
    net.supports.push_back(Clamp(f));
  }
  return net;
}

/// A rectangular box frame: four clamped columns and the four beams of the top.
Network<double> BoxFrame(double ratio) {
  Network<double> net;
  const double a = 1.0, b = 1.3, h = 1.7;
  const Eigen::Vector3d corner[4] = {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}};
  for (int i = 0; i < 4; ++i) net.nodes.push_back({"base" + std::to_string(i), corner[i]});
  for (int i = 0; i < 4; ++i)
    net.nodes.push_back({"top" + std::to_string(i), corner[i] + Eigen::Vector3d(0, 0, h)});
  for (int i = 0; i < 4; ++i) {
    AddMember(net, i, i + 4, Slender(1.0 + 0.1 * i, ratio, h, 1.5), {1.0, 0.2, 0.0});
    net.supports.push_back(Clamp(i));
  }
  for (int i = 0; i < 4; ++i) {
    const double L = i % 2 == 0 ? a : b;
    AddMember(net, 4 + i, 4 + (i + 1) % 4, Slender(0.7 + 0.05 * i, ratio, L, 2.0), {0, 0, 1});
  }
  return net;
}

/// Five nodes at random in a 2 m cube, a chain through them and two more members, node 0
/// clamped and node 4 pinned; sections at random (EI 0.5..2, EIy / EIx 1..3).
Network<double> RandomFrame(unsigned seed, double ratio) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Network<double> net;
  for (int i = 0; i < 5; ++i)
    net.nodes.push_back(
        {"n" + std::to_string(i), 2.0 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng))});
  const std::pair<int, int> links[] = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {0, 2}, {1, 3}};
  for (auto [a, b] : links) {
    const double L = (net.nodes[b].x - net.nodes[a].x).norm();
    const Section<double> s = Slender(0.5 + 1.5 * unit(rng), ratio, L, 1.0 + 2.0 * unit(rng));
    AddMember(net, a, b, s, Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
  }
  net.supports.push_back(Clamp(0));
  NetworkSupport pin;
  pin.node = 4;
  pin.fixed = {true, true, true, false, false, false};
  net.supports.push_back(pin);
  return net;
}

struct Ratios {
  double worst_error = 0.0, worst_ratio = 0.0, worst_stated = 0.0;
};

/// Every root of net below max_omega against the reference; returns the worst ratios.
Ratios CheckAgainstReference(const std::string& name, const Network<double>& net,
                             double max_omega) {
  const ReferenceFrame reference(net);
  FrequencyRequest request;
  request.max_omega = max_omega;
  request.tolerance = 1e-3;  // every root within its own stated precision, none withheld
  const FrequencyResult r = NetworkNaturalFrequencies(net, request);
  EXPECT_EQ(static_cast<int>(r.omega.size()), reference.Count(max_omega)) << name;
  const double u = 0.5 * std::numeric_limits<double>::epsilon();
  Ratios out;
  for (size_t i = 0; i < r.omega.size(); ++i) {
    const double stated = r.relative_precision[i];
    const Real exact =
        reference.Root(static_cast<int>(i) + 1, r.omega[i], std::max(1e-9, 4.0 * stated));
    const double error = static_cast<double>(abs(r.omega[i] - exact) / exact);
    EXPECT_LE(error, stated) << name << " root " << i + 1;
    const double ratio = stated / std::max(error, 10.0 * u);
    EXPECT_LE(ratio, 10.0) << name << " root " << i + 1 << ": error " << error << ", stated "
                           << stated;
    out.worst_error = std::max(out.worst_error, error);
    out.worst_ratio = std::max(out.worst_ratio, ratio);
    out.worst_stated = std::max(out.worst_stated, stated);
  }
  std::printf(
      "%-14s %3zu roots: worst error %.2e, worst stated %.2e, worst stated / max(err, "
      "10 u) %.2f\n",
      name.c_str(), r.omega.size(), out.worst_error, out.worst_stated, out.worst_ratio);
  return out;
}

TEST(FrameReference, TripodRootsAreWithinTheirStatedPrecision) {
  for (double ratio : {1e4, 1e6}) CheckAgainstReference("tripod", Tripod(ratio), 250.0);
}

TEST(FrameReference, BoxFrameRootsAreWithinTheirStatedPrecision) {
  for (double ratio : {1e4, 1e6}) CheckAgainstReference("box frame", BoxFrame(ratio), 120.0);
}

TEST(FrameReference, RandomFrameRootsAreWithinTheirStatedPrecision) {
  for (unsigned seed : {1u, 2u, 3u, 4u})
    for (double ratio : {1e3, 1e5})
      CheckAgainstReference("random " + std::to_string(seed), RandomFrame(seed, ratio), 100.0);
}

}  // namespace
}  // namespace holzer
