// Time per frequency of the BEM (assembly + LU + all right-hand sides) against panel count, for a
// single flap and a pair 45 m apart, deep water and 70 m (depth_m 0: deep), heading 0, on 1 and
// 2 threads; issue 4's speed case (the fine reference pair, deep and 70 m, 1 and 2 threads, with
// and without the mirror planes); issue 13's dense LU (LAPACK against Eigen) and arrays of 5 to
// 50 coarse flaps at general positions (dense LU against GMRES with compressed coupling).
// Run: build/bench/bench_bem (scripts/run-bench.sh); figures in BENCHMARKS.md.

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <Eigen/LU>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <string>

#include "hydro/bem/bem_solver.h"
#include "hydro/bem/dense_lu.h"
#include "hydro/database/hydro_database.h"
#include "hydro/mesh/mesh_generators.h"
#include "hydro/mesh/mesh_io.h"
#include "hydro/mesh/mesh_transform.h"

namespace flapfarm::hydro {
namespace {

// Panel sizes giving about 300, 600, 1200, 2400 panels per flap.
double PanelSizeFor(int panels_per_flap) {
  switch (panels_per_flap) {
    case 300:
      return 1.4;
    case 600:
      return 1.0;
    case 1200:
      return 0.7;
    default:
      return 0.5;
  }
}

// User CPU time of the whole process (every thread) [s].
double UserSeconds() {
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + 1e-6 * usage.ru_utime.tv_usec;
}

// Times SolveFrequency at T = 8 s, heading 0, and records the panel count, the assembly and
// solve times and the process's user CPU time as counters; returns the last summary.
BemSummary TimeOneFrequency(benchmark::State& state, const Mesh& mesh,
                            const std::vector<Mode>& modes, const Environment& env,
                            const BemOptions& options) {
  BemSummary summary;
  double user = 0.0;
  for (auto _ : state) {
    FrequencyResult result;
    const double user0 = UserSeconds();
    summary = SolveFrequency(mesh, modes, env, 2 * M_PI / 8.0, {0.0}, options, &result);
    user = UserSeconds() - user0;
    benchmark::DoNotOptimize(result.added_mass.data());
  }
  state.counters["panels"] = mesh.PanelCount();
  state.counters["assembly_s"] = summary.assembly_time_s;
  state.counters["solve_s"] = summary.solve_time_s;
  state.counters["user_s"] = user;
  return summary;
}

void BM_SolveFrequency(benchmark::State& state) {
  const int per_flap = static_cast<int>(state.range(0));
  const int flaps = static_cast<int>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  const int depth = static_cast<int>(state.range(3));
  FlapGeometry fg;
  fg.panel_size_m = PanelSizeFor(per_flap);
  fg.add_lid = false;  // the wetted panels only, as BENCHMARKS.md's history and the peers' timings
  Mesh mesh;
  std::vector<Mode> modes;
  if (flaps == 1) {
    mesh.bodies.push_back(MakeFlap(fg).body);
    modes.push_back(HingePitchMode(mesh, 0, 0.0, -fg.hinge_depth_m));
  } else {
    mesh = MeshOf(MakeFlapPair(fg, 45.0));
    modes = {HingePitchMode(mesh, 0, -22.5, -fg.hinge_depth_m),
             HingePitchMode(mesh, 1, 22.5, -fg.hinge_depth_m)};
  }
  Environment env;
  env.depth_m = depth > 0 ? static_cast<double>(depth) : std::numeric_limits<double>::infinity();
  BemOptions options;
  options.threads = threads;
  TimeOneFrequency(state, mesh, modes, env, options);
}

// Issue 4's speed-case mesh: two copies of peers_single_flap/meshes/flap_fine_x0.gdf 45 m
// apart (flap centres at x = -22.5 and 22.5 m). False, with the benchmark marked skipped, when
// the mesh is absent from tests/data.
bool FinePairMesh(benchmark::State& state, Mesh* mesh) {
  const std::string path =
      std::string(FLAPFARM_TEST_DATA_DIR) + "/reference/peers_single_flap/meshes/flap_fine_x0.gdf";
  if (!std::ifstream(path).good()) {
    state.SkipWithError("reference mesh absent");
    return false;
  }
  const Body flap = ReadMeshFile(path);
  mesh->bodies.push_back(PlacedCopy(flap, -22.5, "front_flap"));
  mesh->bodies.push_back(PlacedCopy(flap, 22.5, "back_flap"));
  return true;
}

// Issue 4's speed case: two copies of peers_single_flap/meshes/flap_fine_x0.gdf (1208 panels
// each) 45 m apart, hinge pitch of each, heading 0, T = 8 s; range(0): depth [m] (0: deep
// water), range(1): threads, range(2): 1 with the mirror planes (default), 0 without
// (use_symmetry = false). Skipped when the shared reference folder is absent.
void BM_FinePairOfFlaps(benchmark::State& state) {
  Mesh mesh;
  if (!FinePairMesh(state, &mesh)) return;
  const std::vector<Mode> modes = {HingePitchMode(mesh, 0, -22.5, -8.9),
                                   HingePitchMode(mesh, 1, 22.5, -8.9)};
  Environment env;
  env.depth_m = state.range(0) > 0 ? static_cast<double>(state.range(0))
                                   : std::numeric_limits<double>::infinity();
  BemOptions options;
  options.threads = static_cast<int>(state.range(1));
  options.use_symmetry = state.range(2) != 0;
  const BemSummary summary = TimeOneFrequency(state, mesh, modes, env, options);
  state.counters["symmetry"] = summary.used_symmetry ? 1 : 0;
}

// Peak resident memory of the process so far [MB] (ru_maxrss; run one case per process to read
// it per case).
double PeakResidentMb() {
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

// Issue 13: the LU of 2416 complex unknowns (the fine pair without mirror planes): Eigen's
// PartialPivLU in double (range(0) = 0) and single (1) precision, LAPACK zgetrf (2) and cgetrf (3)
// through DenseLu; range(1): threads. A random well-conditioned matrix (fixed seed): the LU's
// cost does not depend on the entries.
void BM_DenseLu(benchmark::State& state) {
  const int n = 2416;
  const int kind = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXcd a(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) a(i, j) = std::complex<double>(u(rng), u(rng));
  }
  a.diagonal().array() += 2.0 * std::sqrt(double(n));
  const int saved = Eigen::nbThreads();
  Eigen::setNbThreads(threads);
  double user = 0.0;
  for (auto _ : state) {
    const double user0 = UserSeconds();
    if (kind == 0) {
      const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(a);
      benchmark::DoNotOptimize(lu.matrixLU().data());
    } else if (kind == 1) {
      const Eigen::PartialPivLU<Eigen::MatrixXcf> lu(a.cast<std::complex<float>>());
      benchmark::DoNotOptimize(lu.matrixLU().data());
    } else {
      DenseLu lu;
      benchmark::DoNotOptimize(lu.Compute(a, kind == 3, threads));
    }
    user = UserSeconds() - user0;
  }
  Eigen::setNbThreads(saved);
  state.counters["user_s"] = user;
  state.SetLabel(kind == 0   ? "Eigen PartialPivLU complex<double>"
                 : kind == 1 ? "Eigen PartialPivLU complex<float>"
                 : kind == 2 ? "LAPACK zgetrf (" + DenseLuBackend() + ")"
                             : "LAPACK cgetrf (" + DenseLuBackend() + ")");
}

BENCHMARK(BM_DenseLu)
    ->ArgNames({"kind", "threads"})
    ->ArgsProduct({{0, 1, 2, 3}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

// Issue 13's arrays: `count` copies of the coarse 302-panel box flap
// (peers_single_flap/meshes/flap_coarse_x0.gdf) on a jittered grid (32 m along x, 30 m along y,
// each position moved by up to 4 m in x and y, fixed seed): general positions with no mirror
// plane, every flap at least 4 m from the next. One hinge-pitch mode per flap.
bool FlapArrayMesh(benchmark::State& state, int count, Mesh* mesh, std::vector<Mode>* modes) {
  const std::string path = std::string(FLAPFARM_TEST_DATA_DIR) +
                           "/reference/peers_single_flap/meshes/flap_coarse_x0.gdf";
  if (!std::ifstream(path).good()) {
    state.SkipWithError("reference mesh absent");
    return false;
  }
  const Body flap = ReadMeshFile(path);
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> jitter(-4.0, 4.0);
  for (int k = 0; k < count; ++k) {
    const double x = 32.0 * (k % columns) + jitter(rng), y = 30.0 * (k / columns) + jitter(rng);
    Body b = flap;
    b.name = "flap" + std::to_string(k);
    TranslateBody(Eigen::Vector3d(x, y, 0.0), &b);
    mesh->bodies.push_back(b);
    modes->push_back(HingePitchMode(*mesh, k, x, -8.9));
  }
  return true;
}

// One frequency (T = 8 s, heading 0, 70 m) of an array of range(0) flaps; range(1): 0 dense LU,
// 1 GMRES with compressed coupling (default tolerances); range(2): threads. Counters: wall and
// user time, peak resident memory of the process (run one case per process to read it per case),
// GMRES iterations and the stored fraction of the dense matrices.
void BM_FlapArray(benchmark::State& state) {
  Mesh mesh;
  std::vector<Mode> modes;
  if (!FlapArrayMesh(state, static_cast<int>(state.range(0)), &mesh, &modes)) return;
  Environment env;
  env.depth_m = 70.0;
  BemOptions options;
  options.linear_solver = state.range(1) == 0 ? LinearSolver::kDenseLu : LinearSolver::kGmres;
  options.threads = static_cast<int>(state.range(2));
  const BemSummary s = TimeOneFrequency(state, mesh, modes, env, options);
  state.counters["peak_rss_mb"] = PeakResidentMb();
  state.counters["iterations"] = s.gmres_iterations;
  state.counters["compression"] = s.compression_ratio;
  state.SetLabel(s.message);
}

BENCHMARK(BM_FlapArray)
    ->ArgNames({"flaps", "gmres", "threads"})
    ->ArgsProduct({{5, 10, 20, 50}, {0, 1}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

// Issue 4's comparison with the peers (peer_timings.md: wall clock per period over 11 periods, 5
// to 15 s): SolveSweep over the same 11 periods on the same pair, heading 0; the time per
// frequency is the sweep's divided by 11 (the frequency-independent Rankine parts are assembled
// once per sweep, BemCache). range(0): depth [m] (0: deep water), range(1): threads, range(2):
// mirror planes (1) or use_symmetry = false (0). Counters:
// per_frequency_s (wall), user_per_frequency_s (user CPU time of the process, all threads),
// assembly_per_frequency_s and solve_per_frequency_s (wall, the solver's own split: set-up and
// influence matrices; linear solve; the rest is the coefficients).
void BM_FinePairSweep(benchmark::State& state) {
  Mesh mesh;
  if (!FinePairMesh(state, &mesh)) return;
  std::vector<Mode> modes = {HingePitchMode(mesh, 0, -22.5, -8.9),
                             HingePitchMode(mesh, 1, 22.5, -8.9)};
  modes[0].name = "front_pitch";
  modes[1].name = "back_pitch";
  Environment env;
  env.depth_m = state.range(0) > 0 ? static_cast<double>(state.range(0))
                                   : std::numeric_limits<double>::infinity();
  BemOptions options;
  options.threads = static_cast<int>(state.range(1));
  options.use_symmetry = state.range(2) != 0;
  std::vector<double> omegas;
  for (int k = 0; k < 11; ++k) omegas.push_back(2 * M_PI / (5.0 + k));
  double wall = 0.0, user = 0.0, assembly = 0.0, solve = 0.0;
  for (auto _ : state) {
    const double user0 = UserSeconds();
    HydroDatabase db;
    const SweepSummary summary = SolveSweep(mesh, modes, env, omegas, {0.0}, options, nullptr, &db);
    user = UserSeconds() - user0;
    wall = summary.wall_time_s;
    assembly = solve = 0.0;
    for (const BemSummary& s : db.summaries) {
      assembly += s.assembly_time_s;
      solve += s.solve_time_s;
    }
    benchmark::DoNotOptimize(db.added_mass.data());
  }
  state.counters["panels"] = mesh.PanelCount();
  state.counters["per_frequency_s"] = wall / omegas.size();
  state.counters["user_per_frequency_s"] = user / omegas.size();
  state.counters["assembly_per_frequency_s"] = assembly / omegas.size();
  state.counters["solve_per_frequency_s"] = solve / omegas.size();
}

BENCHMARK(BM_FinePairSweep)
    ->ArgNames({"depth_m", "threads", "symmetry"})
    ->ArgsProduct({{0, 70}, {1, 2}, {1, 0}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

BENCHMARK(BM_FinePairOfFlaps)
    ->ArgNames({"depth_m", "threads", "symmetry"})
    ->ArgsProduct({{0, 70}, {1, 2}, {1, 0}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

BENCHMARK(BM_SolveFrequency)
    ->ArgNames({"per_flap", "flaps", "threads", "depth_m"})
    ->ArgsProduct({{300, 600, 1200}, {1, 2}, {1, 2}, {0, 70}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace flapfarm::hydro

BENCHMARK_MAIN();
