// Plausibility guards (issue 16): impossible results are flagged in report.html and summary.json.
#include "studies/plausibility.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hydro/waves/dispersion.h"
#include "hydro/waves/energy_flux.h"
#include "hydro/waves/environment.h"
#include "tests/testing/scratch_dir.h"

namespace flapfarm::studies {
namespace {

namespace fs = std::filesystem;

bool AnyWarningHas(const Report& r, const std::string& text) {
  for (const std::string& w : r.warnings) {
    if (w.find(text) != std::string::npos) return true;
  }
  return false;
}

// The numbers issue 16 saw printed without a warning: 652 times the breaking load, surge offsets
// of kilometres in 70 m of water.
TEST(Plausibility, FlagsAMooringLoadFarBeyondItsLimitAndOffsetsBeyondTheDepth) {
  Report r;
  r.headlines.push_back({"optimum_mooring_utilisation", 652.0, "-", "worst line"});
  r.tables.push_back({"platform_mooring",
                      "t",
                      {"separation_m", "yield_utilisation", "mooring_offset_std_m"},
                      {{"45", "0.8", "2300"}, {"55", "0.7", "12"}}});
  AddPlausibilityWarnings(PlausibilityContext{}, &r);
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_TRUE(AnyWarningHas(r, "summary optimum_mooring_utilisation = 652")) << r.warnings[0];
  EXPECT_TRUE(AnyWarningHas(r, "platform_mooring.csv row 1 mooring_offset_std_m = 2300 m"));
}

TEST(Plausibility, FlagsQFactorsOutsideZeroToNAndLeavesPlausibleOnesAlone) {
  Report r;
  r.headlines.push_back({"min_q_factor", 0.7, "-", ""});
  r.headlines.push_back({"max_q_factor", 2.3, "-", ""});
  r.headlines.push_back({"other_q_factor", -0.2, "-", ""});
  AddPlausibilityWarnings(PlausibilityContext{}, &r);
  EXPECT_EQ(r.warnings.size(), 2u);
  EXPECT_TRUE(AnyWarningHas(r, "max_q_factor = 2.3 is outside [0, 2]"));
  EXPECT_TRUE(AnyWarningHas(r, "other_q_factor = -0.2"));
}

// Regular wave H = 2 m, T = 8 s, 70 m depth: J = rho g H^2 cg / 8 (RegularWaveEnergyFlux);
// lambda / pi ~ 31.7 m exceeds the 18 m width, so the bound of two flaps is 2 J lambda / pi.
TEST(Plausibility, FlagsAbsorbedPowerBeyondTheTheoreticalMaximum) {
  const hydro::Environment env;
  const double j_kw = hydro::RegularWaveEnergyFlux(2.0, 8.0, env) / 1e3;
  const double omega = 2.0 * M_PI / 8.0;
  const double bound_kw = 2.0 * j_kw * hydro::Wavelength(omega, env.depth_m, env.g_m_s2) / M_PI;
  Report r;
  r.tables.push_back({"power_matrix",
                      "t",
                      {"height_m", "period_s", "power_kw", "single_power_kw"},
                      {{"2", "8", FormatNumber(0.9 * bound_kw), FormatNumber(0.4 * bound_kw)},
                       {"2", "8", FormatNumber(1.2 * bound_kw), FormatNumber(0.6 * bound_kw)}}});
  AddPlausibilityWarnings(PlausibilityContext{}, &r);
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_TRUE(AnyWarningHas(r, "power_matrix.csv row 2 power_kw"));
  // One flap's bound is half the pair's: 0.6 of the pair's bound is beyond it.
  EXPECT_TRUE(AnyWarningHas(r, "power_matrix.csv row 2 single_power_kw"));
}

TEST(Plausibility, WarningsAppearInReportHtmlAndSummaryJson) {
  Report r;
  r.title = "t";
  r.headlines.push_back({"optimum_mooring_utilisation", 652.0, "-", "worst line"});
  AddPlausibilityWarnings(PlausibilityContext{}, &r);
  const fs::path dir = flapfarm::testing::ScratchDir("flapfarm_plausibility_") / "report";
  fs::remove_all(dir);
  fs::create_directories(dir);
  WriteReport(r, "", dir.string());
  std::ifstream json(dir / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(json);
  ASSERT_EQ(summary["warnings"].size(), 1u);
  EXPECT_NE(summary["warnings"][0].get<std::string>().find("652"), std::string::npos);
  std::ifstream html(dir / "report.html");
  std::stringstream page;
  page << html.rdbuf();
  EXPECT_NE(page.str().find("Warnings: implausible results"), std::string::npos);
}

}  // namespace
}  // namespace flapfarm::studies
