// Network model files: YAML text -> Network<double> (3-D networks of members, bodies, springs
// and supports; seed 001's CONFIG topology with node coordinates). Errors as for planar files
// (ModelFileError: file, line, column, key, what was expected).
//
// Schema, version 1, kind network (the README copies this block)
// --------------------------------------------------------------
//   holzer: 1                  # optional, must be 1 if given
//   kind: network              # required for this schema (planar files have no `kind`)
//   name: minimast             # optional, default: the file stem
//   units: {length: ft, mass: slug, time: s, force: lbf}   # optional, reported, never converted
//   solve: [ux, uy, rz]        # optional, default all six: the node DOFs solved (a plane
//                              #   network, Network::solved); its members then need only the
//                              #   properties of their solved motions (the others default to 0)
//   nodes:                     # required: every node with its position
//     - {name: base, x: 0, y: 0, z: 0}
//   members:                   # required, non-empty
//     - name: beam1            # unique among members, bodies and springs
//       from: base             # node names, different
//       to: bay10
//       EA: 10530000           # axial stiffness (> 0)
//       GJ: 2163465            # torsional stiffness (> 0)
//       EIx: 27565000          # bending stiffness, deflection along the section's x axis (> 0)
//       EIy: 27565000          # bending stiffness, deflection along y (> 0)
//       m: 0.1075              # mass per length (>= 0; 0: massless)
//       Ip: 0.27               # polar mass inertia per length (>= 0; 0: massless)
//       ref: [1, 0, 0]         # optional: its part normal to the axis is the section's x axis
//                              #   (default: global x, or global y for a member along x)
//       offset_from: [0, 0, 0] # optional rigid end offsets from the nodes (global)
//       offset_to: [0, 0, 0]
//       cx: 0, cy: 0           # optional viscous damping per length of the deflections along
//       cz: 0, crz: 0          #   x, y, of the axial and the torsional motion (>= 0)
//       eta: 0                 # optional Kelvin-Voigt retardation time of every stiffness
//                              #   (EI -> EI (1 + eta s); >= 0). Damped: `holzer roots`
//       gamma: 0               # optional hysteretic loss factor of every stiffness (EI (1 + i
//                              #   gamma)): frequency responses only (not causal)
//   bodies:                    # optional rigid bodies and lumped masses
//     - name: tip
//       at: bay18              # a node
//       m: 10.36               # mass (>= 0)
//       Jxx: 23.31             # optional inertia tensor about the c.g., global axes (default 0;
//       Jyy: 23.31             #   Jxy, Jxz, Jyz too); positive semi-definite
//       Jzz: 46.62
//       c: [0, 0, 0]           # optional c.g. offset from the node (global)
//   springs:                   # optional point springs to the ground (global axes, >= 0)
//     - {name: mount, at: base, kx: 0, ky: 0, kz: 0, krx: 0, kry: 0, krz: 0}
//                              # and dashpots beside them: cx, cy, cz, crx, cry, crz (>= 0)
//   dampers:                   # optional dashpots between two nodes, along the line joining
//     - {name: strut, from: a, to: b, c: 10}   #   them (c >= 0, force per velocity)
//   tails:                     # optional semi-infinite members (NetworkTail): a model with
//     - name: right            #   tails has no natural frequencies, only responses
//       at: bay18              # the node it starts at (plus offset: [x, y, z], optional)
//       direction: [0, 0, 1]   # along the tail, away from the node (any length)
//       EA: 1, GJ: 1, EIx: 1, EIy: 1, m: 1, Ip: 1   # as for a member (> 0)
//       kx: 0, ky: 0, kz: 0, krz: 0                 # optional Winkler foundations (>= 0)
//       ref: [1, 0, 0]         # optional, as for a member
//   supports:                  # optional, at most one per node
//     - at: base
//       type: clamped          # clamped (all six) | pinned (the three translations) | free
//     - at: other
//       fix: [ux, uy, rz]      # or: the held DOFs among ux, uy, uz, rx, ry, rz
// Numbers may be arithmetic ("66.24*10/18"), as in planar files. Parameters for --set/--wrt:
// NODE.x|y|z, MEMBER.EA|GJ|EIx|EIy|m|Ip|...|cx|cy|cz|crz|eta|gamma, BODY.m|Jxx|...|cx|cy|cz,
// SPRING.kx|...|krz|cx|...|crz, DAMPER.c, TAIL.EA|...|krz (the member's names).
#pragma once

#include <string>

#include "core/io/model_file.hpp"
#include "core/network/network.hpp"

namespace holzer {

/// True when the YAML text is a network file (top-level `kind: network`); false for planar
/// files and for text that is not a YAML mapping (the planar parser then reports it).
bool IsNetworkText(const std::string& yaml_text);

/// Parses a network; source_name names it in errors. Throws ModelFileError.
Network<double> ParseNetwork(const std::string& yaml_text, const std::string& source_name);

/// Reads and parses the network file at path. Throws ModelFileError.
Network<double> LoadNetworkFile(const std::string& path);

}  // namespace holzer
