// The floating system's evaluation cost per design (issue 12's optimiser budget): the whole bridge
// opt::EvaluateFloatingSystem in double, and its climate energy (opt::FloatingClimateEnergy) in
// double and on Jets of the optimiser's six design variables, on the study's grid
// (studies/platform_mooring.toml: 18 frequencies for 3.5-40 s, platform panels 3 m; flap panels
// 2 m as its regression test) at d = 45 m over the PacWave South climate. The BEM is solved once
// before the benchmarks (~15 s) and is not timed.
//
//   build/bench/bench_floating --benchmark_filter=BM_ --benchmark_min_time=0.01

#include <benchmark/benchmark.h>
#include <ceres/jet.h>

#include <cmath>
#include <cstdio>

#include "hydro/dynamics/flap_properties.h"
#include "hydro/waves/climate_io.h"
#include "opt/floating_sea_response.h"
#include "opt/floating_system_loads.h"
#include "opt/jet_traits.h"

namespace flapfarm::opt {
namespace {

constexpr double kSeparation = 45.0;  // [m]

struct Setup {
  hydro::FloatingSystemMesh mesh;
  hydro::FloatingSystemModel model;
  hydro::FloatingSystemDatabase db;
  FloatingSystemLoadsInputs in;
  FloatingSystemLoads loads;  // the bridge's result, for the mechanics of the energy benchmarks
  hydro::FlapArray array;
  hydro::FloatingPlatform platform;
  PontoonDrag drag;
};

const Setup& Get() {
  static const Setup* s = [] {
    auto* x = new Setup;
    FloatingSystemLoadsInputs& in = x->in;
    in.geometry.separation_m = kSeparation;
    in.geometry.panel_size_m = 3.0;
    in.geometry.ballast_density_kg_m3 = 3000.0;
    in.flap_geometry.panel_size_m = 2.0;
    hydro::FlapProperties flap;
    hydro::SetMassProperties(127e3, 1.85e6, 0.0, -3.9, &flap);
    hydro::PtoSettings pto;
    pto.damping_n_m_s_rad = 1e7;
    in.array = hydro::FlapArray::Uniform(2, flap, pto);
    in.flap_mass.mass_kg = 127e3;
    in.flap_mass.centre_of_gravity_m = Eigen::Vector3d(0.0, 0.0, -3.9);
    in.flap_mass.inertia_about_cg_kg_m2.diagonal() = Eigen::Vector3d(4.4e6, 1.85e6, 3.5e6);
    in.environment.depth_m = 70.0;
    in.spectrum.kind = hydro::SpectrumKind::kPiersonMoskowitz;
    const hydro::OccurrenceTable table = hydro::MarginalOverDirection(hydro::ReadClimateFile(
        std::string(FLAPFARM_SOURCE_DIR) + "/studies/sites/pacwave_south.climate"));
    for (int i = 0; i < table.HsCount(); ++i) {
      for (int j = 0; j < table.TeCount(); ++j) {
        const double p = table.At(0, i, j);
        if (p > 0.0) in.climate.push_back({table.hs.centres[i], table.te.centres[j], p});
      }
    }
    in.storm_hs_m = 12.49;  // the study's design storm (Dunkle et al. 2020)
    in.storm_te_s = 16.68;
    in.spread.water_depth_m = 70.0;
    in.spread.fairlead_depth_m = 8.0;
    in.mooring.load.current_drag_area_m2 = 740.0;
    in.pontoon_drag_coefficient = 2.0;
    x->mesh = hydro::MakeFloatingSystem(in.geometry, in.flap_geometry);
    x->model = hydro::BuildFloatingSystemModel(x->mesh);
    std::vector<double> omegas;
    const double w0 = 2 * M_PI / 40.0, w1 = 2 * M_PI / 3.5;
    for (int k = 0; k < 18; ++k) omegas.push_back(w0 + (w1 - w0) * k / 17);
    hydro::SolveFloatingSystem(x->model, in.environment, omegas, {0.0}, hydro::BemOptions{},
                               nullptr, &x->db);
    const FloatingSystemLoadsSummary summary =
        EvaluateFloatingSystem(x->mesh, x->model, x->db, in, &x->loads);
    std::printf("setup: %zu climate bins, %d panels; bridge %s\n", in.climate.size(),
                x->mesh.mesh.PanelCount(), summary.BriefReport().c_str());
    x->array = in.array;
    std::string error;
    FloatingMechanicsInputs(in.geometry, x->loads.statics, x->loads.mooring.linearisation.stiffness,
                            &x->array, &x->platform, &error);
    x->drag.length_m = in.geometry.PontoonLength();
    x->drag.width_m = in.geometry.pontoon_width_m;
    x->drag.drag_coefficient = in.pontoon_drag_coefficient;
    return x;
  }();
  return *s;
}

void BM_EvaluateFloatingSystem(benchmark::State& state) {
  const Setup& s = Get();
  for (auto _ : state) {
    FloatingSystemLoads loads;
    benchmark::DoNotOptimize(EvaluateFloatingSystem(s.mesh, s.model, s.db, s.in, &loads));
  }
}
BENCHMARK(BM_EvaluateFloatingSystem)->Unit(benchmark::kMillisecond);

template <typename T>
void BM_ClimateEnergy(benchmark::State& state) {
  const Setup& s = Get();
  const auto grid = FloatingSystemGrid<T>(s.model, s.db, &s.db, [](double v, double dv) {
    T t(v);
    if constexpr (!std::is_same_v<T, double>) t.v[0] = dv;  // any derivative part will do
    return t;
  });
  hydro::SystemMechanics<T> mech =
      hydro::FloatingPlatformMechanics<T>(s.array, s.platform, s.in.environment);
  for (int i = 0; i < 2; ++i) {
    if constexpr (std::is_same_v<T, double>) {
      mech.pto_damping[i] = 1e7;
    } else {
      mech.pto_damping[i] = T(1e7, 2 + i);
    }
  }
  for (auto _ : state) {
    T energy;
    std::string error;
    benchmark::DoNotOptimize(FloatingClimateEnergy<T>(grid, mech, s.in.climate, s.in.spectrum,
                                                      s.db.hydro.omegas, s.in.dynamics, s.drag,
                                                      &energy, &error));
  }
}
BENCHMARK_TEMPLATE(BM_ClimateEnergy, double)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_ClimateEnergy, ceres::Jet<double, 6>)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace flapfarm::opt

BENCHMARK_MAIN();
