// Estimation files: YAML text -> NetworkEstimationData (optim/network_estimation.hpp), the
// unknowns with their priors, the network parameters they set, and the measurements. Errors as
// for model files (ModelFileError: file, line, column, key, what was expected).
//
// Schema, version 1, kind estimation (the README copies this block)
// -----------------------------------------------------------------
//   holzer: 1                   # optional, must be 1 if given
//   kind: estimation            # required
//   model: minimast_clamped.yaml  # required: a network file, relative to this file
//   priors_in_cost: true        # optional (default true): false = maximum likelihood, the
//                               #   priors only start the search and scale the unknowns
//   unknowns:                   # required, non-empty
//     - name: EI                # unique
//       prior: 27565000         # a-priori value (inside the bounds)
//       rel_sigma: 0.02         # prior standard deviation as a fraction of |prior|, or
//       # sigma: 551300         #   as a value (exactly one of the two, > 0)
//       lower: 1e6              # optional bounds (default: none)
//       upper: 1e9
//       sets: [beam1.EIx, beam1.EIy]   # network parameters equal to this unknown, or in
//     - name: r18               #   general coefficient * prod c_j^power_j:
//       prior: 1.5
//       rel_sigma: 0.04
//       sets:
//         - {parameter: body3.Jxx, coefficient: 1, powers: {m18: 1, r18: 2}}
//   frequencies:                # measured natural frequencies
//     - {mode: bending, order: 1, hz: 0.864, rel_sigma: 0.01}   # mode: bending|torsion|axial
//       # optional measured shape: the model mode of the family with the largest MAC is
//       # matched instead of the order-th: shape: [{at: bay18, dof: ux, value: 1}, ...]
//   statics:                    # optional measured static displacements
//     - name: tip deflection
//       loads: [{at: bay18, force: [100, 0, 0], moment: [0, 0, 0]}]  # force, moment optional
//       at: bay18               # the node measured
//       dof: ux                 # ux, uy, uz, rx, ry, rz
//       measured: 0.35146
//       rel_sigma: 0.02         # or sigma
// `powers` defaults to {this unknown: 1}, `coefficient` to 1. Numbers may be arithmetic
// ("2*3.14159265358979*15"). Orders count as NetworkEstimationData says (within the intervals
// between appendage frequencies). At least one frequency or static measurement is required.
#pragma once

#include <string>

#include "optim/network_estimation.hpp"

namespace holzer::optim {

/// Parses an estimation file; source_name names it in errors, and `model` is read relative to
/// base_directory. Throws ModelFileError (also for errors in the model file, which name it).
NetworkEstimationData ParseEstimation(const std::string& yaml_text, const std::string& source_name,
                                      const std::string& base_directory);

/// Reads and parses the estimation file at path (its model relative to its directory).
NetworkEstimationData LoadEstimationFile(const std::string& path);

}  // namespace holzer::optim
