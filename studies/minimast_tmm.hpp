// Study minimast_tmm (seed 000): the planar Mini-MAST by Holzer's transfer-matrix model,
// bending frequencies beside Table 5.1, and time-domain maximum-likelihood estimation of
// theta = [a, b, A_i, B_i] (eqs. 4.8, 5.1-5.3) from a simulated noisy tip record.
#pragma once

#include <ostream>
#include <string>

#include "core/model.hpp"

namespace holzer::studies {

/// Seed 001's a-priori Mini-MAST data in one bending plane (ft, slug, s, lbf): beam1 base to
/// bay 10, beam2 bay 10 to bay 18, bodies bay10 and tip with J = m r^2 (r = 0.5 ft, 1.5 ft),
/// base clamped.
Model<double> MiniMastPlanarModel();

/// Runs the study; argv as for main. Returns the exit code (0 ok, 1 a solver or computation
/// failed, 2 bad input).
int RunMinimastTmm(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace holzer::studies
