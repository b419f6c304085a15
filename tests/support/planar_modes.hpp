// Modes of planar models from the one engine, in the planar model's own terms: seed 000's
// state (w, theta, M, V) at a point of a member, and the generalised mass and stiffness
// products of two modes by quadrature of their exact fields (independent of the engine's
// dynamic stiffness), for the tests of planar capabilities.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/model.hpp"
#include "core/network/network_modes.hpp"
#include "core/network/planar_network.hpp"
#include "core/quadrature.hpp"

namespace holzer {
namespace test {

/// The first `count` modes of a planar model (ComputeNetworkModes on its plane network), each
/// with the planar modes' sign (SignAsPlanarMode).
inline NetworkModes PlanarModelModes(const Model<double>& model, int count) {
  FrequencyRequest request;
  request.count = count;
  NetworkModes modes = ComputeNetworkModes(PlanarModelNetwork(model), request);
  for (NetworkMode& mode : modes.modes) SignAsPlanarMode(&mode);
  return modes;
}

/// (w, theta, M, V) of a mode at x (0 <= x <= L) along member `member` of the model.
inline Eigen::Vector4d PlanarModeState(const Model<double>& model, const NetworkMode& mode,
                                       int member, double x) {
  const Eigen::MatrixXd y = NetworkModeAtPoints(PlanarModelNetwork(model), mode,
                                                {PlanarPointOnNetwork(model, {member, -1, x})});
  return PlanarStateRows(1.0) * y.row(0).transpose();
}

/// The generalised mass and stiffness products of two modes of a planar model: sum over
/// members of int (m w_a w_b) and int (M_a M_b / EI + k w_a w_b + N theta_a theta_b), N = F0 + G
/// (16 intervals of kGaussPoints each), plus the bodies' m w_a w_b + J theta_a theta_b at their
/// c.g. and their springs' kw w_a w_b + kt theta_a theta_b.
struct ModalProducts {
  double mass = 0.0, stiffness = 0.0;
};
inline ModalProducts PlanarModalProducts(const Model<double>& model, const NetworkMode& a,
                                         const NetworkMode& b) {
  constexpr int kIntervals = 16;
  const Network<double> net = PlanarModelNetwork(model);
  ModalProducts out;
  for (size_t i = 0; i < model.members.size(); ++i) {
    const BeamProperties<double>& beam = model.members[i].beam;
    std::vector<NetworkMemberPoint> points;
    std::vector<double> weights;
    const double h = beam.L / kIntervals;
    for (int k = 0; k < kIntervals; ++k)
      for (int g = 0; g < kGaussPoints; ++g) {
        const double x = h * (k + 0.5 * (1.0 + kGaussX[g]));
        points.push_back(PlanarPointOnNetwork(model, {static_cast<int>(i), -1, x}));
        weights.push_back(0.5 * h * kGaussW[g]);
      }
    const Eigen::MatrixXd ya = NetworkModeAtPoints(net, a, points);
    const Eigen::MatrixXd yb = NetworkModeAtPoints(net, b, points);
    const Eigen::Matrix<double, 4, 12> S = PlanarStateRows(1.0);
    for (size_t p = 0; p < points.size(); ++p) {
      const Eigen::Vector4d sa = S * ya.row(p).transpose(), sb = S * yb.row(p).transpose();
      out.mass += weights[p] * beam.m * sa(0) * sb(0);
      out.stiffness += weights[p] * (sa(2) * sb(2) / beam.EI + beam.k * sa(0) * sb(0) +
                                     (beam.F0 + beam.G) * sa(1) * sb(1));
    }
  }
  for (const Body<double>& body : model.bodies) {
    // The node of a body is its c.g. (PlanarModelNetwork): w = uy, theta = rz.
    const double wa = a.node_displacements(body.node, 1), ta = a.node_displacements(body.node, 5);
    const double wb = b.node_displacements(body.node, 1), tb = b.node_displacements(body.node, 5);
    out.mass += body.body.m * wa * wb + body.body.J * ta * tb;
    out.stiffness += body.body.kw * wa * wb + body.body.kt * ta * tb;
  }
  return out;
}

}  // namespace test
}  // namespace holzer
