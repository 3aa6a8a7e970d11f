#include "studies/study_config.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "base/check.h"
#include "base/error.h"
#include "hydro/bem/bem_solver.h"
#include "hydro/waves/climate_io.h"
#include "studies/config_loader.h"
#include "studies/device_model.h"
#include "studies/report.h"
#include "studies/separation_climates.h"

namespace flapfarm::studies {
namespace {

namespace fs = std::filesystem;

const std::vector<SectionSpec<StudyConfig>>& Sections() {
  static const std::vector<SectionSpec<StudyConfig>> sections = {
      MakeSection<StudyConfig, StudyInfo>("study", "what the study is and what it computes",
                                          &StudyConfig::study, &StudyInfoOptionTable),
      MakeSection<StudyConfig, hydro::Environment>("environment", "water and sea bed",
                                                   &StudyConfig::environment,
                                                   &hydro::EnvironmentOptionTable),
      MakeSection<StudyConfig, SiteConfig>("site", "wave climate and sea-state window",
                                           &StudyConfig::site, &SiteConfigOptionTable),
      MakeSection<StudyConfig, hydro::SpectrumOptions>(
          "spectrum", "how a sea state (Hs, Te) becomes a wave spectrum", &StudyConfig::spectrum,
          &hydro::SpectrumOptionTable),
      MakeSection<StudyConfig, hydro::FlapGeometry>("flap", "shape and mesh of each flap",
                                                    &StudyConfig::flap,
                                                    &hydro::FlapGeometryOptionTable),
      MakeSection<StudyConfig, PlatformConfig>(
          "platform",
          "which platform carries the flaps (kind), and the fixed platform box when "
          "device.include_platform; its length is the span between the hinges plus length_m",
          &StudyConfig::platform, &PlatformConfigOptionTable),
      MakeSection<StudyConfig, hydro::FloatingPlatformGeometry>(
          "floating_platform",
          "the moored floating platform when platform.kind = floating: pontoon, four buoyancy "
          "columns, ballast (dimensions ASSUMED, hydro/mesh/floating_platform.h)",
          &StudyConfig::floating_platform, &FloatingPlatformSectionOptionTable),
      MakeSection<StudyConfig, MeshFileConfig>(
          "flap_mesh", "a mesh file for each flap instead of the generated [flap] box",
          &StudyConfig::flap_mesh, &MeshFileConfigOptionTable),
      MakeSection<StudyConfig, MeshFileConfig>(
          "platform_mesh",
          "a mesh file for the platform instead of the generated [platform] box (used as it is "
          "at every separation)",
          &StudyConfig::platform_mesh, &MeshFileConfigOptionTable),
      MakeSection<StudyConfig, DeviceConfig>("device", "mass properties and drag of each flap",
                                             &StudyConfig::device, &DeviceConfigOptionTable),
      MakeSection<StudyConfig, hydro::BemOptions>("bem", "boundary element solver",
                                                  &StudyConfig::bem, &hydro::BemOptionTable),
      MakeSection<StudyConfig, SweepConfig>("sweep", "periods x headings x separations solved",
                                            &StudyConfig::sweep, &SweepConfigOptionTable),
      MakeSection<StudyConfig, hydro::PtoSettings>(
          "pto", "power take-off of every flap", &StudyConfig::pto, &hydro::PtoSettingsOptionTable),
      MakeSection<StudyConfig, hydro::DynamicsOptions>(
          "dynamics", "equation of motion and drag iteration", &StudyConfig::dynamics,
          &hydro::DynamicsOptionTable),
      MakeSection<StudyConfig, TorqueForcedConfig>(
          "torque_forced", "cases of a torque_forced study (seed section 3.1)",
          &StudyConfig::torque_forced, &TorqueForcedConfigOptionTable),
      MakeSection<StudyConfig, WaveForcedConfig>(
          "wave_forced", "regular waves of a wave_forced study", &StudyConfig::wave_forced,
          &WaveForcedConfigOptionTable),
      MakeSection<StudyConfig, HeadingSweepConfig>(
          "heading_sweep", "the wave and headings of a heading study", &StudyConfig::heading_sweep,
          &HeadingSweepConfigOptionTable),
      MakeSection<StudyConfig, AepConfig>("aep", "power matrices and AEP against separation",
                                          &StudyConfig::aep, &AepConfigOptionTable),
      MakeSection<StudyConfig, LoadsConfig>(
          "loads", "separations, design storm and load assumptions of a platform_mooring study",
          &StudyConfig::loads, &LoadsConfigOptionTable),
      MakeSection<StudyConfig, cost::PlatformOptions>(
          "platform_structure", "the platform's steel structure and its sizing criteria",
          &StudyConfig::platform_structure, &cost::PlatformOptionsOptionTable),
      MakeSection<StudyConfig, cost::Steel>("steel", "structural steel of the platform",
                                            &StudyConfig::steel, &cost::SteelOptionTable),
      MakeSection<StudyConfig, cost::MooringSpreadOptions>(
          "mooring_spread", "layout of the mooring lines", &StudyConfig::mooring_spread,
          &cost::MooringSpreadOptionsOptionTable),
      MakeSection<StudyConfig, cost::MooringLineProperties>(
          "mooring_line", "properties of every mooring line", &StudyConfig::mooring_line,
          &cost::MooringLinePropertiesOptionTable),
      MakeSection<StudyConfig, cost::MooringLoadOptions>(
          "mooring_load", "design code, storm duration and costs of the mooring",
          &StudyConfig::mooring_load, &cost::MooringLoadOptionsOptionTable),
      MakeSection<StudyConfig, OptimiseConfig>("optimise",
                                               "surrogate samples, weighting and fronts",
                                               &StudyConfig::optimise, &OptimiseConfigOptionTable),
      MakeSection<StudyConfig, opt::DesignSpaceOptions>(
          "design_space", "design variables and their bounds", &StudyConfig::design_space,
          &opt::DesignSpaceOptionTable),
      MakeSection<StudyConfig, opt::ObjectiveOptions>(
          "objectives", "how the objectives are evaluated", &StudyConfig::objectives,
          &opt::ObjectiveOptionTable),
      MakeSection<StudyConfig, hydro::RatedPowerOptions>(
          "rated_power", "the smooth cap of each flap's mean power in the AEP",
          &StudyConfig::rated_power, &hydro::RatedPowerOptionTable),
      MakeSection<StudyConfig, hydro::DirectionalSpreadingOptions>(
          "directional_spreading",
          "cos-2s spreading of each sea state of the irregular AEP (objectives.aep_method)",
          &StudyConfig::directional_spreading, &hydro::DirectionalSpreadingOptionTable),
      MakeSection<StudyConfig, opt::SurrogateOptions>("surrogate", "model of the BEM over d",
                                                      &StudyConfig::surrogate,
                                                      &opt::SurrogateOptionTable),
      MakeSection<StudyConfig, opt::GlobalOptions>("global", "NLopt global pass",
                                                   &StudyConfig::global, &opt::GlobalOptionTable),
      MakeNestedSection<StudyConfig, opt::GlobalOptions, opt::IpoptOptions>(
          "ipopt", "Ipopt's local solves and its derivative checker", &StudyConfig::global,
          &opt::GlobalOptions::ipopt, &opt::IpoptOptionTable),
      MakeSection<StudyConfig, opt::ParetoOptions>("pareto", "Pareto fronts", &StudyConfig::pareto,
                                                   &opt::ParetoOptionTable),
      MakeSection<StudyConfig, hydro::MotionLimits>(
          "motion_limits", "rotation and PTO torque limits", &StudyConfig::motion_limits,
          &hydro::MotionLimitsOptionTable),
      MakeSection<StudyConfig, cost::LcoeOptions>(
          "lcoe", "levelised cost of energy", &StudyConfig::lcoe, &cost::LcoeOptionsOptionTable),
      MakeSection<StudyConfig, OptimumSeparationConfig>(
          "optimum_separation",
          "site and synthetic climates, and BEM separations, of an optimum_separation study",
          &StudyConfig::optimum_separation, &OptimumSeparationConfigOptionTable),
      MakeSection<StudyConfig, DatabaseExportConfig>(
          "database_export",
          "database files the BEM phase writes for Capytaine, WEC-Sim (BEMIO) and WAMIT users",
          &StudyConfig::database_export, &DatabaseExportConfigOptionTable),
      MakeSection<StudyConfig, hydro::LayoutOptions>(
          "layout",
          "the units of an array (platforms or sea-bed flaps), where they stand, the lease",
          &StudyConfig::layout, &hydro::LayoutOptionTable),
      MakeSection<StudyConfig, InteractionConfig>(
          "interaction", "truncation of the interaction model's partial waves",
          &StudyConfig::interaction, &InteractionConfigOptionTable),
      MakeSection<StudyConfig, LayoutOptimiseConfig>(
          "layout_optimise",
          "layout optimisation of an array_layout study (Ipopt, exact gradients)",
          &StudyConfig::layout_optimise, &LayoutOptimiseConfigOptionTable),
  };
  return sections;
}

const SectionSpec<StudyConfig>* FindSection(const std::string& name) {
  for (const auto& s : Sections()) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

// The section a study kind reads; every name in SectionsUsedBy must be registered.
const SectionSpec<StudyConfig>& UsedSection(const std::string& name) {
  const SectionSpec<StudyConfig>* s = FindSection(name);
  FLAPFARM_CHECK_MSG(s != nullptr, name.c_str());
  return *s;
}

// The line of `section.key` in the file if the key is there, else the section header's line.
int LineOfKey(const toml::table& root, const std::string& dotted) {
  const auto dot = dotted.find('.');
  const std::string section = dotted.substr(0, dot);
  const toml::node* s = root.get(section);
  if (s == nullptr) return 0;
  if (dot != std::string::npos) {
    std::string key = dotted.substr(dot + 1);
    key = key.substr(0, key.find(':'));
    if (const toml::table* t = s->as_table()) {
      if (const toml::node* k = t->get(key)) return LineOf(*k);
    }
  }
  return LineOf(*s);
}

// Turns "site.window_hs_m: expected ..." into an InputError at the key's line.
[[noreturn]] void ThrowRuleBroken(const toml::table& root, const std::string& file,
                                  const std::string& error) {
  const auto colon = error.find(": ");
  const std::string key = colon == std::string::npos ? "" : error.substr(0, colon);
  const std::string what = colon == std::string::npos ? error : error.substr(colon + 2);
  throw InputError(file, LineOfKey(root, key), key, what);
}

// What an array_layout study cannot do yet, and the layout itself (BuildArrayLayout: overlapping
// footprints, minimum spacing, lease), refused here with the key and its line rather than at run
// time.
void CheckArrayLayoutStudy(const toml::table& root, const std::string& file,
                           const StudyConfig& config) {
  if (config.layout.mount == hydro::UnitMount::kFloatingPlatform) {
    ThrowRuleBroken(root, file,
                    "layout.mount: floating platforms are not solved by an array_layout study yet "
                    "(their six modes couple the flaps of a unit and are not in the interaction "
                    "model's bodies); use \"fixed_platform\" or \"sea_bed\"");
  }
  if (config.device.include_platform) {
    ThrowRuleBroken(root, file,
                    "device.include_platform: an array_layout study solves the flaps alone (the "
                    "fixed platform's hull is not a body of the interaction model yet); set false");
  }
  if (root.get("aep") != nullptr && root["aep"].as_table()->get("separations_m") != nullptr) {
    ThrowRuleBroken(root, file,
                    "aep.separations_m: not read by an array_layout study (the array is "
                    "[layout]); remove it");
  }
  if (!config.aep.irregular) {
    ThrowRuleBroken(root, file,
                    "aep.irregular: an array_layout study computes the irregular AEP; set true");
  }
  try {
    hydro::BuildArrayLayout(config.layout);
  } catch (const InputError& e) {
    throw InputError(file, LineOfKey(root, e.key()), e.key(), e.detail());
  }
}

// Every separation a study meshes, by the key that gives it (issue 16): each is built and checked
// as the run would (BuildDeviceModel runs the mesh checks), so a layout whose flaps overlap is
// refused here, with its key and line, and not after hours of BEM.
void CheckLayouts(const toml::table& root, const std::string& file,
                  const std::vector<std::string>& used, const StudyConfig& config) {
  if (std::find(used.begin(), used.end(), "flap") == used.end()) return;
  const std::vector<std::pair<std::string, std::vector<double>>> keys = {
      {"sweep.separations_m", config.sweep.separations_m},
      {"torque_forced.separations_m", config.torque_forced.separations_m},
      {"wave_forced.separations_m", config.wave_forced.separations_m},
      {"heading_sweep.separation_m", {config.heading_sweep.separation_m}},
      {"aep.separations_m", config.aep.separations_m},
      {"loads.separations_m", config.loads.separations_m},
      {"optimise.build_separations_m", config.optimise.build_separations_m},
      {"optimise.held_out_separations_m", config.optimise.held_out_separations_m},
      {"optimum_separation.build_separations_m", config.optimum_separation.build_separations_m},
      {"optimum_separation.held_out_separations_m",
       config.optimum_separation.held_out_separations_m},
      {"design_space.min_separation_m", {config.design_space.min_separation_m}},
  };
  // The pair's panel count from the flap's surface (faces, bottom and lid) over the panel size
  // squared, so an absurd panel size is refused before meshes are even generated.
  const hydro::FlapGeometry& f = config.flap;
  const double area = 2.0 * (2.0 * f.width_m * f.draft_m + 2.0 * f.thickness_m * f.draft_m +
                             2.0 * f.width_m * f.thickness_m);
  const double estimated = area / (f.panel_size_m * f.panel_size_m);
  long pair_unknowns = estimated < 1e12 ? static_cast<long>(estimated) : 1000000000000L;
  int pair_modes = 6;
  try {
    hydro::CheckBemMemory(
        pair_unknowns, pair_modes, 1,
        "the BEM problem of the flap pair (about " + std::to_string(pair_unknowns) + " panels)");
  } catch (const InputError& e) {
    const std::string key = "flap.panel_size_m";
    throw InputError(file, LineOfKey(root, key), key, e.detail());
  }
  pair_unknowns = 0;
  bool single_checked = false;
  std::vector<double> checked;
  for (const auto& [key, values] : keys) {
    const std::string section = key.substr(0, key.find('.'));
    if (std::find(used.begin(), used.end(), section) == used.end()) continue;
    try {
      if (!single_checked) BuildDeviceModel(config, 1, 0.0);
      single_checked = true;
      for (double d : values) {
        if (std::find(checked.begin(), checked.end(), d) != checked.end()) continue;
        const DeviceModel model = BuildDeviceModel(config, 2, d);
        checked.push_back(d);
        if (pair_unknowns == 0) {
          for (const hydro::Body& b : model.mesh.bodies) {
            pair_unknowns += static_cast<long>(b.panels.size() + b.lid_panels.size());
          }
          pair_modes = static_cast<int>(model.modes.size());
        }
      }
    } catch (const InputError& e) {
      throw InputError(file, LineOfKey(root, key), key,
                       "impossible geometry (flap.thickness_m = " +
                           FormatNumber(config.flap.thickness_m) + " m): " + e.detail());
    }
  }
  // The memory of one pair's BEM problem, before any allocation.
  try {
    if (pair_unknowns > 0) {
      hydro::CheckBemMemory(
          pair_unknowns, pair_modes, 1,
          "the BEM problem of the flap pair (" + std::to_string(pair_unknowns) + " panels)");
    }
  } catch (const InputError& e) {
    const std::string key = "flap.panel_size_m";
    throw InputError(file, LineOfKey(root, key), key, e.detail());
  }
}

// A mooring line must reach its anchor: stretched to its breaking load it is at least as long as
// the straight line from fairlead to anchor (issue 16: a 10 m line across a 320 m span ran).
void CheckMooringReach(const toml::table& root, const std::string& file,
                       const std::vector<std::string>& used, const StudyConfig& config) {
  if (std::find(used.begin(), used.end(), "mooring_line") == used.end() ||
      std::find(used.begin(), used.end(), "mooring_spread") == used.end()) {
    return;
  }
  const cost::MooringSpreadOptions& s = config.mooring_spread;
  const cost::MooringLineProperties& l = config.mooring_line;
  const double height = s.water_depth_m - s.fairlead_depth_m;
  const double reach = std::hypot(s.anchor_span_m, height);
  const double longest =
      l.unstretched_length_m * (1.0 + l.minimum_breaking_load_n / l.axial_stiffness_n);
  if (longest < reach) {
    const std::string key = "mooring_line.unstretched_length_m";
    throw InputError(
        file, LineOfKey(root, key), key,
        FormatNumber(l.unstretched_length_m) + " m cannot reach its anchor: the fairlead is " +
            FormatNumber(reach, 4) + " m from it (mooring_spread.anchor_span_m = " +
            FormatNumber(s.anchor_span_m) + " m across, the anchor " + FormatNumber(height, 4) +
            " m below the fairlead) and the line stretched to its breaking load is " +
            FormatNumber(longest, 4) + " m");
  }
}

// platform.kind = floating: platform_mooring and optimise studies read it; the floating platform at
// every separation of the study (loads.separations_m, or the optimiser's build and held-out ones)
// clear of its flaps, its fairleads on its columns, and a surge damping for
// the slow drift.
void CheckPlatformKind(const toml::table& root, const std::string& file,
                       const std::vector<std::string>& used, const StudyConfig& config) {
  if (std::find(used.begin(), used.end(), "platform") == used.end()) return;
  const bool floating = config.platform.kind == PlatformKind::kFloating;
  auto fail = [&](const std::string& key, const std::string& what) {
    throw InputError(file, LineOfKey(root, key), key, what);
  };
  // With kind = "fixed" a [floating_platform] section is not read (the report says so), so a
  // shipped floating study switches to the fixed case by one --set.
  if (!floating) return;
  const bool optimise = config.study.kind == StudyKind::kOptimise;
  if (config.study.kind != StudyKind::kPlatformMooring && !optimise) {
    fail("platform.kind",
         "\"floating\" is read by platform_mooring and optimise studies only; expected "
         "\"fixed\" for a study of kind '" +
             ToString(config.study.kind) + "'");
  }
  if (config.device.include_platform) {
    fail("device.include_platform",
         "the floating platform is always in the BEM; include_platform is the fixed box's switch "
         "(expected false with platform.kind = \"floating\")");
  }
  if (!config.flap_mesh.file.empty() || !config.platform_mesh.file.empty()) {
    fail(config.flap_mesh.file.empty() ? "platform_mesh.file" : "flap_mesh.file",
         "mesh files are not supported with platform.kind = \"floating\" (generated geometry "
         "only)");
  }
  if (!config.mooring_spread.fairlead_x_m.empty() || !config.mooring_spread.fairlead_y_m.empty()) {
    fail("mooring_spread.fairlead_x_m",
         "the floating platform's fairleads are on its four columns: leave fairlead_x_m and "
         "fairlead_y_m empty");
  }
  if (config.mooring_spread.fairlead_depth_m > config.floating_platform.column_draft_m) {
    fail("mooring_spread.fairlead_depth_m",
         "the fairleads are on the columns: expected <= floating_platform.column_draft_m = " +
             FormatNumber(config.floating_platform.column_draft_m) + " m, got " +
             FormatNumber(config.mooring_spread.fairlead_depth_m));
  }
  if (!(config.mooring_load.current_drag_area_m2 > 0.0)) {
    fail("mooring_load.current_drag_area_m2",
         "the floating platform's slow-drift surge needs a damping: give the surge drag area Cd A "
         "of platform and flaps (> 0), with its source");
  }
  std::vector<double> separations = config.loads.separations_m;
  std::string separations_key = "loads.separations_m";
  if (optimise) {
    separations = config.optimise.build_separations_m;
    separations.insert(separations.end(), config.optimise.held_out_separations_m.begin(),
                       config.optimise.held_out_separations_m.end());
    separations_key = "optimise.build_separations_m";
  }
  for (double d : separations) {
    hydro::FloatingPlatformGeometry g = config.floating_platform;
    g.separation_m = d;
    g.flap_count = 2;
    std::string error;
    if (!g.IsValidWith(config.flap, &error)) {
      fail(separations_key, "floating platform at d = " + FormatNumber(d) + " m: " + error);
    }
  }
}

// Shipped climates are the files of studies/sites/ other than its README and notices; a site is
// named by its file's stem.
std::vector<fs::path> ShippedClimates() {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(DataDirectory()) / "sites", ec)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && ext != ".md" && ext != ".txt") out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// A climate named in a study: a shipped site by its stem, or a path relative to the study file
// (anything with '/' or '.'). Errors name the study file, `line` and `key`.
std::string ResolveClimate(const std::string& climate, const std::string& study_file, int line,
                           const std::string& key) {
  const bool looks_like_path =
      climate.find('/') != std::string::npos || climate.find('.') != std::string::npos;
  if (looks_like_path) {
    const fs::path p = fs::path(study_file).parent_path() / climate;
    if (fs::is_regular_file(p)) return p.string();
    throw InputError(study_file, line, key, "no climate file " + p.string());
  }
  std::string available;
  for (const fs::path& p : ShippedClimates()) {
    if (p.stem().string() == climate) return p.string();
    available += (available.empty() ? "" : ", ") + p.stem().string();
  }
  throw InputError(study_file, line, key,
                   "no shipped site '" + climate + "' in " + DataDirectory() +
                       "/sites; shipped sites: " + available);
}

std::string ResolveClimatePath(const StudyConfig& config, const toml::table& root) {
  return ResolveClimate(config.site.climate, config.file, LineOfKey(root, "site.climate"),
                        "site.climate");
}

// Resolves optimum_separation.site_climates, pointing an error at the list element's own line.
void ResolveSiteClimates(const toml::table& root, StudyConfig* config) {
  const std::string key = "optimum_separation.site_climates";
  const toml::array* array = nullptr;
  if (const toml::table* t = root["optimum_separation"].as_table()) {
    if (const toml::node* n = t->get("site_climates")) array = n->as_array();
  }
  config->site_climate_paths.clear();
  config->site_climate_lines.clear();
  const std::vector<std::string>& names = config->optimum_separation.site_climates;
  for (size_t k = 0; k < names.size(); ++k) {
    int line = 0;
    if (array != nullptr && k < array->size()) line = LineOf(*array->get(k));
    if (line <= 0) line = LineOfKey(root, key);
    config->site_climate_paths.push_back(ResolveClimate(names[k], config->file, line, key));
    config->site_climate_lines.push_back(line);
  }
}

// Imports and checks [flap_mesh] and [platform_mesh] files (paths relative to the study file).
// A missing file is an error at the key's line; a bad mesh an error naming the mesh file.
void ImportStudyMeshes(const toml::table& root, StudyConfig* config) {
  struct Item {
    const MeshFileConfig* mesh;
    const char* key;
    hydro::Body* body;
    std::string* path;
    double sea_bed_depth_m;
  };
  const Item items[2] = {
      {&config->flap_mesh, "flap_mesh.file", &config->flap_body, &config->flap_mesh_path, 0.0},
      {&config->platform_mesh, "platform_mesh.file", &config->platform_body,
       &config->platform_mesh_path, config->environment.depth_m}};
  for (const Item& item : items) {
    if (item.mesh->file.empty()) continue;
    const fs::path p = fs::path(config->file).parent_path() / item.mesh->file;
    if (!fs::is_regular_file(p)) {
      throw InputError(config->file, LineOfKey(root, item.key), item.key,
                       "no mesh file " + p.string());
    }
    hydro::MeshFormat format;
    if (!hydro::MeshFormatFromPath(p.string(), &format)) {
      throw InputError(config->file, LineOfKey(root, item.key), item.key,
                       "unknown mesh format of " + p.string() +
                           "; expected .gdf (WAMIT), .dat (NEMOH), .stl or .txt (panel list)");
    }
    *item.path = p.string();
    *item.body = hydro::ImportBody(p.string(), item.mesh->ImportOptions(item.sea_bed_depth_m));
  }
}

}  // namespace

std::string ToString(StudyKind kind) {
  switch (kind) {
    case StudyKind::kResource:
      return "resource";
    case StudyKind::kBem:
      return "bem";
    case StudyKind::kTorqueForced:
      return "torque_forced";
    case StudyKind::kWaveForced:
      return "wave_forced";
    case StudyKind::kHeading:
      return "heading";
    case StudyKind::kAepSeparation:
      return "aep_separation";
    case StudyKind::kPlatformMooring:
      return "platform_mooring";
    case StudyKind::kOptimise:
      return "optimise";
    case StudyKind::kOptimumSeparation:
      return "optimum_separation";
    case StudyKind::kArrayLayout:
      return "array_layout";
  }
  return "?";
}

bool FromString(const std::string& name, StudyKind* kind) {
  for (StudyKind k : AllStudyKinds()) {
    if (ToString(k) == name) {
      *kind = k;
      return true;
    }
  }
  return false;
}

std::vector<StudyKind> AllStudyKinds() {
  return {StudyKind::kResource,        StudyKind::kBem,      StudyKind::kTorqueForced,
          StudyKind::kWaveForced,      StudyKind::kHeading,  StudyKind::kAepSeparation,
          StudyKind::kPlatformMooring, StudyKind::kOptimise, StudyKind::kOptimumSeparation,
          StudyKind::kArrayLayout};
}

bool StudyInfo::IsValid(std::string* error) const {
  if (!CheckOptionBounds(StudyInfoOptionTable(), *this, "study", error)) return false;
  // The name is a folder under out/: it must not climb out of it or name another place.
  if (name.find_first_of("/\\") != std::string::npos || name.find("..") != std::string::npos ||
      name == "." || name.find('\0') != std::string::npos) {
    *error = "study.name: \"" + name +
             "\" names the output folder out/<name> and must be a plain folder name, without "
             "'/', '\\' or '..'";
    return false;
  }
  return true;
}

const OptionTable<StudyInfo>& StudyInfoOptionTable() {
  static const OptionTable<StudyInfo> table = {
      StringOption<StudyInfo>("name", "study name; the default output folder is out/<name>",
                              &StudyInfo::name, /*allow_empty=*/false),
      EnumOption<StudyInfo, StudyKind>("kind", "what the study computes", &StudyInfo::kind,
                                       AllStudyKinds()),
      StringOption<StudyInfo>("description", "free text copied into the report",
                              &StudyInfo::description),
  };
  return table;
}

std::vector<std::string> SectionsUsedBy(StudyKind kind) {
  switch (kind) {
    case StudyKind::kResource:
      return {"study", "environment", "site", "spectrum"};
    case StudyKind::kBem:
      return {"study",         "environment", "flap", "platform", "flap_mesh",
              "platform_mesh", "device",      "bem",  "sweep",    "database_export"};
    case StudyKind::kTorqueForced:
      return {"study",  "environment", "flap", "platform", "flap_mesh",     "platform_mesh",
              "device", "bem",         "pto",  "dynamics", "torque_forced", "database_export"};
    case StudyKind::kWaveForced:
      return {"study",  "environment", "flap", "platform", "flap_mesh",   "platform_mesh",
              "device", "bem",         "pto",  "dynamics", "wave_forced", "database_export"};
    case StudyKind::kHeading:
      return {"study",  "environment", "flap", "platform", "flap_mesh",     "platform_mesh",
              "device", "bem",         "pto",  "dynamics", "heading_sweep", "database_export"};
    case StudyKind::kAepSeparation:
      return {"study",    "environment", "site",          "spectrum",       "flap",
              "platform", "flap_mesh",   "platform_mesh", "device",         "bem",
              "pto",      "dynamics",    "aep",           "database_export"};
    case StudyKind::kPlatformMooring:
      return {"study",
              "environment",
              "site",
              "spectrum",
              "flap",
              "platform",
              "floating_platform",
              "flap_mesh",
              "platform_mesh",
              "device",
              "bem",
              "pto",
              "dynamics",
              "loads",
              "objectives",
              "surrogate",
              "platform_structure",
              "steel",
              "mooring_spread",
              "mooring_line",
              "mooring_load",
              "database_export"};
    case StudyKind::kOptimise:
      return {"study",
              "environment",
              "site",
              "flap",
              "platform",
              "floating_platform",
              "flap_mesh",
              "platform_mesh",
              "device",
              "bem",
              "pto",
              "dynamics",
              "loads",
              "optimise",
              "design_space",
              "objectives",
              "rated_power",
              "directional_spreading",
              "surrogate",
              "global",
              "ipopt",
              "pareto",
              "motion_limits",
              "platform_structure",
              "steel",
              "lcoe",
              "spectrum",
              "mooring_spread",
              "mooring_line",
              "mooring_load",
              "database_export"};
    case StudyKind::kOptimumSeparation:
      return {"study",         "environment", "flap",         "platform", "flap_mesh",
              "platform_mesh", "device",      "bem",          "dynamics", "optimum_separation",
              "design_space",  "objectives",  "rated_power",  "spectrum", "surrogate",
              "global",        "ipopt",       "motion_limits"};
    case StudyKind::kArrayLayout:
      return {
          "study", "environment", "site", "spectrum", "flap",        "device",          "bem",
          "pto",   "dynamics",    "aep",  "layout",   "interaction", "layout_optimise", "ipopt"};
  }
  return {"study"};
}

std::vector<std::string> StudyConfig::DatabaseExportFormats() const {
  std::vector<std::string> formats = database_export.formats;
  if (study.kind == StudyKind::kBem &&
      std::find(formats.begin(), formats.end(), "flapfarm") == formats.end()) {
    formats.insert(formats.begin(), "flapfarm");
  }
  return formats;
}

int StudyConfig::LineOfKey(const std::string& dotted) const {
  if (auto it = key_lines.find(dotted); it != key_lines.end()) return it->second;
  const std::string section = dotted.substr(0, dotted.find('.'));
  if (auto it = key_lines.find(section); it != key_lines.end()) return it->second;
  return 0;
}

std::string DataDirectory() {
  if (const char* env = std::getenv("FLAPFARM_DATA_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return FLAPFARM_DATA_DIR;
}

StudyConfig LoadStudy(const std::string& path) { return LoadStudy(path, {}); }

namespace {

// Inserts "section.key=value" into root, replacing what the file said.
void ApplyOverride(const std::string& text, toml::table* root) {
  const auto eq = text.find('=');
  const auto dot = text.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq) {
    throw InputError("--set", 0, text, "expected section.key=value, e.g. flap.panel_size_m=2.0");
  }
  const std::string section = text.substr(0, dot);
  const std::string key = text.substr(dot + 1, eq - dot - 1);
  toml::table parsed;
  const std::string value = text.substr(eq + 1);
  try {
    parsed = toml::parse("value = " + value);
  } catch (const toml::parse_error& e) {
    // A bare word is a string: `--set site.climate="x"` reaches us as site.climate=x once the
    // shell has removed the quotes. Anything else that is not TOML is an error.
    const bool bare_word =
        !value.empty() && value.find_first_not_of(
                              "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                              "0123456789_-./") == std::string::npos;
    if (!bare_word) {
      throw InputError("--set", 0, section + "." + key,
                       "value is not valid TOML: " + std::string(e.description()));
    }
    parsed = toml::table{};
    parsed.insert("value", value);
  }
  if (!root->contains(section)) root->insert(section, toml::table{});
  toml::table* t = (*root)[section].as_table();
  if (t == nullptr) throw InputError("--set", 0, section, "is not a [section]");
  t->insert_or_assign(key, *parsed.get("value"));
}

}  // namespace

StudyConfig LoadStudy(const std::string& path, const std::vector<std::string>& overrides) {
  if (!fs::exists(path)) throw InputError(path, 0, "", "study file not found");
  if (!fs::is_regular_file(path)) throw InputError(path, 0, "", "not a regular file");
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path, static_cast<int>(e.source().begin.line), "",
                     "TOML syntax: " + std::string(e.description()));
  }
  for (const std::string& o : overrides) ApplyOverride(o, &root);
  StudyConfig config;
  config.file = path;

  // Every top-level entry must be a known section given as a table.
  std::string valid_sections;
  for (const auto& s : Sections()) valid_sections += (valid_sections.empty() ? "" : ", ") + s.name;
  for (const auto& [key, node] : root) {
    const std::string name(key.str());
    if (FindSection(name) == nullptr) {
      throw InputError(path, LineOf(node), name,
                       "unknown section; valid sections: " + valid_sections);
    }
    if (!node.is_table()) {
      throw InputError(path, LineOf(node), name, "expected a [" + name + "] table");
    }
  }
  const toml::table* study = root["study"].as_table();
  if (study == nullptr) {
    throw InputError(path, 1, "study", "missing [study] section (with at least kind = ...)");
  }
  if (study->get("kind") == nullptr) {
    std::string kinds;
    for (StudyKind k : AllStudyKinds()) kinds += (kinds.empty() ? "" : ", ") + ToString(k);
    throw InputError(path, LineOf(*study), "study.kind", "missing; expected one of: " + kinds);
  }
  FindSection("study")->apply(*study, path, &config);

  const std::vector<std::string> used = SectionsUsedBy(config.study.kind);
  for (const auto& [key, node] : root) {
    const std::string name(key.str());
    bool is_used = false;
    for (const std::string& u : used) is_used = is_used || u == name;
    if (!is_used) {
      std::string list;
      for (const std::string& u : used) list += (list.empty() ? "" : ", ") + u;
      throw InputError(path, LineOf(node), name,
                       "section not used by a study of kind '" + ToString(config.study.kind) +
                           "' (it reads: " + list + ")");
    }
    if (name != "study") UsedSection(name).apply(*node.as_table(), path, &config);
  }

  // The layout's footprint checks use the flap of [flap] (its keys are not repeated in [layout]).
  config.layout.flap_width_m = config.flap.width_m;
  config.layout.flap_thickness_m = config.flap.thickness_m;
  std::string error;
  for (const std::string& name : used) {
    if (!UsedSection(name).validate(config, &error)) {
      // Messages that do not start with "section." get it, so the key's line can be found.
      if (error.rfind(name + ".", 0) != 0 && error.find(": ") != std::string::npos &&
          error.find('.') > error.find(": ")) {
        error = name + "." + error;
      }
      ThrowRuleBroken(root, path, error);
    }
  }
  if (std::find(used.begin(), used.end(), "site") != used.end()) {
    config.climate_path = ResolveClimatePath(config, root);
    // Read now, so `flapfarm validate` rejects a broken climate file as `run` would.
    hydro::ReadClimateFile(config.climate_path);
  }
  if (std::find(used.begin(), used.end(), "flap_mesh") != used.end()) {
    ImportStudyMeshes(root, &config);
  }
  CheckMooringReach(root, path, used, config);
  CheckPlatformKind(root, path, used, config);
  CheckLayouts(root, path, used, config);
  if (config.study.kind == StudyKind::kArrayLayout) CheckArrayLayoutStudy(root, path, config);
  for (const auto& [section, node] : root) {
    const std::string name(section.str());
    config.key_lines[name] = LineOf(node);
    for (const auto& [key, value] : *node.as_table()) {
      config.key_lines[name + "." + std::string(key.str())] = LineOf(value);
    }
  }
  if (config.study.kind == StudyKind::kOptimumSeparation) {
    if (!CheckOptimumSeparationRanges(config.optimum_separation, config.design_space, &error)) {
      ThrowRuleBroken(root, path, error);
    }
    ResolveSiteClimates(root, &config);
    BuildSeparationClimates(config);  // throws for a climate whose lambda_e cannot be computed
  }
  return config;
}

std::string DescribeAllOptions() {
  std::ostringstream out;
  out << "Study files are TOML. Each [section] holds the keys below; a key's unit is part of its "
         "name.\n";
  for (const auto& s : Sections()) {
    out << "\n[" << s.name << "]  " << s.meaning << "\n";
    for (const DescribedOption& d : s.describe()) {
      out << "  " << d.info.key << " = " << d.default_text << "\n";
      out << "      " << d.info.meaning;
      if (!d.info.unit.empty() && d.info.unit != "-") out << " [" << d.info.unit << "]";
      out << "; " << d.info.Expectation() << "\n";
    }
  }
  out << "\nSections read by each kind of study:\n";
  for (StudyKind k : AllStudyKinds()) {
    out << "  " << ToString(k) << ":";
    for (const std::string& s : SectionsUsedBy(k)) out << " [" << s << "]";
    out << "\n";
  }
  return out.str();
}

std::string ResolvedConfigToml(const StudyConfig& config) {
  std::ostringstream out;
  out << "# Resolved from " << config.file << ": every key, defaults filled in.\n";
  for (const std::string& name : SectionsUsedBy(config.study.kind)) {
    out << "\n[" << name << "]\n";
    for (const auto& [key, value] : UsedSection(name).resolved(config)) {
      out << key << " = " << value << "\n";
    }
  }
  return out.str();
}

std::vector<std::string> NonDefaultOptionLines(const StudyConfig& config) {
  std::vector<std::string> out;
  for (const std::string& name : SectionsUsedBy(config.study.kind)) {
    for (const std::string& line : UsedSection(name).non_default(config)) {
      out.push_back(name + "." + line);
    }
  }
  return out;
}

}  // namespace flapfarm::studies
