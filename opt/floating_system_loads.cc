#include "opt/floating_system_loads.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>

#include "base/check.h"
#include "base/error.h"
#include "cost/mooring_stiffness.h"
#include "hydro/bem/mean_drift.h"
#include "hydro/bem/system_hydrostatics.h"
#include "hydro/dynamics/floating_platform.h"
#include "hydro/dynamics/system_model.h"
#include "hydro/mesh/mesh_properties.h"
#include "hydro/waves/dispersion.h"

namespace flapfarm::opt {
namespace {

constexpr double kPi = 3.14159265358979323846;
// A uniform grid to this relative accuracy (the BEM grid is built as w0 + k dw).
constexpr double kUniformGridTolerance = 1e-9;
// The most probable largest crest of a 3 h storm, 0.93 Hs: half the most probable largest height
// H_max = 1.86 Hs of a Rayleigh sea over ~1000 waves (DNV-RP-C205 (2010) 3.5.11.3, quoted widely;
// an estimate of the design wave's dynamic pressure head, the structural model's
// wave_pressure_head_m).
constexpr double kStormCrestOverHs = 0.93;

// A storm motion below this (m or rad) is not excited (sway, roll, yaw in head seas: rounding).
constexpr double kExcitedMotion = 1e-6;

using Complex = std::complex<double>;

// System order (hinges first) -> database order (platform first).
int DatabaseIndex(int system_index, int n) {
  return system_index < n ? 6 + system_index : system_index - n;
}

Complex ToStd(const hydro::Complex<double>& z) { return {z.re, z.im}; }

// The trapezoidal m0 and m2 of |h_k|^2 S_k.
void Moments(const std::vector<double>& weight, const std::vector<double>& density,
             const std::vector<double>& omega, const std::vector<Complex>& h, double* m0,
             double* m2) {
  *m0 = 0.0;
  *m2 = 0.0;
  for (size_t k = 0; k < h.size(); ++k) {
    const double e = weight[k] * density[k] * std::norm(h[k]);
    *m0 += e;
    *m2 += e * omega[k] * omega[k];
  }
}

double Mpm(double m0, double m2, double duration_s) {
  if (!(m0 > 0.0) || !(m2 > 0.0)) return 0.0;
  const double tz = 2.0 * kPi * std::sqrt(m0 / m2);
  const double n = duration_s / tz;
  return n > 1.0 ? std::sqrt(m0) * std::sqrt(2.0 * std::log(n)) : 0.0;
}

// The structural model's dimensions of the BEM geometry: the square columns as cylinders of the
// same section area (the same buoyancy and waterplane), r = side / sqrt(pi).
cost::FloatingPlatformDimensions Dimensions(const hydro::FloatingPlatformGeometry& g) {
  cost::FloatingPlatformDimensions d;
  d.separation_m = g.separation_m;
  d.flap_count = g.flap_count;
  d.pontoon_width_m = g.pontoon_width_m;
  d.pontoon_height_m = g.pontoon_height_m;
  d.pontoon_top_depth_m = g.pontoon_top_depth_m;
  d.pontoon_overhang_m = g.pontoon_overhang_m;
  d.column_radius_m = g.column_side_m / std::sqrt(kPi);
  d.column_draft_m = g.column_draft_m;
  d.column_freeboard_m = g.column_freeboard_m;
  d.column_x_offset_m = g.column_x_offset_m;
  d.column_y_m = g.column_y_m;
  return d;
}

// Mass, centre of gravity and inertia of the platform's steel from its sized components:
// the pontoon a thin-walled box (plating spread over its faces), each column a thin cylinder
// shell on its axis, the bracing as point masses half way between the column bases and the
// pontoon's side.
hydro::MassProperties SteelMassProperties(const hydro::FloatingPlatformGeometry& g,
                                          const cost::FloatingPlatformResult& s) {
  hydro::MassProperties out;
  const double mp = s.components[static_cast<int>(cost::FloatingComponent::kPontoon)].mass_kg;
  const double mc = s.components[static_cast<int>(cost::FloatingComponent::kColumns)].mass_kg;
  const double mb = s.components[static_cast<int>(cost::FloatingComponent::kBracing)].mass_kg;
  const double l = g.PontoonLength(), w = g.pontoon_width_m, h = g.pontoon_height_m;
  const double zp = -(g.pontoon_top_depth_m + 0.5 * h);
  const double r = g.column_side_m / std::sqrt(kPi);
  const double hc = g.column_draft_m + g.column_freeboard_m;
  const double zc = 0.5 * (g.column_freeboard_m - g.column_draft_m);
  const double xc = g.ColumnX(), yc = g.column_y_m;
  const double xb = xc, yb = 0.5 * (yc + 0.5 * w), zb = 0.5 * (-g.column_draft_m + zp);
  out.mass_kg = mp + mc + mb;
  const double m = std::max(out.mass_kg, 1e-12);
  const double zg = (mp * zp + mc * zc + mb * zb) / m;
  out.centre_of_gravity_m = Eigen::Vector3d(0.0, 0.0, zg);
  // Thin-walled box: mass per face area; about its own centre I_xx = m (w + h)... computed from
  // the faces: sides (l x h) at y = +-w/2, top/bottom (l x w) at z = +-h/2.
  const double a_side = l * h, a_top = l * w, a_total = 2.0 * (a_side + a_top);
  const double ms = mp * a_side / a_total, mt = mp * a_top / a_total;  // one face each
  Eigen::Matrix3d jp = Eigen::Matrix3d::Zero();
  jp(0, 0) = 2.0 * ms * (h * h / 12.0 + w * w / 4.0) + 2.0 * mt * (w * w / 12.0 + h * h / 4.0);
  jp(1, 1) = 2.0 * ms * (l * l / 12.0 + h * h / 12.0) + 2.0 * mt * (l * l / 12.0 + h * h / 4.0);
  jp(2, 2) = 2.0 * ms * (l * l / 12.0 + w * w / 4.0) + 2.0 * mt * (l * l / 12.0 + w * w / 12.0);
  // Columns: thin cylinder shells, I_axis = m r^2, I_transverse = m (r^2 / 2 + hc^2 / 12).
  const double mc1 = 0.25 * mc, mb1 = 0.25 * mb;
  Eigen::Matrix3d jc = Eigen::Matrix3d::Zero();
  jc.diagonal() << mc1 * (0.5 * r * r + hc * hc / 12.0), mc1 * (0.5 * r * r + hc * hc / 12.0),
      mc1 * r * r;
  Eigen::Matrix3d j = jp;
  // Parallel axes: m (|r|^2 1 - r r^T), r from the steel's centre of gravity.
  auto parallel = [zg](double mass, double x, double y, double z) {
    const double dz = z - zg;
    Eigen::Matrix3d a;
    a << y * y + dz * dz, -x * y, -x * dz, -x * y, x * x + dz * dz, -y * dz, -x * dz, -y * dz,
        x * x + y * y;
    return Eigen::Matrix3d(mass * a);
  };
  j += parallel(mp, 0.0, 0.0, zp);
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      j += jc + parallel(mc1, sx * xc, sy * yc, zc);
      j += parallel(mb1, sx * xb, sy * yb, zb);
    }
  }
  out.inertia_about_cg_kg_m2 = 0.5 * (j + j.transpose());
  return out;
}

// The six hinge-load components of flap i per unit wave amplitude (cost::HingeLoadComponent
// order) at the point of the pontoon's axis under the hinge: the hinge force, and the moment of
// the PTO's reaction on the platform plus the lever of the horizontal force.
cost::HingeLoads HingeLoadsOf(const hydro::SystemSolution<double>& s, int i, double lever_m) {
  cost::HingeLoads h{};
  const Complex fx = ToStd(s.hinge_force[2 * i]), fz = ToStd(s.hinge_force[2 * i + 1]);
  h[cost::kFx] = fx;
  h[cost::kFz] = fz;
  h[cost::kMy] = -ToStd(s.pto_torque[i]) + lever_m * fx;
  return h;
}

}  // namespace

std::string FloatingSystemLoadsSummary::BriefReport() const {
  return cost::ToString(termination) + ": " + message;
}

hydro::HydroCoefficients FloatingCoefficientsAt(const hydro::FloatingSystemModel& model,
                                                const hydro::FloatingSystemDatabase& database,
                                                int w, int h) {
  return FloatingCoefficientsAt(model, model.transform, database, w, h);
}

hydro::HydroCoefficients FloatingCoefficientsAt(const hydro::FloatingSystemModel& model,
                                                const Eigen::MatrixXd& transform,
                                                const hydro::FloatingSystemDatabase& database,
                                                int w, int h) {
  const int n = static_cast<int>(model.hinge_points_m.size());
  const int m = n + 6;
  const hydro::HydroDatabase& db = database.hydro;
  hydro::HydroCoefficients c;
  c.omega = db.omegas[w];
  c.platform_mode_count = 6;
  c.added_mass.resize(m, m);
  c.radiation_damping.resize(m, m);
  c.excitation.resize(m);
  for (int a = 0; a < m; ++a) {
    const int da = DatabaseIndex(a, n);
    c.excitation(a) = db.excitation[w](da, h);
    for (int b = 0; b < m; ++b) {
      const int dbi = DatabaseIndex(b, n);
      c.added_mass(a, b) = 0.5 * (db.added_mass[w](da, dbi) + db.added_mass[w](dbi, da));
      c.radiation_damping(a, b) = 0.5 * (db.damping[w](da, dbi) + db.damping[w](dbi, da));
    }
  }
  // Force on flap i's wetted surface (its rigid surge and heave rows of the BEM) per system mode.
  const hydro::HydroDatabase& bodies = database.bodies;
  const Eigen::MatrixXd a_t = bodies.added_mass[w] * transform.transpose();
  const Eigen::MatrixXd b_t = bodies.damping[w] * transform.transpose();
  c.added_mass_force.resize(2 * n, m);
  c.radiation_damping_force.resize(2 * n, m);
  c.excitation_force.resize(2 * n);
  for (int i = 0; i < n; ++i) {
    for (int r = 0; r < 2; ++r) {
      const int row = 6 * (i + 1) + (r == 0 ? 0 : 2);
      c.excitation_force(2 * i + r) = bodies.excitation[w](row, h);
      for (int b = 0; b < m; ++b) {
        c.added_mass_force(2 * i + r, b) = a_t(row, DatabaseIndex(b, n));
        c.radiation_damping_force(2 * i + r, b) = b_t(row, DatabaseIndex(b, n));
      }
    }
  }
  return c;
}

Eigen::MatrixXd FloatingTransformRate(const hydro::FloatingSystemModel& model) {
  // SystemBodyKinematics is affine in the hinge points: its rate is its value with each hinge at
  // dx_i/dd (x only) minus its value with the hinges at the origin.
  const int n = static_cast<int>(model.hinge_points_m.size());
  hydro::FloatingPlatformGeometry g;
  g.flap_count = n;
  g.separation_m = 1.0;
  std::vector<hydro::SystemBody> at_rate, at_zero;
  for (int b = 0; b <= n; ++b) {
    hydro::SystemBody sb;
    sb.body = &model.mesh.bodies[b];
    sb.hinged = b > 0;
    at_zero.push_back(sb);
    if (b > 0) sb.hinge_point_m = Eigen::Vector3d(g.HingeX(b - 1), 0.0, 0.0);
    at_rate.push_back(sb);
  }
  Eigen::MatrixXd rate = Eigen::MatrixXd::Zero(model.transform.rows(), model.transform.cols());
  for (int b = 0; b <= n; ++b) {
    rate.block(0, 6 * b, 6 + n, 6) =
        (hydro::SystemBodyKinematics(at_rate, b, Eigen::Vector3d::Zero()) -
         hydro::SystemBodyKinematics(at_zero, b, Eigen::Vector3d::Zero()))
            .transpose();
  }
  return rate;
}

hydro::DriftQuadraticForm DriftQuadraticFormRate(const hydro::KochinFunctions& kochin,
                                                 const hydro::KochinFunctions& d_kochin, int h,
                                                 const hydro::Environment& env) {
  const double size =
      std::max(kochin.radiation.cwiseAbs().maxCoeff(), kochin.diffraction.cwiseAbs().maxCoeff());
  const double rate = std::max(d_kochin.radiation.cwiseAbs().maxCoeff(),
                               d_kochin.diffraction.cwiseAbs().maxCoeff());
  hydro::DriftQuadraticForm out;
  const int nv = static_cast<int>(kochin.radiation.cols()) + 1;
  if (!(rate > 0.0)) {
    out.qx = out.qy = Eigen::MatrixXcd::Zero(nv, nv);
    return out;
  }
  const double s = size > 0.0 ? size / rate : 1.0;
  auto moved = [&](double sign) {
    hydro::KochinFunctions k = kochin;
    k.radiation += sign * s * d_kochin.radiation;
    k.diffraction += sign * s * d_kochin.diffraction;
    k.radiation_forward += sign * s * d_kochin.radiation_forward;
    k.diffraction_forward += sign * s * d_kochin.diffraction_forward;
    return hydro::MeanDriftQuadraticForm(k, h, env);
  };
  const hydro::DriftQuadraticForm plus = moved(1.0), minus = moved(-1.0);
  out.qx = (plus.qx - minus.qx) / (2.0 * s);
  out.qy = (plus.qy - minus.qy) / (2.0 * s);
  return out;
}

cost::MooringSpreadOptions ColumnFairleads(const hydro::FloatingPlatformGeometry& g,
                                           const cost::MooringSpreadOptions& spread,
                                           std::vector<int>* column_of_line) {
  cost::MooringSpreadOptions s = spread;
  s.fairlead_x_m.clear();
  s.fairlead_y_m.clear();
  column_of_line->clear();
  for (double a : spread.azimuths_rad) {
    const double cx = std::cos(a), cy = std::sin(a);
    if (std::abs(cx) < 1e-6 || std::abs(cy) < 1e-6) {
      throw InputError("", 0, "mooring_spread.azimuths_rad",
                       "a floating platform has its fairleads on its four columns: every line's "
                       "azimuth must point into a quadrant (not along an axis), got " +
                           std::to_string(a) + " rad");
    }
    s.fairlead_x_m.push_back(cx > 0 ? g.ColumnX() : -g.ColumnX());
    s.fairlead_y_m.push_back(cy > 0 ? g.column_y_m : -g.column_y_m);
    column_of_line->push_back((cx > 0 ? 2 : 0) + (cy > 0 ? 1 : 0));
  }
  return s;
}

bool FloatingMechanicsInputs(const hydro::FloatingPlatformGeometry& g,
                             const hydro::FloatingSystemStatics& statics,
                             const Eigen::MatrixXd& mooring_stiffness, hydro::FlapArray* array,
                             hydro::FloatingPlatform* platform, std::string* error) {
  const int n = g.flap_count;
  const Eigen::MatrixXd& c = statics.restoring;
  *platform = hydro::FloatingPlatform{};
  platform->structure.mass_kg = statics.platform.mass_kg;
  platform->structure.cg_m = statics.platform.centre_of_gravity_m;
  platform->structure.inertia_about_cg_kg_m2 = statics.platform.inertia_about_cg_kg_m2;
  for (int i = 0; i < n; ++i) {
    array->flaps[i].restoring_n_m_rad = c(6 + i, 6 + i);
    platform->hinge_x_m.push_back(g.HingeX(i));
    platform->flap_inertia_about_cg_kg_m2.push_back(statics.flaps[i].inertia_about_cg_kg_m2);
  }
  platform->platform_stiffness = c.topLeftCorner(6, 6);
  platform->hinge_platform_stiffness = c.block(6, 0, n, 6);
  platform->platform_hinge_stiffness = c.block(0, 6, 6, n);
  platform->mooring_stiffness = mooring_stiffness;
  return platform->IsValid(*array, error);
}

FloatingSystemLoadsSummary EvaluateFloatingSystem(const hydro::FloatingSystemMesh& mesh,
                                                  const hydro::FloatingSystemModel& model,
                                                  const hydro::FloatingSystemDatabase& database,
                                                  const FloatingSystemLoadsInputs& in,
                                                  FloatingSystemLoads* out) {
  FLAPFARM_CHECK(out != nullptr);
  FloatingSystemLoadsSummary summary;
  auto fail = [&](cost::Termination t, const std::string& message) {
    summary.termination = t;
    summary.message = message;
    return summary;
  };
  const hydro::Environment& env = in.environment;
  const int n = in.geometry.flap_count;
  const int m = n + 6;
  FLAPFARM_CHECK(in.array.FlapCount() == n && database.hydro.ModeCount() == m);
  const std::vector<double>& omega = database.hydro.omegas;
  const int nw = static_cast<int>(omega.size());
  if (nw < 3) {
    throw InputError(
        "", 0, "loads.frequencies",
        "the floating system needs >= 3 BEM frequencies (slow drift), got " + std::to_string(nw));
  }
  const double dw = (omega.back() - omega.front()) / (nw - 1);
  for (int k = 0; k < nw; ++k) {
    if (std::abs(omega[k] - (omega.front() + k * dw)) > kUniformGridTolerance * omega.back()) {
      throw InputError("", 0, "loads.frequencies",
                       "the floating system's BEM grid must be uniform in omega (Newman's slow "
                       "drift), frequency " +
                           std::to_string(k) + " is off it");
    }
  }
  if (database.hydro.headings.empty() || std::abs(database.hydro.headings[0]) > 1e-12) {
    throw InputError("", 0, "loads", "the floating system's database needs heading 0 first");
  }
  if (!in.spread.fairlead_x_m.empty() || !in.spread.fairlead_y_m.empty()) {
    throw InputError("", 0, "mooring_spread.fairlead_x_m",
                     "a floating platform has its fairleads on its columns (at column_x, "
                     "column_y): leave mooring_spread.fairlead_x_m and fairlead_y_m empty");
  }
  if (!(in.spread.fairlead_depth_m <= in.geometry.column_draft_m)) {
    throw InputError("", 0, "mooring_spread.fairlead_depth_m",
                     "the fairleads are on the columns: expected <= floating_platform."
                     "column_draft_m = " +
                         std::to_string(in.geometry.column_draft_m) + " m, got " +
                         std::to_string(in.spread.fairlead_depth_m));
  }
  if (!(in.mooring.load.current_drag_area_m2 > 0.0) &&
      !(in.mooring.slow_drift.additional_damping_ratio > 0.0)) {
    throw InputError("", 0, "mooring_load.current_drag_area_m2",
                     "the floating platform's slow-drift surge needs a damping: give the surge "
                     "drag area Cd A of platform and flaps (> 0), got 0");
  }
  std::vector<int> column_of_line;
  const cost::MooringSpreadOptions spread =
      ColumnFairleads(in.geometry, in.spread, &column_of_line);
  std::string error;
  if (!spread.IsValid(&error)) throw InputError("", 0, "mooring_spread", error);
  if (!cost::CheckLinesReachAnchors(spread, in.line, &error)) {
    throw InputError("", 0, "mooring_line.unstretched_length_m", error);
  }
  const cost::MooringSystem moorings = cost::BuildMooringSpread(spread, in.line);

  // Per frequency coefficients (heading 0) in the system model's order.
  std::vector<hydro::SystemCoefficients<double>> grid;
  for (int w = 0; w < nw; ++w) {
    if (database.hydro.summaries.size() == static_cast<size_t>(nw) &&
        database.kochin[w].radiation.size() == 0) {
      return fail(cost::Termination::kNumericalFailure,
                  "the BEM failed at omega = " + std::to_string(omega[w]) + " rad/s");
    }
    grid.push_back(
        hydro::ToSystemCoefficients<double>(FloatingCoefficientsAt(model, database, w, 0)));
  }
  const std::vector<double> weight = hydro::TrapezoidWeights(omega);
  const auto drift_forms =
      SurgeDriftForms<double>(database, nullptr, 0, env, [](double v, double) { return v; });

  // Flap volumes (static hinge loads) and the platform parts' fixed data.
  std::vector<double> flap_volume(n);
  for (int i = 0; i < n; ++i) {
    flap_volume[i] = hydro::ComputeHydrostaticProperties(mesh.mesh.bodies[i + 1]).volume_m3;
  }
  const hydro::FloatingPlatformGeometry& g = in.geometry;
  const double rho = env.rho_kg_m3, grav = env.g_m_s2;
  const double z_axis = -(g.pontoon_top_depth_m + 0.5 * g.pontoon_height_m);
  const double pontoon_length = g.PontoonLength();
  const double lever = -in.flap_geometry.hinge_depth_m - z_axis;  // [m] hinge above the axis
  const cost::FloatingPlatformDimensions dims = Dimensions(g);
  cost::FloatingPlatformOptions structure_options = in.structure;
  structure_options.column_fairlead_z_m = -in.spread.fairlead_depth_m;
  structure_options.water_density_kg_m3 = rho;
  structure_options.gravity_m_s2 = grav;

  // The storm spectrum and its peak.
  const hydro::WaveSpectrum storm =
      hydro::WaveSpectrum::FromEnergyPeriod(in.spectrum, in.storm_hs_m, in.storm_te_s);
  const std::vector<double> storm_density = storm.Density(omega);
  const int storm_peak = static_cast<int>(
      std::max_element(storm_density.begin(), storm_density.end()) - storm_density.begin());
  const double duration = in.mooring.load.storm_duration_s;
  {
    const hydro::IrregularDriftSummary cover =
        hydro::IrregularMeanDrift(omega, std::vector<double>(nw, 1.0), storm);
    out->storm_drift_covered_fraction = cover.covered_energy_fraction;
  }

  // Starting points: the mooring at rest, the steel at its minimum sizing under static heads.
  cost::MooringLinearisation rest;
  const cost::MooringSummary rest_summary = cost::LineariseMooring(
      moorings, cost::Vector6d::Zero(), Eigen::Vector3d::Zero(), in.catenary, &rest);
  if (rest_summary.termination != cost::Termination::kConverged) {
    return fail(rest_summary.termination, "mooring at rest: " + rest_summary.message);
  }
  Eigen::MatrixXd k_moor = rest.stiffness;
  cost::FloatingPlatformLoads loads;
  loads.design.assign(n, cost::HingeLoads{});
  loads.pontoon_pressure_head_m = g.pontoon_top_depth_m + g.pontoon_height_m;
  loads.column_pressure_head_m = g.column_draft_m;
  cost::FloatingPlatformResult steel;
  {
    const cost::FloatingPlatformSummary s =
        cost::SizeFloatingPlatform(dims, loads, structure_options, &steel);
    if (s.termination != cost::Termination::kConverged) {
      return fail(s.termination, "platform steel (first guess): " + s.message);
    }
  }

  PontoonDrag pontoon_drag;
  pontoon_drag.length_m = pontoon_length;
  pontoon_drag.width_m = g.pontoon_width_m;
  pontoon_drag.drag_coefficient = in.pontoon_drag_coefficient;
  pontoon_drag.tolerance = in.pontoon_drag_tolerance;
  pontoon_drag.rho_kg_m3 = rho;
  Eigen::Vector3d storm_pontoon_damping = Eigen::Vector3d::Zero();
  hydro::SystemMechanics<double> mech;
  cost::CoupledMooringCase storm_case;
  out->converged = false;
  for (out->iterations = 1; out->iterations <= in.max_iterations; ++out->iterations) {
    // 1. Statics at this steel.
    const hydro::MassProperties steel_props = SteelMassProperties(g, steel);
    out->statics = hydro::ComputeFloatingSystemStatics(g, mesh, steel_props, in.flap_mass, env);
    hydro::FlapArray array = in.array;
    hydro::FloatingPlatform platform;
    if (!FloatingMechanicsInputs(g, out->statics, k_moor, &array, &platform, &error)) {
      return fail(cost::Termination::kInvalidInput, error);
    }

    // 2-3. The storm response on the current mooring stiffness, the drift and the mooring loads.
    mech = hydro::FloatingPlatformMechanics<double>(array, platform, env);
    const FloatingSeaResponse<double> sr =
        RespondInSea(grid, mech, storm, omega, in.dynamics, pontoon_drag, weight);
    storm_pontoon_damping << sr.pontoon_damping[0], sr.pontoon_damping[1], sr.pontoon_damping[2];
    if (sr.summary.termination == hydro::DynamicsTermination::kNumericalFailure) {
      return fail(cost::Termination::kNumericalFailure, "storm response: " + sr.summary.message);
    }
    const cost::CoupledMooringCase mc =
        StormMooringCase<double>(omega, storm_density, sr.solutions, drift_forms,
                                 out->statics.mass(0, 0) + database.hydro.added_mass[0](0, 0), n);
    storm_case = mc;
    cost::CoupledMooringResult mooring;
    const cost::MooringSummary ms =
        cost::AnalyseCoupledMooring(moorings, mc, in.mooring, in.catenary, &mooring);
    if (ms.termination != cost::Termination::kConverged) {
      return fail(ms.termination, "coupled mooring: " + ms.message);
    }
    out->mooring = mooring;

    // Storm motions and design hinge loads.
    out->storm_motions.clear();
    for (int a = 0; a < m; ++a) {
      std::vector<Complex> h(nw);
      for (int w = 0; w < nw; ++w) h[w] = ToStd(sr.solutions[w].amplitude[a]);
      double m0 = 0.0, m2 = 0.0;
      Moments(weight, storm_density, omega, h, &m0, &m2);
      ModeMotion mm;
      mm.name = database.hydro.mode_names[DatabaseIndex(a, n)];
      mm.std = std::sqrt(m0);
      mm.mpm = Mpm(m0, m2, duration);
      mm.zero_crossing_period_s = m2 > 0.0 ? 2.0 * kPi * std::sqrt(m0 / m2) : 0.0;
      out->storm_motions.push_back(mm);
    }
    out->hinge_fx_mpm_n = 0.0;
    for (int i = 0; i < n; ++i) {
      for (int comp = 0; comp < 6; ++comp) {
        std::vector<Complex> h(nw);
        for (int w = 0; w < nw; ++w) {
          h[w] = HingeLoadsOf(sr.solutions[w], i, lever)[comp];
        }
        double m0 = 0.0, m2 = 0.0;
        Moments(weight, storm_density, omega, h, &m0, &m2);
        const double mpm = Mpm(m0, m2, duration);
        loads.design[i][comp] = std::polar(mpm, std::arg(h[storm_peak]));
        if (comp == cost::kFx) out->hinge_fx_mpm_n = std::max(out->hinge_fx_mpm_n, mpm);
      }
    }

    // 4. Climate bins on the mooring at rest: fatigue sea states and the AEP.
    platform.mooring_stiffness = rest.stiffness;
    const hydro::SystemMechanics<double> bin_mech =
        hydro::FloatingPlatformMechanics<double>(array, platform, env);
    loads.fatigue.clear();
    double energy_wh = 0.0;
    const auto fatigue_of = [&](const SeaStateBin& bin, const FloatingSeaResponse<double>& br) {
      const int peak = static_cast<int>(std::max_element(br.density.begin(), br.density.end()) -
                                        br.density.begin());
      cost::FloatingFatigueSeaState fs;
      fs.probability = bin.probability;
      for (int i = 0; i < n; ++i) {
        cost::HingeLoads std_loads{};
        for (int comp = 0; comp < 6; ++comp) {
          std::vector<Complex> h(nw);
          for (int w = 0; w < nw; ++w) {
            h[w] = HingeLoadsOf(br.solutions[w], i, lever)[comp];
          }
          double m0 = 0.0, m2 = 0.0;
          Moments(weight, br.density, omega, h, &m0, &m2);
          std_loads[comp] = std::polar(std::sqrt(m0), std::arg(h[peak]));
          if (i == 0 && comp == cost::kFx) {
            fs.zero_crossing_period_s = m2 > 0.0 ? 2.0 * kPi * std::sqrt(m0 / m2) : bin.te_s;
          }
        }
        fs.load_std.push_back(std_loads);
      }
      loads.fatigue.push_back(fs);
    };
    if (!FloatingClimateEnergy<double>(grid, bin_mech, in.climate, in.spectrum, omega, in.dynamics,
                                       pontoon_drag, &energy_wh, &error, fatigue_of)) {
      return fail(cost::Termination::kNumericalFailure, error);
    }
    out->aep_wh = energy_wh;

    // 5. Static loads and the fairleads, then the steel.
    loads.static_loads.assign(n, cost::StaticHingeLoads{});
    for (int i = 0; i < n; ++i) {
      loads.static_loads[i][cost::kFz] =
          rho * grav * flap_volume[i] - out->statics.flaps[i].mass_kg * grav;
    }
    const double pontoon_steel =
        steel.components[static_cast<int>(cost::FloatingComponent::kPontoon)].mass_kg;
    loads.pontoon_line_load_n_m = (rho * g.pontoon_width_m * g.pontoon_height_m * pontoon_length -
                                   pontoon_steel - out->statics.ballast_kg) *
                                  grav / pontoon_length;
    const double k_peak = hydro::WaveNumber(omega[storm_peak], env.depth_m, grav);
    const double head_decay =
        env.IsDeep() ? std::exp(k_peak * -loads.pontoon_pressure_head_m)
                     : std::cosh(k_peak * (env.depth_m - loads.pontoon_pressure_head_m)) /
                           std::cosh(k_peak * env.depth_m);
    loads.wave_pressure_head_m = kStormCrestOverHs * in.storm_hs_m * head_decay;
    loads.fairleads = {};
    for (size_t l = 0; l < mooring.linearisation.lines.size(); ++l) {
      const cost::MooringLineLinearisation& line = mooring.linearisation.lines[l];
      cost::FairleadLoad& f = loads.fairleads[column_of_line[l]];
      const Eigen::Vector3d dir = line.force_n.norm() > 0.0
                                      ? Eigen::Vector3d(line.force_n / line.force_n.norm())
                                      : Eigen::Vector3d::Zero();
      for (int c3 = 0; c3 < 3; ++c3) {
        f.static_n[c3] += line.force_n(c3);
        f.design[c3] += Complex(dir(c3) * mooring.lines[l].tension.dynamic_n, 0.0);
      }
    }
    cost::FloatingPlatformResult sized;
    const cost::FloatingPlatformSummary ss =
        cost::SizeFloatingPlatform(dims, loads, structure_options, &sized);
    if (ss.termination != cost::Termination::kConverged) {
      out->structure = sized;
      return fail(ss.termination, "platform steel: " + ss.message);
    }
    const double mass_change = std::abs(sized.mass_kg - steel.mass_kg) / sized.mass_kg;
    const double k_change =
        (mooring.linearisation.stiffness - k_moor).norm() / mooring.linearisation.stiffness.norm();
    out->structure = sized;
    out->steel_mass_kg = sized.mass_kg;
    // The response above used steel and k_moor; converged when the next pair is the same.
    if (mass_change <= in.tolerance && k_change <= in.tolerance) {
      out->converged = true;
      break;
    }
    steel = sized;
    k_moor = mooring.linearisation.stiffness;
  }
  if (!out->converged) out->iterations = in.max_iterations;
  out->chain_sized = false;
  if (in.chain_target_utilisation > 0.0) {
    const cost::MooringSummary cs = cost::SizeChainForUtilisation(
        spread, in.line, storm_case, in.mooring, in.catenary, in.chain_target_utilisation,
        in.chain_min_diameter_m, in.chain_max_diameter_m, &out->chain);
    if (cs.termination != cost::Termination::kConverged &&
        cs.termination != cost::Termination::kInfeasible) {
      return fail(cs.termination, "chain sizing: " + cs.message);
    }
    out->chain_sized = true;
  }

  // Natural periods of the coupled undamped system with A(omega_n).
  const auto added_mass_at = [&](double w) {
    const double pos = std::clamp((w - omega.front()) / dw, 0.0, static_cast<double>(nw - 1));
    const int k = std::min(static_cast<int>(pos), nw - 2);
    const double t = pos - k;
    Eigen::MatrixXd a(m, m);
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m; ++j)
        a(i, j) = (1.0 - t) * grid[k].added_mass(i, j) + t * grid[k + 1].added_mass(i, j);
    }
    return a;
  };
  hydro::SystemMechanics<double> undamped = mech;
  for (int i = 0; i < n; ++i) undamped.pto_damping[i] = 0.0;
  out->natural_added_mass_followed = true;
  if (!hydro::ComputeNaturalModes(undamped, added_mass_at, omega.front(), &out->natural, &error)) {
    // M_s + A(omega) can be indefinite in a band of the BEM grid (measured at d = 10 m between
    // 4 and 5 s, where the flaps stand 0.5 m from the columns: a gap resonance, or the coarse
    // mesh); then A is taken at the storm's spectral peak for every mode.
    out->natural_added_mass_followed = false;
    out->natural_note =
        "natural periods with A at the storm's peak omega = " + std::to_string(omega[storm_peak]) +
        " rad/s for every mode (following A(omega_n) failed: " + error + ")";
    if (!hydro::ComputeNaturalModes(undamped, added_mass_at(omega[storm_peak]), &out->natural,
                                    &error)) {
      return fail(cost::Termination::kNumericalFailure, "natural periods: " + error);
    }
  }
  out->natural_mode_names.clear();
  // The dominant coordinate by kinetic energy, v_i^2 (M_s + A(omega_n))_ii (shapes mix metres and
  // radians, so the largest entry alone would not say which motion a mode is).
  for (int c = 0; c < out->natural.shapes.cols(); ++c) {
    const Eigen::MatrixXd a = added_mass_at(out->natural.omega_rad_s[c]);
    Eigen::VectorXd energy(m);
    for (int i = 0; i < m; ++i) {
      const double v = out->natural.shapes(i, c);
      energy(i) = v * v * (mech.mass(i, i) + a(i, i));
    }
    Eigen::Index row = 0;
    energy.maxCoeff(&row);
    out->natural_mode_names.push_back(
        database.hydro.mode_names[DatabaseIndex(static_cast<int>(row), n)]);
    // Modal damping ratio from the radiation (and PTO) damping at omega_n, and whether the BEM
    // grid resolves the resonance: a half-power bandwidth 2 zeta omega_n narrower than the grid
    // spacing makes the storm's spectral sums depend on where the grid points fall.
    const double wn = out->natural.omega_rad_s[c];
    const Eigen::VectorXd v = out->natural.shapes.col(c);
    Eigen::MatrixXd inertia(m, m), damping(m, m);
    const double pos = std::clamp((wn - omega.front()) / dw, 0.0, static_cast<double>(nw - 1));
    const int k = std::min(static_cast<int>(pos), nw - 2);
    const double t = pos - k;
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m; ++j) {
        inertia(i, j) = mech.mass(i, j) + a(i, j);
        damping(i, j) =
            (1.0 - t) * grid[k].radiation_damping(i, j) + t * grid[k + 1].radiation_damping(i, j);
      }
    }
    for (int i = 0; i < n; ++i) damping(i, i) += mech.pto_damping[i];
    damping(n + 2, n + 2) += storm_pontoon_damping(0);
    damping(n + 2, n + 4) += storm_pontoon_damping(1);
    damping(n + 4, n + 2) += storm_pontoon_damping(1);
    damping(n + 4, n + 4) += storm_pontoon_damping(2);
    const double zeta = v.dot(damping * v) / (2.0 * wn * v.dot(inertia * v));
    out->natural_damping_ratio.push_back(zeta);
    // Only modes the storm excites (head seas leave sway, roll and yaw still).
    double excited = 0.0;
    for (const ModeMotion& mm : out->storm_motions) {
      if (mm.name == out->natural_mode_names.back()) excited = mm.std;
    }
    const bool inside = wn > omega.front() && wn < omega.back() && excited > kExcitedMotion;
    if (inside && 2.0 * zeta * wn < dw) {
      out->under_resolved_modes.push_back(
          out->natural_mode_names.back() + " at " + std::to_string(2.0 * kPi / wn) +
          " s (damping ratio " + std::to_string(zeta) + ", half-power bandwidth " +
          std::to_string(2.0 * zeta * wn) + " rad/s < grid spacing " + std::to_string(dw) + ")");
    }
  }

  out->notes = {
      "Floating system: N hinge modes and the platform's six in one coupled BEM (the platform's "
      "modes move the flaps' panels too); A and B symmetrised.",
      "Climate bins on the mooring stiffness at rest; the storm on the stiffness at its mean "
      "offset (iterated).",
      "Slow drift by Newman's approximation; surge mass = system mass + the surge added mass at "
      "the lowest BEM frequency (for the zero-frequency one).",
      "Design hinge loads: each component's most probable maximum in the storm, with its phase "
      "at the storm spectrum's peak; fairlead design load = the line's dynamic tension along its "
      "mean direction.",
      "Steel inertia from thin-walled parts; columns square in the BEM, cylinders of equal area "
      "in the structural model.",
  };
  summary.termination =
      out->converged ? cost::Termination::kConverged : cost::Termination::kNoConvergence;
  std::ostringstream msg;
  msg << (out->converged ? "converged" : "not converged") << " after " << out->iterations
      << " iterations: steel " << out->steel_mass_kg / 1e3 << " t, ballast "
      << out->statics.ballast_kg / 1e3 << " t, worst line utilisation "
      << out->mooring.max_utilisation;
  summary.message = msg.str();
  return summary;
}

std::string FloatingBridgeError::BriefReport() const {
  std::ostringstream s;
  s.precision(3);
  s << "d = " << separation_m << " m: AEP " << 100 * aep_relative << " %, design tension "
    << 100 * design_tension_relative << " %, steel " << 100 * steel_mass_relative
    << " % of the direct BEM's bridge; coefficients " << coefficients.BriefReport();
  return s.str();
}

FloatingSystemLoadsSummary MeasureFloatingBridgeError(const FloatingSystemSurrogate& surrogate,
                                                      const FloatingSystemSample& held_out,
                                                      const hydro::FloatingSystemMesh& mesh,
                                                      const hydro::FloatingSystemModel& model,
                                                      const FloatingSystemLoadsInputs& inputs,
                                                      FloatingBridgeError* error,
                                                      double max_coefficient_omega_rad_s) {
  FLAPFARM_CHECK(error != nullptr);
  *error = FloatingBridgeError{};
  error->separation_m = held_out.separation_m;
  error->coefficients =
      MeasureFloatingSurrogateError(surrogate, held_out, max_coefficient_omega_rad_s);
  hydro::FloatingSystemDatabase db;
  surrogate.At(held_out.separation_m, &db);
  FloatingSystemLoads direct, modelled;
  auto usable = [](const FloatingSystemLoadsSummary& s) {
    return s.termination == cost::Termination::kConverged ||
           s.termination == cost::Termination::kNoConvergence;
  };
  const FloatingSystemLoadsSummary sd =
      EvaluateFloatingSystem(mesh, model, held_out.database, inputs, &direct);
  if (!usable(sd)) return sd;
  const FloatingSystemLoadsSummary ss = EvaluateFloatingSystem(mesh, model, db, inputs, &modelled);
  if (!usable(ss)) return ss;
  auto relative = [](double a, double b) { return std::abs(a / b - 1.0); };
  error->aep_relative = relative(modelled.aep_wh, direct.aep_wh);
  error->design_tension_relative =
      relative(modelled.mooring.design_tension_n, direct.mooring.design_tension_n);
  error->steel_mass_relative = relative(modelled.steel_mass_kg, direct.steel_mass_kg);
  return ss;
}

}  // namespace flapfarm::opt
