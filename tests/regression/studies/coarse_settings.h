#ifndef FLAPFARM_TESTS_REGRESSION_STUDIES_COARSE_SETTINGS_H_
#define FLAPFARM_TESTS_REGRESSION_STUDIES_COARSE_SETTINGS_H_

// Coarse --set overrides of shipped studies shared by more than one regression test (the serial
// goldens in tests/regression/studies and the MPI comparisons in tests/regression/mpi), so the
// runs they compare are the same.

namespace flapfarm_regression {

// The coarse setting: the seed's Te window (7.5-11.5 s, five BEM periods), 11 build separations
// (enough for the spline at these periods: its held-out errors here are 0.02 % coupling, 0.01 %
// AEP), three sites and two narrow synthetic climates, a short global pass. Humboldt Bay is left
// out: at this setting its two best lobes (35 m and 75 m) are within 0.03 % of AEP, so its d*
// would pin a coin toss between them rather than the physics; the climates kept have their
// runner-up lobe 0.5-2.4 % below d*.
inline constexpr char kCoarseOptimumSeparation[] =
    "--set "
    "'optimum_separation.site_climates=[\"pacwave_south\",\"pacwave_north\",\"wets_hawaii\"]' "
    "--set optimum_separation.window_te_s=[7.5,11.5] "
    "--set optimum_separation.synthetic_periods_s=[7.5,8.5,9.5,10.5,11.5] "
    "--set optimum_separation.synthetic_peak_periods_s=[8.5,10.5] "
    "--set optimum_separation.synthetic_spreads=[0.1] "
    "--set optimum_separation.synthetic_heights_m=[2.0] "
    "--set optimum_separation.build_separations_m=[10.0,17.6,25.2,32.8,40.4,48.0,55.6,63.2,70.8,"
    "78.4,86.0] "
    "--set optimum_separation.held_out_separations_m=[44.2] "
    "--set optimum_separation.scan_points=39 "
    "--set global.max_evaluations=100 --set global.local_starts=2";

// The array_layout study's coarse layout search: two platforms, partial waves to order 3 with one
// evanescent mode, 10 frequencies, two Ipopt starts (its serial golden optimum in
// array_layout_test.cc; the same run on two ranks in tests/regression/mpi).
inline constexpr char kCoarseArrayLayoutOptimisation[] =
    " --set layout.units=2 --set interaction.max_order=3 --set interaction.evanescent_modes=1"
    " --set aep.irregular_frequencies=10 --set layout_optimise.starts=2"
    " --set ipopt.max_iterations=60 --set ipopt.tolerance=1e-6";

}  // namespace flapfarm_regression

#endif  // FLAPFARM_TESTS_REGRESSION_STUDIES_COARSE_SETTINGS_H_
