// Natural frequencies of planar models, answered by the one engine: the model's plane network
// (NetworkNaturalFrequencies).
#include "core/frequencies.hpp"

#include "core/network/network_operator.hpp"
#include "core/network/planar_network.hpp"

namespace holzer {

FrequencyResult NaturalFrequencies(const Model<double>& model, const FrequencyRequest& request) {
  model.Validate();
  return NetworkNaturalFrequencies(PlanarModelNetwork(model), request);
}

}  // namespace holzer
