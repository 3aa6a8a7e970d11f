#ifndef FLAPFARM_HYDRO_BEM_BLOCK_SOLVER_H_
#define FLAPFARM_HYDRO_BEM_BLOCK_SOLVER_H_

// The BEM system of several bodies, D sigma = rhs and phi = S sigma (influence_matrix.h), solved
// without forming S and D whole: block by body. Each body's own (diagonal) blocks are assembled
// dense and D_bb factorised once (a body that is a translated copy of another, PanelCopies,
// shares its blocks and its factorisation); the coupling blocks between two bodies are compressed
// by adaptive cross approximation (aca.h) of the stacked block [S_bc; L D_bc] (L the distance of
// the two bodies' centres, which gives both parts one scale), to `aca_tolerance` relative in the
// Frobenius norm, or kept dense when the bodies are too close for a low rank to pay. D sigma =
// rhs is solved by GMRES (gmres.h) preconditioned by the diagonal blocks' inverses (block
// Jacobi): a body's own blocks carry its near field, the coupling is a small perturbation, so a
// few tens of iterations reach gmres_tolerance. Memory and time grow with the sum of the blocks'
// ranks instead of N^2 (storage) and N^3 (LU).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hydro/bem/influence_matrix.h"

namespace flapfarm::hydro {

struct BlockSolverOptions {
  double aca_tolerance = 1e-6;    // [-] relative Frobenius error of each compressed block
  double gmres_tolerance = 1e-9;  // [-] relative residual of every right-hand side
  int gmres_max_iterations = 300;
  int threads = 1;  // OpenMP threads for the blocks' assembly and products
  // Factorise the diagonal blocks (the preconditioner) in single precision ([bem]
  // mixed_precision_lu): GMRES iterates to gmres_tolerance whatever the preconditioner's
  // precision, and the factorisation costs about half.
  bool single_precision_preconditioner = false;
};

struct BlockSolverSummary {
  bool converged = false;
  std::string message;             // why not converged (empty when it did)
  int iterations = 0;              // GMRES, the largest over the right-hand sides
  double relative_residual = 0.0;  // the largest |rhs - D sigma| / |rhs|, D as compressed
  double compression_ratio = 1.0;  // stored entries of S and D / their N^2 (dense) entries each
  int bodies = 0;
  int factorised_bodies = 0;        // distinct diagonal blocks factorised (copies share one)
  int compressed_blocks = 0;        // coupling blocks stored low-rank
  int dense_blocks = 0;             // coupling blocks stored dense
  int max_rank = 0;                 // the largest rank of a compressed block
  double reciprocal_condition = 0;  // the smallest of the diagonal blocks' LU estimates
  double assembly_time_s = 0;       // [s] blocks, compression and factorisations
  double solve_time_s = 0;          // [s] GMRES and phi = S sigma
};

// The frequency-independent Rankine parts (real) of the diagonal blocks, one per distinct body in
// the order SolveBlockSystem meets them, kept by a sweep (BemCache): empty until the first solve
// fills it. The caller keys it to the panels, the images and the options (BemCache::Data).
struct BlockRankineCache {
  std::vector<Eigen::MatrixXd> s, d;
};

// Solves D sigma = rhs for the `panels` (each in body[i]; a body's panels need not be contiguous)
// and returns *phi = S sigma (resized to N x K). copies: from FindTranslatedCopies(panels, body,
// false, ...), may be null. cache (may be null): the diagonal blocks' Rankine parts, filled on
// the first call and reused after. The assembly follows `options` of the influence matrices
// exactly, so with aca_tolerance -> 0 the result tends to the dense solve's.
BlockSolverSummary SolveBlockSystem(const std::vector<const Panel*>& panels,
                                    const std::vector<int>& body, const GreenFunction& green,
                                    const InfluenceOptions& influence, const PanelCopies* copies,
                                    const Eigen::MatrixXcd& rhs, const BlockSolverOptions& options,
                                    BlockRankineCache* cache, Eigen::MatrixXcd* phi);

}  // namespace flapfarm::hydro

#endif  // FLAPFARM_HYDRO_BEM_BLOCK_SOLVER_H_
