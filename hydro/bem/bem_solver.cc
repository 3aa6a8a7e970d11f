#include "hydro/bem/bem_solver.h"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <sstream>

#include "base/error.h"
#include "hydro/bem/block_solver.h"
#include "hydro/bem/dense_lu.h"
#include "hydro/bem/incident_wave.h"
#include "hydro/bem/influence_matrix.h"
#include "hydro/green/finite_depth_green.h"
#include "hydro/green/infinite_depth_green.h"
#include "hydro/mesh/mesh_symmetry.h"

namespace flapfarm::hydro {
namespace {

using Complex = std::complex<double>;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

std::string ToString(Termination t) {
  switch (t) {
    case Termination::kNotRun:
      return "not_run";
    case Termination::kSuccess:
      return "success";
    case Termination::kSingularMatrix:
      return "singular_matrix";
    case Termination::kNonFinite:
      return "non_finite";
    case Termination::kNotConverged:
      return "not_converged";
  }
  return "?";
}

bool FromString(const std::string& text, Termination* t) {
  for (Termination x : {Termination::kNotRun, Termination::kSuccess, Termination::kSingularMatrix,
                        Termination::kNonFinite, Termination::kNotConverged}) {
    if (ToString(x) == text) {
      *t = x;
      return true;
    }
  }
  return false;
}

std::string ToString(LinearSolver solver) {
  switch (solver) {
    case LinearSolver::kAuto:
      return "auto";
    case LinearSolver::kDenseLu:
      return "dense_lu";
    case LinearSolver::kGmres:
      return "gmres";
  }
  return "?";
}

bool FromString(const std::string& text, LinearSolver* solver) {
  for (LinearSolver x : {LinearSolver::kAuto, LinearSolver::kDenseLu, LinearSolver::kGmres}) {
    if (ToString(x) == text) {
      *solver = x;
      return true;
    }
  }
  return false;
}

const OptionTable<BemOptions>& BemOptionTable() {
  static const OptionTable<BemOptions> table = {
      DoubleOption<BemOptions>("rankine_near_factor", "-",
                               "exact Rankine panel integrals within this many panel diameters",
                               &BemOptions::rankine_near_factor, 0.0, 1e6),
      DoubleOption<BemOptions>("wave_near_factor", "-",
                               "Gauss rule for the wave part within this many panel diameters of "
                               "the panel's free-surface image",
                               &BemOptions::wave_near_factor, 0.0, 1e6),
      IntOption<BemOptions>("wave_quadrature_order", "-",
                            "Gauss points per direction for near wave parts",
                            &BemOptions::wave_quadrature_order, 1, 4),
      DoubleOption<BemOptions>("flux_test_factor", "-",
                               "average the Rankine normal velocity over target panels within "
                               "this many source diameters (0: centroid collocation)",
                               &BemOptions::flux_test_factor, 0.0, 1e6),
      IntOption<BemOptions>("flux_test_order", "-",
                            "Gauss points per direction of the flux test on the target panel",
                            &BemOptions::flux_test_order, 1, 4),
      DoubleOption<BemOptions>("flux_test_max_angle_deg", "deg",
                               "flux test only between panels whose normals differ by less",
                               &BemOptions::flux_test_max_angle_deg, 0.0, 180.0),
      BoolOption<BemOptions>("use_symmetry", "use the y = 0 symmetry plane when present",
                             &BemOptions::use_symmetry),
      BoolOption<BemOptions>("use_x_symmetry",
                             "with use_symmetry, also use a mirror plane x = const of the whole "
                             "mesh when present (quarter problems)",
                             &BemOptions::use_x_symmetry),
      BoolOption<BemOptions>("remove_irregular_frequencies",
                             "solve with the bodies' interior waterplane lids (extended boundary "
                             "integral equation) where the mesh has them",
                             &BemOptions::remove_irregular_frequencies),
      DoubleOption<BemOptions>("lid_depth_factor", "-",
                               "lid panels are lowered by this many times their size",
                               &BemOptions::lid_depth_factor, 1e-4, 1.0),
      BoolOption<BemOptions>("mixed_precision_lu",
                             "single-precision LU with double-precision iterative refinement",
                             &BemOptions::mixed_precision_lu),
      IntOption<BemOptions>("threads", "-", "OpenMP threads, 0 for the default",
                            &BemOptions::threads, 0, 1024),
      EnumOption<BemOptions>("linear_solver",
                             "solver of a problem solved whole: dense_lu, gmres (compressed "
                             "coupling between bodies), auto (gmres from 2 bodies and 1500 "
                             "unknowns)",
                             &BemOptions::linear_solver,
                             {LinearSolver::kAuto, LinearSolver::kDenseLu, LinearSolver::kGmres}),
      DoubleOption<BemOptions>("aca_tolerance", "-",
                               "gmres: relative error of each compressed coupling block",
                               &BemOptions::aca_tolerance, 1e-14, 1e-2),
      DoubleOption<BemOptions>("gmres_tolerance", "-",
                               "gmres: relative residual of every right-hand side",
                               &BemOptions::gmres_tolerance, 1e-14, 1e-3),
      IntOption<BemOptions>("gmres_max_iterations", "-", "gmres: iterations per right-hand side",
                            &BemOptions::gmres_max_iterations, 1, 100000),
  };
  return table;
}

bool BemOptions::IsValid(std::string* error) const {
  return CheckOptionBounds(BemOptionTable(), *this, "bem", error);
}

std::string BemSummary::SolverReport() const {
  char buf[320];
  const char* planes = used_x_symmetry ? "2 mirror planes (y = 0, x = const): 4 quarter problems"
                       : used_symmetry ? "mirror plane y = 0: 2 half problems"
                                       : "no mirror plane";
  if (linear_solver == LinearSolver::kGmres) {
    std::snprintf(buf, sizeof(buf),
                  "%s, GMRES (block Jacobi): %d iterations, residual %.2g, ACA tolerance %.2g: "
                  "%d of %d coupling blocks low-rank, %.1f %% of the dense entries",
                  planes, gmres_iterations, gmres_residual, aca_tolerance, compressed_blocks,
                  coupling_blocks, 100.0 * compression_ratio);
  } else {
    std::snprintf(buf, sizeof(buf), "%s, dense LU (LAPACK)", planes);
  }
  return buf;
}

std::string BemSummary::BriefReport() const {
  char buf[256];
  std::snprintf(buf, sizeof(buf), "bem: %s, %d panels, %.3f s (assembly %.3f s, solve %.3f s)%s%s",
                ToString(termination).c_str(), panel_count, wall_time_s, assembly_time_s,
                solve_time_s, message.empty() ? "" : ": ", message.c_str());
  return buf;
}

namespace {

// The unknowns of one problem: copies of every body's wetted panels (faces resting on the sea bed
// dropped), then (with
// irregular-frequency removal) of its lid panels, lowered to z = -lid depth and turned to face
// down (see bem_solver.h).
struct Unknowns {
  std::vector<Panel> storage;
  std::vector<const Panel*> panels;  // into storage
  std::vector<int> body;
  std::vector<bool> lid;
  int wetted = 0;  // the first `wetted` unknowns are wetted panels
};

Unknowns CollectUnknowns(const Mesh& mesh, const BemOptions& options, double depth) {
  Unknowns u;
  for (size_t b = 0; b < mesh.bodies.size(); ++b) {
    for (const Panel& p : mesh.bodies[b].panels) {
      if (OnSeaBed(p, depth)) continue;
      u.storage.push_back(p);
      u.body.push_back(static_cast<int>(b));
      u.lid.push_back(false);
    }
  }
  u.wetted = static_cast<int>(u.storage.size());
  if (options.remove_irregular_frequencies) {
    for (size_t b = 0; b < mesh.bodies.size(); ++b) {
      for (const Panel& p : mesh.bodies[b].lid_panels) {
        const double size = std::sqrt(p.area);
        std::array<Eigen::Vector3d, 4> v = p.vertices;
        for (Eigen::Vector3d& x : v) x.z() = -options.lid_depth_factor * size;
        // Reversed order: the normal points down, into the body's interior below the lid.
        Panel q = p.vertex_count == 3 ? MakeTriangle(v[0], v[2], v[1])
                                      : MakePanel(v[0], v[3], v[2], v[1]);
        q.is_lid = true;
        u.storage.push_back(q);
        u.body.push_back(static_cast<int>(b));
        u.lid.push_back(true);
      }
    }
  }
  for (const Panel& p : u.storage) u.panels.push_back(&p);
  return u;
}

// The mirror image of p in y = 0, exactly (every coordinate's y negated), oriented so that its
// normal is p's mirrored normal.
Panel MirrorPanel(const Panel& p) {
  Panel q = p;
  const auto m = [](const Eigen::Vector3d& x) { return Eigen::Vector3d(x.x(), -x.y(), x.z()); };
  if (p.vertex_count == 3) {
    q.vertices = {m(p.vertices[0]), m(p.vertices[2]), m(p.vertices[1]), m(p.vertices[1])};
  } else {
    q.vertices = {m(p.vertices[0]), m(p.vertices[3]), m(p.vertices[2]), m(p.vertices[1])};
  }
  q.centroid = m(p.centroid);
  q.normal = m(p.normal);
  return q;
}

// The y = 0 symmetry of the unknowns: half[k] is the index of the k-th unknown with y > 0,
// mirror[f] the index of unknown f's mirror image. False when a body (or lid) is not symmetric
// within 1e-6 m or a panel is its own mirror. When true, the y < 0 panels are replaced by the
// exact mirror images of the y > 0 ones, so that the full and the half solves see one geometry
// (the near / far rules of the assembly then decide alike for a pair and its mirror pair).
bool Symmetrize(Unknowns* u, std::vector<int>* half, std::vector<int>* mirror) {
  constexpr double kTolerance = 1e-6;  // [m]
  const int n = static_cast<int>(u->panels.size());
  mirror->assign(n, -1);
  // Group the unknowns by (body, lid) and match mirrors within each group.
  for (int start = 0; start < n;) {
    int end = start;
    while (end < n && u->body[end] == u->body[start] && u->lid[end] == u->lid[start]) ++end;
    Body group;
    for (int f = start; f < end; ++f) group.panels.push_back(u->storage[f]);
    const std::vector<int> m = FindMirrorPanelsAboutY(group, kTolerance);
    for (int f = start; f < end; ++f) {
      if (m[f - start] < 0 || m[f - start] == f - start) return false;
      (*mirror)[f] = start + m[f - start];
    }
    start = end;
  }
  half->clear();
  for (int f = 0; f < n; ++f) {
    if (u->storage[f].centroid.y() > 0.0) {
      if (!(u->storage[(*mirror)[f]].centroid.y() < 0.0)) return false;
      half->push_back(f);
    }
  }
  if (2 * static_cast<int>(half->size()) != n) return false;
  for (int f : *half) u->storage[(*mirror)[f]] = MirrorPanel(u->storage[f]);
  return true;
}

// The mirror image of p in the plane x = x_plane, exactly, oriented like MirrorPanel.
Panel MirrorPanelX(const Panel& p, double x_plane) {
  Panel q = p;
  const auto m = [x_plane](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(2.0 * x_plane - x.x(), x.y(), x.z());
  };
  if (p.vertex_count == 3) {
    q.vertices = {m(p.vertices[0]), m(p.vertices[2]), m(p.vertices[1]), m(p.vertices[1])};
  } else {
    q.vertices = {m(p.vertices[0]), m(p.vertices[3]), m(p.vertices[2]), m(p.vertices[1])};
  }
  q.centroid = m(p.centroid);
  q.normal = Eigen::Vector3d(-p.normal.x(), p.normal.y(), p.normal.z());
  return q;
}

// A second mirror plane x = *x_plane of the whole set of unknowns (it may swap bodies: two
// identical flaps, each symmetric fore and aft), for a mesh already Symmetrize'd about y = 0:
// x_mirror[f] is unknown f's mirror image. False when there is none (a panel without a mirror,
// or one lying across the plane). When true, the x > x_plane unknowns are replaced by the exact
// mirror images of the x < x_plane ones (the y mirrors stay exact: both reflections commute).
bool SymmetrizeX(Unknowns* u, double* x_plane, std::vector<int>* x_mirror) {
  constexpr double kTolerance = 1e-6;  // [m], as Symmetrize
  const int n = static_cast<int>(u->panels.size());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Panel& p : u->storage) {
    for (int k = 0; k < p.vertex_count; ++k) {
      lo = std::min(lo, p.vertices[k].x());
      hi = std::max(hi, p.vertices[k].x());
    }
  }
  // A plane within the tolerance of x = 0 is x = 0, so that the mirror images are exact
  // negations: the full solve then decides every near / far rule alike for a pair and its mirror
  // pair, as the quarter problems do (on a regular mesh some distances tie with those limits).
  double c = 0.5 * (lo + hi);
  if (std::fabs(c) <= kTolerance) c = 0.0;
  x_mirror->assign(n, -1);
  // Rotated by +90 degrees about z after moving x = c to 0, the mirror in x = c is the mirror in
  // y = 0, which FindMirrorPanelsAboutY finds; wetted panels and lid panels apart.
  for (bool lid : {false, true}) {
    Body group;
    std::vector<int> index;
    for (int f = 0; f < n; ++f) {
      if (u->lid[f] != lid) continue;
      Panel q = u->storage[f];
      const auto rotate = [c](const Eigen::Vector3d& x) {
        return Eigen::Vector3d(-x.y(), x.x() - c, x.z());
      };
      for (Eigen::Vector3d& v : q.vertices) v = rotate(v);
      q.centroid = rotate(q.centroid);
      q.normal = Eigen::Vector3d(-q.normal.y(), q.normal.x(), q.normal.z());
      group.panels.push_back(q);
      index.push_back(f);
    }
    if (index.empty()) continue;
    const std::vector<int> m = FindMirrorPanelsAboutY(group, kTolerance);
    for (size_t k = 0; k < index.size(); ++k) {
      if (m[k] < 0 || m[k] == static_cast<int>(k)) return false;
      (*x_mirror)[index[k]] = index[m[k]];
    }
  }
  for (int f = 0; f < n; ++f) {
    const double xf = u->storage[f].centroid.x(), xm = u->storage[(*x_mirror)[f]].centroid.x();
    if (!((xf < c && xm > c) || (xf > c && xm < c))) return false;
  }
  for (int f = 0; f < n; ++f) {
    if (u->storage[f].centroid.x() < c) {
      u->storage[(*x_mirror)[f]] = MirrorPanelX(u->storage[f], c);
    }
  }
  *x_plane = c;
  return true;
}

// Eigen's threads for the LU and the products around it only from this many unknowns per
// problem: below it (the quarter problems of a flap pair have ~600) each parallel region does too
// little work to pay for itself, and on a machine whose cores are busy with other processes every
// region waits for a second core (measured on the shared 2-core machine, 2416-panel pair: LU +
// solve 0.25 s on one thread, 1.1-2.6 s on two).
constexpr int kMinUnknownsForThreadedSolve = 1500;

int SolveThreads(int threads, int unknowns) {
  return unknowns >= kMinUnknownsForThreadedSolve ? threads : 1;
}

// Translated copies among the unknowns below this mismatch [m] share their blocks (PanelCopies).
constexpr double kCopyTolerance = 1e-9;

}  // namespace

// The Rankine parts (real) of the influence matrices of one mesh, and the key they were built for.
struct BemCache::Data {
  std::vector<Panel> panels;  // the unknowns, after Symmetrize
  int symmetry = 0;  // 0: none, 1: y = 0, 2: y = 0 and x = x_plane, 3: iterative (block) path
  std::vector<GreenFunction::Image> images;
  InfluenceOptions options;
  // One per problem: the whole mesh, the two half problems, or the four quarter problems.
  std::array<Eigen::MatrixXd, 4> s, d;
  BlockRankineCache blocks;  // symmetry 3: the iterative path's diagonal blocks

  bool Matches(const std::vector<Panel>& p, int sym, const GreenFunction& green,
               const InfluenceOptions& o) const {
    if (sym != symmetry || p.size() != panels.size()) return false;
    const std::vector<GreenFunction::Image>& im = green.Images();
    if (im.size() != images.size()) return false;
    for (size_t k = 0; k < im.size(); ++k) {
      if (im[k].z_sign != images[k].z_sign || im[k].z_shift != images[k].z_shift ||
          im[k].coefficient != images[k].coefficient) {
        return false;
      }
    }
    if (o.rankine_near_factor != options.rankine_near_factor ||
        o.flux_test_factor != options.flux_test_factor ||
        o.flux_test_order != options.flux_test_order ||
        o.flux_test_max_angle_deg != options.flux_test_max_angle_deg) {
      return false;
    }
    for (size_t k = 0; k < p.size(); ++k) {
      if (p[k].vertices != panels[k].vertices || p[k].vertex_count != panels[k].vertex_count ||
          p[k].normal != panels[k].normal || p[k].centroid != panels[k].centroid ||
          p[k].area != panels[k].area || p[k].is_lid != panels[k].is_lid) {
        return false;
      }
    }
    return true;
  }
};

bool OnSeaBed(const Panel& p, double depth) {
  if (!std::isfinite(depth)) return false;
  for (int k = 0; k < p.vertex_count; ++k) {
    if (std::fabs(p.vertices[k].z() + depth) > 1e-5 * depth) return false;
  }
  return true;
}

std::vector<WettedPanel> WettedPanels(const Mesh& mesh, double depth) {
  std::vector<WettedPanel> out;
  for (size_t b = 0; b < mesh.bodies.size(); ++b) {
    for (const Panel& p : mesh.bodies[b].panels) {
      if (!OnSeaBed(p, depth)) out.push_back({&p, static_cast<int>(b)});
    }
  }
  return out;
}

BemCache::BemCache() = default;
BemCache::~BemCache() = default;

namespace {

// `threads` build the finite-depth tables (the same tables for any count).
std::unique_ptr<GreenFunction> MakeGreen(const Environment& environment, double omega,
                                         int threads) {
  if (environment.IsDeep()) return std::make_unique<InfiniteDepthGreen>(omega, environment.g_m_s2);
  return std::make_unique<FiniteDepthGreen>(omega, environment.depth_m, environment.g_m_s2,
                                            threads);
}

}  // namespace

BemSummary SolveFrequency(const Mesh& mesh, const std::vector<Mode>& modes,
                          const Environment& environment, double omega,
                          const std::vector<double>& headings, const BemOptions& options,
                          FrequencyResult* result) {
  return SolveFrequency(mesh, modes, environment, omega, headings, options, nullptr, result);
}

namespace {

// The incident field of diffraction problem h at a point: potential and velocity.
using IncidentFieldAt = std::function<void(int h, const Eigen::Vector3d& x, Complex* potential,
                                           Eigen::Vector3cd* velocity)>;

// SolveFrequency's body, for nh incident fields given by `incident` (plane waves of `headings`,
// or the fields of SolveFrequencyForIncidentFields); out.headings = headings.
BemSummary SolveFrequencyImpl(const Mesh& mesh, const std::vector<Mode>& modes,
                              const Environment& environment, double omega,
                              const std::vector<double>& headings, int nh,
                              const IncidentFieldAt& incident, const BemOptions& options,
                              BemCache* cache, FrequencyResult* result) {
  const Clock::time_point t0 = Clock::now();
  BemSummary summary;
  std::string why;
  if (!options.IsValid(&why)) throw InputError("", 0, "bem", why);
  if (!environment.IsValid(&why)) throw InputError("", 0, "environment", why);
  if (!(omega > 0.0) || !std::isfinite(omega)) {
    throw InputError("", 0, "omega",
                     "expected a finite frequency > 0 rad/s, got " + std::to_string(omega));
  }
  Unknowns unknowns = CollectUnknowns(mesh, options, environment.depth_m);
  std::vector<int> half, mirror;
  const bool symmetric_mesh = Symmetrize(&unknowns, &half, &mirror);
  const bool use_planes = options.use_symmetry && symmetric_mesh;
  double x_plane = 0.0;
  std::vector<int> x_mirror;
  // Like Symmetrize, SymmetrizeX makes the geometry exactly symmetric whatever the options, so
  // the quarter, half and full solves see one mesh.
  const bool x_symmetric_mesh = symmetric_mesh && SymmetrizeX(&unknowns, &x_plane, &x_mirror);
  const std::vector<const Panel*>& panels = unknowns.panels;
  int body_count = 0;
  for (size_t k = 0; k < unknowns.body.size(); ++k) {
    if (k == 0 || std::find(unknowns.body.begin(), unknowns.body.begin() + k, unknowns.body[k]) ==
                      unknowns.body.begin() + k) {
      ++body_count;
    }
  }
  // The iterative path solves the whole problem; the automatic choice leaves symmetric meshes
  // to their (dense) half or quarter problems.
  const bool iterative = options.linear_solver == LinearSolver::kGmres ||
                         (options.linear_solver == LinearSolver::kAuto && !use_planes &&
                          body_count >= kAutoIterativeBodies &&
                          static_cast<int>(panels.size()) >= kAutoIterativeUnknowns);
  const bool symmetric = use_planes && !iterative;
  const bool quarter = symmetric && options.use_x_symmetry && x_symmetric_mesh;
  const std::vector<int>& panel_body = unknowns.body;
  const int n = static_cast<int>(panels.size());
  const int nw = unknowns.wetted;
  if (nw == 0) throw InputError("", 0, "mesh", "expected at least one wetted panel, got none");
  CheckBemMemory(n, static_cast<int>(modes.size()), nh,
                 "the BEM problem of " + std::to_string(n) + " panels");
  for (const Mode& m : modes) {
    if (m.body < 0 || m.body >= static_cast<int>(mesh.bodies.size())) {
      throw InputError(
          "", 0, "modes",
          "mode '" + m.name + "': body index " + std::to_string(m.body) + " is not in the mesh");
    }
  }
  if (!environment.IsDeep()) {
    for (const Panel* p : panels) {
      for (int k = 0; k < p->vertex_count; ++k) {
        if (p->vertices[k].z() < -environment.depth_m * (1.0 + 1e-9)) {
          throw InputError("", 0, "mesh",
                           "a panel vertex lies below the sea bed at z = " +
                               std::to_string(-environment.depth_m) +
                               " m: z = " + std::to_string(p->vertices[k].z()) + " m");
        }
      }
    }
  }
  summary.panel_count = nw;
  const int nm = static_cast<int>(modes.size());
  const double rho = environment.rho_kg_m3;

  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  const std::unique_ptr<GreenFunction> green = MakeGreen(environment, omega, threads);
  InfluenceOptions io;
  io.rankine_near_factor = options.rankine_near_factor;
  io.wave_near_factor = options.wave_near_factor;
  io.wave_quadrature_order = options.wave_quadrature_order;
  io.flux_test_factor = options.flux_test_factor;
  io.flux_test_order = options.flux_test_order;
  io.flux_test_max_angle_deg = options.flux_test_max_angle_deg;
  io.threads = options.threads;

  // The wave part is assembled at every frequency; the Rankine part comes from *cache when it was
  // built for these unknowns and images (see BemCache), else it is assembled with it (no cache)
  // or once into the cache.
  const int symmetry = iterative ? 3 : (quarter ? 2 : (symmetric ? 1 : 0));
  const bool use_cache = cache != nullptr;
  if (use_cache &&
      (cache->data == nullptr || !cache->data->Matches(unknowns.storage, symmetry, *green, io))) {
    cache->data = std::make_unique<BemCache::Data>();
    BemCache::Data& data = *cache->data;
    data.panels = unknowns.storage;
    data.symmetry = symmetry;
    data.images = green->Images();
    data.options = io;
    data.options.include_wave = false;
    ++cache->builds;
  }
  const bool build_cache = use_cache && cache->data->s[0].size() == 0;
  InfluenceOptions wave_io = io;
  if (use_cache) wave_io.include_rankine = false;

  // Right-hand sides: modes' normal velocities, then minus the incident normal velocity, on the
  // wetted panels; zero on the lid (its condition, dphi/dn = 0 below it, is homogeneous).
  Eigen::MatrixXd normal_velocity = Eigen::MatrixXd::Zero(n, nm);  // N x M
  for (int i = 0; i < nw; ++i) {
    for (int m = 0; m < nm; ++m) {
      if (modes[m].body == panel_body[i])
        normal_velocity(i, m) = NormalVelocity(modes[m], *panels[i]);
    }
  }
  Eigen::MatrixXcd incident_potential = Eigen::MatrixXcd::Zero(n, nh);
  Eigen::MatrixXcd incident_normal = Eigen::MatrixXcd::Zero(n, nh);
  for (int h = 0; h < nh; ++h) {
    for (int i = 0; i < nw; ++i) {
      Eigen::Vector3cd velocity;
      incident(h, panels[i]->centroid, &incident_potential(i, h), &velocity);
      // Eigen's dot conjugates its first argument, here the real normal.
      incident_normal(i, h) = panels[i]->normal.cast<Complex>().dot(velocity);
    }
  }
  Eigen::MatrixXcd rhs(n, nm + nh);
  rhs.leftCols(nm) = normal_velocity.cast<Complex>();
  rhs.rightCols(nh) = -incident_normal;

  const int saved_threads = Eigen::nbThreads();
  Eigen::MatrixXcd phi(n, nm + nh);  // potentials at the unknowns' centroids
  Clock::time_point t1;
  if (quarter) {
    // Quarter problems: f = sum of the four parts even or odd about y = 0 and about x = x_plane,
    // each solved on the quarter y > 0, x < x_plane (AssembleQuarterInfluenceMatrices).
    std::vector<int> part;  // the quarter's unknowns
    for (int f : half) {
      if (unknowns.storage[f].centroid.x() < x_plane) part.push_back(f);
    }
    const int nq = static_cast<int>(part.size());
    std::vector<const Panel*> quarter_panels;
    for (int f : part) quarter_panels.push_back(panels[f]);
    std::array<Eigen::MatrixXcd, 4> sq, dq;
    if (build_cache) {
      AssembleQuarterInfluenceMatrices(quarter_panels, *green, cache->data->options, x_plane, &sq,
                                       &dq);
      for (int k = 0; k < 4; ++k) {
        cache->data->s[k] = sq[k].real();
        cache->data->d[k] = dq[k].real();
      }
    }
    AssembleQuarterInfluenceMatrices(quarter_panels, *green, wave_io, x_plane, &sq, &dq);
    if (use_cache) {
      for (int k = 0; k < 4; ++k) {
        AddRankinePart(cache->data->s[k], threads, &sq[k]);
        AddRankinePart(cache->data->d[k], threads, &dq[k]);
      }
    }
    t1 = Clock::now();
    Eigen::setNbThreads(SolveThreads(threads, nq));
    // The four problems are independent: below kMinUnknownsForThreadedSolve each is solved on one
    // thread, so they go side by side (the same arithmetic for any thread count).
    const bool side_by_side = SolveThreads(threads, nq) == 1 && threads > 1;
    std::array<Eigen::MatrixXcd, 4> pq;
    std::array<double, 4> rcq{};
#pragma omp parallel for schedule(static, 1) num_threads(std::min(threads, 4)) if (side_by_side)
    for (int k = 0; k < 4; ++k) {
      const double sy = (k & 1) ? -1.0 : 1.0, sx = (k & 2) ? -1.0 : 1.0;
      Eigen::MatrixXcd r(nq, nm + nh);
      for (int q = 0; q < nq; ++q) {
        const int f0 = part[q], fy = mirror[f0], fx = x_mirror[f0], fxy = x_mirror[fy];
        r.row(q) =
            0.25 * (rhs.row(f0) + sy * rhs.row(fy) + sx * rhs.row(fx) + (sy * sx) * rhs.row(fxy));
      }
      pq[k] = sq[k] * SolveDenseSystem(dq[k], r, options.mixed_precision_lu,
                                       side_by_side ? 1 : SolveThreads(threads, nq), &rcq[k]);
    }
    summary.reciprocal_condition = std::numeric_limits<double>::infinity();
    phi.setZero();
    for (int k = 0; k < 4; ++k) {
      const double sy = (k & 1) ? -1.0 : 1.0, sx = (k & 2) ? -1.0 : 1.0;
      const Eigen::MatrixXcd& p = pq[k];
      summary.reciprocal_condition = std::min(summary.reciprocal_condition, rcq[k]);
      for (int q = 0; q < nq; ++q) {
        const int f0 = part[q], fy = mirror[f0], fx = x_mirror[f0], fxy = x_mirror[fy];
        phi.row(f0) += p.row(q);
        phi.row(fy) += sy * p.row(q);
        phi.row(fx) += sx * p.row(q);
        phi.row(fxy) += (sy * sx) * p.row(q);
      }
    }
    Eigen::setNbThreads(saved_threads);
  } else if (symmetric) {
    // Half problems: f = f_s + f_a with f_s (f_a) even (odd) about y = 0; each is solved on the
    // y > 0 half with the mirror's influence added (subtracted).
    std::vector<const Panel*> half_panels;
    for (int f : half) half_panels.push_back(panels[f]);
    const int nn = static_cast<int>(half.size());
    std::vector<int> half_body;
    for (int f : half) half_body.push_back(panel_body[f]);
    const PanelCopies copies = FindTranslatedCopies(half_panels, half_body, true, kCopyTolerance);
    if (build_cache) {
      Eigen::MatrixXcd rs, rd, ras, rad;
      AssembleSymmetricInfluenceMatrices(half_panels, *green, cache->data->options, &copies, &rs,
                                         &rd, &ras, &rad);
      cache->data->s[0] = rs.real();
      cache->data->d[0] = rd.real();
      cache->data->s[1] = ras.real();
      cache->data->d[1] = rad.real();
    }
    Eigen::MatrixXcd ss, ds, sa, da;
    AssembleSymmetricInfluenceMatrices(half_panels, *green, wave_io, &copies, &ss, &ds, &sa, &da);
    if (use_cache) {
      AddRankinePart(cache->data->s[0], threads, &ss);
      AddRankinePart(cache->data->d[0], threads, &ds);
      AddRankinePart(cache->data->s[1], threads, &sa);
      AddRankinePart(cache->data->d[1], threads, &da);
    }
    t1 = Clock::now();
    Eigen::MatrixXcd rs(nn, nm + nh), ra(nn, nm + nh);
    for (int k = 0; k < nn; ++k) {
      rs.row(k) = 0.5 * (rhs.row(half[k]) + rhs.row(mirror[half[k]]));
      ra.row(k) = 0.5 * (rhs.row(half[k]) - rhs.row(mirror[half[k]]));
    }
    Eigen::setNbThreads(SolveThreads(threads, nn));
    // The even and odd problems side by side when each is solved on one thread (as the quarters).
    const bool side_by_side = SolveThreads(threads, nn) == 1 && threads > 1;
    const int solve_threads = side_by_side ? 1 : SolveThreads(threads, nn);
    double rcs = 0.0, rca = 0.0;
    Eigen::MatrixXcd ps, pa;
#pragma omp parallel for schedule(static, 1) num_threads(2) if (side_by_side)
    for (int k = 0; k < 2; ++k) {
      if (k == 0) {
        ps = ss * SolveDenseSystem(ds, rs, options.mixed_precision_lu, solve_threads, &rcs);
      } else {
        pa = sa * SolveDenseSystem(da, ra, options.mixed_precision_lu, solve_threads, &rca);
      }
    }
    summary.reciprocal_condition = std::min(rcs, rca);
    Eigen::setNbThreads(saved_threads);
    for (int k = 0; k < nn; ++k) {
      phi.row(half[k]) = ps.row(k) + pa.row(k);
      phi.row(mirror[half[k]]) = ps.row(k) - pa.row(k);
    }
  } else if (iterative) {
    const PanelCopies copies = FindTranslatedCopies(panels, panel_body, false, kCopyTolerance);
    BlockSolverOptions bo;
    bo.aca_tolerance = options.aca_tolerance;
    bo.gmres_tolerance = options.gmres_tolerance;
    bo.gmres_max_iterations = options.gmres_max_iterations;
    bo.threads = threads;
    bo.single_precision_preconditioner = options.mixed_precision_lu;
    Eigen::setNbThreads(threads);
    const BlockSolverSummary bs =
        SolveBlockSystem(panels, panel_body, *green, io, &copies, rhs, bo,
                         use_cache ? &cache->data->blocks : nullptr, &phi);
    Eigen::setNbThreads(saved_threads);
    t1 = t0 + std::chrono::duration_cast<Clock::duration>(
                  std::chrono::duration<double>(Seconds(t0, Clock::now()) - bs.solve_time_s));
    summary.linear_solver = LinearSolver::kGmres;
    summary.gmres_iterations = bs.iterations;
    summary.gmres_residual = bs.relative_residual;
    summary.aca_tolerance = options.aca_tolerance;
    summary.compression_ratio = bs.compression_ratio;
    summary.compressed_blocks = bs.compressed_blocks;
    summary.coupling_blocks = bs.compressed_blocks + bs.dense_blocks;
    summary.reciprocal_condition = bs.reciprocal_condition;
    if (!bs.converged && bs.reciprocal_condition > 0.0) {
      summary.used_symmetry = false;
      summary.used_x_symmetry = false;
      summary.lid_panel_count = n - nw;
      summary.assembly_time_s = Seconds(t0, t1);
      summary.solve_time_s = bs.solve_time_s;
      summary.termination = Termination::kNotConverged;
      summary.message = "at omega = " + std::to_string(omega) + " rad/s: " + bs.message;
      summary.wall_time_s = Seconds(t0, Clock::now());
      return summary;
    }
  } else {
    const PanelCopies copies = FindTranslatedCopies(panels, panel_body, false, kCopyTolerance);
    if (build_cache) {
      Eigen::MatrixXcd rs, rd;
      AssembleInfluenceMatrices(panels, *green, cache->data->options, 0, &copies, &rs, &rd);
      cache->data->s[0] = rs.real();
      cache->data->d[0] = rd.real();
    }
    Eigen::MatrixXcd s, d;
    AssembleInfluenceMatrices(panels, *green, wave_io, 0, &copies, &s, &d);
    if (use_cache) {
      AddRankinePart(cache->data->s[0], threads, &s);
      AddRankinePart(cache->data->d[0], threads, &d);
    }
    t1 = Clock::now();
    Eigen::setNbThreads(SolveThreads(threads, n));
    phi = s * SolveDenseSystem(d, rhs, options.mixed_precision_lu, SolveThreads(threads, n),
                               &summary.reciprocal_condition);
    Eigen::setNbThreads(saved_threads);
  }
  summary.assembly_time_s = Seconds(t0, t1);
  const Clock::time_point t2 = Clock::now();
  summary.solve_time_s = Seconds(t1, t2);
  summary.used_symmetry = symmetric;
  summary.used_x_symmetry = quarter;
  summary.lid_panel_count = n - nw;

  if (!phi.allFinite()) {
    summary.termination = Termination::kNonFinite;
    summary.message = "non-finite potentials at omega = " + std::to_string(omega) + " rad/s";
    summary.wall_time_s = Seconds(t0, Clock::now());
    return summary;
  }
  if (!(summary.reciprocal_condition > 1e-13)) {
    summary.termination = Termination::kSingularMatrix;
    summary.message = "influence matrix singular at omega = " + std::to_string(omega) +
                      " rad/s (reciprocal condition " +
                      std::to_string(summary.reciprocal_condition) + ")";
    summary.wall_time_s = Seconds(t0, Clock::now());
    return summary;
  }

  // Coefficients from the wetted panels only.
  Eigen::VectorXd area(nw);
  for (int i = 0; i < nw; ++i) area(i) = panels[i]->area;
  const Eigen::MatrixXd wetted_normal = normal_velocity.topRows(nw);
  const Eigen::MatrixXcd wetted_phi = phi.topRows(nw);
  const Eigen::MatrixXcd weighted_normal =
      (area.asDiagonal() * wetted_normal).cast<Complex>();  // Nw x M
  const Eigen::MatrixXcd c = weighted_normal.transpose() * wetted_phi.leftCols(nm);
  const Complex i_omega_rho(0.0, omega * rho);
  FrequencyResult out;
  out.omega = omega;
  out.wave_number = green->WaveNumber();
  out.headings = headings;
  out.added_mass = -rho * c.real();
  out.damping = rho * omega * c.imag();
  out.froude_krylov = i_omega_rho * (weighted_normal.transpose() * incident_potential.topRows(nw));
  out.diffraction = i_omega_rho * (weighted_normal.transpose() * wetted_phi.rightCols(nh));
  out.excitation = out.froude_krylov + out.diffraction;
  out.haskind =
      out.froude_krylov - i_omega_rho * (wetted_phi.leftCols(nm).transpose() *
                                         (area.asDiagonal() * incident_normal.topRows(nw)));
  out.wetted_potential = wetted_phi;
  *result = std::move(out);
  summary.termination = Termination::kSuccess;
  summary.message = summary.SolverReport();
  summary.wall_time_s = Seconds(t0, Clock::now());
  return summary;
}

}  // namespace

BemSummary SolveFrequency(const Mesh& mesh, const std::vector<Mode>& modes,
                          const Environment& environment, double omega,
                          const std::vector<double>& headings, const BemOptions& options,
                          BemCache* cache, FrequencyResult* result) {
  // Built at the first call, after SolveFrequencyImpl has checked omega and the environment.
  std::vector<IncidentWave> waves;
  const IncidentFieldAt plane_waves = [&](int h, const Eigen::Vector3d& x, Complex* potential,
                                          Eigen::Vector3cd* velocity) {
    if (waves.empty()) {
      for (double beta : headings) {
        waves.emplace_back(omega, beta, environment.depth_m, environment.g_m_s2);
      }
    }
    *potential = waves[h].Potential(x);
    *velocity = waves[h].Velocity(x);
  };
  return SolveFrequencyImpl(mesh, modes, environment, omega, headings,
                            static_cast<int>(headings.size()), plane_waves, options, cache, result);
}

BemSummary SolveFrequencyForIncidentFields(const Mesh& mesh, const std::vector<Mode>& modes,
                                           const Environment& environment, double omega,
                                           const std::vector<IncidentField>& fields,
                                           const BemOptions& options, BemCache* cache,
                                           FrequencyResult* result) {
  for (const IncidentField& f : fields) {
    if (!f) throw InputError("", 0, "incident_fields", "an incident field is empty");
  }
  const IncidentFieldAt given = [&fields](int h, const Eigen::Vector3d& x, Complex* potential,
                                          Eigen::Vector3cd* velocity) {
    fields[h](x, potential, velocity);
  };
  return SolveFrequencyImpl(mesh, modes, environment, omega, {}, static_cast<int>(fields.size()),
                            given, options, cache, result);
}

double EstimateBemMemoryBytes(long unknowns, int modes, int headings) {
  const double n = static_cast<double>(unknowns);
  const double matrices = (16.0 + 16.0 + 8.0 + 8.0 + 16.0) * n * n;
  const double columns = 16.0 * n * (3.0 * (modes + headings) + 2.0 * headings);
  return matrices + columns;
}

double PhysicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

void CheckBemMemory(long unknowns, int modes, int headings, const std::string& what) {
  const double need = EstimateBemMemoryBytes(unknowns, modes, headings);
  const double have = PhysicalMemoryBytes();
  if (have > 0.0 && need > have) {
    auto gib = [](double bytes) {
      std::ostringstream s;
      s.precision(3);
      s << bytes / (1024.0 * 1024.0 * 1024.0) << " GiB";
      return s.str();
    };
    throw InputError("", 0, "flap.panel_size_m",
                     what + " needs an estimated " + gib(need) + " of memory, the machine has " +
                         gib(have) + "; choose a larger panel size");
  }
}

}  // namespace flapfarm::hydro
