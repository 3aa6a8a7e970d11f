#include "studies/optimise_study.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "base/block_runner.h"
#include "base/error.h"
#include "hydro/waves/climate.h"
#include "hydro/waves/climate_io.h"
#include "hydro/waves/directional_spreading.h"
#include "opt/design_space.h"
#include "opt/ipopt_driver.h"
#include "opt/nlopt_driver.h"
#include "opt/nlp_problem.h"
#include "opt/objectives.h"
#include "opt/pareto.h"
#include "opt/surrogate.h"
#include "studies/design_problem_inputs.h"
#include "studies/device_model.h"
#include "studies/study_design_problem.h"
#include "studies/svg_plot.h"

namespace flapfarm::studies {
namespace {

// Step of the central differences of the gradient check, on the normalised variables. The fatigue
// sizing's mass carries relative noise ~1e-11 (drag fixed point to 1e-12, thickness root to
// 1e-14): at PacWave South the platform mass's worst error is 7e-5 at step 1e-7, 1.1e-5 at 1e-6,
// 1.5e-7 at 1e-5 and 3.3e-6 at 1e-4 (truncation): 1e-5 sits between noise and truncation.
constexpr double kGradientCheckStep = 1e-5;

// Issue 8's acceptance for the surrogate's coupling terms (3 % of the diagonal, at the seed
// window's periods): above it over the whole grid the report says where the error sits.
constexpr double kSurrogateCouplingNoteRel = 0.03;

std::string DesignText(const opt::Design& d) {
  return "d = " + FormatNumber(d.separation_m, 4) + " m, heading " +
         FormatNumber(d.heading_rad * 180.0 / M_PI, 3) + " deg, b_pto = (" +
         FormatNumber(d.pto_damping_n_m_s_rad[0], 4) + ", " +
         FormatNumber(d.pto_damping_n_m_s_rad[1], 4) + ") N m s/rad";
}

void AddFront(const std::string& name, const std::string& title, const opt::ParetoFront& front,
              const opt::DesignSpace& space, int second, const std::string& second_label,
              double second_scale, Report* r, LinePlot* plot, int third = -1,
              const std::string& third_label = "") {
  ReportTable t{name, title, {"aep_mwh", second_label}, {}};
  if (third >= 0) t.columns.push_back(third_label);
  for (const char* c : {"separation_m", "heading_deg", "b_front_n_m_s_rad", "b_back_n_m_s_rad",
                        "ipopt_status", "ipopt_iterations"}) {
    t.columns.push_back(c);
  }
  LineSeries series{front.method, {}, {}};
  for (const opt::ParetoPoint& p : front.points) {
    // Per sea state the first six variables: b is then the single-setting (loads) PTO.
    const opt::Design d =
        opt::DesignSpace::ToDesign(space.ToPhysical(p.x.head(opt::DesignSpace::kVariables)));
    const double aep = -p.objectives(opt::kNegativeAep);
    std::vector<std::string> row = {FormatNumber(aep, 6),
                                    FormatNumber(p.objectives(second) * second_scale, 6)};
    if (third >= 0) row.push_back(FormatNumber(p.objectives(third), 6));
    for (const std::string& v :
         {FormatNumber(d.separation_m, 5), FormatNumber(d.heading_rad * 180.0 / M_PI, 4),
          FormatNumber(d.pto_damping_n_m_s_rad[0], 5), FormatNumber(d.pto_damping_n_m_s_rad[1], 5),
          p.solver.status, std::to_string(p.solver.iterations)}) {
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
    series.x.push_back(p.objectives(second) * second_scale);
    series.y.push_back(aep);
  }
  r->tables.push_back(std::move(t));
  if (plot != nullptr) plot->series.push_back(series);
}

// Margin of the hypervolume's reference point beyond the worst value of each objective over the
// front and its anchors, as a share of that objective's spread: the end points then count.
constexpr double kHypervolumeMargin = 0.05;

// Hypervolume of the front over its objectives (as minimised: -AEP [MWh], mass [t], mooring
// [kN]) against the worst values plus kHypervolumeMargin of the spread; *reference_text says
// which point.
double FrontHypervolume(const opt::ParetoFront& f, const std::vector<std::string>& names,
                        std::string* reference_text) {
  const size_t m = f.objectives.size();
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(m, INFINITY);
  Eigen::VectorXd hi = Eigen::VectorXd::Constant(m, -INFINITY);
  for (const auto* set : {&f.points, &f.anchors}) {
    for (const opt::ParetoPoint& p : *set) {
      for (size_t k = 0; k < m; ++k) {
        const double v = p.objectives(f.objectives[k]);
        if (!std::isfinite(v)) continue;
        lo(k) = std::min(lo(k), v);
        hi(k) = std::max(hi(k), v);
      }
    }
  }
  Eigen::VectorXd ref(m);
  *reference_text = "(";
  for (size_t k = 0; k < m; ++k) {
    const double spread = hi(k) - lo(k) > 0.0 ? hi(k) - lo(k) : 0.01 * std::abs(hi(k));
    ref(k) = hi(k) + kHypervolumeMargin * spread;
    *reference_text += (k > 0 ? ", " : "") + names[f.objectives[k]] + " " + FormatNumber(ref(k), 6);
  }
  *reference_text += ")";
  return f.Hypervolume(ref);
}

// A design marked on the fronts: the optimum of the default weighting or a separation named in the
// study, with its objectives.
struct MarkedDesign {
  std::string label;  // "optimum (default weighting)", "seed d = 33 m"
  double aep_mwh = NAN;
  double platform_mass_t = NAN;
  double mooring_load_kn = NAN;
  double Objective(int k) const {
    return k == opt::kPlatformMass  ? platform_mass_t
           : k == opt::kMooringLoad ? mooring_load_kn
                                    : NAN;
  }
};

// The physical design of a front point (per sea state: the first six variables, the loads PTO).
opt::Design PointDesign(const opt::ParetoPoint& p, const opt::DesignSpace& space) {
  return opt::DesignSpace::ToDesign(space.ToPhysical(p.x.head(opt::DesignSpace::kVariables)));
}

// A two-objective front as a reader looks at it: the non-dominated designs joined in order of the
// bounded objective, the solves that failed or were dominated faintly, the knee and the marked
// designs labelled; `extra` (the weighted-sum front) beside it for comparison. *knee is the knee's
// index in front.points (-1: none).
std::string FrontFigureSvg(const std::string& title, const opt::ParetoFront& front,
                           const opt::ParetoFront* extra, int second, const std::string& x_label,
                           const std::vector<MarkedDesign>& marks, int* knee) {
  LinePlot plot{title, x_label, "AEP [MWh]", {}};
  auto add_points = [&](const std::vector<opt::ParetoPoint>& points, LineSeries* series) {
    std::vector<std::pair<double, double>> xy;
    for (const opt::ParetoPoint& p : points) {
      if (p.objectives.size() == 0) continue;
      xy.push_back({p.objectives(second), -p.objectives(opt::kNegativeAep)});
    }
    std::sort(xy.begin(), xy.end());
    for (const auto& [x, y] : xy) {
      series->x.push_back(x);
      series->y.push_back(y);
    }
  };
  LineSeries rejected{"failed or dominated solves", {}, {}, false};
  rejected.faint = true;
  rejected.style = 8;
  add_points(front.rejected, &rejected);
  if (extra != nullptr) add_points(extra->rejected, &rejected);
  if (!rejected.x.empty()) plot.series.push_back(rejected);
  LineSeries main{"Pareto front (epsilon-constraint)", {}, {}};
  main.style = 0;
  add_points(front.points, &main);
  plot.series.push_back(main);
  if (extra != nullptr) {
    LineSeries ws{"weighted-sum front (for comparison)", {}, {}};
    ws.style = 11;
    add_points(extra->points, &ws);
    plot.series.push_back(ws);
  }
  std::vector<Eigen::VectorXd> objectives;
  for (const opt::ParetoPoint& p : front.points) objectives.push_back(p.objectives);
  *knee = opt::KneeIndex(objectives, opt::kNegativeAep, second);
  if (*knee >= 0) {
    const opt::ParetoPoint& k = front.points[*knee];
    LineSeries s{
        "knee of the front", {k.objectives(second)}, {-k.objectives(opt::kNegativeAep)}, false};
    s.style = 3;
    s.highlight = true;
    s.point_labels = {"knee"};
    plot.series.push_back(s);
  }
  for (size_t i = 0; i < marks.size(); ++i) {
    LineSeries s{marks[i].label, {marks[i].Objective(second)}, {marks[i].aep_mwh}, false};
    s.style = i == 0 ? 2 : 4 + static_cast<int>(i);
    s.highlight = true;
    s.point_labels = {i == 0 ? "optimum" : marks[i].label};
    plot.series.push_back(s);
  }
  return LinePlotSvg(plot);
}

// Small plots of the design variables along a front, against its bounded objective: separation,
// heading, PTO damping and stiffness of each flap; the knee marked.
std::string FrontDesignSvg(const std::string& title, const opt::ParetoFront& front,
                           const opt::DesignSpace& space, int second, const std::string& x_label,
                           int knee) {
  std::vector<std::pair<double, opt::Design>> along;
  for (const opt::ParetoPoint& p : front.points) {
    along.push_back({p.objectives(second), PointDesign(p, space)});
  }
  std::sort(along.begin(), along.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  auto small = [&](const std::string& y_label) {
    LinePlot p{"", x_label, y_label, {}};
    p.width_px = 300;
    p.height_px = 150;
    return p;
  };
  LinePlot separation = small("separation d [m]"), heading = small("heading [deg]"),
           damping = small("PTO damping [MN m s/rad]"),
           stiffness = small("PTO stiffness [MN m/rad]");
  separation.title = "separation";
  heading.title = "heading";
  damping.title = "PTO damping";
  stiffness.title = "PTO stiffness";
  LineSeries d{"", {}, {}}, h{"", {}, {}}, bf{"front flap", {}, {}}, bb{"back flap", {}, {}},
      kf{"front flap", {}, {}}, kb{"back flap", {}, {}};
  bb.style = kb.style = 1;
  for (const auto& [x, design] : along) {
    for (LineSeries* s : {&d, &h, &bf, &bb, &kf, &kb}) s->x.push_back(x);
    d.y.push_back(design.separation_m);
    h.y.push_back(design.heading_rad * 180.0 / M_PI);
    bf.y.push_back(design.pto_damping_n_m_s_rad[0] / 1e6);
    bb.y.push_back(design.pto_damping_n_m_s_rad[1] / 1e6);
    kf.y.push_back(design.pto_stiffness_n_m_rad[0] / 1e6);
    kb.y.push_back(design.pto_stiffness_n_m_rad[1] / 1e6);
  }
  separation.series = {d};
  heading.series = {h};
  damping.series = {bf, bb};
  stiffness.series = {kf, kb};
  if (knee >= 0) {
    const opt::ParetoPoint& k = front.points[knee];
    const opt::Design kd = PointDesign(k, space);
    LineSeries s{"knee", {k.objectives(second)}, {kd.separation_m}, false};
    s.style = 3;
    s.highlight = true;
    s.point_labels = {"knee"};
    separation.series.push_back(s);
    s.y = {kd.heading_rad * 180.0 / M_PI};
    heading.series.push_back(s);
  }
  return SmallMultiplesSvg({separation, heading, damping, stiffness}, 2, title);
}
}  // namespace

Report OptimiseReport(const StudyConfig& config, const ProgressCallback& progress) {
  if (config.platform.kind == PlatformKind::kFloating) {
    return FloatingOptimiseReport(config, progress);
  }
  const OptimiseConfig& oc = config.optimise;
  // 1. The design problem (studies/study_design_problem.h): the BEM at the build and held-out
  // separations as one sweep of blocks, the surrogate over the build ones and the problem.
  const StudyDesignProblem design_problem(config, progress);
  const opt::RegularWaveClimate& climate = design_problem.climate();
  const double dominant_from_deg = design_problem.dominant_from_deg();
  const bool mirror = design_problem.mirror();
  const std::vector<double>& headings = design_problem.headings();
  const opt::SurrogateData& data = design_problem.data();
  const opt::Surrogate& surrogate = design_problem.surrogate();
  const bool irregular = config.objectives.aep_method == opt::AepMethod::kIrregular;
  const opt::EnergyModel& energy = design_problem.energy();
  const opt::RegularWaveClimate& aep_climate = design_problem.aep_climate();
  const bool spreading = irregular && config.directional_spreading.enabled;
  const std::vector<double>& omegas = design_problem.omegas();

  // 2. The surrogate's error at held-out separations, coefficients and AEP.
  const hydro::FlapArray& array = design_problem.array();
  // The held-out AEP check: the objective's method, long-crested at heading 0.
  opt::EnergyModel check_energy = energy;
  check_energy.spreading.enabled = false;
  const opt::AepFunction aep_function =
      irregular ? opt::MakeIrregularAepFunction(check_energy, omegas, array, config.environment,
                                                config.dynamics)
                : opt::MakeRegularAepFunction(climate, array, config.environment, config.dynamics);
  Report r;
  r.title = "Optimum dual-flap layout at " + config.site.climate;
  ReportTable errors{"surrogate_error",
                     "Surrogate (" + opt::ToString(config.surrogate.model) +
                         ") against direct BEM at separations it was not built from",
                     {"separation_m", "coupling_rel", "diagonal_rel", "excitation_rel",
                      "coupling_rel_window", "aep_bem_mwh", "aep_surrogate_mwh", "aep_rel"},
                     {}};
  double worst_coupling = 0, worst_aep = 0, worst_coupling_window = 0;
  // The coupling error at the [site] window's periods alone (issue 8's 3 % was set there): the
  // shorter periods of the irregular AEP's grid need denser separations than the spline has.
  std::vector<int> window_index;
  opt::SurrogateData window_data = data;
  window_data.omegas.clear();
  window_data.samples.clear();
  for (size_t w = 0; w < omegas.size(); ++w) {
    for (double t : climate.period_s) {
      if (std::abs(omegas[w] - 2.0 * M_PI / t) < 1e-12) {
        window_index.push_back(static_cast<int>(w));
        window_data.omegas.push_back(omegas[w]);
        break;
      }
    }
  }
  // The AEP check at heading 0 of the BEM grid (the first; with mirroring, after the mirrored).
  const int check_heading = mirror ? static_cast<int>(headings.size()) - 1 : 0;
  for (size_t k = 0; k < oc.held_out_separations_m.size(); ++k) {
    const double d = oc.held_out_separations_m[k];
    const opt::SeparationSample& held = design_problem.held_out_samples()[k];
    const opt::SurrogateError e =
        opt::MeasureSurrogateError(surrogate, data, held, check_heading, aep_function);
    opt::SeparationSample held_window;
    held_window.separation_m = held.separation_m;
    for (int w : window_index) held_window.frequencies.push_back(held.frequencies[w]);
    const opt::SurrogateError ew =
        opt::MeasureSurrogateError(surrogate, window_data, held_window, check_heading, nullptr);
    worst_coupling = std::max(worst_coupling, e.coupling_relative);
    worst_coupling_window = std::max(worst_coupling_window, ew.coupling_relative);
    worst_aep = std::max(worst_aep, e.aep_relative);
    errors.rows.push_back(
        {FormatNumber(d), FormatNumber(e.coupling_relative, 4),
         FormatNumber(e.diagonal_relative, 4), FormatNumber(e.excitation_relative, 4),
         FormatNumber(ew.coupling_relative, 4), FormatNumber(e.aep_bem_wh / 1e6, 6),
         FormatNumber(e.aep_surrogate_wh / 1e6, 6), FormatNumber(e.aep_relative, 4)});
  }
  r.tables.push_back(std::move(errors));
  if (worst_coupling > kSurrogateCouplingNoteRel) {
    r.notes.push_back(
        "Surrogate: the worst coupling error over the whole frequency grid is " +
        FormatNumber(worst_coupling, 3) + " of the diagonal terms (" +
        FormatNumber(worst_coupling_window, 3) +
        " at the window's periods): the separations resolve the coupling's oscillation in d only "
        "at the longer periods; the short periods of the irregular AEP's grid carry little of the "
        "climate's energy, and the AEP's own error at the held-out separations is " +
        FormatNumber(worst_aep, 3) + ".");
  }

  // 3. The design problem, its gradient check and the default weighting's optimum.
  const opt::DesignSpace& space = design_problem.space();
  const opt::DeviceDesignProblem& problem = design_problem.problem();
  // PTO per sea state: the global pass works on the single-setting problem (six variables); every
  // local start then goes on with each bin's PTO at that start's single setting.
  const bool per_sea_state = design_problem.per_sea_state();
  const opt::DesignSpace& single_space = design_problem.single_space();
  const opt::DeviceDesignProblem& single_problem = design_problem.single_problem();
  Eigen::VectorXd weights(4), scales(4);
  for (int i = 0; i < 4; ++i) weights(i) = oc.weights[i], scales(i) = oc.scales[i];
  const opt::ScalarisedProblem weighted(problem, opt::Scalarisation::Weighted(weights, scales));
  const opt::ScalarisedProblem weighted_single(single_problem,
                                               opt::Scalarisation::Weighted(weights, scales));
  double gradient_worst = NAN;
  ReportTable gradient_table;
  if (oc.check_gradients) {
    if (progress) progress({0, 1, "optimiser: gradient check"});
    const Eigen::VectorXd u0 =
        problem.ExtendSingleSetting(Eigen::VectorXd::Constant(space.kVariables, 0.5));
    const opt::GradientCheck check = opt::CheckGradients(problem, u0, kGradientCheckStep);
    gradient_worst = check.worst;
    r.notes.push_back("Gradient check at the centre of the design space: " + check.BriefReport());
    ReportTable t{"gradient_check",
                  "Exact derivatives against central differences (step " +
                      FormatNumber(kGradientCheckStep) +
                      " on the normalised variables) at the centre of the design space",
                  {"function", "max_relative_error"},
                  {}};
    for (size_t k = 0; k < check.names.size(); ++k) {
      t.rows.push_back({check.names[k], FormatNumber(check.max_relative_error[k], 3)});
    }
    gradient_table = std::move(t);
  }
  // Ipopt's own derivative checker ([ipopt] derivative_test) at the centre of the design space,
  // on every objective at once (each divided by its scale) so the fronts' constraints are checked
  // too, and the problem's constraints.
  opt::DerivativeTestSummary ipopt_check;
  if (config.global.ipopt.derivative_test != "none") {
    if (progress) progress({0, 1, "optimiser: Ipopt derivative checker"});
    Eigen::VectorXd all = Eigen::VectorXd::Ones(4);
    if (!problem.HasLoads()) all << 1.0, 0.0, 0.0, 0.0;
    const opt::ScalarisedProblem every(problem, opt::Scalarisation::Weighted(all, scales));
    ipopt_check = opt::RunIpoptDerivativeTest(
        every, problem.ExtendSingleSetting(Eigen::VectorXd::Constant(space.kVariables, 0.5)),
        config.global.ipopt);
    r.notes.push_back(ipopt_check.BriefReport() +
                      ", at the centre of the design space on the sum "
                      "of the scaled objectives and the constraints (ipopt.derivative_test = " +
                      config.global.ipopt.derivative_test + ", tolerance " +
                      FormatNumber(config.global.ipopt.derivative_test_tolerance) + ").");
    if (!ipopt_check.run) {
      r.warnings.push_back("Ipopt's derivative checker was asked for but printed nothing");
    } else if (ipopt_check.flagged > 0) {
      r.warnings.push_back("Ipopt's derivative checker flagged " +
                           std::to_string(ipopt_check.flagged) + " of " +
                           std::to_string(ipopt_check.entries) + " derivative entries (worst " +
                           ipopt_check.worst_entry + ", relative error " +
                           FormatNumber(ipopt_check.max_relative_error, 3) + ")");
    }
  }
  if (progress) progress({0, 1, "optimiser: global pass and local starts"});
  // The local starts shared out over the ranks of an MPI job.
  opt::GlobalOptions global_options = config.global;
  global_options.runner = ProcessBlockRunner();
  global_options.progress = [&](long done, long total, const std::string& stage) {
    if (progress) progress({done, total, "optimiser: " + stage});
  };
  opt::GlobalSummary global = opt::SolveGlobal(weighted_single, global_options);
  if (progress) progress({1, 1, "optimiser: global pass and local starts"});
  ReportTable solvers{"solver_terminations",
                      "How every solver terminated",
                      {"stage", "solver", "status", "iterations", "evaluations", "objective",
                       "max_constraint_violation", "wall_time_s"},
                      {}};
  solvers.rows.push_back({"global pass", global.global_solver, global.global_status, "-",
                          std::to_string(global.global_evaluations), "-", "-",
                          FormatNumber(global.wall_time_s, 4)});
  for (size_t i = 0; i < global.local.size(); ++i) {
    const opt::SolverSummary& s = global.local[i];
    solvers.rows.push_back(
        {"local start " + std::to_string(i + 1), s.solver, s.status, std::to_string(s.iterations),
         std::to_string(s.evaluations), FormatNumber(s.objective, 8),
         FormatNumber(s.max_constraint_violation, 3), FormatNumber(s.wall_time_s, 4)});
  }
  std::vector<Headline> global_headlines;  // after the headline list below
  {
    // The global pass's starts: where each local solve began, its penalised objective in the
    // pass, and how the solve from it ended.
    ReportTable t{"global_starts",
                  "Global pass (" + global.global_solver + ", " +
                      std::to_string(global.global_evaluations) + " evaluations, " +
                      global.global_status +
                      "): the best distinct points it evaluated, each an Ipopt start",
                  {"start", "penalised_objective", "separation_m", "heading_deg",
                   "b_front_n_m_s_rad", "b_back_n_m_s_rad", "ipopt_status", "ipopt_objective"},
                  {}};
    for (size_t i = 0; i < global.starts.size(); ++i) {
      const opt::Design sd = opt::DesignSpace::ToDesign(
          single_space.ToPhysical(global.starts[i].head(opt::DesignSpace::kVariables)));
      const bool solved = i < global.local.size();
      t.rows.push_back(
          {std::to_string(i + 1), FormatNumber(global.start_values[i], 8),
           FormatNumber(sd.separation_m, 5), FormatNumber(sd.heading_rad * 180.0 / M_PI, 4),
           FormatNumber(sd.pto_damping_n_m_s_rad[0], 5),
           FormatNumber(sd.pto_damping_n_m_s_rad[1], 5), solved ? global.local[i].status : "-",
           solved ? FormatNumber(global.local[i].objective, 8) : "-"});
    }
    r.tables.push_back(std::move(t));
    global_headlines.push_back({"global_pass_evaluations",
                                static_cast<double>(global.global_evaluations), "-",
                                "evaluations of the global pass (" + global.global_solver + ")"});
    global_headlines.push_back({"global_pass_starts", static_cast<double>(global.starts.size()),
                                "-", "Ipopt starts the global pass fed"});
  }
  if (global.best_index < 0) {
    throw std::runtime_error("no local solve converged to a feasible point: " +
                             global.BriefReport());
  }
  double single_setting_aep_wh = NAN;
  if (per_sea_state) {
    single_setting_aep_wh =
        single_problem
            .EvaluateDesign(opt::DesignSpace::ToDesign(single_space.ToPhysical(global.best.x)))
            .aep_wh;
    // Each start from its single-setting local optimum (its start where that failed), every
    // bin's PTO at that single setting.
    opt::SolverSummary best_pss;
    int best_pss_index = -1;
    std::vector<opt::SolverSummary> pss_local;
    for (size_t i = 0; i < global.local.size(); ++i) {
      const Eigen::VectorXd& u6 = global.local[i].success ? global.local[i].x : global.starts[i];
      const opt::SolverSummary s =
          opt::SolveWithIpopt(weighted, problem.ExtendSingleSetting(u6), config.global.ipopt);
      solvers.rows.push_back({"per-sea-state start " + std::to_string(i + 1), s.solver, s.status,
                              std::to_string(s.iterations), std::to_string(s.evaluations),
                              FormatNumber(s.objective, 8),
                              FormatNumber(s.max_constraint_violation, 3),
                              FormatNumber(s.wall_time_s, 4)});
      if (opt::IsFeasibleOptimum(s) && (best_pss_index < 0 || s.objective < best_pss.objective)) {
        best_pss = s;
        best_pss_index = static_cast<int>(i);
      }
      pss_local.push_back(s);
    }
    if (best_pss_index < 0) {
      throw std::runtime_error("no per-sea-state local solve converged to a feasible point");
    }
    global.local = std::move(pss_local);
    global.best = best_pss;
    global.best_index = best_pss_index;
  }
  const opt::Design best = opt::DesignSpace::ToDesign(
      space.ToPhysical(global.best.x.head(opt::DesignSpace::kVariables)));
  const opt::DesignEvaluation eval = problem.EvaluatePoint(global.best.x);
  // Never an infeasible design called the optimum (issue 16): the chosen point must satisfy every
  // constraint of the problem at its own evaluation, held to the solvers' own feasibility rule
  // (opt::kFeasibilityTolerance, ipopt_driver.h).
  if (!(eval.min_constraint >= -opt::kFeasibilityTolerance)) {
    throw std::runtime_error(
        "the optimiser's best point breaks a constraint at its evaluation "
        "(smallest constraint " +
        FormatNumber(eval.min_constraint) + "): no feasible optimum");
  }
  if (per_sea_state) {
    ReportTable t{"pto_per_sea_state",
                  "PTO tuned per sea state at the optimum: every climate bin (H, T) with "
                  "occurrence, its own PTO per flap (the single setting of the headlines is the "
                  "survival / loads PTO: design wave, storm, fatigue)",
                  {"height_m", "period_s", "occurrence", "b_front_n_m_s_rad", "b_back_n_m_s_rad",
                   "k_front_n_m_rad", "k_back_n_m_rad", "power_kw"},
                  {}};
    for (const opt::DesignEvaluation::SeaStatePto& st : eval.sea_states) {
      t.rows.push_back(
          {FormatNumber(st.height_m, 4), FormatNumber(st.period_s, 4),
           FormatNumber(st.occurrence, 4), FormatNumber(st.damping_n_m_s_rad[0], 5),
           FormatNumber(st.damping_n_m_s_rad[1], 5), FormatNumber(st.stiffness_n_m_rad[0], 5),
           FormatNumber(st.stiffness_n_m_rad[1], 5), FormatNumber(st.power_w / 1e3, 5)});
    }
    r.tables.push_back(std::move(t));
  }
  r.headlines = {
      {"pto_tuning_per_sea_state", per_sea_state ? 1.0 : 0.0, "-",
       "1: PTO tuned per sea state (design_space.pto_tuning = per_sea_state, table "
       "pto_per_sea_state; the optimum's b_pto is the loads PTO); 0: one setting for the climate"},
      {"optimum_separation_m", best.separation_m, "m", "separation of the optimum"},
      {"optimum_heading_deg", best.heading_rad * 180.0 / M_PI, "deg", "heading of the optimum"},
      {"optimum_pto_damping_front_n_m_s_rad", best.pto_damping_n_m_s_rad[0], "N m s/rad",
       "PTO damping of the front flap"},
      {"optimum_pto_damping_back_n_m_s_rad", best.pto_damping_n_m_s_rad[1], "N m s/rad",
       "PTO damping of the back flap"},
      {"optimum_aep_mwh", eval.aep_wh / 1e6, "MWh",
       irregular ? "AEP of the optimum (irregular seas over the whole climate, surrogate)"
                 : "AEP of the optimum (the seed's method: regular-wave partial power matrix, "
                   "surrogate)"},
      {"aep_method_irregular", irregular ? 1.0 : 0.0, "-",
       "1: AEP in irregular seas over the whole climate (objectives.aep_method = irregular); 0: "
       "the seed's regular waves H = Hs over the [site] window (regular_seed)"},
      {"rated_power_kw_per_flap", config.rated_power.rated_power_w / 1e3, "kW",
       "rated power of each flap in the AEP (0: no cap)"},
      {"aep_directional", problem.UsesDirections() ? 1.0 : 0.0, "-",
       "1: AEP over the climate's direction bins; 0: non-directional (marginal at the heading)"},
      {"surrogate_worst_coupling_rel", worst_coupling, "-",
       "surrogate: worst coupling error relative to the diagonal, held-out separations"},
      {"surrogate_worst_coupling_rel_window", worst_coupling_window, "-",
       "surrogate: worst coupling error relative to the diagonal at the [site] window's periods, "
       "held-out separations"},
      {"surrogate_worst_aep_rel", worst_aep, "-",
       "surrogate: worst AEP error, held-out separations"},
  };
  if (std::isfinite(eval.platform_mass_kg)) {
    r.headlines.push_back(
        {"optimum_platform_mass_t", eval.platform_mass_kg / 1e3, "t",
         "platform steel mass of the optimum (smooth max of the yield and fatigue sizings)"});
    r.headlines.push_back({"optimum_platform_mass_exact_t", eval.platform_mass_exact_kg / 1e3, "t",
                           "platform steel mass of the optimum, exact max of the two sizings"});
    r.headlines.push_back({"optimum_platform_yield_mass_t", eval.platform.mass_kg / 1e3, "t",
                           "yield sizing alone (design regular wave + static loads)"});
    if (config.objectives.fatigue) {
      r.headlines.push_back({"optimum_platform_fatigue_mass_t", eval.fatigue_platform.mass_kg / 1e3,
                             "t", "fatigue sizing alone (climate bins, S-N + Miner)"});
      r.headlines.push_back({"optimum_platform_fatigue_governs", eval.fatigue_governs ? 1.0 : 0.0,
                             "-", "1 when the fatigue sizing is the heavier one"});
    }
    r.headlines.push_back({"optimum_mooring_load_kn", eval.mooring_load_n / 1e3, "kN",
                           "worst mooring line's characteristic tension (DNV-OS-E301 "
                           "gamma_mean T_mean + gamma_dyn T_dyn,MPM) in the design storm"});
    const cost::MooringLoadResult& m = eval.mooring;
    if (m.worst_line >= 0) {
      const cost::LineLoadStatistics& l = m.lines[m.worst_line];
      r.headlines.push_back({"optimum_mooring_mean_tension_kn", l.mean_tension_n / 1e3, "kN",
                             "worst line: mean tension at the mean offset"});
      r.headlines.push_back({"optimum_mooring_dynamic_mpm_kn", l.dynamic_mpm_n / 1e3, "kN",
                             "worst line: most probable maximum of the dynamic tension"});
      r.headlines.push_back({"optimum_mooring_utilisation", m.max_utilisation, "-",
                             "worst line: design tension / (0.95 MBL)"});
      // The problem does not constrain the mooring: an optimum whose line is over its limit is
      // not a feasible design, and the report says so where the reader looks first.
      if (m.max_utilisation > 1.0) {
        r.warnings.push_back("the optimum's worst mooring line is loaded to " +
                             FormatNumber(m.max_utilisation, 4) +
                             " times its allowed design tension (utilisation > 1): the design is "
                             "not feasible for this mooring, which the optimiser does not "
                             "constrain");
      }
      r.headlines.push_back({"mooring_natural_period_s", m.natural_period_s, "s",
                             "platform surge natural period on the moorings"});
    }
    r.headlines.push_back({"storm_m0_fraction_on_grid", problem.StormM0Fraction(), "-",
                           "share of the design storm's m0 on the surrogate's frequency grid"});
    r.headlines.push_back(
        {"optimum_lcoe_usd_per_kwh", eval.lcoe_usd_per_kwh, "USD/kWh", "LCOE of the optimum"});
  }
  if (per_sea_state) {
    r.headlines.push_back({"single_setting_aep_mwh", single_setting_aep_wh / 1e6, "MWh",
                           "AEP of the single-setting optimum (the global pass's best)"});
    r.headlines.push_back({"per_sea_state_aep_gain_rel", eval.aep_wh / single_setting_aep_wh - 1.0,
                           "-", "AEP gain of tuning the PTO per sea state over one setting"});
  }
  if (irregular) {
    r.headlines.push_back({"aep_sea_states", static_cast<double>(problem.SeaStateCount()), "-",
                           "(Hs, Te) bins with occurrence the irregular AEP sums over"});
    r.headlines.push_back({"aep_sea_state_min_m0_fraction", problem.SeaStateMinM0Fraction(), "-",
                           "smallest share of a sea state's m0 on the surrogate's grid"});
    r.headlines.push_back({"aep_sea_state_m0_fraction", problem.SeaStateM0Fraction(), "-",
                           "the climate's occurrence-weighted share of m0 on the surrogate's "
                           "grid"});
  }
  if (ipopt_check.run) {
    r.headlines.push_back({"ipopt_derivative_test_flagged",
                           static_cast<double>(ipopt_check.flagged), "-",
                           "derivative entries Ipopt's checker flagged (above its tolerance)"});
    r.headlines.push_back({"ipopt_derivative_test_max_rel", ipopt_check.max_relative_error, "-",
                           "largest relative error in Ipopt's derivative checker"});
    ReportTable t{"ipopt_derivative_test",
                  "Ipopt's derivative checker at the centre of the design space (exact against "
                  "Ipopt's forward differences; * = flagged)",
                  {"entry", "exact", "finite_difference", "relative_error", "flagged"},
                  {}};
    for (const opt::DerivativeTestSummary::Entry& e : ipopt_check.table) {
      t.rows.push_back({e.name, FormatNumber(e.exact, 10), FormatNumber(e.approximation, 10),
                        FormatNumber(e.relative_error, 3), e.flagged ? "*" : ""});
    }
    r.tables.push_back(std::move(t));
  }
  if (std::isfinite(gradient_worst)) {
    r.headlines.push_back({"gradient_check_worst_rel", gradient_worst, "-",
                           "worst relative difference of exact and finite-difference gradients"});
  }
  r.notes.push_back(
      per_sea_state
          ? "PTO tuning: per sea state (design_space.pto_tuning = \"per_sea_state\"): every "
            "climate bin (H, T) with occurrence has its own PTO damping per flap (table "
            "pto_per_sea_state); the single setting below is the survival / loads PTO"
          : "PTO tuning: one setting for the whole climate (design_space.pto_tuning = "
            "\"single_setting\")");
  r.headlines.insert(r.headlines.end(), global_headlines.begin(), global_headlines.end());
  r.notes.push_back("Optimum for the default weighting: " + DesignText(best) + "; " +
                    global.BriefReport());

  // 4. Fronts, warm-started from the optimum; the optimum and the study's named separations (at
  // the optimum's heading and PTO) marked on them.
  const Eigen::VectorXd x0 = global.best.x;
  std::vector<MarkedDesign> marks = {{"optimum (default weighting)", eval.aep_wh / 1e6,
                                      eval.platform_mass_kg / 1e3, eval.mooring_load_n / 1e3}};
  for (double d : oc.marked_separations_m) {
    if (d < space.Lower()(opt::DesignSpace::kSeparation) ||
        d > space.Upper()(opt::DesignSpace::kSeparation)) {
      r.notes.push_back("Marked separation " + FormatNumber(d) +
                        " m lies outside the design space's separations: not marked.");
      continue;
    }
    opt::Design md = best;
    md.separation_m = d;
    const opt::DesignEvaluation e = problem.EvaluateDesign(md);
    // The seed paper's separations (DESIGN.md: 10, 15, 33, 45, 55, 70, 86 m) are named as such.
    bool seed = false;
    for (double sd : {10.0, 15.0, 33.0, 45.0, 55.0, 70.0, 86.0})
      seed = seed || std::abs(sd - d) < 1e-9;
    marks.push_back({std::string(seed ? "seed " : "") + "d = " + FormatNumber(d) + " m",
                     e.aep_wh / 1e6, e.platform_mass_kg / 1e3, e.mooring_load_n / 1e3});
  }
  if (marks.size() > 1) {
    r.notes.push_back(
        "Marked on the fronts: the optimum of the default weighting and the separations of "
        "optimise.marked_separations_m (the seed paper's 33 m and 45 m by default), each at the "
        "optimum's heading and PTO" +
        std::string(per_sea_state ? " (one setting for every sea state)" : "") + ".");
  }
  // Progress of the optimiser's fronts, after the BEM's: one unit per front solve. The anchors and
  // the chains of pareto.chains are blocks of the job's runner (issue 17).
  auto front_progress = [&](const std::string& stage) {
    opt::ParetoOptions o = config.pareto;
    o.runner = ProcessBlockRunner();
    o.progress = [&progress, stage](const Progress& p) {
      if (progress) progress({p.done, p.total, stage});
    };
    return o;
  };
  auto record = [&](const std::string& stage, const opt::ParetoFront& f) {
    int ok = 0, iterations = 0, evaluations = 0, failed = 0;
    double wall = 0.0;
    for (const auto& p : f.points) ok += p.solver.success;
    for (const auto* set : {&f.points, &f.rejected}) {
      for (const auto& p : *set) {
        iterations += p.solver.iterations;
        evaluations += p.solver.evaluations;
        wall += p.solver.wall_time_s;
        failed += !p.solver.success;
      }
    }
    solvers.rows.push_back({stage, "ipopt",
                            std::to_string(ok) + " of " + std::to_string(f.solves) +
                                " solves kept (" + std::to_string(failed) + " failed)",
                            std::to_string(iterations), std::to_string(evaluations), "-", "-",
                            FormatNumber(wall, 4)});
  };
  const std::vector<std::string> objective_names = problem.ObjectiveNames();
  auto hypervolume = [&](const std::string& name, const opt::ParetoFront& f,
                         const std::string& unit) {
    std::string ref;
    const double hv = FrontHypervolume(f, objective_names, &ref);
    r.headlines.push_back({name + "_hypervolume", hv, unit,
                           "hypervolume of " + name + " (objectives as minimised) against " + ref});
  };
  // The knee's numbers as headlines, its design in the notes.
  auto knee_headlines = [&](const std::string& name, const opt::ParetoFront& f, int knee,
                            int second, const std::string& second_key, const std::string& unit,
                            const std::string& what) {
    if (knee < 0) {
      r.notes.push_back("Front " + name + ": no knee (fewer than three points or no bend).");
      return;
    }
    const opt::ParetoPoint& k = f.points[knee];
    const opt::Design kd = PointDesign(k, space);
    r.headlines.push_back({name + "_knee_aep_mwh", -k.objectives(opt::kNegativeAep), "MWh",
                           "AEP at the knee of the AEP-" + what + " front"});
    r.headlines.push_back({name + "_knee_" + second_key, k.objectives(second), unit,
                           what + " at the knee of the AEP-" + what + " front"});
    r.headlines.push_back({name + "_knee_separation_m", kd.separation_m, "m",
                           "separation at the knee of the AEP-" + what + " front"});
    r.notes.push_back("Knee of the AEP-" + what +
                      " front (the point farthest from the chord of its ends, both objectives "
                      "scaled to their range): " +
                      DesignText(kd) + ".");
  };
  std::string mass_front_svg, mass_design_svg, mooring_front_svg, mooring_design_svg;
  if (oc.front_mass) {
    const opt::ParetoFront f =
        opt::EpsilonConstraintFront(problem, opt::kNegativeAep, {opt::kPlatformMass}, x0,
                                    front_progress("optimiser: front AEP-mass"));
    AddFront("front_aep_mass", "Epsilon-constraint front: AEP against platform mass", f, space,
             opt::kPlatformMass, "platform_mass_t", 1.0, &r, nullptr);
    record("front AEP-mass", f);
    r.headlines.push_back({"front_aep_mass_points", static_cast<double>(f.points.size()), "-",
                           "non-dominated points of the AEP-mass front"});
    hypervolume("front_aep_mass", f, "MWh t");
    std::unique_ptr<opt::ParetoFront> ws;
    if (oc.weighted_sum_front) {
      ws = std::make_unique<opt::ParetoFront>(
          opt::WeightedSumFront(problem, opt::kNegativeAep, opt::kPlatformMass, x0,
                                front_progress("optimiser: weighted-sum front AEP-mass")));
      AddFront("front_aep_mass_weighted_sum", "Weighted-sum front: AEP against platform mass", *ws,
               space, opt::kPlatformMass, "platform_mass_t", 1.0, &r, nullptr);
      record("weighted-sum AEP-mass", *ws);
    }
    int knee = -1;
    mass_front_svg = FrontFigureSvg("AEP against platform mass: the Pareto front", f, ws.get(),
                                    opt::kPlatformMass, "platform steel mass [t]", marks, &knee);
    mass_design_svg = FrontDesignSvg("The design along the AEP-mass front (against platform mass)",
                                     f, space, opt::kPlatformMass, "platform mass [t]", knee);
    knee_headlines("front_aep_mass", f, knee, opt::kPlatformMass, "platform_mass_t", "t",
                   "platform mass");
  } else if (oc.weighted_sum_front) {
    const opt::ParetoFront ws =
        opt::WeightedSumFront(problem, opt::kNegativeAep, opt::kPlatformMass, x0,
                              front_progress("optimiser: weighted-sum front AEP-mass"));
    AddFront("front_aep_mass_weighted_sum", "Weighted-sum front: AEP against platform mass", ws,
             space, opt::kPlatformMass, "platform_mass_t", 1.0, &r, nullptr);
    record("weighted-sum AEP-mass", ws);
  }
  if (oc.front_mooring) {
    const opt::ParetoFront f =
        opt::EpsilonConstraintFront(problem, opt::kNegativeAep, {opt::kMooringLoad}, x0,
                                    front_progress("optimiser: front AEP-mooring"));
    AddFront("front_aep_mooring", "Epsilon-constraint front: AEP against mooring load", f, space,
             opt::kMooringLoad, "mooring_load_kn", 1.0, &r, nullptr);
    record("front AEP-mooring", f);
    hypervolume("front_aep_mooring", f, "MWh kN");
    int knee = -1;
    mooring_front_svg =
        FrontFigureSvg("AEP against mooring load: the Pareto front", f, nullptr, opt::kMooringLoad,
                       "mooring design tension [kN]", marks, &knee);
    mooring_design_svg =
        FrontDesignSvg("The design along the AEP-mooring front (against mooring load)", f, space,
                       opt::kMooringLoad, "mooring load [kN]", knee);
    knee_headlines("front_aep_mooring", f, knee, opt::kMooringLoad, "mooring_load_kn", "kN",
                   "mooring load");
  }
  std::string surface_svg;
  if (oc.front_three_way) {
    const opt::ParetoFront f = opt::EpsilonConstraintFront(
        problem, opt::kNegativeAep, {opt::kPlatformMass, opt::kMooringLoad}, x0,
        front_progress("optimiser: surface AEP-mass-mooring"));
    AddFront("front_three_way", "Epsilon-constraint surface: AEP against mass and mooring", f,
             space, opt::kPlatformMass, "platform_mass_t", 1.0, &r, nullptr, opt::kMooringLoad,
             "mooring_load_kn");
    record("surface AEP-mass-mooring", f);
    r.headlines.push_back({"front_three_way_points", static_cast<double>(f.points.size()), "-",
                           "non-dominated points of the AEP-mass-mooring surface"});
    hypervolume("front_three_way", f, "MWh t kN");
    // The surface as a scatter of its designs over (mass, AEP), each coloured by its mooring
    // load: no line joins points of different mooring bounds.
    LinePlot surface{"AEP against platform mass and mooring load (the three-way surface)",
                     "platform steel mass [t]",
                     "AEP [MWh]",
                     {}};
    surface.colour_label = "mooring design tension [kN]";
    LineSeries rejected{"failed or dominated solves", {}, {}, false};
    rejected.faint = true;
    rejected.style = 8;
    for (const opt::ParetoPoint& p : f.rejected) {
      if (p.objectives.size() == 0) continue;
      rejected.x.push_back(p.objectives(opt::kPlatformMass));
      rejected.y.push_back(-p.objectives(opt::kNegativeAep));
    }
    if (!rejected.x.empty()) surface.series.push_back(rejected);
    LineSeries points{"non-dominated designs (colour: mooring load)", {}, {}, false};
    for (const opt::ParetoPoint& p : f.points) {
      points.x.push_back(p.objectives(opt::kPlatformMass));
      points.y.push_back(-p.objectives(opt::kNegativeAep));
      points.colour_values.push_back(p.objectives(opt::kMooringLoad));
    }
    surface.series.push_back(points);
    for (size_t i = 0; i < marks.size(); ++i) {
      LineSeries s{marks[i].label, {marks[i].platform_mass_t}, {marks[i].aep_mwh}, false};
      s.style = i == 0 ? 2 : 4 + static_cast<int>(i);
      s.highlight = true;
      s.point_labels = {i == 0 ? "optimum" : marks[i].label};
      surface.series.push_back(s);
    }
    surface_svg = LinePlotSvg(surface);
  }
  if (!mass_front_svg.empty()) {
    r.figures.push_back({"front_aep_mass",
                         "AEP against platform mass: the front, knee and marked designs",
                         mass_front_svg});
    r.figures.push_back({"front_aep_mass_design",
                         "Separation, heading and PTO along the AEP-mass front", mass_design_svg});
  }
  if (!mooring_front_svg.empty()) {
    r.figures.push_back({"front_aep_mooring",
                         "AEP against mooring load: the front, knee and marked designs",
                         mooring_front_svg});
    r.figures.push_back({"front_aep_mooring_design",
                         "Separation, heading and PTO along the AEP-mooring front",
                         mooring_design_svg});
  }
  if (!surface_svg.empty()) {
    r.figures.push_back({"front_three_way",
                         "AEP against platform mass, coloured by mooring load (three-way surface)",
                         surface_svg});
  }
  r.tables.insert(r.tables.begin(), std::move(solvers));
  if (!gradient_table.rows.empty()) r.tables.push_back(std::move(gradient_table));
  const std::string aep_text =
      irregular
          ? "AEP: irregular seas (IEC TS 62600-100) over every (Hs, Te) bin of the whole climate "
            "with occurrence (" +
                std::to_string(problem.SeaStateCount()) + " bins), each a " +
                hydro::ToString(config.spectrum.kind) +
                " spectrum ([spectrum]) on the surrogate's frequency grid, stochastic drag "
                "linearisation, through the surrogate (the functions of aep_separation's "
                "irregular column)" +
                (spreading
                     ? ", cos-2s spread (s = " +
                           FormatNumber(config.directional_spreading.spreading_exponent) + ", " +
                           std::to_string(config.directional_spreading.direction_bins) +
                           " bins; each bin's drag linearised on its own)"
                     : ", long-crested") +
                "."
          : "AEP: the seed's method, regular waves H = Hs over the [site] window's bins "
            "(objectives.aep_method = regular_seed), through the surrogate.";
  const std::string cap_text =
      config.rated_power.rated_power_w > 0.0
          ? " Each flap's mean power per sea state capped smoothly at " +
                FormatNumber(config.rated_power.rated_power_w / 1e3) + " kW (at most " +
                FormatNumber(100.0 * config.rated_power.max_relative_deviation) +
                " % of it below the hard cap; the PTO's clipping within a sea state is not "
                "modelled)."
          : " No rated power (rated_power.rated_power_w = 0).";
  r.notes.push_back(aep_text + cap_text);
  r.notes.push_back(
      "Platform mass: cost/platform, the smooth maximum (C^1, at most 0.25 % above the "
      "exact max) of the yield sizing in the design regular wave and the fatigue sizing over "
      "the window's bins (each a regular wave: load std |F|/sqrt(2), Tz = T; bins outside the "
      "window are not in the fatigue sum). Mooring load: the worst line's characteristic "
      "tension (DNV-OS-E301 split of mean and dynamic parts) in the irregular design storm, "
      "from the net horizontal hinge force spectrum through the platform's surge response on "
      "the catenary spread; the platform's own wave excitation is not in the surrogate, and "
      "linear theory in the storm overstates the flaps' motion. Objectives are minimised as "
      "-AEP [MWh], mass [t], mooring load [kN], LCOE.");
  const int file_directions = hydro::ReadClimateFile(config.climate_path).DirectionCount();
  int used_directions = 0;
  for (const Eigen::MatrixXd& o : aep_climate.direction_occurrence) {
    used_directions += o.sum() > 0.0;
  }
  if (problem.UsesDirections()) {
    r.notes.push_back(
        "AEP: directional, over the climate's " + std::to_string(file_directions) +
        " direction bins (" + std::to_string(used_directions) +
        (irregular ? " with occurrence)" : " with occurrence in the window)") +
        ", each at wave heading beta = heading + (" + FormatNumber(dominant_from_deg) +
        " deg - direction_from); dominant direction: from " + FormatNumber(dominant_from_deg) +
        " deg (nautical), the bin of largest window occurrence. Fatigue, motion constraints, "
        "design wave and storm at beta = heading (the dominant direction). Surrogate headings " +
        FormatNumber(surrogate.MinHeading() * 180.0 / M_PI) + " to " +
        FormatNumber(surrogate.MaxHeading() * 180.0 / M_PI) +
        " deg (BEM at 0 to the largest, mirrored by the device's y = 0 symmetry).");
  } else if (file_directions > 1) {
    r.notes.push_back(
        "AEP: non-directional (objectives.directional = false): the climate "
        "file's " +
        std::to_string(file_directions) +
        " direction bins are summed to their marginal, every sea state arriving at "
        "the design heading.");
  } else {
    r.notes.push_back("AEP: non-directional (the climate file has no direction bins).");
  }
  r.provenance.push_back("climate file: " + config.climate_path);
  // The numbers the page opens with; the rest are in its list of every number.
  const std::vector<std::string> summary_keys = {"optimum_aep_mwh",
                                                 "optimum_separation_m",
                                                 "optimum_heading_deg",
                                                 "optimum_pto_damping_front_n_m_s_rad",
                                                 "optimum_pto_damping_back_n_m_s_rad",
                                                 "optimum_platform_mass_t",
                                                 "optimum_mooring_load_kn",
                                                 "optimum_lcoe_usd_per_kwh",
                                                 "front_aep_mass_knee_aep_mwh",
                                                 "front_aep_mass_knee_platform_mass_t",
                                                 "front_aep_mass_knee_separation_m",
                                                 "surrogate_worst_aep_rel"};
  for (Headline& h : r.headlines) {
    h.summary = std::find(summary_keys.begin(), summary_keys.end(), h.key) != summary_keys.end();
  }
  r.headline_figure = "front_aep_mass";
  return r;
}

}  // namespace flapfarm::studies
