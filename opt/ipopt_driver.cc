#include "opt/ipopt_driver.h"

#include <IpIpoptApplication.hpp>
#include <IpJournalist.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>

#include "base/check.h"
#include "base/error.h"

namespace flapfarm::opt {
namespace {

using Ipopt::Index;
using Ipopt::Number;

std::string StatusText(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "unknown_status_" + std::to_string(static_cast<int>(s));
}

class Adapter : public Ipopt::TNLP {
 public:
  Adapter(const NlpProblem& p, const Eigen::VectorXd& x0) : p_(p), x0_(x0) {
    p_.Bounds(&xl_, &xu_, &gl_, &gu_);
    n_ = p_.VariableCount();
    m_ = p_.ConstraintCount();
  }

  std::exception_ptr error;
  Eigen::VectorXd x_final;
  double f_final = NAN;
  Eigen::VectorXd g_final;
  int evaluations = 0;
  int iterations = 0;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = n_;
    m = m_;
    nnz_jac = n_ * m_;
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (int i = 0; i < n; ++i) {
      xl[i] = std::isfinite(xl_(i)) ? xl_(i) : -1e19;
      xu[i] = std::isfinite(xu_(i)) ? xu_(i) : 1e19;
    }
    for (int j = 0; j < m; ++j) {
      gl[j] = std::isfinite(gl_(j)) ? gl_(j) : -1e19;
      gu[j] = std::isfinite(gu_(j)) ? gu_(j) : 1e19;
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    if (init_x) {
      for (int i = 0; i < n; ++i) x[i] = std::clamp(x0_(i), xl_(i), xu_(i));
    }
    return true;
  }
  bool eval_f(Index n, const Number* x, bool new_x, Number& f) override {
    if (!Update(n, x, new_x)) return false;
    f = f_;
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad) override {
    if (!Update(n, x, new_x)) return false;
    for (int i = 0; i < n; ++i) grad[i] = grad_(i);
    return true;
  }
  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override {
    if (!Update(n, x, new_x)) return false;
    for (int j = 0; j < m; ++j) g[j] = g_(j);
    return true;
  }
  bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index, Index* irow, Index* jcol,
                  Number* values) override {
    if (values == nullptr) {
      int k = 0;
      for (int j = 0; j < m; ++j) {
        for (int i = 0; i < n; ++i, ++k) {
          irow[k] = j;
          jcol[k] = i;
        }
      }
      return true;
    }
    if (!Update(n, x, new_x)) return false;
    int k = 0;
    for (int j = 0; j < m; ++j) {
      for (int i = 0; i < n; ++i, ++k) values[k] = jac_(j, i);
    }
    return true;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations = iter;
    return error == nullptr;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index m, const Number* g, const Number*, Number f,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_final = Eigen::Map<const Eigen::VectorXd>(x, n);
    g_final = Eigen::Map<const Eigen::VectorXd>(g, m);
    f_final = f;
  }

  const Eigen::VectorXd& gl() const { return gl_; }
  const Eigen::VectorXd& gu() const { return gu_; }

 private:
  // Evaluates everything at a new point once; false (and the exception kept) on failure.
  bool Update(Index n, const Number* x, bool new_x) {
    if (error != nullptr) return false;
    Eigen::Map<const Eigen::VectorXd> xv(x, n);
    if (!new_x && valid_ && xv == x_) return ok_;
    x_ = xv;
    valid_ = true;
    try {
      ++evaluations;
      ok_ = p_.Evaluate(x_, &f_, &grad_, &g_, &jac_);
      if (ok_) ok_ = std::isfinite(f_) && grad_.allFinite() && g_.allFinite() && jac_.allFinite();
    } catch (...) {
      error = std::current_exception();
      ok_ = false;
    }
    return ok_;
  }

  const NlpProblem& p_;
  Eigen::VectorXd x0_, xl_, xu_, gl_, gu_;
  int n_ = 0, m_ = 0;
  bool valid_ = false, ok_ = false;
  Eigen::VectorXd x_, grad_, g_;
  Eigen::MatrixXd jac_;
  double f_ = 0.0;
};

}  // namespace

const OptionTable<IpoptOptions>& IpoptOptionTable() {
  using O = IpoptOptions;
  static const OptionTable<O> table = {
      DoubleOption<O>("tolerance", "-", "Ipopt tol", &O::tolerance, 1e-14, 1.0),
      DoubleOption<O>("acceptable_tolerance", "-", "Ipopt acceptable_tol", &O::acceptable_tolerance,
                      1e-14, 1.0),
      DoubleOption<O>("constraint_violation_tolerance", "-", "Ipopt constr_viol_tol",
                      &O::constraint_violation_tolerance, 1e-14, 1.0),
      IntOption<O>("max_iterations", "-", "Ipopt max_iter", &O::max_iterations, 0, 100000),
      DoubleOption<O>("max_cpu_time_s", "s", "Ipopt max_cpu_time", &O::max_cpu_time_s, 1e-3, 1e7),
      StringOption<O>("hessian_approximation",
                      "Ipopt hessian_approximation (limited-memory: "
                      "exact Hessians are not provided)",
                      &O::hessian_approximation, false),
      IntOption<O>("limited_memory_max_history", "-", "Ipopt limited_memory_max_history",
                   &O::limited_memory_max_history, 1, 1000),
      StringOption<O>("linear_solver", "Ipopt linear_solver", &O::linear_solver, false),
      StringOption<O>("mu_strategy", "Ipopt mu_strategy", &O::mu_strategy, false),
      StringOption<O>("nlp_scaling_method", "Ipopt nlp_scaling_method", &O::nlp_scaling_method,
                      false),
      DoubleOption<O>("bound_relax_factor", "-", "Ipopt bound_relax_factor", &O::bound_relax_factor,
                      0.0, 1.0),
      IntOption<O>("print_level", "-", "Ipopt print_level (0 silent)", &O::print_level, 0, 12),
      StringOption<O>("derivative_test",
                      "Ipopt's derivative checker at the centre of the design space before the "
                      "solves: none or first-order (Ipopt derivative_test)",
                      &O::derivative_test, false),
      DoubleOption<O>("derivative_test_tolerance", "-",
                      "relative error above which Ipopt flags an entry (derivative_test_tol)",
                      &O::derivative_test_tolerance, 1e-14, 1.0),
      DoubleOption<O>("derivative_test_perturbation", "-",
                      "relative step of Ipopt's forward differences (derivative_test_perturbation)",
                      &O::derivative_test_perturbation, 1e-14, 1e-1),
  };
  return table;
}

bool IpoptOptions::IsValid(std::string* error) const {
  if (!CheckOptionBounds(IpoptOptionTable(), *this, "ipopt", error)) return false;
  if (hessian_approximation != "limited-memory") {
    if (error)
      *error = "ipopt.hessian_approximation: only limited-memory is supported, got '" +
               hessian_approximation + "'";
    return false;
  }
  if (derivative_test != "none" && derivative_test != "first-order") {
    if (error)
      *error =
          "ipopt.derivative_test: expected none or first-order (the Hessian is approximated), "
          "got '" +
          derivative_test + "'";
    return false;
  }
  return true;
}

std::string DerivativeTestSummary::BriefReport() const {
  if (!run) return "Ipopt's derivative checker did not run";
  std::ostringstream s;
  s.precision(3);
  s << "Ipopt derivative checker: " << entries << " entries, " << flagged
    << " flagged, largest relative error " << max_relative_error;
  if (!worst_entry.empty()) s << " (" << worst_entry << ")";
  return s.str();
}

bool IsFeasibleOptimum(const SolverSummary& summary) {
  return summary.success && summary.max_constraint_violation <= kFeasibilityTolerance;
}

std::string SolverSummary::BriefReport() const {
  std::ostringstream s;
  s.precision(8);
  s << solver << ": " << status << " after " << iterations << " iterations, " << evaluations
    << " evaluations, objective " << objective << ", max violation " << max_constraint_violation
    << ", " << wall_time_s << " s";
  return s.str();
}

namespace {

// Every Ipopt option flapfarm uses, from `options` (derivative test off unless `derivative_test`).
void SetOptions(const IpoptOptions& options, bool derivative_test, Ipopt::OptionsList* list) {
  Ipopt::OptionsList& o = *list;
  o.SetStringValue("sb", "yes");
  o.SetIntegerValue("print_level", options.print_level);
  o.SetNumericValue("tol", options.tolerance);
  o.SetNumericValue("acceptable_tol", options.acceptable_tolerance);
  o.SetNumericValue("constr_viol_tol", options.constraint_violation_tolerance);
  o.SetIntegerValue("max_iter", options.max_iterations);
  o.SetNumericValue("max_cpu_time", options.max_cpu_time_s);
  o.SetStringValue("hessian_approximation", options.hessian_approximation);
  o.SetIntegerValue("limited_memory_max_history", options.limited_memory_max_history);
  o.SetStringValue("linear_solver", options.linear_solver);
  o.SetStringValue("mu_strategy", options.mu_strategy);
  o.SetStringValue("nlp_scaling_method", options.nlp_scaling_method);
  o.SetNumericValue("bound_relax_factor", options.bound_relax_factor);
  o.SetStringValue("fixed_variable_treatment", "make_parameter");
  o.SetStringValue("derivative_test", derivative_test ? options.derivative_test : "none");
  o.SetNumericValue("derivative_test_tol", options.derivative_test_tolerance);
  o.SetNumericValue("derivative_test_perturbation", options.derivative_test_perturbation);
  o.SetStringValue("derivative_test_print_all", derivative_test ? "yes" : "no");
}

// Reads the derivative checker's lines "<flag> grad_f[i] = exact ~ approx [rel]" and
// "<flag> jac_g [j,i] = exact <flag> ~ approx [rel]" (Ipopt 3.11 to 3.14, print_all on).
void ParseDerivativeTest(const std::string& text, DerivativeTestSummary* s) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const size_t g = line.find("grad_f[");
    const size_t j = line.find("jac_g [");
    const size_t at = std::min(g, j);
    if (at == std::string::npos) continue;
    const size_t open = line.rfind('[');
    const size_t close = line.rfind(']');
    if (open == std::string::npos || close == std::string::npos || close < open) continue;
    double rel = 0.0;
    try {
      rel = std::stod(line.substr(open + 1, close - open - 1));
    } catch (...) {
      continue;
    }
    DerivativeTestSummary::Entry e;
    e.name = line.substr(at, line.find(']', at) - at + 1);
    e.name.erase(std::remove(e.name.begin(), e.name.end(), ' '), e.name.end());
    e.relative_error = rel;
    e.flagged = line.find('*') != std::string::npos && line.find('*') < at;
    const size_t eq = line.find('=', at), tilde = line.find('~', at);
    if (eq != std::string::npos && tilde != std::string::npos) {
      try {
        e.exact = std::stod(line.substr(eq + 1));
        e.approximation = std::stod(line.substr(tilde + 1));
      } catch (...) {
        e.exact = e.approximation = NAN;
      }
    }
    ++s->entries;
    s->flagged += e.flagged;
    if (!(rel <= s->max_relative_error)) {
      s->max_relative_error = rel;
      s->worst_entry = e.name;
    }
    s->table.push_back(e);
  }
  s->run = text.find("derivative checker") != std::string::npos;
}

}  // namespace

DerivativeTestSummary RunIpoptDerivativeTest(const NlpProblem& problem, const Eigen::VectorXd& x0,
                                             const IpoptOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("", 0, "ipopt", why);
  if (options.derivative_test == "none") {
    throw InputError("", 0, "ipopt.derivative_test",
                     "RunIpoptDerivativeTest needs a test: first-order, got none");
  }
  FLAPFARM_CHECK(x0.size() == problem.VariableCount());
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  IpoptOptions o = options;
  o.max_iterations = 0;  // the checker runs before the first iteration
  SetOptions(o, true, Ipopt::GetRawPtr(app->Options()));
  DerivativeTestSummary summary;
  if (app->Initialize("") != Ipopt::Solve_Succeeded) return summary;
  // The checker prints through the journalist at J_WARNING in J_NLP: a journal of our own at that
  // level catches it whatever print_level says.
  std::ostringstream text;
  Ipopt::SmartPtr<Ipopt::StreamJournal> journal =
      new Ipopt::StreamJournal("flapfarm_derivative_test", Ipopt::J_NONE);
  journal->SetOutputStream(&text);
  journal->SetPrintLevel(Ipopt::J_NLP, Ipopt::J_WARNING);
  app->Jnlst()->AddJournal(Ipopt::GetRawPtr(journal));
  Ipopt::SmartPtr<Adapter> adapter = new Adapter(problem, x0);
  app->OptimizeTNLP(adapter);
  if (adapter->error != nullptr) std::rethrow_exception(adapter->error);
  journal->FlushBuffer();
  summary.output = text.str();
  ParseDerivativeTest(summary.output, &summary);
  return summary;
}

SolverSummary SolveWithIpopt(const NlpProblem& problem, const Eigen::VectorXd& x0,
                             const IpoptOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("", 0, "ipopt", why);
  FLAPFARM_CHECK(x0.size() == problem.VariableCount());
  const auto start = std::chrono::steady_clock::now();
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  SetOptions(options, false, Ipopt::GetRawPtr(app->Options()));
  SolverSummary summary;
  summary.solver = "ipopt";
  const Ipopt::ApplicationReturnStatus init = app->Initialize("");
  if (init != Ipopt::Solve_Succeeded) {
    summary.status = StatusText(init);
    return summary;
  }
  Ipopt::SmartPtr<Adapter> adapter = new Adapter(problem, x0);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(adapter);
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (adapter->error != nullptr) std::rethrow_exception(adapter->error);
  summary.status = StatusText(status);
  summary.success = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  summary.iterations = adapter->iterations;
  summary.evaluations = adapter->evaluations;
  summary.x = adapter->x_final.size() == x0.size() ? adapter->x_final : x0;
  summary.objective = adapter->f_final;
  double viol = 0.0;
  for (int j = 0; j < adapter->g_final.size(); ++j) {
    // A constraint that is not a number is broken, never satisfied (std::max drops NaN).
    if (!std::isfinite(adapter->g_final(j))) viol = HUGE_VAL;
    viol = std::max(
        {viol, adapter->gl()(j) - adapter->g_final(j), adapter->g_final(j) - adapter->gu()(j)});
  }
  summary.max_constraint_violation = viol;
  return summary;
}

}  // namespace flapfarm::opt
