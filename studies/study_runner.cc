#include "studies/study_runner.h"

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "base/block_runner.h"
#include "base/error.h"
#include "base/version.h"
#include "studies/array_layout_study.h"
#include "studies/bem_study.h"
#include "studies/optimise_study.h"
#include "studies/optimum_separation_study.h"
#include "studies/output_folder.h"
#include "studies/platform_mooring_study.h"
#include "studies/plausibility.h"
#include "studies/resource_study.h"
#include "studies/seed_studies.h"

namespace flapfarm::studies {
namespace {

namespace fs = std::filesystem;

void AddProvenance(const StudyConfig& config, Report* report) {
  report->study_name = config.study.name;
  report->study_kind = ToString(config.study.kind);
  report->description = config.study.description;
  report->provenance.insert(report->provenance.begin(),
                            {"study file: " + fs::absolute(config.file).string(),
                             "flapfarm " + Version() + " (source " + SourceRevision() + ")"});
  report->non_default_options = NonDefaultOptionLines(config);
}

}  // namespace

std::string RunSummary::BriefReport() const {
  return "report: " + report_path + " (" + FormatNumber(wall_time_s, 3) + " s)";
}

Report BuildStudyReport(const StudyConfig& config, const ProgressCallback& progress) {
  Report report;
  switch (config.study.kind) {
    case StudyKind::kResource:
      report = ResourceStudyReport(config, progress);
      break;
    case StudyKind::kBem:
      report = BemStudyReport(config, progress);
      break;
    case StudyKind::kTorqueForced:
      report = TorqueForcedReport(config, progress);
      break;
    case StudyKind::kWaveForced:
      report = WaveForcedReport(config, progress);
      break;
    case StudyKind::kHeading:
      report = HeadingReport(config, progress);
      break;
    case StudyKind::kAepSeparation:
      report = AepSeparationReport(config, progress);
      break;
    case StudyKind::kPlatformMooring:
      report = PlatformMooringReport(config, progress);
      break;
    case StudyKind::kOptimise:
      report = OptimiseReport(config, progress);
      break;
    case StudyKind::kOptimumSeparation:
      report = OptimumSeparationReport(config, progress);
      break;
    case StudyKind::kArrayLayout:
      report = ArrayLayoutReport(config, progress);
      break;
  }
  AddProvenance(config, &report);
  PlausibilityContext context;
  context.depth_m = config.environment.depth_m;
  context.rho_kg_m3 = config.environment.rho_kg_m3;
  context.g_m_s2 = config.environment.g_m_s2;
  context.flap_width_m = config.flap.width_m;
  AddPlausibilityWarnings(context, &report);
  return report;
}

RunSummary RunStudy(const StudyConfig& config, const RunOptions& options,
                    const ProgressCallback& progress) {
  const auto start = std::chrono::steady_clock::now();
  if (ProcessRank() != 0) {
    // A rank > 0 of an MPI job computes its share of the study's blocks and writes no report:
    // no output folder, no database files (studies/distributed.h).
    StudyConfig run_config = config;
    run_config.database_export_directory.clear();
    BuildStudyReport(run_config, nullptr);
    RunSummary summary;
    summary.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return summary;
  }
  const fs::path out_path =
      options.out_dir.empty() ? fs::path("out") / config.study.name : fs::path(options.out_dir);
  OutputFolderOptions folder_options;
  folder_options.replace = options.replace;
  folder_options.min_free_bytes = options.min_free_bytes;
  folder_options.inputs = {config.file, config.climate_path, config.bem_cache_directory};
  folder_options.inputs.insert(folder_options.inputs.end(), config.site_climate_paths.begin(),
                               config.site_climate_paths.end());
  OutputFolder folder(out_path.string(), folder_options);

  // The partial folder exists before the study runs, so its BEM phase can leave the database
  // files of [database_export] in partial/databases.
  const fs::path partial = folder.partial();
  StudyConfig run_config = config;
  if (!config.DatabaseExportFormats().empty()) {
    run_config.database_export_directory = (partial / "databases").string();
  }
  Report report = BuildStudyReport(run_config, progress);
  std::error_code ec;
  if (fs::is_directory(partial / "databases", ec)) {
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(partial / "databases")) {
      files.push_back(entry.path().filename().string());
    }
    std::sort(files.begin(), files.end());
    std::string list;
    for (const std::string& f : files) list += (list.empty() ? "" : ", ") + f;
    report.provenance.push_back("hydrodynamic databases (databases/): " + list);
  }

  try {
    WriteReport(report, ResolvedConfigToml(config), folder.partial());
  } catch (const std::logic_error&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(folder.partial(), 0, "--out",
                     std::string("cannot write the report: ") + e.what() +
                         "; an earlier report in " + folder.out() + " is left as it was");
  }
  folder.Commit();
  const fs::path& out = out_path;
  RunSummary summary;
  summary.out_dir = out.string();
  summary.report_path = (out / "report.html").string();
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace flapfarm::studies
