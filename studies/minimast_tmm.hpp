// Study minimast_tmm (seed 000): the planar Mini-MAST by Holzer's transfer-matrix model,
// bending frequencies beside Table 5.1, and time-domain maximum-likelihood estimation of
// theta = [a, b, A_i, B_i] (eqs. 4.8, 5.1-5.3) from a simulated noisy tip record.
#pragma once

#include <ostream>
#include <string>

namespace holzer::studies {

/// Runs the study; argv as for main. Returns the exit code (0 ok, 1 a solver or computation
/// failed, 2 bad input).
int RunMinimastTmm(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace holzer::studies
