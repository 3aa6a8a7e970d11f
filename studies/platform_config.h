#ifndef FLAPFARM_STUDIES_PLATFORM_CONFIG_H_
#define FLAPFARM_STUDIES_PLATFORM_CONFIG_H_

// [platform] and [floating_platform]: which platform carries the flaps (issue 12).
//   kind = "fixed": the seed's case, the platform held still; [platform]'s other keys are the
//     fixed box that diffracts when device.include_platform (hydro::PlatformGeometry).
//   kind = "floating": the moored floating platform (hydro/mesh/floating_platform.h), its
//     dimensions in [floating_platform]; read by platform_mooring and optimise studies (the
//     optimiser's floating problem: opt/floating_design_problem.h).
// The floating geometry's separation and flap count are not keys: they come from the study
// (loads.separations_m, two flaps), so they are not in [floating_platform]'s table.

#include <string>

#include "base/options.h"
#include "hydro/mesh/floating_platform.h"
#include "hydro/mesh/mesh_generators.h"

namespace flapfarm::studies {

enum class PlatformKind { kFixed, kFloating };
std::string ToString(PlatformKind kind);  // "fixed", "floating"
bool FromString(const std::string& name, PlatformKind* kind);

struct PlatformConfig : hydro::PlatformGeometry {
  PlatformKind kind = PlatformKind::kFixed;

  bool IsValid(std::string* error) const;  // the fixed box's rules (checked whatever the kind)
};
const OptionTable<PlatformConfig>& PlatformConfigOptionTable();

// The keys of [floating_platform]: hydro::FloatingPlatformGeometryOptionTable without
// separation_m and flap_count.
const OptionTable<hydro::FloatingPlatformGeometry>& FloatingPlatformSectionOptionTable();

}  // namespace flapfarm::studies

#endif  // FLAPFARM_STUDIES_PLATFORM_CONFIG_H_
