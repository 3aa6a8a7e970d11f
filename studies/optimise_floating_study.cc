// The optimise study on the moored floating system (platform.kind = "floating", issue 12 item 7):
// the coupled BEM of platform and flaps at the build and held-out separations, the floating
// surrogate over the build ones and its held-out error where the study reads it (the bridge's AEP,
// design tension and steel), the floating design problem (opt/floating_design_problem.h), NLopt's
// global pass with Ipopt polish on the default weighting, and the epsilon-constraint fronts of AEP
// against steel mass and against mooring design tension, with the utilisation of every point.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "base/block_runner.h"
#include "base/error.h"
#include "hydro/database/floating_system.h"
#include "hydro/mesh/floating_platform.h"
#include "opt/floating_design_problem.h"
#include "opt/floating_surrogate.h"
#include "opt/nlopt_driver.h"
#include "opt/pareto.h"
#include "studies/floating_system_inputs.h"
#include "studies/optimise_study.h"

namespace flapfarm::studies {

namespace {

// Step of the gradient check's central differences on the normalised variables: d 1e-4 x the
// range (~1 cm on 30 m), PTO 1e-4 x ~2e7 (~2e3 N m s/rad): the steps of the validation test
// (tests/validation/opt/floating_design_problem_test.cc), where the check's error is <= 7e-6.
constexpr double kGradientCheckStep = 1e-4;

std::vector<std::string> DesignRow(const opt::FloatingDesignEvaluation& e) {
  const opt::FloatingDesign& d = e.design;
  return {FormatNumber(d.separation_m),
          FormatNumber(d.pto_damping_n_m_s_rad[0]),
          FormatNumber(d.pto_damping_n_m_s_rad[1]),
          FormatNumber(d.pto_stiffness_n_m_rad[0]),
          FormatNumber(d.pto_stiffness_n_m_rad[1]),
          FormatNumber(e.aep_wh / 1e6),
          FormatNumber(e.steel_mass_kg / 1e3),
          FormatNumber(e.design_tension_n / 1e3),
          FormatNumber(e.utilisation),
          FormatNumber(e.extreme_offset_m),
          e.utilisation <= 1.0 ? "yes" : "no (utilisation > 1)"};
}

const std::vector<std::string> kDesignColumns = {"separation_m",
                                                 "front_pto_damping_n_m_s_rad",
                                                 "back_pto_damping_n_m_s_rad",
                                                 "front_pto_stiffness_n_m_rad",
                                                 "back_pto_stiffness_n_m_rad",
                                                 "aep_mwh",
                                                 "steel_mass_t",
                                                 "design_tension_kn",
                                                 "mooring_utilisation",
                                                 "extreme_offset_m",
                                                 "feasible"};

}  // namespace

Report FloatingOptimiseReport(const StudyConfig& config, const ProgressCallback& progress) {
  const OptimiseConfig& oc = config.optimise;
  const opt::DesignSpaceOptions& ds = config.design_space;
  auto key_error = [&](const std::string& key, const std::string& message) {
    return InputError(config.file, config.LineOfKey(key), key, message);
  };
  if (ds.min_heading_deg != 0.0 || ds.max_heading_deg != 0.0) {
    throw key_error("design_space.max_heading_deg",
                    "with platform.kind = \"floating\" the heading is not a variable (the floating "
                    "system's BEM holds heading 0 only): leave both heading bounds 0");
  }
  if (ds.pto_tuning != opt::PtoTuning::kSingleSetting) {
    throw key_error("design_space.pto_tuning",
                    "with platform.kind = \"floating\" the PTO is one setting per flap "
                    "(\"single_setting\")");
  }
  if (oc.weights.size() != 4 || oc.scales.size() != 4 || oc.weights[3] != 0.0) {
    throw key_error("optimise.weights",
                    "with platform.kind = \"floating\" the objectives are -AEP, steel mass and "
                    "mooring design tension; LCOE (the fourth weight) is not modelled: give it 0");
  }
  const std::vector<double> omegas = FloatingOmegas(config.loads);
  const std::vector<opt::SeaStateBin> bins = FloatingClimateBins(config);
  const std::string build_key = "optimise.build_separations_m";

  // 1. The coupled BEM at the build and held-out separations.
  struct Solved {
    hydro::FloatingSystemMesh mesh;
    hydro::FloatingSystemModel model;
    opt::FloatingSystemSample sample;
  };
  std::vector<double> all = oc.build_separations_m;
  all.insert(all.end(), oc.held_out_separations_m.begin(), oc.held_out_separations_m.end());
  const long total = static_cast<long>(all.size() * omegas.size());
  long done = 0;
  auto solve = [&](double d) {
    Solved s;
    const opt::FloatingSystemLoadsInputs in = FloatingSystemInputs(config, d, bins, build_key);
    s.mesh = hydro::MakeFloatingSystem(in.geometry, in.flap_geometry);
    s.model = hydro::BuildFloatingSystemModel(s.mesh);
    s.sample.separation_m = d;
    const hydro::SweepSummary sweep = hydro::SolveFloatingSystem(
        s.model, config.environment, omegas, {0.0}, config.bem,
        [&](const Progress& p) {
          if (progress) progress({done + p.done, total, "floating bem d = " + FormatNumber(d)});
        },
        &s.sample.database);
    done += static_cast<long>(omegas.size());
    if (sweep.termination != hydro::Termination::kSuccess) {
      throw std::runtime_error("floating system BEM at d = " + FormatNumber(d) +
                               " m: " + sweep.BriefReport());
    }
    return s;
  };
  std::vector<opt::FloatingSystemSample> samples;
  for (double d : oc.build_separations_m) samples.push_back(solve(d).sample);
  const opt::FloatingSystemSurrogate surrogate = opt::FloatingSystemSurrogate::Build(samples);

  Report r;
  r.title = "Optimum floating moored dual flap at " + config.site.climate;

  // 2. The surrogate's held-out error where the study reads it.
  ReportTable held{
      "floating_surrogate_error",
      "The floating surrogate at separations it was not built from: the bridge "
      "(AEP, design tension, steel) on it against the bridge on the direct BEM",
      {"separation_m", "aep_relative", "design_tension_relative", "steel_mass_relative",
       "radiation_relative", "excitation_relative", "kochin_relative"},
      {}};
  double worst_held_out = 0.0;
  for (double d : oc.held_out_separations_m) {
    const Solved s = solve(d);
    opt::FloatingBridgeError e;
    const opt::FloatingSystemLoadsSummary summary = opt::MeasureFloatingBridgeError(
        surrogate, s.sample, s.mesh, s.model, FloatingSystemInputs(config, d, bins, build_key), &e);
    if (summary.termination != cost::Termination::kConverged &&
        summary.termination != cost::Termination::kNoConvergence) {
      throw std::runtime_error("held-out bridge at d = " + FormatNumber(d) +
                               " m: " + summary.BriefReport());
    }
    held.rows.push_back(
        {FormatNumber(d), FormatNumber(e.aep_relative), FormatNumber(e.design_tension_relative),
         FormatNumber(e.steel_mass_relative), FormatNumber(e.coefficients.radiation_relative),
         FormatNumber(e.coefficients.excitation_relative),
         FormatNumber(e.coefficients.kochin_relative)});
    worst_held_out = std::max(
        {worst_held_out, e.aep_relative, e.design_tension_relative, e.steel_mass_relative});
  }

  // 3. The problem, its gradient check and the default weighting's optimum.
  opt::FloatingDesignSpace space;
  space.min_separation_m = ds.min_separation_m;
  space.max_separation_m = ds.max_separation_m;
  space.min_pto_damping_n_m_s_rad = ds.min_pto_damping_n_m_s_rad;
  space.max_pto_damping_n_m_s_rad = ds.max_pto_damping_n_m_s_rad;
  space.min_pto_stiffness_n_m_rad = ds.min_pto_stiffness_n_m_rad;
  space.max_pto_stiffness_n_m_rad = ds.max_pto_stiffness_n_m_rad;
  opt::FloatingSystemLoadsInputs problem_inputs =
      FloatingSystemInputs(config, surrogate.MinSeparation(), bins, build_key);
  // The objectives are differentiated at the drag fixed points: the pontoon's to the flaps'
  // tolerance (dynamics.drag_tolerance), not the bridge's 1e-4, whose noise (~1e-4 of the
  // objectives) Ipopt's tolerance and the gradient check would see (measured: the check's worst
  // 3.3e-3 at the coarse setting with 1e-4).
  problem_inputs.pontoon_drag_tolerance = config.dynamics.drag_tolerance;
  const opt::FloatingDesignProblem problem(surrogate, problem_inputs, space, config.rated_power);
  Eigen::VectorXd ul, uu, gl, gu;
  problem.Bounds(&ul, &uu, &gl, &gu);
  const Eigen::VectorXd centre = 0.5 * (ul + uu);
  if (oc.check_gradients) {
    const opt::GradientCheck check = opt::CheckGradients(problem, centre, kGradientCheckStep);
    r.notes.push_back(
        "Gradient check at the centre of the design space (central differences, "
        "step " +
        FormatNumber(kGradientCheckStep) + " of each normalised variable): " + check.BriefReport() +
        ".");
    r.headlines.push_back({"gradient_check_worst_rel", check.worst, "-",
                           "largest relative error of the exact gradients against central "
                           "differences at the centre",
                           false});
  }
  const Eigen::VectorXd w3 = Eigen::Map<const Eigen::VectorXd>(oc.weights.data(), 3);
  const Eigen::VectorXd s3 = Eigen::Map<const Eigen::VectorXd>(oc.scales.data(), 3);
  if (config.global.ipopt.derivative_test != "none") {
    const opt::ScalarisedProblem every(problem,
                                       opt::Scalarisation::Weighted(Eigen::VectorXd::Ones(3), s3));
    const opt::DerivativeTestSummary t =
        opt::RunIpoptDerivativeTest(every, centre, config.global.ipopt);
    r.notes.push_back("Ipopt's derivative checker (" + config.global.ipopt.derivative_test +
                      ") at the centre: " + t.BriefReport() + ".");
  }
  const opt::ScalarisedProblem weighted(problem, opt::Scalarisation::Weighted(w3, s3));
  // The local starts and the fronts' anchors and chains are blocks of the job's runner (issue 17).
  opt::GlobalOptions global_options = config.global;
  global_options.runner = ProcessBlockRunner();
  const opt::GlobalSummary global = opt::SolveGlobal(weighted, global_options);
  ReportTable starts{
      "local_starts",
      "Ipopt polish from the global pass's best distinct points (failed ones "
      "shown)",
      {"start", "status", "success", "objective", "max_constraint_violation", "evaluations"},
      {}};
  for (size_t k = 0; k < global.local.size(); ++k) {
    const opt::SolverSummary& l = global.local[k];
    starts.rows.push_back({std::to_string(k), l.status, l.success ? "yes" : "no",
                           FormatNumber(l.objective), FormatNumber(l.max_constraint_violation),
                           std::to_string(l.evaluations)});
  }
  ReportTable optimum{
      "optimum", "The optimum of the default weighting (optimise.weights)", kDesignColumns, {}};
  optimum.open = true;
  Eigen::VectorXd x_opt = centre;
  if (global.best_index >= 0) {
    x_opt = global.best.x;
    const opt::FloatingDesignEvaluation e = problem.EvaluateDesign(problem.Physical(x_opt));
    optimum.rows.push_back(DesignRow(e));
    r.headlines.push_back({"optimum_aep_mwh", e.aep_wh / 1e6, "MWh/year",
                           "AEP of the optimum (irregular, whole climate, rated power)"});
    r.headlines.push_back(
        {"optimum_separation_m", e.design.separation_m, "m", "separation of the optimum"});
    r.headlines.push_back(
        {"optimum_steel_mass_t", e.steel_mass_kg / 1e3, "t", "floating platform steel"});
    r.headlines.push_back({"optimum_design_tension_kn", e.design_tension_n / 1e3, "kN",
                           "worst mooring line design tension in the storm"});
    r.headlines.push_back({"optimum_mooring_utilisation", e.utilisation, "-",
                           "worst line design tension / characteristic strength"});
  } else {
    r.notes.push_back("Warning: no local start converged to a feasible point (" +
                      global.BriefReport() + "): no optimum is reported.");
  }

  // 4. Fronts, warm-started from the optimum; every point's utilisation.
  std::vector<ReportTable> fronts;
  auto front = [&](int bounded, const std::string& name, const std::string& what) {
    opt::ParetoOptions po = config.pareto;
    po.runner = ProcessBlockRunner();
    const opt::ParetoFront f =
        opt::EpsilonConstraintFront(problem, opt::kFloatingNegativeAep, {bounded}, x_opt, po);
    ReportTable t{name,
                  "AEP against " + what + " (epsilon constraint, " + std::to_string(f.solves) +
                      " solves; rejected solves listed last)",
                  kDesignColumns,
                  {}};
    t.columns.push_back("point");
    double worst = 0.0;
    for (size_t k = 0; k < f.points.size(); ++k) {
      const opt::FloatingDesignEvaluation e =
          problem.EvaluateDesign(problem.Physical(f.points[k].x));
      std::vector<std::string> row = DesignRow(e);
      row.push_back("front " + std::to_string(k));
      t.rows.push_back(row);
      worst = std::max(worst, e.utilisation);
      r.headlines.push_back({name + "_point" + std::to_string(k) + "_utilisation", e.utilisation,
                             "-", "mooring utilisation of front point " + std::to_string(k),
                             false});
    }
    for (const opt::ParetoPoint& p : f.rejected) {
      std::vector<std::string> row(kDesignColumns.size(), "");
      row[0] = "rejected: " + p.solver.status + (p.solver.success ? " (dominated)" : "");
      row.push_back("rejected");
      t.rows.push_back(row);
    }
    r.headlines.push_back({name + "_points", static_cast<double>(f.points.size()), "-",
                           "non-dominated feasible points of the front", false});
    if (!f.points.empty()) {
      r.headlines.push_back({name + "_max_aep_mwh", -f.points.front().objectives(0), "MWh/year",
                             "largest AEP on the front", false});
    }
    r.headlines.push_back(
        {name + "_worst_utilisation", worst, "-", "largest mooring utilisation on the front"});
    fronts.push_back(std::move(t));
  };
  if (oc.front_mass) front(opt::kFloatingSteelMass, "front_mass", "floating platform steel mass");
  if (oc.front_mooring) {
    front(opt::kFloatingDesignTension, "front_mooring", "worst mooring line design tension");
  }

  r.tables.push_back(std::move(optimum));
  for (ReportTable& t : fronts) r.tables.push_back(std::move(t));
  r.tables.push_back(std::move(starts));
  r.tables.push_back(std::move(held));
  r.headlines.push_back({"worst_held_out_bridge_error", worst_held_out, "-",
                         "largest relative error of the bridge on the surrogate at the held-out "
                         "separations (AEP, design tension, steel)"});
  r.notes.push_back(
      "Floating system (platform.kind = \"floating\"): variables separation and each flap's PTO "
      "damping and stiffness; the heading is fixed at 0 (the floating BEM holds heading 0 only).");
  r.notes.push_back(
      "Statics, ballast, the mooring stiffness (at rest and at the storm's mean offset) and the "
      "steel mass are natural cubic splines in d over the build separations, each knot the "
      "bridge (opt::EvaluateFloatingSystem) at the reference PTO (pto.*): the steel does not "
      "follow the PTO in the optimiser (opt/floating_design_problem.h).");
  r.notes.push_back("Global pass: " + global.BriefReport() + ".");
  r.notes.push_back(
      "AEP over the whole climate in irregular seas, each flap capped at rated_power.rated_power_w "
      "= " +
      FormatNumber(config.rated_power.rated_power_w) + " W (0: no cap); no availability.");
  return r;
}

}  // namespace flapfarm::studies
