// A planar model (core/model.hpp: seed 000's beams and rigid bodies on one line, bending in
// one plane) as a plane network (core/network/network.hpp), so that one engine answers both.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "core/network/network.hpp"
#include "core/network/network_modes.hpp"
#include "core/network/network_response.hpp"
#include "core/response.hpp"
#include "core/semi_infinite.hpp"
#include "core/status.hpp"

namespace holzer {

/// The node DOFs of a planar model's network: (uy, rz), the deflection w and the slope theta.
inline constexpr std::array<bool, 6> kPlanarModelDofs{false, true, false, false, false, true};

/// The network of a planar model, solved in kPlanarModelDofs:
/// - nodes on the x axis, in the model's order and with its names: a member runs along +x from
///   its node_a to its node_b; a node carrying a body is the body's c.g., a member leaving it
///   starts rR after it and a member arriving ends rL before it (end offsets along x), so
///   x_b = x_a + rR(a) + L + rL(b) (each connected part starts at x = 0);
/// - members with e_x = y: bending along e_x is the model's (w, theta) = (uy, rz), EIx = EI,
///   kx = k, Gx = G, F0 and m as given; the motions not solved have zero properties;
/// - bodies at their nodes with m and Jzz = J; a spring "BODY#spring" (ky = kw, krz = kt) for
///   every body;
/// - supports: clamped holds uy and rz, pinned uy, sliding rz;
/// - tails along +x or -x from their nodes (offset rR or -rL of a body there), EIx = EI,
///   kx = k, m as given.
/// On T = Dual the derivatives of the model's parameters carry over (member.L and body.rL,
/// rR move the node positions and offsets), so derivatives with respect to the model's own
/// parameter names come from the network. Throws std::invalid_argument for a model the
/// network cannot express: members that do not close around a loop (two positions for one
/// node).
template <class T>
Network<T> PlanarModelNetwork(const Model<T>& model);

/// The NetworkSeeder of a planar model: PlanarModelNetwork of the model with its own parameters
/// (member.L, body.kw, ...) seeded, so that the one engine differentiates in the model's names.
NetworkSeeder PlanarModelSeeder(const Model<double>& model);

/// Gives a mode of a planar model's network the planar modes' sign: the largest node
/// deflection w = uy positive (u and node_displacements flipped together).
void SignAsPlanarMode(NetworkMode* mode);

/// A point of a planar model: on member `member` at x (0 <= x <= L) from its first end, or, with
/// tail >= 0, on tail `tail` at s = x >= 0 from its start.
struct PlanarPoint {
  int member = -1;
  int tail = -1;
  double x = 0.0;
};

/// The network point of a planar point (checked against the model: throws
/// std::invalid_argument for an index out of range).
NetworkMemberPoint PlanarPointOnNetwork(const Model<double>& model, const PlanarPoint& p);

/// A planar LoadSet as network loads: forces along +w = +y, moments along +theta = +z,
/// distributed q along +y (load j and distributed load j keep their indices).
struct PlanarLoadsOnNetwork {
  std::vector<MemberPointLoad> points;
  std::vector<MemberDistributedLoad> distributed;
};
PlanarLoadsOnNetwork PlanarLoadsOf(const Model<double>& model, const LoadSet& loads);

/// The planar state (w, theta, M, V) = S y of a point's twelve network quantities y (six
/// displacements, global, then six resultants, local: NetworkResponseAtPoints): w = uy,
/// theta = rz, M = R_My, V = -d R_Fx with d the direction along x of the point's member (+1) or
/// tail (PlanarResponseOnNetwork's derivation).
Eigen::Matrix<double, 4, 12> PlanarStateRows(double direction);

/// d of a planar point: +1 on a member, the tail's direction on a tail.
double PlanarPointDirection(const Model<double>& model, const PlanarPoint& p);

/// The planar state (w, theta, M, V) at points, as complex amplitudes (imaginary parts zero
/// unless a tail radiates: complex true).
struct PlanarResponse {
  ComputationStatus status = ComputationStatus::kSuccess;
  std::string message;
  bool complex = false;
  std::vector<Vector4C> states;
};

/// The response of a planar model at omega (static at 0) to its LoadSet, at points, answered by
/// the one engine: NetworkResponseAtPoints on PlanarModelNetwork (forces along +w = +y, moments
/// along +theta = +z, distributed q along +y). w = uy and theta = rz at the point; M = EI
/// d2w/dx2 and V = EI d3w/dx3 from the stress resultants R (local axes) that the part beyond
/// the point exerts on the part before it: M = R_My, V = -d R_Fx, d the direction of the member
/// (+1) or tail (+-1) along x (own derivation: the +x side acting on the -x side carries the
/// moment EI w'' about +z and the force -EI w''' along +w). Throws std::invalid_argument on a
/// bad model, load or point.
PlanarResponse PlanarResponseOnNetwork(const Model<double>& model, const LoadSet& loads,
                                       double omega, const std::vector<PlanarPoint>& at);

/// Influence line (the planar InfluenceLine's contract) on the one engine: the state at `point`
/// for a unit force (+w) at each of `positions` in turn, with `loads` acting as well; a
/// position whose solve fails is NaN-filled with the message in *message.
std::vector<Vector4<double>> PlanarInfluenceLineOnNetwork(const Model<double>& model,
                                                          const PlanarPoint& point,
                                                          const std::vector<PlanarPoint>& positions,
                                                          double omega, const LoadSet& loads,
                                                          std::string* message);

extern template Network<double> PlanarModelNetwork(const Model<double>&);
extern template Network<Dual> PlanarModelNetwork(const Model<Dual>&);

}  // namespace holzer
