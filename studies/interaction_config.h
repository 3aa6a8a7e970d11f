#ifndef FLAPFARM_STUDIES_INTERACTION_CONFIG_H_
#define FLAPFARM_STUDIES_INTERACTION_CONFIG_H_

// [interaction]: the truncation of the interaction model's partial-wave expansions
// (hydro/interaction/partial_waves.h), read by the array_layout study. Orders |n| <= max_order of
// the propagating mode and evanescent_modes evanescent modes; the flap's characteristics need
// (2 max_order + 1)(evanescent_modes + 1) incident fields per frequency in one BEM factorisation.

#include <string>

#include "base/options.h"

namespace flapfarm::studies {

struct InteractionConfig {
  // 8 and 10: the truncation of the 3- and 5-flap checks against the full BEM (within 1 %,
  // tests/validation/hydro/interaction/flap_array_test.cc).
  int max_order = 8;
  int evanescent_modes = 10;

  bool IsValid(std::string* error) const;
};
const OptionTable<InteractionConfig>& InteractionConfigOptionTable();

}  // namespace flapfarm::studies

#endif  // FLAPFARM_STUDIES_INTERACTION_CONFIG_H_
