// holzer estimate ESTIMATION.yaml [--solver lm|ipopt|nlopt] [--starts N] [--format table|json]:
// Bayesian (or, with priors_in_cost: false, maximum-likelihood) updating of a network model
// from measured frequencies and static displacements, as an estimation file describes it
// (optim/estimation_file.hpp). Prints the solver's summary; per unknown the prior, estimate,
// posterior standard deviation and change in prior sigmas; per measurement the measured value,
// the a-priori model, the estimated model and the error; the RMS frequency error; and the
// correlation matrix of the estimate.
#pragma once

#include <ostream>
#include <string>

namespace holzer {

struct EstimateOptions {
  std::string path;
  std::string solver = "lm";  ///< lm (Levenberg-Marquardt), ipopt, nlopt (SLSQP)
  int starts = 0;             ///< > 0: multistart (lm) from the prior and N spread points
  std::string format = "table";
};

/// Exit status 0 when the solve converged, 1 when it did not (or the model failed to
/// evaluate), 2 for a bad estimation or model file (the message names file, line and key).
int RunEstimate(const EstimateOptions& options, std::ostream& out, std::ostream& err);

}  // namespace holzer
