// A planar model (core/model.hpp: seed 000's beams and rigid bodies on one line, bending in
// one plane) as a plane network (core/network/network.hpp), so that one engine answers both.
#pragma once

#include "core/model.hpp"
#include "core/network/network.hpp"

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

extern template Network<double> PlanarModelNetwork(const Model<double>&);
extern template Network<Dual> PlanarModelNetwork(const Model<Dual>&);

}  // namespace holzer
