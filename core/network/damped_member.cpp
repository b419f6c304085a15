#include "core/network/damped_member.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

namespace holzer {

namespace {

/// A complex number with its derivative in one direction.
struct Jet {
  Complex v = 0.0, d = 0.0;
};
Jet operator+(Jet a, Jet b) { return {a.v + b.v, a.d + b.d}; }
Jet operator*(Jet a, Jet b) { return {a.v * b.v, a.d * b.v + a.v * b.d}; }
Jet operator/(Jet a, Jet b) { return {a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)}; }
Jet Real(double v, double d) { return {Complex(v), Complex(d)}; }

/// A matrix with its derivative.
template <int N>
struct MatrixJet {
  Eigen::Matrix<Complex, N, N> v, d;
};

/// exp(A) and its Frechet derivative L(A, dA) (the block-triangular identity); only the value
/// when the direction is zero.
template <int N>
MatrixJet<N> Exponential(const MatrixJet<N>& A, bool derivative) {
  MatrixJet<N> out;
  if (!derivative) {
    out.v = A.v.exp();
    out.d.setZero();
    return out;
  }
  Eigen::Matrix<Complex, 2 * N, 2 * N> B = Eigen::Matrix<Complex, 2 * N, 2 * N>::Zero();
  B.template topLeftCorner<N, N>() = A.v;
  B.template bottomRightCorner<N, N>() = A.v;
  B.template topRightCorner<N, N>() = A.d;
  const Eigen::Matrix<Complex, 2 * N, 2 * N> E = B.exp();
  out.v = E.template topLeftCorner<N, N>();
  out.d = E.template topRightCorner<N, N>();
  return out;
}

/// K = Q P^-1 and its derivative (Q P^-1)' = (Q' - K P') P^-1; log det P added to *log_clamped
/// (det P vanishes at the piece's clamped-clamped roots, K's poles).
template <int N>
MatrixJet<N> Stiffness(const MatrixJet<N>& P, const MatrixJet<N>& Q, Complex* log_clamped) {
  const Eigen::PartialPivLU<Eigen::Matrix<Complex, N, N>> lu(P.v.transpose());
  if (log_clamped != nullptr) *log_clamped += std::log(lu.determinant());
  MatrixJet<N> K;
  K.v = lu.solve(Q.v.transpose()).transpose();  // K P = Q
  K.d = lu.solve((Q.d - K.v * P.d).transpose()).transpose();
  return K;
}

/// The section's fields that a motion sees, with their derivatives in the direction.
struct MotionJets {
  Jet S;        // EI or EA, GJ
  Jet inertia;  // m or Ip
  Jet k, N, c, eta;
  Jet gamma = {};
  Jet kGA = {}, rI = {};  // a Timoshenko plane's shear stiffness and rotary inertia
};
/// The appendage's factor on the inertia at s: 1 - phi + phi (omega^2 + 2 zeta omega s) / (s^2 +
/// 2 zeta omega s + omega^2) (own derivation: an absorber of mass dM on a spring dM omega^2 and a
/// dashpot 2 zeta omega dM, driven by the member's displacement u, moves as y = u (omega^2 + 2 zeta
/// omega s) / (s^2 + 2 zeta omega s + omega^2) and pushes on the member with -dM s^2 y; at s = i w,
/// zeta = 0 it is EffectiveSection's 1 - phi + phi / (1 - w^2 / omega^2)); 1 without absorbers.
Jet DampedAbsorberFactor(Jet phi, Jet omega, Jet zeta, Jet s) {
  if (omega.v == 0.0) return Real(1.0, 0.0);
  const Jet two_zeta_omega = Real(2.0, 0.0) * zeta * omega, omega2 = omega * omega;
  const Jet spring = omega2 + two_zeta_omega * s;
  return Real(1.0, 0.0) + Real(-1.0, 0.0) * phi + phi * spring / (s * s + spring);
}

MotionJets JetsOf(const Section<double>& s, const Section<double>& ds, MemberMotion motion,
                  Jet sj) {
  const Jet translation = DampedAbsorberFactor(Real(s.phi_a, ds.phi_a), Real(s.omega_a, ds.omega_a),
                                               Real(s.zeta_a, ds.zeta_a), sj);
  switch (motion) {
    case MemberMotion::kBendingX:
      return {Real(s.EIx, ds.EIx), Real(s.m, ds.m) * translation,
              Real(s.kx, ds.kx),   Real(s.F0 + s.Gx, ds.F0 + ds.Gx),
              Real(s.cx, ds.cx),   Real(s.eta, ds.eta)};
    case MemberMotion::kBendingY:
      return {Real(s.EIy, ds.EIy), Real(s.m, ds.m) * translation,
              Real(s.ky, ds.ky),   Real(s.F0 + s.Gy, ds.F0 + ds.Gy),
              Real(s.cy, ds.cy),   Real(s.eta, ds.eta)};
    case MemberMotion::kAxial:
      return {Real(s.EA, ds.EA), Real(s.m, ds.m) * translation,
              Real(s.kz, ds.kz), Real(0.0, 0.0),
              Real(s.cz, ds.cz), Real(s.eta, ds.eta)};
    case MemberMotion::kTorsion: {
      const Jet rotation = DampedAbsorberFactor(
          Real(s.phi_t, ds.phi_t), Real(s.omega_t, ds.omega_t), Real(s.zeta_t, ds.zeta_t), sj);
      return {Real(s.GJ, ds.GJ), Real(s.Ip, ds.Ip) * rotation, Real(s.krz, ds.krz),
              Real(0.0, 0.0),    Real(s.crz, ds.crz),          Real(s.eta, ds.eta)};
    }
  }
  return {};
}

/// The motion's stiffness with its damping, S (1 + eta s + i gamma sgn Im s), and its inertia
/// and damping term k + mu s^2 + c s.
void MotionCoefficients(const MotionJets& j, Jet s, Jet* S_s, Jet* load) {
  const double sign = s.v.imag() > 0.0 ? 1.0 : (s.v.imag() < 0.0 ? -1.0 : 0.0);
  *S_s = j.S * (Real(1.0, 0.0) + j.eta * s + Jet{Complex(0.0, sign), 0.0} * j.gamma);
  *load = j.k + j.inertia * s * s + j.c * s;
}

/// The end displacements (w_a, theta_a, w_b, theta_b) of a bending state z(0) = (w, L theta,
/// ...), Euler's or Timoshenko's (theta = psi): P z(0) with z(1) = Phi z(0).
MatrixJet<4> BendingEndDisplacements(const MatrixJet<4>& Phi, Jet L) {
  const Jet one_over_L = Real(1.0, 0.0) / L;
  MatrixJet<4> P;
  P.v.setZero(), P.d.setZero();
  P.v(0, 0) = 1.0;
  P.v(1, 1) = one_over_L.v, P.d(1, 1) = one_over_L.d;
  P.v.row(2) = Phi.v.row(0), P.d.row(2) = Phi.d.row(0);
  P.v.row(3) = Phi.v.row(1) * one_over_L.v;
  P.d.row(3) = Phi.d.row(1) * one_over_L.v + Phi.v.row(1) * one_over_L.d;
  return P;
}

/// The bending block (4x4: w_a, theta_a, w_b, theta_b) of the header's state.
MatrixJet<4> BendingBlock(const MotionJets& j, Jet L, Jet s, bool derivative,
                          Complex* log_clamped) {
  Jet EI_s, load;
  MotionCoefficients(j, s, &EI_s, &load);
  const Jet L2 = L * L, L3 = L2 * L, L4 = L2 * L2;
  const Jet q = load * L4 / EI_s, n = j.N * L2 / EI_s;
  MatrixJet<4> A;
  A.v.setZero(), A.d.setZero();
  A.v(0, 1) = A.v(1, 2) = A.v(2, 3) = 1.0;
  A.v(2, 1) = n.v, A.d(2, 1) = n.d;
  A.v(3, 0) = -q.v, A.d(3, 0) = -q.d;
  const MatrixJet<4> Phi = Exponential(A, derivative);
  const Jet f3 = EI_s / L3, f2 = EI_s / L2;
  const MatrixJet<4> P = BendingEndDisplacements(Phi, L);
  MatrixJet<4> Q;
  Q.v.setZero(), Q.d.setZero();
  Q.v(0, 3) = f3.v, Q.d(0, 3) = f3.d;
  Q.v(1, 2) = -f2.v, Q.d(1, 2) = -f2.d;
  Q.v.row(2) = -f3.v * Phi.v.row(3), Q.d.row(2) = -(f3.d * Phi.v.row(3) + f3.v * Phi.d.row(3));
  Q.v.row(3) = f2.v * Phi.v.row(2), Q.d.row(3) = f2.d * Phi.v.row(2) + f2.v * Phi.d.row(2);
  return Stiffness(P, Q, log_clamped);
}

/// The Timoshenko bending block (4x4: w_a, psi_a, w_b, psi_b; the node rotation is the
/// section's psi): EI_s psi'' + kGA_s (w' - psi) - rI s^2 psi = 0, kGA_s (w' - psi)' =
/// (m s^2 + c s) w, with kGA_s damped as EI_s (own derivation from core/timoshenko_beam.hpp with
/// omega^2 -> -s^2). State (w, L psi, L^2 M / EI_s, L^3 Q / EI_s), M = EI_s psi', Q = kGA_s (w' -
/// psi): A = [0 1 0 g; 0 0 1 0; 0 r 0 -1; q 0 0 0] with g = EI_s / (kGA_s L^2), r = rI s^2 L^2 /
/// EI_s, q = (m s^2 + c s) L^4 / EI_s; end forces (-Q(0), -M(0), Q(L), M(L)).
MatrixJet<4> TimoshenkoBlock(const MotionJets& j, Jet L, Jet s, bool derivative,
                             Complex* log_clamped) {
  Jet EI_s, load;
  MotionCoefficients(j, s, &EI_s, &load);
  MotionJets shear = j;
  shear.S = j.kGA;
  Jet kGA_s, unused;
  MotionCoefficients(shear, s, &kGA_s, &unused);
  const Jet L2 = L * L, L3 = L2 * L, L4 = L2 * L2;
  const Jet q = load * L4 / EI_s, g = EI_s / (kGA_s * L2), r = j.rI * s * s * L2 / EI_s;
  MatrixJet<4> A;
  A.v.setZero(), A.d.setZero();
  A.v(0, 1) = A.v(1, 2) = 1.0, A.v(2, 3) = -1.0;
  A.v(0, 3) = g.v, A.d(0, 3) = g.d;
  A.v(2, 1) = r.v, A.d(2, 1) = r.d;
  A.v(3, 0) = q.v, A.d(3, 0) = q.d;
  const MatrixJet<4> Phi = Exponential(A, derivative);
  const Jet f3 = EI_s / L3, f2 = EI_s / L2;
  const MatrixJet<4> P = BendingEndDisplacements(Phi, L);
  MatrixJet<4> Q;
  Q.v.setZero(), Q.d.setZero();
  Q.v(0, 3) = -f3.v, Q.d(0, 3) = -f3.d;
  Q.v(1, 2) = -f2.v, Q.d(1, 2) = -f2.d;
  Q.v.row(2) = f3.v * Phi.v.row(3), Q.d.row(2) = f3.d * Phi.v.row(3) + f3.v * Phi.d.row(3);
  Q.v.row(3) = f2.v * Phi.v.row(2), Q.d.row(3) = f2.d * Phi.v.row(2) + f2.v * Phi.d.row(2);
  return Stiffness(P, Q, log_clamped);
}

/// The rod block (2x2: u_a, u_b).
MatrixJet<2> RodBlock(const MotionJets& j, Jet L, Jet s, bool derivative, Complex* log_clamped) {
  Jet S_s, load;
  MotionCoefficients(j, s, &S_s, &load);
  const Jet x2 = load * L * L / S_s;
  MatrixJet<2> A;
  A.v << 0.0, 1.0, x2.v, 0.0;
  A.d << 0.0, 0.0, x2.d, 0.0;
  const MatrixJet<2> Phi = Exponential(A, derivative);
  const Jet e = S_s / L;
  MatrixJet<2> P, Q;
  P.v << 1.0, 0.0, Phi.v(0, 0), Phi.v(0, 1);
  P.d << 0.0, 0.0, Phi.d(0, 0), Phi.d(0, 1);
  Q.v << 0.0, -e.v, e.v * Phi.v(1, 0), e.v * Phi.v(1, 1);
  Q.d << 0.0, -e.d, e.d * Phi.v(1, 0) + e.v * Phi.d(1, 0), e.d * Phi.v(1, 1) + e.v * Phi.d(1, 1);
  return Stiffness(P, Q, log_clamped);
}

}  // namespace

Matrix12c DampedLocalStiffness(const Section<double>& section, double L, Complex s,
                               const MotionSet& motions, const PieceDirection* direction,
                               Matrix12c* derivative, Complex* log_clamped) {
  if (log_clamped != nullptr) *log_clamped = 0.0;
  const bool with = direction != nullptr && derivative != nullptr;
  const Section<double> none{};
  const Section<double>& ds = with ? direction->section : none;
  const Jet gamma = Real(section.gamma, ds.gamma);
  const Jet Lj = Real(L, with ? direction->L : 0.0);
  const Jet sj{s, with ? direction->s : Complex(0.0)};
  Matrix12c K = Matrix12c::Zero();
  if (with) derivative->setZero();
  for (int p = 0; p < kMemberMotions; ++p) {
    if (!motions[p]) continue;
    const auto motion = static_cast<MemberMotion>(p);
    const MotionDofs sel = MotionSelection(motion);
    MotionJets j = JetsOf(section, ds, motion, sj);
    j.gamma = gamma;
    Eigen::Matrix<Complex, 4, 4> v = Eigen::Matrix<Complex, 4, 4>::Zero(), d = v;
    if (IsRodMotion(motion)) {
      const MatrixJet<2> b = RodBlock(j, Lj, sj, with, log_clamped);
      v.topLeftCorner<2, 2>() = b.v, d.topLeftCorner<2, 2>() = b.d;
    } else {
      const bool timoshenko = IsTimoshenko(PlaneOf(section, motion).kGA);
      if (timoshenko) {
        const BendingPlane<double> p = PlaneOf(section, motion), dp = PlaneOf(ds, motion);
        j.kGA = Real(p.kGA, dp.kGA), j.rI = Real(p.rI, dp.rI);
      }
      const MatrixJet<4> b = timoshenko ? TimoshenkoBlock(j, Lj, sj, with, log_clamped)
                                        : BendingBlock(j, Lj, sj, with, log_clamped);
      v = b.v, d = b.d;
    }
    for (int r = 0; r < sel.size; ++r)
      for (int c = 0; c < sel.size; ++c) {
        const double sign = sel.sign[r] * sel.sign[c];
        K(sel.index[r], sel.index[c]) += sign * v(r, c);
        if (with) (*derivative)(sel.index[r], sel.index[c]) += sign * d(r, c);
      }
  }
  return K;
}

double DampedWaveSize(const Section<double>& section, double L, Complex s,
                      const MotionSet& motions) {
  double size = 0.0;
  const Section<double> none{};
  for (int p = 0; p < kMemberMotions; ++p) {
    if (!motions[p]) continue;
    const auto motion = static_cast<MemberMotion>(p);
    Jet S_s, load;
    const MotionJets j = JetsOf(section, none, motion, Jet{s, 0.0});
    MotionCoefficients(j, Jet{s, 0.0}, &S_s, &load);
    if (IsRodMotion(motion)) {
      size = std::max(size, std::sqrt(std::abs(load.v * L * L / S_s.v)));
    } else if (IsTimoshenko(PlaneOf(section, motion).kGA)) {
      // The spectral radius of the Timoshenko state matrix (TimoshenkoBlock).
      const BendingPlane<double> p = PlaneOf(section, motion);
      const Complex EI_s = S_s.v, kGA_s = p.kGA * EI_s / p.EI;
      Eigen::Matrix<Complex, 4, 4> A = Eigen::Matrix<Complex, 4, 4>::Zero();
      A(0, 1) = A(1, 2) = 1.0, A(2, 3) = -1.0;
      A(0, 3) = EI_s / (kGA_s * L * L);
      A(2, 1) = p.rI * s * s * L * L / EI_s;
      A(3, 0) = load.v * std::pow(L, 4) / EI_s;
      size = std::max(size, Eigen::ComplexEigenSolver<Eigen::Matrix<Complex, 4, 4>>(A, false)
                                .eigenvalues()
                                .cwiseAbs()
                                .maxCoeff());
    } else {
      const double q = std::abs(load.v * std::pow(L, 4) / S_s.v);
      const double n = std::abs(j.N.v * L * L / S_s.v);
      size = std::max(size, std::sqrt(0.5 * (n + std::sqrt(n * n + 4.0 * q))));
    }
  }
  return size;
}

}  // namespace holzer
