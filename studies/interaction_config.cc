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

const OptionTable<LayoutOptimiseConfig>& LayoutOptimiseConfigOptionTable() {
  using C = LayoutOptimiseConfig;
  static const OptionTable<C> table = {
      IntOption<C>("starts", "-", "starting layouts of the optimisation (0: none)", &C::starts, 0,
                   20),
      DoubleOption<C>("stagger_step_m", "m", "along-wave shift of alternate units per start",
                      &C::stagger_step_m, 0.0, 10000.0),
      DoubleOption<C>("pto_min_n_m_s_rad", "N m s/rad", "lower bound of the PTO damping",
                      &C::pto_min_n_m_s_rad, 1.0, 1e12),
      DoubleOption<C>("pto_max_n_m_s_rad", "N m s/rad", "upper bound of the PTO damping",
                      &C::pto_max_n_m_s_rad, 1.0, 1e12),
  };
  return table;
}

bool LayoutOptimiseConfig::IsValid(std::string* error) const {
  if (!CheckOptionBounds(LayoutOptimiseConfigOptionTable(), *this, "layout_optimise", error)) {
    return false;
  }
  if (!(pto_min_n_m_s_rad < pto_max_n_m_s_rad)) {
    *error = "layout_optimise.pto_max_n_m_s_rad: must exceed pto_min_n_m_s_rad";
    return false;
  }
  return true;
}

}  // namespace flapfarm::studies
