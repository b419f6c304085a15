// Reference networks used by studies, tests and benchmarks.
#pragma once

#include "core/network/network.hpp"

namespace holzer {

/// Seed 001's a-priori Mini-MAST (studies/models/minimast.yaml): two beams along z (base to
/// bay 10, bay 10 to bay 18), body 1 of 999999999 slug and 1e15 slug ft^2 at the base standing
/// for the cantilever, body 2 (3.391 slug, radius of gyration 0.5 ft) at bay 10 and the tip
/// body 3 (10.36 slug, 1.5 ft); Izz = Ixx + Iyy. English units (ft, slug, s, lbf).
Network<double> MiniMastNetwork();

/// The same Mini-MAST clamped at the base instead of the heavy base body (agrees with it to
/// 1e-7 in the elastic roots; has no rigid-body modes, so it also has static deflections).
Network<double> ClampedMiniMastNetwork();

/// A space truss tower of `bays` cubic bays (side a): four legs along z, horizontal and
/// diagonal members on each face, every joint rigid, clamped at the base; all members the
/// same tube. For benchmarks and stress tests of the count.
Network<double> SpaceTrussTower(int bays, double a = 1.0);

}  // namespace holzer
