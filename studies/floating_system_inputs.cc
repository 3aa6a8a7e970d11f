#include "studies/floating_system_inputs.h"

#include <cmath>

#include "base/error.h"
#include "hydro/waves/climate.h"
#include "hydro/waves/climate_io.h"
#include "studies/design_problem_inputs.h"
#include "studies/device_model.h"
#include "studies/report.h"

namespace flapfarm::studies {

std::vector<double> FloatingOmegas(const LoadsConfig& lc) {
  std::vector<double> omegas;
  const double w0 = 2 * M_PI / lc.period_max_s, w1 = 2 * M_PI / lc.period_min_s;
  for (int k = 0; k < lc.frequencies; ++k) {
    omegas.push_back(w0 + (w1 - w0) * k / (lc.frequencies - 1));
  }
  return omegas;
}

std::vector<opt::SeaStateBin> FloatingClimateBins(const StudyConfig& config) {
  const hydro::OccurrenceTable table =
      hydro::MarginalOverDirection(hydro::ReadClimateFile(config.climate_path));
  std::vector<opt::SeaStateBin> bins;
  for (int i = 0; i < table.HsCount(); ++i) {
    for (int j = 0; j < table.TeCount(); ++j) {
      const double p = table.At(0, i, j);
      if (p > 0.0) bins.push_back({table.hs.centres[i], table.te.centres[j], p});
    }
  }
  return bins;
}

opt::FloatingSystemLoadsInputs FloatingSystemInputs(const StudyConfig& config, double d,
                                                    const std::vector<opt::SeaStateBin>& bins,
                                                    const std::string& key) {
  const LoadsConfig& lc = config.loads;
  const opt::ObjectiveOptions& objectives = config.objectives;
  opt::FloatingSystemLoadsInputs in;
  in.geometry = config.floating_platform;
  in.geometry.separation_m = d;
  in.geometry.flap_count = 2;
  std::string error;
  if (!in.geometry.IsValidWith(config.flap, &error)) {
    throw InputError(config.file, config.LineOfKey(key), key,
                     "floating platform at d = " + FormatNumber(d) + " m: " + error);
  }
  // Flap properties as every other study builds them (the restoring is replaced by the
  // statics' hinge diagonal inside the bridge).
  in.flap_geometry = config.flap;
  in.array = BuildFlapArray(config, BuildDeviceModel(config, 2, d));
  const DeviceConfig& dev = config.device;
  in.flap_mass.mass_kg = dev.flap_mass_kg;
  in.flap_mass.centre_of_gravity_m = Eigen::Vector3d(0.0, 0.0, -dev.flap_cg_depth_m);
  // Roll and yaw inertia of the flap are not in [device]: a uniform box of the flap's wetted
  // height, width and thickness (ASSUMED; they only move the sway, roll and yaw modes, which
  // head seas do not excite).
  const hydro::FlapGeometry& f = config.flap;
  in.flap_mass.inertia_about_cg_kg_m2.diagonal()
      << dev.flap_mass_kg * (f.width_m * f.width_m + f.draft_m * f.draft_m) / 12.0,
      dev.flap_inertia_about_cg_kg_m2,
      dev.flap_mass_kg * (f.width_m * f.width_m + f.thickness_m * f.thickness_m) / 12.0;
  in.environment = config.environment;
  in.spectrum = config.spectrum;
  in.dynamics = config.dynamics;
  in.climate = bins;
  in.storm_hs_m = objectives.storm_hs_m;
  in.storm_te_s = objectives.storm_te_s;
  in.spread = config.mooring_spread;
  in.line = config.mooring_line;
  in.mooring.load = config.mooring_load;
  in.structure.steel = config.steel;
  in.pontoon_drag_coefficient = lc.pontoon_drag_coefficient;
  in.chain_target_utilisation = lc.chain_target_utilisation;
  return in;
}

}  // namespace flapfarm::studies
