#include "core/network/damped_network.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>

#include "core/network/mode_correlation.hpp"
#include "core/network/network_modes.hpp"
#include "core/network/network_operator.hpp"

namespace holzer {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kDampedMaxPieces = 512;

}  // namespace

/// D(s) factorised by a sparse LU whose ordering and symbolic analysis are done once (D has
/// the same pattern at every s), with the log of its determinant (the diagonal of U sits in
/// the supernodal L).
class DampedOperator::Factorisation
    : public Eigen::SparseLU<Eigen::SparseMatrix<Complex>, Eigen::COLAMDOrdering<int>> {
 public:
  explicit Factorisation(const Eigen::SparseMatrix<Complex>& pattern) { analyzePattern(pattern); }
  /// False when D is singular to working precision.
  bool Factor(const Eigen::SparseMatrix<Complex>& D) {
    factorize(D);
    return info() == Eigen::Success;
  }
  Complex LogDet() const {
    Complex sum = 0.0;
    for (Eigen::Index j = 0; j < this->cols(); ++j)
      for (SCMatrix::InnerIterator it(this->m_Lstore, j); it; ++it)
        if (it.index() == j) {
          sum += std::log(it.value());
          break;
        }
    if (this->m_detPermR * this->m_detPermC < 0) sum += Complex(0.0, kPi);
    return sum;
  }
};

namespace {

double Wrap(double phase) {
  while (phase > kPi) phase -= 2.0 * kPi;
  while (phase <= -kPi) phase += 2.0 * kPi;
  return phase;
}

/// The boundary of a box, counter-clockwise, `per_side` points per side.
std::vector<Complex> BoxPath(double s0, double s1, double w0, double w1, int per_side) {
  std::vector<Complex> p;
  for (int i = 0; i < per_side; ++i) p.emplace_back(s0 + (s1 - s0) * i / per_side, w0);
  for (int i = 0; i < per_side; ++i) p.emplace_back(s1, w0 + (w1 - w0) * i / per_side);
  for (int i = 0; i < per_side; ++i) p.emplace_back(s1 - (s1 - s0) * i / per_side, w1);
  for (int i = 0; i < per_side; ++i) p.emplace_back(s0, w1 - (w1 - w0) * i / per_side);
  return p;
}

/// The boundary of the square of half-width h around c (BoxPath).
std::vector<Complex> SquarePath(Complex c, double h, int per_side) {
  return BoxPath(c.real() - h, c.real() + h, c.imag() - h, c.imag() + h, per_side);
}

/// True when the square (or its conjugate) meets the region.
bool Meets(const DampedExclusion& e, const DampedRegion& r) {
  const double h = e.half_width, re = e.center.real(), im = e.center.imag();
  return im - h < r.omega_max && re + h > r.sigma_min && re - h < r.sigma_max;
}

/// Points on the region's boundary (corners and 8 per edge).
std::vector<Complex> BoundarySamples(const DampedRegion& r) {
  std::vector<Complex> out;
  for (int i = 0; i <= 8; ++i) {
    const double t = i / 8.0;
    const double sig = r.sigma_min + t * (r.sigma_max - r.sigma_min);
    const double om = -r.omega_max + t * 2.0 * r.omega_max;
    out.emplace_back(sig, r.omega_max), out.emplace_back(sig, -r.omega_max);
    out.emplace_back(r.sigma_min, om), out.emplace_back(r.sigma_max, om);
  }
  return out;
}

/// A * B for a complex A and a real B (no complex products of B's zeros and reals).
Eigen::Matrix<Complex, 12, 12> RealProduct(const Eigen::Matrix<Complex, 12, 12>& A,
                                           const Matrix12<double>& B) {
  const Matrix12<double> re = A.real() * B, im = A.imag() * B;
  Eigen::Matrix<Complex, 12, 12> out;
  out.real() = re;
  out.imag() = im;
  return out;
}

/// T^T K T for a member's block-diagonal transformation T = blockdiag(E_a, E_b) (real) and
/// complex K: four 6x6 blocks, in real arithmetic on K's two parts.
Eigen::Matrix<Complex, 12, 12> Congruence(const Matrix12<double>& T,
                                          const Eigen::Matrix<Complex, 12, 12>& K) {
  const Matrix6<double> E[2] = {T.topLeftCorner<6, 6>(), T.bottomRightCorner<6, 6>()};
  Eigen::Matrix<Complex, 12, 12> out;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      const Eigen::Matrix<Complex, 6, 6> Kab = K.block<6, 6>(6 * a, 6 * b);
      out.block<6, 6>(6 * a, 6 * b).real() = E[a].transpose() * Kab.real() * E[b];
      out.block<6, 6>(6 * a, 6 * b).imag() = E[a].transpose() * Kab.imag() * E[b];
    }
  return out;
}

/// The element matrices of D(s) on the network's pieces, with their derivative in one
/// direction: s (seeded null, ds = 1) or a parameter (seeded: the network on dual numbers of
/// one direction). A member's pieces are equal (SubdivideNetwork): each has the member's frame
/// and length L / n, so its matrices are computed once per member and repeated for its
/// interior pieces (the ends differ only by their offsets). `add(value, derivative, piece)`
/// receives each piece's matrices on its nodes' 12 global DOFs (MemberDofIndices of the
/// structure).
template <class Add>
void ForEachElement(const Network<double>& net, const Network<double>& structure,
                    const std::vector<int>& counts, const Network<Dual>* seeded, Complex s,
                    Complex ds, bool derivative, Add add, Complex* log_clamped = nullptr) {
  if (log_clamped != nullptr) *log_clamped = 0.0;
  const auto d0 = [](const Dual& v) {
    return v.derivatives().size() > 0 ? v.derivatives()(0) : 0.0;
  };
  int piece = 0;
  for (size_t j = 0; j < net.members.size(); ++j) {
    const int member = static_cast<int>(j), n = std::max(1, counts[j]);
    const MemberGeometry<double> g = Geometry(net, member);
    const MotionSet motions = SolvedMotions(net, member);
    const Section<double>& section = net.members[j].section;
    PieceDirection dir;
    MemberGeometry<double> dg{};  // the frame's derivative (R), and of the length
    if (seeded != nullptr) {
      const NetworkMember<Dual>& mem = seeded->members[j];
      bool moves = false;
      for (int k = 0; k < 3; ++k)
        moves = moves || !IsConstant(seeded->nodes[mem.node_a].x(k)) ||
                !IsConstant(seeded->nodes[mem.node_b].x(k));
      if (IsConstantSection(mem.section) && !moves) {
        piece += n;
        continue;
      }
      dir.section = MapSection<double>(mem.section, d0);
      const MemberGeometry<Dual> gd = Geometry(*seeded, member);
      dir.L = d0(gd.L) / n;
      for (int k = 0; k < 9; ++k) dg.R(k) = d0(gd.R(k));
    } else {
      dir.s = ds;
    }
    Matrix12c dK = Matrix12c::Zero();
    Complex log_piece = 0.0;
    const Matrix12c K =
        DampedLocalStiffness(section, g.L / n, s, motions, derivative ? &dir : nullptr,
                             derivative ? &dK : nullptr, log_clamped ? &log_piece : nullptr);
    if (log_clamped != nullptr) *log_clamped += static_cast<double>(n) * log_piece;
    // Each piece's transformation: the member's frame, its offsets at the member's ends only.
    Eigen::Matrix<Complex, 12, 12> value, change;
    int last_kind = -1;
    for (int k = 0; k < n; ++k, ++piece) {
      const int kind = n == 1 ? 3 : (k == 0 ? 1 : 0) + (k == n - 1 ? 2 : 0);
      if (kind != last_kind) {
        const NetworkMember<double>& pm = structure.members[piece];
        Matrix12<double> Tm = Matrix12<double>::Zero(), dT = Matrix12<double>::Zero();
        Tm.topLeftCorner<6, 6>() = EndTransformation(g.R, pm.offset_a, 0.0);
        Tm.bottomRightCorner<6, 6>() = EndTransformation(g.R, pm.offset_b, 0.0);
        if (seeded != nullptr) {  // the transformation is linear in R (offsets fixed)
          dT.topLeftCorner<6, 6>() = EndTransformation(dg.R, pm.offset_a, 0.0);
          dT.bottomRightCorner<6, 6>() = EndTransformation(dg.R, pm.offset_b, 0.0);
        }
        value = Congruence(Tm, K);
        if (derivative) {
          change = Congruence(Tm, dK);
          if (seeded != nullptr) {
            const Eigen::Matrix<Complex, 12, 12> KT = RealProduct(K, Tm);
            change += RealProduct(KT.transpose(), dT).transpose() + RealProduct(KT.transpose(), dT);
          }
        } else {
          change.setZero();
        }
        last_kind = kind;
      }
      add(value, change, piece);
    }
  }
}

/// Each controller's entries gain s^k e^(-s tau) b_i e_j of D (k the sensor's derivative, b and
/// e the actuator's and sensor's unit directions on their nodes' translations or rotations):
/// f(controller, row, col, b_i e_j, h, dh/ds) with h = s^k e^(-s tau) for every pair of DOFs
/// the network solves (zeros too, so that D's pattern is the same at every s).
template <class F>
void ForEachLoopEntry(const Network<double>& net, const NetworkDofMap& dofs, Complex s, F&& f) {
  for (size_t n = 0; n < net.controllers.size(); ++n) {
    const NetworkController<double>& c = net.controllers[n];
    const NetworkActuator& a = net.actuators[c.actuator];
    const NetworkSensor& y = net.sensors[c.sensor];
    const auto b = NodeDirectionDofs(dofs, a.node, a.direction, a.torque);
    const auto e = NodeDirectionDofs(dofs, y.node, y.direction, y.rotation);
    const int k = y.derivative;
    const Complex delay = c.tau > 0.0 ? std::exp(-s * c.tau) : Complex(1.0);
    const Complex power = k == 0 ? Complex(1.0) : (k == 1 ? s : s * s);
    const Complex dpower = k == 0 ? Complex(0.0) : (k == 1 ? Complex(1.0) : 2.0 * s);
    const Complex sk = power * delay, dsk = (dpower - c.tau * power) * delay;
    for (const auto& [row, bi] : b)
      for (const auto& [col, ej] : e)
        if (row >= 0 && col >= 0) f(static_cast<int>(n), row, col, bi * ej, sk, dsk);
  }
}

}  // namespace

DampedRegion DefaultDampedRegion(double omega_max) {
  return {-omega_max, omega_max / 20.0, omega_max};
}

std::vector<DampedExclusion> AbsorberExclusions(const Network<double>& net, double relative) {
  std::vector<DampedExclusion> out;
  std::vector<std::pair<double, double>> keys;
  std::vector<std::vector<std::string>> owners;
  for (const NetworkMember<double>& m : net.members) {
    const Section<double>& s = m.section;
    for (auto [omega, zeta] : {std::pair{s.omega_a, s.zeta_a}, std::pair{s.omega_t, s.zeta_t}}) {
      if (!(omega > 0.0)) continue;
      size_t k = 0;
      while (k < keys.size() && keys[k] != std::pair{omega, zeta}) ++k;
      if (k == keys.size()) keys.emplace_back(omega, zeta), owners.emplace_back();
      if (owners[k].empty() || owners[k].back() != m.name) owners[k].push_back(m.name);
    }
  }
  for (size_t k = 0; k < keys.size(); ++k) {
    const auto [omega, zeta] = keys[k];
    DampedExclusion e;
    e.center = omega * Complex(-zeta, std::sqrt(1.0 - zeta * zeta));
    e.half_width = relative * omega;
    std::string members;
    for (const std::string& name : owners[k])
      members += (members.empty() ? "'" : ", '") + name + "'";
    char text[160];
    std::snprintf(text, sizeof(text), " (omega = %.6g rad/s, zeta = %.6g)", omega, zeta);
    e.what =
        "absorbers of member" + std::string(owners[k].size() > 1 ? "s " : " ") + members + text;
    out.push_back(e);
  }
  return out;
}

bool Excluded(const std::vector<DampedExclusion>& squares, Complex s) {
  for (const DampedExclusion& e : squares)
    for (const Complex c : {e.center, std::conj(e.center)})
      if (std::abs(s.real() - c.real()) <= e.half_width &&
          std::abs(s.imag() - c.imag()) <= e.half_width)
        return true;
  return false;
}

DampedOperator::DampedOperator(const Network<double>& net, const DampedRegion& region,
                               const std::vector<int>* counts, bool for_response, double piece_size)
    : net_(net) {
  net.Validate();
  if (!for_response)
    for (const NetworkMember<double>& m : net.members)
      if (m.section.gamma > 0.0)
        throw std::invalid_argument(
            "member '" + m.name +
            "' has hysteretic damping (gamma): it is not causal, so its roots and transient "
            "responses are not defined; compute frequency responses (holzer response --omega)");
  if (!net.tails.empty())
    throw std::invalid_argument(
        "model '" + net.name + "' has semi-infinite members (tails, e.g. '" +
        net.tails.front().name +
        "'): its spectrum is continuous, so it has no roots to count; compute its responses");
  if (!(region.omega_max > 0.0) || !(region.sigma_max > region.sigma_min) ||
      !std::isfinite(region.omega_max) || !std::isfinite(region.sigma_min) ||
      !std::isfinite(region.sigma_max))
    throw std::invalid_argument(
        "damped roots: expected a region sigma_min < sigma_max, 0 < omega_max (finite), got " +
        std::to_string(region.sigma_min) + ", " + std::to_string(region.sigma_max) + ", " +
        std::to_string(region.omega_max));
  for (const NetworkMember<double>& m : net.members)
    if (m.section.eta > 0.0 && region.sigma_min <= -1.0 / m.section.eta)
      throw std::invalid_argument(
          "damped roots: the region reaches the Kelvin-Voigt "
          "singularity s = -1 / eta = " +
          std::to_string(-1.0 / m.section.eta) + " of member '" + m.name +
          "': keep sigma_min to its right");
  scale_ = std::max(region.omega_max, region.sigma_max - region.sigma_min);
  // The largest wave size of each member on the boundaries (the region's, and for roots its
  // absorbers' squares': D is analytic between them, so that is where the size is largest),
  // with the damping and along the ramp to none (one discretisation serves the continuation).
  std::vector<double> sizes(net.members.size(), 0.0);
  for (const double t : {0.0, 0.5, 1.0}) {
    if (counts != nullptr) break;
    const Network<double> scaled = ScaledDamping(net, t);
    std::vector<Complex> samples = BoundarySamples(region);
    if (!for_response)
      for (const DampedExclusion& e : AbsorberExclusions(scaled, region.exclusion)) {
        if (!Meets(e, region)) continue;
        for (const Complex c : {e.center, std::conj(e.center)})
          for (const Complex& s : SquarePath(c, e.half_width, 4)) samples.push_back(s);
      }
    for (size_t m = 0; m < net.members.size(); ++m) {
      const double L = Geometry(net, static_cast<int>(m)).L;
      const MotionSet motions = SolvedMotions(net, static_cast<int>(m));
      for (const Complex& s : samples)
        sizes[m] = std::max(sizes[m], DampedWaveSize(scaled.members[m].section, L, s, motions));
    }
  }
  std::vector<bool> supported(net.nodes.size(), false);
  for (const NetworkSupport& s : net.supports)
    for (const bool held : s.fixed) supported[s.node] = supported[s.node] || held;
  counts_.assign(net.members.size(), 1);
  for (size_t m = 0; m < net.members.size(); ++m) {
    if (counts != nullptr) {
      counts_ = *counts;
      break;
    }
    // A member whose two ends are both supported keeps pole-free pieces: its motions held at
    // both ends have roots of the network where its equal long pieces vibrate clamped-clamped
    // (a node at every joint), zeros of F that D would not show.
    const bool held = supported[net.members[m].node_a] && supported[net.members[m].node_b];
    const int n = static_cast<int>(
        std::ceil(sizes[m] / (held ? std::min(piece_size, kPoleFreePieceSize) : piece_size)));
    if (n > kDampedMaxPieces)
      throw std::invalid_argument("damped roots: member '" + net.members[m].name + "' needs " +
                                  std::to_string(n) + " pieces for this region (at most " +
                                  std::to_string(kDampedMaxPieces) + "): reduce omega_max");
    counts_[m] = std::max(1, n);
  }
  structure_ = SubdivideNetwork(net, counts_);
  dofs_ = NumberNetworkDofs(structure_);
}

Eigen::SparseMatrix<Complex> DampedOperator::Assemble(Complex s, Eigen::SparseMatrix<Complex>* d_ds,
                                                      Complex* log_clamped) const {
  const bool derivative = d_ds != nullptr;
  std::vector<Eigen::Triplet<Complex>> t, dt;
  t.reserve(144 * structure_.members.size() +
            36 *
                (structure_.bodies.size() + structure_.springs.size() + structure_.dampers.size()));
  if (derivative) dt.reserve(t.capacity());
  const auto scatter = [&](const auto& idx, const auto& value, const auto& change, int) {
    for (size_t a = 0; a < idx.size(); ++a)
      for (size_t b = 0; b < idx.size(); ++b) {
        if (idx[a] < 0 || idx[b] < 0) continue;
        t.emplace_back(idx[a], idx[b], value(a, b));  // zeros too: one pattern at every s
        if (derivative) dt.emplace_back(idx[a], idx[b], change(a, b));
      }
  };
  ForEachElement(
      net_, structure_, counts_, nullptr, s, 1.0, derivative,
      [&](const auto& value, const auto& change, int m) {
        scatter(MemberDofIndices(structure_, dofs_, m), value, change, m);
      },
      log_clamped);
  const auto node_dofs = [&](int node) {
    std::array<int, 6> idx;
    for (int k = 0; k < 6; ++k) idx[k] = dofs_.node_dof[node][k];
    return idx;
  };
  for (const NetworkBody<double>& b : structure_.bodies) {
    const Matrix6<double> M = BodyMassMatrix(b);
    scatter(node_dofs(b.node), Eigen::Matrix<Complex, 6, 6>(s * s * M.cast<Complex>()),
            Eigen::Matrix<Complex, 6, 6>(2.0 * s * M.cast<Complex>()), 0);
  }
  for (const NetworkSpring<double>& sp : structure_.springs) {
    Eigen::Matrix<Complex, 6, 6> v = Eigen::Matrix<Complex, 6, 6>::Zero(), d = v;
    for (int k = 0; k < 6; ++k) v(k, k) = sp.k(k) + sp.c(k) * s, d(k, k) = sp.c(k);
    scatter(node_dofs(sp.node), v, d, 0);
  }
  for (const NetworkDamper<double>& dp : structure_.dampers) {
    const Eigen::Vector3d e =
        (structure_.nodes[dp.node_b].x - structure_.nodes[dp.node_a].x).normalized();
    Eigen::Matrix<double, 6, 6> E;
    E << e * e.transpose(), -e * e.transpose(), -e * e.transpose(), e * e.transpose();
    std::array<int, 6> idx;
    for (int k = 0; k < 3; ++k)
      idx[k] = dofs_.node_dof[dp.node_a][k], idx[3 + k] = dofs_.node_dof[dp.node_b][k];
    scatter(idx, Eigen::Matrix<Complex, 6, 6>(dp.c * s * E.cast<Complex>()),
            Eigen::Matrix<Complex, 6, 6>(dp.c * E.cast<Complex>()), 0);
  }
  ForEachLoopEntry(structure_, dofs_, s,
                   [&](int c, int row, int col, double w, Complex sk, Complex dsk) {
                     const double gain = structure_.controllers[c].gain;
                     t.emplace_back(row, col, gain * w * sk);
                     if (derivative) dt.emplace_back(row, col, gain * w * dsk);
                   });
  Eigen::SparseMatrix<Complex> D(dofs_.n_dofs, dofs_.n_dofs);
  D.setFromTriplets(t.begin(), t.end());
  if (derivative) {
    d_ds->resize(dofs_.n_dofs, dofs_.n_dofs);
    d_ds->setFromTriplets(dt.begin(), dt.end());
  }
  return D;
}

Complex DampedOperator::ParameterForm(Complex s, const std::string& name, const Eigen::VectorXcd& x,
                                      const Eigen::VectorXcd& y) const {
  const Network<Dual> seeded_net = SeedParameters(net_, {name}, 1);
  const Network<Dual> seeded = SubdivideNetwork(seeded_net, counts_);
  const auto d0 = [](const Dual& v) {
    return v.derivatives().size() > 0 ? v.derivatives()(0) : 0.0;
  };
  Complex sum = 0.0;
  const auto form = [&](const auto& idx, const auto& change) {
    for (size_t a = 0; a < idx.size(); ++a)
      for (size_t b = 0; b < idx.size(); ++b)
        if (idx[a] >= 0 && idx[b] >= 0) sum += y(idx[a]) * change(a, b) * x(idx[b]);
  };
  ForEachElement(net_, structure_, counts_, &seeded_net, s, 0.0, true,
                 [&](const auto&, const auto& change, int m) {
                   form(MemberDofIndices(structure_, dofs_, m), change);
                 });
  for (size_t i = 0; i < seeded.bodies.size(); ++i) {
    const Matrix6<Dual> M = BodyMassMatrix(seeded.bodies[i]);
    Eigen::Matrix<Complex, 6, 6> d;
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) d(r, c) = s * s * d0(M(r, c));
    std::array<int, 6> idx;
    for (int k = 0; k < 6; ++k) idx[k] = dofs_.node_dof[seeded.bodies[i].node][k];
    form(idx, d);
  }
  for (size_t i = 0; i < seeded.springs.size(); ++i) {
    Eigen::Matrix<Complex, 6, 6> d = Eigen::Matrix<Complex, 6, 6>::Zero();
    for (int k = 0; k < 6; ++k)
      d(k, k) = d0(seeded.springs[i].k(k)) + s * d0(seeded.springs[i].c(k));
    std::array<int, 6> idx;
    for (int k = 0; k < 6; ++k) idx[k] = dofs_.node_dof[seeded.springs[i].node][k];
    form(idx, d);
  }
  ForEachLoopEntry(
      structure_, dofs_, s, [&](int c, int row, int col, double w, Complex sk, Complex) {
        // d/dp of gain h(s, tau): dgain h - gain s dtau h.
        const double dg = d0(seeded.controllers[c].gain);
        const double dtau = d0(seeded.controllers[c].tau);
        if (dg != 0.0 || dtau != 0.0)
          sum += y(row) * w * (dg - structure_.controllers[c].gain * s * dtau) * sk * x(col);
      });
  for (const NetworkDamper<Dual>& dp : seeded.dampers) {
    const Vector3<Dual> v = seeded.nodes[dp.node_b].x - seeded.nodes[dp.node_a].x;
    const Vector3<Dual> e = v / sqrt(v.dot(v));
    Eigen::Matrix<Complex, 6, 6> d;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        const Complex term = s * d0(dp.c * e(r) * e(c));
        d(r, c) = d(r + 3, c + 3) = term;
        d(r, c + 3) = d(r + 3, c) = -term;
      }
    std::array<int, 6> idx;
    for (int k = 0; k < 3; ++k)
      idx[k] = dofs_.node_dof[dp.node_a][k], idx[3 + k] = dofs_.node_dof[dp.node_b][k];
    form(idx, d);
  }
  return sum;
}

DampedOperator::Factorisation& DampedOperator::Factor(const Eigen::SparseMatrix<Complex>& D,
                                                      bool* ok) const {
  if (!factor_) factor_ = std::make_shared<Factorisation>(D);
  *ok = factor_->Factor(D);
  return *factor_;
}

bool DampedOperator::Solve(Complex s, const Eigen::VectorXcd& b, Eigen::VectorXcd* x,
                           const Eigen::VectorXcd* c, Eigen::VectorXcd* z) const {
  bool ok = false;
  Factorisation& f = Factor(Assemble(s), &ok);
  if (!ok) return false;
  *x = f.solve(b);
  if (c != nullptr && z != nullptr) *z = f.transpose().solve(*c);
  return x->allFinite() && (z == nullptr || z->allFinite());
}

bool DampedOperator::LogDeterminant(Complex s, Complex* log_det, Complex* d_log_det) const {
  ++evaluations_;
  bool ok = false;
  Complex log_clamped = 0.0;
  Factorisation& f = Factor(Assemble(s, nullptr, &log_clamped), &ok);
  if (!ok) return false;
  *log_det = f.LogDet() + log_clamped;
  if (!std::isfinite(log_det->real()) || !std::isfinite(log_det->imag())) return false;
  if (d_log_det == nullptr) return true;
  // The slope by a forward difference of log det: h so small that h * slope is far below pi
  // (the phase difference is unambiguous) and the difference's error negligible for the step
  // control (relative 1e-7).
  const double h = 1e-7 * std::max(std::abs(s), scale_);
  const Complex l0 = *log_det;
  Factor(Assemble(s + h, nullptr, &log_clamped), &ok);
  if (!ok) return false;
  const Complex l1 = f.LogDet() + log_clamped;
  *d_log_det = Complex(l1.real() - l0.real(), Wrap(l1.imag() - l0.imag())) / h;
  return std::isfinite(d_log_det->real()) && std::isfinite(d_log_det->imag());
}

namespace {

/// A point of a contour: s, log det D(s) and its derivative (d/ds log det D = tr D^-1 D').
struct ContourPoint {
  Complex s, log, slope;
};

bool Evaluate(const DampedOperator& op, Complex s, ContourPoint* p) {
  p->s = s;
  return op.LogDeterminant(s, &p->log, &p->slope);
}

/// The change of arg det D along the segment a -> b, the step h = b - a halved until the
/// phase is resolved: |h d log det / ds| <= pi / 4 at both ends (a zero nearer than about 4 |h|
/// makes it larger) and the phase change agrees with the trapezoidal rule on the slopes to
/// pi / 8; false when a root lies on the segment (closer than the halving can resolve).
bool PhaseChange(const DampedOperator& op, const ContourPoint& a, const ContourPoint& b, int depth,
                 double* change) {
  const Complex h = b.s - a.s;
  const double dphase = Wrap(b.log.imag() - a.log.imag());
  const double predicted = (0.5 * (a.slope + b.slope) * h).imag();
  if (std::abs(a.slope * h) <= kPi / 2.0 && std::abs(b.slope * h) <= kPi / 2.0 &&
      std::abs(dphase - predicted) <= kPi / 8.0) {
    *change = dphase;
    return true;
  }
  if (depth > 40) return false;
  ContourPoint m;
  if (!Evaluate(op, 0.5 * (a.s + b.s), &m)) return false;
  double c1 = 0.0, c2 = 0.0;
  if (!PhaseChange(op, a, m, depth + 1, &c1)) return false;
  if (!PhaseChange(op, m, b, depth + 1, &c2)) return false;
  *change = c1 + c2;
  return true;
}

/// The winding number of det D along the closed polygon through `points`; false when a root
/// lies on it.
bool Winding(const DampedOperator& op, const std::vector<Complex>& points, int* winding) {
  std::vector<ContourPoint> p(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    if (!Evaluate(op, points[i], &p[i])) return false;
  double total = 0.0;
  for (size_t i = 0; i < points.size(); ++i) {
    const size_t j = (i + 1) % points.size();
    double c = 0.0;
    if (!PhaseChange(op, p[i], p[j], 0, &c)) return false;
    total += c;
  }
  const double turns = total / (2.0 * kPi);
  *winding = static_cast<int>(std::lround(turns));
  return std::abs(turns - *winding) < 1e-3;
}

std::vector<Complex> CirclePath(Complex c, double r, int n) {
  std::vector<Complex> p;
  for (int i = 0; i < n; ++i) p.push_back(c + std::polar(r, 2.0 * kPi * i / n));
  return p;
}

/// A fixed vector with every component nonzero (the inverse iteration's right-hand side).
Eigen::VectorXcd Probe(int n) {
  Eigen::VectorXcd b(n);
  for (int i = 0; i < n; ++i)
    b(i) = Complex(1.0 + 0.37 * std::sin(1.3 * i + 0.4), 0.21 * std::cos(0.7 * i));
  return b;
}

/// The rounding bound of a root at s with mode x: 4 eps |x|^T |D| |x| / |x^T D' x| (the
/// uncertainty of x^T D x over its slope; large next to a coalescence, where the slope
/// vanishes). 0 without a mode.
double RoundingBound(const Eigen::SparseMatrix<Complex>& D, const Eigen::SparseMatrix<Complex>& dD,
                     const Eigen::VectorXcd& x, const Eigen::VectorXcd& y) {
  double form = 0.0;
  for (int k = 0; k < D.outerSize(); ++k)
    for (Eigen::SparseMatrix<Complex>::InnerIterator it(D, k); it; ++it)
      form += std::abs(y(it.row())) * std::abs(it.value()) * std::abs(x(it.col()));
  const double slope = std::abs(Complex(y.transpose() * (dD * x)));
  return slope > 0.0 ? 4.0 * kEps * form / slope : std::numeric_limits<double>::infinity();
}
double RoundingBound(const DampedOperator& op, Complex s, const Eigen::VectorXcd& x,
                     const Eigen::VectorXcd& y) {
  if (x.size() != op.dofs().n_dofs || y.size() != x.size()) return 0.0;
  Eigen::SparseMatrix<Complex> dD;
  const Eigen::SparseMatrix<Complex> D = op.Assemble(s, &dD);
  return RoundingBound(D, dD, x, y);
}

/// m vectors near the null space of D at a root next to `shifted` (inverse subspace
/// iteration there: two solves from m independent probes, the root's eigenvalues then the
/// smallest by far), of D^T with left; empty when D cannot be factorised at `shifted`.
Eigen::MatrixXcd NullBasis(const DampedOperator& op, Complex shifted, int m, bool left = false) {
  const int n = op.dofs().n_dofs;
  bool ok = false;
  DampedOperator::Factorisation& f = op.Factor(op.Assemble(shifted), &ok);
  if (!ok) return {};
  const auto solve = [&](const Eigen::VectorXcd& b) -> Eigen::VectorXcd {
    return left ? Eigen::VectorXcd(f.transpose().solve(b)) : Eigen::VectorXcd(f.solve(b));
  };
  Eigen::MatrixXcd X(n, m);
  for (int k = 0; k < m; ++k) {
    Eigen::VectorXcd b = Probe(n);
    for (int q = 0; q < n; ++q) b(q) *= std::polar(1.0, 0.9 * k * q);  // independent probes
    X.col(k) = solve(b);
  }
  for (int k = 0; k < m; ++k) X.col(k) = solve(Eigen::VectorXcd(X.col(k)));
  return X;
}

struct NewtonResult {
  bool converged = false;
  Complex s;
  Eigen::VectorXcd x, y;  // right and left vectors (y = x for a symmetric D)
  double step = 0.0, rounding = 0.0;
  Complex slope;  // y^T D' x
  int iterations = 0;
};

/// Newton on the Rayleigh functional from s0 (see the header), the vector by inverse iteration
/// with D' times the last vector (x0, or a fixed probe), so that it follows the mode it starts
/// from: x <- D(s)^-1 D'(s) x, s <- s - x^T D x / x^T D' x. For a D that is not symmetric (a
/// loop) the two-sided functional: y <- D^-T D'^T y as well, s <- s - y^T D x / y^T D' x.
NewtonResult Newton(const DampedOperator& op, Complex s0, const Eigen::VectorXcd& x0 = {},
                    const Eigen::VectorXcd& y0 = {}) {
  NewtonResult r;
  r.s = s0;
  Eigen::VectorXcd last = x0.size() == op.dofs().n_dofs ? x0 : Probe(op.dofs().n_dofs);
  Eigen::VectorXcd last_y = y0.size() == last.size() ? y0 : last;
  const bool symmetric = op.symmetric();
  bool weighted = x0.size() == op.dofs().n_dofs;
  for (int it = 0; it < 60; ++it) {
    r.iterations = it + 1;
    Eigen::SparseMatrix<Complex> dD;
    const Eigen::SparseMatrix<Complex> D = op.Assemble(r.s, &dD);
    bool ok = false;
    DampedOperator::Factorisation& f = op.Factor(D, &ok);
    Eigen::VectorXcd x;
    if (ok) x = f.solve(weighted ? Eigen::VectorXcd(dD * last) : last);
    if (!ok || !x.allFinite()) {
      // Singular to working precision: a root where Newton starts (an undamped motion's root
      // is exact) or after a small last step (the vector is then the last one), else a
      // failure.
      r.converged = it == 0 || r.step <= 1e-8 * std::abs(r.s);
      r.x = last, r.y = last_y;
      if (it == 0) r.rounding = RoundingBound(op, r.s, r.x, r.y);
      return r;
    }
    Eigen::VectorXcd y = x;
    if (!symmetric) {
      y = f.transpose().solve(weighted ? Eigen::VectorXcd(dD.transpose() * last_y) : last_y);
      if (!y.allFinite()) return r;
    }
    weighted = true;
    Eigen::Index imax = 0;
    x.cwiseAbs().maxCoeff(&imax);
    x /= x(imax);
    if (!symmetric) {
      y.cwiseAbs().maxCoeff(&imax);
      y /= y(imax);
    } else {
      y = x;
    }
    last = x, last_y = y;
    const Complex num = y.transpose() * (D * x);
    r.slope = y.transpose() * (dD * x);
    if (r.slope == 0.0) return r;
    const Complex step = -num / r.slope;
    r.x = x, r.y = y;
    r.step = std::abs(step);
    r.s += step;
    r.rounding = RoundingBound(D, dD, x, y);  // of y^T D x over the slope
    if (!std::isfinite(r.s.real()) || !std::isfinite(r.s.imag())) return r;
    if (r.step <= 4.0 * kEps * std::abs(r.s) + r.rounding) {
      r.converged = true;
      return r;
    }
  }
  return r;
}

/// The mode of a root at s: one inverse iteration next to it, largest component 1 (empty if
/// D cannot be factorised there).
Eigen::VectorXcd NullVector(const DampedOperator& op, Complex s, bool left = false) {
  const Eigen::MatrixXcd X = NullBasis(op, s + 1e-10 * std::max(std::abs(s), 1.0), 1, left);
  if (X.size() == 0) return {};
  const Eigen::VectorXcd x = X.col(0);
  if (!x.allFinite() || !(x.cwiseAbs().maxCoeff() > 0.0)) return {};
  return x / x.cwiseAbs().maxCoeff();
}

bool Inside(const DampedRegion& g, Complex s) {
  return s.real() > g.sigma_min && s.real() < g.sigma_max && std::abs(s.imag()) < g.omega_max;
}

}  // namespace

namespace {

/// The root near s polished on an operator cut for a small region around it (fewer, longer
/// pieces: D's rounding relative to its slope is smaller there); the given result when that
/// does not converge to the same root.
NewtonResult Polish(const Network<double>& net, const NewtonResult& n, double scale) {
  const double r = std::abs(n.s) + 1e-3 * scale;
  const DampedRegion local{n.s.real() - 0.1 * r, n.s.real() + 0.1 * r,
                           std::abs(n.s.imag()) + 0.1 * r};
  try {
    const DampedOperator op(net, local);
    const NewtonResult p = Newton(op, n.s);
    if (p.converged && std::abs(p.s - n.s) <= 1e-6 * std::abs(n.s) + 10.0 * (n.step + n.rounding) &&
        p.x.size() == op.dofs().n_dofs)
      return p;
  } catch (const std::invalid_argument&) {
  }
  return n;
}

/// A root's frequency, damping ratio and node displacements from its s and x (on op's dofs).
void DescribeRoot(const DampedOperator& op, DampedRoot* r) {
  const Network<double>& net = op.network();
  r->hz = r->s.imag() / (2.0 * kPi);
  r->zeta = std::abs(r->s) > 0.0 ? -r->s.real() / std::abs(r->s) : 0.0;
  r->node_displacements = Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(net.nodes.size()), 6);
  if (r->x.size() != op.dofs().n_dofs) return;
  for (size_t n = 0; n < net.nodes.size(); ++n)
    r->node_displacements.row(static_cast<Eigen::Index>(n)) =
        NodeDisplacements(op.dofs(), static_cast<int>(n), r->x).transpose();
}

}  // namespace

DampedRoot RefineDampedRoot(const Network<double>& net, const DampedRegion& region,
                            const DampedRoot& near, ComputationStatus* status) {
  // The pieces DampedNetworkRoots used, long ones first (near.x is on them).
  DampedOperator op(net, region, nullptr, false, kLongPieceSize);
  if (near.x.size() != op.dofs().n_dofs) op = DampedOperator(net, region);
  const double scale = std::max(region.omega_max, region.sigma_max - region.sigma_min);
  const bool on = near.x.size() == op.dofs().n_dofs;
  NewtonResult n = Newton(op, near.s, on ? near.x : Eigen::VectorXcd(),
                          on && near.y.size() == near.x.size() ? near.y : Eigen::VectorXcd());
  *status = n.converged ? ComputationStatus::kSuccess : ComputationStatus::kNoConvergence;
  if (n.converged) n = Polish(net, n, scale);
  DampedRoot r = near;
  r.s = n.s;
  if (n.x.size() == op.dofs().n_dofs) r.x = n.x, r.y = n.y;
  r.precision = n.step + n.rounding;
  DescribeRoot(op, &r);
  return r;
}

namespace {

/// The squares of the absorbers' roots that meet the region, the region widened (and its
/// top raised) so that none crosses its boundary: a square is either inside or outside it,
/// and no root asked for is dropped. Notes what moved.
std::vector<DampedExclusion> CutSquares(const Network<double>& net, DampedRegion* region,
                                        std::vector<std::string>* notes) {
  std::vector<DampedExclusion> inside;
  for (const DampedExclusion& e : AbsorberExclusions(net, region->exclusion)) {
    if (!Meets(e, *region)) continue;
    const double h = e.half_width, re = e.center.real(), im = e.center.imag();
    if (!(im - h > 0.0))
      throw std::invalid_argument("damped roots: the " + e.what +
                                  " have their root at Im s = " + std::to_string(im) +
                                  ", within the square of half-width " + std::to_string(h) +
                                  " left out around it from the real axis: give a smaller "
                                  "exclusion or absorbers farther from critical damping");
    const DampedRegion before = *region;
    if (im + h >= region->omega_max) region->omega_max = im + 2.0 * h;
    if (re - h <= region->sigma_min) region->sigma_min = re - 2.0 * h;
    if (re + h >= region->sigma_max) region->sigma_max = re + 2.0 * h;
    if (region->omega_max != before.omega_max || region->sigma_min != before.sigma_min ||
        region->sigma_max != before.sigma_max)
      notes->push_back("the region grew to sigma " + std::to_string(region->sigma_min) + " .. " +
                       std::to_string(region->sigma_max) + ", omega_max " +
                       std::to_string(region->omega_max) + " to hold the square of the " + e.what);
    inside.push_back(e);
  }
  return inside;
}

/// The undamped network's roots and modes below omega_top, in the windows between its
/// appendages' frequencies (a band of relative half-width `relative` left out around each:
/// the roots accumulate there, and the continuation's squares hold them).
NetworkModes UndampedStarts(const Network<double>& net, double omega_top, double relative) {
  const Network<double> undamped = WithoutDamping(net);
  std::vector<double> edges = {0.0};
  for (const double w : AppendageFrequencies(undamped))
    if (w * (1.0 - relative) < omega_top)
      edges.push_back(w * (1.0 - relative)), edges.push_back(w * (1.0 + relative));
  edges.push_back(omega_top);
  NetworkModes all;
  for (size_t i = 0; i + 1 < edges.size(); i += 2) {
    if (!(edges[i + 1] > edges[i])) continue;
    FrequencyRequest request;
    request.min_omega = edges[i], request.max_omega = edges[i + 1];
    const NetworkModes w = ComputeNetworkModes(undamped, request);
    FrequencyResult& f = all.frequencies;
    f.omega.insert(f.omega.end(), w.frequencies.omega.begin(), w.frequencies.omega.end());
    f.multiplicity.insert(f.multiplicity.end(), w.frequencies.multiplicity.begin(),
                          w.frequencies.multiplicity.end());
    all.modes.insert(all.modes.end(), w.modes.begin(), w.modes.end());
  }
  return all;
}

/// The search on pieces of wave size piece_size (see DampedNetworkRoots).
DampedRoots SearchRoots(const Network<double>& net, const DampedRegion& requested,
                        double piece_size) {
  DampedRoots out;
  DampedRegion region = requested;
  if (!(region.exclusion > 0.0 && region.exclusion < 0.5))
    throw std::invalid_argument(
        "damped roots: expected the absorbers' exclusion 0 < e < 0.5 (a "
        "fraction of |s_a|), got " +
        std::to_string(region.exclusion));
  for (const NetworkMember<double>& m : net.members)
    if (m.section.eta > 0.0 && region.sigma_min <= -0.5 / m.section.eta) {
      region.sigma_min = -0.5 / m.section.eta;
      out.notes.push_back("Kelvin-Voigt singularity of member '" + m.name +
                          "' at s = -1/eta = " + std::to_string(-1.0 / m.section.eta) +
                          ": the region's left edge moved to sigma = " +
                          std::to_string(region.sigma_min) + " (roots accumulate there)");
    }
  out.excluded = CutSquares(net, &region, &out.notes);
  out.region = region;
  for (const NetworkController<double>& c : net.controllers)
    if (c.tau > 0.0 && c.gain != 0.0) {
      out.notes.push_back("controller '" + c.name +
                          "' is delayed: its loop's roots come in chains that may reach Re s > 0 "
                          "above omega_max (neutral loops: rods, active struts, shear), so the "
                          "verdict holds below omega_max only");
      break;
    }
  const DampedOperator op(net, region, nullptr, false, piece_size);
  out.counts = op.counts();
  const double scale = std::max(region.omega_max, region.sigma_max - region.sigma_min);
  // The region's count (both half-planes); an edge through a root is moved out by 1 %.
  int count = 0;
  bool counted = false;
  for (int attempt = 0; attempt < 4 && !counted; ++attempt) {
    counted = Winding(
        op, BoxPath(region.sigma_min, region.sigma_max, -region.omega_max, region.omega_max, 16),
        &count);
    if (!counted) {
      region.sigma_min -= 0.01 * scale, region.sigma_max += 0.01 * scale;
      region.omega_max *= 1.01;
      out.region = region;
    }
  }
  // Less the squares' (each with its conjugate's, equal: det D(conj s) = conj det D(s)); a
  // square whose boundary det D cannot be followed on (a root on it) grown by 10 %.
  for (DampedExclusion& e : out.excluded) {
    bool done = false;
    for (int attempt = 0; attempt < 4 && counted && !done; ++attempt) {
      int w = 0;
      done = Winding(op, SquarePath(e.center, e.half_width, 8), &w);
      if (done)
        count -= 2 * w;
      else
        e.half_width *= 1.1;
    }
    counted = counted && done;
  }
  if (!counted) {
    out.status = ComputationStatus::kNumericalIssue;
    out.message =
        "damped roots: the argument principle could not follow det D along the region's "
        "boundary or an absorbers' square (a root on it, or det D lost to rounding there: a "
        "smaller region, e.g. sigma_min nearer 0, may help)";
    return out;
  }
  out.count = count;
  std::vector<DampedRoot> roots;
  // A known root within the two roots' combined precision (and a few units of rounding):
  // roots farther apart than that are distinct, however close.
  const auto find = [&](Complex s, double precision) {
    for (size_t i = 0; i < roots.size(); ++i)
      if (std::abs(roots[i].s - s) <=
          10.0 * (precision + roots[i].precision) + 1e-13 * std::max(std::abs(s), 1e-6 * scale))
        return static_cast<int>(i);
    return -1;
  };
  // Root i's multiplicity by the winding of a small circle around it (clear of the others and
  // of the axis).
  const auto multiplicity_by_circle = [&](size_t i) {
    double r = 1e-4 * std::max(std::abs(roots[i].s), 1e-3 * scale);
    for (size_t j = 0; j < roots.size(); ++j)
      if (j != i) r = std::min(r, 0.3 * std::abs(roots[i].s - roots[j].s));
    if (roots[i].s.imag() > 0.0) r = std::min(r, 0.3 * roots[i].s.imag());
    int w = 0;
    if (Winding(op, CirclePath(roots[i].s, r, 16), &w) && w >= 1) roots[i].multiplicity = w;
  };
  std::vector<int> recheck;
  // Adds a converged root (its conjugate if below the axis) unless known; returns its index.
  const auto add = [&](NewtonResult n, int undamped, int multiplicity) {
    if (n.s.imag() < 0.0) n.s = std::conj(n.s), n.x = n.x.conjugate(), n.y = n.y.conjugate();
    if (std::abs(n.s.imag()) <= 1e-12 * std::abs(n.s)) n.s = Complex(n.s.real(), 0.0);
    if (!Inside(region, n.s) || Excluded(out.excluded, n.s)) return -1;
    // How far this root may be from a known one and still be it: its step and the rounding
    // of D at it (a bisected root's bracket is tighter than what D can tell apart).
    const double uncertainty = n.step + std::max(n.rounding, RoundingBound(op, n.s, n.x, n.y));
    if (const int j = find(n.s, uncertainty); j >= 0) {
      // The same root again: another of its modes (a semisimple repeated root) when the
      // vectors are independent; another branch of the same repeated undamped root reaching
      // it with the same vector (inverse iteration at a double root tends to one of its
      // modes) has its multiplicity taken by a small circle after the continuation.
      const Eigen::VectorXcd& y = roots[j].x;
      if (y.size() == n.x.size() && n.x.size() > 0 &&
          std::norm(y.dot(n.x)) < 0.5 * y.squaredNorm() * n.x.squaredNorm())
        roots[j].multiplicity += multiplicity;
      else if (undamped >= 0 && roots[j].undamped == undamped)
        recheck.push_back(j);
      return j;
    }
    NewtonResult p = Polish(net, n, scale);
    if (n.s.imag() == 0.0 || std::abs(p.s.imag()) <= 1e-12 * std::abs(p.s))
      p.s = Complex(p.s.real(), 0.0);  // a real root stays on the axis
    DampedRoot r;
    r.s = p.s;
    r.x = n.x, r.y = n.y;  // on op's pieces (the polish's are others)
    r.precision = p.step + p.rounding;
    r.undamped = undamped;
    r.multiplicity = multiplicity;
    r.iterations = n.iterations;
    roots.push_back(r);
    return static_cast<int>(roots.size()) - 1;
  };
  // Starting points: the undamped network's roots, continued as the damping ramps from 0 to 1
  // (Newton at each step from the last; the step halved where Newton fails).
  const NetworkModes undamped_modes = UndampedStarts(net, 1.2 * region.omega_max, region.exclusion);
  const FrequencyResult& undamped = undamped_modes.frequencies;
  for (double w : undamped.omega) out.undamped_hz.push_back(w / (2.0 * kPi));
  std::vector<std::unique_ptr<DampedOperator>> ramp;
  std::vector<double> ramp_t;
  const auto operator_at = [&](double t) -> const DampedOperator& {
    if (t >= 1.0) return op;
    for (size_t i = 0; i < ramp_t.size(); ++i)
      if (ramp_t[i] == t) return *ramp[i];
    ramp_t.push_back(t);
    ramp.push_back(std::make_unique<DampedOperator>(ScaledDamping(net, t), region, &op.counts()));
    return *ramp.back();
  };
  for (size_t k = 0; k < undamped.omega.size();) {
    const int group = std::max(1, undamped.multiplicity[k]);
    if (!(undamped.omega[k] > 0.0)) {
      k += group;
      continue;
    }
    // The undamped root's modes on these pieces (inverse subspace iteration next to it); for
    // a repeated root the basis that the damping splits (degenerate perturbation: the
    // eigenvectors of the pencil (X^T D_t X) v = mu (X^T D_s X) v, D_t the change of D with the
    // damping's scale t), so that each branch is followed from its own mode.
    const Complex s0(0.0, undamped.omega[k]);
    std::vector<Eigen::VectorXcd> seeds;
    {
      const DampedOperator& op0 = operator_at(0.0);
      const int nd = op0.dofs().n_dofs;
      Eigen::MatrixXcd X = NullBasis(op0, s0 * (1.0 + 1e-9), group);
      if (X.size() > 0) {
        if (group > 1) {
          X = Eigen::HouseholderQR<Eigen::MatrixXcd>(X).householderQ() *
              Eigen::MatrixXcd::Identity(nd, group);
          const double dt = 1e-3;
          Eigen::SparseMatrix<Complex> dD;
          const Eigen::SparseMatrix<Complex> D0 = op0.Assemble(s0, &dD);
          const Eigen::SparseMatrix<Complex> Dt = (operator_at(dt).Assemble(s0) - D0) / dt;
          const Eigen::MatrixXcd A = X.transpose() * (Dt * X), B = X.transpose() * (dD * X);
          const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> eig(
              Eigen::MatrixXcd(Eigen::PartialPivLU<Eigen::MatrixXcd>(B).solve(A)));
          if (eig.info() == Eigen::Success) X = X * eig.eigenvectors();
        }
        for (int g = 0; g < group; ++g)
          if (X.col(g).allFinite()) seeds.push_back(X.col(g) / X.col(g).cwiseAbs().maxCoeff());
      }
    }
    for (const Eigen::VectorXcd& seed : seeds) {
      Complex s = s0;
      Eigen::VectorXcd x = seed;
      double t = 0.0, step = 0.25;
      NewtonResult n;
      bool lost = false;
      while (t < 1.0 && !lost) {
        const double next = std::min(1.0, t + step);
        n = Newton(operator_at(next), s, x);
        // The same mode: its shape near the last one (MAC > 0.8; a nearby root's mode would
        // be far from it), the root not far from the last.
        const double mac = x.size() == n.x.size() && n.x.size() > 0
                               ? std::norm(x.dot(n.x)) / (x.squaredNorm() * n.x.squaredNorm())
                               : 1.0;
        if (n.converged && mac > 0.8 && std::abs(n.s - s) <= 0.5 * std::abs(s) + 0.05 * scale) {
          s = n.s, t = next, x = n.x;
          step = std::min(0.5, 2.0 * step);
        } else if (step > 1.0 / 64.0) {
          step *= 0.5;
        } else {
          lost = true;
        }
      }
      if (!lost) {
        const int i = add(n, static_cast<int>(k), 1);
        if (i >= 0 && k < undamped_modes.modes.size())
          roots[i].kind = ToString(undamped_modes.modes[k].kind);
      }
    }
    k += group;
  }
  std::sort(recheck.begin(), recheck.end());
  recheck.erase(std::unique(recheck.begin(), recheck.end()), recheck.end());
  for (const int j : recheck) multiplicity_by_circle(static_cast<size_t>(j));
  // s = 0: a free structure's rigid-body modes (D(0) singular to rounding: each a double zero
  // unless a dashpot to the ground damps it), their multiplicity by a small circle.
  if (region.sigma_min < 0.0 && region.sigma_max > 0.0) {
    int w = 0;
    if (Winding(op, CirclePath(0.0, 1e-6 * scale, 16), &w) && w > 0) {
      NewtonResult n;
      n.s = 0.0;
      n.converged = true;
      const NewtonResult near = Newton(op, Complex(1e-9 * scale, 0.0));
      n.x = near.x, n.y = near.y;
      const int r = add(n, -1, w);
      if (r >= 0) roots[r].kind = "rigid";
    }
  }
  // The real axis: sign changes of det D(sigma) (real there) on `samples` points of [lo, hi],
  // bisected.
  const auto scan_axis = [&](double lo, double hi, int samples) {
    std::vector<double> sig(samples + 1);
    std::vector<Complex> logs(samples + 1);
    std::vector<bool> ok(samples + 1);
    for (int i = 0; i <= samples; ++i) {
      sig[i] = lo + (hi - lo) * i / samples;
      ok[i] = op.LogDeterminant(Complex(sig[i], 0.0), &logs[i]);
      if (!ok[i]) {
        NewtonResult n;
        n.s = Complex(sig[i], 0.0);
        n.converged = true;
        n.x = NullVector(op, n.s);
        n.y = op.symmetric() ? n.x : NullVector(op, n.s, true);
        add(n, -1, 1);
      }
    }
    const auto sign = [](Complex l) { return std::cos(l.imag()) >= 0.0 ? 1 : -1; };
    for (int i = 0; i < samples; ++i) {
      if (!ok[i] || !ok[i + 1] || sign(logs[i]) == sign(logs[i + 1])) continue;
      double a = sig[i], b = sig[i + 1];
      const int sa = sign(logs[i]);
      for (int it = 0; it < 60 && b - a > 4.0 * kEps * std::max(std::abs(a), std::abs(b)); ++it) {
        const double m = 0.5 * (a + b);
        Complex lm;
        if (!op.LogDeterminant(Complex(m, 0.0), &lm)) {
          a = b = m;
          break;
        }
        (sign(lm) == sa ? a : b) = m;
      }
      // The root bisected to rounding; its mode by inverse iteration next to it (Newton from
      // here could wander to another root's vector).
      NewtonResult n;
      n.s = Complex(0.5 * (a + b), 0.0);
      n.step = 0.5 * (b - a);
      n.converged = true;
      n.x = NullVector(op, n.s);
      n.y = op.symmetric() ? n.x : NullVector(op, n.s, true);
      const int r = add(n, -1, 1);
      if (r >= 0 && roots[r].kind.empty()) roots[r].kind = "real";
    }
  };
  scan_axis(region.sigma_min, region.sigma_max, 64);
  const auto total = [&]() {
    int found = 0;
    for (const DampedRoot& r : roots) found += (r.s.imag() > 0.0 ? 2 : 1) * r.multiplicity;
    return found;
  };
  // Defective roots: two roots coalesced with one mode (a mode at its critical damping), where
  // the slope x^T D' x vanishes and Newton converges only linearly, to about sqrt(eps) of the
  // root (a real one then shows a spurious imaginary part): their multiplicity by a small
  // circle, and a root that close to the axis is put on it.
  for (DampedRoot& r : roots) {
    const bool near_axis = r.s.imag() != 0.0 && std::abs(r.s.imag()) < 1e-6 * std::abs(r.s);
    if (r.iterations < 15 && !near_axis) continue;
    int w = 0;
    const double radius = 1e-4 * std::max(std::abs(r.s), 1e-3 * scale);
    if (!Winding(op,
                 CirclePath(Complex(r.s.real(), std::abs(r.s.imag()) < radius ? 0.0 : r.s.imag()),
                            radius, 16),
                 &w) ||
        w < 2)
      continue;
    r.multiplicity = w;
    r.defective = true;
    if (std::abs(r.s.imag()) < radius) r.s = Complex(r.s.real(), 0.0);
    r.precision = std::max(r.precision, std::sqrt(kEps) * std::abs(r.s));
  }
  out.found = total();
  // The count does not close: multiplicities by small circles, then boxes of the upper
  // half-region bisected while they hold more roots than found, Newton from the boxes left.
  if (out.found != out.count) {
    // Real roots closer together than the axis scan's spacing (near a critical damping): the
    // axis next to each real root, finely.
    const std::vector<DampedRoot> known = roots;
    for (const DampedRoot& q : known) {
      if (q.s.imag() != 0.0) continue;
      for (const double level : {1.0, 1e-2, 1e-4}) {
        const double h = level * (region.sigma_max - region.sigma_min) / 64.0;
        scan_axis(std::max(region.sigma_min, q.s.real() - h),
                  std::min(region.sigma_max, q.s.real() + h), 64);
      }
    }
    for (size_t i = 0; i < roots.size(); ++i) multiplicity_by_circle(i);
    out.found = total();
    struct Box {
      double s0, s1, w0, w1;
    };
    std::vector<Box> boxes = {
        {region.sigma_min, region.sigma_max, 0.0098 * region.omega_max, region.omega_max}};
    int guard = 0;
    while (!boxes.empty() && ++guard < 400 && out.found != out.count) {
      const Box b = boxes.back();
      boxes.pop_back();
      // A box that meets a square: the parts of it outside the square instead.
      bool cut = false;
      for (const DampedExclusion& e : out.excluded) {
        const double q0 = e.center.real() - e.half_width, q1 = e.center.real() + e.half_width;
        const double p0 = e.center.imag() - e.half_width, p1 = e.center.imag() + e.half_width;
        if (q1 <= b.s0 || q0 >= b.s1 || p1 <= b.w0 || p0 >= b.w1) continue;
        const double m0 = std::max(b.s0, q0), m1 = std::min(b.s1, q1);
        if (q0 > b.s0) boxes.push_back({b.s0, q0, b.w0, b.w1});
        if (q1 < b.s1) boxes.push_back({q1, b.s1, b.w0, b.w1});
        if (p0 > b.w0) boxes.push_back({m0, m1, b.w0, p0});
        if (p1 < b.w1) boxes.push_back({m0, m1, p1, b.w1});
        cut = true;
        break;
      }
      if (cut) continue;
      int w = 0;
      if (!Winding(op, BoxPath(b.s0, b.s1, b.w0, b.w1, 8), &w)) continue;
      int inside = 0;
      for (const DampedRoot& r : roots)
        if (r.s.real() > b.s0 && r.s.real() < b.s1 && r.s.imag() > b.w0 && r.s.imag() < b.w1)
          inside += r.multiplicity;
      if (w <= inside) continue;
      const NewtonResult n = Newton(op, Complex(0.5 * (b.s0 + b.s1), 0.5 * (b.w0 + b.w1)));
      const size_t before = roots.size();
      if (n.converged) add(n, -1, 1);
      if (roots.size() > before) {
        out.found = total();
        boxes.push_back(b);  // look again: it may hold more
        continue;
      }
      const double sm = b.s0 + 0.4913 * (b.s1 - b.s0), wm = b.w0 + 0.5087 * (b.w1 - b.w0);
      boxes.push_back({b.s0, sm, b.w0, wm});
      boxes.push_back({sm, b.s1, b.w0, wm});
      boxes.push_back({b.s0, sm, wm, b.w1});
      boxes.push_back({sm, b.s1, wm, b.w1});
    }
  }
  // Each root's mode, frequency and damping ratio, and the MAC of its mode with the undamped
  // mode it continues (node translations and rotations times the extent, MacVector).
  const double extent = NetworkExtent(net);
  for (DampedRoot& r : roots) {
    if (r.x.size() != op.dofs().n_dofs || !(r.x.cwiseAbs().maxCoeff() > 0.0)) {
      const NewtonResult near = Newton(op, r.s + Complex(1e-9 * std::max(1.0, std::abs(r.s)), 0.0));
      r.x = near.x, r.y = near.y;
    }
    DescribeRoot(op, &r);
    if (r.undamped < 0 || r.undamped >= static_cast<int>(undamped_modes.modes.size())) continue;
    // A repeated undamped root: the MAC with its modes' subspace (the share of the mode in
    // their span), as any combination of them is one of its modes.
    const int first = r.undamped;
    const int group = std::max(1, undamped_modes.modes[first].multiplicity);
    const Eigen::Index size = 6 * r.node_displacements.rows();
    Eigen::MatrixXd Phi(size, group);
    for (int g = 0; g < group && first + g < static_cast<int>(undamped_modes.modes.size()); ++g)
      Phi.col(g) = MacVector(undamped_modes.modes[first + g], extent);
    Eigen::VectorXcd v(size);
    for (Eigen::Index n = 0; n < r.node_displacements.rows(); ++n)
      for (int k = 0; k < 6; ++k)
        v(6 * n + k) = r.node_displacements(n, k) * (k < 3 ? 1.0 : extent);
    const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(Phi).householderQ() *
                              Eigen::MatrixXd::Identity(size, group);
    if (v.squaredNorm() > 0.0 && Phi.allFinite())
      r.mac_undamped = (Q.transpose().cast<Complex>() * v).squaredNorm() / v.squaredNorm();
  }
  std::sort(roots.begin(), roots.end(),
            [](const DampedRoot& a, const DampedRoot& b) { return std::abs(a.s) < std::abs(b.s); });
  out.roots = roots;
  // Stable, marginal (Re s within its precision of the imaginary axis) or unstable.
  for (const DampedRoot& r : roots) {
    const int n = (r.s.imag() > 0.0 ? 2 : 1) * r.multiplicity;
    const double axis = std::max(r.precision, 1e-12 * std::abs(r.s));
    if (r.s.real() > axis)
      out.unstable += n;
    else if (r.s.real() >= -axis)
      out.marginal += n;
  }
  for (DampedExclusion& e : out.excluded)
    for (const DampedRoot& r : roots)
      if (std::abs(r.s.real() - e.center.real()) <= 4.0 * e.half_width &&
          std::abs(r.s.imag() - e.center.imag()) <= 4.0 * e.half_width)
        ++e.roots_near;
  out.evaluations = op.evaluations();
  if (out.found != out.count) {
    out.status = ComputationStatus::kNumericalIssue;
    out.message = "damped roots: the argument principle counts " + std::to_string(out.count) +
                  " roots in the region (both half-planes), " + std::to_string(out.found) +
                  " were found (the real ones once, the others with their conjugates)";
  }
  return out;
}

}  // namespace

DampedRoots DampedNetworkRoots(const Network<double>& net, const DampedRegion& requested) {
  // Long pieces first (fewer DOFs; their poles cancelled). A count that does not close there
  // is searched again on pole-free pieces: e.g. a piece's clamped-clamped root that is also a
  // root of the network, a zero of the cancelled determinant that D does not show (a mode with
  // a node at every joint of a member's equal pieces).
  DampedRoots fast = SearchRoots(net, requested, kLongPieceSize);
  if (fast.status == ComputationStatus::kSuccess) return fast;
  DampedRoots out = SearchRoots(net, requested, kPoleFreePieceSize);
  out.evaluations += fast.evaluations;
  out.notes.push_back("searched again on pole-free pieces: on long pieces " + fast.message);
  return out;
}

Eigen::MatrixXcd DampedRootDerivatives(const Network<double>& net, const DampedRoots& roots,
                                       const std::vector<std::string>& names) {
  const DampedOperator op(net, roots.region, roots.counts.empty() ? nullptr : &roots.counts);
  Eigen::MatrixXcd out(static_cast<Eigen::Index>(roots.roots.size()),
                       static_cast<Eigen::Index>(names.size()));
  for (size_t i = 0; i < roots.roots.size(); ++i) {
    const DampedRoot& r = roots.roots[i];
    if (r.defective || r.multiplicity != 1 || r.x.size() != op.dofs().n_dofs) {
      out.row(static_cast<Eigen::Index>(i)).setConstant(Complex(kNaN, kNaN));
      continue;
    }
    Eigen::SparseMatrix<Complex> dD;
    op.Assemble(r.s, &dD);
    const Eigen::VectorXcd& y = r.y.size() == r.x.size() ? r.y : r.x;
    const Complex slope = y.transpose() * (dD * r.x);
    for (size_t j = 0; j < names.size(); ++j)
      out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          -op.ParameterForm(r.s, names[j], r.x, y) / slope;
  }
  return out;
}

NetworkResponse DampedHarmonicResponse(const Network<double>& net, double omega,
                                       const std::vector<NodeLoad>& loads) {
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw std::invalid_argument("network '" + net.name + "': damped response at omega = " +
                                std::to_string(omega) + ", expected a finite omega > 0 (rad/s)");
  // A thin region around i omega: its pieces are those D(i omega) needs.
  const DampedOperator op(net, DampedRegion{-0.01 * omega, 0.01 * omega, omega}, nullptr, true);
  const Eigen::VectorXcd f = NetworkLoadVector(op.structure(), op.dofs(), loads).cast<Complex>();
  NetworkResponse out;
  out.complex = true;
  out.node_displacements = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(net.nodes.size()), 6);
  out.node_displacements_imag = out.node_displacements;
  const Eigen::SparseMatrix<Complex> D = op.Assemble(Complex(0.0, omega));
  bool ok = false;
  DampedOperator::Factorisation& lu = op.Factor(D, &ok);
  const Eigen::VectorXcd u = ok ? Eigen::VectorXcd(lu.solve(f)) : Eigen::VectorXcd();
  const double residual = ok && f.norm() > 0.0 ? (D * u - f).norm() / f.norm() : 0.0;
  if (!ok || !u.allFinite() || !(residual <= 1e-8)) {
    out.status = ComputationStatus::kNumericalIssue;
    out.message = "network '" + net.name +
                  "': D(i omega) is singular at omega = " + std::to_string(omega) +
                  " rad/s (an undamped root; residual " + std::to_string(residual) + ")";
    return out;
  }
  for (size_t n = 0; n < net.nodes.size(); ++n) {
    const Eigen::Matrix<Complex, 6, 1> d = NodeDisplacements(op.dofs(), static_cast<int>(n), u);
    out.node_displacements.row(static_cast<Eigen::Index>(n)) = d.real().transpose();
    out.node_displacements_imag.row(static_cast<Eigen::Index>(n)) = d.imag().transpose();
  }
  return out;
}

Eigen::MatrixXcd DampedRepeatedRootDerivatives(const Network<double>& net, const DampedRoots& roots,
                                               size_t i, const std::vector<std::string>& names,
                                               const Eigen::MatrixXd* directions) {
  const DampedRoot& r = roots.roots.at(i);
  const int m = r.multiplicity;
  if (directions != nullptr && directions->rows() != static_cast<Eigen::Index>(names.size()))
    throw std::invalid_argument(
        "DampedRepeatedRootDerivatives: " + std::to_string(directions->rows()) +
        " direction rows for " + std::to_string(names.size()) + " parameters");
  const Eigen::Index columns =
      directions != nullptr ? directions->cols() : static_cast<Eigen::Index>(names.size());
  Eigen::MatrixXcd out = Eigen::MatrixXcd::Constant(m, columns, Complex(kNaN, kNaN));
  if (r.defective) return out;
  const DampedOperator op(net, roots.region, roots.counts.empty() ? nullptr : &roots.counts);
  const int n = op.dofs().n_dofs;
  // The null space: inverse subspace iteration next to the root (its m eigenvalues are then
  // the smallest by far), orthonormalised.
  Eigen::MatrixXcd X = NullBasis(op, r.s + 1e-9 * std::max(std::abs(r.s), 1.0), m);
  if (X.size() == 0) return out;
  X = Eigen::HouseholderQR<Eigen::MatrixXcd>(X).householderQ() * Eigen::MatrixXcd::Identity(n, m);
  // The left null space (D^T's; X itself for a symmetric D).
  Eigen::MatrixXcd Y = X;
  if (!op.symmetric()) {
    Y = NullBasis(op, r.s + 1e-9 * std::max(std::abs(r.s), 1.0), m, true);
    if (Y.size() == 0) return out;
    Y = Eigen::HouseholderQR<Eigen::MatrixXcd>(Y).householderQ() * Eigen::MatrixXcd::Identity(n, m);
  }
  Eigen::SparseMatrix<Complex> dD;
  op.Assemble(r.s, &dD);
  const Eigen::MatrixXcd As = Y.transpose() * (dD * X);
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(As);
  // Y^T D_p X per parameter; a direction's is their combination (linear in the change).
  std::vector<Eigen::MatrixXcd> forms(names.size(), Eigen::MatrixXcd(m, m));
  for (size_t j = 0; j < names.size(); ++j)
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b)
        forms[j](a, b) =
            op.ParameterForm(r.s, names[j], Eigen::VectorXcd(X.col(b)), Eigen::VectorXcd(Y.col(a)));
  for (Eigen::Index c = 0; c < columns; ++c) {
    Eigen::MatrixXcd Ap = Eigen::MatrixXcd::Zero(m, m);
    for (size_t j = 0; j < names.size(); ++j) {
      const double w = directions != nullptr ? (*directions)(static_cast<Eigen::Index>(j), c)
                                             : (static_cast<Eigen::Index>(j) == c ? 1.0 : 0.0);
      if (w != 0.0) Ap += w * forms[j];
    }
    const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> eig(Eigen::MatrixXcd(-lu.solve(Ap)));
    std::vector<Complex> mu(eig.eigenvalues().data(), eig.eigenvalues().data() + m);
    std::sort(mu.begin(), mu.end(), [](const Complex& a, const Complex& b) {
      return a.imag() != b.imag() ? a.imag() < b.imag() : a.real() < b.real();
    });
    for (int k = 0; k < m; ++k) out(k, c) = mu[k];
  }
  return out;
}

}  // namespace holzer
