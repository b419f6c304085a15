#include "core/network/network_response.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <tuple>
#include <type_traits>

#include "core/network/network_assembly.hpp"
#include "core/network/network_tails.hpp"
#include "core/semi_infinite.hpp"

namespace holzer {

Eigen::VectorXd NetworkLoadVector(const Network<double>& structure, const NetworkDofMap& dofs,
                                  const std::vector<NodeLoad>& loads) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs.n_dofs);
  for (const NodeLoad& load : loads) {
    if (load.node < 0 || load.node >= static_cast<int>(structure.nodes.size()))
      throw std::invalid_argument("network '" + structure.name + "': load at node index " +
                                  std::to_string(load.node) + ", expected 0.." +
                                  std::to_string(structure.nodes.size() - 1));
    if (!load.load.allFinite())
      throw std::invalid_argument("network '" + structure.name + "': load at node '" +
                                  structure.nodes[load.node].name + "' is not finite");
    for (int k = 0; k < 6; ++k) {
      if (!structure.solved[k] && load.load(k) != 0.0)
        throw std::invalid_argument("network '" + structure.name + "': a load on " +
                                    kNodeDofNames[k] + " at node '" +
                                    structure.nodes[load.node].name +
                                    "', which the network does not solve (it is a plane network)");
      const int g = dofs.node_dof[load.node][k];
      if (g >= 0) f(g) += load.load(k);
    }
  }
  return f;
}

namespace {

/// (1 - cos x) / x^2 and sin x / x as functions of s = x^2 (s < 0: cosh and sinh of
/// sqrt(-s)), by their series near 0.
template <class T>
void RodParticularFactors(const T& s, T* c, T* sn) {
  using std::cos, std::cosh, std::sin, std::sinh, std::sqrt;
  if (std::abs(Value(s)) < 1e-3) {
    *c = 0.5 - s * (1.0 / 24.0 - s * (1.0 / 720.0 - s / 40320.0));
    *sn = 1.0 - s * (1.0 / 6.0 - s * (1.0 / 120.0 - s / 5040.0));
    return;
  }
  if (Value(s) > 0.0) {
    const T x = sqrt(s);
    *c = (1.0 - cos(x)) / s;
    *sn = sin(x) / x;
    return;
  }
  const T y = sqrt(-s);
  *c = (cosh(y) - 1.0) / -s;
  *sn = sinh(y) / y;
}

/// cos of sqrt(s) (cosh of sqrt(-s) for s < 0), by its series near 0 (where sqrt has no
/// derivative).
template <class T>
T CosOfRoot(const T& s) {
  using std::cos, std::cosh, std::sqrt;
  if (std::abs(Value(s)) < 1e-3)
    return 1.0 - s * (0.5 - s * (1.0 / 24.0 - s * (1.0 / 720.0 - s / 40320.0)));
  return Value(s) >= 0.0 ? T(cos(sqrt(s))) : T(cosh(sqrt(-s)));
}

/// sin(sqrt(s)) / sqrt(s) (sinh for s < 0), 1 at s = 0.
template <class T>
T SincOfRoot(const T& s) {
  T c, sn;
  RodParticularFactors(s, &c, &sn);
  return sn;
}

/// A rod's (u, S u') at z in [0, L] from its end displacements (u_a, u_b) and a uniform load q
/// along it: S u'' + (mu omega^2 - k) u = -q (own derivation: u = u_a sin(x (1 - zeta)) / sin x +
/// u_b sin(x zeta) / sin x, zeta = z / L, x^2 = RodFrequencyParameter, written with
/// sin(x y) / sin x = y SincOfRoot(x^2 y^2) / SincOfRoot(x^2); the particular solution of zero
/// state at z = 0 is u_p = -(q z^2 / S) C(x^2 zeta^2), S u_p' = -q z Sn(x^2 zeta^2), and the
/// homogeneous part takes the end displacements less u_p's).
template <class T>
Eigen::Matrix<T, 2, 1> RodStateAt(const T& S, const T& mu, const T& k, const T& L, const T& omega,
                                  const T& u_a, const T& u_b, const T& q, const T& z) {
  const T s = RodFrequencyParameter(S, mu, k, L, omega), zeta = z / L;
  const bool loaded = !IsStructuralZero(q);
  T c_end = 0.0 * s, sn_end = 1.0 + 0.0 * s, c_z = c_end, sn_z = sn_end;
  if (loaded) {
    RodParticularFactors(s, &c_end, &sn_end);
    RodParticularFactors(T(s * zeta * zeta), &c_z, &sn_z);
  }
  const T ub = loaded ? T(u_b + q * L * L / S * c_end) : u_b;  // less u_p(L)
  const T den = SincOfRoot(s), a = 1.0 - zeta;
  const T u =
      (u_a * a * SincOfRoot(T(s * a * a)) + ub * zeta * SincOfRoot(T(s * zeta * zeta))) / den;
  const T du = (-u_a * CosOfRoot(T(s * a * a)) + ub * CosOfRoot(T(s * zeta * zeta))) / (L * den);
  Eigen::Matrix<T, 2, 1> out;
  if (!loaded) {
    out << u, S * du;
    return out;
  }
  out << u - q * z * z / S * c_z, S * du - q * z * sn_z;
  return out;
}

}  // namespace

template <class T>
void PieceStateAt(const Section<T>& section, const T& L, const T& omega, const MotionSet& motions,
                  const Vector12<T>& d, const Vector3<T>& q_local, const T& z, Vector6<T>* u,
                  Vector6<T>* resultant) {
  const Section<T> s = EffectiveSection(section, omega);
  const T zero = L * 0.0 + omega * 0.0 + z * 0.0;
  for (int k = 0; k < 6; ++k) (*u)(k) = (*resultant)(k) = zero;
  for (const MemberMotion p : {MemberMotion::kBendingX, MemberMotion::kBendingY}) {
    if (!motions[static_cast<int>(p)]) continue;
    const BendingPlane<T> plane = PlaneOf(s, p);
    const Vector4<T> dp = MotionDisplacements(p, d);
    const T q = q_local(p == MemberMotion::kBendingX ? 0 : 1);
    Vector4<T> state;  // (w, theta, M, V)
    if (IsTimoshenko(plane.kGA)) {
      if (!IsStructuralZero(q))
        throw std::invalid_argument(
            "a distributed load across a Timoshenko bending plane (kGAx, kGAy > 0) is not "
            "provided");
      state = TimoshenkoStateAt(TimoshenkoProperties<T>{L, plane.EI, plane.kGA, plane.m, plane.rI},
                                omega, dp, z);
      state(3) = -state(3);  // V = -Q
    } else {
      const BeamProperties<T> beam{L, plane.EI, plane.m, plane.k, plane.F0, plane.G};
      Vector4<T> dh = dp;
      if (IsStructuralZero(q)) {
        state = BeamStateAt(beam, omega, dh, z);
      } else {
        const Vector4<T> end = AxialParticularState(beam, omega, q, L);
        dh(2) -= end(0);
        dh(3) -= end(1);
        state = BeamStateAt(beam, omega, dh, z) + AxialParticularState(beam, omega, q, z);
      }
    }
    // The part beyond the point acting on the part before: the moment EI w'' about the
    // plane's rotation axis and the force -EI w''' along w (PlanarResponseOnNetwork's rule in
    // the local frame; bending along e_y turns about -e_x).
    if (p == MemberMotion::kBendingX) {
      (*u)(0) = state(0), (*u)(4) = state(1);
      (*resultant)(0) = -state(3), (*resultant)(4) = state(2);
    } else {
      (*u)(1) = state(0), (*u)(3) = -state(1);
      (*resultant)(1) = -state(3), (*resultant)(3) = -state(2);
    }
  }
  if (motions[static_cast<int>(MemberMotion::kAxial)]) {
    const Eigen::Matrix<T, 2, 1> r =
        RodStateAt(s.EA, s.m, s.kz, L, omega, d(2), d(8), T(q_local(2)), z);
    (*u)(2) = r(0), (*resultant)(2) = r(1);
  }
  if (motions[static_cast<int>(MemberMotion::kTorsion)]) {
    const Eigen::Matrix<T, 2, 1> r = RodStateAt(s.GJ, s.Ip, s.krz, L, omega, d(5), d(11), zero, z);
    (*u)(5) = r(0), (*resultant)(5) = r(1);
  }
}

template <class T>
Vector12<T> DistributedLoadEndForces(const Section<T>& section, const T& L, const T& omega,
                                     const Vector3<T>& q_local, const MotionSet& motions) {
  const Section<T> s = EffectiveSection(section, omega);
  const T zero = L * 0.0 + omega * 0.0;
  Vector12<T> f;
  for (int k = 0; k < 12; ++k) f(k) = zero;
  auto scatter = [&f](MemberMotion motion, const Vector4<T>& fp) {
    const MotionDofs sel = MotionSelection(motion);
    for (int r = 0; r < sel.size; ++r) f(sel.index[r]) += sel.sign[r] * fp(r);
  };
  for (const MemberMotion motion : {MemberMotion::kBendingX, MemberMotion::kBendingY}) {
    const T q = q_local(motion == MemberMotion::kBendingX ? 0 : 1);
    if (IsStructuralZero(q) || !motions[static_cast<int>(motion)]) continue;
    const BendingPlane<T> p = PlaneOf(s, motion);
    if (IsTimoshenko(p.kGA))
      throw std::invalid_argument(
          "a distributed load across a Timoshenko bending plane (kGAx, kGAy > 0) is not "
          "provided");
    const BeamProperties<T> beam{L, p.EI, p.m, p.k, p.F0, p.G};
    // Zero state at x = 0: d_p = (0, 0, w(L), theta(L)); its end forces (V(0), -M(0), -V(L),
    // M(L)) = (0, 0, -V(L), M(L)).
    const Vector4<T> z = AxialParticularState(beam, omega, q, L);
    Vector4<T> dp, Fp;
    dp << zero, zero, z(0), z(1);
    Fp << zero, zero, -z(3), z(2);
    scatter(motion, BendingDynamicStiffness(L, p, omega) * dp - Fp);
  }
  if (!IsStructuralZero(q_local(2)) && motions[static_cast<int>(MemberMotion::kAxial)]) {
    // S u'' + (m w^2 - k) u = -q: u_p(L) = -(q L^2 / S) C, S u_p'(L) = -q L Sn, end forces
    // (-S u'(0), S u'(L)) = (0, -q L Sn).
    const T q = q_local(2), x2 = RodFrequencyParameter(s.EA, s.m, s.kz, L, omega);
    T c, sn;
    RodParticularFactors(x2, &c, &sn);
    Eigen::Matrix<T, 2, 1> dp, Fp;
    dp << zero, -q * L * L / s.EA * c;
    Fp << zero, -q * L * sn;
    const Eigen::Matrix<T, 2, 1> fp2 = RodDynamicStiffness(s.EA, s.m, s.kz, L, omega) * dp - Fp;
    Vector4<T> fp;
    fp << fp2(0), fp2(1), zero, zero;
    scatter(MemberMotion::kAxial, fp);
  }
  return f;
}

template <class T>
Eigen::Matrix<T, Eigen::Dynamic, 1> NetworkStiffnessTimes(
    const Network<T>& net, const NetworkDofMap& dofs, const T& omega, const Eigen::VectorXd& x,
    Eigen::Matrix<T, Eigen::Dynamic, 1>* imaginary) {
  const T zero = omega * 0.0;  // every entry carries omega's derivative length
  Eigen::Matrix<T, Eigen::Dynamic, 1> y(dofs.n_dofs);
  for (int i = 0; i < dofs.n_dofs; ++i) y(i) = zero;
  if (imaginary != nullptr) *imaginary = y;
  auto scatter = [&dofs](int node, const Vector6<T>& f, Eigen::Matrix<T, Eigen::Dynamic, 1>* v) {
    for (int k = 0; k < 6; ++k)
      if (dofs.node_dof[node][k] >= 0) (*v)(dofs.node_dof[node][k]) += f(k);
  };
  const auto value = [](const T& v) { return Value(v); };
  for (size_t m = 0; m < net.members.size(); ++m) {
    const int member = static_cast<int>(m);
    const NetworkMember<T>& mem = net.members[m];
    const MemberGeometry<T> g = Geometry(net, member);
    if constexpr (!std::is_same_v<T, double>) {
      Matrix12<double> Td;
      // T in double where the frame carries no derivative (the common case: a few parameters
      // seeded), and a K x all in double where the section, length and omega carry none
      // either: only the derivatives that exist are carried.
      if (ValueTransformation(net, member, g, &Td)) {
        const bool section_fixed =
            IsConstant(omega) && IsConstant(g.L) && IsConstantSection(mem.section);
        Vector12<double> xm;
        xm << NodeDisplacements(dofs, mem.node_a, x), NodeDisplacements(dofs, mem.node_b, x);
        if (xm.isZero(0.0)) continue;
        const Vector12<double> d = Td * xm;
        const MotionSet motions = SolvedMotions(net.solved, Td);
        Vector12<T> f;
        if (section_fixed) {
          const Matrix12<double> K = LocalDynamicStiffness(MapSection<double>(mem.section, value),
                                                           Value(g.L), Value(omega), motions);
          const Vector12<double> fd = Td.transpose() * (K * d);
          for (int a = 0; a < 12; ++a) f(a) = zero + fd(a);
        } else {
          const Matrix12<T> K = LocalDynamicStiffness(mem.section, g.L, omega, motions);
          Vector12<T> kd;
          for (int a = 0; a < 12; ++a) {
            kd(a) = f(a) = zero;
            for (int b = 0; b < 12; ++b)
              if (d(b) != 0.0 && !IsStructuralZero(K(a, b))) kd(a) += K(a, b) * d(b);
          }
          for (int b = 0; b < 12; ++b)
            for (int a = 0; a < 12; ++a)
              if (Td(a, b) != 0.0) f(b) += Td(a, b) * kd(a);
        }
        scatter(mem.node_a, f.template head<6>(), &y);
        scatter(mem.node_b, f.template tail<6>(), &y);
        continue;
      }
    }
    const Matrix12<T> Tm = MemberTransformation(net, member, g);
    Matrix12<T> K =
        LocalDynamicStiffness(net.members[m].section, g.L, omega, SolvedMotions(net, Tm));
    MakeCoherent(K, zero);
    Vector12<double> xm;
    xm << NodeDisplacements(dofs, net.members[m].node_a, x),
        NodeDisplacements(dofs, net.members[m].node_b, x);
    if (xm.isZero(0.0)) continue;
    // d = Tm x, f = Tm^T K d, skipping the structural zeros of Tm and K (most of them in a
    // plane network or along an axis).
    std::array<std::array<bool, 12>, 12> t_nonzero, k_nonzero;
    for (int a = 0; a < 12; ++a)
      for (int b = 0; b < 12; ++b) {
        t_nonzero[a][b] = !IsStructuralZero(Tm(a, b));
        k_nonzero[a][b] = !IsStructuralZero(K(a, b));
      }
    Vector12<T> d, kd, f;
    for (int a = 0; a < 12; ++a) {
      d(a) = kd(a) = f(a) = zero;
      for (int b = 0; b < 12; ++b)
        if (xm(b) != 0.0 && t_nonzero[a][b]) d(a) += Tm(a, b) * xm(b);
    }
    for (int a = 0; a < 12; ++a)
      for (int b = 0; b < 12; ++b)
        if (k_nonzero[a][b]) kd(a) += K(a, b) * d(b);
    for (int b = 0; b < 12; ++b)
      for (int a = 0; a < 12; ++a)
        if (t_nonzero[a][b]) f(b) += Tm(a, b) * kd(a);
    scatter(net.members[m].node_a, f.template head<6>(), &y);
    scatter(net.members[m].node_b, f.template tail<6>(), &y);
  }
  const NodeAttachments at = AttachmentsAtNodes(net);
  for (size_t n = 0; n < net.nodes.size(); ++n) {
    if (at.bodies[n].empty() && at.springs[n].empty()) continue;
    const Matrix6<T> G = NodeGroundMatrix(net, at, static_cast<int>(n), omega);
    const Eigen::Matrix<double, 6, 1> xn = NodeDisplacements(dofs, static_cast<int>(n), x);
    Vector6<T> f;
    for (int a = 0; a < 6; ++a) {
      f(a) = zero;
      for (int b = 0; b < 6; ++b)
        if (xn(b) != 0.0) f(a) += G(a, b) * xn(b);
    }
    scatter(static_cast<int>(n), f, &y);
  }
  for (size_t t = 0; t < net.tails.size(); ++t) {
    const int tail = static_cast<int>(t);
    const Eigen::Matrix<double, 6, 1> xn = NodeDisplacements(dofs, net.tails[t].node, x);
    if (xn.isZero(0.0)) continue;
    auto [kr, ki] = TailGlobalStiffness(net, tail, omega, TailSolvedMotions(net, tail));
    MakeCoherent(kr, zero);
    MakeCoherent(ki, zero);
    Vector6<T> fr, fi;
    for (int a = 0; a < 6; ++a) {
      fr(a) = fi(a) = zero;
      for (int b = 0; b < 6; ++b)
        if (xn(b) != 0.0) fr(a) += kr(a, b) * xn(b), fi(a) += ki(a, b) * xn(b);
    }
    scatter(net.tails[t].node, fr, &y);
    if (imaginary != nullptr) scatter(net.tails[t].node, fi, imaginary);
  }
  return y;
}

template <class T>
void AddPieceDistributedLoad(const Network<T>& structure, const NetworkDofMap& dofs, int piece,
                             const T& omega, const Vector3<T>& q_global,
                             Eigen::Matrix<T, Eigen::Dynamic, 1>* f) {
  const MemberGeometry<T> g = Geometry(structure, piece);
  const Matrix12<T> Tm = MemberTransformation(structure, piece, g);
  const Vector12<T> fe =
      Tm.transpose() * DistributedLoadEndForces(structure.members[piece].section, g.L, omega,
                                                Vector3<T>(g.R * q_global),
                                                SolvedMotions(structure, Tm));
  const std::array<int, 12> index = MemberDofIndices(structure, dofs, piece);
  for (int k = 0; k < 12; ++k)
    if (index[k] >= 0) (*f)(index[k]) += fe(k);
}

NetworkResponseSolver::NetworkResponseSolver(const Network<double>& net, double omega)
    : name_(net.name), omega_(omega), op_(net) {
  if (!(omega >= 0.0) || !std::isfinite(omega))
    throw std::invalid_argument("network '" + net.name + "': response at omega = " +
                                std::to_string(omega) + ", expected a finite omega >= 0 (rad/s)");
  if (const std::string damping = FirstDamping(net); omega > 0.0 && !damping.empty())
    throw std::invalid_argument("network '" + net.name + "' is damped (" + damping +
                                "): its harmonic response is complex (DampedHarmonicResponse, "
                                "core/network/damped_network.hpp; node loads and node outputs)");
  if (omega == 0.0) {
    const int rigid = NetworkRigidBodyModeCount(net);
    if (rigid > 0)
      throw std::invalid_argument("network '" + net.name + "' has " + std::to_string(rigid) +
                                  " rigid-body modes: a static deflection needs supports (or "
                                  "foundations) that hold every rigid motion");
  }
  structure_ = &op_.StructureAt(omega);
  first_piece_.assign(1, 0);
  for (size_t i = 0; i < net.members.size(); ++i) {
    first_piece_.push_back(first_piece_.back() + std::max(1, structure_->counts[i]));
    member_axes_.push_back(Geometry(net, static_cast<int>(i)).R);
  }
  const int n = structure_->dofs.n_dofs;
  if (n == 0) return;
  matrix_ = op_.AssembleAt(omega, structure_->counts);
  // A tail at its cut-off exactly has no bounded response: a status, as a singular K.
  for (size_t t = 0; t < structure_->net.tails.size() && cut_off_.empty(); ++t)
    cut_off_ = NetworkTailAtCutOff(structure_->net, static_cast<int>(t), omega);
  if (!cut_off_.empty()) return;
  // The tails' end stiffnesses on their nodes' DOFs: real parts into K, imaginary apart.
  std::vector<Eigen::Triplet<double>> re, im;
  for (size_t t = 0; t < structure_->net.tails.size(); ++t) {
    const int tail = static_cast<int>(t);
    const auto [kr, ki] =
        TailGlobalStiffness(structure_->net, tail, omega, TailSolvedMotions(structure_->net, tail));
    const std::array<int, 6>& g = structure_->dofs.node_dof[structure_->net.tails[t].node];
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) {
        if (g[r] < 0 || g[c] < 0) continue;
        if (kr(r, c) != 0.0) re.emplace_back(g[r], g[c], kr(r, c));
        if (ki(r, c) != 0.0) im.emplace_back(g[r], g[c], ki(r, c));
      }
  }
  Eigen::SparseMatrix<double> tails(n, n);
  tails.setFromTriplets(re.begin(), re.end());
  matrix_ += tails;
  imag_.resize(n, n);
  imag_.setFromTriplets(im.begin(), im.end());
  radiating_ = imag_.nonZeros() > 0;
  dense_ = n <= kDenseLuLimit;
  if (!radiating_) {
    regular_ = FactoriseK(matrix_, dense_, &dense_lu_, &lu_);
    return;
  }
  const Eigen::SparseMatrix<std::complex<double>> K =
      matrix_.cast<std::complex<double>>() +
      std::complex<double>(0.0, 1.0) * imag_.cast<std::complex<double>>();
  regular_ = FactoriseK(K, dense_, &dense_complex_lu_, &complex_lu_);
}

ComputationStatus NetworkResponseSolver::CheckResidual(double residual, bool finite,
                                                       std::string* message) const {
  if (finite && residual <= 1e-8) return ComputationStatus::kSuccess;
  char text[200];
  std::snprintf(text, sizeof(text),
                "': K(%.9g rad/s) u = f solved only to a relative residual %.3g (omega at or "
                "near a natural frequency?)",
                omega_, residual);
  *message = "network '" + name_ + text;
  return ComputationStatus::kNumericalIssue;
}

ComputationStatus NetworkResponseSolver::Solve(const Eigen::VectorXd& f, Eigen::VectorXd* x,
                                               std::string* message) const {
  *x = Eigen::VectorXd::Zero(structure_->dofs.n_dofs);
  if (!cut_off_.empty()) {
    *message = cut_off_;
    return ComputationStatus::kNumericalIssue;
  }
  if (structure_->dofs.n_dofs == 0) return ComputationStatus::kSuccess;
  if (radiating_)
    throw std::invalid_argument("network '" + name_ + "': at " + std::to_string(omega_) +
                                " rad/s a tail radiates, so the response is complex: a real "
                                "solve (and its derivatives) is not defined there");
  if (!regular_) {
    *message = "network '" + name_ + "': K(" + std::to_string(omega_) +
               " rad/s) is singular (at omega > 0: a natural frequency of the network)";
    return ComputationStatus::kNumericalIssue;
  }
  *x = dense_ ? Eigen::VectorXd(dense_lu_.solve(f)) : Eigen::VectorXd(lu_.solve(f));
  const double residual = (matrix_ * *x - f).norm() / (f.norm() + 1e-300);
  return CheckResidual(residual, x->allFinite(), message);
}

ComputationStatus NetworkResponseSolver::SolveComplex(const Eigen::VectorXd& f, Eigen::VectorXd* re,
                                                      Eigen::VectorXd* im,
                                                      std::string* message) const {
  *im = Eigen::VectorXd::Zero(structure_->dofs.n_dofs);
  if (!radiating_ || !cut_off_.empty()) return Solve(f, re, message);
  *re = Eigen::VectorXd::Zero(structure_->dofs.n_dofs);
  if (!regular_) {
    *message =
        "network '" + name_ + "': the complex K(" + std::to_string(omega_) + " rad/s) is singular";
    return ComputationStatus::kNumericalIssue;
  }
  const Eigen::VectorXcd fc = f.cast<std::complex<double>>();
  const Eigen::VectorXcd x = dense_ ? Eigen::VectorXcd(dense_complex_lu_.solve(fc))
                                    : Eigen::VectorXcd(complex_lu_.solve(fc));
  *re = x.real();
  *im = x.imag();
  const Eigen::VectorXd r_re = matrix_ * *re - imag_ * *im - f, r_im = matrix_ * *im + imag_ * *re;
  const double residual = std::sqrt(r_re.squaredNorm() + r_im.squaredNorm()) / (f.norm() + 1e-300);
  return CheckResidual(residual, re->allFinite() && im->allFinite(), message);
}

Eigen::VectorXd NetworkResponseSolver::LoadVector(
    const std::vector<NodeLoad>& node_loads,
    const std::vector<MemberDistributedLoad>& distributed) const {
  Eigen::VectorXd f = NetworkLoadVector(structure_->net, structure_->dofs, node_loads);
  for (const MemberDistributedLoad& load : distributed) {
    if (load.member < 0 || load.member >= static_cast<int>(member_axes_.size()))
      throw std::invalid_argument("network '" + name_ + "': distributed load on member index " +
                                  std::to_string(load.member) + ", expected 0.." +
                                  std::to_string(member_axes_.size() - 1));
    if (!load.q.allFinite())
      throw std::invalid_argument("network '" + name_ + "': distributed load on member '" +
                                  structure_->net.members[FirstPiece(load.member)].name +
                                  "' is not finite");
    const Eigen::Vector3d q_local = member_axes_[load.member] * load.q;
    const MotionSet solved = SolvedMotions(structure_->net, FirstPiece(load.member));
    const MemberMotion carried[3] = {MemberMotion::kBendingX, MemberMotion::kBendingY,
                                     MemberMotion::kAxial};
    for (int k = 0; k < 3; ++k)
      if (std::abs(q_local(k)) > 1e-12 * q_local.norm() && !solved[static_cast<int>(carried[k])])
        throw std::invalid_argument(
            "network '" + name_ + "': a distributed load on member '" +
            structure_->net.members[FirstPiece(load.member)].name +
            "' along a motion the network does not solve (it is a plane network)");
    for (int j = FirstPiece(load.member); j < first_piece_[load.member + 1]; ++j)
      AddPieceDistributedLoad(structure_->net, structure_->dofs, j, omega_, Vector3<double>(load.q),
                              &f);
  }
  return f;
}

NetworkResponse NetworkHarmonicResponse(const Network<double>& net, double omega,
                                        const std::vector<NodeLoad>& loads,
                                        const std::vector<MemberDistributedLoad>& distributed) {
  const NetworkPointResponse r = NetworkResponseAtPoints(net, omega, loads, {}, {}, distributed);
  return {r.status, r.message, r.node_displacements, r.complex, r.node_displacements_imag};
}

NetworkResponse NetworkStaticDeflection(const Network<double>& net,
                                        const std::vector<NodeLoad>& loads) {
  return NetworkHarmonicResponse(net, 0.0, loads);
}

namespace {

/// A point this close (relative to L) to a member end is the end.
constexpr double kEndTolerance = 1e-12;

}  // namespace

template <class T>
void CheckMemberPoint(const Network<T>& net, const NetworkMemberPoint& q) {
  if (q.member < 0 || q.member >= static_cast<int>(net.members.size()))
    throw std::invalid_argument("network '" + net.name + "': point on member index " +
                                std::to_string(q.member) + ", expected 0.." +
                                std::to_string(net.members.size() - 1));
  const double L = Value(Geometry(net, q.member).L);
  if (!(q.s >= -kEndTolerance * L && q.s <= L * (1.0 + kEndTolerance)))
    throw std::invalid_argument("network '" + net.name + "': point " + net.members[q.member].name +
                                "@" + std::to_string(q.s) +
                                ", expected 0 <= s <= L = " + std::to_string(L));
}

bool AtMemberEndB(const Network<double>& net, const NetworkMemberPoint& point) {
  if (point.member < 0) return false;
  const double L = Geometry(net, point.member).L;
  return point.s >= L * (1.0 - kEndTolerance);
}

NetworkMemberPoint NodeMemberPoint(const Network<double>& net, int node) {
  for (size_t m = 0; m < net.members.size(); ++m) {
    const NetworkMember<double>& member = net.members[m];
    if (member.node_a == node && member.offset_a.isZero())
      return NetworkMemberPoint{static_cast<int>(m), 0.0, -1};
    if (member.node_b == node && member.offset_b.isZero())
      return NetworkMemberPoint{static_cast<int>(m), Geometry(net, static_cast<int>(m)).L, -1};
  }
  throw std::invalid_argument(
      "network '" + net.name + "': node '" +
      (node >= 0 && node < static_cast<int>(net.nodes.size()) ? net.nodes[node].name
                                                              : std::to_string(node)) +
      "': no member ends at it without an end offset (give a point MEMBER@S instead)");
}

template <class T>
NetworkWithPoints<T> InsertMemberPoints(const Network<T>& net,
                                        const std::vector<NetworkMemberPoint>& points,
                                        const std::vector<T>& positions) {
  NetworkWithPoints<T> out;
  out.net = WithoutMembers(net);
  auto add_member = [&out](const NetworkMember<T>& m, int origin, double start) {
    out.net.members.push_back(m);
    out.origin.push_back(origin);
    out.start.push_back(start);
  };
  out.node.assign(points.size(), -1);
  out.offset.assign(points.size(), Vector3<T>::Zero());
  out.piece.assign(points.size(), -1);
  out.end.assign(points.size(), 0);
  std::vector<int> first_piece(net.members.size()), last_piece(net.members.size());
  std::vector<std::vector<size_t>> on_member(net.members.size());
  for (size_t p = 0; p < points.size(); ++p) {
    const NetworkMemberPoint& q = points[p];
    CheckMemberPoint(net, q);
    const NetworkMember<T>& m = net.members[q.member];
    const double L = Value(Geometry(net, q.member).L);
    // Within rounding of an end (a length given as arithmetic, a length computed from the
    // nodes) the point is the end: a piece of zero length has no stiffness.
    const double tolerance = kEndTolerance * L;
    if (q.s <= tolerance) {
      out.node[p] = m.node_a, out.offset[p] = m.offset_a;
    } else if (q.s >= L - tolerance) {
      out.node[p] = m.node_b, out.offset[p] = m.offset_b;
    } else {
      on_member[q.member].push_back(p);
    }
  }
  for (size_t i = 0; i < net.members.size(); ++i) {
    const NetworkMember<T>& m = net.members[i];
    std::vector<size_t>& here = on_member[i];
    first_piece[i] = static_cast<int>(out.net.members.size());
    if (here.empty()) {
      add_member(m, static_cast<int>(i), 0.0);
      last_piece[i] = first_piece[i];
      continue;
    }
    std::sort(here.begin(), here.end(),
              [&](size_t a, size_t b) { return points[a].s < points[b].s; });
    const MemberGeometry<T> g = Geometry(net, static_cast<int>(i));
    const Vector3<T> ez = g.R.row(2).transpose();
    int previous = m.node_a, piece = 0;
    double previous_s = -1.0, start = 0.0;
    for (size_t p : here) {
      if (points[p].s == previous_s) {  // the same point twice: the same node and piece
        out.node[p] = previous;
        out.piece[p] = static_cast<int>(out.net.members.size());
        continue;
      }
      out.net.nodes.push_back(
          {m.name + "@" + std::to_string(points[p].s), Vector3<T>(g.end_a + positions[p] * ez)});
      const int node = static_cast<int>(out.net.nodes.size()) - 1;
      NetworkMember<T> part = m;
      part.name = m.name + "@" + std::to_string(piece++);
      part.node_a = previous;
      part.node_b = node;
      // Interior ends have no offset (0 * offset keeps a dual's derivative length).
      if (previous != m.node_a) part.offset_a = m.offset_a * 0.0;
      part.offset_b = m.offset_b * 0.0;
      add_member(part, static_cast<int>(i), start);
      start = points[p].s;
      out.node[p] = previous = node;
      out.offset[p] = m.offset_b * 0.0;
      out.piece[p] = static_cast<int>(out.net.members.size());  // the next piece starts here
      previous_s = points[p].s;
    }
    NetworkMember<T> last = m;
    last.name = m.name + "@" + std::to_string(piece);
    last.node_a = previous;
    last.offset_a = m.offset_a * 0.0;
    last_piece[i] = static_cast<int>(out.net.members.size());
    add_member(last, static_cast<int>(i), start);
  }
  for (size_t p = 0; p < points.size(); ++p) {
    if (out.piece[p] >= 0) continue;
    // End points: s = 0 or s = L (within rounding).
    const bool at_b = points[p].s > 0.5 * Value(Geometry(net, points[p].member).L);
    out.piece[p] = at_b ? last_piece[points[p].member] : first_piece[points[p].member];
    out.end[p] = at_b ? 1 : 0;
  }
  return out;
}

NetworkWithPoints<double> InsertMemberPoints(const Network<double>& net,
                                             const std::vector<NetworkMemberPoint>& points) {
  std::vector<double> positions;
  for (const NetworkMemberPoint& p : points) positions.push_back(p.s);
  return InsertMemberPoints(net, points, positions);
}

template <class T>
NetworkTailsExpanded<T> ExpandTailsAt(const Network<T>& net,
                                      const std::vector<NetworkMemberPoint>& points) {
  NetworkTailsExpanded<T> out{net, points, {}, {}};
  std::vector<double> farthest(net.tails.size(), -1.0);
  for (const NetworkMemberPoint& p : points) {
    if (p.member >= 0 || p.tail < 0) continue;
    if (p.tail >= static_cast<int>(net.tails.size()))
      throw std::invalid_argument("network '" + net.name + "': point on tail index " +
                                  std::to_string(p.tail) + ", expected 0.." +
                                  std::to_string(static_cast<int>(net.tails.size()) - 1));
    if (!(p.s >= 0.0) || !std::isfinite(p.s))
      throw std::invalid_argument("network '" + net.name + "': point " + net.tails[p.tail].name +
                                  "@" + std::to_string(p.s) +
                                  ", expected s >= 0 (finite) along the tail");
    farthest[p.tail] = std::max(farthest[p.tail], p.s);
  }
  // Only for a tail whose points are all at its start (any length is exact): the mean member
  // length, or without members the tail's bending length (4 EI / k)^(1/4) (1 without a
  // foundation).
  auto start_length = [&net](const NetworkTail<T>& tail) {
    double sum = 0.0;
    for (size_t i = 0; i < net.members.size(); ++i)
      sum += Value(Geometry(net, static_cast<int>(i)).L);
    if (!net.members.empty()) return sum / net.members.size();
    const double EI = std::max(Value(tail.section.EIx), Value(tail.section.EIy)),
                 k = std::max(Value(tail.section.kx), Value(tail.section.ky));
    return EI > 0.0 && k > 0.0 ? std::pow(4.0 * EI / k, 0.25) : 1.0;
  };
  std::vector<int>& member_of = out.near_member;
  member_of.assign(net.tails.size(), -1);
  out.near_length.assign(net.tails.size(), 0.0);
  for (size_t t = 0; t < net.tails.size(); ++t) {
    if (farthest[t] < 0.0) continue;
    NetworkTail<T>& tail = out.net.tails[t];
    const TailGeometry<T> g = TailFrame(net, static_cast<int>(t));
    const double length = farthest[t] > 0.0 ? 2.0 * farthest[t] : start_length(tail);
    out.net.nodes.push_back(
        {tail.name + "#far", Vector3<T>(g.start + length * g.R.row(2).transpose())});
    const int far = static_cast<int>(out.net.nodes.size()) - 1;
    out.net.members.push_back({tail.name + "#near", tail.node, far, tail.section, tail.ref,
                               tail.offset, Vector3<T>(tail.offset * 0.0)});
    member_of[t] = static_cast<int>(out.net.members.size()) - 1;
    out.near_length[t] = length;
    tail.node = far;
    tail.offset = tail.offset * 0.0;
  }
  for (NetworkMemberPoint& p : out.points)
    if (p.member < 0 && p.tail >= 0) p = {member_of[p.tail], p.s, -1};
  return out;
}

NetworkPointProblem::NetworkPointProblem(const Network<double>& net, double omega,
                                         const std::vector<NodeLoad>& node_loads,
                                         const std::vector<MemberPointLoad>& member_loads,
                                         const std::vector<NetworkMemberPoint>& at,
                                         const std::vector<MemberDistributedLoad>& distributed)
    : omega_(omega), distributed_(distributed) {
  std::vector<NetworkMemberPoint> points = at;
  for (const MemberPointLoad& l : member_loads) points.push_back(l.at);
  for (const MemberDistributedLoad& l : distributed)
    if (l.member < 0 || l.member >= static_cast<int>(net.members.size()))
      throw std::invalid_argument("network '" + net.name + "': distributed load on member index " +
                                  std::to_string(l.member) + ", expected 0.." +
                                  std::to_string(net.members.size() - 1));
  // Tails with points become members; the members are split at the loads only (the requested
  // points are read from the exact field of the piece they fall in: no short pieces).
  expanded_ = ExpandTailsAt(net, points);
  load_points_.assign(expanded_.points.begin() + at.size(), expanded_.points.end());
  split_ = InsertMemberPoints(expanded_.net, load_points_);
  // The requested points must lie on their members (InsertMemberPoints checks the loads').
  for (size_t p = 0; p < at.size(); ++p) CheckMemberPoint(expanded_.net, expanded_.points[p]);
  // A load (F, M) at a point o from its node is (F, M + o x F) at the node.
  loads_ = node_loads;
  for (size_t k = 0; k < member_loads.size(); ++k) {
    NodeLoad l;
    l.node = split_.node[k];
    l.load = member_loads[k].load;
    l.load.tail<3>() += split_.offset[k].cross(Eigen::Vector3d(member_loads[k].load.head<3>()));
    loads_.push_back(l);
  }
  // A uniform load on a member loads every piece it was split into.
  for (size_t m = 0; m < split_.net.members.size(); ++m)
    for (const MemberDistributedLoad& l : distributed)
      if (l.member == split_.origin[m]) pieces_.push_back({static_cast<int>(m), l.q});
  solver_ = std::make_unique<NetworkResponseSolver>(split_.net, omega);
  // The split members of each member, in order along it.
  parts_of_.resize(expanded_.net.members.size());
  for (size_t m = 0; m < split_.net.members.size(); ++m)
    parts_of_[split_.origin[m]].push_back(static_cast<int>(m));
  for (size_t p = 0; p < at.size(); ++p) located_.push_back(Locate(expanded_.points[p]));
}

NetworkPointProblem::Location NetworkPointProblem::Locate(const NetworkMemberPoint& q) const {
  CheckMemberPoint(expanded_.net, q);
  // The last split member (of the point's member) that starts at or before s (the one beyond
  // a load at s exactly, by the loads' own s), then its solver piece.
  int member = parts_of_[q.member].front();
  for (const int m : parts_of_[q.member])
    if (split_.start[m] <= q.s) member = m;
  const double length = Geometry(split_.net, member).L;
  const double local = std::clamp(q.s - split_.start[member], 0.0, length);
  const int n = solver_->PieceCount(member);
  const double h = length / n;
  const int k = std::min(n - 1, static_cast<int>(std::floor(local / h)));
  return {solver_->FirstPiece(member) + k, std::clamp(local - k * h, 0.0, h)};
}

void TailPointState(const Network<double>& structure, const NetworkDofMap& dofs, int tail,
                    double omega, const Eigen::VectorXd& u, const Eigen::VectorXd& ui, double s,
                    Vector6C* displacement, Vector6C* resultant) {
  const NetworkTail<double>& t = structure.tails[tail];
  const TailGeometry<double> g = TailFrame(structure, tail);
  const Matrix6<double> Tt = TailTransformation(structure, tail, g);
  const Vector6C d0 = (Tt * NodeDisplacements(dofs, t.node, u)).cast<std::complex<double>>() +
                      std::complex<double>(0.0, 1.0) *
                          (Tt * NodeDisplacements(dofs, t.node, ui)).cast<std::complex<double>>();
  const MotionSet motions = TailSolvedMotions(structure, tail);
  Vector6C local = Vector6C::Zero();
  resultant->setZero();
  for (const MemberMotion p : {MemberMotion::kBendingX, MemberMotion::kBendingY}) {
    if (!motions[static_cast<int>(p)]) continue;
    const BendingPlane<double> plane = PlaneOf(t.section, p);
    const MotionDofs sel = MotionSelection(p);
    const Tail<double> planar{t.name, -1, 1, plane.EI, plane.m, plane.k};
    const Vector4C z = TailStateComplex(planar, omega, sel.sign[0] * d0(sel.index[0]),
                                        sel.sign[1] * d0(sel.index[1]), s);
    // As PieceStateAt: the part beyond s acting on the part before.
    if (p == MemberMotion::kBendingX) {
      local(0) = z(0), local(4) = z(1);
      (*resultant)(0) = -z(3), (*resultant)(4) = z(2);
    } else {
      local(1) = z(0), local(3) = -z(1);
      (*resultant)(1) = -z(3), (*resultant)(3) = -z(2);
    }
  }
  // Rods: u0 e^(-gamma s) below the cut-off, u0 e^(-i kappa s) above; the resultant S u'.
  const std::tuple<MemberMotion, int, double, double, double> rods[] = {
      {MemberMotion::kAxial, 2, t.section.EA, t.section.m, t.section.kz},
      {MemberMotion::kTorsion, 5, t.section.GJ, t.section.Ip, t.section.krz}};
  for (const auto& [p, i, S, mu, k] : rods) {
    if (!motions[static_cast<int>(p)]) continue;
    const double a = (k - mu * omega * omega) / S;
    const std::complex<double> rate = a >= 0.0 ? std::complex<double>(-std::sqrt(a), 0.0)
                                               : std::complex<double>(0.0, -std::sqrt(-a));
    local(i) = d0(i) * std::exp(rate * s);
    (*resultant)(i) = S * rate * local(i);
  }
  const Eigen::Matrix3cd Rt = g.R.transpose().cast<std::complex<double>>();
  displacement->head<3>() = Rt * local.head<3>();
  displacement->tail<3>() = Rt * local.tail<3>();
}

Eigen::Vector3d NetworkPointProblem::DistributedOn(int member) const {
  Eigen::Vector3d q = Eigen::Vector3d::Zero();
  for (const MemberDistributedLoad& l : distributed_)
    if (l.member == member) q += l.q;
  return q;
}

template <class T, class Vector>
void StructurePointState(const Network<T>& structure, const NetworkDofMap& dofs, int piece,
                         const T& omega, const Vector& u, const Vector3<T>& q_global, const T& z,
                         Vector6<T>* displacement, Vector6<T>* resultant) {
  const MemberGeometry<T> g = Geometry(structure, piece);
  const Matrix12<T> Tm = MemberTransformation(structure, piece, g);
  const T zero = g.L * 0.0;
  Vector12<T> nodal;
  nodal << NodeDisplacements(dofs, structure.members[piece].node_a, u),
      NodeDisplacements(dofs, structure.members[piece].node_b, u);
  MakeCoherent(nodal, zero);
  const Vector12<T> d = Tm * nodal;
  Vector6<T> local;
  PieceStateAt(structure.members[piece].section, g.L, omega, SolvedMotions(structure, Tm), d,
               Vector3<T>(g.R * q_global), z, &local, resultant);
  displacement->template head<3>() = g.R.transpose() * local.template head<3>();
  displacement->template tail<3>() = g.R.transpose() * local.template tail<3>();
}

NetworkPointResponse NetworkResponseAtPoints(
    const Network<double>& net, double omega, const std::vector<NodeLoad>& node_loads,
    const std::vector<MemberPointLoad>& member_loads, const std::vector<NetworkMemberPoint>& at,
    const std::vector<MemberDistributedLoad>& distributed) {
  const NetworkPointProblem problem(net, omega, node_loads, member_loads, at, distributed);
  const NetworkResponseSolver& solver = problem.solver();
  const NetworkOperator::Structure& structure = solver.structure();
  NetworkPointResponse out;
  out.complex = solver.radiating();
  for (Eigen::MatrixXd* M : {&out.point_displacements, &out.point_resultants,
                             &out.point_displacements_imag, &out.point_resultants_imag})
    *M = Eigen::MatrixXd::Zero(at.size(), 6);
  out.node_displacements = out.node_displacements_imag = Eigen::MatrixXd::Zero(net.nodes.size(), 6);
  Eigen::VectorXd u, ui;
  out.status = solver.SolveComplex(problem.LoadVector(), &u, &ui, &out.message);
  if (out.status != ComputationStatus::kSuccess) return out;
  for (size_t n = 0; n < net.nodes.size(); ++n) {
    out.node_displacements.row(n) =
        NodeDisplacements(structure.dofs, static_cast<int>(n), u).transpose();
    out.node_displacements_imag.row(n) =
        NodeDisplacements(structure.dofs, static_cast<int>(n), ui).transpose();
  }
  for (size_t p = 0; p < at.size(); ++p) {
    const NetworkPointProblem::Location& at_p = problem.located()[p];
    const Eigen::Vector3d q = problem.DistributedOn(problem.expanded().points[p].member);
    // The imaginary part carries no load (the loads are real).
    for (const bool imaginary : {false, true}) {
      Vector6<double> displacement, resultant;
      StructurePointState(structure.net, structure.dofs, at_p.piece, omega, imaginary ? ui : u,
                          imaginary ? Eigen::Vector3d::Zero() : q, at_p.z, &displacement,
                          &resultant);
      (imaginary ? out.point_displacements_imag : out.point_displacements).row(p) =
          displacement.transpose();
      (imaginary ? out.point_resultants_imag : out.point_resultants).row(p) = resultant.transpose();
    }
  }
  return out;
}

std::vector<Vector12<double>> NetworkInfluenceLine(
    const Network<double>& net, const NetworkMemberPoint& at,
    const std::vector<NetworkMemberPoint>& positions, const Eigen::Vector3d& direction,
    double omega, const std::vector<MemberPointLoad>& loads,
    const std::vector<MemberDistributedLoad>& distributed, std::string* message) {
  std::vector<Vector12<double>> line;
  line.reserve(positions.size());
  for (const NetworkMemberPoint& position : positions) {
    std::vector<MemberPointLoad> with_unit = loads;
    MemberPointLoad unit;
    unit.at = position;
    unit.load.head<3>() = direction;
    with_unit.push_back(unit);
    const NetworkPointResponse r =
        NetworkResponseAtPoints(net, omega, {}, with_unit, {at}, distributed);
    if (r.status != ComputationStatus::kSuccess) {
      if (message != nullptr) *message = r.message;
      line.push_back(Vector12<double>::Constant(std::nan("")));
      continue;
    }
    Vector12<double> row;
    row << r.point_displacements.row(0).transpose(), r.point_resultants.row(0).transpose();
    line.push_back(row);
  }
  return line;
}

#define HOLZER_NETWORK_RESPONSE_INSTANCES(EXTERN, T)                                               \
  EXTERN template void PieceStateAt(const Section<T>&, const T&, const T&, const MotionSet&,       \
                                    const Vector12<T>&, const Vector3<T>&, const T&, Vector6<T>*,  \
                                    Vector6<T>*);                                                  \
  EXTERN template Vector12<T> DistributedLoadEndForces(const Section<T>&, const T&, const T&,      \
                                                       const Vector3<T>&, const MotionSet&);       \
  EXTERN template void CheckMemberPoint(const Network<T>&, const NetworkMemberPoint&);             \
  EXTERN template NetworkWithPoints<T> InsertMemberPoints(                                         \
      const Network<T>&, const std::vector<NetworkMemberPoint>&, const std::vector<T>&);           \
  EXTERN template NetworkTailsExpanded<T> ExpandTailsAt(const Network<T>&,                         \
                                                        const std::vector<NetworkMemberPoint>&);   \
  EXTERN template void StructurePointState(const Network<T>&, const NetworkDofMap&, int, const T&, \
                                           const Eigen::Matrix<T, Eigen::Dynamic, 1>&,             \
                                           const Vector3<T>&, const T&, Vector6<T>*, Vector6<T>*); \
  EXTERN template Eigen::Matrix<T, Eigen::Dynamic, 1> NetworkStiffnessTimes(                       \
      const Network<T>&, const NetworkDofMap&, const T&, const Eigen::VectorXd&,                   \
      Eigen::Matrix<T, Eigen::Dynamic, 1>*);                                                       \
  EXTERN template void AddPieceDistributedLoad(const Network<T>&, const NetworkDofMap&, int,       \
                                               const T&, const Vector3<T>&,                        \
                                               Eigen::Matrix<T, Eigen::Dynamic, 1>*);
HOLZER_INSTANTIATE(HOLZER_NETWORK_RESPONSE_INSTANCES, double)
HOLZER_INSTANTIATE(HOLZER_NETWORK_RESPONSE_INSTANCES, Dual)

}  // namespace holzer
