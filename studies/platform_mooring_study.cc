#include "studies/platform_mooring_study.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "base/error.h"
#include "cost/platform.h"
#include "hydro/database/floating_system.h"
#include "hydro/mesh/floating_platform.h"
#include "hydro/waves/climate.h"
#include "hydro/waves/climate_io.h"
#include "opt/design_space.h"
#include "opt/floating_system_loads.h"
#include "opt/objectives.h"
#include "opt/surrogate.h"
#include "studies/design_problem_inputs.h"
#include "studies/device_model.h"
#include "studies/floating_system_inputs.h"
#include "studies/svg_plot.h"

namespace flapfarm::studies {

namespace {

constexpr double kRadToDeg = 57.29577951308232;

// The floating moored system against separation (platform.kind = "floating", issue 12): per
// separation the coupled BEM of platform and flaps, then the library's response-to-loads bridge
// (opt::EvaluateFloatingSystem); this function only builds its inputs and lays out the tables.
Report FloatingPlatformMooringReport(const StudyConfig& config, const ProgressCallback& progress) {
  const LoadsConfig& lc = config.loads;
  const std::vector<double> omegas = FloatingOmegas(lc);  // uniform (the slow drift)
  const std::vector<opt::SeaStateBin> bins = FloatingClimateBins(config);
  const opt::ObjectiveOptions& objectives = config.objectives;
  const double depth = config.environment.depth_m;

  Report r;
  r.title = "Floating moored dual flap against separation at " + config.site.climate;
  ReportTable main{"platform_mooring",
                   "Floating platform, mooring and motions against separation (design storm Hs " +
                       FormatNumber(objectives.storm_hs_m) + " m, Te " +
                       FormatNumber(objectives.storm_te_s) + " s, " +
                       FormatNumber(config.mooring_load.storm_duration_s / 3600.0) + " h)",
                   {"separation_m",        "steel_mass_t",       "pontoon_t",
                    "columns_t",           "bracing_t",          "ballast_t",
                    "displacement_t",      "gm_roll_m",          "gm_pitch_m",
                    "surge_std_m",         "heave_std_m",        "pitch_std_deg",
                    "front_hinge_std_deg", "back_hinge_std_deg", "mean_drift_force_kn",
                    "mean_offset_m",       "lf_surge_std_m",     "lf_damping_ratio",
                    "extreme_offset_m",    "mean_tension_kn",    "wf_tension_std_kn",
                    "lf_tension_std_kn",   "design_tension_kn",  "mooring_utilisation",
                    "breaking_load_ratio", "feasible",           "aep_mwh",
                    "iterations"},
                   {}};
  main.open = true;
  ReportTable periods{"natural_periods",
                      "Natural periods of the coupled undamped system (A at each mode's own "
                      "frequency, PTO stiffness included, mooring at the storm's mean offset)",
                      {"separation_m", "mode", "dominant_coordinate", "period_s", "damping_ratio"},
                      {}};
  ReportTable chain{"chain_sizing",
                    "R3 studless chain sized to loads.chain_target_utilisation = " +
                        FormatNumber(lc.chain_target_utilisation) +
                        " in the design storm (the platform's motion held)",
                    {"separation_m", "chain_diameter_mm", "design_tension_kn",
                     "mooring_utilisation", "target_met", "line_mass_t"},
                    {}};
  LineSeries mass{"steel mass [t]", {}, {}};
  LineSeries tension{"worst line design tension [kN]", {}, {}};
  LineSeries utilisation{"worst line utilisation [-]", {}, {}};
  double worst_utilisation = 0.0, worst_offset = 0.0;
  std::vector<double> separations = lc.separations_m;
  std::sort(separations.begin(), separations.end());
  const long total = static_cast<long>(separations.size() * omegas.size());
  long done = 0;
  for (double d : separations) {
    const std::string label = "d = " + FormatNumber(d) + " m";
    const std::string tag = "d" + FormatNumber(d) + "m";
    const opt::FloatingSystemLoadsInputs in =
        FloatingSystemInputs(config, d, bins, "loads.separations_m");
    const hydro::FloatingSystemMesh mesh = hydro::MakeFloatingSystem(in.geometry, config.flap);
    const hydro::FloatingSystemModel model = hydro::BuildFloatingSystemModel(mesh);
    hydro::FloatingSystemDatabase db;
    const hydro::SweepSummary sweep = hydro::SolveFloatingSystem(
        model, config.environment, omegas, {0.0}, config.bem,
        [&](const Progress& p) {
          if (progress) progress({done + p.done, total, "floating bem " + label});
        },
        &db);
    done += static_cast<long>(omegas.size());
    if (sweep.termination != hydro::Termination::kSuccess) {
      throw std::runtime_error("floating system BEM at " + label + ": " + sweep.BriefReport());
    }
    opt::FloatingSystemLoads e;
    const opt::FloatingSystemLoadsSummary s = opt::EvaluateFloatingSystem(mesh, model, db, in, &e);
    if (s.termination != cost::Termination::kConverged &&
        s.termination != cost::Termination::kNoConvergence) {
      throw std::runtime_error("floating system at " + label + ": " + s.BriefReport());
    }
    if (s.termination == cost::Termination::kNoConvergence) {
      r.notes.push_back("Warning: at " + label +
                        " the steel-mass and mooring fixed point did not "
                        "settle: " +
                        s.message + ".");
    }
    const cost::CoupledMooringResult& mo = e.mooring;
    const double mean_offset = mo.mean_state.offset_m.x();
    const bool feasible = mo.max_utilisation <= 1.0;
    worst_utilisation = std::max(worst_utilisation, mo.max_utilisation);
    worst_offset = std::max(worst_offset, std::abs(mo.extreme_offset_m));
    auto motion = [&](const std::string& suffix) {
      for (const opt::ModeMotion& m : e.storm_motions) {
        if (m.name.size() >= suffix.size() &&
            m.name.compare(m.name.size() - suffix.size(), suffix.size(), suffix) == 0) {
          return m.std;
        }
      }
      return 0.0;
    };
    const auto& comp = e.structure.components;
    const cost::CoupledLineResult& worst = mo.lines[mo.worst_line];
    main.rows.push_back({FormatNumber(d),
                         FormatNumber(e.steel_mass_kg / 1e3),
                         FormatNumber(comp[0].mass_kg / 1e3),
                         FormatNumber(comp[1].mass_kg / 1e3),
                         FormatNumber(comp[2].mass_kg / 1e3),
                         FormatNumber(e.statics.ballast_kg / 1e3),
                         FormatNumber(e.statics.displacement_kg / 1e3),
                         FormatNumber(e.statics.gm_roll_m),
                         FormatNumber(e.statics.gm_pitch_m),
                         FormatNumber(motion("__surge")),
                         FormatNumber(motion("__heave")),
                         FormatNumber(motion("__pitch") * kRadToDeg),
                         FormatNumber(motion("front_flap__hinge_pitch") * kRadToDeg),
                         FormatNumber(motion("back_flap__hinge_pitch") * kRadToDeg),
                         FormatNumber(mo.mean_force_n / 1e3),
                         FormatNumber(mean_offset),
                         FormatNumber(mo.slow_drift.offset_std_m),
                         FormatNumber(mo.slow_drift.damping_ratio),
                         FormatNumber(mo.extreme_offset_m),
                         FormatNumber(worst.tension.mean_n / 1e3),
                         FormatNumber(worst.tension.wf_std_n / 1e3),
                         FormatNumber(worst.tension.lf_std_n / 1e3),
                         FormatNumber(mo.design_tension_n / 1e3),
                         FormatNumber(mo.max_utilisation),
                         FormatNumber(worst.breaking_load_ratio),
                         feasible ? "yes" : "no (utilisation > 1)",
                         FormatNumber(e.aep_wh / 1e6),
                         std::to_string(e.iterations)});
    double surge_period = 0.0, pitch_period = 0.0;
    for (size_t k = 0; k < e.natural.period_s.size(); ++k) {
      const std::string& dominant = e.natural_mode_names[k];
      periods.rows.push_back({FormatNumber(d), std::to_string(k + 1), dominant,
                              FormatNumber(e.natural.period_s[k]),
                              FormatNumber(e.natural_damping_ratio[k])});
      if (dominant == "platform__surge" && surge_period == 0.0)
        surge_period = e.natural.period_s[k];
      if (dominant == "platform__pitch" && pitch_period == 0.0)
        pitch_period = e.natural.period_s[k];
    }
    if (e.chain_sized) {
      chain.rows.push_back(
          {FormatNumber(d), FormatNumber(e.chain.diameter_m * 1e3),
           FormatNumber(e.chain.result.design_tension_n / 1e3),
           FormatNumber(e.chain.result.max_utilisation),
           e.chain.target_met ? "yes" : "no (largest chain exceeds it)",
           FormatNumber(e.chain.line.mass_per_length_kg_per_m * e.chain.line.unstretched_length_m *
                        static_cast<double>(e.chain.result.lines.size()) / 1e3)});
    }
    mass.x.push_back(d);
    mass.y.push_back(e.steel_mass_kg / 1e3);
    tension.x.push_back(d);
    tension.y.push_back(mo.design_tension_n / 1e3);
    utilisation.x.push_back(d);
    utilisation.y.push_back(mo.max_utilisation);
    r.headlines.push_back({"platform_mass_t_" + tag, e.steel_mass_kg / 1e3, "t",
                           "floating platform steel mass (pontoon, columns, bracing) at " + label});
    r.headlines.push_back({"mooring_design_tension_kn_" + tag, mo.design_tension_n / 1e3, "kN",
                           "worst mooring line design tension at " + label});
    r.headlines.push_back({"mooring_utilisation_" + tag, mo.max_utilisation, "-",
                           "worst line design tension / (0.95 MBL) at " + label, false});
    r.headlines.push_back({"extreme_offset_m_" + tag, mo.extreme_offset_m, "m",
                           "extreme surge offset in the storm (mean + combined WF/LF) at " + label,
                           false});
    r.headlines.push_back({"surge_natural_period_s_" + tag, surge_period, "s",
                           "natural period of the surge-dominated coupled mode at " + label,
                           false});
    r.headlines.push_back(
        {"pitch_natural_period_s_" + tag, pitch_period, "s",
         "natural period of the platform-pitch-dominated coupled mode at " + label, false});
    if (r.notes.empty() || r.notes.front().rfind("Floating system:", 0) != 0) {
      r.notes.insert(r.notes.begin(), e.notes.begin(), e.notes.end());
    }
    if (!e.natural_added_mass_followed) {
      r.notes.push_back("At " + label + ": " + e.natural_note + ".");
    }
    for (const std::string& mode : e.under_resolved_modes) {
      r.notes.push_back("Warning: at " + label + " the resonance of " + mode +
                        ": the storm's motions and tensions there depend on the BEM grid "
                        "(refine loads.frequencies).");
    }
    if (std::abs(mo.extreme_offset_m) > depth) {
      r.notes.push_back("Warning: at " + label + " the extreme offset " +
                        FormatNumber(mo.extreme_offset_m, 4) + " m exceeds the water depth " +
                        FormatNumber(depth) + " m: the linear mooring model is out of its range.");
    }
    if (e.storm_drift_covered_fraction < 0.95 && d == separations.front()) {
      r.notes.push_back("Warning: the BEM grid covers only " +
                        FormatNumber(100.0 * e.storm_drift_covered_fraction, 3) +
                        " % of the storm spectrum's energy; widen loads.period_max_s.");
    }
  }
  r.tables.push_back(std::move(main));
  r.tables.push_back(std::move(periods));
  if (!chain.rows.empty()) r.tables.push_back(std::move(chain));
  r.figures.push_back(
      {"platform_mass", "Floating platform steel mass against separation",
       LinePlotSvg({"Floating platform steel mass", "separation d [m]", "mass [t]", {mass}})});
  r.figures.push_back(
      {"mooring_tension", "Mooring design tension (worst line) against separation",
       LinePlotSvg({"Mooring design tension", "separation d [m]", "tension [kN]", {tension}})});
  r.figures.push_back(
      {"mooring_utilisation",
       "Mooring utilisation (worst line) against separation; above 1 infeasible",
       LinePlotSvg({"Mooring utilisation", "separation d [m]", "utilisation [-]", {utilisation}})});
  if (worst_utilisation > 1.0) {
    r.notes.push_back(
        "Warning: a mooring line's design tension exceeds its characteristic strength "
        "(utilisation up to " +
        FormatNumber(worst_utilisation, 3) +
        "): those designs are marked infeasible; a heavier chain (mooring_line) is needed.");
  }
  r.notes.push_back(
      "Slow-drift damping: quadratic surge drag of platform and flaps, Cd A = " +
      FormatNumber(config.mooring_load.current_drag_area_m2) +
      " m^2 (mooring_load.current_drag_area_m2; the study file gives its derivation and sources), "
      "linearised stochastically (Borgman 1967); wave-drift and line damping are left out, so the "
      "low-frequency motion is on the high side.");
  r.notes.push_back(
      "Viscous damping of the platform in heave and pitch: the pontoon's quadratic drag, Cd = " +
      FormatNumber(lc.pontoon_drag_coefficient) +
      " (loads.pontoon_drag_coefficient; a sharp-edged rectangular section, DNV-RP-C205 (2010) "
      "Appendix E, recalled), linearised stochastically per sea state; without it the heave "
      "resonance has only its radiation damping (~0.25 % of critical).");
  r.notes.push_back(
      "Platform dimensions are ASSUMED (hydro/mesh/floating_platform.h; the Mi et al. (2022) "
      "concept, its dimensions not available here); the structural sizing uses "
      "platform_floating's defaults (cost/floating_platform.h) with the [steel] section.");
  r.notes.push_back(
      "AEP over the whole climate in irregular seas, without rated power or "
      "availability; the flaps' drag linearised stochastically.");
  r.headlines.insert(r.headlines.begin(), {{"worst_mooring_utilisation", worst_utilisation, "-",
                                            "largest worst-line utilisation over the separations"},
                                           {"worst_extreme_offset_m", worst_offset, "m",
                                            "largest extreme surge offset over the separations"}});
  r.provenance.push_back("climate file: " + config.climate_path);
  return r;
}

}  // namespace

// The platform and mooring against separation through the optimiser's own response-to-loads
// bridge (opt::DeviceDesignProblem::EvaluateDesign): a surrogate built from the BEM at the study's
// separations (it reproduces the BEM there) and the design at the study's PTO, so a platform
// mass or a mooring load here is the one the optimise study reports for the same design.
Report PlatformMooringReport(const StudyConfig& config, const ProgressCallback& progress) {
  if (config.platform.kind == PlatformKind::kFloating) {
    return FloatingPlatformMooringReport(config, progress);
  }
  const LoadsConfig& lc = config.loads;
  if (lc.separations_m.size() < 3) {
    throw InputError("", 0, "loads.separations_m",
                     "needs >= 3 separations (the surrogate of the loads bridge is a spline over "
                     "them), got " +
                         std::to_string(lc.separations_m.size()));
  }
  double dominant_from_deg = NAN;
  const opt::RegularWaveClimate climate = WindowClimate(config, false, &dominant_from_deg);
  climate.Validate();
  const opt::ObjectiveOptions& objectives = config.objectives;
  // The BEM grid, plus the climate's periods and the design wave as nodes.
  std::vector<double> omegas;
  const double w0 = 2 * M_PI / lc.period_max_s, w1 = 2 * M_PI / lc.period_min_s;
  for (int k = 0; k < lc.frequencies; ++k)
    omegas.push_back(w0 + (w1 - w0) * k / (lc.frequencies - 1));
  for (double t : climate.period_s) omegas.push_back(2.0 * M_PI / t);
  omegas.push_back(2.0 * M_PI / objectives.design_wave_period_s);
  std::sort(omegas.begin(), omegas.end());
  omegas.erase(std::unique(omegas.begin(), omegas.end(),
                           [](double a, double b) { return std::abs(a - b) < 1e-12; }),
               omegas.end());
  std::vector<double> separations = lc.separations_m;
  std::sort(separations.begin(), separations.end());

  opt::SurrogateData data;
  data.environment = config.environment;
  data.omegas = omegas;
  data.headings = {0.0};
  // One sweep of (separation x frequency) blocks.
  data.samples = Samples(config, separations, omegas, {0.0}, false, progress);
  const opt::Surrogate surrogate = opt::Surrogate::Build(data, config.surrogate);

  const DeviceModel reference_model = BuildDeviceModel(config, 2, separations.front());
  const hydro::FlapArray array = BuildFlapArray(config, reference_model);
  opt::DesignSpaceOptions so;
  so.min_separation_m = separations.front();
  so.max_separation_m = separations.back();
  so.min_heading_deg = so.max_heading_deg = 0.0;
  so.min_pto_damping_n_m_s_rad = so.max_pto_damping_n_m_s_rad = config.pto.damping_n_m_s_rad;
  so.min_pto_stiffness_n_m_rad = so.max_pto_stiffness_n_m_rad = config.pto.stiffness_n_m_rad;
  const opt::DesignSpace space(so);
  opt::ObjectiveOptions options = objectives;
  options.flap_thickness_m = config.flap.thickness_m;
  cost::PlatformOptions platform_options = config.platform_structure;
  platform_options.steel = config.steel;
  opt::MooringModel mooring;
  mooring.spread = config.mooring_spread;
  mooring.line = config.mooring_line;
  mooring.load = config.mooring_load;
  mooring.storm_spectrum = config.spectrum;
  // The study reports motions and loads, it constrains nothing: the widest limits the option
  // table accepts (a rotation amplitude of 3.2 rad is beyond any flap's stroke).
  hydro::MotionLimits no_limits;
  no_limits.max_rotation_rad = 3.2;
  no_limits.max_pto_torque_n_m = 1e15;
  // The AEP column by objectives.aep_method: the seed's regular waves over the window, or
  // irregular seas over the whole climate (on the [loads] frequency grid).
  const bool irregular = options.aep_method == opt::AepMethod::kIrregular;
  opt::EnergyModel energy;
  if (irregular) energy.sea_states = WholeClimate(config, false, NAN);
  energy.spectrum = config.spectrum;
  const opt::DeviceDesignProblem problem(surrogate, array.flaps[0], climate, space, options,
                                         no_limits, platform_options, cost::LcoeOptions{}, mooring,
                                         energy);

  Report r;
  r.title = "Platform mass and mooring load against separation at " + config.site.climate;
  ReportTable table{"platform_mooring",
                    "Platform and mooring against separation (design wave H " +
                        FormatNumber(objectives.design_wave_height_m) + " m, T " +
                        FormatNumber(objectives.design_wave_period_s) + " s; design storm Hs " +
                        FormatNumber(objectives.storm_hs_m) + " m, Te " +
                        FormatNumber(objectives.storm_te_s) + " s)",
                    {"separation_m", "platform_mass_t", "yield_mass_t", "fatigue_mass_t",
                     "governing", "wall_thickness_mm", "critical_member", "yield_utilisation",
                     "fatigue_utilisation", "mooring_design_tension_kn", "mooring_utilisation",
                     "mooring_offset_std_m", "mooring_natural_period_s", "line_mass_t", "aep_mwh"},
                    {}};
  LineSeries mass{"platform steel mass [t]", {}, {}};
  LineSeries tension{"worst line design tension [kN]", {}, {}};
  double mass_min = 1e300, mass_max = 0, tension_min = 1e300, tension_max = 0;
  double worst_utilisation = 0.0;
  for (double d : lc.separations_m) {
    opt::Design design;
    design.separation_m = d;
    design.heading_rad = 0.0;
    for (int i = 0; i < 2; ++i) {
      design.pto_damping_n_m_s_rad[i] = config.pto.damping_n_m_s_rad;
      design.pto_stiffness_n_m_rad[i] = config.pto.stiffness_n_m_rad;
    }
    const opt::DesignEvaluation e = problem.EvaluateDesign(design);
    const std::string label = "d = " + FormatNumber(d) + " m";
    const bool fatigue_governs = e.fatigue_governs;
    const cost::PlatformResult& governing = fatigue_governs ? e.fatigue_platform : e.platform;
    table.rows.push_back(
        {FormatNumber(d), FormatNumber(e.platform_mass_kg / 1e3),
         FormatNumber(e.platform.mass_kg / 1e3),
         objectives.fatigue ? FormatNumber(e.fatigue_platform.mass_kg / 1e3) : "-",
         fatigue_governs ? "fatigue" : cost::ToString(e.platform.governing),
         FormatNumber(governing.thickness_m * 1e3), e.platform.critical_member,
         FormatNumber(e.platform.yield_utilisation),
         objectives.fatigue ? FormatNumber(e.fatigue_platform.fatigue_utilisation) : "-",
         FormatNumber(e.mooring_load_n / 1e3), FormatNumber(e.mooring.max_utilisation),
         FormatNumber(e.mooring.offset_std_m), FormatNumber(e.mooring.natural_period_s),
         FormatNumber(e.mooring.line_mass_kg / 1e3), FormatNumber(e.aep_wh / 1e6)});
    mass.x.push_back(d);
    mass.y.push_back(e.platform_mass_kg / 1e3);
    tension.x.push_back(d);
    tension.y.push_back(e.mooring_load_n / 1e3);
    mass_min = std::min(mass_min, e.platform_mass_kg);
    mass_max = std::max(mass_max, e.platform_mass_kg);
    tension_min = std::min(tension_min, e.mooring_load_n);
    tension_max = std::max(tension_max, e.mooring_load_n);
    worst_utilisation = std::max(worst_utilisation, e.mooring.max_utilisation);
    const std::string tag = "d" + FormatNumber(d) + "m";
    r.headlines.push_back({"platform_mass_t_" + tag, e.platform_mass_kg / 1e3, "t",
                           "platform steel mass at " + label});
    r.headlines.push_back({"mooring_design_tension_kn_" + tag, e.mooring_load_n / 1e3, "kN",
                           "worst mooring line design tension at " + label});
  }
  r.tables.push_back(std::move(table));
  r.figures.push_back(
      {"platform_mass", "Platform steel mass against separation",
       LinePlotSvg({"Platform steel mass", "separation d [m]", "mass [t]", {mass}})});
  r.figures.push_back(
      {"mooring_tension", "Mooring design tension (worst line) against separation",
       LinePlotSvg({"Mooring design tension", "separation d [m]", "tension [kN]", {tension}})});
  r.notes.push_back(
      "Loads through the optimiser's response-to-loads bridge (the same function as the "
      "optimise study's objectives): platform yield sizing in the regular design wave (hinge "
      "forces and PTO torque reactions, plus objectives.static_hinge_fz_n), fatigue over the "
      "site window's bins as regular waves (S-N, Miner), their smooth maximum; the mooring "
      "design tension in the irregular design storm from the net horizontal hinge force "
      "spectrum through the platform's surge response (platform steel + flaps + "
      "objectives.platform_ballast_kg, added mass objectives.platform_added_mass_kg, damping "
      "objectives.platform_damping_n_s_m), mean drift rho g R^2 m0 per flap width with R = " +
      FormatNumber(objectives.flap_reflection_coefficient) + " (an assumption).");
  if (worst_utilisation > 1.0) {
    r.notes.push_back(
        "Warning: a mooring line's design tension exceeds its breaking load "
        "(utilisation up to " +
        FormatNumber(worst_utilisation, 3) + "): the spread is undersized.");
  }
  {
    const cost::PlatformOptions& po = config.platform_structure;
    std::string structure = "Platform structure: " + cost::ToString(po.section);
    if (po.section == cost::PlatformSection::kTruss) {
      structure += " of four chords of " + FormatNumber(po.truss_chord_diameter_m) +
                   " m diameter at " + FormatNumber(po.width_m) + " m x " +
                   FormatNumber(po.height_m) + " m, diagonals of " +
                   FormatNumber(po.truss_brace_diameter_m) + " m, panels of " +
                   FormatNumber(po.truss_panel_length_m) +
                   " m; one wall thickness for all members; chord and brace buckling by the EN "
                   "1993-1-1 column curve, chord fatigue with a joint SCF of " +
                   FormatNumber(po.truss_joint_scf) + "; joints and cans are not in the mass";
    }
    r.notes.push_back(structure + ".");
  }
  r.notes.push_back(
      "The platform is held fixed in the BEM; its own wave excitation is not "
      "in the surrogate and so not in the net force.");
  r.notes.push_back(irregular
                        ? "AEP (column aep_mwh): irregular seas over every (Hs, Te) bin of the "
                          "whole climate (objectives.aep_method = irregular), through the "
                          "surrogate."
                        : "AEP (column aep_mwh): the seed's method, regular waves H = Hs over the "
                          "[site] window (objectives.aep_method = regular_seed), through the "
                          "surrogate.");
  r.notes.push_back("Linear theory in a " + FormatNumber(objectives.storm_hs_m) +
                    " m design storm overstates the flaps' motion and loads where a real PTO "
                    "would limit its stroke; the trend against separation is the result, the "
                    "absolute values are indicative.");
  if (config.environment.IsDeep() ||
      std::abs(config.environment.depth_m - config.mooring_spread.water_depth_m) > 1e-9) {
    r.notes.push_back("The hydrodynamics use depth " + FormatNumber(config.environment.depth_m) +
                      " m, the mooring lines " + FormatNumber(config.mooring_spread.water_depth_m) +
                      " m.");
  }
  r.headlines.insert(r.headlines.begin(),
                     {{"platform_mass_range_t", (mass_max - mass_min) / 1e3, "t",
                       "platform mass: largest minus smallest over the separations"},
                      {"mooring_tension_range_kn", (tension_max - tension_min) / 1e3, "kN",
                       "mooring design tension: largest minus smallest over the separations"}});
  for (const char* key : {"loads.pontoon_drag_coefficient", "loads.chain_target_utilisation"}) {
    if (config.key_lines.count(key) > 0) {
      r.notes.push_back(std::string(key) +
                        " is read with platform.kind = \"floating\" only; not used here.");
    }
  }
  if (config.key_lines.count("floating_platform") > 0) {
    r.notes.push_back(
        "[floating_platform] is not read with platform.kind = \"fixed\" (the seed's platform).");
  }
  r.provenance.push_back("climate file: " + config.climate_path);
  return r;
}

}  // namespace flapfarm::studies
