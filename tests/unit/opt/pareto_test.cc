#include "opt/pareto.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "base/error.h"
#include "opt/separation_regression.h"

namespace flapfarm::opt {
namespace {

// x in [0, 1]^2, f1 = x1, f2 = g (1 - (x1 / g)^p) with g = 1 + x2: the front is x2 = 0,
// f2 = 1 - f1^p, convex for p = 0.5, non-convex (concave) for p = 2.
class PowerFront : public MultiObjectiveProblem {
 public:
  explicit PowerFront(double p) : p_(p) {}
  int VariableCount() const override { return 2; }
  int ConstraintCount() const override { return 0; }
  int ObjectiveCount() const override { return 2; }
  std::vector<std::string> ObjectiveNames() const override { return {"f1", "f2"}; }
  void Bounds(Eigen::VectorXd* xl, Eigen::VectorXd* xu, Eigen::VectorXd* gl,
              Eigen::VectorXd* gu) const override {
    *xl = Eigen::Vector2d(1e-4, 0.0);
    *xu = Eigen::VectorXd::Ones(2);
    gl->resize(0);
    gu->resize(0);
  }
  bool Evaluate(const Eigen::VectorXd& x, Eigen::VectorXd* o, Eigen::MatrixXd* oj,
                Eigen::VectorXd* g, Eigen::MatrixXd* jac) const override {
    const double g1 = 1.0 + x(1), r = x(0) / g1, rp = std::pow(r, p_);
    if (o) *o = Eigen::Vector2d(x(0), g1 * (1.0 - rp));
    if (oj) {
      oj->resize(2, 2);
      const double drp_dr = p_ * std::pow(r, p_ - 1.0);
      (*oj) << 1.0, 0.0, -g1 * drp_dr / g1, (1.0 - rp) + g1 * drp_dr * x(0) / (g1 * g1);
    }
    if (g) g->resize(0);
    if (jac) jac->resize(0, 2);
    return true;
  }

 private:
  double p_;
};

TEST(Pareto, DefaultOptionsAreValid) {
  std::string error;
  EXPECT_TRUE(ParetoOptions{}.IsValid(&error)) << error;
}

TEST(Pareto, TheAnalyticProblemsHaveExactGradients) {
  for (double p : {0.5, 2.0}) {
    const GradientCheck c = CheckGradients(PowerFront(p), Eigen::Vector2d(0.4, 0.3));
    EXPECT_LT(c.worst, 1e-6);
  }
}

TEST(Pareto, EpsilonConstraintTracesANonConvexFrontWhereWeightedSumsOnlyFindTheEnds) {
  const PowerFront problem(2.0);
  ParetoOptions options;
  options.points = 9;
  const Eigen::Vector2d x0(0.5, 0.5);
  const ParetoFront eps = EpsilonConstraintFront(problem, 0, {1}, x0, options);
  const ParetoFront ws = WeightedSumFront(problem, 0, 1, x0, options);
  int interior_eps = 0, interior_ws = 0;
  for (const auto& pt : eps.points) {
    EXPECT_NEAR(pt.objectives(1), 1.0 - pt.objectives(0) * pt.objectives(0), 1e-4);
    if (pt.objectives(0) > 0.05 && pt.objectives(0) < 0.95) ++interior_eps;
  }
  for (const auto& pt : ws.points) {
    if (pt.objectives(0) > 0.05 && pt.objectives(0) < 0.95) ++interior_ws;
  }
  const Eigen::Vector2d ref(1.1, 1.1);
  std::printf(
      "non-convex: epsilon-constraint %zu points (%d interior), HV %.4f; weighted sum "
      "%zu points (%d interior), HV %.4f; continuous front 0.1 + 1/3 + 0.11 = %.4f\n",
      eps.points.size(), interior_eps, eps.Hypervolume(ref), ws.points.size(), interior_ws,
      ws.Hypervolume(ref), 0.1 + 1.0 / 3.0 + 0.11);
  EXPECT_GE(interior_eps, 5);
  EXPECT_EQ(interior_ws, 0);
  EXPECT_GT(eps.Hypervolume(ref), ws.Hypervolume(ref));
}

TEST(Pareto, BothMethodsTraceAConvexFront) {
  const PowerFront problem(0.5);
  ParetoOptions options;
  options.points = 7;
  const Eigen::Vector2d x0(0.5, 0.5);
  const ParetoFront eps = EpsilonConstraintFront(problem, 0, {1}, x0, options);
  const ParetoFront ws = WeightedSumFront(problem, 0, 1, x0, options);
  int interior_ws = 0;
  // On the front f1 = (1 - f2)^2 (checked this way round: f2(f1) is steep at f1 -> 0).
  for (const auto& pt : ws.points) {
    EXPECT_NEAR(pt.objectives(0), std::pow(1.0 - pt.objectives(1), 2), 1e-4);
    if (pt.objectives(0) > 0.02 && pt.objectives(0) < 0.95) ++interior_ws;
  }
  for (const auto& pt : eps.points) {
    EXPECT_NEAR(pt.objectives(0), std::pow(1.0 - pt.objectives(1), 2), 1e-4);
  }
  EXPECT_GE(interior_ws, 2);  // w = 1/6, 2/6 (f1 = w^2 / (4 (1 - w)^2))
  EXPECT_GE(eps.points.size(), 6u);
}

// A runner that runs the blocks last first, as ranks finishing out of order would (two
// processes as far as the front can tell, so it counts progress per block).
class ReverseRunner final : public BlockRunner {
 public:
  std::vector<std::string> Run(long count, const BlockFunction& compute,
                               const BlockDoneCallback& done) override {
    std::vector<std::string> out(count);
    for (long i = count - 1; i >= 0; --i) {
      out[i] = compute(i);
      ++blocks;
      if (done) done(blocks, count, i, out[i]);
    }
    return out;
  }
  int rank() const override { return 0; }
  int size() const override { return 2; }
  long blocks = 0;
};

// Issue 17: the front's anchors and chains are blocks. Split into chains the front has the same
// eps steps and every point on the analytic front; run out of order (as on several processes) it
// is the same bit for bit as run in order.
TEST(Pareto, AFrontSplitIntoChainsIsTheSameFrontOnAnyRunner) {
  const PowerFront problem(2.0);
  ParetoOptions one_chain;
  one_chain.points = 9;
  ParetoOptions chains = one_chain;
  chains.chains = 3;
  const Eigen::Vector2d x0(0.5, 0.5);
  const ParetoFront a = EpsilonConstraintFront(problem, 0, {1}, x0, one_chain);
  const ParetoFront b = EpsilonConstraintFront(problem, 0, {1}, x0, chains);
  ReverseRunner runner;
  ParetoOptions distributed = chains;
  distributed.runner = &runner;
  long last_done = 0;
  distributed.progress = [&](const Progress& p) {
    EXPECT_GE(p.done, last_done);
    EXPECT_LE(p.done, p.total);
    last_done = p.done;
  };
  const ParetoFront c = EpsilonConstraintFront(problem, 0, {1}, x0, distributed);
  EXPECT_EQ(runner.blocks, 2 + 3);  // two anchors, three chains
  EXPECT_EQ(last_done, c.solves);
  EXPECT_EQ(a.solves, b.solves);
  ASSERT_EQ(b.points.size(), c.points.size());
  ASSERT_EQ(b.rejected.size(), c.rejected.size());
  for (size_t i = 0; i < b.points.size(); ++i) {
    EXPECT_EQ(b.points[i].x, c.points[i].x);
    EXPECT_EQ(b.points[i].objectives, c.points[i].objectives);
    EXPECT_EQ(b.points[i].epsilon, c.points[i].epsilon);
    EXPECT_EQ(b.points[i].solver.iterations, c.points[i].solver.iterations);
  }
  ASSERT_GE(b.points.size(), 7u);
  for (const ParetoPoint& pt : b.points) {
    EXPECT_NEAR(pt.objectives(1), 1.0 - pt.objectives(0) * pt.objectives(0), 1e-4);
  }
  // The same steps of eps as one chain (the points may differ only within the solver tolerance).
  std::vector<double> eps_a, eps_b;
  // (The anchors among the points have no eps.)
  for (const ParetoPoint& pt : a.points) {
    if (pt.epsilon.size() == 1) eps_a.push_back(pt.epsilon(0));
  }
  for (const ParetoPoint& pt : b.points) {
    if (pt.epsilon.size() == 1) eps_b.push_back(pt.epsilon(0));
  }
  std::sort(eps_a.begin(), eps_a.end());
  std::sort(eps_b.begin(), eps_b.end());
  EXPECT_EQ(eps_a, eps_b);
  ParetoOptions too_many = one_chain;
  too_many.chains = 10;
  std::string error;
  EXPECT_FALSE(too_many.IsValid(&error));
  EXPECT_NE(error.find("pareto.chains"), std::string::npos) << error;
}

TEST(Pareto, DominatedPointsAreFiltered) {
  const std::vector<Eigen::VectorXd> pts = {Eigen::Vector2d(1, 3), Eigen::Vector2d(2, 2),
                                            Eigen::Vector2d(2, 3), Eigen::Vector2d(3, 1),
                                            Eigen::Vector2d(1, 3)};
  EXPECT_EQ(NondominatedIndices(pts), (std::vector<int>{0, 1, 3}));
}

TEST(Pareto, HypervolumesAreExact) {
  // Staircase by hand: (1,3), (2,2), (3,1) against (4,4): 3*1 + 2*1 + 1*1 = 6.
  EXPECT_DOUBLE_EQ(Hypervolume2D({{1, 3}, {2, 2}, {3, 1}}, {4, 4}), 6.0);
  // One point: a box; two disjoint-in-z points: union of boxes by inclusion-exclusion.
  EXPECT_DOUBLE_EQ(Hypervolume3D({{1, 1, 1}}, {2, 3, 4}), 1.0 * 2.0 * 3.0);
  // (0,0,1) box 2x2x1 = 4 ... (1,1,0) box 1x1x2 = 2; overlap 1x1x1 = 1: union 5.
  EXPECT_DOUBLE_EQ(Hypervolume3D({{0, 0, 1}, {1, 1, 0}}, {2, 2, 2}), 5.0);
}

TEST(SeparationRegression, RecoversALinearRelationAndItsRSquared) {
  const SeparationFit f = FitOptimumSeparation({80, 100, 120, 140}, {25, 30, 35, 40});
  EXPECT_NEAR(f.slope, 0.25, 1e-12);
  EXPECT_NEAR(f.intercept_m, 5.0, 1e-12);
  EXPECT_NEAR(f.r_squared, 1.0, 1e-12);
  RegularWaveClimate c;
  c.height_m = {1.0, 2.0};
  c.period_s = {8.0};
  c.occurrence = Eigen::MatrixXd::Constant(2, 1, 0.5);
  hydro::Environment deep;
  deep.depth_m = std::numeric_limits<double>::infinity();
  EXPECT_NEAR(EnergyWeightedWavelength(c, deep), 9.81 * 64 / (2 * M_PI), 1e-9);
}

// The band of a parabola y = 1 - (x - 5)^2 / 100 above 0.99 is exactly 5 +- 1; linear
// interpolation between scan points 0.5 apart puts each end within the chord's sag of it.
TEST(SeparationRegression, TheIntervalAboveALevelInterpolatesItsEndsAndMarksOpenOnes) {
  std::vector<double> x, y;
  for (int i = 0; i <= 20; ++i) {
    x.push_back(0.5 * i);
    y.push_back(1.0 - (x.back() - 5.0) * (x.back() - 5.0) / 100.0);
  }
  constexpr double kChordError = 0.02;  // [x units] sag of a 0.5-wide chord at slope 0.02 / unit
  const LevelInterval band = IntervalAboveLevel(x, y, 10, 0.99);
  EXPECT_NEAR(band.lo, 4.0, kChordError);
  EXPECT_NEAR(band.hi, 6.0, kChordError);
  EXPECT_FALSE(band.lo_open || band.hi_open);
  // A level the whole scan exceeds: both ends open at the scan's ends.
  const LevelInterval all = IntervalAboveLevel(x, y, 10, 0.5);
  EXPECT_TRUE(all.lo_open && all.hi_open);
  EXPECT_EQ(all.lo, 0.0);
  EXPECT_EQ(all.hi, 10.0);
  // An infeasible point (NaN) ends the interval at the last feasible point.
  y[12] = std::nan("");
  const LevelInterval cut = IntervalAboveLevel(x, y, 10, 0.5);
  EXPECT_EQ(cut.hi, 5.5);
  EXPECT_FALSE(cut.hi_open);
  EXPECT_THROW(IntervalAboveLevel(x, y, 12, 0.5), InputError);
  // Y (1 - e) = y (1 + e): with e = 1 % the level is 0.99 / 1.01.
  EXPECT_DOUBLE_EQ(IndistinguishableLevel(0.01), 0.99 / 1.01);
  EXPECT_THROW(IndistinguishableLevel(1.0), InputError);
}

}  // namespace
}  // namespace flapfarm::opt

namespace flapfarm::opt {
namespace {

Eigen::VectorXd Pair(double a, double b) { return Eigen::Vector2d(a, b); }

TEST(KneeIndex, PicksThePointFarthestFromTheChordTowardsTheUtopiaPoint) {
  // On x + y = 1 the chord of the extremes (0, 1) and (1, 0): (0.1, 0.3) lies 0.6 / sqrt 2 below
  // it, (0.5, 0.1) 0.4 / sqrt 2.
  EXPECT_EQ(KneeIndex({Pair(0, 1), Pair(0.1, 0.3), Pair(0.5, 0.1), Pair(1, 0)}, 0, 1), 1);
  // The objectives' scales do not matter: the second in tonnes instead of kilotonnes.
  EXPECT_EQ(KneeIndex({Pair(0, 1000), Pair(0.1, 300), Pair(0.5, 100), Pair(1, 0)}, 0, 1), 1);
  // The order of the points and of the objectives does not matter.
  EXPECT_EQ(KneeIndex({Pair(1, 0), Pair(0.5, 0.1), Pair(0.1, 0.3), Pair(0, 1)}, 1, 0), 2);
}

TEST(KneeIndex, FindsNoKneeOnAStraightOrConcaveFrontOrTooFewPoints) {
  EXPECT_EQ(KneeIndex({Pair(0, 1), Pair(0.5, 0.5), Pair(1, 0)}, 0, 1), -1);
  EXPECT_EQ(KneeIndex({Pair(0, 1), Pair(0.6, 0.7), Pair(1, 0)}, 0, 1), -1);
  EXPECT_EQ(KneeIndex({Pair(0, 1), Pair(1, 0)}, 0, 1), -1);
  EXPECT_EQ(KneeIndex({Pair(0, 1), Pair(0, 1), Pair(0, 1)}, 0, 1), -1);
}

}  // namespace
}  // namespace flapfarm::opt
