#ifndef FLAPFARM_OPT_IPOPT_DRIVER_H_
#define FLAPFARM_OPT_IPOPT_DRIVER_H_

// Local solves of an NlpProblem with Ipopt (TNLP interface). Every Ipopt option flapfarm uses is
// set from IpoptOptions and the application is initialised with Initialize(""), so a stray
// ipopt.opt in the working directory is never read. Exact first derivatives; the Hessian is
// approximated (limited-memory). An exception thrown by the problem inside an Ipopt callback is
// caught, stops the solve (the callback returns false) and is rethrown after Ipopt returns.
//
//   SolverSummary s = SolveWithIpopt(problem, x0, IpoptOptions{});
//   if (s.success) use(s.x);  // s.status: "Solve_Succeeded", ...

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "base/options.h"
#include "opt/nlp_problem.h"

namespace flapfarm::opt {

struct IpoptOptions {
  double tolerance = 1e-9;                       // Ipopt "tol"
  double acceptable_tolerance = 1e-6;            // "acceptable_tol"
  double constraint_violation_tolerance = 1e-8;  // "constr_viol_tol"
  int max_iterations = 500;                      // "max_iter"
  double max_cpu_time_s = 600.0;                 // "max_cpu_time"
  std::string hessian_approximation = "limited-memory";
  int limited_memory_max_history = 10;
  std::string linear_solver = "mumps";
  std::string mu_strategy = "adaptive";
  std::string nlp_scaling_method = "gradient-based";
  double bound_relax_factor = 1e-10;
  int print_level = 0;  // 0: silent
  // Ipopt's own derivative checker (RunIpoptDerivativeTest): "none" or "first-order" (gradient of
  // the objective and Jacobian of the constraints against forward differences; the Hessian is
  // approximated, so there is no second-order test). Ipopt's "derivative_test_tol" and
  // "derivative_test_perturbation".
  std::string derivative_test = "none";
  double derivative_test_tolerance = 1e-4;
  double derivative_test_perturbation = 1e-8;

  bool IsValid(std::string* error) const;
};
const OptionTable<IpoptOptions>& IpoptOptionTable();

// How one solve (Ipopt, NLopt or a combination) ended.
struct SolverSummary {
  std::string solver;              // "ipopt", "nlopt GN_DIRECT_L", ...
  std::string status = "not_run";  // Ipopt ApplicationReturnStatus or NLopt result, as text
  bool success = false;  // converged (Ipopt: Solve_Succeeded or Solved_To_Acceptable_Level)
  int iterations = 0;
  int evaluations = 0;  // objective evaluations
  double objective = 0.0;
  double max_constraint_violation = 0.0;
  double wall_time_s = 0.0;
  Eigen::VectorXd x;  // final point
  std::string BriefReport() const;
};

// Largest constraint violation of a point an optimiser may call its optimum. Ipopt's
// "Solved_To_Acceptable_Level" counts as success with violations up to acceptable_constr_viol_tol
// (Ipopt's default 1e-2), far beyond what a design may break its limits by; constraints here are
// scaled to order 1, so 1e-6 is a millionth of a limit. (ParetoOptions::feasibility_tolerance is
// the same default for the front, a config key there.)
constexpr double kFeasibilityTolerance = 1e-6;

// A solve that converged to a feasible point (violation <= kFeasibilityTolerance; a NaN violation
// is infeasible): the only kind of solve an optimiser may report as its optimum.
bool IsFeasibleOptimum(const SolverSummary& summary);

// What Ipopt's derivative checker said at one point: every entry of grad f and of the constraint
// Jacobian compared with Ipopt's forward difference, its relative error, and the entries above
// derivative_test_tolerance ("flagged", marked * in Ipopt's output).
struct DerivativeTestSummary {
  bool run = false;                 // the checker ran and its output was read
  int entries = 0;                  // entries compared
  int flagged = 0;                  // entries Ipopt flagged
  double max_relative_error = 0.0;  // Ipopt's relative error, largest over the entries
  std::string worst_entry;          // e.g. "grad_f[3]" or "jac_g[2,4]"
  struct Entry {
    std::string name;  // "grad_f[3]", "jac_g[2,4]" (Ipopt's indices)
    double exact = 0.0, approximation = 0.0, relative_error = 0.0;
    bool flagged = false;
  };
  std::vector<Entry> table;  // every entry compared, in Ipopt's order
  std::string output;        // the checker's text as Ipopt printed it
  std::string BriefReport() const;
};

// Runs Ipopt's derivative checker (options.derivative_test, which must not be "none") at x0
// (clipped to the bounds) and no iteration, capturing its output through an Ipopt journal.
// Throws InputError for invalid options; rethrows what the problem threw.
DerivativeTestSummary RunIpoptDerivativeTest(const NlpProblem& problem, const Eigen::VectorXd& x0,
                                             const IpoptOptions& options);

// Solves from x0 (clipped to the bounds). Throws InputError for invalid options; rethrows what
// the problem threw. Ipopt failures are reported in the summary, never thrown.
SolverSummary SolveWithIpopt(const NlpProblem& problem, const Eigen::VectorXd& x0,
                             const IpoptOptions& options);

}  // namespace flapfarm::opt

#endif  // FLAPFARM_OPT_IPOPT_DRIVER_H_
