// Mode shapes of a 3-D network (seed 001: the mode shape of the whole configuration, member by
// member): a basis of the null space of K(omega) at each root, normalised to unit generalised
// mass, repeated roots with an orthogonal basis in which each shape is as pure a motion as the
// subspace allows, and each mode classified by the motion that holds its strain energy.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/network/network_operator.hpp"
#include "core/network/network_response.hpp"
#include "core/status.hpp"
#include "core/transient.hpp"

namespace holzer {

enum class ModeKind { kBendingX, kBendingY, kTorsion, kAxial, kCoupled, kRigid };
/// "bending-x", "bending-y", "torsion", "axial", "coupled", "rigid".
const char* ToString(ModeKind kind);

/// A motion holding at least this share of the members' strain energy names the mode's kind.
inline constexpr double kDominantEnergyShare = 0.8;

struct NetworkMode {
  double omega = 0.0;  ///< rad/s
  int multiplicity = 1;
  ModeKind kind = ModeKind::kCoupled;
  /// Share of the members' strain energy in bending x, bending y, torsion, axial (sum 1; for
  /// rigid modes all 0). Bending x / y are in each member's own frame.
  std::array<double, 4> energy_share{};
  /// (ux, uy, uz, rx, ry, rz) of every node of the network (rows), unit generalised mass.
  Eigen::MatrixXd node_displacements;
  /// The shape on the solver's structure (StructureAt(omega)) and its discretisation, for
  /// derivatives.
  Eigen::VectorXd u;
  std::vector<int> counts;
};

struct NetworkModes {
  ComputationStatus status = ComputationStatus::kSuccess;
  std::string message;
  /// NetworkTopologyNote: disconnected parts and rigid-body modes, whatever the status
  /// (information for the user, not an error; empty for a connected, held network).
  std::string note;
  std::vector<NetworkPart> parts;  ///< NetworkParts
  FrequencyResult frequencies;
  std::vector<NetworkMode> modes;  ///< one per entry of frequencies.omega
};

/// Frequencies and modes of a network (see FrequencyRequest).
NetworkModes ComputeNetworkModes(NetworkOperator& op, const FrequencyRequest& request);
NetworkModes ComputeNetworkModes(const Network<double>& net, const FrequencyRequest& request);

/// The simple mode of op's network at a root omega > 0 (given, e.g. from
/// NetworkNaturalFrequencies), unit generalised mass, with its kind; *relative_residual (if
/// given) receives |K u| / max|K| (about 1e-16 at a converged root; above 1e-8 omega is not
/// one). Throws std::invalid_argument for omega <= 0 or not finite.
NetworkMode NetworkModeAt(NetworkOperator& op, double omega, double* relative_residual = nullptr);

/// The mass inner product density of two local six-vectors (displacements, rotations) of a
/// section: m on the translations, Ip on the torsional rotation, rIx on the x-z bending
/// rotation (ry), rIy on the y-z one (rx): the integrand of modal masses along a member.
template <class T>
T SectionMassDensity(const Section<T>& s, const Vector6<T>& w, const Vector6<T>& v) {
  return s.m * (w(0) * v(0) + w(1) * v(1) + w(2) * v(2)) + s.Ip * w(5) * v(5) +
         s.rIx * w(4) * v(4) + s.rIy * w(3) * v(3);
}

/// The Gauss intervals of a modal integral along a piece at omega (10 points each): the rods
/// are not subdivided, so one interval per 2.5 of their largest x (RodFrequencyParameter).
int ModalQuadratureIntervals(const Section<double>& s, double L, double omega);

/// The participation factors of a mode (unit generalised mass) in the six rigid motions r of
/// the whole network: Gamma = phi^T M r for the translations along x, y, z and the rotations
/// about the global axes through `about`, the members' mass integrated along the exact field of
/// each piece of the mode's discretisation (10-point Gauss-Legendre; m on the translations, Ip,
/// rIx, rIy on the section rotations, as NetworkKineticMass) and the bodies' 6x6 mass
/// matrices. Gamma^2 is the mode's effective mass in that motion; over all modes the effective
/// masses sum to NetworkRigidMasses (the masses at held DOFs excepted). Throws
/// std::invalid_argument for a member with an appendage (its mass depends on omega).
Eigen::Matrix<double, 6, 1> NetworkParticipationFactors(
    const Network<double>& net, const NetworkMode& mode,
    const Eigen::Vector3d& about = Eigen::Vector3d::Zero());

/// r^T M r of the six rigid motions of NetworkParticipationFactors: the total mass in each
/// translation, the moments of inertia about the axes through `about`.
Eigen::Matrix<double, 6, 1> NetworkRigidMasses(
    const Network<double>& net, const Eigen::Vector3d& about = Eigen::Vector3d::Zero());

/// Where a point on a member of `net` lies on the discretisation `counts` (SubdivideNetwork: a
/// member's pieces are consecutive and equal): the piece, its index k along the member, the
/// pieces' length h and the distance z from the piece's end a. Throws std::invalid_argument for
/// a point off the network (CheckMemberPoint) or on a tail.
struct ModePointPiece {
  int piece = 0;
  int k = 0;
  double h = 0.0;
  double z = 0.0;
};
ModePointPiece LocateModePoint(const Network<double>& net, const std::vector<int>& counts,
                               const NetworkMemberPoint& point);

/// The mode's twelve quantities at points on members of `net` (the network the mode was
/// computed on), rows in the order given: the six displacements (global axes) and the six
/// stress resultants (the member's axes), from the exact field of the piece each point lies
/// on (StructurePointState on the mode's discretisation). Throws std::invalid_argument for a
/// point off the network (CheckMemberPoint) or a point on a tail.
Eigen::MatrixXd NetworkModeAtPoints(const Network<double>& net, const NetworkMode& mode,
                                    const std::vector<NetworkMemberPoint>& points);

/// direction / |direction|; throws std::invalid_argument (prefixed by `where`) for a zero or
/// non-finite direction.
Eigen::Vector3d UnitDirection(const Eigen::Vector3d& direction, const std::string& where);

/// The modal data of a translation sensor for the transient response by modal superposition
/// (core/transient.hpp, seed 000 eqs. 4.1-4.8): each mode's frequency and its displacement at
/// `point` along `direction` (global, normalised here) at unit generalised mass. Throws
/// std::invalid_argument for a zero or non-finite direction and as NetworkModeAtPoints.
SensorModes<double> NetworkSensorModes(const Network<double>& net,
                                       const std::vector<NetworkMode>& modes,
                                       const NetworkMemberPoint& point,
                                       const Eigen::Vector3d& direction);

/// Strain energy of each motion for the vectors U (columns) on a structure at omega, as r x r
/// bilinear matrices: U_i^T S_p U_j with, member by member, S_p = K_p / 2 - omega K_p' / 4
/// (strain energy = (d^T K d) / 2 + kinetic, and d^T K' d = -2 omega int m w^2). A foundation's
/// energy (k w^2 / 2, G w'^2 / 2) counts in the motion it resists.
std::array<Eigen::MatrixXd, 4> MotionStrainEnergies(const Network<double>& structure,
                                                    const NetworkDofMap& dofs, double omega,
                                                    const Eigen::MatrixXd& U);

/// Generalised mass matrix U^T M(omega) U = -U^T K'(omega) U / (2 omega) of the vectors U.
Eigen::MatrixXd GeneralisedMass(const Network<double>& structure, const NetworkDofMap& dofs,
                                double omega, const Eigen::MatrixXd& U);

}  // namespace holzer
