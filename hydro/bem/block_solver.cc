#include "hydro/bem/block_solver.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <map>
#include <string>
#include <utility>

#include "base/check.h"
#include "hydro/bem/aca.h"
#include "hydro/bem/dense_lu.h"
#include "hydro/bem/gmres.h"

namespace flapfarm::hydro {
namespace {

using Complex = std::complex<double>;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// A coupling block: the influence of body `source` on the panels of body `target`, dense or
// low-rank (S ~ us v^T, D ~ ud v^T).
struct Coupling {
  int target = 0, source = 0;
  bool low_rank = false;
  Eigen::MatrixXcd s, d;    // dense: m x n
  Eigen::MatrixXcd us, ud;  // low rank: m x k
  Eigen::MatrixXcd v;       // n x k
};

// The block structure of one system.
struct Blocks {
  std::vector<std::vector<int>> members;         // panel indices of each body
  std::vector<int> original;                     // the body whose diagonal blocks body b uses
  std::vector<Eigen::MatrixXcd> s_self, d_self;  // per body that is its own original
  std::vector<DenseLu> lu;                       // of d_self
  std::vector<Coupling> couplings;
};

// x's rows of body b's panels.
Eigen::MatrixXcd Gather(const Eigen::MatrixXcd& x, const std::vector<int>& rows) {
  Eigen::MatrixXcd out(rows.size(), x.cols());
  for (size_t a = 0; a < rows.size(); ++a) out.row(a) = x.row(rows[a]);
  return out;
}

// y = M x for M = S (use_s) or D, blockwise; parallel over target bodies.
void Apply(const Blocks& blocks, bool use_s, const Eigen::MatrixXcd& x, int threads,
           Eigen::MatrixXcd* y) {
  const int nb = static_cast<int>(blocks.members.size());
  std::vector<Eigen::MatrixXcd> xs(nb);
  for (int b = 0; b < nb; ++b) xs[b] = Gather(x, blocks.members[b]);
  // Couplings grouped by target (they were built target-major).
  std::vector<std::vector<int>> by_target(nb);
  for (size_t k = 0; k < blocks.couplings.size(); ++k) {
    by_target[blocks.couplings[k].target].push_back(static_cast<int>(k));
  }
  y->resize(x.rows(), x.cols());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int b = 0; b < nb; ++b) {
    const int o = blocks.original[b];
    Eigen::MatrixXcd yb = (use_s ? blocks.s_self[o] : blocks.d_self[o]) * xs[b];
    for (int k : by_target[b]) {
      const Coupling& c = blocks.couplings[k];
      if (c.low_rank) {
        if (c.v.cols() == 0) continue;
        const Eigen::MatrixXcd t = c.v.transpose() * xs[c.source];
        yb.noalias() += (use_s ? c.us : c.ud) * t;
      } else {
        yb.noalias() += (use_s ? c.s : c.d) * xs[c.source];
      }
    }
    for (size_t a = 0; a < blocks.members[b].size(); ++a) y->row(blocks.members[b][a]) = yb.row(a);
  }
}

// y = blockdiag(D_bb)^-1 x: one triangular solve per body with its block's factors (bodies that
// share a block share its factors), the bodies in parallel. Each body's solve is the same
// arithmetic for any thread count (OpenBLAS runs each call on its own thread inside the region).
void Precondition(const Blocks& blocks, const Eigen::MatrixXcd& x, int threads,
                  Eigen::MatrixXcd* y) {
  const int nb = static_cast<int>(blocks.members.size());
  y->resize(x.rows(), x.cols());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads) if (threads > 1 && nb > 1)
  for (int b = 0; b < nb; ++b) {
    const std::vector<int>& rows = blocks.members[b];
    const Eigen::MatrixXcd solved = blocks.lu[blocks.original[b]].Solve(Gather(x, rows));
    for (size_t a = 0; a < rows.size(); ++a) y->row(rows[a]) = solved.row(a);
  }
}

// Centre (mean of vertices) and radius (largest vertex distance from it) of a body's panels.
void Extent(const std::vector<const Panel*>& panels, const std::vector<int>& members,
            Eigen::Vector3d* centre, double* radius) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (int i : members) {
    for (int k = 0; k < panels[i]->vertex_count; ++k) {
      sum += panels[i]->vertices[k];
      ++count;
    }
  }
  *centre = sum / std::max(count, 1);
  *radius = 0.0;
  for (int i : members) {
    for (int k = 0; k < panels[i]->vertex_count; ++k) {
      *radius = std::max(*radius, (panels[i]->vertices[k] - *centre).norm());
    }
  }
}

}  // namespace

BlockSolverSummary SolveBlockSystem(const std::vector<const Panel*>& panels,
                                    const std::vector<int>& body, const GreenFunction& green,
                                    const InfluenceOptions& influence, const PanelCopies* copies,
                                    const Eigen::MatrixXcd& rhs, const BlockSolverOptions& options,
                                    BlockRankineCache* cache, Eigen::MatrixXcd* phi) {
  FLAPFARM_CHECK(panels.size() == body.size() && rhs.rows() == static_cast<int>(panels.size()));
  FLAPFARM_CHECK(influence.include_rankine && influence.include_wave);
  const Clock::time_point t0 = Clock::now();
  const int n = static_cast<int>(panels.size());
  const int threads = std::max(1, options.threads);
  BlockSolverSummary summary;
  Blocks blocks;
  std::vector<int> body_ids, panel_block(n);
  for (int i = 0; i < n; ++i) {
    auto it = std::find(body_ids.begin(), body_ids.end(), body[i]);
    if (it == body_ids.end()) {
      body_ids.push_back(body[i]);
      blocks.members.emplace_back();
      it = body_ids.end() - 1;
    }
    const int b = static_cast<int>(it - body_ids.begin());
    blocks.members[b].push_back(i);
    panel_block[i] = b;
  }
  const int nb = static_cast<int>(blocks.members.size());
  summary.bodies = nb;
  blocks.original.resize(nb);
  for (int b = 0; b < nb; ++b) {
    const int first = blocks.members[b][0];
    blocks.original[b] =
        copies != nullptr && copies->group[first] >= 0 ? panel_block[copies->original[first]] : b;
  }
  const InfluenceEntries entries(panels, green, influence);

  // Diagonal blocks, one per distinct body: dense, columns in parallel; D factorised.
  blocks.s_self.resize(nb);
  blocks.d_self.resize(nb);
  blocks.lu.resize(nb);
  double stored = 0.0;  // complex numbers kept for S and D together
  for (int o = 0; o < nb; ++o) {
    if (blocks.original[o] != o) continue;
    const std::vector<int>& mem = blocks.members[o];
    const int m = static_cast<int>(mem.size());
    Eigen::MatrixXcd& s = blocks.s_self[o];
    Eigen::MatrixXcd& d = blocks.d_self[o];
    std::vector<const Panel*> own;
    for (int i : mem) own.push_back(panels[i]);
    InfluenceOptions self_options = influence;
    self_options.threads = threads;
    if (cache == nullptr) {
      AssembleInfluenceMatrices(own, green, self_options, 0, nullptr, &s, &d);
    } else {
      // The Rankine part from the cache (assembled into it on the first call), the wave part now.
      const size_t slot = static_cast<size_t>(summary.factorised_bodies);
      if (cache->s.size() <= slot) {
        InfluenceOptions rankine = self_options;
        rankine.include_wave = false;
        Eigen::MatrixXcd rs, rd;
        AssembleInfluenceMatrices(own, green, rankine, 0, nullptr, &rs, &rd);
        cache->s.push_back(rs.real());
        cache->d.push_back(rd.real());
      }
      self_options.include_rankine = false;
      AssembleInfluenceMatrices(own, green, self_options, 0, nullptr, &s, &d);
      AddRankinePart(cache->s[slot], threads, &s);
      AddRankinePart(cache->d[slot], threads, &d);
    }
    if (!blocks.lu[o].Compute(d, options.single_precision_preconditioner, threads)) {
      summary.message =
          "the diagonal block of body " + std::to_string(body_ids[o]) + " is singular";
      summary.reciprocal_condition = 0.0;
      phi->setConstant(n, rhs.cols(), Complex(std::nan(""), 0.0));
      return summary;
    }
    const double rc = blocks.lu[o].ReciprocalCondition();
    summary.reciprocal_condition =
        summary.factorised_bodies == 0 ? rc : std::min(summary.reciprocal_condition, rc);
    stored += 2.0 * m * m;
    ++summary.factorised_bodies;
  }

  // Coupling blocks, target-major: compressed by ACA of [S; L D], dense when that fails.
  std::vector<Eigen::Vector3d> centre(nb);
  std::vector<double> radius(nb);
  for (int b = 0; b < nb; ++b) Extent(panels, blocks.members[b], &centre[b], &radius[b]);
  for (int b = 0; b < nb; ++b) {
    for (int c = 0; c < nb; ++c) {
      if (b == c) continue;
      Coupling cp;
      cp.target = b;
      cp.source = c;
      blocks.couplings.push_back(std::move(cp));
    }
  }
  const int nc = static_cast<int>(blocks.couplings.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int k = 0; k < nc; ++k) {
    Coupling& cp = blocks.couplings[k];
    const std::vector<int>& rows = blocks.members[cp.target];
    const std::vector<int>& cols = blocks.members[cp.source];
    const int m = static_cast<int>(rows.size()), nn = static_cast<int>(cols.size());
    const double scale = (centre[cp.target] - centre[cp.source]).norm();
    // Rows of S and D for a target panel, computed together and kept for the other half.
    std::map<int, std::pair<Eigen::VectorXcd, Eigen::VectorXcd>> row_cache;
    const auto row = [&](int r, Eigen::VectorXcd* out) {
      const int a = r % m;
      auto it = row_cache.find(a);
      if (it == row_cache.end()) {
        Eigen::VectorXcd sr(nn), dr(nn);
        for (int j = 0; j < nn; ++j) entries.Entry(rows[a], cols[j], &sr(j), &dr(j));
        it = row_cache.emplace(a, std::make_pair(std::move(sr), std::move(dr))).first;
      }
      *out = r < m ? it->second.first : Eigen::VectorXcd(scale * it->second.second);
    };
    const auto col = [&](int j, Eigen::VectorXcd* out) {
      out->resize(2 * m);
      for (int a = 0; a < m; ++a) {
        Complex s, d;
        entries.Entry(rows[a], cols[j], &s, &d);
        (*out)(a) = s;
        (*out)(m + a) = scale * d;
      }
    };
    // A low rank pays while it stores less than the dense block: k (2m + n) < 2 m n.
    const int max_rank = std::max(1, std::min(m, nn) / 3);
    LowRankBlock lr;
    const bool scale_ok = scale > 0.0;
    if (scale_ok &&
        AdaptiveCrossApproximation(2 * m, nn, row, col, options.aca_tolerance, max_rank, &lr)) {
      cp.low_rank = true;
      cp.us = lr.u.topRows(m);
      cp.ud = lr.u.bottomRows(m) / scale;
      cp.v = std::move(lr.v);
    } else {
      entries.Block(rows, cols, &cp.s, &cp.d);
    }
  }
  for (const Coupling& cp : blocks.couplings) {
    if (cp.low_rank) {
      ++summary.compressed_blocks;
      summary.max_rank = std::max(summary.max_rank, static_cast<int>(cp.v.cols()));
      stored += static_cast<double>(cp.us.size() + cp.ud.size() + cp.v.size());
    } else {
      ++summary.dense_blocks;
      stored += 2.0 * cp.s.size();
    }
  }
  summary.compression_ratio = stored / (2.0 * n * static_cast<double>(n));
  const Clock::time_point t1 = Clock::now();
  summary.assembly_time_s = Seconds(t0, t1);

  const LinearOperator apply_d = [&](const Eigen::MatrixXcd& x, Eigen::MatrixXcd* y) {
    Apply(blocks, false, x, threads, y);
  };
  const LinearOperator precondition = [&](const Eigen::MatrixXcd& x, Eigen::MatrixXcd* y) {
    Precondition(blocks, x, threads, y);
  };
  GmresOptions gmres;
  gmres.tolerance = options.gmres_tolerance;
  gmres.max_iterations = options.gmres_max_iterations;
  Eigen::MatrixXcd sigma;
  const GmresSummary gs = SolveGmres(apply_d, precondition, rhs, gmres, &sigma);
  summary.converged = gs.converged;
  if (!gs.converged) {
    summary.message = "GMRES stopped at relative residual " + std::to_string(gs.relative_residual) +
                      " after " + std::to_string(gs.iterations) + " iterations";
  }
  summary.iterations = gs.iterations;
  summary.relative_residual = gs.relative_residual;
  Apply(blocks, true, sigma, threads, phi);
  summary.solve_time_s = Seconds(t1, Clock::now());
  return summary;
}

}  // namespace flapfarm::hydro
