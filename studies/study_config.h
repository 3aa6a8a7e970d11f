#ifndef FLAPFARM_STUDIES_STUDY_CONFIG_H_
#define FLAPFARM_STUDIES_STUDY_CONFIG_H_

// The schema of a study file: which [sections] exist, which keys each holds (through the option
// tables of the structs they fill), and which sections each kind of study reads. LoadStudy is the
// only entry point: it reads, checks and resolves a study before any work starts.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "base/options.h"
#include "cost/lcoe.h"
#include "cost/material.h"
#include "cost/mooring_load.h"
#include "cost/mooring_system.h"
#include "cost/platform.h"
#include "hydro/bem/bem_solver.h"
#include "hydro/dynamics/dynamics_options.h"
#include "hydro/dynamics/motion_constraints.h"
#include "hydro/dynamics/pto_settings.h"
#include "hydro/dynamics/rated_power.h"
#include "hydro/mesh/array_layout.h"
#include "hydro/mesh/mesh_generators.h"
#include "hydro/waves/directional_spreading.h"
#include "hydro/waves/environment.h"
#include "hydro/waves/spectrum.h"
#include "opt/design_space.h"
#include "opt/ipopt_driver.h"
#include "opt/nlopt_driver.h"
#include "opt/objectives.h"
#include "opt/pareto.h"
#include "opt/surrogate.h"
#include "studies/database_export.h"
#include "studies/device_config.h"
#include "studies/interaction_config.h"
#include "studies/loads_config.h"
#include "studies/mesh_file_config.h"
#include "studies/optimise_config.h"
#include "studies/optimum_separation_config.h"
#include "studies/platform_config.h"
#include "studies/seed_config.h"
#include "studies/site_config.h"
#include "studies/sweep_config.h"

namespace flapfarm::studies {

enum class StudyKind {
  kResource,
  kBem,
  kTorqueForced,
  kWaveForced,
  kHeading,
  kAepSeparation,
  kPlatformMooring,
  kOptimise,
  kOptimumSeparation,
  kArrayLayout
};
std::string ToString(StudyKind kind);
bool FromString(const std::string& name, StudyKind* kind);
std::vector<StudyKind> AllStudyKinds();

// [study]: what the study is and what it computes.
struct StudyInfo {
  std::string name = "study";  // names the default output folder out/<name>
  StudyKind kind = StudyKind::kResource;
  std::string description;

  bool IsValid(std::string* error) const;
};
const OptionTable<StudyInfo>& StudyInfoOptionTable();

struct StudyConfig {
  std::string file;  // the study file as given
  StudyInfo study;
  hydro::Environment environment;
  SiteConfig site;
  hydro::SpectrumOptions spectrum;
  hydro::FlapGeometry flap;
  PlatformConfig platform;                            // [platform]: kind and the fixed box
  hydro::FloatingPlatformGeometry floating_platform;  // when platform.kind = floating
  MeshFileConfig flap_mesh;
  MeshFileConfig platform_mesh;
  DeviceConfig device;
  hydro::BemOptions bem;
  SweepConfig sweep;
  hydro::PtoSettings pto;
  hydro::DynamicsOptions dynamics;
  TorqueForcedConfig torque_forced;
  WaveForcedConfig wave_forced;
  HeadingSweepConfig heading_sweep;
  AepConfig aep;
  LoadsConfig loads;
  cost::PlatformOptions platform_structure;
  cost::Steel steel;
  cost::MooringSpreadOptions mooring_spread;
  cost::MooringLineProperties mooring_line;
  cost::MooringLoadOptions mooring_load;
  OptimiseConfig optimise;
  opt::DesignSpaceOptions design_space;
  opt::ObjectiveOptions objectives;
  hydro::RatedPowerOptions rated_power;
  hydro::DirectionalSpreadingOptions directional_spreading;
  opt::SurrogateOptions surrogate;
  opt::GlobalOptions global;
  opt::ParetoOptions pareto;
  hydro::MotionLimits motion_limits;
  cost::LcoeOptions lcoe;
  OptimumSeparationConfig optimum_separation;
  DatabaseExportConfig database_export;
  hydro::LayoutOptions layout;    // [layout]: the array of an array_layout study
  InteractionConfig interaction;  // [interaction]: partial-wave truncation
  LayoutOptimiseConfig layout_optimise;
  std::string climate_path;  // resolved path of site.climate
  // The bodies of flap_mesh.file and platform_mesh.file, imported and checked by LoadStudy
  // (empty names and no panels when the generated bodies are used).
  hydro::Body flap_body, platform_body;
  std::string flap_mesh_path, platform_mesh_path;  // resolved paths, "" when not given
  // Resolved paths of optimum_separation.site_climates, and the line of each element in the
  // study file (0 when it came from --set).
  std::vector<std::string> site_climate_paths;
  std::vector<int> site_climate_lines;
  // The line of every "section.key" and "section" given in the study file, for errors found
  // after loading (0 for keys given by --set).
  std::map<std::string, int> key_lines;
  // The line of `dotted` ("section.key"), else of its section, else 0.
  int LineOfKey(const std::string& dotted) const;
  // Set by the caller, not read from the study file: where finished BEM blocks are kept so an
  // interrupted run resumes without recomputing them ("" disables the cache).
  std::string bem_cache_directory;
  // Set by the caller: where the BEM phase writes the database files of [database_export]
  // (RunStudy: <run folder>/databases); "" writes none.
  std::string database_export_directory;
  // The formats the BEM phase writes: database_export.formats, plus flapfarm for a bem study.
  std::vector<std::string> DatabaseExportFormats() const;
};

// Reads, checks and resolves the study at `path`. Throws InputError naming the file, the line, the
// key and what was expected for: a missing or unreadable file, TOML syntax, an unknown section or
// key (listing the valid ones), a section the study's kind does not use, a wrong type, a value out
// of bounds, a cross-field rule, or a referenced file that does not exist.
StudyConfig LoadStudy(const std::string& path);
// The same with overrides "section.key=value" (TOML value syntax: 2.0, [1.0, 2.0], "text", true)
// applied on top of the file, as `flapfarm run --set` gives them; a malformed override is an
// InputError naming it.
StudyConfig LoadStudy(const std::string& path, const std::vector<std::string>& overrides);

// The sections a kind of study reads, in file order.
std::vector<std::string> SectionsUsedBy(StudyKind kind);

// Every section and key with meaning, unit, default and bounds: the text of `flapfarm options`.
std::string DescribeAllOptions();

// The config with defaults filled in, as a TOML document (the run's resolved_config.toml).
std::string ResolvedConfigToml(const StudyConfig& config);

// "section.key = value" for every option that differs from its default.
std::vector<std::string> NonDefaultOptionLines(const StudyConfig& config);

// The folder holding shipped data (sites/): $FLAPFARM_DATA_DIR if set, else the source tree's
// studies/ folder this build came from.
std::string DataDirectory();

}  // namespace flapfarm::studies

#endif  // FLAPFARM_STUDIES_STUDY_CONFIG_H_
