// Outcome of a numerical computation (bad input throws instead; see README, "Errors").
#pragma once

#include <string>

namespace holzer {

enum class ComputationStatus {
  kSuccess,
  kNumericalIssue,  ///< singular or non-finite intermediate result
  kNoConvergence,   ///< an iteration ran out of its budget
};

inline const char* ToString(ComputationStatus s) {
  switch (s) {
    case ComputationStatus::kSuccess:
      return "success";
    case ComputationStatus::kNumericalIssue:
      return "numerical issue";
    case ComputationStatus::kNoConvergence:
      return "no convergence";
  }
  return "?";
}

}  // namespace holzer
