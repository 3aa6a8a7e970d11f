// The optimise study on the moored floating system (platform.kind = "floating", issue 12 item 7)
// at a coarse setting that fits the regression budget: the floating validation tests' mesh and
// grid (platform panels 4 m, flap panels 3 m, 10 frequencies 3.5-40 s), knots d = 30, 40, 50,
// 60 m, held out at 45 m, a 20-evaluation global pass with one Ipopt polish, the three-point
// front of AEP against steel (the mooring front, the same code, is left out for time: with it
// and 30 evaluations the run took 384 s CPU; this setting 171 s CPU, BENCHMARKS.md).
// What it pins: the run completes, the gradients are exact, every design it calls optimal or puts
// on a front is feasible (mooring utilisation <= 1), the optimum of the AEP weighting has the
// front's largest AEP, and the surrogate's held-out bridge error is reported and small.

#include <gtest/gtest.h>

#include <string>

#include "tests/regression/studies/cli_runner.h"

namespace flapfarm_regression {
namespace {

// The coarse floating setting (tests/validation/opt/floating_design_problem_test.cc's system).
const char* kCoarseFloating =
    "--set 'platform.kind=\"floating\"' --set floating_platform.panel_size_m=4.0 "
    "--set flap.panel_size_m=3.0 --set loads.frequencies=10 "
    "--set optimise.build_separations_m=[30.0,40.0,50.0,60.0] "
    "--set optimise.held_out_separations_m=[45.0] --set design_space.min_separation_m=30.0 "
    "--set design_space.max_separation_m=60.0 --set global.max_evaluations=20 "
    "--set global.local_starts=1 --set pareto.points=3 --set pareto.max_iterations=20 "
    "--set optimise.front_mooring=false "
    // The floating spread's keys (studies/optimise_pacwave.toml says why they are not the fixed
    // case's), a free PTO spring and RM5's 360 kW over two flaps as the rated power.
    "--set mooring_spread.fairlead_depth_m=8.0 --set mooring_load.current_drag_area_m2=740.0 "
    "--set design_space.min_pto_stiffness_n_m_rad=-5.0e6 "
    "--set design_space.max_pto_stiffness_n_m_rad=5.0e6 --set rated_power.rated_power_w=180000.0";

// The problem's gradient against central differences at the centre (validation test: <= 6.6e-6
// for the design tension, whose equilibrium parts are central differences in cost).
constexpr double kMaxGradientCheckRel = 1e-4;
// The bridge on the surrogate at 45 m against the direct BEM there: the validation test's 1 %
// (floating_surrogate_bem_test.cc, measured 0.55 % at most).
constexpr double kMaxHeldOutError = 0.01;
// The front's AEP anchor and the AEP-weighted optimum solve the same problem from different
// starts: equal to the solvers' tolerance; 1e-3 relative leaves room for acceptable-level stops.
constexpr double kSameOptimum = 1e-3;

TEST(OptimiseFloatingStudy, OptimisesTheMooredSystemAndReportsUtilisation) {
  const fs::path out = Scratch("optimise_floating");
  const CliResult r = RunCli("run " + Study("optimise_pacwave.toml") + " --out " + out.string() +
                             " " + kCoarseFloating);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_LT(Headline(out, "gradient_check_worst_rel"), kMaxGradientCheckRel);
  EXPECT_LT(Headline(out, "worst_held_out_bridge_error"), kMaxHeldOutError);
  const double d = Headline(out, "optimum_separation_m");
  EXPECT_GE(d, 30.0);
  EXPECT_LE(d, 60.0);
  EXPECT_LE(Headline(out, "optimum_mooring_utilisation"), 1.0);
  EXPECT_GT(Headline(out, "optimum_aep_mwh"), 0.0);
  // The AEP-weighted optimum and the fronts' AEP anchors solve the same problem.
  const double aep = Headline(out, "optimum_aep_mwh");
  for (const std::string front : {"front_mass"}) {
    EXPECT_GE(aep, Headline(out, front + "_max_aep_mwh") * (1.0 - kSameOptimum)) << front;
    const int points = static_cast<int>(Headline(out, front + "_points"));
    EXPECT_GE(points, 2) << front;
    EXPECT_LE(Headline(out, front + "_worst_utilisation"), 1.0) << front;
    for (int k = 0; k < points; ++k) {
      EXPECT_LE(Headline(out, front + "_point" + std::to_string(k) + "_utilisation"), 1.0)
          << front << " point " << k;
    }
  }
}

}  // namespace
}  // namespace flapfarm_regression
