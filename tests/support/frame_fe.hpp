// Test support: an independent, conventional finite-element model of 3-D frames (members with
// axial, torsion and bending in two planes, optional Timoshenko shear and rotary inertia; rigid
// bodies; point springs; supports), used to verify the exact network results by mesh refinement.
// Not library code: only Eigen, no holzer headers.
//
// How to build a model
//   FeModel model;
//   model.nodes = {{0, 0, 0}, {1, 0, 0}};                  // global coordinates
//   FeMember beam;
//   beam.a = 0;  beam.b = 1;
//   beam.s.EA = ...; beam.s.GJ = ...; beam.s.EIx = ...; beam.s.EIy = ...; beam.s.m = ...;
//   beam.s.Ip = ...;                                       // torsion needs Ip > 0
//   beam.ref = {0, 1, 0};  // local e_x: the part of ref orthogonal to the member axis
//   beam.elements = 16;    // equal elements per member
//   model.members.push_back(beam);
//   model.supports.push_back({0, {true, true, true, true, true, true}});   // clamp node 0
//   FeModes modes = FeNaturalFrequencies(model, 10);      // omega in rad/s, ascending
// Local frame: e_z from end a to end b (ends = node + offset), e_x = normalised part of ref
// orthogonal to e_z, e_y = e_z x e_x. EIx bends with deflection along e_x (rotation about e_y,
// slope u_x' = r_y), EIy with deflection along e_y (slope u_y' = -r_x). Every node has the six
// global DOFs (ux, uy, uz, rx, ry, rz); shapes are mass-normalised (phi^T M phi = 1) and hold
// the model nodes first (node i: rows 6i .. 6i+5), then each member's elements - 1 interior
// nodes from a to b, members in order (FeSystem::positions gives their coordinates).
//
// Accuracy to expect (measured by tests/support/test_frame_fe.cpp; h = element length, beta h
// per element with beta^4 = m omega^2 / EI, k = wavenumber of an axial / torsion mode):
//   - Euler-Bernoulli (and Rayleigh, rI > 0) bending, consistent mass: frequencies from above,
//     relative error (beta h)^4 / 1440, observed order 4.0. Cantilever mode 1: 4.8e-4 with 2
//     elements, 2.1e-6 with 8, 1.3e-7 with 16, 8.2e-9 with 32; mode 3 with 32: 2.5e-6.
//   - Timoshenko bending (kGA > 0): ORDER 2 only, relative error ~ m omega^2 h^2 / (24 kGA) on
//     top of the Euler term (the element's shear force is constant per element; measured ratio
//     0.93 .. 1.00 to that estimate): 3.4e-5 on mode 1 of a simply supported beam with
//     EI / (kGA L^2) = 0.01 and 32 elements. Richardson with order 2, (4 w_2e - w_e) / 3,
//     brings that to ~2e-7.
//   - axial and torsion (linear elements, consistent mass): from above, relative error
//     (k h)^2 / 24, order 2: 1e-4 on mode 1 of a fixed-free rod with 32 elements. Richardson
//     as above.
//   - networks: where bending of one member twists or stretches another (an L-frame), the
//     linear elements' order 2 governs: L-frame modes 2-6 self-converge at order 2.0, ~5e-7 ..
//     1e-4 relative at 32 elements per member; Richardson with order 2 helps there too.
//   - rigid modes: omega ~ 1e-6 of the first elastic one (free-free member, 16 elements).
//   - round-off floor (shift-invert, Jacobi-scaled dense solver): ~1e-11 relative on the lowest
//     mode at 200 DOFs, ~1e-9 at 600, ~1e-8 at 1200, ~2e-7 at 2400 (one cantilever of 400
//     elements), so more than ~50 elements per member buys nothing for bending. Time (Release,
//     one core): 0.6 s at 600 DOFs, 3 s at 1200, 25 s at 2400 (twice that with shapes).
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <vector>

namespace holzer::test {

/// Uniform section of a member (any consistent unit system). kGAx, kGAy = 0: rigid in shear
/// (Euler-Bernoulli); rIx, rIy = 0: no rotary inertia.
struct FeSection {
  double EA = 0.0;    // axial stiffness (> 0)
  double GJ = 0.0;    // torsional stiffness (> 0)
  double EIx = 0.0;   // bending stiffness, deflection along e_x (x-z plane) (> 0)
  double EIy = 0.0;   // bending stiffness, deflection along e_y (y-z plane) (> 0)
  double m = 0.0;     // mass per length (> 0)
  double Ip = 0.0;    // polar mass moment of inertia per length (>= 0; torsion needs > 0)
  double rIx = 0.0;   // rotary inertia per length of the x-z bending rotation (>= 0)
  double rIy = 0.0;   // rotary inertia per length of the y-z bending rotation (>= 0)
  double kGAx = 0.0;  // shear stiffness, deflection along e_x (>= 0; 0 = rigid in shear)
  double kGAy = 0.0;  // shear stiffness, deflection along e_y (>= 0; 0 = rigid in shear)
};

/// A member from node a to node b. offset_a, offset_b: rigid end offsets, global vectors from
/// the node to the member's end point. ref: reference vector fixing the local e_x.
struct FeMember {
  int a = -1;
  int b = -1;
  FeSection s;
  Eigen::Vector3d ref = Eigen::Vector3d::Zero();
  Eigen::Vector3d offset_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d offset_b = Eigen::Vector3d::Zero();
  int elements = 1;  // equal elements along the member (>= 1)
};

/// A rigid body at a node: mass mb, inertia tensor Jcg about its centre of gravity in global
/// axes (symmetric, positive semi-definite), c.g. offset c (global vector from node to c.g.).
struct FeBody {
  int node = -1;
  double mb = 0.0;
  Eigen::Matrix3d Jcg = Eigen::Matrix3d::Zero();
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
};

/// A point spring to ground at a node: diagonal stiffnesses on (ux, uy, uz, rx, ry, rz), global.
struct FeSpring {
  int node = -1;
  std::array<double, 6> k{};
};

/// A support at a node: fixed[i] holds DOF i (ux, uy, uz, rx, ry, rz) at zero.
struct FeSupport {
  int node = -1;
  std::array<bool, 6> fixed{};
};

/// A static load at a node: forces (fx, fy, fz) then moments (mx, my, mz), global.
struct FeLoad {
  int node = -1;
  Eigen::Matrix<double, 6, 1> f = Eigen::Matrix<double, 6, 1>::Zero();
};

struct FeModel {
  std::vector<Eigen::Vector3d> nodes;
  std::vector<FeMember> members;
  std::vector<FeBody> bodies;
  std::vector<FeSpring> springs;
  std::vector<FeSupport> supports;
};

/// Natural frequencies (rad/s, ascending; rigid modes as ~0) and mass-normalised mode shapes,
/// one column per mode over all DOFs (model nodes, then interior nodes; supports hold zeros).
struct FeModes {
  Eigen::VectorXd omega;
  Eigen::MatrixXd shapes;
};

/// The assembled model: K and M over all 6 * positions.size() DOFs (before supports), the free
/// DOFs (those not held by a support, ascending) and every node's position (model nodes first,
/// then the interior nodes of the members in order).
struct FeSystem {
  Eigen::MatrixXd K;
  Eigen::MatrixXd M;
  std::vector<int> free;
  std::vector<Eigen::Vector3d> positions;
};

using FeMatrix12 = Eigen::Matrix<double, 12, 12>;
using FeMatrix6 = Eigen::Matrix<double, 6, 6>;

/// Planar beam element stiffness on (w_a, theta_a, w_b, theta_b), theta = w' for Euler; for
/// Timoshenko (kGA > 0) the shear-deformable element with Phi = 12 EI / (kGA l^2)
/// (Przemieniecki 1968, sec. 5.6), exact statically. Generalised forces conjugate to the DOFs.
Eigen::Matrix4d FePlanarBeamStiffness(double EI, double kGA, double l);

/// Planar beam element consistent mass on (w_a, theta_a, w_b, theta_b): translational mass m
/// and rotary inertia rI per length, Timoshenko (kGA > 0) or Euler (kGA = 0); Przemieniecki's
/// closed form (sec. 11.4), i.e. the integral of m N_w^T N_w + rI N_psi^T N_psi with the
/// shear-deformable (interdependent) shape functions.
Eigen::Matrix4d FePlanarBeamMass(double m, double rI, double EI, double kGA, double l);

/// Local 12x12 frame element stiffness and consistent mass on (u_a, r_a, u_b, r_b) in the local
/// frame (each 3 components x, y, z): two planar beam elements (x-z: (ux, ry); y-z: (uy, -rx)),
/// linear axial (uz) and torsion (rz) elements.
FeMatrix12 FeFrameElementStiffness(const FeSection& s, double l);
FeMatrix12 FeFrameElementMass(const FeSection& s, double l);

/// Rotation matrix R = [e_x e_y e_z] (columns, global components) of a member from point pa to
/// point pb with reference vector ref. Throws std::invalid_argument for pa = pb or ref parallel
/// to the axis.
Eigen::Matrix3d FeMemberFrame(const Eigen::Vector3d& pa, const Eigen::Vector3d& pb,
                              const Eigen::Vector3d& ref);

/// Rigid link: the displacements (u, r) of a point at `offset` from a node carrying (u0, r0)
/// are (u0 + r0 x offset, r0) = A (u0, r0), A = [[I, -[offset]x], [0, I]].
FeMatrix6 FeRigidLink(const Eigen::Vector3d& offset);

/// Mass matrix of a rigid body on its node's DOFs: A^T diag(mb I, Jcg) A with A the rigid link
/// to the c.g. = [[mb I, -mb [c]x], [mb [c]x, Jcg - mb [c]x [c]x]] (kinetic energy of the
/// c.g. velocity v + w x c and of the rotation about the c.g.).
FeMatrix6 FeBodyMassMatrix(const FeBody& body);

/// Meshes and assembles the model (validated; std::invalid_argument on bad data).
FeSystem FeAssemble(const FeModel& model);

/// A local 12x12 matrix of an element of length l of member `member` (its stiffness, its mass,
/// or e.g. a damping matrix a test builds).
using FeElementMatrix = std::function<FeMatrix12(int member, double l)>;

/// The matrix over all 6 * FeSystem::positions DOFs (FeAssemble's numbering) of every member's
/// elements: each element's local matrix turned to global axes (local = T global, T =
/// blockdiag(R^T) x 4) and through the rigid end offsets at the member's ends; FeAssemble's K
/// and M are this with FeFrameElementStiffness and FeFrameElementMass, plus springs and bodies.
Eigen::MatrixXd FeAssembleElements(const FeModel& model, const FeElementMatrix& element);

/// The lowest `count` natural frequencies and (with_shapes) mode shapes: supports eliminated,
/// dense generalised eigenproblem K phi = omega^2 M phi solved by Eigen's
/// GeneralizedSelfAdjointEigenSolver in the shift-invert form M x = mu (K + sigma M) x on
/// Jacobi-scaled matrices (sigma = 0 for a supported structure, the first elastic eigenvalue
/// otherwise). Throws std::invalid_argument on bad data, count out of range (1 .. number of
/// free DOFs) or a mass matrix that is not positive definite (e.g. Ip = 0 with torsion free).
FeModes FeNaturalFrequencies(const FeModel& model, int count, bool with_shapes = true);

/// Static displacements (all DOFs, supports hold zeros) under nodal loads: K u = f on the free
/// DOFs. Throws std::invalid_argument for bad data or a mechanism (singular stiffness).
Eigen::VectorXd FeStaticDisplacements(const FeModel& model, const std::vector<FeLoad>& loads);

}  // namespace holzer::test
