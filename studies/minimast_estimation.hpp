// Study minimast_estimation (seed 001 "Parameter Estimation", issue 4): Bayesian updating of the
// 3-D Mini-MAST from its measured modal frequencies and a static deflection, in the paper's
// sequence: the a-priori Euler model; the Euler model estimated from the frequency-response
// frequencies; the Timoshenko + appendage model estimated from the ERA frequencies.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "optim/network_estimation.hpp"

namespace holzer::studies {

/// The built-in estimation problem of a stage: the Euler model on the frequency-response set
/// (improved = false) or the Timoshenko + appendage model on the ERA set, each with the static
/// tip deflection datum.
optim::NetworkEstimationData MinimastEstimationData(bool improved);

struct EstimationParameterRow {
  std::string name;
  double prior, estimate, std, prior_sigmas;
};
struct EstimationModeRow {
  std::string kind;  ///< "bending 1", "torsion 3", ...
  double measured_hz, prior_model_hz, model_hz;
};
struct EstimationStage {
  std::string name, data;
  double rms_percent = 0.0;  ///< against the stage's data (the ERA set for the last stage)
  double rms_era_percent = 0.0;
  std::vector<EstimationParameterRow> parameters;
  std::vector<EstimationModeRow> modes;
  std::vector<std::vector<double>> correlation;
  std::string solver_summary;
  double static_model = 0.0, static_measured = 0.0;  ///< tip deflection [ft]
};

/// Runs the three stages on the built-in data, then a diagnostic: the least RMS error against
/// the ERA set that the last stage's model reaches with every unknown held within 3 prior
/// sigmas (maximum likelihood inside those bounds, multistart); throws std::runtime_error when
/// a stage fails.
std::vector<EstimationStage> RunMinimastEstimationStages();

/// Runs the study; argv as for main ([--format table|json] [--svg FILE]). Returns 0, or 1 when
/// a stage fails or the last stage misses the requirement (RMS vs ERA below 7.5 % with
/// every parameter within 3 prior sigmas), 2 on bad options.
int RunMinimastEstimation(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace holzer::studies
