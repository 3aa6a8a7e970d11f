#ifndef FLAPFARM_OPT_FLOATING_SYSTEM_LOADS_H_
#define FLAPFARM_OPT_FLOATING_SYSTEM_LOADS_H_

// The response-to-loads bridge of the moored floating dual-flap system (issue 12, items 2, 3 and
// 5): from the coupled BEM database of the platform and its N flaps (hydro/database/
// floating_system.h) to the statics, the coupled response in irregular seas, the mooring loads and
// the floating platform's steel mass. One library function, so the platform_mooring study and
// (later, with Jets) the optimiser evaluate the same model.
//
// Derivatives (issue 12, in progress). On the scalar type so far: the coefficients of a database
// and their d-derivative (FloatingSystemGrid, from opt/floating_surrogate.h), the mechanics
// (hydro::FloatingPlatformMechanics), the sea-state response with both drag fixed points (exact by
// the implicit-function theorem) and the climate energy (opt/floating_sea_response.h), and the
// storm's drift coefficients (SurgeDriftCoefficient on the drift form, its d-derivative by
// DriftQuadraticFormRate) and the worst line's design tension (DesignTension, the chain rule
// through cost's tension gradient): their Jet gradients in d and per-flap PTO damping and
// stiffness match central differences (validation test FloatingSurrogate.JetGradientsOfEnergy
// DriftAndDesignTensionMatchCentralDifferences) with the statics, the steel and the mooring
// stiffness of the response held. Not yet
// differentiated, so the bridge's total derivative is not available: the statics' dependence on d
// (mesh hydrostatics, ballast; FloatingPlatform's hinge positions and the pontoon's length), the
// steel fixed point (cost::SizeFloatingPlatform has a mass gradient, not one per component as
// SteelMassProperties needs), the mooring at the mean offset (cost::AnalyseCoupledMooring's
// design-tension gradient takes its mean state by central differences) and the heading (the
// floating database holds heading 0 only). Measured at d = 45 m on the coarse validation setting:
// the held-statics dAEP/db_pto,front is 0.2 % from the bridge's total (central differences with
// the fixed points converged to 1e-12), dAEP/dd 13 % (12.39 against 10.98 MWh per m).
// The optimiser (opt/floating_design_problem.h) therefore models the d-only stages (statics,
// ballast, mooring stiffness at rest and at the storm's mean offset, steel) as natural cubic
// splines in d over the surrogate's knots, each knot this bridge at a reference PTO; its
// gradients are exact for that model, its held-out error against this bridge is measured there.
//
// What EvaluateFloatingSystem does, for one design (one separation, one PTO):
//   1. statics (hydro/bem/floating_statics.h): ballast so that weight = buoyancy, the (6 + N)^2
//      hydrostatic + gravity restoring with the flaps, GM in roll and pitch; an unstable or
//      overweight design throws InputError there (key floating_platform);
//   2. the system model (hydro/dynamics/system_model.h, floating_platform.h) over the N hinge and
//      6 platform modes, the mooring's 6x6 stiffness inside it, in the design storm (irregular, the
//      stochastic drag linearisation of the flaps);
//   3. the mean drift force from the BEM's far field (hydro/bem/mean_drift.h) with the coupled
//      motions, the mean offset, the mooring linearised there (cost/mooring_stiffness.h), the
//      slow-drift surge by Newman's approximation and the line tensions mean + WF + LF
//      (cost/line_tension.h, cost/slow_drift.h); steps 2-3 iterate until the mooring stiffness
//      used in the response is the one at the mean offset it produces;
//   4. the site's climate bins (irregular) for the hinge loads' fatigue and the AEP;
//   5. the steel of pontoon, columns and bracing (cost/floating_platform.h) under the storm's hinge
//      and fairlead loads and the bins' fatigue; the steel's mass and centre of gravity go back to
//      step 1 (the ballast follows), iterated to a fixed point of the steel mass.
//
// Stated simplifications (also in FloatingSystemLoads::notes): the bins use the mooring stiffness
// at rest (their mean drift is small); the surge mass of the slow drift uses the added mass at
// the lowest BEM frequency for the zero-frequency one; the design hinge loads are each
// component's most probable maximum in the storm with its phase at the storm's spectral peak;
// the steel's inertia is that of thin-walled parts (pontoon box, four cylinders, braces as point
// masses); the columns are square in the BEM and cylinders of the same section area in the
// structural model.
//
// Thread safety: pure; two threads may evaluate at once with their own outputs. Ownership: the
// result copies everything except FloatingSystemLoads::statics.bodies, which borrow `mesh`.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "cost/catenary.h"
#include "cost/floating_platform.h"
#include "cost/line_tension.h"
#include "cost/mooring_system.h"
#include "hydro/bem/floating_statics.h"
#include "hydro/bem/mean_drift.h"
#include "hydro/database/floating_system.h"
#include "hydro/dynamics/dynamics_options.h"
#include "hydro/dynamics/flap_array.h"
#include "hydro/dynamics/floating_platform.h"
#include "hydro/dynamics/hydro_coefficients.h"
#include "hydro/dynamics/natural_periods.h"
#include "hydro/mesh/floating_platform.h"
#include "hydro/waves/environment.h"
#include "hydro/waves/spectrum.h"
#include "opt/floating_sea_response.h"
#include "opt/floating_surrogate.h"

namespace flapfarm::opt {

struct FloatingSystemLoadsInputs {
  hydro::FloatingPlatformGeometry geometry;  // separation_m and flap_count of this design
  hydro::FlapGeometry flap_geometry;
  // Flap properties and PTO per flap. Each flap's restoring is replaced by the statics' hinge
  // diagonal (the same hydrostatics, computed once with the platform).
  hydro::FlapArray array;
  // One flap's mass properties with its hinge at x = 0 (z as in the system).
  hydro::MassProperties flap_mass;
  hydro::Environment environment;
  hydro::SpectrumOptions spectrum;
  hydro::DynamicsOptions dynamics;
  std::vector<SeaStateBin> climate;  // fatigue and AEP; bins of zero probability are skipped
  double storm_hs_m = 0.0;           // [m] design storm
  double storm_te_s = 0.0;           // [s]
  // The spread's layout: its fairlead_x_m / fairlead_y_m must be empty; the fairleads are placed
  // on the four columns' axes (column j of cost::FairleadLoad) at fairlead_depth_m.
  cost::MooringSpreadOptions spread;
  cost::MooringLineProperties line;
  // Storm duration, partial factors, strength fraction, and the surge drag area Cd A
  // (load.current_drag_area_m2) that damps the slow drift: a stated, sourced number is needed (0
  // is an undamped resonance and is refused).
  cost::CoupledMooringOptions mooring;
  cost::CatenaryOptions catenary;
  cost::FloatingPlatformOptions structure;  // steel, S-N curve, sizing assumptions
  // Quadratic drag coefficient of the pontoon moving vertically (heave and pitch), linearised
  // stochastically per sea state: without it the platform's heave has only its radiation damping
  // (~0.25 % of critical for the default geometry) and an unresolved resonance. 0: none.
  double pontoon_drag_coefficient = 0.0;
  // The pontoon drag's fixed point ends at this relative change of its damping (PontoonDrag::
  // tolerance); the optimiser's finite-difference checks want it far tighter.
  double pontoon_drag_tolerance = 1e-4;
  // > 0: also the smallest R3 studless chain whose worst line meets this utilisation in the
  // storm, the platform's motion held (cost::SizeChainForUtilisation), between the diameters
  // below. 0: no sizing.
  double chain_target_utilisation = 0.0;
  double chain_min_diameter_m = 0.04;  // [m]
  double chain_max_diameter_m = 0.20;  // [m]
  int max_iterations = 12;             // of the steel-mass and mooring fixed points together
  double tolerance = 1e-3;             // [-] relative change of steel mass and K that ends it
};

// One mode's motion in the design storm.
struct ModeMotion {
  std::string name;  // "surge" .. "yaw", "<flap>__hinge_pitch"
  double std = 0.0;  // [m or rad] standard deviation
  double mpm = 0.0;  // [m or rad] Rayleigh most probable maximum over the storm
  double zero_crossing_period_s = 0.0;
};

struct FloatingSystemLoads {
  hydro::FloatingSystemStatics statics;  // at the final steel mass (borrows the mesh's bodies)
  hydro::NaturalModes natural;           // of the coupled undamped system
  std::vector<std::string> natural_mode_names;  // the dominant coordinate of each natural mode
  // True when each mode's A is at its own natural frequency; false (and natural_note says why)
  // when that iteration failed and A is at the storm's spectral peak for every mode.
  bool natural_added_mass_followed = true;
  std::string natural_note;
  // Per natural mode: v^T (B(omega_n) + B_pto + B_pontoon) v / (2 omega_n v^T (M_s + A) v):
  // radiation, PTO, and the pontoon's linearised drag in the storm.
  std::vector<double> natural_damping_ratio;
  // Modes inside the BEM grid whose resonance is narrower than its spacing (described in words):
  // the spectral sums then depend on the grid; refine loads.frequencies.
  std::vector<std::string> under_resolved_modes;
  std::vector<ModeMotion> storm_motions;      // system order: hinges, then surge .. yaw
  double storm_drift_covered_fraction = 0.0;  // of the storm spectrum's m0 on the BEM grid
  cost::CoupledMooringResult mooring;         // storm: mean offset, tensions, utilisation
  cost::FloatingPlatformResult structure;     // steel of pontoon, columns, bracing
  bool chain_sized = false;                   // chain_target_utilisation > 0 and the sizing ran
  cost::ChainSizing chain;                    // then: the sized chain and its analysis
  double steel_mass_kg = 0.0;                 // [kg] = structure.mass_kg
  double aep_wh = 0.0;          // [Wh] over the climate bins (no rated power, no availability)
  double hinge_fx_mpm_n = 0.0;  // [N] largest flap's horizontal hinge force MPM in the storm
  int iterations = 0;
  bool converged = false;
  std::vector<std::string> notes;  // assumptions, for reports
};

struct FloatingSystemLoadsSummary {
  cost::Termination termination = cost::Termination::kNotRun;
  std::string message = "EvaluateFloatingSystem was not called.";
  std::string BriefReport() const;
};

// The coefficients of the system model (hinge modes first, then the platform's six, as
// system_model.h) at frequency index w and heading index h of `database` (whose order is the
// platform's six modes, then the hinges). A and B are symmetrised (the BEM's are symmetric to
// discretisation level); the flap force rows come from database.bodies.
hydro::HydroCoefficients FloatingCoefficientsAt(const hydro::FloatingSystemModel& model,
                                                const hydro::FloatingSystemDatabase& database,
                                                int w, int h);

// The same map for the rows that depend on the transform only: the flap force rows with
// `transform` in place of model.transform (e.g. its d-derivative, FloatingTransformRate), the
// other fields as FloatingCoefficientsAt.
hydro::HydroCoefficients FloatingCoefficientsAt(const hydro::FloatingSystemModel& model,
                                                const Eigen::MatrixXd& transform,
                                                const hydro::FloatingSystemDatabase& database,
                                                int w, int h);

// d(model.transform)/d(separation): the hinge modes' translation e_y x (origin - hinge) moves with
// the hinges (FloatingPlatformGeometry::HingeX, linear in d); the platform's columns are constant.
Eigen::MatrixXd FloatingTransformRate(const hydro::FloatingSystemModel& model);

// The system model's coefficients on the database's grid at heading 0, as T. lift(v, dv) makes a
// T of a value and its derivative in the separation (double: v). `d_database` (nullable): the
// database's d-derivative (FloatingSystemSurrogate::At); the flap force rows then also carry the
// transform's own rate (FloatingTransformRate), since bodies' rows * transform^T moves with both.
template <typename T, typename Lift>
std::vector<hydro::SystemCoefficients<T>> FloatingSystemGrid(
    const hydro::FloatingSystemModel& model, const hydro::FloatingSystemDatabase& database,
    const hydro::FloatingSystemDatabase* d_database, const Lift& lift) {
  std::vector<hydro::SystemCoefficients<T>> grid;
  const Eigen::MatrixXd rate =
      d_database != nullptr ? FloatingTransformRate(model) : Eigen::MatrixXd();
  auto matrix = [&](const Eigen::MatrixXd& v, const Eigen::MatrixXd& dv) {
    hydro::DenseMatrix<T> out(static_cast<int>(v.rows()), static_cast<int>(v.cols()));
    for (int i = 0; i < out.rows; ++i)
      for (int j = 0; j < out.cols; ++j) out(i, j) = lift(v(i, j), dv.size() ? dv(i, j) : 0.0);
    return out;
  };
  auto vector = [&](const Eigen::VectorXcd& v, const Eigen::VectorXcd& dv) {
    std::vector<hydro::Complex<T>> out(v.size());
    for (int i = 0; i < v.size(); ++i) {
      const std::complex<double> d = dv.size() ? dv(i) : std::complex<double>(0.0);
      out[i] = {lift(v(i).real(), d.real()), lift(v(i).imag(), d.imag())};
    }
    return out;
  };
  for (int w = 0; w < static_cast<int>(database.hydro.omegas.size()); ++w) {
    const hydro::HydroCoefficients c = FloatingCoefficientsAt(model, database, w, 0);
    hydro::HydroCoefficients dc;
    if (d_database != nullptr) {
      dc = FloatingCoefficientsAt(model, *d_database, w, 0);
      const hydro::HydroCoefficients moved = FloatingCoefficientsAt(model, rate, database, w, 0);
      dc.added_mass_force += moved.added_mass_force;
      dc.radiation_damping_force += moved.radiation_damping_force;
      dc.excitation_force += moved.excitation_force;
    }
    hydro::SystemCoefficients<T> s;
    s.omega = c.omega;
    s.added_mass = matrix(c.added_mass, dc.added_mass);
    s.radiation_damping = matrix(c.radiation_damping, dc.radiation_damping);
    s.excitation = vector(c.excitation, dc.excitation);
    s.added_mass_force = matrix(c.added_mass_force, dc.added_mass_force);
    s.radiation_damping_force = matrix(c.radiation_damping_force, dc.radiation_damping_force);
    s.excitation_force = vector(c.excitation_force, dc.excitation_force);
    grid.push_back(std::move(s));
  }
  return grid;
}

// d/dd of the drift form (hydro/bem/mean_drift.h) at heading index h, from the Kochin functions
// and their d-derivative `d_kochin` (FloatingSystemSurrogate::At). The form is a polynomial of
// degree 2 in the Kochin functions, so the central difference over kochin +- s d_kochin is its
// derivative exactly up to rounding, for any s (s = |G| / |dG|, the rounding's best).
hydro::DriftQuadraticForm DriftQuadraticFormRate(const hydro::KochinFunctions& kochin,
                                                 const hydro::KochinFunctions& d_kochin, int h,
                                                 const hydro::Environment& environment);

// A complex matrix and its d-derivative (empty: 0) as T through lift(v, dv), as FloatingSystemGrid.
template <typename T, typename Lift>
hydro::DenseMatrix<hydro::Complex<T>> LiftComplexMatrix(const Eigen::MatrixXcd& v,
                                                        const Eigen::MatrixXcd& dv,
                                                        const Lift& lift) {
  hydro::DenseMatrix<hydro::Complex<T>> out(static_cast<int>(v.rows()), static_cast<int>(v.cols()));
  for (int i = 0; i < out.rows; ++i) {
    for (int j = 0; j < out.cols; ++j) {
      const std::complex<double> d = dv.size() ? dv(i, j) : std::complex<double>(0.0);
      out(i, j) = {lift(v(i, j).real(), d.real()), lift(v(i, j).imag(), d.imag())};
    }
  }
  return out;
}

// The surge drift coefficient D_x [N/m^2] of a system-order solution (hinges first, as the system
// model) on the drift form `qx` (database order: platform first): the bridge's storm drift.
template <typename T>
T SurgeDriftCoefficient(const hydro::DenseMatrix<hydro::Complex<T>>& qx,
                        const hydro::SystemSolution<T>& s, int flap_count) {
  const int m = flap_count + 6;
  std::vector<hydro::Complex<T>> xi(m);
  for (int a = 0; a < m; ++a) xi[a < flap_count ? 6 + a : a - flap_count] = s.amplitude[a];
  return hydro::DriftQuadraticValue(qx, xi);
}

// The drift forms (qx, database order) of every frequency of `database` at heading index h, as T;
// with `d_database` (nullable) their d-derivative (DriftQuadraticFormRate).
template <typename T, typename Lift>
std::vector<hydro::DenseMatrix<hydro::Complex<T>>> SurgeDriftForms(
    const hydro::FloatingSystemDatabase& database, const hydro::FloatingSystemDatabase* d_database,
    int h, const hydro::Environment& environment, const Lift& lift) {
  std::vector<hydro::DenseMatrix<hydro::Complex<T>>> forms;
  for (size_t w = 0; w < database.kochin.size(); ++w) {
    const Eigen::MatrixXcd q = hydro::MeanDriftQuadraticForm(database.kochin[w], h, environment).qx;
    const Eigen::MatrixXcd dq =
        d_database != nullptr
            ? DriftQuadraticFormRate(database.kochin[w], d_database->kochin[w], h, environment).qx
            : Eigen::MatrixXcd();
    forms.push_back(LiftComplexMatrix<T>(q, dq, lift));
  }
  return forms;
}

// The design storm's load case of the mooring (cost/line_tension.h) from the storm response
// `solutions` (system order) on `density`, heading 0: the platform's RAOs, the surge drift
// coefficients on `forms` (SurgeDriftForms) and the surge mass, at their values; *drift
// (optional) gets the drift coefficients as T.
template <typename T>
cost::CoupledMooringCase StormMooringCase(
    const std::vector<double>& omega, const std::vector<double>& density,
    const std::vector<hydro::SystemSolution<T>>& solutions,
    const std::vector<hydro::DenseMatrix<hydro::Complex<T>>>& forms, const T& surge_mass_kg,
    int flap_count, std::vector<T>* drift = nullptr) {
  cost::CoupledMooringCase mc;
  mc.omega_rad_s = omega;
  mc.wave_spectrum_m2_s_per_rad = density;
  mc.heading_rad = 0.0;
  mc.surge_mass_kg = hydro::ValueOf(surge_mass_kg);
  if (drift != nullptr) drift->clear();
  for (size_t w = 0; w < omega.size(); ++w) {
    const T d = SurgeDriftCoefficient(forms[w], solutions[w], flap_count);
    if (drift != nullptr) drift->push_back(d);
    mc.drift_coefficient_n_per_m2.push_back(hydro::ValueOf(d));
    std::array<double, 6> re{}, im{};
    for (int k = 0; k < 6; ++k) {
      re[k] = hydro::ValueOf(solutions[w].amplitude[flap_count + k].re);
      im[k] = hydro::ValueOf(solutions[w].amplitude[flap_count + k].im);
    }
    mc.rao_re.push_back(re);
    mc.rao_im.push_back(im);
  }
  return mc;
}

// The worst line's design tension [N] as a Jet T (ceres::Jet: value .a, derivative .v): the value
// of `mooring` (cost::AnalyseCoupledMooring on the load case at the values of `solutions`, `drift`
// and the surge mass) and its derivative by the chain rule through mooring.gradient (the design
// tension's gradient with respect to the RAOs, the drift coefficients and the surge mass; the
// spectrum and the drag area do not move with a design). The gradient's own mean-state part is
// cost's (central differences of the equilibrium, cost/line_tension.h).
template <typename T>
T DesignTension(const cost::CoupledMooringResult& mooring,
                const std::vector<hydro::SystemSolution<T>>& solutions, const std::vector<T>& drift,
                const T& surge_mass_kg, int flap_count) {
  const cost::CoupledMooringGradient& g = mooring.gradient;
  T t(mooring.design_tension_n);
  t.v = g.surge_mass_kg * surge_mass_kg.v;
  for (size_t w = 0; w < solutions.size(); ++w) {
    t.v += g.drift_coefficient[w] * drift[w].v;
    for (int k = 0; k < 6; ++k) {
      t.v += g.rao_re[w][k] * solutions[w].amplitude[flap_count + k].re.v +
             g.rao_im[w][k] * solutions[w].amplitude[flap_count + k].im.v;
    }
  }
  return t;
}

// The spread of `spread` with one fairlead per line on the column of its quadrant (at the
// columns' axes, spread.fairlead_depth_m below the surface); *column_of_line: the column of each
// line (cost::FairleadLoad's order). Throws InputError for an azimuth along an axis.
cost::MooringSpreadOptions ColumnFairleads(const hydro::FloatingPlatformGeometry& geometry,
                                           const cost::MooringSpreadOptions& spread,
                                           std::vector<int>* column_of_line);

// The mechanics' inputs of the system at `statics` (floating_statics.h): the flaps' restoring
// replaced by the statics' hinge diagonal, the platform's mass properties, hinge positions and
// restoring blocks, and `mooring_stiffness` (6 x 6). Returns false with *error when the platform
// is inconsistent with the array (FloatingPlatform::IsValid).
bool FloatingMechanicsInputs(const hydro::FloatingPlatformGeometry& geometry,
                             const hydro::FloatingSystemStatics& statics,
                             const Eigen::MatrixXd& mooring_stiffness, hydro::FlapArray* array,
                             hydro::FloatingPlatform* platform, std::string* error);

// The whole bridge (see the file comment). `database` must hold the heading 0 (the design
// heading, waves along +x) at index 0 and a uniform omega grid of >= 3 frequencies (the slow
// drift's double integral). Throws InputError for input a user wrote (unstable or overweight
// platform, fairleads given by hand, no surge drag, a grid that is not uniform); numerical
// failures (response, mooring, sizing) return their termination and message, *loads then holds
// the iterate reached.
FloatingSystemLoadsSummary EvaluateFloatingSystem(const hydro::FloatingSystemMesh& mesh,
                                                  const hydro::FloatingSystemModel& model,
                                                  const hydro::FloatingSystemDatabase& database,
                                                  const FloatingSystemLoadsInputs& inputs,
                                                  FloatingSystemLoads* loads);

// The floating surrogate's error where a study reads it: the bridge on the surrogate's database at
// a held-out separation against the bridge on the direct BEM there (DESIGN.md: the surrogate's
// held-out error is reported with every study), with the coefficients' errors.
struct FloatingBridgeError {
  double separation_m = 0.0;             // [m]
  double aep_relative = 0.0;             // |surrogate / BEM - 1| of FloatingSystemLoads::aep_wh
  double design_tension_relative = 0.0;  // of the worst line's design tension in the storm
  double steel_mass_relative = 0.0;      // of the floating platform's steel mass
  FloatingSurrogateError coefficients;   // MeasureFloatingSurrogateError up to max_omega
  std::string BriefReport() const;
};

// `mesh` and `model` are the system at held_out.separation_m (inputs.geometry's), `inputs` the
// bridge's; the coefficients are compared up to max_coefficient_omega_rad_s. Returns the first
// evaluation's summary that is neither converged nor kNoConvergence (*error then incomplete), else
// the surrogate evaluation's; throws as EvaluateFloatingSystem and FloatingSystemSurrogate::At.
FloatingSystemLoadsSummary MeasureFloatingBridgeError(
    const FloatingSystemSurrogate& surrogate, const FloatingSystemSample& held_out,
    const hydro::FloatingSystemMesh& mesh, const hydro::FloatingSystemModel& model,
    const FloatingSystemLoadsInputs& inputs, FloatingBridgeError* error,
    double max_coefficient_omega_rad_s = kAllFrequencies);

}  // namespace flapfarm::opt

#endif  // FLAPFARM_OPT_FLOATING_SYSTEM_LOADS_H_
