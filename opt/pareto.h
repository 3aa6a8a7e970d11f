#ifndef FLAPFARM_OPT_PARETO_H_
#define FLAPFARM_OPT_PARETO_H_

// Pareto fronts of a MultiObjectiveProblem (all objectives minimised; for AEP use -AEP):
//   EpsilonConstraintFront: minimise one objective with the others bounded, f_c <= eps, eps
//     stepped evenly between the anchors (each objective minimised alone); 1 bounded objective
//     gives a curve, 2 a surface on an eps grid (snake order). Each solve is warm-started from the
//     previous one along its chain: the front's points are split into `chains` fixed, contiguous
//     chains (1: one chain over the whole front), each started from the nearest anchor.
// Distribution (issue 17): the anchors and then the chains are the blocks of options.runner
// (base/block_runner.h). A block's result depends only on its index and on the anchors, so the
// front is bit for bit the same on any number of processes; the number of chains is part of the
// study (it changes the warm starts), the number of processes is not.
//   WeightedSumFront: minimise w f_a / s_a + (1 - w) f_b / s_b, w in [0, 1], for comparison (it
//     misses the non-convex parts of a front).
// Failed and dominated points are filtered out of `points` and kept in `rejected`.
// Hypervolume (minimisation, against a reference point worse than every point): exact in 2-D
// (sweep) and exact in 3-D (slices along the third objective, each a 2-D sweep).

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "base/block_runner.h"
#include "base/options.h"
#include "base/progress.h"
#include "opt/ipopt_driver.h"
#include "opt/nlp_problem.h"

namespace flapfarm::opt {

struct ParetoOptions {
  int points = 9;  // per bounded objective (the surface has points^2 solves)
  double feasibility_tolerance = kFeasibilityTolerance;  // largest violation of a kept point
  // Ipopt iterations per front solve (replaces ipopt.max_iterations there): a solve that has not
  // converged by then is rejected anyway.
  int max_iterations = 500;
  // Independent warm-started chains the front's points are split into (a surface: its rows), the
  // unit of work of an MPI job; at most the points of the front (rows of a surface).
  int chains = 1;
  IpoptOptions ipopt;
  // Who runs the anchors and the chains, each one block; null: one after another on this
  // process. Not in the option table (set by the caller, e.g. the study's process runner).
  BlockRunner* runner = nullptr;
  // Called after every solve of a front (anchors included) with solves done of those planned;
  // not in the option table (set by the caller, e.g. a study's progress printer).
  ProgressCallback progress;
  bool IsValid(std::string* error) const;  // ipopt has its own table
};
const OptionTable<ParetoOptions>& ParetoOptionTable();

struct ParetoPoint {
  Eigen::VectorXd x;           // the problem's variables
  Eigen::VectorXd objectives;  // all objectives of the problem
  Eigen::VectorXd epsilon;     // the bounds used (epsilon-constraint) or the weight (weighted sum)
  SolverSummary solver;
};

struct ParetoFront {
  std::string method;                 // "epsilon_constraint" or "weighted_sum"
  std::vector<int> objectives;        // indices of the objectives the front is over
  std::vector<ParetoPoint> points;    // non-dominated, feasible, sorted by the first objective
  std::vector<ParetoPoint> rejected;  // failed, infeasible or dominated
  std::vector<ParetoPoint> anchors;   // each objective minimised alone
  int solves = 0;
  // Hypervolume of `points` over `objectives` against `reference` (same size as objectives).
  double Hypervolume(const Eigen::VectorXd& reference) const;
};

// `primary` minimised; `bounded` (1 or 2 other objective indices) constrained. Rethrows what the
// problem threw; throws InputError for invalid options or indices.
ParetoFront EpsilonConstraintFront(const MultiObjectiveProblem& problem, int primary,
                                   const std::vector<int>& bounded, const Eigen::VectorXd& x0,
                                   const ParetoOptions& options);

ParetoFront WeightedSumFront(const MultiObjectiveProblem& problem, int first, int second,
                             const Eigen::VectorXd& x0, const ParetoOptions& options);

// Indices of the points not dominated by any other (ties: the first copy kept).
std::vector<int> NondominatedIndices(const std::vector<Eigen::VectorXd>& points);

// The knee of a two-objective front: of `points` (objective vectors, each with the two objectives
// at `a` and `b`), the one farthest from the straight line through the two extremes of the
// front, each objective scaled by its range over the points (the largest marginal trade-off;
// Das 1999, "On characterizing the knee of the Pareto curve"). -1 for fewer than three points or
// a front with no spread in either objective.
int KneeIndex(const std::vector<Eigen::VectorXd>& points, int a, int b);

// Exact hypervolumes; points not strictly better than `reference` in every objective are ignored.
double Hypervolume2D(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& reference);
double Hypervolume3D(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& reference);

}  // namespace flapfarm::opt

#endif  // FLAPFARM_OPT_PARETO_H_
