#ifndef FLAPFARM_STUDIES_FLOATING_SYSTEM_INPUTS_H_
#define FLAPFARM_STUDIES_FLOATING_SYSTEM_INPUTS_H_

// The floating system's inputs as every floating study builds them from its config (issue 12):
// the BEM grid of [loads] (uniform in omega), the whole climate's (Hs, Te) bins, and the bridge's
// inputs (opt::FloatingSystemLoadsInputs) at one separation. One place, so platform_mooring and
// the optimiser's floating problem evaluate the same system.

#include <string>
#include <vector>

#include "opt/floating_sea_response.h"
#include "opt/floating_system_loads.h"
#include "studies/study_config.h"

namespace flapfarm::studies {

// loads.frequencies omegas, uniform between 2 pi / loads.period_max_s and 2 pi / period_min_s.
std::vector<double> FloatingOmegas(const LoadsConfig& loads);

// Every (Hs, Te) bin with occurrence of the site's climate file (the direction marginal).
std::vector<opt::SeaStateBin> FloatingClimateBins(const StudyConfig& config);

// The bridge's inputs at separation d (two flaps). Throws InputError at `key` when the floating
// platform cannot carry the flaps at d.
opt::FloatingSystemLoadsInputs FloatingSystemInputs(const StudyConfig& config, double d,
                                                    const std::vector<opt::SeaStateBin>& bins,
                                                    const std::string& key);

}  // namespace flapfarm::studies

#endif  // FLAPFARM_STUDIES_FLOATING_SYSTEM_INPUTS_H_
