// Conventional 3-D frame finite elements (test support); see frame_fe.hpp.
#include "tests/support/frame_fe.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

namespace holzer::test {
namespace {

[[noreturn]] void Fail(const std::string& what) {
  throw std::invalid_argument("frame_fe: " + what);
}

void RequireFinite(double v, const std::string& what) {
  if (!std::isfinite(v)) Fail(what + " must be finite");
}

void RequirePositive(double v, const std::string& what) {
  RequireFinite(v, what);
  if (!(v > 0.0)) Fail(what + " must be > 0, got " + std::to_string(v));
}

void RequireNonNegative(double v, const std::string& what) {
  RequireFinite(v, what);
  if (v < 0.0) Fail(what + " must be >= 0, got " + std::to_string(v));
}

void RequireFinite(const Eigen::Vector3d& v, const std::string& what) {
  if (!v.allFinite()) Fail(what + " must be finite");
}

void RequireNode(int node, int count, const std::string& what) {
  if (node < 0 || node >= count) {
    Fail(what + " must be a node index in [0, " + std::to_string(count) + "), got " +
         std::to_string(node));
  }
}

// Skew matrix [v]x with [v]x w = v x w.
Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

double ShearParameter(double EI, double kGA, double l) {
  return kGA > 0.0 ? 12.0 * EI / (kGA * l * l) : 0.0;
}

// Scatters a planar 4x4 matrix on (w_a, theta_a, w_b, theta_b) into the local 12x12 element at
// the DOF indices idx with signs sg (slope = sg * rotation).
void AddPlanar(const Eigen::Matrix4d& p, const std::array<int, 4>& idx,
               const std::array<double, 4>& sg, FeMatrix12& k) {
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) k(idx[i], idx[j]) += sg[i] * sg[j] * p(i, j);
  }
}

void AddLinear(double diag, double off, int i, int j, FeMatrix12& k) {
  k(i, i) += diag;
  k(j, j) += diag;
  k(i, j) += off;
  k(j, i) += off;
}

// Local DOFs per end: 0..2 = u_x, u_y, u_z, 3..5 = r_x, r_y, r_z; end b adds 6.
// x-z plane: deflection u_x, slope u_x' = r_y. y-z plane: deflection u_y, slope u_y' = -r_x.
constexpr std::array<int, 4> kPlaneXZ = {0, 4, 6, 10};
constexpr std::array<double, 4> kSignXZ = {1.0, 1.0, 1.0, 1.0};
constexpr std::array<int, 4> kPlaneYZ = {1, 3, 7, 9};
constexpr std::array<double, 4> kSignYZ = {1.0, -1.0, 1.0, -1.0};

void ValidateSection(const FeSection& s, const std::string& who) {
  RequirePositive(s.EA, who + " EA");
  RequirePositive(s.GJ, who + " GJ");
  RequirePositive(s.EIx, who + " EIx");
  RequirePositive(s.EIy, who + " EIy");
  RequirePositive(s.m, who + " m");
  RequireNonNegative(s.Ip, who + " Ip");
  RequireNonNegative(s.rIx, who + " rIx");
  RequireNonNegative(s.rIy, who + " rIy");
  RequireNonNegative(s.kGAx, who + " kGAx");
  RequireNonNegative(s.kGAy, who + " kGAy");
}

void Validate(const FeModel& model) {
  const int n = static_cast<int>(model.nodes.size());
  if (n == 0) Fail("the model has no nodes");
  for (int i = 0; i < n; ++i) RequireFinite(model.nodes[i], "node " + std::to_string(i));
  for (std::size_t e = 0; e < model.members.size(); ++e) {
    const FeMember& mb = model.members[e];
    const std::string who = "member " + std::to_string(e);
    RequireNode(mb.a, n, who + " a");
    RequireNode(mb.b, n, who + " b");
    ValidateSection(mb.s, who);
    RequireFinite(mb.ref, who + " ref");
    RequireFinite(mb.offset_a, who + " offset_a");
    RequireFinite(mb.offset_b, who + " offset_b");
    if (mb.elements < 1) {
      Fail(who + " elements must be >= 1, got " + std::to_string(mb.elements));
    }
    FeMemberFrame(model.nodes[mb.a] + mb.offset_a, model.nodes[mb.b] + mb.offset_b, mb.ref);
  }
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const FeBody& b = model.bodies[i];
    const std::string who = "body " + std::to_string(i);
    RequireNode(b.node, n, who + " node");
    RequireNonNegative(b.mb, who + " mb");
    RequireFinite(b.c, who + " c");
    if (!b.Jcg.allFinite()) Fail(who + " Jcg must be finite");
    const double scale = b.Jcg.cwiseAbs().maxCoeff();
    if ((b.Jcg - b.Jcg.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) {
      Fail(who + " Jcg must be symmetric");
    }
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(b.Jcg).eigenvalues();
    if (ev.minCoeff() < -1e-12 * scale) Fail(who + " Jcg must be positive semi-definite");
  }
  for (std::size_t i = 0; i < model.springs.size(); ++i) {
    const std::string who = "spring " + std::to_string(i);
    RequireNode(model.springs[i].node, n, who + " node");
    for (int d = 0; d < 6; ++d) RequireNonNegative(model.springs[i].k[d], who + " k");
  }
  for (std::size_t i = 0; i < model.supports.size(); ++i) {
    RequireNode(model.supports[i].node, n, "support " + std::to_string(i) + " node");
  }
}

// K and M restricted to the free DOFs.
void Reduce(const FeSystem& sys, Eigen::MatrixXd& K, Eigen::MatrixXd& M) {
  const int nf = static_cast<int>(sys.free.size());
  K.resize(nf, nf);
  M.resize(nf, nf);
  for (int j = 0; j < nf; ++j) {
    for (int i = 0; i < nf; ++i) {
      K(i, j) = sys.K(sys.free[i], sys.free[j]);
      M(i, j) = sys.M(sys.free[i], sys.free[j]);
    }
  }
}

std::string DofName(int dof) {
  static const char* const kNames[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  return "node " + std::to_string(dof / 6) + " " + kNames[dof % 6];
}

// The shift sigma of the shift-invert eigenproblem: 0 when K is positive definite (checked by
// a Cholesky factorisation of the Jacobi-scaled K with no pivot below 1e-12 of the largest);
// otherwise (rigid modes) the lowest elastic eigenvalue of a first, eigenvalues-only solve (the
// first above 1e-10 of the largest), which keeps both the rigid and the elastic modes resolved.
double Shift(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M) {
  const Eigen::VectorXd kd = K.diagonal();
  if (kd.minCoeff() > 0.0) {
    const Eigen::VectorXd d = kd.cwiseSqrt().cwiseInverse();
    const Eigen::LLT<Eigen::MatrixXd> llt(d.asDiagonal() * K * d.asDiagonal());
    if (llt.info() == Eigen::Success) {
      const Eigen::VectorXd piv = llt.matrixLLT().diagonal().cwiseAbs2();
      if (piv.minCoeff() > 1e-12 * piv.maxCoeff()) return 0.0;
    }
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(
      K, M, Eigen::EigenvaluesOnly | Eigen::Ax_lBx);
  const Eigen::VectorXd& lam = es.eigenvalues();
  const double top = lam(lam.size() - 1);
  if (!(top > 0.0)) return 1.0;  // no stiffness at all: every mode is rigid, any shift works
  for (int i = 0; i < lam.size(); ++i) {
    if (lam(i) > 1e-10 * top) return lam(i);
  }
  return top;
}

}  // namespace

// Przemieniecki (1968) eq. 5.115 with Phi = 12 EI / (kGA l^2); Phi = 0: Euler-Bernoulli.
Eigen::Matrix4d FePlanarBeamStiffness(double EI, double kGA, double l) {
  const double P = ShearParameter(EI, kGA, l);
  const double l2 = l * l;
  Eigen::Matrix4d k;
  k << 12.0, 6.0 * l, -12.0, 6.0 * l,                     //
      6.0 * l, (4.0 + P) * l2, -6.0 * l, (2.0 - P) * l2,  //
      -12.0, -6.0 * l, 12.0, -6.0 * l,                    //
      6.0 * l, (2.0 - P) * l2, -6.0 * l, (4.0 + P) * l2;
  return EI / ((1.0 + P) * l2 * l) * k;
}

// Przemieniecki (1968) eq. 11.41 (translation) + 11.42 (rotary inertia): integrals of
// m N_w^T N_w and rI N_psi^T N_psi over the element with the interdependent shape functions
// (checked against Gauss quadrature of those functions in test_frame_fe.cpp).
Eigen::Matrix4d FePlanarBeamMass(double m, double rI, double EI, double kGA, double l) {
  const double P = ShearParameter(EI, kGA, l);
  const double P2 = P * P;
  const double l2 = l * l;
  const double m11 = 13.0 / 35.0 + 7.0 / 10.0 * P + P2 / 3.0;
  const double m12 = (11.0 / 210.0 + 11.0 / 120.0 * P + P2 / 24.0) * l;
  const double m13 = 9.0 / 70.0 + 3.0 / 10.0 * P + P2 / 6.0;
  const double m14 = -(13.0 / 420.0 + 3.0 / 40.0 * P + P2 / 24.0) * l;
  const double m22 = (1.0 / 105.0 + P / 60.0 + P2 / 120.0) * l2;
  const double m24 = -(1.0 / 140.0 + P / 60.0 + P2 / 120.0) * l2;
  Eigen::Matrix4d t;
  t << m11, m12, m13, m14,   //
      m12, m22, -m14, m24,   //
      m13, -m14, m11, -m12,  //
      m14, m24, -m12, m22;
  const double r12 = (1.0 / 10.0 - P / 2.0) * l;
  const double r22 = (2.0 / 15.0 + P / 6.0 + P2 / 3.0) * l2;
  const double r24 = (-1.0 / 30.0 - P / 6.0 + P2 / 6.0) * l2;
  Eigen::Matrix4d r;
  r << 6.0 / 5.0, r12, -6.0 / 5.0, r12,   //
      r12, r22, -r12, r24,                //
      -6.0 / 5.0, -r12, 6.0 / 5.0, -r12,  //
      r12, r24, -r12, r22;
  const double d = (1.0 + P) * (1.0 + P);
  return (m * l / d) * t + (rI / (d * l)) * r;
}

FeMatrix12 FeFrameElementStiffness(const FeSection& s, double l) {
  FeMatrix12 k = FeMatrix12::Zero();
  AddPlanar(FePlanarBeamStiffness(s.EIx, s.kGAx, l), kPlaneXZ, kSignXZ, k);
  AddPlanar(FePlanarBeamStiffness(s.EIy, s.kGAy, l), kPlaneYZ, kSignYZ, k);
  AddLinear(s.EA / l, -s.EA / l, 2, 8, k);   // axial: linear u_z
  AddLinear(s.GJ / l, -s.GJ / l, 5, 11, k);  // torsion: linear r_z
  return k;
}

FeMatrix12 FeFrameElementMass(const FeSection& s, double l) {
  FeMatrix12 k = FeMatrix12::Zero();
  AddPlanar(FePlanarBeamMass(s.m, s.rIx, s.EIx, s.kGAx, l), kPlaneXZ, kSignXZ, k);
  AddPlanar(FePlanarBeamMass(s.m, s.rIy, s.EIy, s.kGAy, l), kPlaneYZ, kSignYZ, k);
  // Consistent mass of linear elements: rho l / 6 [[2, 1], [1, 2]].
  AddLinear(s.m * l / 3.0, s.m * l / 6.0, 2, 8, k);
  AddLinear(s.Ip * l / 3.0, s.Ip * l / 6.0, 5, 11, k);
  return k;
}

Eigen::Matrix3d FeMemberFrame(const Eigen::Vector3d& pa, const Eigen::Vector3d& pb,
                              const Eigen::Vector3d& ref) {
  const Eigen::Vector3d axis = pb - pa;
  const double l = axis.norm();
  const double scale = std::max(pa.norm(), pb.norm());
  if (!(l > 1e-12 * scale) || l == 0.0) Fail("member has zero length (its end points coincide)");
  const Eigen::Vector3d ez = axis / l;
  const double rn = ref.norm();
  const Eigen::Vector3d ex_raw = ref - ref.dot(ez) * ez;
  if (!(rn > 0.0) || ex_raw.norm() < 1e-8 * rn) {
    Fail("member ref must be nonzero and not parallel to the member axis");
  }
  Eigen::Matrix3d R;
  R.col(0) = ex_raw.normalized();
  R.col(2) = ez;
  R.col(1) = ez.cross(R.col(0));
  return R;
}

FeMatrix6 FeRigidLink(const Eigen::Vector3d& offset) {
  FeMatrix6 a = FeMatrix6::Identity();
  a.topRightCorner<3, 3>() = -Skew(offset);
  return a;
}

// Kinetic energy 1/2 mb |v + w x c|^2 + 1/2 w^T Jcg w with v + w x c = v - [c]x w.
FeMatrix6 FeBodyMassMatrix(const FeBody& body) {
  const Eigen::Matrix3d C = Skew(body.c);
  FeMatrix6 m;
  m.topLeftCorner<3, 3>() = body.mb * Eigen::Matrix3d::Identity();
  m.topRightCorner<3, 3>() = -body.mb * C;
  m.bottomLeftCorner<3, 3>() = body.mb * C;
  m.bottomRightCorner<3, 3>() = body.Jcg - body.mb * C * C;
  return m;
}

Eigen::MatrixXd FeAssembleElements(const FeModel& model, const FeElementMatrix& element) {
  // Interior nodes of each member after the model nodes, members in order.
  int positions = static_cast<int>(model.nodes.size());
  std::vector<int> first_interior(model.members.size());
  for (std::size_t e = 0; e < model.members.size(); ++e) {
    first_interior[e] = positions;
    positions += model.members[e].elements - 1;
  }
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(6 * positions, 6 * positions);
  for (std::size_t e = 0; e < model.members.size(); ++e) {
    const FeMember& mb = model.members[e];
    const Eigen::Vector3d pa = model.nodes[mb.a] + mb.offset_a;
    const Eigen::Vector3d pb = model.nodes[mb.b] + mb.offset_b;
    const Eigen::Matrix3d R = FeMemberFrame(pa, pb, mb.ref);
    const double l = (pb - pa).norm() / mb.elements;
    // Local = T * global, T = blockdiag(R^T) x 4.
    FeMatrix12 T = FeMatrix12::Zero();
    for (int b = 0; b < 4; ++b) T.block<3, 3>(3 * b, 3 * b) = R.transpose();
    const FeMatrix12 global = T.transpose() * element(static_cast<int>(e), l) * T;
    for (int k = 0; k < mb.elements; ++k) {
      const int na = k == 0 ? mb.a : first_interior[e] + k - 1;
      const int nb = k == mb.elements - 1 ? mb.b : first_interior[e] + k;
      // Rigid offsets at the member's two ends: element end DOFs = A * node DOFs.
      FeMatrix12 A = FeMatrix12::Identity();
      if (k == 0) A.topLeftCorner<6, 6>() = FeRigidLink(mb.offset_a);
      if (k == mb.elements - 1) A.bottomRightCorner<6, 6>() = FeRigidLink(mb.offset_b);
      const FeMatrix12 ae = A.transpose() * global * A;
      const int base[2] = {6 * na, 6 * nb};
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
          out.block<6, 6>(base[i], base[j]) += ae.block<6, 6>(6 * i, 6 * j);
    }
  }
  return out;
}

FeSystem FeAssemble(const FeModel& model) {
  Validate(model);
  FeSystem sys;
  sys.positions = model.nodes;
  // Interior nodes of each member, evenly spaced between its end points.
  for (const FeMember& mb : model.members) {
    const Eigen::Vector3d pa = model.nodes[mb.a] + mb.offset_a;
    const Eigen::Vector3d pb = model.nodes[mb.b] + mb.offset_b;
    for (int k = 1; k < mb.elements; ++k)
      sys.positions.push_back(pa + (pb - pa) * (static_cast<double>(k) / mb.elements));
  }
  const int ndof = 6 * static_cast<int>(sys.positions.size());
  sys.K = FeAssembleElements(
      model, [&model](int e, double l) { return FeFrameElementStiffness(model.members[e].s, l); });
  sys.M = FeAssembleElements(
      model, [&model](int e, double l) { return FeFrameElementMass(model.members[e].s, l); });
  for (const FeBody& b : model.bodies)
    sys.M.block<6, 6>(6 * b.node, 6 * b.node) += FeBodyMassMatrix(b);
  for (const FeSpring& s : model.springs) {
    for (int d = 0; d < 6; ++d) sys.K(6 * s.node + d, 6 * s.node + d) += s.k[d];
  }
  std::vector<bool> held(ndof, false);
  for (const FeSupport& s : model.supports) {
    for (int d = 0; d < 6; ++d) held[6 * s.node + d] = held[6 * s.node + d] || s.fixed[d];
  }
  for (int i = 0; i < ndof; ++i) {
    if (!held[i]) sys.free.push_back(i);
  }
  // Symmetrise the round-off of the transformations.
  sys.K = 0.5 * (sys.K + sys.K.transpose()).eval();
  sys.M = 0.5 * (sys.M + sys.M.transpose()).eval();
  return sys;
}

FeModes FeNaturalFrequencies(const FeModel& model, int count, bool with_shapes) {
  const FeSystem sys = FeAssemble(model);
  const int nf = static_cast<int>(sys.free.size());
  if (count < 1 || count > nf) {
    Fail("count must be in [1, " + std::to_string(nf) + "] (the free DOFs), got " +
         std::to_string(count));
  }
  Eigen::MatrixXd K, M;
  Reduce(sys, K, M);
  for (int i = 0; i < nf; ++i) {
    if (!(M(i, i) > 0.0)) {
      Fail("no mass on " + DofName(sys.free[i]) +
           " (connect it to a member with m, Ip > 0 or put a body there)");
    }
  }
  if (Eigen::LLT<Eigen::MatrixXd>(M).info() != Eigen::Success) {
    Fail("the mass matrix on the free DOFs is not positive definite");
  }
  // Shift-invert form M x = mu (K + sigma M) x, mu = 1 / (omega^2 + sigma), on the Jacobi-scaled
  // matrices: the lowest modes come from the largest mu, which the dense solver resolves to
  // relative round-off (K x = lambda M x directly resolves lambda_1 only to eps lambda_max,
  // ~1e-8 relative on a cantilever of 64 elements; this form: ~1e-10 .. 1e-9).
  const double sigma = Shift(K, M);
  const Eigen::MatrixXd B = K + sigma * M;
  const Eigen::VectorXd d = B.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd Bs = d.asDiagonal() * B * d.asDiagonal();
  const Eigen::MatrixXd Ms = d.asDiagonal() * M * d.asDiagonal();
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(
      Ms, Bs, (with_shapes ? Eigen::ComputeEigenvectors : Eigen::EigenvaluesOnly) | Eigen::Ax_lBx);
  if (es.info() != Eigen::Success) Fail("the generalised eigensolver did not converge");
  FeModes modes;
  modes.omega.resize(count);
  if (with_shapes) modes.shapes = Eigen::MatrixXd::Zero(sys.K.rows(), count);
  for (int k = 0; k < count; ++k) {
    const int j = nf - 1 - k;  // mu ascending: the largest mu is the lowest omega
    const double mu = es.eigenvalues()(j);
    if (!(mu > 0.0)) Fail("the generalised eigensolver returned a non-positive mass eigenvalue");
    modes.omega(k) = std::sqrt(std::max(1.0 / mu - sigma, 0.0));
    if (with_shapes) {
      // x^T Bs x = 1, so x^T Ms x = mu: phi = D x / sqrt(mu) has phi^T M phi = 1.
      const Eigen::VectorXd phi = d.asDiagonal() * es.eigenvectors().col(j) / std::sqrt(mu);
      for (int i = 0; i < nf; ++i) modes.shapes(sys.free[i], k) = phi(i);
    }
  }
  return modes;
}

Eigen::VectorXd FeStaticDisplacements(const FeModel& model, const std::vector<FeLoad>& loads) {
  const FeSystem sys = FeAssemble(model);
  const int ndof = static_cast<int>(sys.K.rows());
  const int n = static_cast<int>(model.nodes.size());
  Eigen::VectorXd f = Eigen::VectorXd::Zero(ndof);
  for (std::size_t i = 0; i < loads.size(); ++i) {
    const std::string who = "load " + std::to_string(i);
    RequireNode(loads[i].node, n, who + " node");
    if (!loads[i].f.allFinite()) Fail(who + " must be finite");
    f.segment<6>(6 * loads[i].node) += loads[i].f;
  }
  const int nf = static_cast<int>(sys.free.size());
  Eigen::MatrixXd K, M;
  Reduce(sys, K, M);
  Eigen::VectorXd ff(nf);
  for (int i = 0; i < nf; ++i) ff(i) = f(sys.free[i]);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(ndof);
  if (nf == 0) return u;
  // Symmetric scaling so the pivot test compares like with like (translations vs rotations).
  Eigen::VectorXd d(nf);
  for (int i = 0; i < nf; ++i) {
    if (!(K(i, i) > 0.0)) Fail("mechanism: no stiffness on " + DofName(sys.free[i]));
    d(i) = 1.0 / std::sqrt(K(i, i));
  }
  const Eigen::MatrixXd Ks = d.asDiagonal() * K * d.asDiagonal();
  const Eigen::LLT<Eigen::MatrixXd> llt(Ks);
  const Eigen::VectorXd piv = llt.matrixLLT().diagonal();
  if (llt.info() != Eigen::Success || piv.minCoeff() < 1e-7 * piv.maxCoeff()) {
    Fail("mechanism: the stiffness on the free DOFs is singular (add supports or springs)");
  }
  const Eigen::VectorXd x = d.asDiagonal() * llt.solve(d.asDiagonal() * ff);
  for (int i = 0; i < nf; ++i) u(sys.free[i]) = x(i);
  return u;
}

}  // namespace holzer::test
