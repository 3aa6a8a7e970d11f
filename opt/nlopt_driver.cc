#include "opt/nlopt_driver.h"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>

#include "base/byte_stream.h"
#include "base/check.h"
#include "base/error.h"

namespace flapfarm::opt {
namespace {

// The local searches of MLSL stop at these relative changes of the penalised objective and of
// the point: coarse, because Ipopt polishes the best of them to its own tolerance.
constexpr double kMlslLocalFtolRel = 1e-8;
constexpr double kMlslLocalXtolRel = 1e-4;

struct Context {
  const NlpProblem* problem = nullptr;
  Eigen::VectorXd xl, xu, gl, gu;
  std::vector<int> free;  // indices of the free variables
  double penalty = 0.0;
  nlopt_opt opt = nullptr;
  std::exception_ptr error;
  std::vector<std::pair<double, Eigen::VectorXd>> evaluated;
  const GlobalOptions* options = nullptr;
  Eigen::VectorXd Full(const double* y) const {
    Eigen::VectorXd x = xl;
    for (size_t i = 0; i < free.size(); ++i) x(free[i]) = y[i];
    return x;
  }
};

// f + penalty sum v_j^2 with v_j the violation of constraint j; with `gradient` (over all
// variables) its exact gradient, C^0 in x like the penalty's square. HUGE_VAL (gradient zero)
// where the problem cannot be evaluated.
double Penalised(Context* c, const Eigen::VectorXd& x, Eigen::VectorXd* gradient = nullptr) {
  double f = 0.0;
  Eigen::VectorXd g, df;
  Eigen::MatrixXd dg;
  const bool ok = c->problem->Evaluate(x, &f, gradient != nullptr ? &df : nullptr, &g,
                                       gradient != nullptr ? &dg : nullptr);
  if (!ok || !std::isfinite(f)) {
    if (gradient != nullptr) gradient->setZero(x.size());
    return HUGE_VAL;
  }
  double viol = 0.0;
  if (gradient != nullptr) *gradient = df;
  for (int j = 0; j < g.size(); ++j) {
    const double below = c->gl(j) - g(j), above = g(j) - c->gu(j);
    const double v = std::max({0.0, below, above});
    viol += v * v;
    if (gradient != nullptr && v > 0.0) {
      *gradient += (below > above ? -2.0 : 2.0) * c->penalty * v * dg.row(j).transpose();
    }
  }
  return f + c->penalty * viol;
}

double Objective(unsigned n, const double* y, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  if (c->error != nullptr) return HUGE_VAL;
  try {
    const Eigen::VectorXd x = c->Full(y);
    Eigen::VectorXd full_gradient;
    const double v = Penalised(c, x, grad != nullptr ? &full_gradient : nullptr);
    if (grad != nullptr) {
      for (unsigned i = 0; i < n; ++i) grad[i] = full_gradient(c->free[i]);
    }
    c->evaluated.emplace_back(v, x);
    const long done = static_cast<long>(c->evaluated.size());
    if (c->options->progress && done % GlobalOptions::kProgressEvery == 0) {
      c->options->progress(std::min<long>(done, c->options->max_evaluations),
                           c->options->max_evaluations + c->options->local_starts, "global pass");
    }
    return v;
  } catch (...) {
    c->error = std::current_exception();
    nlopt_force_stop(c->opt);
    return HUGE_VAL;
  }
}

}  // namespace

std::string NloptResultText(int r) {
  switch (r) {
    case NLOPT_FAILURE:
      return "NLOPT_FAILURE";
    case NLOPT_INVALID_ARGS:
      return "NLOPT_INVALID_ARGS";
    case NLOPT_OUT_OF_MEMORY:
      return "NLOPT_OUT_OF_MEMORY";
    case NLOPT_ROUNDOFF_LIMITED:
      return "NLOPT_ROUNDOFF_LIMITED";
    case NLOPT_FORCED_STOP:
      return "NLOPT_FORCED_STOP";
    case NLOPT_SUCCESS:
      return "NLOPT_SUCCESS";
    case NLOPT_STOPVAL_REACHED:
      return "NLOPT_STOPVAL_REACHED";
    case NLOPT_FTOL_REACHED:
      return "NLOPT_FTOL_REACHED";
    case NLOPT_XTOL_REACHED:
      return "NLOPT_XTOL_REACHED";
    case NLOPT_MAXEVAL_REACHED:
      return "NLOPT_MAXEVAL_REACHED";
    case NLOPT_MAXTIME_REACHED:
      return "NLOPT_MAXTIME_REACHED";
  }
  return "NLOPT_RESULT_" + std::to_string(r);
}

std::string ToString(GlobalMethod m) {
  switch (m) {
    case GlobalMethod::kDirectL:
      return "direct_l";
    case GlobalMethod::kMlslLds:
      return "mlsl_lds";
    case GlobalMethod::kCrs2:
      return "crs2";
  }
  return "direct_l";
}
bool FromString(const std::string& name, GlobalMethod* m) {
  for (GlobalMethod g : {GlobalMethod::kDirectL, GlobalMethod::kMlslLds, GlobalMethod::kCrs2}) {
    if (name == ToString(g)) {
      *m = g;
      return true;
    }
  }
  return false;
}

const OptionTable<GlobalOptions>& GlobalOptionTable() {
  using O = GlobalOptions;
  static const OptionTable<O> table = {
      EnumOption<O>("method",
                    "global pass: direct_l (NLopt GN_DIRECT_L), mlsl_lds (G_MLSL_LDS with "
                    "LD_LBFGS local searches on the exact gradients) or crs2 (GN_CRS2_LM)",
                    &O::method,
                    {GlobalMethod::kDirectL, GlobalMethod::kMlslLds, GlobalMethod::kCrs2}),
      IntOption<O>("max_evaluations", "-", "evaluations of the global pass", &O::max_evaluations, 1,
                   10000000),
      IntOption<O>("local_starts", "-", "Ipopt runs from the best distinct points",
                   &O::local_starts, 1, 1000),
      DoubleOption<O>("min_start_distance", "-", "smallest distance between starts (relative)",
                      &O::min_start_distance, 0.0, 1.0),
      DoubleOption<O>("penalty", "-", "weight of squared constraint violations", &O::penalty, 0.0,
                      1e12),
      IntOption<O>("seed", "-", "nlopt_srand seed of mlsl_lds and crs2", &O::seed, 0, 2147483647),
  };
  return table;
}

bool GlobalOptions::IsValid(std::string* error) const {
  return CheckOptionBounds(GlobalOptionTable(), *this, "global", error) && ipopt.IsValid(error);
}

std::string GlobalSummary::BriefReport() const {
  std::ostringstream s;
  s << global_solver << ": " << global_status << " after " << global_evaluations << " evaluations; "
    << local.size() << " local solves";
  if (best_index >= 0)
    s << "; best: " << best.BriefReport();
  else
    s << "; no local solve succeeded";
  return s.str();
}

std::string EncodeSolverSummary(const SolverSummary& s) {
  ByteWriter w;
  w.PutString(s.solver);
  w.PutString(s.status);
  w.Put(static_cast<uint8_t>(s.success ? 1 : 0));
  w.Put(static_cast<int32_t>(s.iterations));
  w.Put(static_cast<int32_t>(s.evaluations));
  w.Put(s.objective);
  w.Put(s.max_constraint_violation);
  w.Put(s.wall_time_s);
  w.PutDoubles(std::vector<double>(s.x.data(), s.x.data() + s.x.size()));
  return w.Take();
}

SolverSummary DecodeSolverSummary(const std::string& bytes) {
  ByteReader in(bytes);
  SolverSummary s;
  uint8_t success = 0;
  int32_t iterations = 0, evaluations = 0;
  std::vector<double> x;
  const bool ok = in.GetString(&s.solver) && in.GetString(&s.status) && in.Get(&success) &&
                  in.Get(&iterations) && in.Get(&evaluations) && in.Get(&s.objective) &&
                  in.Get(&s.max_constraint_violation) && in.Get(&s.wall_time_s) &&
                  in.GetDoubles(&x) && in.AtEnd();
  FLAPFARM_CHECK_MSG(ok, "a solver summary does not decode");
  s.success = success != 0;
  s.iterations = iterations;
  s.evaluations = evaluations;
  s.x = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<long>(x.size()));
  return s;
}

GlobalSummary SolveGlobal(const NlpProblem& problem, const GlobalOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("", 0, "global", why);
  const auto start = std::chrono::steady_clock::now();
  Context c;
  c.problem = &problem;
  c.penalty = options.penalty;
  c.options = &options;
  problem.Bounds(&c.xl, &c.xu, &c.gl, &c.gu);
  const int n = problem.VariableCount();
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(c.xl(i)) || !std::isfinite(c.xu(i))) {
      throw InputError("", 0, "global", "variable " + std::to_string(i) + " has no finite bounds");
    }
    if (c.xu(i) > c.xl(i)) c.free.push_back(i);
  }
  GlobalSummary summary;
  const int nf = static_cast<int>(c.free.size());
  if (nf > 0) {
    nlopt_algorithm algorithm = NLOPT_GN_DIRECT_L;
    summary.global_solver = "nlopt GN_DIRECT_L";
    if (options.method == GlobalMethod::kMlslLds) {
      algorithm = NLOPT_G_MLSL_LDS;
      summary.global_solver = "nlopt G_MLSL_LDS + LD_LBFGS";
    } else if (options.method == GlobalMethod::kCrs2) {
      algorithm = NLOPT_GN_CRS2_LM;
      summary.global_solver = "nlopt GN_CRS2_LM";
    }
    // The random algorithms draw from NLopt's generator: seeded here, so a run repeats.
    nlopt_srand(static_cast<unsigned long>(options.seed));
    c.opt = nlopt_create(algorithm, nf);
    std::vector<double> lo(nf), hi(nf), y(nf);
    for (int i = 0; i < nf; ++i) {
      lo[i] = c.xl(c.free[i]);
      hi[i] = c.xu(c.free[i]);
      y[i] = 0.5 * (lo[i] + hi[i]);
    }
    nlopt_set_lower_bounds(c.opt, lo.data());
    nlopt_set_upper_bounds(c.opt, hi.data());
    nlopt_set_min_objective(c.opt, Objective, &c);
    nlopt_set_maxeval(c.opt, options.max_evaluations);
    nlopt_opt local = nullptr;
    if (options.method == GlobalMethod::kMlslLds) {
      local = nlopt_create(NLOPT_LD_LBFGS, nf);
      nlopt_set_ftol_rel(local, kMlslLocalFtolRel);
      nlopt_set_xtol_rel(local, kMlslLocalXtolRel);
      nlopt_set_local_optimizer(c.opt, local);
    }
    double fmin = 0.0;
    const nlopt_result r = nlopt_optimize(c.opt, y.data(), &fmin);
    nlopt_destroy(c.opt);
    if (local != nullptr) nlopt_destroy(local);
    c.opt = nullptr;
    if (c.error != nullptr) std::rethrow_exception(c.error);
    summary.global_status = NloptResultText(r);
  } else {
    summary.global_solver = "none (every variable fixed)";
    summary.global_status = "not_run";
  }
  summary.global_evaluations = static_cast<int>(c.evaluated.size());
  std::stable_sort(c.evaluated.begin(), c.evaluated.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  const Eigen::VectorXd range = (c.xu - c.xl).cwiseMax(1e-300);
  for (const auto& [value, x] : c.evaluated) {
    if (static_cast<int>(summary.starts.size()) >= options.local_starts) break;
    if (!std::isfinite(value)) continue;
    bool distinct = true;
    for (const Eigen::VectorXd& s : summary.starts) {
      if (((x - s).cwiseAbs().cwiseQuotient(range)).maxCoeff() < options.min_start_distance) {
        distinct = false;
      }
    }
    if (distinct) {
      summary.starts.push_back(x);
      summary.start_values.push_back(value);
    }
  }
  if (summary.starts.empty()) {
    summary.starts.push_back(0.5 * (c.xl + c.xu));
    summary.start_values.push_back(NAN);
  }
  double best = HUGE_VAL;
  // The local solves are independent: blocks of options.runner, read back in start order.
  const std::vector<std::string> solved =
      RunnerOrSerial(options.runner)
          .Run(
              static_cast<long>(summary.starts.size()),
              [&](long i) {
                return EncodeSolverSummary(
                    SolveWithIpopt(problem, summary.starts[i], options.ipopt));
              },
              [&](long done, long, long, const std::string&) {
                if (!options.progress) return;
                options.progress(options.max_evaluations + done,
                                 options.max_evaluations + options.local_starts,
                                 "Ipopt local starts");
              });
  for (const std::string& bytes : solved) {
    const SolverSummary local = DecodeSolverSummary(bytes);
    summary.local.push_back(local);
    if (IsFeasibleOptimum(local) && local.objective < best) {
      best = local.objective;
      summary.best_index = static_cast<int>(summary.local.size()) - 1;
      summary.best = local;
    }
  }
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace flapfarm::opt
