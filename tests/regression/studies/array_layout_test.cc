// studies/array_layout.toml (issue 14) through the CLI: its headline AEP and q-factors pinned
// against golden values; one dual-flap platform from the interaction model against the same pair
// from the full BEM (the aep_separation study); bad layouts refused at validate time naming the
// key and its line; the coarse layout optimisation's optimum pinned.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "tests/regression/studies/cli_runner.h"
#include "tests/regression/studies/coarse_settings.h"

namespace {

using namespace flapfarm_regression;

// Golden values: flapfarm 1b3f432 on the shipped (coarse) study, 2026-12-24: 1.5 m panels,
// partial waves to order 6 with 4 evanescent modes, 20 frequencies (T 4-25 s), PacWave South's
// whole climate (122 bins). The run is deterministic; the tolerances allow rounding of a different
// BLAS or libm through the BEM and the drag fixed point, while a change of the model fails.
// AEP: 0.5 % relative. q: the interaction effect here is q - 1 = -0.029 for the array (-0.066 for
// the back flaps), so q is pinned to 1e-3 absolute (3 % of that effect).
constexpr double kAepRelTolerance = 0.005;
constexpr double kQTolerance = 1e-3;
constexpr double kGoldenArrayAepGwh = 6.030093;
constexpr double kGoldenSingleFlapAepGwh = 0.620732;
constexpr double kGoldenQArray = 0.971448;
constexpr double kGoldenQMin = 0.934443;  // the back flaps of the outer platforms
constexpr double kGoldenQMax = 1.008575;  // the front flap of the middle platform

TEST(ArrayLayoutStudy, ShippedStudyPinsItsHeadlineAepAndQFactors) {
  const fs::path out = Scratch("array_layout");
  const CliResult r = RunCli("run " + Study("array_layout.toml") + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NEAR(Headline(out, "array_aep_gwh") / kGoldenArrayAepGwh, 1.0, kAepRelTolerance);
  EXPECT_NEAR(Headline(out, "single_flap_aep_gwh") / kGoldenSingleFlapAepGwh, 1.0,
              kAepRelTolerance);
  EXPECT_NEAR(Headline(out, "q_array"), kGoldenQArray, kQTolerance);
  EXPECT_NEAR(Headline(out, "q_min"), kGoldenQMin, kQTolerance);
  EXPECT_NEAR(Headline(out, "q_max"), kGoldenQMax, kQTolerance);
  EXPECT_EQ(Headline(out, "flaps"), 10.0);
  EXPECT_EQ(Headline(out, "units"), 5.0);
  EXPECT_TRUE(fs::exists(out / "layout.svg"));
  EXPECT_TRUE(fs::exists(out / "per_flap.csv"));
}

TEST(ArrayLayoutStudy, OnePlatformFromTheInteractionModelMatchesTheFullBemPair) {
  // The same pair (d = 45 m, head-on, PacWave South's whole climate, the same 20 frequencies and
  // panels) solved twice: by the interaction model from one flap's characteristics, and by the
  // full BEM of both flaps (aep_separation). Measured 2026-12-24: AEP of the pair 1.20591 GWh
  // against 1.20514 GWh (+0.06 %), q 0.97136 against 0.97074, the flap alone 0.620732 against
  // 0.620734 GWh. Issue 14's 1 % for the hinge coefficients is kept for the energy they give.
  constexpr double kMaxRelError = 0.01;
  const std::string grid =
      " --set aep.heading_deg=0.0 --set aep.irregular_period_min_s=4.0"
      " --set aep.irregular_period_max_s=25.0 --set aep.irregular_frequencies=20"
      " --set flap.panel_size_m=1.5";
  const fs::path interaction = Scratch("array_layout_one_platform");
  const CliResult a = RunCli("run " + Study("array_layout.toml") + " --out " +
                             interaction.string() + " --set layout.units=1" + grid);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const fs::path bem = Scratch("aep_separation_d45");
  const CliResult b = RunCli("run " + Study("aep_separation.toml") + " --out " + bem.string() +
                             " --no-cache --set aep.separations_m=[45.0]" + grid);
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_NEAR(Headline(interaction, "array_aep_gwh") / Headline(bem, "irregular_full_gwh_d45m"),
              1.0, kMaxRelError);
  EXPECT_NEAR(
      Headline(interaction, "single_flap_aep_gwh") / Headline(bem, "single_irregular_full_gwh"),
      1.0, kMaxRelError);
  // q of the pair: the interaction effect (q - 1 ~ -0.03) within a tenth of itself.
  const double q_bem =
      Headline(bem, "irregular_full_gwh_d45m") / (2.0 * Headline(bem, "single_irregular_full_gwh"));
  EXPECT_NEAR(Headline(interaction, "q_array"), q_bem, 0.1 * std::abs(1.0 - q_bem));
}

// The layout optimisation at a coarse setting: two dual-flap platforms, partial waves to order 3
// with 1 evanescent mode, 10 frequencies, Ipopt from two starts (the line and the staggered one).
constexpr const char* kCoarseOptimisation = kCoarseArrayLayoutOptimisation;

TEST(ArrayLayoutStudy, CoarseLayoutOptimisationPinsItsOptimum) {
  // Golden values: flapfarm 599d593 at kCoarseOptimisation, 2026-12-24: the staggered start
  // reaches units at (+-50.664, -+47.777) m, PTO 3.6414e7 N m s/rad, AEP 3.60732 GWh, 1.912 % above
  // the line (units at y = +-75 m) with the same PTO; the line start stops at a lower optimum
  // (3.55802 GWh). Ipopt stops at a relative 1e-6 of the scaled objective; the AEP is flat at
  // the optimum, so the positions move by far more than the AEP under a small change: 2 m on the
  // positions, 2 % on the PTO, 0.5 % on the AEP and 0.2 points on the gain.
  constexpr double kPositionTolerance = 2.0;  // [m]
  constexpr double kPtoRelTolerance = 0.02;
  constexpr double kGainTolerance = 0.2;  // [percentage points]
  const fs::path out = Scratch("array_layout_optimise");
  const CliResult r =
      RunCli("run " + Study("array_layout.toml") + " --out " + out.string() + kCoarseOptimisation);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NEAR(Headline(out, "optimised_aep_gwh") / 3.60732, 1.0, kAepRelTolerance);
  EXPECT_NEAR(Headline(out, "optimised_pto_damping_n_m_s_rad") / 3.64145e7, 1.0, kPtoRelTolerance);
  EXPECT_NEAR(Headline(out, "optimised_layout_gain_percent"), 1.912, kGainTolerance);
  EXPECT_GT(Headline(out, "optimised_layout_gain_percent"), 0.0);
  std::ifstream units(out / "optimised_units.csv");
  std::string line;
  std::getline(units, line);
  ASSERT_EQ(line, "unit,x_m,y_m,aep_mwh");
  const double golden[2][2] = {{50.664, -47.7768}, {-50.664, 47.7768}};
  for (int u = 0; u < 2; ++u) {
    ASSERT_TRUE(std::getline(units, line)) << "unit " << u;
    const size_t a = line.find(','), b = line.find(',', a + 1), c = line.find(',', b + 1);
    EXPECT_NEAR(std::stod(line.substr(a + 1, b - a - 1)), golden[u][0], kPositionTolerance) << line;
    EXPECT_NEAR(std::stod(line.substr(b + 1, c - b - 1)), golden[u][1], kPositionTolerance) << line;
  }
}

// A study file with `layout` as its [layout] section; the bad key is on line 11 or 13.
fs::path WriteStudy(const std::string& name, const std::string& layout) {
  const fs::path dir = Scratch(name);
  fs::create_directories(dir);
  const fs::path file = dir / "study.toml";
  std::ofstream(file) << "[study]\n"                      // 1
                         "name = \"bad_layout\"\n"        // 2
                         "kind = \"array_layout\"\n"      // 3
                         "\n"                             // 4
                         "[site]\n"                       // 5
                         "climate = \"pacwave_south\"\n"  // 6
                         "\n"                             // 7
                         "[layout]\n"                     // 8
                         "generator = \"explicit\"\n"     // 9
                         "mount = \"fixed_platform\"\n"   // 10
                      << layout;                          // 11 on
  return file;
}

TEST(ArrayLayoutStudy, OverlappingPlatformsAreRefusedAtValidateTimeNamingTheKey) {
  // Two dual-flap platforms 40 m apart: their footprints (radius 22.5 + 9.05 m) overlap.
  const fs::path file = WriteStudy("array_layout_overlap",
                                   "unit_x_m = [0.0, 0.0]\n"
                                   "unit_y_m = [0.0, 40.0]\n");
  const CliResult r = RunCli("validate " + file.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("study.toml:11: 'layout.unit_x_m'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("40 m apart"), std::string::npos) << r.output;
}

TEST(ArrayLayoutStudy, APlatformOutsideTheLeaseIsRefusedAtValidateTimeNamingTheKey) {
  const fs::path file = WriteStudy("array_layout_lease",
                                   "unit_x_m = [0.0, 0.0]\n"
                                   "unit_y_m = [0.0, 140.0]\n"
                                   "lease_x_m = [-100.0, 100.0, 100.0, -100.0]\n"
                                   "lease_y_m = [-50.0, -50.0, 150.0, 150.0]\n");
  const CliResult r = RunCli("validate " + file.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("study.toml:13: 'layout.lease_x_m'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("outside the lease area"), std::string::npos) << r.output;
}

TEST(ArrayLayoutStudy, FloatingPlatformsAreRefusedAtValidateTime) {
  const fs::path file = WriteStudy("array_layout_floating",
                                   "unit_x_m = [0.0]\n"
                                   "unit_y_m = [0.0]\n");
  const CliResult r = RunCli("validate " + file.string() + " --set layout.mount=floating_platform");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("'layout.mount': floating platforms are not solved"), std::string::npos)
      << r.output;
}

}  // namespace
