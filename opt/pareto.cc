#include "opt/pareto.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>

#include "base/byte_stream.h"
#include "base/check.h"
#include "base/error.h"
#include "opt/nlopt_driver.h"

namespace flapfarm::opt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Weight of the other objective at the weighted-sum ends (w = 0, 1).
constexpr double kAnchorSideWeight = 1e-4;

Eigen::VectorXd ObjectivesAt(const MultiObjectiveProblem& p, const Eigen::VectorXd& x,
                             double* violation) {
  Eigen::VectorXd o, g, xl, xu, gl, gu;
  p.Bounds(&xl, &xu, &gl, &gu);
  if (!p.Evaluate(x, &o, nullptr, &g, nullptr)) {
    *violation = kInf;
    return Eigen::VectorXd::Constant(p.ObjectiveCount(), kInf);
  }
  double v = 0.0;
  for (int j = 0; j < g.size(); ++j) v = std::max({v, gl(j) - g(j), g(j) - gu(j)});
  *violation = v;
  return o;
}

ParetoPoint Solve(const MultiObjectiveProblem& p, const Scalarisation& s, const Eigen::VectorXd& x0,
                  const ParetoOptions& o, const Eigen::VectorXd& tag, double* violation) {
  ScalarisedProblem sp(p, s);
  ParetoPoint pt;
  IpoptOptions ipopt = o.ipopt;
  ipopt.max_iterations = o.max_iterations;
  pt.solver = SolveWithIpopt(sp, x0, ipopt);
  pt.x = pt.solver.x;
  pt.epsilon = tag;
  pt.objectives = ObjectivesAt(p, pt.x, violation);
  return pt;
}

void Finish(const std::vector<ParetoPoint>& all, const ParetoOptions& o,
            const std::vector<double>& violations, ParetoFront* front) {
  std::vector<Eigen::VectorXd> sub;
  std::vector<int> ok;
  for (size_t i = 0; i < all.size(); ++i) {
    if (!all[i].solver.success || !(violations[i] <= o.feasibility_tolerance)) {
      front->rejected.push_back(all[i]);
      continue;
    }
    Eigen::VectorXd v(front->objectives.size());
    for (size_t k = 0; k < front->objectives.size(); ++k) {
      v(k) = all[i].objectives(front->objectives[k]);
    }
    sub.push_back(v);
    ok.push_back(static_cast<int>(i));
  }
  const std::vector<int> keep = NondominatedIndices(sub);
  std::vector<bool> kept(sub.size(), false);
  for (int k : keep) kept[k] = true;
  for (size_t k = 0; k < sub.size(); ++k) {
    (kept[k] ? front->points : front->rejected).push_back(all[ok[k]]);
  }
  const int first = front->objectives.front();
  std::sort(front->points.begin(), front->points.end(),
            [first](const ParetoPoint& a, const ParetoPoint& b) {
              return a.objectives(first) < b.objectives(first);
            });
}

// A block's result: its solves (points and their constraint violations) as bytes, bit for bit.
struct SolvedPoints {
  int solves = 0;
  std::vector<ParetoPoint> points;
  std::vector<double> violations;
};

std::vector<double> ToVector(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

Eigen::VectorXd FromVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<long>(v.size()));
}

std::string Encode(const SolvedPoints& r) {
  ByteWriter w;
  w.Put(static_cast<int32_t>(r.solves));
  w.Put(static_cast<int32_t>(r.points.size()));
  for (size_t i = 0; i < r.points.size(); ++i) {
    const ParetoPoint& p = r.points[i];
    w.PutDoubles(ToVector(p.x));
    w.PutDoubles(ToVector(p.objectives));
    w.PutDoubles(ToVector(p.epsilon));
    w.PutString(EncodeSolverSummary(p.solver));
    w.Put(r.violations[i]);
  }
  return w.Take();
}

SolvedPoints Decode(const std::string& bytes) {
  ByteReader in(bytes);
  SolvedPoints r;
  int32_t solves = 0, count = 0;
  bool ok = in.Get(&solves) && in.Get(&count) && count >= 0;
  for (int32_t i = 0; ok && i < count; ++i) {
    std::vector<double> x, objectives, epsilon;
    std::string solver;
    double violation = 0.0;
    ok = in.GetDoubles(&x) && in.GetDoubles(&objectives) && in.GetDoubles(&epsilon) &&
         in.GetString(&solver) && in.Get(&violation);
    if (!ok) break;
    ParetoPoint p;
    p.x = FromVector(x);
    p.objectives = FromVector(objectives);
    p.epsilon = FromVector(epsilon);
    p.solver = DecodeSolverSummary(solver);
    r.points.push_back(std::move(p));
    r.violations.push_back(violation);
  }
  FLAPFARM_CHECK_MSG(ok && in.AtEnd(), "a block of front solves does not decode");
  r.solves = solves;
  return r;
}

// Runs `count` blocks of `compute` on options.runner and decodes them in index order. With no
// runner (or one process) each block runs on the calling thread, so `compute` may report its
// own progress (`inline_progress`); across processes progress is counted per finished block.
std::vector<SolvedPoints> RunBlocks(const ParetoOptions& options, long count,
                                    const std::function<SolvedPoints(long)>& compute,
                                    const std::function<void(long)>& block_done) {
  BlockRunner& runner = RunnerOrSerial(options.runner);
  const std::vector<std::string> bytes = runner.Run(
      count, [&](long i) { return Encode(compute(i)); },
      [&](long, long, long index, const std::string&) {
        if (block_done) block_done(index);
      });
  std::vector<SolvedPoints> out;
  for (const std::string& b : bytes) out.push_back(Decode(b));
  return out;
}

bool RunsHere(const ParetoOptions& options) {
  return options.runner == nullptr || options.runner->size() == 1;
}

// Each objective of `which` minimised alone, then (lexicographic) the others minimised with it
// held within a small tolerance of its minimum, so an anchor is never a weakly dominated point.
// One block per anchor (each starts from x0).
std::vector<ParetoPoint> Anchors(const MultiObjectiveProblem& problem,
                                 const std::vector<int>& which, const Eigen::VectorXd& x0,
                                 const ParetoOptions& options, int* solves) {
  const int p = problem.ObjectiveCount();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(p), inf = Eigen::VectorXd::Constant(p, kInf);
  const auto anchor = [&](long index) {
    const int k = which[index];
    SolvedPoints r;
    Scalarisation s{zero, Eigen::VectorXd::Ones(p), inf};
    s.weights(k) = 1.0;
    double viol = 0.0;
    ParetoPoint first = Solve(problem, s, x0, options, Eigen::VectorXd(), &viol);
    ++r.solves;
    if (!first.solver.success) {
      r.points.push_back(first);
      r.violations.push_back(viol);
      return r;
    }
    Scalarisation t{zero, Eigen::VectorXd::Ones(p), inf};
    for (int other : which) t.weights(other) = other == k ? 0.0 : 1.0;
    t.upper_limits(k) = first.objectives(k) + 1e-7 * std::max(1.0, std::abs(first.objectives(k)));
    ParetoPoint second = Solve(problem, t, first.x, options, Eigen::VectorXd(), &viol);
    ++r.solves;
    r.points.push_back(second.solver.success ? second : first);
    r.violations.push_back(viol);
    return r;
  };
  std::vector<ParetoPoint> anchors;
  for (const SolvedPoints& r :
       RunBlocks(options, static_cast<long>(which.size()), anchor, nullptr)) {
    *solves += r.solves;
    anchors.push_back(r.points.front());
  }
  return anchors;
}

}  // namespace

const OptionTable<ParetoOptions>& ParetoOptionTable() {
  using O = ParetoOptions;
  static const OptionTable<O> table = {
      IntOption<O>("points", "-", "front points per bounded objective", &O::points, 2, 1000),
      DoubleOption<O>("feasibility_tolerance", "-", "largest constraint violation kept",
                      &O::feasibility_tolerance, 0.0, 1.0),
      IntOption<O>("max_iterations", "-", "Ipopt iterations per front solve", &O::max_iterations, 1,
                   100000),
      IntOption<O>("chains", "-",
                   "warm-started chains the front's points (a surface's rows) are split into, "
                   "each one block of an MPI job; 1: one chain",
                   &O::chains, 1, 1000),
  };
  return table;
}

bool ParetoOptions::IsValid(std::string* error) const {
  if (!CheckOptionBounds(ParetoOptionTable(), *this, "pareto", error)) return false;
  if (chains > points) {
    *error = "pareto.chains: expected at most pareto.points (" + std::to_string(points) +
             ") chains, got " + std::to_string(chains);
    return false;
  }
  return ipopt.IsValid(error);
}

std::vector<int> NondominatedIndices(const std::vector<Eigen::VectorXd>& pts) {
  std::vector<int> out;
  if (pts.empty()) return out;
  // Differences below 1e-9 of each objective's spread count as ties, so a point that only wins by
  // rounding (e.g. Ipopt's bound relaxation) does not survive as weakly dominated.
  Eigen::VectorXd lo = pts[0], hi = pts[0];
  for (const auto& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::VectorXd tol = 1e-9 * (hi - lo).cwiseMax(1e-300);
  for (size_t i = 0; i < pts.size(); ++i) {
    bool dominated = false;
    for (size_t j = 0; j < pts.size() && !dominated; ++j) {
      if (i == j) continue;
      const Eigen::ArrayXd diff = (pts[j] - pts[i]).array();  // < 0: j better
      const bool no_worse = (diff <= tol.array()).all();
      const bool better = (diff < -tol.array()).any();
      const bool tie = (diff.abs() <= tol.array()).all();
      if ((no_worse && better) || (tie && j < i)) dominated = true;
    }
    if (!dominated) out.push_back(static_cast<int>(i));
  }
  return out;
}

int KneeIndex(const std::vector<Eigen::VectorXd>& points, int a, int b) {
  if (points.size() < 3) return -1;
  double lo_a = kInf, hi_a = -kInf, lo_b = kInf, hi_b = -kInf;
  for (const Eigen::VectorXd& p : points) {
    lo_a = std::min(lo_a, p(a)), hi_a = std::max(hi_a, p(a));
    lo_b = std::min(lo_b, p(b)), hi_b = std::max(hi_b, p(b));
  }
  if (!(hi_a > lo_a) || !(hi_b > lo_b)) return -1;
  auto scaled = [&](const Eigen::VectorXd& p) {
    return Eigen::Vector2d((p(a) - lo_a) / (hi_a - lo_a), (p(b) - lo_b) / (hi_b - lo_b));
  };
  // The extremes: the best point in objective a and the best in objective b.
  size_t best_a = 0, best_b = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (points[i](a) < points[best_a](a)) best_a = i;
    if (points[i](b) < points[best_b](b)) best_b = i;
  }
  const Eigen::Vector2d p0 = scaled(points[best_a]), p1 = scaled(points[best_b]);
  const Eigen::Vector2d direction = p1 - p0;
  const double length = direction.norm();
  if (!(length > 0.0)) return -1;
  int knee = -1;
  double farthest = 0.0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (i == best_a || i == best_b) continue;
    const Eigen::Vector2d q = scaled(points[i]) - p0;
    // Distance on the side of the utopia point (the origin of the scaled objectives) only: a
    // point beyond the chord, away from it, is no knee.
    const double signed_distance = (direction.x() * q.y() - direction.y() * q.x()) / length;
    const double towards_utopia = (direction.x() * (-p0.y()) - direction.y() * (-p0.x())) > 0.0
                                      ? signed_distance
                                      : -signed_distance;
    if (towards_utopia > farthest) {
      farthest = towards_utopia;
      knee = static_cast<int>(i);
    }
  }
  return knee;
}

double Hypervolume2D(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& ref) {
  std::vector<Eigen::Vector2d> p;
  for (const auto& q : points) {
    if (q(0) < ref(0) && q(1) < ref(1)) p.push_back(q);
  }
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a(0) < b(0) || (a(0) == b(0) && a(1) < b(1));
  });
  double hv = 0.0, best_y = ref(1);
  for (const auto& q : p) {
    if (q(1) < best_y) {
      hv += (ref(0) - q(0)) * (best_y - q(1));
      best_y = q(1);
    }
  }
  return hv;
}

double Hypervolume3D(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& ref) {
  std::vector<Eigen::Vector3d> p;
  for (const auto& q : points) {
    if ((q.array() < ref.array()).all()) p.push_back(q);
  }
  std::sort(p.begin(), p.end(),
            [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a(2) < b(2); });
  double hv = 0.0;
  std::vector<Eigen::Vector2d> slice;
  for (size_t i = 0; i < p.size(); ++i) {
    slice.emplace_back(p[i](0), p[i](1));
    const double z_next = i + 1 < p.size() ? p[i + 1](2) : ref(2);
    hv += Hypervolume2D(slice, ref.head<2>()) * (z_next - p[i](2));
  }
  return hv;
}

double ParetoFront::Hypervolume(const Eigen::VectorXd& reference) const {
  FLAPFARM_CHECK(reference.size() == static_cast<int>(objectives.size()));
  if (objectives.size() == 2) {
    std::vector<Eigen::Vector2d> p;
    for (const auto& q : points)
      p.emplace_back(q.objectives(objectives[0]), q.objectives(objectives[1]));
    return Hypervolume2D(p, reference);
  }
  FLAPFARM_CHECK(objectives.size() == 3);
  std::vector<Eigen::Vector3d> p;
  for (const auto& q : points) {
    p.emplace_back(q.objectives(objectives[0]), q.objectives(objectives[1]),
                   q.objectives(objectives[2]));
  }
  return Hypervolume3D(p, reference);
}

ParetoFront EpsilonConstraintFront(const MultiObjectiveProblem& problem, int primary,
                                   const std::vector<int>& bounded, const Eigen::VectorXd& x0,
                                   const ParetoOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("", 0, "pareto", why);
  const int p = problem.ObjectiveCount();
  if (bounded.empty() || bounded.size() > 2 || primary < 0 || primary >= p) {
    throw InputError("", 0, "pareto", "needs a primary objective and 1 or 2 bounded ones");
  }
  for (int b : bounded) {
    if (b < 0 || b >= p || b == primary) throw InputError("", 0, "pareto", "bad objective index");
  }
  ParetoFront front;
  front.method = "epsilon_constraint";
  front.objectives = {primary};
  front.objectives.insert(front.objectives.end(), bounded.begin(), bounded.end());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(p), inf = Eigen::VectorXd::Constant(p, kInf);

  std::vector<ParetoPoint> anchors = Anchors(problem, front.objectives, x0, options, &front.solves);
  front.anchors = anchors;
  Eigen::VectorXd scales = Eigen::VectorXd::Ones(p);
  for (int k : front.objectives) {
    double lo = kInf, hi = -kInf;
    for (const auto& a : anchors) {
      lo = std::min(lo, a.objectives(k));
      hi = std::max(hi, a.objectives(k));
    }
    if (std::isfinite(hi - lo) && hi - lo > 0.0) scales(k) = hi - lo;
  }
  // Epsilon ranges: from the primary's anchor (loose) to the bounded objective's own anchor.
  auto range = [&](int bi) {
    const int b = bounded[bi];
    return std::pair<double, double>(anchors[0].objectives(b), anchors[1 + bi].objectives(b));
  };
  // The anchors are candidates too (they dominate the weak points near the front's ends).
  std::vector<ParetoPoint> all = anchors;
  std::vector<double> violations;
  for (const ParetoPoint& a : anchors) {
    double v = 0.0;
    ObjectivesAt(problem, a.x, &v);
    violations.push_back(v);
  }
  const int n = options.points;
  const long planned = front.solves + (bounded.size() == 1 ? n : n * n);
  // The eps of point (i, j) (j unused on a curve).
  const auto epsilon_at = [&](int i, int j) {
    Eigen::VectorXd eps(bounded.size());
    const auto [a0, a1] = range(0);
    eps(0) = a0 + (a1 - a0) * i / (n - 1.0);
    if (bounded.size() == 2) {
      const auto [b0, b1] = range(1);
      eps(1) = b0 + (b1 - b0) * j / (n - 1.0);
    }
    return eps;
  };
  // Chain c covers indices [first(c), first(c + 1)) of the curve's points or the surface's rows.
  const int chains = options.chains;
  const auto first = [&](int c) { return static_cast<int>((static_cast<long>(n) * c) / chains); };
  const bool inline_progress = RunsHere(options);
  int solves_done = front.solves;
  const auto chain = [&](long c) {
    SolvedPoints r;
    std::vector<std::pair<int, int>> order;  // (i, j) in solve order
    const int begin = first(static_cast<int>(c)), end = first(static_cast<int>(c) + 1);
    // A curve's chain in the upper half starts from the bounded objective's anchor and walks
    // back towards the middle; every other chain starts from the primary's anchor.
    const bool from_bounded_anchor = bounded.size() == 1 && chains > 1 && begin + end - 1 > n - 1;
    Eigen::VectorXd warm = from_bounded_anchor ? anchors[1].x : anchors[0].x;
    if (bounded.size() == 1) {
      for (int k = begin; k < end; ++k)
        order.emplace_back(from_bounded_anchor ? end - 1 - (k - begin) : k, 0);
    } else {
      for (int i = begin; i < end; ++i) {
        for (int jj = 0; jj < n; ++jj) {
          order.emplace_back(i,
                             i % 2 == 0 ? jj : n - 1 - jj);  // snake order keeps warm starts near
        }
      }
    }
    for (const auto& [i, j] : order) {
      const Eigen::VectorXd eps = epsilon_at(i, j);
      Scalarisation s;
      s.weights = zero;
      s.weights(primary) = 1.0;
      s.scales = scales;
      s.upper_limits = inf;
      for (size_t bi = 0; bi < bounded.size(); ++bi) s.upper_limits(bounded[bi]) = eps(bi);
      double viol = 0.0;
      ParetoPoint pt = Solve(problem, s, warm, options, eps, &viol);
      ++r.solves;
      if (pt.solver.success) warm = pt.x;
      r.points.push_back(std::move(pt));
      r.violations.push_back(viol);
      if (inline_progress && options.progress) {
        options.progress({++solves_done, planned, "front solve"});
      }
    }
    return r;
  };
  const std::vector<SolvedPoints> solved = RunBlocks(options, chains, chain, [&](long index) {
    if (inline_progress || !options.progress) return;
    const int rows = first(static_cast<int>(index) + 1) - first(static_cast<int>(index));
    solves_done += bounded.size() == 1 ? rows : rows * n;
    options.progress({solves_done, planned, "front chain"});
  });
  for (const SolvedPoints& r : solved) {
    front.solves += r.solves;
    all.insert(all.end(), r.points.begin(), r.points.end());
    violations.insert(violations.end(), r.violations.begin(), r.violations.end());
  }
  Finish(all, options, violations, &front);
  return front;
}

ParetoFront WeightedSumFront(const MultiObjectiveProblem& problem, int first, int second,
                             const Eigen::VectorXd& x0, const ParetoOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("", 0, "pareto", why);
  const int p = problem.ObjectiveCount();
  if (first < 0 || first >= p || second < 0 || second >= p || first == second) {
    throw InputError("", 0, "pareto", "bad objective indices");
  }
  ParetoFront front;
  front.method = "weighted_sum";
  front.objectives = {first, second};
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(p), inf = Eigen::VectorXd::Constant(p, kInf);
  std::vector<ParetoPoint> anchors = Anchors(problem, front.objectives, x0, options, &front.solves);
  front.anchors = anchors;
  Eigen::VectorXd scales = Eigen::VectorXd::Ones(p);
  for (int k : front.objectives) {
    const double r = std::abs(anchors[0].objectives(k) - anchors[1].objectives(k));
    if (std::isfinite(r) && r > 0.0) scales(k) = r;
  }
  std::vector<ParetoPoint> all;
  std::vector<double> violations;
  Eigen::VectorXd warm = anchors[0].x;
  const long planned = front.solves + options.points;
  for (int i = 0; i < options.points; ++i) {
    const double w =
        std::clamp(i / (options.points - 1.0), kAnchorSideWeight, 1.0 - kAnchorSideWeight);
    Scalarisation s{zero, scales, inf};
    s.weights(first) = 1.0 - w;
    s.weights(second) = w;
    Eigen::VectorXd tag(1);
    tag(0) = w;
    double viol = 0.0;
    ParetoPoint pt = Solve(problem, s, warm, options, tag, &viol);
    ++front.solves;
    if (pt.solver.success) warm = pt.x;
    all.push_back(pt);
    violations.push_back(viol);
    if (options.progress) {
      options.progress({front.solves, planned, "weighted-sum solve"});
    }
  }
  Finish(all, options, violations, &front);
  return front;
}

}  // namespace flapfarm::opt
