// The floating design problem (opt/floating_design_problem.h) on the coarse setting of
// floating_surrogate_bem_test.cc (platform panels 4 m, flap panels 3 m, 10 frequencies
// 0.16-1.78 rad/s, knots d = 30, 40, 50, 60 m): every objective's and the utilisation
// constraint's gradient against central differences of the problem itself, the knot model (the
// statics, mooring stiffness and steel splined in d) against the direct bridge at a knot and
// half way between knots, and its refusals.

#include "opt/floating_design_problem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "base/error.h"
#include "hydro/dynamics/flap_properties.h"
#include "opt/floating_surrogate.h"
#include "opt/floating_system_loads.h"

namespace flapfarm::opt {
namespace {

// The fixed points far below the differences' resolution (as floating_surrogate_bem_test.cc).
constexpr double kTightFixedPoint = 1e-13;
// Difference steps in physical units: d 1 cm (the splines' third derivative is piecewise
// constant, so the truncation is ~1e-9 relative), PTO 1e3 of ~1e7.
constexpr double kStepSeparation = 1e-2;  // [m]
constexpr double kStepPto = 1e3;          // [N m s/rad or N m/rad]
// AEP and steel are exact to the fixed points' tolerance (measured: AEP <= 1.2e-6 relative in d,
// the differences' truncation through the response; steel 1.1e-7). The design tension and the
// utilisation take two parts by central differences of the mooring equilibrium (cost's
// mean-state part, cost/line_tension.h, and the fairleads' move, kFairleadStep_m): measured
// <= 6.6e-6 relative (d) and <= 1.7e-6 (PTO); the bound leaves a factor ~15.
constexpr double kMaxGradientError = 1e-4;  // relative
// A derivative below this fraction of |f| / span is compared absolutely there (a flap's PTO
// stiffness near its optimum; the steel, which does not depend on the PTO).
constexpr double kGradientFloor = 1e-4;
// At a knot the problem is the bridge's own statics and steel: AEP to the rounding of the
// splines (exact at knots) and the same fixed point; design tension and steel within the bridge's
// own fixed-point tolerance (FloatingSystemLoadsInputs::tolerance 1e-3: the knot holds the next
// iterate's mooring stiffness and steel).
constexpr double kAtKnotAep = 1e-8;
constexpr double kAtKnotLoads = 2e-3;
// Half way between knots (d = 45 m): the splines of the statics, the mooring stiffnesses and the
// steel over 10 m knots against the bridge evaluated there, at the same surrogate coefficients.
// Measured: AEP 0.004 %, steel 0.097 %, design tension 0.041 % (at the knot d = 40 m: 0, 0,
// 3e-8); the bound is the surrogate's own 1 % output target
// (RefinementOptions::target_aep_relative_error).
constexpr double kHeldOutError = 0.01;

FloatingSystemLoadsInputs Inputs() {
  FloatingSystemLoadsInputs in;
  in.geometry.separation_m = 45.0;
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
  in.dynamics.drag_tolerance = kTightFixedPoint;
  in.dynamics.max_drag_iterations = 2000;
  in.pontoon_drag_tolerance = kTightFixedPoint;
  return in;
}

FloatingDesignSpace Space() {
  FloatingDesignSpace s;
  s.min_separation_m = 30.0;
  s.max_separation_m = 60.0;
  s.min_pto_damping_n_m_s_rad = 1e6;
  s.max_pto_damping_n_m_s_rad = 2e7;
  s.min_pto_stiffness_n_m_rad = -5e6;
  s.max_pto_stiffness_n_m_rad = 5e6;
  return s;
}

// RM5's 360 kW PTO rating over two flaps (cost's pto_rating_kw default): the cap is active in
// the 3.25 m bin, so its derivative is exercised.
hydro::RatedPowerOptions Rated() {
  hydro::RatedPowerOptions r;
  r.rated_power_w = 180e3;
  return r;
}

FloatingSystemSurrogate BuildSurrogate() {
  const FloatingSystemLoadsInputs base = Inputs();
  std::vector<FloatingSystemSample> samples;
  std::vector<double> omegas;
  for (int k = 0; k < 10; ++k) omegas.push_back(0.16 + 0.18 * k);
  for (double d : {30.0, 40.0, 50.0, 60.0}) {
    hydro::FloatingPlatformGeometry g = base.geometry;
    g.separation_m = d;
    const hydro::FloatingSystemModel model =
        hydro::BuildFloatingSystemModel(hydro::MakeFloatingSystem(g, base.flap_geometry));
    FloatingSystemSample s;
    s.separation_m = d;
    const hydro::SweepSummary sweep = hydro::SolveFloatingSystem(
        model, hydro::Environment{}, omegas, {0.0}, hydro::BemOptions{}, nullptr, &s.database);
    EXPECT_EQ(sweep.termination, hydro::Termination::kSuccess) << sweep.BriefReport();
    samples.push_back(std::move(s));
  }
  return FloatingSystemSurrogate::Build(samples);
}

struct Fixture {
  FloatingSystemSurrogate surrogate;
  std::unique_ptr<FloatingDesignProblem> problem;
};

const Fixture& Get() {
  static const Fixture* f = [] {
    auto* x = new Fixture;
    x->surrogate = BuildSurrogate();
    x->problem = std::make_unique<FloatingDesignProblem>(x->surrogate, Inputs(), Space(), Rated());
    return x;
  }();
  return *f;
}

TEST(FloatingDesignProblem, GradientsMatchCentralDifferences) {
  const FloatingDesignProblem& p = *Get().problem;
  FloatingDesign design;
  design.separation_m = 45.0;
  design.pto_damping_n_m_s_rad = {8e6, 1.2e7};
  design.pto_stiffness_n_m_rad = {2e6, -1e6};
  const Eigen::VectorXd u0 = p.Normalised(design);
  Eigen::VectorXd f0, g0;
  Eigen::MatrixXd fj, gj;
  ASSERT_TRUE(p.Evaluate(u0, &f0, &fj, &g0, &gj));
  Eigen::VectorXd f_plain, g_plain;
  ASSERT_TRUE(p.Evaluate(u0, &f_plain, nullptr, &g_plain, nullptr));
  // The Jet and the double evaluation are one code: the same values up to rounding.
  for (int q = 0; q < 3; ++q) EXPECT_NEAR(f_plain(q), f0(q), 1e-12 * std::abs(f0(q)));
  EXPECT_NEAR(g_plain(0), g0(0), 1e-12);
  std::printf("f = (%.8g MWh, %.8g t, %.8g kN), 1 - utilisation %.6g\n", -f0(0), f0(1), f0(2),
              g0(0));
  const FloatingDesignSpace s = Space();
  const double span[5] = {s.max_separation_m - s.min_separation_m,
                          s.max_pto_damping_n_m_s_rad - s.min_pto_damping_n_m_s_rad,
                          s.max_pto_damping_n_m_s_rad - s.min_pto_damping_n_m_s_rad,
                          s.max_pto_stiffness_n_m_rad - s.min_pto_stiffness_n_m_rad,
                          s.max_pto_stiffness_n_m_rad - s.min_pto_stiffness_n_m_rad};
  const char* names[4] = {"-AEP", "steel", "design tension", "1 - utilisation"};
  for (int k = 0; k < 5; ++k) {
    const double h = (k == 0 ? kStepSeparation : kStepPto) / span[k];
    Eigen::VectorXd up = u0, um = u0;
    up(k) += h;
    um(k) -= h;
    Eigen::VectorXd fp, fm, gp, gm;
    ASSERT_TRUE(p.Evaluate(up, &fp, nullptr, &gp, nullptr));
    ASSERT_TRUE(p.Evaluate(um, &fm, nullptr, &gm, nullptr));
    for (int q = 0; q < 4; ++q) {
      const double fd = q < 3 ? (fp(q) - fm(q)) / (2.0 * h) : (gp(0) - gm(0)) / (2.0 * h);
      const double an = q < 3 ? fj(q, k) : gj(0, k);
      const double value = q < 3 ? f0(q) : 1.0 - g0(0);
      std::printf("d %s / du_%d: analytic %.10g, central difference %.10g\n", names[q], k, an, fd);
      const double scale = std::max(std::abs(fd), kGradientFloor * std::abs(value));
      EXPECT_NEAR(an, fd, kMaxGradientError * scale) << names[q] << ", variable " << k;
    }
  }
}

TEST(FloatingDesignProblem, KnotModelIsTheBridgeAtKnotsAndCloseBetween) {
  const FloatingDesignProblem& p = *Get().problem;
  const KnotModelError at = p.MeasureKnotModelError(40.0);
  const KnotModelError between = p.MeasureKnotModelError(45.0);
  std::printf("knot model: %s\nknot model: %s\n", at.BriefReport().c_str(),
              between.BriefReport().c_str());
  EXPECT_LT(at.aep_relative, kAtKnotAep);
  EXPECT_LT(at.steel_mass_relative, kAtKnotLoads);
  EXPECT_LT(at.design_tension_relative, kAtKnotLoads);
  EXPECT_LT(between.aep_relative, kHeldOutError);
  EXPECT_LT(between.steel_mass_relative, kHeldOutError);
  EXPECT_LT(between.design_tension_relative, kHeldOutError);
}

TEST(FloatingDesignProblem, RefusesToLeaveTheSurrogatesRange) {
  const Fixture& f = Get();
  FloatingDesignSpace s = Space();
  s.max_separation_m = 61.0;
  try {
    FloatingDesignProblem p(f.surrogate, Inputs(), s, Rated());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "floating_design");
  }
  s = Space();
  s.max_pto_damping_n_m_s_rad = 0.5e6;
  try {
    FloatingDesignProblem p(f.surrogate, Inputs(), s, Rated());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "floating_design");
  }
}

}  // namespace
}  // namespace flapfarm::opt
