#ifndef FLAPFARM_HYDRO_BEM_BEM_SOLVER_H_
#define FLAPFARM_HYDRO_BEM_BEM_SOLVER_H_

// flapfarm's linear potential-flow BEM at one frequency: radiation for every mode and
// diffraction for every heading, on one dense LU factorisation.
//
// Formulation: a constant-strength source distribution on flat panels, collocated at the
// centroids (influence_matrix.h), as NEMOH and Capytaine, so coarse-mesh results are comparable
// with theirs panel for panel; the sources also give the potential anywhere (free-surface
// elevation, Kochin functions) and the lid extension of issue 4 fits it directly.
//
// Conventions (DESIGN.md): exp(+i omega t); radiation potential phi_j per unit velocity of mode j
// (dphi_j/dn = n . u_j), force on mode i F_i = -(i omega A_ij + B_ij) U_j, so
//   A_ij - i B_ij / omega = -rho int phi_j (n . u_i) dS;
// excitation per unit wave amplitude X_i = i omega rho int (phi_I + phi_D) (n . u_i) dS, split
// into Froude-Krylov (phi_I) and diffraction (phi_D) parts; Haskind
//   X_i = i omega rho int (phi_I n . u_i - phi_i dphi_I/dn) dS
// over every body's panels, a cross-check from the radiation potentials alone.
//
//   BemOptions options;
//   FrequencyResult result;
//   BemSummary summary = SolveFrequency(mesh, modes, environment, omega, {0.0}, options, &result);
//   if (summary.termination != Termination::kSuccess) ... summary.message ...

#include <Eigen/Core>
#include <complex>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "base/options.h"
#include "hydro/bem/modes.h"
#include "hydro/mesh/mesh.h"
#include "hydro/waves/environment.h"

namespace flapfarm::hydro {

// kNotConverged: the iterative solver (LinearSolver::kGmres) missed its tolerance.
enum class Termination { kNotRun, kSuccess, kSingularMatrix, kNonFinite, kNotConverged };
std::string ToString(Termination termination);  // "not_run", "success", ...
bool FromString(const std::string& text, Termination* termination);

// The linear solver of a problem solved whole (no symmetry plane, or linear_solver = kGmres):
// kDenseLu: S and D assembled dense, D factorised by LAPACK (dense_lu.h); kGmres: per-body blocks
// with the coupling between bodies compressed (ACA) and block-Jacobi GMRES (block_solver.h);
// kAuto: kGmres from kAutoIterativeBodies bodies and kAutoIterativeUnknowns unknowns on, else
// kDenseLu (measured, BENCHMARKS.md: GMRES is already 3x faster for 5 coarse flaps, 1510
// unknowns, and for the 2416-panel pair; below ~1500 unknowns the dense LU costs little).
enum class LinearSolver { kAuto, kDenseLu, kGmres };
std::string ToString(LinearSolver solver);  // "auto", "dense_lu", "gmres"
bool FromString(const std::string& text, LinearSolver* solver);
inline constexpr int kAutoIterativeBodies = 2;
inline constexpr int kAutoIterativeUnknowns = 1500;

struct BemOptions {
  double rankine_near_factor = 6.0;  // [-] exact Rankine integrals within this many diameters
  double wave_near_factor = 3.0;     // [-] Gauss rule for W within this many diameters of the
                                     // panel's free-surface image
  int wave_quadrature_order = 3;     // Gauss points per direction for near wave parts (1..4)
  // Flux test of the normal-derivative equations (influence_matrix.h): within this many source
  // diameters the Rankine parts' normal velocity is averaged over the target panel instead of
  // taken at its centroid, which removes the O(h) curvature error of flat panels on curved
  // hulls; 0 gives plain centroid collocation (NEMOH, Capytaine).
  double flux_test_factor = 2.0;          // [-] panel diameters
  int flux_test_order = 4;                // Gauss points per direction on the target panel (1..4)
  double flux_test_max_angle_deg = 30.0;  // [deg] only between panels meeting at a smaller angle
  // Use the y = 0 symmetry plane when every body (and lid) is symmetric and no panel straddles
  // it: the symmetric and antisymmetric half problems are solved on the y > 0 half (half the
  // unknowns, a quarter of each LU); the results equal the full solve's to rounding.
  bool use_symmetry = true;
  // With use_symmetry, also use a mirror plane x = const of the whole mesh when there is one (two
  // identical flaps, each symmetric fore and aft, as the reference device): four quarter problems,
  // half the assembly and a quarter of the LU work of the two half problems; the results equal
  // the full solve's to rounding.
  bool use_x_symmetry = true;
  // Irregular-frequency removal (extended boundary integral equation): every body's
  // Body::lid_panels become extra unknowns, lowered by lid_depth_factor times their size below
  // z = 0, on which dphi/dn = 0 is imposed from below (the interior then has no Dirichlet
  // eigenvalues; the thin layer above the lid has its first at K ~ 1 / depth). Bodies without
  // lid panels (fully submerged ones, or meshes built without add_lid) are solved as before.
  bool remove_irregular_frequencies = true;
  double lid_depth_factor = 0.1;  // [-] lid depth / lid panel size
  // Factorise in single precision and refine the solution with double-precision residuals to
  // 1e-14 of the right-hand side (falls back to a double-precision LU when that fails).
  bool mixed_precision_lu = true;
  int threads = 0;  // OpenMP threads for assembly and LU; 0: the OpenMP default
  // See LinearSolver. With the symmetry planes in use (use_symmetry and a symmetric mesh), kAuto
  // solves their half or quarter problems dense; kGmres solves the whole problem iteratively.
  LinearSolver linear_solver = LinearSolver::kAuto;
  double aca_tolerance = 1e-6;    // [-] relative error of each compressed coupling block (kGmres)
  double gmres_tolerance = 1e-9;  // [-] relative residual of every right-hand side (kGmres)
  int gmres_max_iterations = 300;
  bool IsValid(std::string* error) const;
};
const OptionTable<BemOptions>& BemOptionTable();

struct BemSummary {
  Termination termination = Termination::kNotRun;
  std::string message = "SolveFrequency was not called.";
  double wall_time_s = 0.0;      // [s] whole call
  double assembly_time_s = 0.0;  // [s] influence matrices
  double solve_time_s = 0.0;     // [s] LU and back substitution
  int panel_count = 0;
  double reciprocal_condition = 0.0;  // LU estimate of 1 / cond_1 of the system
  bool used_symmetry = false;         // the y = 0 half problems were solved
  bool used_x_symmetry = false;       // ... and quartered by a mirror plane x = const
  int lid_panel_count = 0;            // lid unknowns (irregular-frequency removal)
  // The path taken: kDenseLu or kGmres (never kAuto); for kGmres the iterations (the largest
  // over the right-hand sides), the relative residual |rhs - D sigma| / |rhs| (D as compressed),
  // the ACA tolerance and the stored fraction of the dense S and D.
  LinearSolver linear_solver = LinearSolver::kDenseLu;
  int gmres_iterations = 0;
  double gmres_residual = 0.0;
  double aca_tolerance = 0.0;      // 0: no compression
  double compression_ratio = 1.0;  // stored entries / N^2 entries of S and D
  int compressed_blocks = 0;       // coupling blocks stored low-rank
  int coupling_blocks = 0;         // coupling blocks between bodies (kGmres)
  // The path in words: "2 mirror planes (y = 0, x = const): 4 quarter problems, dense LU
  // (LAPACK)", "no mirror plane, GMRES (block Jacobi): 14 iterations, residual 3.1e-10, ACA
  // tolerance 1e-06: 90 of 90 coupling blocks low-rank, 8.2 % of the dense entries". A
  // successful solve also leaves it in `message` (which the BEM caches keep).
  std::string SolverReport() const;
  std::string BriefReport() const;  // one line for logs and reports
};

// Coefficients at one frequency. Mode indices follow the `modes` argument, heading indices the
// `headings` argument.
struct FrequencyResult {
  double omega = 0.0;            // [rad/s]
  double wave_number = 0.0;      // [rad/m]
  std::vector<double> headings;  // [rad]
  Eigen::MatrixXd added_mass;    // M x M: [i][j] force on mode i from acceleration of mode j
                                 // [kg, kg m, kg m^2]
  Eigen::MatrixXd damping;       // M x M [kg/s, kg m/s, kg m^2/s]
  Eigen::MatrixXcd excitation;   // M x H per unit wave amplitude [N/m, N m/m], exp(+i omega t)
  Eigen::MatrixXcd froude_krylov;
  Eigen::MatrixXcd diffraction;
  Eigen::MatrixXcd haskind;  // excitation from the radiation potentials (cross-check)
  // Nw x (M + H): the potential at the wetted panels' centroids, radiation per unit mode velocity
  // (columns 0..M-1) then diffraction per unit wave amplitude (columns M..M+H-1). Rows follow
  // the bodies' wetted panels in order, without the panels resting on the sea bed (Kochin
  // functions and mean drift, hydro/bem/kochin.h).
  Eigen::MatrixXcd wetted_potential;
};

// What one SolveFrequency call can leave for the next on the same mesh: the Rankine parts of the
// influence matrices (the source 1/r and its images in the free surface and the sea bed), which
// do not depend on the frequency. SolveSweep keeps one for all its frequencies (the gain per
// frequency is in BENCHMARKS.md, BM_FinePairSweep). The cache checks its key (the
// unknowns' panels, the images of the Green function, the options that shape the Rankine parts)
// on every call and rebuilds itself when it differs, so a stale cache gives the right answer.
// It holds one real matrix pair per problem (whole, half or quarter mesh). Not thread-safe: one
// per thread.
class BemCache {
 public:
  BemCache();
  ~BemCache();
  BemCache(const BemCache&) = delete;
  BemCache& operator=(const BemCache&) = delete;
  struct Data;                 // defined in bem_solver.cc
  std::unique_ptr<Data> data;  // null until the first solve
  int builds = 0;              // how often the Rankine parts were assembled (for tests)
};

// True when every vertex of p lies on the sea bed z = -depth (within 1e-5 depth, for meshes
// stored in single precision): a face resting on the bed, not wetted, so not an unknown of the
// BEM. Always false in deep water (depth = inf).
bool OnSeaBed(const Panel& p, double depth);

// The wetted panels of `mesh` (every panel not OnSeaBed), body after body, with their body index:
// the surface the post-processing integrals (Kochin functions, interaction characteristics) run
// over, as SolveFrequency's unknowns do.
struct WettedPanel {
  const Panel* panel = nullptr;
  int body = 0;
};
std::vector<WettedPanel> WettedPanels(const Mesh& mesh, double depth);

// Solves the radiation and diffraction problems of `mesh` at omega [rad/s] for every mode and
// every heading [rad], in deep water (environment.depth_m = inf, InfiniteDepthGreen) or finite
// depth (FiniteDepthGreen, finite-depth incident wave). Bad input (no panels, a mode's body out
// of range, omega <= 0, invalid options, a vertex below the sea bed) throws InputError. Panels
// lying on the sea bed (a base resting on it, as NEMOH meshes store it) are not wetted and are
// left out. A singular
// system or non-finite numbers are reported in the summary; *result is then left unchanged.
BemSummary SolveFrequency(const Mesh& mesh, const std::vector<Mode>& modes,
                          const Environment& environment, double omega,
                          const std::vector<double>& headings, const BemOptions& options,
                          FrequencyResult* result);
// The same, reusing (and filling) *cache's frequency-independent parts; cache may be null.
BemSummary SolveFrequency(const Mesh& mesh, const std::vector<Mode>& modes,
                          const Environment& environment, double omega,
                          const std::vector<double>& headings, const BemOptions& options,
                          BemCache* cache, FrequencyResult* result);

// An incident field other than a plane wave: its potential [m^2/s] and velocity [m/s] at a
// point of the fluid, exp(+i omega t). It must satisfy the free-surface and sea-bed conditions
// at the frequency of the solve (e.g. a cylindrical partial wave, hydro/interaction).
using IncidentField = std::function<void(const Eigen::Vector3d& x, std::complex<double>* potential,
                                         Eigen::Vector3cd* velocity)>;

// SolveFrequency with the diffraction problems of `fields` instead of plane waves (the hook of
// the array interaction model, hydro/interaction/bem_characteristics.h): result->headings is
// empty, and the excitation, Froude-Krylov, diffraction and Haskind columns and the diffraction
// columns of wetted_potential follow `fields`. Same errors as SolveFrequency; an empty field
// throws InputError.
BemSummary SolveFrequencyForIncidentFields(const Mesh& mesh, const std::vector<Mode>& modes,
                                           const Environment& environment, double omega,
                                           const std::vector<IncidentField>& fields,
                                           const BemOptions& options, BemCache* cache,
                                           FrequencyResult* result);

// An upper estimate of the memory [bytes] SolveFrequency needs for `unknowns` panels (wetted
// and lid) with `modes` modes and `headings` headings: the complex influence matrices S and D
// (16 bytes x unknowns^2 each), the Rankine parts the cache keeps (8 x unknowns^2 each), the LU
// factor (16 x unknowns^2) and the right-hand sides; symmetry only lowers it.
double EstimateBemMemoryBytes(long unknowns, int modes, int headings);
// The machine's physical memory [bytes]; 0 when it cannot be told.
double PhysicalMemoryBytes();
// Throws InputError (key "flap.panel_size_m", the estimate and the machine's memory) when
// EstimateBemMemoryBytes exceeds PhysicalMemoryBytes; `what` names the problem in the message.
void CheckBemMemory(long unknowns, int modes, int headings, const std::string& what);

}  // namespace flapfarm::hydro

#endif  // FLAPFARM_HYDRO_BEM_BEM_SOLVER_H_
