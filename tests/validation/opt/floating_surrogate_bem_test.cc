// The floating system's surrogate (opt/floating_surrogate.h) against the direct coupled BEM at a
// separation it was not built from, on the coarse setting of floating_system_loads_test.cc
// (platform panels 4 m, flap panels 3 m, 10 frequencies 0.16-1.78 rad/s): built from d = 30, 40,
// 50, 60 m, held out at 45 m (~11 s). It reproduces its samples, its d-derivative is the
// derivative of its values, its coefficients are close to the BEM's where the knots resolve the
// waves, and the bridge (opt::EvaluateFloatingSystem) on it gives the held-out design's AEP,
// design tension and steel mass.

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "base/error.h"
#include "hydro/dynamics/flap_properties.h"
#include "opt/floating_sea_response.h"
#include "opt/floating_surrogate.h"
#include "opt/floating_system_loads.h"
#include "opt/jet_traits.h"

namespace flapfarm::opt {
namespace {

constexpr double kHeldOut = 45.0;  // [m]
// The splines interpolate their samples: rounding only.
constexpr double kAtKnots = 1e-12;
// Held-out coefficient errors (relative, see FloatingSurrogateError) over the frequencies whose
// waves the 10 m knot spacing resolves: omega <= 0.9 rad/s (periods >= 7 s, the band of the
// two-flap surrogate's 3 % target in opt/surrogate.h; wavelength >= 77 m, ~8 knot spacings).
// Measured on this setting: radiation 0.80 %, X 2.97 %, flap force rows 5.9 % (largest at the
// lowest frequency), Kochin 2.0 %. Above it the errors grow with the frequency (1.06 rad/s: 13 %,
// 12 %, 46 %, 12 %; 1.78 rad/s: 280 %), which needs denser knots; the bridge test below covers
// the whole grid through what it computes.
constexpr double kMaxResolvedOmega = 0.9;  // [rad/s]
constexpr double kMaxCoefficientError = 0.04;
constexpr double kMaxFlapForceError = 0.08;
// The bridge's outputs on the surrogate against the bridge on the BEM at the held-out separation,
// over the whole grid (the storm and the climate bins); measured AEP 0.40 %, design tension
// 0.55 %, steel 0.20 %. The bound is the two-flap surrogate's default AEP target (1 %,
// RefinementOptions::target_aep_relative_error); the loads get the same.
constexpr double kMaxOutputError = 0.01;
// d/dd against central differences of At with step kStep: the spline's third derivative is
// piecewise constant, so the error is rounding over the step (values ~1e7, step 1e-3 m).
constexpr double kStep = 1e-3;                // [m]
constexpr double kMaxDerivativeError = 1e-6;  // relative to the block's largest derivative
// The Jet gradient test: fixed points converged far below the differences' resolution; the
// difference steps (d: 1 cm, the spline's third derivative is constant between knots, so the
// central difference's truncation error is ~1e-9 relative; PTO: 1e3 of ~1e7 N m s/rad); the Jet
// and the double evaluation are the same code, so their values agree to rounding.
constexpr double kTightFixedPoint = 1e-13;
constexpr double kStepSeparation = 1e-2;  // [m]
constexpr double kExactValue = 1e-12;
// Measured: energy d 2.4e-6 (the difference's truncation through the response), PTO <= 7e-9;
// drift d 4e-8, PTO <= 3e-9.
constexpr double kMaxGradientError = 1e-5;  // relative
// A derivative whose magnitude is below this fraction of energy / x is compared absolutely there
// (the PTO stiffness of a flap near its optimum).
constexpr double kGradientFloor = 1e-3;
// The design tension's gradient takes the mean state's part by cost's central differences of the
// equilibrium at F (1 +- 1e-4) (cost/line_tension.h), so it is not exact to rounding: measured
// 2.4e-6 (d) and <= 1.2e-6 (PTO) relative; the bound leaves a factor ~40.
constexpr double kMaxTensionGradientError = 1e-4;

FloatingSystemLoadsInputs Inputs(double d) {
  FloatingSystemLoadsInputs in;
  in.geometry.separation_m = d;
  in.geometry.panel_size_m = 4.0;
  in.geometry.ballast_density_kg_m3 = 3000.0;
  in.flap_geometry.panel_size_m = 3.0;
  hydro::FlapProperties flap;
  hydro::SetMassProperties(127e3, 1.85e6, 0.0, -3.9, &flap);
  hydro::PtoSettings pto;
  pto.damping_n_m_s_rad = 1e7;
  in.array = hydro::FlapArray::Uniform(2, flap, pto);
  in.flap_mass.mass_kg = 127e3;
  in.flap_mass.centre_of_gravity_m = Eigen::Vector3d(0.0, 0.0, -3.9);
  in.flap_mass.inertia_about_cg_kg_m2.diagonal() = Eigen::Vector3d(4.4e6, 1.85e6, 3.5e6);
  in.climate = {{1.75, 8.5, 0.6}, {3.25, 10.5, 0.4}};
  in.storm_hs_m = 12.49;  // the study's design storm (Dunkle et al. 2020)
  in.storm_te_s = 16.68;
  in.spread.fairlead_depth_m = 8.0;
  in.mooring.load.current_drag_area_m2 = 740.0;  // studies/platform_mooring.toml's derivation
  in.pontoon_drag_coefficient = 2.0;
  return in;
}

struct Bem {
  hydro::FloatingSystemMesh mesh;
  hydro::FloatingSystemModel model;
  FloatingSystemSample sample;
};

Bem Solve(double d) {
  Bem b;
  const FloatingSystemLoadsInputs in = Inputs(d);
  b.mesh = hydro::MakeFloatingSystem(in.geometry, in.flap_geometry);
  b.model = hydro::BuildFloatingSystemModel(b.mesh);
  std::vector<double> omegas;
  for (int k = 0; k < 10; ++k) omegas.push_back(0.16 + 0.18 * k);
  b.sample.separation_m = d;
  const hydro::SweepSummary sweep =
      hydro::SolveFloatingSystem(b.model, hydro::Environment{}, omegas, {0.0}, hydro::BemOptions{},
                                 nullptr, &b.sample.database);
  EXPECT_EQ(sweep.termination, hydro::Termination::kSuccess) << sweep.BriefReport();
  return b;
}

struct Fixture {
  std::vector<FloatingSystemSample> samples;
  Bem held_out;
  FloatingSystemSurrogate surrogate;
};

const Fixture& Get() {
  static const Fixture* f = [] {
    auto* x = new Fixture;
    for (double d : {30.0, 40.0, 50.0, 60.0}) x->samples.push_back(Solve(d).sample);
    x->held_out = Solve(kHeldOut);
    x->surrogate = FloatingSystemSurrogate::Build(x->samples);
    return x;
  }();
  return *f;
}

double MaxRelative(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  const double scale = b.cwiseAbs().maxCoeff();
  return scale > 0.0 ? (a - b).cwiseAbs().maxCoeff() / scale : (a - b).cwiseAbs().maxCoeff();
}

TEST(FloatingSurrogate, ReproducesItsSamples) {
  const Fixture& f = Get();
  for (const FloatingSystemSample& s : f.samples) {
    hydro::FloatingSystemDatabase db;
    f.surrogate.At(s.separation_m, &db);
    for (size_t w = 0; w < db.hydro.omegas.size(); ++w) {
      EXPECT_LT(MaxRelative(db.hydro.added_mass[w], s.database.hydro.added_mass[w]), kAtKnots);
      EXPECT_LT(MaxRelative(db.hydro.excitation[w], s.database.hydro.excitation[w]), kAtKnots);
      EXPECT_LT(MaxRelative(db.bodies.damping[w], s.database.bodies.damping[w]), kAtKnots);
      EXPECT_LT(MaxRelative(db.kochin[w].radiation, s.database.kochin[w].radiation), kAtKnots);
    }
  }
}

TEST(FloatingSurrogate, DerivativeIsTheDerivativeOfItsValues) {
  const Fixture& f = Get();
  hydro::FloatingSystemDatabase db, d_db, plus, minus;
  f.surrogate.At(kHeldOut, &db, &d_db);
  f.surrogate.At(kHeldOut + kStep, &plus);
  f.surrogate.At(kHeldOut - kStep, &minus);
  for (size_t w = 0; w < db.hydro.omegas.size(); ++w) {
    auto fd = [&](const Eigen::MatrixXcd& p, const Eigen::MatrixXcd& m) {
      return Eigen::MatrixXcd((p - m) / (2.0 * kStep));
    };
    EXPECT_LT(MaxRelative(fd(plus.hydro.added_mass[w].cast<std::complex<double>>(),
                             minus.hydro.added_mass[w].cast<std::complex<double>>()),
                          d_db.hydro.added_mass[w].cast<std::complex<double>>()),
              kMaxDerivativeError);
    EXPECT_LT(MaxRelative(fd(plus.hydro.excitation[w], minus.hydro.excitation[w]),
                          d_db.hydro.excitation[w]),
              kMaxDerivativeError);
    EXPECT_LT(MaxRelative(fd(plus.bodies.excitation[w], minus.bodies.excitation[w]),
                          d_db.bodies.excitation[w]),
              kMaxDerivativeError);
    EXPECT_LT(MaxRelative(fd(plus.kochin[w].radiation, minus.kochin[w].radiation),
                          d_db.kochin[w].radiation),
              kMaxDerivativeError);
  }
}

TEST(FloatingSurrogate, MatchesTheBemAtAHeldOutSeparation) {
  const Fixture& f = Get();
  for (double omega : f.held_out.sample.database.hydro.omegas) {
    std::printf(
        "held out: %s\n",
        MeasureFloatingSurrogateError(f.surrogate, f.held_out.sample, omega).BriefReport().c_str());
  }
  const FloatingSurrogateError e =
      MeasureFloatingSurrogateError(f.surrogate, f.held_out.sample, kMaxResolvedOmega);
  EXPECT_LT(e.radiation_relative, kMaxCoefficientError);
  EXPECT_LT(e.excitation_relative, kMaxCoefficientError);
  EXPECT_LT(e.body_force_relative, kMaxFlapForceError);
  EXPECT_LT(e.kochin_relative, kMaxCoefficientError);
}

TEST(FloatingSurrogate, TheBridgeOnItGivesTheHeldOutDesign) {
  const Fixture& f = Get();
  FloatingBridgeError e;
  const FloatingSystemLoadsSummary s =
      MeasureFloatingBridgeError(f.surrogate, f.held_out.sample, f.held_out.mesh, f.held_out.model,
                                 Inputs(kHeldOut), &e, kMaxResolvedOmega);
  ASSERT_EQ(s.termination, cost::Termination::kConverged) << s.BriefReport();
  std::printf("bridge, surrogate vs BEM: %s\n", e.BriefReport().c_str());
  EXPECT_EQ(e.separation_m, kHeldOut);
  EXPECT_LT(e.aep_relative, kMaxOutputError);
  EXPECT_LT(e.design_tension_relative, kMaxOutputError);
  EXPECT_LT(e.steel_mass_relative, kMaxOutputError);
  EXPECT_LT(e.coefficients.radiation_relative, kMaxCoefficientError);
}

TEST(FloatingSurrogate, TransformRateIsTheTransformsChangeWithSeparation) {
  auto model_at = [](double d) {
    const FloatingSystemLoadsInputs in = Inputs(d);
    return hydro::BuildFloatingSystemModel(
        hydro::MakeFloatingSystem(in.geometry, in.flap_geometry));
  };
  const hydro::FloatingSystemModel at_45 = model_at(kHeldOut), at_50 = model_at(50.0);
  const Eigen::MatrixXd rate = FloatingTransformRate(at_45);
  // The transform is affine in d (hinges at x_i = (i - (N - 1) / 2) d): exact up to rounding.
  EXPECT_LT((at_50.transform - at_45.transform - (50.0 - kHeldOut) * rate).cwiseAbs().maxCoeff(),
            kAtKnots * at_50.transform.cwiseAbs().maxCoeff());
  EXPECT_GT(rate.cwiseAbs().maxCoeff(), 0.0);
}

// The bridge's pieces on Jets of (d, b_front, b_back, k_front, k_back) against central differences
// of the same functions in double: the climate energy (FloatingClimateEnergy, the bridge's AEP),
// the storm's mean drift force 2 sum_k w_k S_k D_k (the drift coefficients of the coupled motions
// on the drift form, whose d-derivative is DriftQuadraticFormRate) and the worst line's design
// tension in the storm (cost::AnalyseCoupledMooring; on Jets DesignTension, the chain rule through
// the tension's own gradient). d enters through the surrogate's coefficients, the force rows'
// transform and the Kochin functions; the Jets differentiate the flaps' and the pontoon's drag
// fixed points by the implicit-function theorem (opt/floating_sea_response.h), the differences
// re-solve them. The platform's statics, the mooring stiffness in the response, the hinge
// positions and the pontoon length are held at d = 45 m in both (the partial derivative at a
// frozen outer fixed point; the bridge's steel and mooring fixed points are not differentiated).
TEST(FloatingSurrogate, JetGradientsOfEnergyDriftAndDesignTensionMatchCentralDifferences) {
  using J = ceres::Jet<double, 5>;
  const Fixture& f = Get();
  FloatingSystemLoadsInputs in = Inputs(kHeldOut);
  in.dynamics.drag_tolerance = kTightFixedPoint;
  in.dynamics.max_drag_iterations = 2000;
  hydro::FloatingSystemDatabase db0;
  f.surrogate.At(kHeldOut, &db0);
  FloatingSystemLoads e;
  ASSERT_EQ(EvaluateFloatingSystem(f.held_out.mesh, f.held_out.model, db0, in, &e).termination,
            cost::Termination::kConverged);
  hydro::FlapArray array = in.array;
  hydro::FloatingPlatform platform;
  std::string error;
  ASSERT_TRUE(FloatingMechanicsInputs(in.geometry, e.statics, e.mooring.linearisation.stiffness,
                                      &array, &platform, &error))
      << error;
  PontoonDrag drag;
  drag.length_m = in.geometry.PontoonLength();
  drag.width_m = in.geometry.pontoon_width_m;
  drag.drag_coefficient = in.pontoon_drag_coefficient;
  drag.tolerance = kTightFixedPoint;
  std::vector<int> column_of_line;
  const cost::MooringSystem moorings =
      cost::BuildMooringSpread(ColumnFairleads(in.geometry, in.spread, &column_of_line), in.line);
  const hydro::WaveSpectrum storm =
      hydro::WaveSpectrum::FromEnergyPeriod(in.spectrum, in.storm_hs_m, in.storm_te_s);
  const Eigen::MatrixXd rate = FloatingTransformRate(f.held_out.model);
  const std::vector<double>& omega = db0.hydro.omegas;
  const std::vector<double> weight = hydro::TrapezoidWeights(omega);
  const double structure_surge_mass = e.statics.mass(0, 0);
  const double x0[5] = {kHeldOut, 8e6, 1.2e7, 2e6, -1e6};
  const double step[5] = {kStepSeparation, 1e3, 1e3, 1e3, 1e3};

  // (energy [Wh], mean drift force [N], design tension [N]) on the coefficients `db` (and d_db:
  // their d-derivative, null in double) with the model's transform `model`.
  auto pieces = [&](const auto& x, const hydro::FloatingSystemModel& model,
                    const hydro::FloatingSystemDatabase& db,
                    const hydro::FloatingSystemDatabase* d_db, const auto& lift) {
    using T = std::decay_t<decltype(x[0])>;
    const auto grid = FloatingSystemGrid<T>(model, db, d_db, lift);
    hydro::SystemMechanics<T> mech =
        hydro::FloatingPlatformMechanics<T>(array, platform, in.environment);
    for (int i = 0; i < 2; ++i) {
      mech.pto_damping[i] = x[1 + i];
      mech.pto_stiffness[i] = x[3 + i];
    }
    std::array<T, 3> out;
    std::string why;
    EXPECT_TRUE(FloatingClimateEnergy<T>(grid, mech, in.climate, in.spectrum, omega, in.dynamics,
                                         drag, &out[0], &why))
        << why;
    const FloatingSeaResponse<T> r =
        RespondInSea(grid, mech, storm, omega, in.dynamics, drag, weight);
    EXPECT_NE(r.summary.termination, hydro::DynamicsTermination::kNumericalFailure);
    const T surge_mass = lift(structure_surge_mass + db.hydro.added_mass[0](0, 0),
                              d_db != nullptr ? d_db->hydro.added_mass[0](0, 0) : 0.0);
    std::vector<T> drift;
    const cost::CoupledMooringCase mc = StormMooringCase(
        omega, r.density, r.solutions, SurgeDriftForms<T>(db, d_db, 0, in.environment, lift),
        surge_mass, 2, &drift);
    out[1] = T(0.0);
    for (size_t w = 0; w < omega.size(); ++w) out[1] += (2.0 * weight[w] * r.density[w]) * drift[w];
    cost::CoupledMooringResult result;
    const cost::MooringSummary s =
        cost::AnalyseCoupledMooring(moorings, mc, in.mooring, in.catenary, &result);
    EXPECT_EQ(s.termination, cost::Termination::kConverged) << s.message;
    if constexpr (std::is_same_v<T, double>) {
      out[2] = result.design_tension_n;
    } else {
      out[2] = DesignTension(result, r.solutions, drift, surge_mass, 2);
    }
    return out;
  };
  auto in_double = [&](const double* x) {
    hydro::FloatingSystemDatabase db;
    f.surrogate.At(x[0], &db);
    hydro::FloatingSystemModel model = f.held_out.model;
    model.transform += (x[0] - kHeldOut) * rate;
    return pieces(x, model, db, nullptr, [](double v, double) { return v; });
  };

  hydro::FloatingSystemDatabase db, d_db;
  f.surrogate.At(kHeldOut, &db, &d_db);
  J xj[5];
  for (int k = 0; k < 5; ++k) xj[k] = J(x0[k], k);
  const std::array<J, 3> jets = pieces(xj, f.held_out.model, db, &d_db, [](double v, double dv) {
    J j(v);
    j.v[0] = dv;
    return j;
  });
  const std::array<double, 3> values = in_double(x0);
  const char* names[3] = {"energy [Wh]", "drift [N]", "design tension [N]"};
  const double tolerance[3] = {kMaxGradientError, kMaxGradientError, kMaxTensionGradientError};
  for (int q = 0; q < 3; ++q) {
    EXPECT_NEAR(jets[q].a, values[q], kExactValue * std::abs(values[q])) << names[q];
  }
  EXPECT_GT(values[1], 0.0);  // the drift pushes along the waves
  for (int k = 0; k < 5; ++k) {
    double xp[5], xm[5];
    std::copy(x0, x0 + 5, xp);
    std::copy(x0, x0 + 5, xm);
    xp[k] += step[k];
    xm[k] -= step[k];
    const std::array<double, 3> p = in_double(xp), m = in_double(xm);
    for (int q = 0; q < 3; ++q) {
      const double fd = (p[q] - m[q]) / (2.0 * step[k]);
      std::printf("d %s / d x_%d: jet %.10g, central difference %.10g\n", names[q], k, jets[q].v[k],
                  fd);
      // Relative to the derivative, floored at kGradientFloor of value / x.
      const double scale = std::max(std::abs(fd), kGradientFloor * std::abs(values[q] / x0[k]));
      EXPECT_NEAR(jets[q].v[k], fd, tolerance[q] * scale) << names[q] << ", variable " << k;
    }
  }
}

TEST(FloatingSurrogate, RefusesWhatItCannotModel) {
  const Fixture& f = Get();
  hydro::FloatingSystemDatabase db;
  auto key_of = [&](auto&& call) {
    try {
      call();
    } catch (const InputError& error) {
      return error.key();
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(key_of([&] { f.surrogate.At(29.0, &db); }), "separation_m");
  EXPECT_EQ(key_of([&] { f.surrogate.At(61.0, &db); }), "separation_m");
  std::vector<FloatingSystemSample> two(f.samples.begin(), f.samples.begin() + 2);
  EXPECT_EQ(key_of([&] { FloatingSystemSurrogate::Build(two); }), "floating_surrogate");
  std::vector<FloatingSystemSample> twice = f.samples;
  twice.push_back(f.samples.front());
  EXPECT_EQ(key_of([&] { FloatingSystemSurrogate::Build(twice); }), "floating_surrogate");
}

}  // namespace
}  // namespace flapfarm::opt
