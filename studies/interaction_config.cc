#include "studies/interaction_config.h"

namespace flapfarm::studies {

const OptionTable<InteractionConfig>& InteractionConfigOptionTable() {
  using C = InteractionConfig;
  static const OptionTable<C> table = {
      IntOption<C>("max_order", "-", "largest angular order |n| of the partial waves",
                   &C::max_order, 1, 40),
      IntOption<C>("evanescent_modes", "-", "evanescent modes of the partial waves (finite depth)",
                   &C::evanescent_modes, 0, 40),
  };
  return table;
}

bool InteractionConfig::IsValid(std::string* error) const {
  return CheckOptionBounds(InteractionConfigOptionTable(), *this, "interaction", error);
}

}  // namespace flapfarm::studies
