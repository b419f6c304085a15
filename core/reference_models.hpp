// Reference models shared by the tests, the benchmarks and the studies.
#pragma once

#include "core/model.hpp"

namespace holzer {

/// A uniform chain: n equal members "m0".."m<n-1>" of length L / n from node "n0" to node
/// "n<n>", clamped at n0 and free at the far end.
Model<double> UniformCantilever(int n_members, double L, double EI, double m);

/// Seed 001's a-priori Mini-MAST in one bending plane (ft, slug, s, lbf): beam1 from base to
/// bay 10 (66.24 * 10/18 ft), beam2 from bay 10 to bay 18 (66.24 * 8/18 ft), EI = 27565000
/// lb ft^2, m = 0.1075 slug/ft; bodies bay10 (m = 3.391, J = m 0.5^2) and tip (m = 10.36,
/// J = m 1.5^2) with their c.g. on the axis at the nodes; base clamped (seed 001's body 1, a
/// huge mass, only represents the clamp).
Model<double> MiniMastPlanar();

/// The same with the bodies' c.g. off their attachments (bay10: rL = 0.4, rR = 0.3 ft; tip:
/// rL = 0.8 ft): exercises the offset kinematics in tests.
Model<double> MiniMastPlanarWithOffsets();

}  // namespace holzer
