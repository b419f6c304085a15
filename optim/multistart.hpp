// Multistart for least squares: a local solver (Levenberg-Marquardt) started from the problem's
// initial point and from points spread over its bounds, so that a reported minimum is not an
// artefact of one start. The starts are a Latin hypercube over the box lower <= x <= upper
// (each coordinate's range cut into `starts` equal strata, one point per stratum, strata
// paired at random across coordinates), reproducible from the seed.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "optim/levenberg_marquardt.hpp"
#include "optim/problem.hpp"
#include "optim/report.hpp"

namespace holzer::optim {

struct MultistartOptions {
  int starts = 8;  ///< Latin-hypercube starts (>= 1), besides the problem's initial point.
  unsigned seed = 1;
  bool include_initial = true;  ///< Also start from the problem's own initial point.
  /// Two minima are the same when their costs differ by at most this times max(cost, 1) (the
  /// cost of whitened residuals is in units of sigma^2, so 1 is its natural scale).
  double same_cost_tolerance = 1e-6;
  LevenbergMarquardtOptions local;
};

struct MultistartResult {
  Estimate best;                        ///< The lowest-cost solve (its report is that solve's).
  std::vector<Eigen::VectorXd> starts;  ///< Every start, in run order.
  std::vector<Estimate> solves;         ///< Every local solve, in run order.
  int reached_best = 0;  ///< Solves whose final cost equals the best (same_cost_tolerance).
};

/// The Latin-hypercube starts of options over the problem's bounds (n x starts); throws
/// std::invalid_argument when a bound is infinite or starts < 1.
std::vector<Eigen::VectorXd> LatinHypercubeStarts(const LeastSquaresProblem& problem, int starts,
                                                  unsigned seed);

/// Runs the local solver from each start and returns all of them with the best. Failed local
/// solves (no estimate) are kept in `solves` but never chosen; when every solve fails, best is
/// the first solve. Throws std::invalid_argument as LatinHypercubeStarts.
MultistartResult SolveMultistart(const LeastSquaresProblem& problem,
                                 const MultistartOptions& options = {});

}  // namespace holzer::optim
