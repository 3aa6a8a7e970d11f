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

// [layout_optimise]: the array_layout study's layout optimisation (opt/layout_problem.h): Ipopt
// ([ipopt]) over the units' positions and one PTO damping for every flap, from `starts` starting
// layouts: the [layout] one, then start k with unit u moved along the waves by
// (-1)^u k stagger_step_m (clipped to the lease's bounding box). starts = 0: no optimisation.
struct LayoutOptimiseConfig {
  int starts = 0;
  double stagger_step_m = 40.0;      // [m]
  double pto_min_n_m_s_rad = 1.0e6;  // [N m s/rad]
  double pto_max_n_m_s_rad = 5.0e7;  // [N m s/rad]
  bool IsValid(std::string* error) const;
};
const OptionTable<LayoutOptimiseConfig>& LayoutOptimiseConfigOptionTable();

}  // namespace flapfarm::studies

#endif  // FLAPFARM_STUDIES_INTERACTION_CONFIG_H_
