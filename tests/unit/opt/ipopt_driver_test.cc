#include "opt/ipopt_driver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "base/error.h"
#include "hydro/dynamics/optimal_pto.h"

namespace flapfarm::opt {
namespace {

// Power of a single drag-free flap in a regular wave against its PTO damping (optimal_pto.h),
// maximised over b in [b_lo, b_hi] on the normalised variable u = (b - b_lo) / (b_hi - b_lo).
class SingleFlapPower : public NlpProblem {
 public:
  double omega = 0.8, inertia = 5.025e6 + 1.1e7, stiffness = 6.743e6, damping = 1.9e6;
  double force = 4.0e6, b_lo = 1.0e5, b_hi = 5.0e7;
  bool throw_inside = false;

  int VariableCount() const override { return 1; }
  int ConstraintCount() const override { return 0; }
  void Bounds(Eigen::VectorXd* xl, Eigen::VectorXd* xu, Eigen::VectorXd* gl,
              Eigen::VectorXd* gu) const override {
    *xl = Eigen::VectorXd::Zero(1);
    *xu = Eigen::VectorXd::Ones(1);
    gl->resize(0);
    gu->resize(0);
  }
  double Power(double b, double* dp_db) const {
    const double r = stiffness - inertia * omega * omega;
    const double den = r * r + omega * omega * (damping + b) * (damping + b);
    const double num = 0.5 * omega * omega * b * force * force;
    *dp_db = 0.5 * omega * omega * force * force / den -
             num * 2.0 * omega * omega * (damping + b) / (den * den);
    return num / den;
  }
  bool Evaluate(const Eigen::VectorXd& u, double* f, Eigen::VectorXd* grad, Eigen::VectorXd* g,
                Eigen::MatrixXd* jac) const override {
    if (throw_inside) throw std::runtime_error("thrown inside the callback");
    const double b = b_lo + u(0) * (b_hi - b_lo);
    double dp = 0.0;
    const double p = Power(b, &dp);
    const double scale = 1e-5;  // [1/W]
    if (f) *f = -p * scale;
    if (grad) *grad = Eigen::VectorXd::Constant(1, -dp * (b_hi - b_lo) * scale);
    if (g) g->resize(0);
    if (jac) jac->resize(0, 1);
    return true;
  }
};

// A quadratic with one constraint whose gradient can be made wrong on purpose: Ipopt's checker
// must flag exactly the wrong entry.
class Quadratic : public NlpProblem {
 public:
  double gradient_error = 0.0;  // added to df/dx1
  int VariableCount() const override { return 2; }
  int ConstraintCount() const override { return 1; }
  void Bounds(Eigen::VectorXd* xl, Eigen::VectorXd* xu, Eigen::VectorXd* gl,
              Eigen::VectorXd* gu) const override {
    *xl = Eigen::VectorXd::Constant(2, -2.0);
    *xu = Eigen::VectorXd::Constant(2, 2.0);
    *gl = Eigen::VectorXd::Zero(1);
    *gu = Eigen::VectorXd::Constant(1, 10.0);
  }
  bool Evaluate(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* grad, Eigen::VectorXd* g,
                Eigen::MatrixXd* jac) const override {
    if (f) *f = (x(0) - 0.3) * (x(0) - 0.3) + 2.0 * x(1) * x(1) + x(0) * x(1);
    if (grad) {
      grad->resize(2);
      (*grad)(0) = 2.0 * (x(0) - 0.3) + x(1);
      (*grad)(1) = 4.0 * x(1) + x(0) + gradient_error;
    }
    if (g) *g = Eigen::VectorXd::Constant(1, 1.0 - x(0) * x(0) - x(1));
    if (jac) {
      jac->resize(1, 2);
      (*jac)(0, 0) = -2.0 * x(0);
      (*jac)(0, 1) = -1.0;
    }
    return true;
  }
};

// Ipopt's own derivative checker (derivative_test = "first-order"), its output captured: exact
// derivatives pass with nothing flagged, a wrong entry is flagged and named.
TEST(IpoptDriver, DerivativeCheckerPassesExactDerivativesAndFlagsAWrongOne) {
  // Forward differences of a quadratic with Ipopt's default perturbation 1e-8: ~1e-8 relative.
  constexpr double kMaxRelErrorExact = 1e-6;
  Quadratic problem;
  IpoptOptions options;
  options.derivative_test = "first-order";
  const Eigen::VectorXd x0 = (Eigen::VectorXd(2) << 0.7, -0.4).finished();
  const DerivativeTestSummary ok = RunIpoptDerivativeTest(problem, x0, options);
  std::printf("%s\n%s", ok.BriefReport().c_str(), ok.output.c_str());
  ASSERT_TRUE(ok.run);
  EXPECT_EQ(ok.entries, 4);  // grad_f: 2, jac_g: 1 x 2
  EXPECT_EQ(ok.flagged, 0);
  EXPECT_LT(ok.max_relative_error, kMaxRelErrorExact);
  problem.gradient_error = 0.1;
  const DerivativeTestSummary bad = RunIpoptDerivativeTest(problem, x0, options);
  std::printf("%s\n", bad.BriefReport().c_str());
  EXPECT_EQ(bad.flagged, 1);
  EXPECT_EQ(bad.worst_entry, "grad_f[1]");
  EXPECT_GT(bad.max_relative_error, options.derivative_test_tolerance);
  // The checker needs a test to run, and only first-order exists with an approximated Hessian.
  options.derivative_test = "none";
  EXPECT_THROW(RunIpoptDerivativeTest(problem, x0, options), InputError);
  options.derivative_test = "second-order";
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("ipopt.derivative_test"), std::string::npos) << error;
}

// Issue 16: an optimiser never calls an infeasible design its optimum, even when Ipopt reports
// success ("Solved_To_Acceptable_Level" allows violations up to acceptable_constr_viol_tol).
TEST(IpoptDriver, OnlyAConvergedFeasibleSolveIsAnOptimum) {
  SolverSummary s;
  s.success = true;
  s.max_constraint_violation = 0.5 * kFeasibilityTolerance;
  EXPECT_TRUE(IsFeasibleOptimum(s));
  s.max_constraint_violation = 1e-3;  // within Ipopt's default acceptable level, 1e-2
  EXPECT_FALSE(IsFeasibleOptimum(s));
  s.max_constraint_violation = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(IsFeasibleOptimum(s));
  s.max_constraint_violation = 0.0;
  s.success = false;
  EXPECT_FALSE(IsFeasibleOptimum(s));
}

TEST(IpoptDriver, DefaultOptionsAreValid) {
  std::string error;
  EXPECT_TRUE(IpoptOptions{}.IsValid(&error)) << error;
}

TEST(IpoptDriver, FindsTheOptimalPtoDampingOfASingleFlap) {
  SingleFlapPower problem;
  const double expected =
      hydro::OptimalPtoDamping(problem.omega, problem.inertia, problem.stiffness, problem.damping);
  const SolverSummary s = SolveWithIpopt(problem, Eigen::VectorXd::Constant(1, 0.02), {});
  const double b = problem.b_lo + s.x(0) * (problem.b_hi - problem.b_lo);
  std::printf("%s; b = %.10e, OptimalPtoDamping %.10e, relative %.2e\n", s.BriefReport().c_str(), b,
              expected, std::abs(b / expected - 1.0));
  constexpr double kMaxRelError = 1e-6;  // issue 8 acceptance
  EXPECT_TRUE(s.success) << s.status;
  EXPECT_EQ(s.status, "Solve_Succeeded");
  EXPECT_NEAR(b / expected, 1.0, kMaxRelError);
}

TEST(IpoptDriver, RethrowsAnExceptionFromACallbackAfterStoppingTheSolver) {
  SingleFlapPower problem;
  problem.throw_inside = true;
  EXPECT_THROW(SolveWithIpopt(problem, Eigen::VectorXd::Constant(1, 0.5), {}), std::runtime_error);
}

}  // namespace
}  // namespace flapfarm::opt
