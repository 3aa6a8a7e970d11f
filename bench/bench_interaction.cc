// The array interaction model (hydro/interaction): one layout solve of 10 coarse flaps at one
// frequency, in double and with Jets for the gradient with respect to every flap's x, y and
// orientation (issue 14's targets are for 20 frequencies and the whole climate: this is the
// per-frequency kernel). The flap's characteristics come from one BEM solve in the set-up.
//
//   bench_interaction [--benchmark_filter=...]

#include <benchmark/benchmark.h>
#include <ceres/jet.h>

#include <string>
#include <vector>

#include "hydro/interaction/bem_characteristics.h"
#include "hydro/interaction/interaction_solver.h"
#include "hydro/mesh/mesh_io.h"
#include "opt/jet_traits.h"

namespace flapfarm::hydro {
namespace {

constexpr int kFlaps = 10;

const BodyCharacteristics& Flap(int order, int evanescent) {
  static std::vector<std::pair<std::pair<int, int>, BodyCharacteristics>> cache;
  for (const auto& entry : cache) {
    if (entry.first == std::make_pair(order, evanescent)) return entry.second;
  }
  Environment env;
  env.depth_m = 70.0;
  Mesh single;
  single.bodies.push_back(ReadMeshFile(std::string(FLAPFARM_TEST_DATA_DIR) +
                                       "/reference/peers_single_flap/meshes/flap_coarse_x0.gdf"));
  BemSummary summary;
  cache.push_back({{order, evanescent},
                   BodyCharacteristicsFromBem(single, {HingePitchMode(single, 0, 0.0, -8.9)}, env,
                                              MakePartialWaveBasis(0.9, env, order, evanescent),
                                              CircumscribingRadius(single) * 1.0001, BemOptions{},
                                              nullptr, &summary)});
  return cache.back().second;
}

// Two staggered rows of five, 30 m apart along y, 40 m between rows.
template <typename T>
std::vector<ArrayBody<T>> Layout() {
  std::vector<ArrayBody<T>> bodies;
  for (int k = 0; k < kFlaps; ++k) {
    const double x = 40.0 * (k / 5), y = 30.0 * (k % 5) + 15.0 * (k / 5);
    bodies.push_back({0, T(x), T(y), T(0.0)});
  }
  return bodies;
}

void BM_TenFlapLayout(benchmark::State& state) {
  const BodyCharacteristics& flap =
      Flap(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const std::vector<ArrayBody<double>> bodies = Layout<double>();
  for (auto _ : state) {
    ArraySolution<double> s;
    benchmark::DoNotOptimize(SolveArray({flap}, bodies, {0.0}, &s));
  }
  state.counters["unknowns"] = kFlaps * flap.basis.Size();
}
BENCHMARK(BM_TenFlapLayout)->Args({4, 2})->Args({6, 6})->Unit(benchmark::kMillisecond);

void BM_TenFlapLayoutGradient(benchmark::State& state) {
  using Jet = ceres::Jet<double, 3 * kFlaps>;
  const BodyCharacteristics& flap =
      Flap(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  std::vector<ArrayBody<Jet>> bodies = Layout<Jet>();
  for (int k = 0; k < kFlaps; ++k) {
    bodies[k].x.v[3 * k] = 1.0;
    bodies[k].y.v[3 * k + 1] = 1.0;
    bodies[k].orientation.v[3 * k + 2] = 1.0;
  }
  for (auto _ : state) {
    ArraySolution<Jet> s;
    benchmark::DoNotOptimize(SolveArray({flap}, bodies, {0.0}, &s));
  }
  state.counters["unknowns"] = kFlaps * flap.basis.Size();
}
BENCHMARK(BM_TenFlapLayoutGradient)->Args({4, 2})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace flapfarm::hydro

BENCHMARK_MAIN();
