// Natural frequencies of planar models, answered by the one engine: the model's plane network
// (NetworkNaturalFrequencies).
#include "core/frequencies.hpp"

#include <cstdio>
#include <stdexcept>

#include "core/network/network_operator.hpp"
#include "core/network/planar_network.hpp"

namespace holzer {

const char* ToCode(PrecisionIssue issue) {
  switch (issue) {
    case PrecisionIssue::kNone:
      return "none";
    case PrecisionIssue::kShortMembers:
      return "short-members";
    case PrecisionIssue::kStiffAxial:
      return "stiff-axial";
    case PrecisionIssue::kNearRepeated:
      return "near-repeated";
    case PrecisionIssue::kIllConditioned:
      return "ill-conditioned";
    case PrecisionIssue::kCountMismatch:
      return "count-mismatch";
    case PrecisionIssue::kNoUpperBound:
      return "no-upper-bound";
  }
  return "?";
}

void CheckRootTolerance(double tolerance, const std::string& where) {
  if (tolerance >= kMinRootTolerance && tolerance <= kMaxRootTolerance) return;
  char text[160];
  std::snprintf(text, sizeof(text), ": expected a relative precision in [%.0e, %.0e], got %g",
                kMinRootTolerance, kMaxRootTolerance, tolerance);
  throw std::invalid_argument(where + text);
}

FrequencyResult NaturalFrequencies(const Model<double>& model, const FrequencyRequest& request) {
  model.Validate();
  return NetworkNaturalFrequencies(PlanarModelNetwork(model), request);
}

}  // namespace holzer
