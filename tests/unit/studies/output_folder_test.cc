// Output safety (issue 16): a run writes only into a folder it created or into its own earlier
// report, never deletes what appeared meanwhile, runs one at a time per folder, and checks the
// folder before any work. The runs are of studies/pacwave_resource.toml (a second or less).
#include "studies/output_folder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "base/error.h"
#include "studies/study_config.h"
#include "studies/study_runner.h"
#include "tests/testing/scratch_dir.h"

namespace flapfarm::studies {
namespace {

namespace fs = std::filesystem;

fs::path FreshFolder(const std::string& name) {
  const fs::path dir = flapfarm::testing::ScratchDir("flapfarm_output_test_") / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

StudyConfig ResourceStudy(const std::vector<std::string>& overrides = {}) {
  return LoadStudy(std::string(FLAPFARM_SOURCE_DIR) + "/studies/pacwave_resource.toml", overrides);
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `config` into `out`, calling `during` once at the study's first progress report.
std::string RunError(const StudyConfig& config, const RunOptions& options,
                     const std::function<void()>& during = {}) {
  bool called = false;
  try {
    RunStudy(config, options, [&](const Progress&) {
      if (!called && during) during();
      called = true;
    });
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OutputFolder, AFileThatAppearsInTheOutputFolderDuringTheRunIsKeptAndTheRunFails) {
  const fs::path out = FreshFolder("appeared") / "report";
  RunOptions options;
  options.out_dir = out.string();
  const std::string error = RunError(ResourceStudy(), options, [&] {
    fs::create_directories(out);
    std::ofstream(out / "notes.txt") << "mine";
  });
  EXPECT_NE(error.find("appeared"), std::string::npos) << error;
  EXPECT_EQ(Slurp(out / "notes.txt"), "mine");
  // The finished report is not thrown away: the message names where it is.
  EXPECT_TRUE(fs::exists(out.string() + ".partial/report.html"));
  EXPECT_NE(error.find(out.string() + ".partial"), std::string::npos) << error;
}

TEST(OutputFolder, AnEarlierReportReplacedWithReplaceIsNotReplacedIfAForeignFileAppeared) {
  const fs::path out = FreshFolder("replace_appeared") / "report";
  RunOptions options;
  options.out_dir = out.string();
  RunStudy(ResourceStudy(), options, {});
  options.replace = true;
  const std::string error =
      RunError(ResourceStudy(), options, [&] { std::ofstream(out / "notes.txt") << "mine"; });
  EXPECT_NE(error.find("notes.txt"), std::string::npos) << error;
  EXPECT_EQ(Slurp(out / "notes.txt"), "mine");
  EXPECT_TRUE(fs::exists(out / "report.html"));
}

TEST(OutputFolder, StudyNamesWithPathSeparatorsOrDotDotAreRefused) {
  for (const char* name : {"../../victim", "/tmp/victim", "a/b", "..", "a\\\\b"}) {
    try {
      ResourceStudy({"study.name=\"" + std::string(name) + "\""});
      ADD_FAILURE() << name << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("study.name"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(ResourceStudy({"study.name=\"pacwave-2\""}));
}

TEST(OutputFolder, ASecondRunIntoTheSameFolderStopsWhileTheFirstIsWriting) {
  const fs::path out = FreshFolder("concurrent") / "report";
  RunOptions options;
  options.out_dir = out.string();
  std::string second;
  RunStudy(ResourceStudy(), options, [&](const Progress& p) {
    if (p.done == 0) second = RunError(ResourceStudy(), options);
  });
  EXPECT_NE(second.find("another flapfarm run (process " + std::to_string(::getpid()) + ")"),
            std::string::npos)
      << second;
  EXPECT_TRUE(fs::exists(out / "report.html"));
  EXPECT_FALSE(fs::exists(out.string() + ".lock"));
}

TEST(OutputFolder, ReplaceRefusesAFolderThatIsNotAFlapfarmReport) {
  const fs::path out = FreshFolder("foreign") / "mine";
  fs::create_directories(out / "sub");
  std::ofstream(out / "notes.txt") << "mine";
  RunOptions options;
  options.out_dir = out.string();
  options.replace = true;
  const std::string error = RunError(ResourceStudy(), options);
  EXPECT_NE(error.find("not a flapfarm report"), std::string::npos) << error;
  EXPECT_EQ(Slurp(out / "notes.txt"), "mine");
}

TEST(OutputFolder, ReplaceRefusesTheFolderHoldingTheStudyFileOrTheWorkingFolder) {
  const fs::path dir = FreshFolder("inputs");
  fs::copy_file(std::string(FLAPFARM_SOURCE_DIR) + "/studies/pacwave_resource.toml",
                dir / "study.toml");
  const StudyConfig config = LoadStudy((dir / "study.toml").string(), {});
  RunOptions options;
  options.out_dir = dir.string();
  options.replace = true;
  const std::string error = RunError(config, options);
  EXPECT_NE(error.find("holds the run's input"), std::string::npos) << error;
  EXPECT_TRUE(fs::exists(dir / "study.toml"));

  options.out_dir = fs::current_path().parent_path().string();
  const std::string up = RunError(ResourceStudy(), options);
  EXPECT_NE(up.find("holds the working folder"), std::string::npos) << up;
}

TEST(OutputFolder, ReplaceReplacesItsOwnEarlierReportAndLeavesNoTemporaryFolders) {
  const fs::path out = FreshFolder("own") / "report";
  RunOptions options;
  options.out_dir = out.string();
  RunStudy(ResourceStudy(), options, {});
  EXPECT_TRUE(fs::exists(out / kReportMarkerFile));
  options.replace = true;
  RunStudy(ResourceStudy({"study.description=\"second\""}), options, {});
  EXPECT_NE(Slurp(out / "resolved_config.toml").find("second"), std::string::npos);
  for (const char* suffix : {".partial", ".previous", ".lock"}) {
    EXPECT_FALSE(fs::exists(out.string() + suffix)) << suffix;
  }
}

// A report's databases/ subfolder ([database_export]) is the report's own when its marker lists
// the folder and each file in it; a file the marker does not list makes it foreign.
TEST(OutputFolder, AReportsDatabasesSubfolderIsItsOwnOnlyWithTheFilesItsMarkerLists) {
  const fs::path out = FreshFolder("databases") / "report";
  RunOptions options;
  options.out_dir = out.string();
  RunStudy(ResourceStudy(), options, {});
  fs::create_directories(out / "databases");
  std::ofstream(out / "databases" / "pair_d45m.nc") << "x";
  std::ofstream(out / kReportMarkerFile, std::ios::app) << "databases/\ndatabases/pair_d45m.nc\n";
  std::string reason;
  EXPECT_TRUE(IsFlapfarmReport(out.string(), &reason)) << reason;
  std::ofstream(out / "databases" / "notes.txt") << "mine";
  EXPECT_FALSE(IsFlapfarmReport(out.string(), &reason));
  EXPECT_NE(reason.find("databases/notes.txt"), std::string::npos) << reason;
}

TEST(OutputFolder, AnUnwritableOutputFolderIsFoundBeforeAnyWork) {
  const fs::path dir = FreshFolder("unwritable");
  std::ofstream(dir / "a_file") << "x";
  RunOptions options;
  options.out_dir = (dir / "a_file" / "report").string();
  bool worked = false;
  try {
    RunStudy(ResourceStudy(), options, [&](const Progress&) { worked = true; });
    ADD_FAILURE() << "ran";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create the folder " + (dir / "a_file").string()),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(worked);
}

TEST(OutputFolder, TooLittleFreeSpaceIsFoundBeforeAnyWork) {
  const fs::path out = FreshFolder("full") / "report";
  RunOptions options;
  options.out_dir = out.string();
  options.min_free_bytes = ~std::uintmax_t{0};
  bool worked = false;
  try {
    RunStudy(ResourceStudy(), options, [&](const Progress&) { worked = true; });
    ADD_FAILURE() << "ran";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("MiB free in"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(worked);
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
}

TEST(OutputFolder, AFailureWhileWritingNamesThePathAndLeavesTheEarlierReportIntact) {
  const fs::path out = FreshFolder("write_fails") / "report";
  RunOptions options;
  options.out_dir = out.string();
  RunStudy(ResourceStudy(), options, {});
  const std::string before = Slurp(out / "summary.json");
  options.replace = true;
  const fs::path partial = out.string() + ".partial";
  // The partial folder is replaced by a file under the run: every write into it fails.
  const std::string error = RunError(ResourceStudy(), options, [&] {
    fs::remove_all(partial);
    std::ofstream(partial) << "not a folder";
  });
  EXPECT_NE(error.find("cannot write the report"), std::string::npos) << error;
  EXPECT_NE(error.find(partial.string()), std::string::npos) << error;
  EXPECT_EQ(Slurp(out / "summary.json"), before);
}

// A report with a subfolder (the bem study's databases/, written by [database_export]).
void WriteReportWithDatabases(const fs::path& out, bool replace) {
  OutputFolderOptions options;
  options.replace = replace;
  OutputFolder folder(out.string(), options);
  const fs::path partial(folder.partial());
  std::ofstream(partial / "report.html") << "<html></html>";
  fs::create_directory(partial / "databases");
  std::ofstream(partial / "databases" / "pair_d20m.nc") << "netcdf";
  folder.Commit();
}

TEST(OutputFolder, AReportWithASubfolderIsItsOwnAndReplaceReplacesIt) {
  const fs::path out = FreshFolder("subfolder") / "report";
  WriteReportWithDatabases(out, false);
  std::string reason;
  EXPECT_TRUE(IsFlapfarmReport(out.string(), &reason)) << reason;
  EXPECT_NE(Slurp(out / kReportMarkerFile).find("databases/pair_d20m.nc"), std::string::npos);
  WriteReportWithDatabases(out, true);
  EXPECT_TRUE(fs::exists(out / "databases" / "pair_d20m.nc"));
  EXPECT_FALSE(fs::exists(out.string() + ".previous"));
}

TEST(OutputFolder, AForeignFileInAReportsSubfolderIsNamedAndKeepsTheReport) {
  const fs::path out = FreshFolder("subfolder_foreign") / "report";
  WriteReportWithDatabases(out, false);
  std::ofstream(out / "databases" / "notes.txt") << "mine";
  std::string reason;
  EXPECT_FALSE(IsFlapfarmReport(out.string(), &reason));
  EXPECT_NE(reason.find("databases/notes.txt"), std::string::npos) << reason;
  std::string error;
  try {
    WriteReportWithDatabases(out, true);
  } catch (const InputError& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("databases/notes.txt"), std::string::npos) << error;
  EXPECT_EQ(Slurp(out / "databases" / "notes.txt"), "mine");
}

TEST(OutputFolder, AMarkerThatNamesASubfolderByItsBareNameCoversWhatItHolds) {
  // The form of the marker before subfolders were listed: the top level only.
  const fs::path out = FreshFolder("subfolder_legacy") / "report";
  fs::create_directories(out / "databases");
  std::ofstream(out / "report.html") << "<html></html>";
  std::ofstream(out / "databases" / "single_flap.nc") << "netcdf";
  std::ofstream(out / kReportMarkerFile) << "flapfarm report\nreport.html\ndatabases\n";
  std::string reason;
  EXPECT_TRUE(IsFlapfarmReport(out.string(), &reason)) << reason;
  std::ofstream(out / "notes.txt") << "mine";
  EXPECT_FALSE(IsFlapfarmReport(out.string(), &reason));
  EXPECT_NE(reason.find("notes.txt"), std::string::npos) << reason;
}

}  // namespace
}  // namespace flapfarm::studies
