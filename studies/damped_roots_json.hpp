// The JSON of a damped-root search's left-out squares (core/network/damped_network.hpp), one
// layout for holzer roots and the study damped_minimast: [{"re", "im", "half_width", "what",
// "roots_near"}], for nlohmann::json or nlohmann::ordered_json.
#pragma once

#include <vector>

#include "core/network/damped_network.hpp"

namespace holzer {
namespace studies {

template <class Json>
Json ExclusionsJson(const std::vector<DampedExclusion>& excluded) {
  Json out = Json::array();
  for (const DampedExclusion& e : excluded)
    out.push_back({{"re", e.center.real()},
                   {"im", e.center.imag()},
                   {"half_width", e.half_width},
                   {"what", e.what},
                   {"roots_near", e.roots_near}});
  return out;
}

}  // namespace studies
}  // namespace holzer
