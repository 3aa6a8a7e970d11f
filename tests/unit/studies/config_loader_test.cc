#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "base/error.h"
#include "studies/study_config.h"

namespace flapfarm::studies {
namespace {

namespace fs = std::filesystem;

// Writes `text` as a study file in a fresh temporary folder and returns its path.
std::string WriteStudy(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "flapfarm_config_test";
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

// Loads the study and returns the InputError it throws; fails the test if it does not throw.
InputError LoadError(const std::string& path) {
  try {
    LoadStudy(path);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "LoadStudy(" << path << ") did not throw";
  return InputError("", 0, "", "");
}

TEST(StudyConfig, LoadsAMinimalStudyWithDefaults) {
  const auto config = LoadStudy(WriteStudy("minimal.toml", "[study]\nkind = \"resource\"\n"));
  EXPECT_EQ(config.study.kind, StudyKind::kResource);
  EXPECT_EQ(config.environment.depth_m, 70.0);
  EXPECT_EQ(config.site.climate, "pacwave_south");
  EXPECT_TRUE(fs::exists(config.climate_path)) << config.climate_path;
}

TEST(StudyConfig, MisspeltKeyNamesTheKeyItsLineAndTheValidKeys) {
  const std::string path =
      WriteStudy("typo.toml", "[study]\nkind = \"resource\"\n\n[site]\nwindow_hs = [1.0, 2.0]\n");
  const InputError e = LoadError(path);
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key(), "site.window_hs");
  EXPECT_NE(e.detail().find("valid keys: climate, window_hs_m, window_te_s"), std::string::npos)
      << e.what();
}

TEST(StudyConfig, RejectsAWrongType) {
  const InputError e = LoadError(
      WriteStudy("type.toml", "[study]\nkind = \"resource\"\n[environment]\ndepth_m = \"deep\"\n"));
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "environment.depth_m");
  EXPECT_NE(e.detail().find("expected a number"), std::string::npos) << e.what();
}

TEST(StudyConfig, RejectsAValueOutOfBounds) {
  const InputError e = LoadError(
      WriteStudy("bounds.toml", "[study]\nkind = \"resource\"\n[environment]\nrho_kg_m3 = 10\n"));
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(e.detail().find("in [900.0, 1100.0], got 10.0"), std::string::npos) << e.what();
}

TEST(StudyConfig, AcceptsInfiniteDepth) {
  const auto config = LoadStudy(
      WriteStudy("deep.toml", "[study]\nkind = \"resource\"\n[environment]\ndepth_m = inf\n"));
  EXPECT_TRUE(config.environment.IsDeep());
}

TEST(StudyConfig, RejectsUnknownSectionsAndKinds) {
  InputError e = LoadError(WriteStudy("section.toml", "[study]\nkind = \"resource\"\n[bemm]\n"));
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.detail().find("valid sections: study"), std::string::npos) << e.what();
  e = LoadError(WriteStudy("kind.toml", "[study]\nkind = \"resorce\"\n"));
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.detail().find("one of: resource"), std::string::npos) << e.what();
  e = LoadError(WriteStudy("nokind.toml", "[site]\nclimate = \"pacwave_south\"\n"));
  EXPECT_NE(e.detail().find("missing [study]"), std::string::npos) << e.what();
}

TEST(StudyConfig, RejectsABrokenCrossFieldRule) {
  const InputError e = LoadError(WriteStudy(
      "window.toml", "[study]\nkind = \"resource\"\n[site]\n\nwindow_te_s = [11.5, 7.5]\n"));
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key(), "site.window_te_s");
}

TEST(StudyConfig, RejectsAMissingClimateFileAndListsShippedSites) {
  const InputError e = LoadError(WriteStudy(
      "climate.toml", "[study]\nkind = \"resource\"\n[site]\nclimate = \"pacwave_sout\"\n"));
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(e.detail().find("pacwave_south"), std::string::npos) << e.what();
}

// Issue 16: `flapfarm validate` (LoadStudy) passed broken climate files that run rejected.
TEST(StudyConfig, ReadsTheClimateFileSoABrokenOneFailsBeforeTheRun) {
  const fs::path dir = fs::temp_directory_path() / "flapfarm_config_test";
  fs::create_directories(dir);
  std::ofstream(dir / "broken.climate")
      << "# flapfarm occurrence table 1\n# name: broken\n# occurrence_unit: percent\n"
         "# hs_bin_width_m: 0.5\n# te_bin_width_s: 1\nhs_m/te_s,7.5,8.5\n0.25,10.0\n";
  const InputError e = LoadError(
      WriteStudy("broken_climate.toml", "[study]\nkind = \"resource\"\n[site]\nclimate = \"" +
                                            (dir / "broken.climate").string() + "\"\n"));
  EXPECT_EQ(e.file(), (dir / "broken.climate").string()) << e.what();
  EXPECT_GT(e.line(), 0) << e.what();
}

// Issue 16: the memory a BEM problem needs is estimated at validate time, before any mesh.
TEST(StudyConfig, RefusesAPanelSizeWhoseBemProblemExceedsTheMachinesMemory) {
  const InputError e = LoadError(WriteStudy(
      "tiny_panels.toml", "[study]\nkind = \"aep_separation\"\n[flap]\npanel_size_m = 0.01\n"));
  EXPECT_EQ(e.key(), "flap.panel_size_m");
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(e.detail().find("needs an estimated"), std::string::npos) << e.what();
}

TEST(StudyConfig, RefusesFlapsThatOverlapAtAGivenSeparation) {
  const InputError e = LoadError(WriteStudy(
      "overlap.toml", "[study]\nkind = \"aep_separation\"\n[aep]\nseparations_m = [1.0, 45.0]\n"));
  EXPECT_EQ(e.key(), "aep.separations_m");
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(e.detail().find("overlap"), std::string::npos) << e.what();
}

// [platform] kind (issue 12): fixed by default, floating read by platform_mooring only, with its
// fairleads on the columns and a surge damping for the slow drift.
constexpr const char* kFloatingStudy =
    "[study]\nkind = \"platform_mooring\"\n[platform]\nkind = \"floating\"\n"
    "[mooring_spread]\nfairlead_depth_m = 8.0\n[mooring_load]\ncurrent_drag_area_m2 = 740.0\n";

TEST(PlatformConfig, IsFixedByDefaultAndFloatingWhenAsked) {
  EXPECT_EQ(
      LoadStudy(WriteStudy("fixed.toml", "[study]\nkind = \"platform_mooring\"\n")).platform.kind,
      PlatformKind::kFixed);
  const StudyConfig c = LoadStudy(WriteStudy(
      "floating.toml", std::string(kFloatingStudy) + "[floating_platform]\ncolumn_y_m = 13.0\n"));
  EXPECT_EQ(c.platform.kind, PlatformKind::kFloating);
  EXPECT_EQ(c.floating_platform.column_y_m, 13.0);
}

TEST(PlatformConfig, FloatingPlatformSectionHasNoSeparationOrFlapCount) {
  const InputError e =
      LoadError(WriteStudy("floating_sep.toml", std::string(kFloatingStudy) +
                                                    "[floating_platform]\nseparation_m = 30.0\n"));
  EXPECT_EQ(e.key(), "floating_platform.separation_m");
}

TEST(PlatformConfig, FloatingIsRefusedOutsidePlatformMooring) {
  const InputError e = LoadError(
      WriteStudy("floating_aep.toml",
                 "[study]\nkind = \"aep_separation\"\n[platform]\nkind = \"floating\"\n"));
  EXPECT_EQ(e.key(), "platform.kind");
  EXPECT_EQ(e.line(), 4);
}

TEST(PlatformConfig, FloatingNeedsColumnFairleadsAndASurgeDamping) {
  const InputError hand = LoadError(
      WriteStudy("floating_fairleads.toml",
                 "[study]\nkind = \"platform_mooring\"\n[platform]\nkind = \"floating\"\n"
                 "[mooring_spread]\nfairlead_depth_m = 8.0\nfairlead_x_m = [1.0, 2.0, 3.0, 4.0]\n"
                 "fairlead_y_m = [1.0, 2.0, 3.0, 4.0]\n[mooring_load]\n"
                 "current_drag_area_m2 = 740.0\n"));
  EXPECT_EQ(hand.key(), "mooring_spread.fairlead_x_m");
  const InputError deep =
      LoadError(WriteStudy("floating_deep.toml",
                           "[study]\nkind = \"platform_mooring\"\n[platform]\nkind = "
                           "\"floating\"\n[mooring_load]\ncurrent_drag_area_m2 = 740.0\n"));
  EXPECT_EQ(deep.key(), "mooring_spread.fairlead_depth_m");  // 10 m below the 8 m columns
  const InputError undamped =
      LoadError(WriteStudy("floating_undamped.toml",
                           "[study]\nkind = \"platform_mooring\"\n[platform]\nkind = "
                           "\"floating\"\n[mooring_spread]\nfairlead_depth_m = 8.0\n"));
  EXPECT_EQ(undamped.key(), "mooring_load.current_drag_area_m2");
  EXPECT_NE(undamped.detail().find("damping"), std::string::npos) << undamped.what();
}

TEST(PlatformConfig, FloatingPlatformMustClearTheFlapsAtEverySeparation) {
  // Columns 5 m square at y = +-10: their inner faces at 7.5 m cut the 18 m flaps' span.
  const InputError e = LoadError(
      WriteStudy("floating_clash.toml", std::string(kFloatingStudy) +
                                            "[floating_platform]\ncolumn_y_m = 10.0\n[loads]\n"
                                            "separations_m = [20.0, 45.0, 90.0]\n"));
  EXPECT_EQ(e.key(), "loads.separations_m");
  EXPECT_NE(e.detail().find("floating platform at d = 20 m"), std::string::npos) << e.what();
}

TEST(StudyConfig, ReportsTomlSyntaxErrorsWithTheLine) {
  const InputError e =
      LoadError(WriteStudy("syntax.toml", "[study]\nkind = \"resource\"\nname = \n"));
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.detail().find("TOML syntax"), std::string::npos) << e.what();
}

TEST(StudyConfig, ReportsAMissingStudyFile) {
  const InputError e = LoadError("/nonexistent/study.toml");
  EXPECT_NE(e.detail().find("not found"), std::string::npos);
}

TEST(StudyConfig, ResolvedConfigReadsBackToTheSameConfig) {
  const auto config = LoadStudy(WriteStudy(
      "resolved.toml",
      "[study]\nkind = \"resource\"\nname = \"x\"\n[environment]\ndepth_m = inf\n[site]\n"
      "window_hs_m = [0.75, 2.25]\n"));
  const std::string again = WriteStudy("resolved_again.toml", ResolvedConfigToml(config));
  const auto reread = LoadStudy(again);
  EXPECT_EQ(ResolvedConfigToml(reread).substr(ResolvedConfigToml(reread).find('\n')),
            ResolvedConfigToml(config).substr(ResolvedConfigToml(config).find('\n')));
  const auto changed = NonDefaultOptionLines(config);
  ASSERT_EQ(changed.size(), 3u);
  EXPECT_EQ(changed[0], "study.name = \"x\"");
}

TEST(StudyConfig, DescribesEveryKeyWithDefaultAndBounds) {
  const std::string text = DescribeAllOptions();
  EXPECT_NE(text.find("depth_m = 70.0"), std::string::npos);
  EXPECT_NE(text.find("[kg/m^3]; a number in [900.0, 1100.0]"), std::string::npos) << text;
}

// An optimum_separation study file with `body` as its [optimum_separation] section (line 4 on).
std::string SeparationStudy(const std::string& name, const std::string& body) {
  return WriteStudy(name, "[study]\nkind = \"optimum_separation\"\n[optimum_separation]\n" + body);
}

TEST(OptimumSeparationConfig, DefaultsAreValid) {
  std::string error;
  EXPECT_TRUE(OptimumSeparationConfig{}.IsValid(&error)) << error;
  EXPECT_TRUE(
      CheckOptimumSeparationRanges(OptimumSeparationConfig{}, opt::DesignSpaceOptions{}, &error))
      << error;
}

TEST(ArrayLayoutConfig, DefaultsAreValid) {
  std::string error;
  EXPECT_TRUE(InteractionConfig{}.IsValid(&error)) << error;
  EXPECT_TRUE(LayoutOptimiseConfig{}.IsValid(&error)) << error;
}

TEST(ArrayLayoutConfig, PtoBoundsOutOfOrderAreRefusedNamingTheKey) {
  LayoutOptimiseConfig c;
  c.pto_min_n_m_s_rad = 2e7;
  c.pto_max_n_m_s_rad = 1e7;
  std::string error;
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_EQ(error.rfind("layout_optimise.pto_max_n_m_s_rad: ", 0), 0u) << error;
}

TEST(OptimumSeparationStudy, LoadsAndResolvesEverySiteWithItsLine) {
  const auto config = LoadStudy(SeparationStudy(
      "sep_ok.toml", "site_climates = [\n  \"pacwave_south\",\n  \"wets_hawaii\",\n]\n"));
  ASSERT_EQ(config.site_climate_paths.size(), 2u);
  EXPECT_TRUE(fs::exists(config.site_climate_paths[1])) << config.site_climate_paths[1];
  EXPECT_EQ(fs::path(config.site_climate_paths[1]).stem(), "wets_hawaii");
  EXPECT_EQ(config.site_climate_lines[0], 5);
  EXPECT_EQ(config.site_climate_lines[1], 6);
  EXPECT_EQ(config.LineOfKey("optimum_separation.site_climates"), 4);
  EXPECT_EQ(config.LineOfKey("optimum_separation.window_te_s"), 3);  // not given: the section
}

TEST(OptimumSeparationStudy, StringListOfTheWrongTypeNamesFileLineAndKey) {
  const std::string path = SeparationStudy(
      "sep_type.toml", "window_te_s = [7.5, 11.5]\nsite_climates = \"wets_hawaii\"\n");
  const InputError e = LoadError(path);
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key(), "optimum_separation.site_climates");
  EXPECT_NE(e.detail().find("expected a non-empty list of non-empty strings, got a string"),
            std::string::npos)
      << e.what();
  EXPECT_NE(std::string(e.what()).find(path + ":5:"), std::string::npos) << e.what();
}

TEST(OptimumSeparationStudy, AStringListElementOfTheWrongTypeNamesItsOwnLine) {
  const InputError e = LoadError(
      SeparationStudy("sep_element.toml", "site_climates = [\n  \"pacwave_south\",\n  70.0,\n]\n"));
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(e.key(), "optimum_separation.site_climates");
  EXPECT_NE(e.detail().find("got an array holding a number"), std::string::npos) << e.what();
}

TEST(OptimumSeparationStudy, RejectsAnEmptySiteList) {
  const InputError e = LoadError(SeparationStudy("sep_empty.toml", "\nsite_climates = []\n"));
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key(), "optimum_separation.site_climates");
  EXPECT_NE(e.detail().find("non-empty list"), std::string::npos) << e.what();
}

TEST(OptimumSeparationStudy, AMissingSiteFileNamesTheElementsLine) {
  InputError e = LoadError(SeparationStudy(
      "sep_missing.toml", "site_climates = [\n  \"pacwave_south\",\n  \"humbolt_bay\",\n]\n"));
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(e.key(), "optimum_separation.site_climates");
  EXPECT_NE(e.detail().find("no shipped site 'humbolt_bay'"), std::string::npos) << e.what();
  EXPECT_NE(e.detail().find("humboldt_bay"), std::string::npos) << e.what();
  e = LoadError(SeparationStudy(
      "sep_missing_path.toml", "site_climates = [\"pacwave_south\", \"sites/nowhere.climate\"]\n"));
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(e.detail().find("no climate file"), std::string::npos) << e.what();
}

TEST(OptimumSeparationStudy, ASiteWithNoEnergyInTheWindowCannotGiveItsWavelength) {
  // WETS has no sea state of Hs above 4.75 m; PacWave South has some.
  const InputError e = LoadError(SeparationStudy("sep_window.toml",
                                                 "window_hs_m = [5.25, 9.75]\nsite_climates = [\n  "
                                                 "\"pacwave_south\",\n  \"wets_hawaii\",\n]\n"));
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.key(), "optimum_separation.site_climates");
  EXPECT_NE(e.detail().find("wets_hawaii"), std::string::npos) << e.what();
  EXPECT_NE(e.detail().find("wavelength cannot be computed"), std::string::npos) << e.what();
}

TEST(OptimumSeparationStudy, ASyntheticClimateWhoseWavelengthCannotBeComputedNamesItsKey) {
  // Spread 0.01 around 6.3 s on bins at 1 s and 40 s: every weight underflows to 0.
  const InputError e =
      LoadError(SeparationStudy("sep_synthetic.toml",
                                "synthetic_periods_s = [1.0, 40.0]\nsynthetic_spreads = [0.01]\n"
                                "synthetic_peak_periods_s = [6.3]\n"));
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(e.key(), "optimum_separation.synthetic_peak_periods_s");
  EXPECT_NE(e.detail().find("cannot be computed"), std::string::npos) << e.what();
}

TEST(OptimumSeparationStudy, RejectsAPeakOutsideThePeriodBinsAndARangeOutsideTheSurrogate) {
  InputError e = LoadError(SeparationStudy("sep_peak.toml", "synthetic_peak_periods_s = [20.0]\n"));
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "optimum_separation.synthetic_peak_periods_s");
  EXPECT_NE(e.detail().find("outside the period bins"), std::string::npos) << e.what();
  e = LoadError(WriteStudy("sep_range.toml",
                           "[study]\nkind = \"optimum_separation\"\n[design_space]\n"
                           "max_separation_m = 90.0\n"));
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "design_space.max_separation_m");
  EXPECT_NE(e.detail().find("never extrapolates"), std::string::npos) << e.what();
}

TEST(OptimumSeparationStudy, TakesAStringListFromSetAndReadsItsResolvedConfigBack) {
  const auto config =
      LoadStudy(WriteStudy("sep_set.toml", "[study]\nkind = \"optimum_separation\"\n"),
                {"optimum_separation.site_climates=[\"humboldt_bay\"]"});
  ASSERT_EQ(config.optimum_separation.site_climates.size(), 1u);
  EXPECT_EQ(config.optimum_separation.site_climates[0], "humboldt_bay");
  EXPECT_EQ(config.site_climate_lines[0], 0);
  const auto reread = LoadStudy(WriteStudy("sep_set_again.toml", ResolvedConfigToml(config)));
  EXPECT_EQ(reread.optimum_separation.site_climates, config.optimum_separation.site_climates);
  const auto changed = NonDefaultOptionLines(config);
  ASSERT_EQ(changed.size(), 2u);
  EXPECT_EQ(changed[0], "study.kind = \"optimum_separation\"");
  EXPECT_EQ(changed[1], "optimum_separation.site_climates = [\"humboldt_bay\"]");
}

TEST(OptimumSeparationStudy, OptionsListTheStringListWithItsDefault) {
  const std::string text = DescribeAllOptions();
  EXPECT_NE(text.find("site_climates = [\"pacwave_south\", \"pacwave_north\", \"humboldt_bay\", "
                      "\"wets_hawaii\"]"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("a non-empty list of non-empty strings"), std::string::npos);
  EXPECT_NE(text.find("optimum_separation: [study]"), std::string::npos);
}

TEST(StudyConfig, PtoTuningAcceptsBothSettingsAndRejectsOthersWithItsLine) {
  for (const char* name : {"single_setting", "per_sea_state"}) {
    const auto config = LoadStudy(WriteStudy(
        "pto_tuning.toml", std::string("[study]\nkind = \"optimum_separation\"\n[design_space]\n"
                                       "pto_tuning = \"") +
                               name + "\"\n"));
    EXPECT_EQ(opt::ToString(config.design_space.pto_tuning), name);
  }
  const std::string path = WriteStudy(
      "pto_tuning_bad.toml",
      "[study]\nkind = \"optimum_separation\"\n[design_space]\npto_tuning = \"per_bin\"\n");
  const InputError e = LoadError(path);
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "design_space.pto_tuning");
  EXPECT_NE(std::string(e.what()).find("per_sea_state"), std::string::npos) << e.what();
}

TEST(StudyConfig, SetTakesABareWordAsAStringAsTheShellLeavesIt) {
  // --set site.climate="pacwave_north" reaches flapfarm without its quotes.
  const std::string path = WriteStudy("bare.toml", "[study]\nkind = \"resource\"\n");
  EXPECT_EQ(LoadStudy(path, {"site.climate=pacwave_north"}).site.climate, "pacwave_north");
  EXPECT_EQ(LoadStudy(path, {"site.climate=\"pacwave_north\""}).site.climate, "pacwave_north");
  // A bare word where a number is expected names the key and the type.
  try {
    LoadStudy(path, {"environment.depth_m=deep"});
    ADD_FAILURE() << "a word was taken as a depth";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("environment.depth_m"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("a string"), std::string::npos) << e.what();
  }
  // What is neither TOML nor a bare word stays an error.
  EXPECT_THROW(LoadStudy(path, {"site.window_hs_m=[1.0,"}), InputError);
}

}  // namespace
}  // namespace flapfarm::studies
