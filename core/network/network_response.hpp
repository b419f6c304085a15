// Static and harmonic response of a 3-D network to forces and moments at nodes:
// K(omega) u = f, each member exact at omega (its dynamic stiffness; at omega = 0 the static
// limits EA / L, GJ / L, the Euler-Bernoulli or Timoshenko bending stiffness with its preload
// and foundation). Undamped: u is real, in phase with f below the first root and with the sign
// of each modal term above. Seed 001 uses static deflection tests of Mini-MAST beside its modal
// frequencies; seed 000 (eq. 4.8) the harmonic response as the superposition that the exact
// K(omega)^-1 sums to all modes.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SparseLU>
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "core/network/network_operator.hpp"

namespace holzer {

/// Force (Fx, Fy, Fz) and moment (Mx, My, Mz) applied at a node, global axes (at omega: the
/// amplitude of f cos(omega t)).
struct NodeLoad {
  int node = -1;
  Eigen::Matrix<double, 6, 1> load = Eigen::Matrix<double, 6, 1>::Zero();
};

/// A uniform load per length (qx, qy, qz, global axes: force per length) over a whole member.
struct MemberDistributedLoad {
  int member = -1;
  Eigen::Vector3d q = Eigen::Vector3d::Zero();
};

/// The state at z (0 <= z <= L) along a piece of section s and length L vibrating at omega with
/// local end displacements d (the 12 of LocalDynamicStiffness) under a uniform load q_local per
/// length (local axes), by each solved motion's exact field: the six local displacements u and
/// the stress resultants R that the part beyond z exerts on the part before (Fx, Fy, Fz = N,
/// Mx, My, Mz = T). Bending: BeamStateAt (with the particular solution AxialParticularState) or
/// TimoshenkoStateAt, with M = EI w'' and V = EI w''' giving R_Fx = -V, R_My = M along e_x and
/// R_Fy = -V, R_Mx = -M along e_y; the rods in closed form (RodStateAt in the .cpp).
/// Undefined at a clamped-clamped frequency of the piece. Throws std::invalid_argument for a
/// load across a Timoshenko plane. On T = Dual every input may carry derivatives (a load
/// that is zero with no derivative is skipped).
template <class T>
void PieceStateAt(const Section<T>& s, const T& L, const T& omega, const MotionSet& motions,
                  const Vector12<T>& d, const Vector3<T>& q_local, const T& z, Vector6<T>* u,
                  Vector6<T>* resultant);

/// Equivalent end forces (local 12 layout of LocalDynamicStiffness) of a uniform load q_local
/// per length (local axes) on a member of section s and length L at omega: f = K d_p - F_p with
/// the particular solution of zero state at end a (seed 000's particular response; bending:
/// AxialParticularState, for pieces with bending wavenumber x length <= 2.5 as the network's
/// subdivision makes them; the rod in closed form, u_p = -(q / S) (1 - cos kz) / k^2). The
/// member's end forces under the load are K d - f; only the solved motions are loaded. Throws
/// std::invalid_argument for a bending load on a Timoshenko plane (not provided).
template <class T>
Vector12<T> DistributedLoadEndForces(const Section<T>& s, const T& L, const T& omega,
                                     const Vector3<T>& q_local,
                                     const MotionSet& motions = kAllMotions);

/// K(omega) of a network, factorised once (sparse LU) for any number of right-hand sides
/// (loads, and the adjoint unit vectors of derivatives).
class NetworkResponseSolver {
 public:
  /// Throws std::invalid_argument on a bad network, on omega negative or not finite, and at
  /// omega = 0 on a network with rigid-body modes (not enough supports or foundations: no
  /// static solution for general loads).
  explicit NetworkResponseSolver(const Network<double>& net, double omega = 0.0);
  NetworkResponseSolver(const NetworkResponseSolver&) = delete;
  NetworkResponseSolver& operator=(const NetworkResponseSolver&) = delete;

  double omega() const { return omega_; }
  /// The structure at omega the vectors live on (its first nodes are the network's).
  const NetworkOperator::Structure& structure() const { return *structure_; }

  /// The load vector on structure()'s DOFs of node loads and of uniform loads on the network's
  /// members (each piece of a subdivided member carries its share exactly).
  Eigen::VectorXd LoadVector(const std::vector<NodeLoad>& node_loads,
                             const std::vector<MemberDistributedLoad>& distributed) const;
  /// The first piece of the network's member i in structure() (its pieces are consecutive).
  int FirstPiece(int member) const { return first_piece_[member]; }
  int PieceCount(int member) const { return first_piece_[member + 1] - first_piece_[member]; }

  /// True when a tail radiates at omega: K(omega) is complex and so is the response (use
  /// SolveComplex).
  bool radiating() const { return radiating_; }

  /// x with K(omega) x = f (f on structure()'s DOFs); kNumericalIssue and a message when
  /// K(omega) is singular (omega a natural frequency, or a tail's bending cut-off exactly) or
  /// the solve fails (CheckResidual).
  /// Throws std::invalid_argument when K is complex (radiating()).
  ComputationStatus Solve(const Eigen::VectorXd& f, Eigen::VectorXd* x, std::string* message) const;
  /// The same in any regime: x = re + i im (the complex amplitudes of the response to f
  /// cos(omega t), time factor e^(i omega t)); im is 0 unless radiating().
  ComputationStatus SolveComplex(const Eigen::VectorXd& f, Eigen::VectorXd* re, Eigen::VectorXd* im,
                                 std::string* message) const;

 private:
  /// kNumericalIssue and a message when x is not finite or |K x - f| / |f| exceeds 1e-8 (K
  /// singular to about that precision: omega at or next to a natural frequency).
  ComputationStatus CheckResidual(double residual, bool finite, std::string* message) const;

  std::string name_;
  double omega_;
  NetworkOperator op_;
  /// op_'s structure at omega (op_ is asked for no other discretisation).
  const NetworkOperator::Structure* structure_ = nullptr;
  std::vector<int> first_piece_;  ///< per member of the network, and the total at the end
  std::vector<Eigen::Matrix3d> member_axes_;  ///< R (rows e_x, e_y, e_z) of each member
  /// K(omega) with the tails' real parts, and their imaginary parts.
  Eigen::SparseMatrix<double> matrix_, imag_;
  bool radiating_ = false;
  std::string cut_off_;  ///< a tail at its cut-off exactly (NetworkTailAtCutOff), else empty
  /// K factorised: dense below kDenseLuLimit DOFs, else sparse; regular_ false when singular.
  bool dense_ = false, regular_ = false;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu_;
  Eigen::SparseLU<Eigen::SparseMatrix<std::complex<double>>, Eigen::COLAMDOrdering<int>>
      complex_lu_;
  Eigen::PartialPivLU<Eigen::MatrixXd> dense_lu_;
  Eigen::PartialPivLU<Eigen::MatrixXcd> dense_complex_lu_;
};

struct NetworkResponse {
  ComputationStatus status = ComputationStatus::kSuccess;
  std::string message;
  /// (ux, uy, uz, rx, ry, rz) of every node (rows), global axes; supported DOFs are 0.
  Eigen::MatrixXd node_displacements;
  /// Above a tail's cut-off: true, and the imaginary parts (NetworkPointResponse).
  bool complex = false;
  Eigen::MatrixXd node_displacements_imag;
};

/// The response at omega (rad/s) to `loads` (NetworkResponseAtPoints without points). Throws
/// std::invalid_argument on a load at a node that does not exist and as NetworkResponseSolver
/// does; a singular factorisation comes back as kNumericalIssue.
NetworkResponse NetworkHarmonicResponse(const Network<double>& net, double omega,
                                        const std::vector<NodeLoad>& loads,
                                        const std::vector<MemberDistributedLoad>& distributed = {});

/// The static deflection under `loads`: NetworkHarmonicResponse at omega = 0.
NetworkResponse NetworkStaticDeflection(const Network<double>& net,
                                        const std::vector<NodeLoad>& loads);

/// A point on a member: s from its end a along its axis, 0 <= s <= L (the ends are the member's
/// end points, at the end offsets from its nodes); or, with member -1 and tail >= 0, on a
/// tail at s >= 0 from its start.
struct NetworkMemberPoint {
  int member = -1;
  double s = 0.0;
  int tail = -1;
};

/// Force (Fx, Fy, Fz) and moment (Mx, My, Mz) applied at a point on a member, global axes.
struct MemberPointLoad {
  NetworkMemberPoint at;
  Eigen::Matrix<double, 6, 1> load = Eigen::Matrix<double, 6, 1>::Zero();
};

/// The network with a node at each interior point (0 < s < L; its member split there into
/// exact pieces "NAME@k", k = 0, 1, ...), and for every point the node it moves with and its
/// offset o from that node: an interior point is its new node (o = 0), an end point is the
/// end node and the member's end offset (u_point = u + r x o, rigid link). Each point is also
/// an end of one piece: the piece that starts there (end 0), or at s = L the last (end 1).
template <class T>
struct NetworkWithPoints {
  Network<T> net;
  std::vector<int> node;
  std::vector<Vector3<T>> offset;
  std::vector<int> piece;
  std::vector<int> end;
  std::vector<int> origin;    ///< per member of net: the member of the given network it is part of
  std::vector<double> start;  ///< per member of net: s of its end a along that member
};

/// Throws std::invalid_argument naming the point for a member index out of range or s outside
/// [0, L] (or not finite; within 1e-12 L of an end it is the end).
template <class T>
void CheckMemberPoint(const Network<T>& net, const NetworkMemberPoint& point);

/// True when the point is a member's end b (s within CheckMemberPoint's tolerance of L): the
/// point that moves with that end when lengths are differentiated.
bool AtMemberEndB(const Network<double>& net, const NetworkMemberPoint& point);

/// The point on a member at node `node`: the end of the first member attached there without
/// an end offset (end a, s = 0, preferred in member order as found; end b, s = L). Throws
/// std::invalid_argument naming the node when every member there has an end offset (or none
/// ends there).
NetworkMemberPoint NodeMemberPoint(const Network<double>& net, int node);

/// Throws as CheckMemberPoint for any of the points. On T, `positions` are the points' s (with
/// their derivatives: a load position that is a parameter moves its node); the topology
/// (which member, the order along it, the ends) is decided by the points' values.
template <class T>
NetworkWithPoints<T> InsertMemberPoints(const Network<T>& net,
                                        const std::vector<NetworkMemberPoint>& points,
                                        const std::vector<T>& positions);
NetworkWithPoints<double> InsertMemberPoints(const Network<double>& net,
                                             const std::vector<NetworkMemberPoint>& points);

/// The network with every tail that carries points made a member "TAIL#near" up to beyond its
/// farthest point (length 2 s_max; the mean member length when all its points are at s = 0)
/// followed by the tail from the member's far end "TAIL#far", and the points on tails made
/// points on those members (appended after the network's members, so member indices keep).
/// Exact: the tail's field is the member's up to the new node and the tail's beyond it.
template <class T>
struct NetworkTailsExpanded {
  Network<T> net;
  std::vector<NetworkMemberPoint> points;
  std::vector<int> near_member;     ///< per tail: its member "TAIL#near", or -1
  std::vector<double> near_length;  ///< per tail: that member's length (0 without one)
};
template <class T>
NetworkTailsExpanded<T> ExpandTailsAt(const Network<T>& net,
                                      const std::vector<NetworkMemberPoint>& points);

/// The state at z along piece `piece` of a structure (NetworkResponseSolver::structure() or
/// its copy on Dual) from the vector u of its DOFs (any scalar) and the uniform load q_global
/// (global axes) on the piece: the six displacements in global axes and the resultants in the
/// piece's axes (PieceStateAt).
template <class T, class Vector>
void StructurePointState(const Network<T>& structure, const NetworkDofMap& dofs, int piece,
                         const T& omega, const Vector& u, const Vector3<T>& q_global, const T& z,
                         Vector6<T>* displacement, Vector6<T>* resultant);

/// K(omega; p) x for a vector x on the DOFs of dofs, on the scalar T: members, bodies and
/// springs, and the tails' end stiffnesses (their real parts; the imaginary parts, nonzero
/// where a tail radiates, into *imaginary when given). With T = Dual the derivatives give
/// dK/dp x for every seeded direction in one pass (the forward derivatives of a response,
/// du/dp = K^-1 (df/dp - dK/dp u)).
template <class T>
Eigen::Matrix<T, Eigen::Dynamic, 1> NetworkStiffnessTimes(
    const Network<T>& net, const NetworkDofMap& dofs, const T& omega, const Eigen::VectorXd& x,
    Eigen::Matrix<T, Eigen::Dynamic, 1>* imaginary = nullptr);

/// Adds to f (on the DOFs of dofs) the nodal loads of a uniform load q_global per length
/// (global axes) on piece `piece` of a structure at omega: T^T of DistributedLoadEndForces on
/// the piece's solved motions; on any scalar (NetworkResponseSolver::LoadVector, and the
/// response derivatives on duals).
template <class T>
void AddPieceDistributedLoad(const Network<T>& structure, const NetworkDofMap& dofs, int piece,
                             const T& omega, const Vector3<T>& q_global,
                             Eigen::Matrix<T, Eigen::Dynamic, 1>* f);

/// A response problem at points (NetworkResponseAtPoints' steps, kept for its derivatives):
/// the tails with points expanded (ExpandTailsAt), the members split at the member loads
/// (InsertMemberPoints), the loads as node loads and per-piece distributed loads, K(omega) of
/// the split network factorised, and each requested point's piece and distance along it in
/// the solver's structure. Throws as NetworkResponseAtPoints.
class NetworkPointProblem {
 public:
  NetworkPointProblem(const Network<double>& net, double omega,
                      const std::vector<NodeLoad>& node_loads,
                      const std::vector<MemberPointLoad>& member_loads,
                      const std::vector<NetworkMemberPoint>& at,
                      const std::vector<MemberDistributedLoad>& distributed);

  /// A requested point's solver piece and its distance z from the piece's end a.
  struct Location {
    int piece = -1;
    double z = 0.0;
  };
  double omega() const { return omega_; }
  const NetworkTailsExpanded<double>& expanded() const { return expanded_; }
  /// The member loads' points on expanded().net (in the order given).
  const std::vector<NetworkMemberPoint>& load_points() const { return load_points_; }
  const NetworkWithPoints<double>& split() const { return split_; }
  const NetworkResponseSolver& solver() const { return *solver_; }
  const std::vector<Location>& located() const { return located_; }
  /// The location of any point on a member of expanded().net (checked as CheckMemberPoint).
  Location Locate(const NetworkMemberPoint& point) const;
  const std::vector<MemberDistributedLoad>& distributed() const { return distributed_; }
  /// The load vector on the solver's DOFs.
  Eigen::VectorXd LoadVector() const { return solver_->LoadVector(loads_, pieces_); }
  /// The sum of the uniform loads (global) on member `member` of the network.
  Eigen::Vector3d DistributedOn(int member) const;

 private:
  double omega_;
  std::vector<MemberDistributedLoad> distributed_;
  NetworkTailsExpanded<double> expanded_;
  std::vector<NetworkMemberPoint> load_points_;
  NetworkWithPoints<double> split_;
  std::vector<NodeLoad> loads_;
  std::vector<MemberDistributedLoad> pieces_;
  std::unique_ptr<NetworkResponseSolver> solver_;
  std::vector<Location> located_;
  std::vector<std::vector<int>> parts_of_;  ///< per member of expanded: its split members
};

using Vector6C = Eigen::Matrix<std::complex<double>, 6, 1>;

/// The state at s >= 0 along tail `tail` of a structure (NetworkResponseSolver::structure())
/// from the complex response u + i ui of its DOFs: the six displacements (global axes) and
/// the six resultants (the tail's axes; the part beyond s acting on the part before, as
/// PieceStateAt), complex, by each solved motion's exact field: bending seed 002's tail
/// (TailStateComplex, decaying below the cut-off, outgoing above), the rods u0 e^(-gamma s)
/// with gamma = sqrt((k - mu omega^2) / S) below their cut-off and u0 e^(-i kappa s),
/// kappa = sqrt((mu omega^2 - k) / S), above (core/network/network_tails.hpp).
void TailPointState(const Network<double>& structure, const NetworkDofMap& dofs, int tail,
                    double omega, const Eigen::VectorXd& u, const Eigen::VectorXd& ui, double s,
                    Vector6C* displacement, Vector6C* resultant);

struct NetworkPointResponse {
  ComputationStatus status = ComputationStatus::kSuccess;
  std::string message;
  /// (ux, uy, uz, rx, ry, rz) of each requested point (rows, in the order given), global axes.
  Eigen::MatrixXd point_displacements;
  /// The stress resultants at each requested point (rows), in its member's local axes (e_x,
  /// e_y, e_z = the axis from end a): (Fx, Fy, Fz, Mx, My, Mz), the force and moment that the
  /// member's part beyond the point (towards end b) exerts on the part before it. Fz is the
  /// axial force N (tension > 0), Mz the torque; at s = L they are what the end node applies.
  Eigen::MatrixXd point_resultants;
  /// The same of every node of the network (rows).
  Eigen::MatrixXd node_displacements;
  /// Above a tail's cut-off the response is complex: the quantities above are the real parts
  /// and these the imaginary parts of the complex amplitudes (q(t) = Re((q + i q_imag)
  /// e^(i omega t)) for loads F cos(omega t)); zero otherwise.
  bool complex = false;
  Eigen::MatrixXd point_displacements_imag, point_resultants_imag, node_displacements_imag;
};

/// The response at omega to forces and moments at nodes and at points on members and to uniform
/// loads on members, at points on members: the members are split exactly at every loaded and
/// requested point (InsertMemberPoints; a tail with points becomes a member up to beyond its
/// farthest point followed by the tail, which is exact) and NetworkResponseSolver answers on
/// the split network, in complex arithmetic when a tail radiates. Throws as InsertMemberPoints and
/// NetworkResponseSolver do, and on a distributed load on a member that does not exist.
NetworkPointResponse NetworkResponseAtPoints(
    const Network<double>& net, double omega, const std::vector<NodeLoad>& node_loads,
    const std::vector<MemberPointLoad>& member_loads, const std::vector<NetworkMemberPoint>& at,
    const std::vector<MemberDistributedLoad>& distributed = {});

/// Influence line: the response at the point `at` (its six displacements in global axes, then
/// its six resultants in its member's axes, as NetworkResponseAtPoints) for a unit force along
/// `direction` (global) at each of `positions` in turn, with `loads` and `distributed` acting
/// as well; static, or harmonic at omega (real parts). A position whose solve does not succeed
/// gives a NaN row and its message in *message.
std::vector<Vector12<double>> NetworkInfluenceLine(
    const Network<double>& net, const NetworkMemberPoint& at,
    const std::vector<NetworkMemberPoint>& positions, const Eigen::Vector3d& direction,
    double omega, const std::vector<MemberPointLoad>& loads = {},
    const std::vector<MemberDistributedLoad>& distributed = {}, std::string* message = nullptr);

/// The load vector of `loads` on a structure's DOFs (supported DOFs dropped).
Eigen::VectorXd NetworkLoadVector(const Network<double>& structure, const NetworkDofMap& dofs,
                                  const std::vector<NodeLoad>& loads);

}  // namespace holzer
