#include "opt/floating_design_problem.h"

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "base/check.h"
#include "base/error.h"
#include "cost/mooring_stiffness.h"
#include "hydro/dynamics/floating_platform.h"
#include "hydro/mesh/floating_platform.h"
#include "opt/floating_sea_response.h"
#include "opt/jet_traits.h"

namespace flapfarm::opt {

struct FloatingDesignProblem::Outputs {
  // aep [Wh], steel [kg], design tension [N], utilisation [-]
  double value[4] = {0.0, 0.0, 0.0, 0.0};
  Eigen::MatrixXd gradient;  // 4 x variables, physical units; empty without derivatives
  double extreme_offset_m = 0.0;
};

namespace {

// A value and its d-derivative as J: the derivative part is dv times d's own.
template <typename J>
J Lift(double v, double dv, const J& d) {
  if constexpr (hydro::ScalarTraits<J>::kHasDerivatives) {
    J r(v);
    r.v = dv * d.v;
    return r;
  } else {
    (void)dv;
    (void)d;
    return v;
  }
}

// sum_s w_s y_s with its d-derivative.
template <typename J, typename Get>
J Spline(const std::vector<double>& w, const std::vector<double>& dw, const J& d, const Get& get) {
  double v = 0.0, dv = 0.0;
  for (size_t s = 0; s < w.size(); ++s) {
    const double y = get(static_cast<int>(s));
    v += w[s] * y;
    dv += dw[s] * y;
  }
  return Lift<J>(v, dv, d);
}

// The mechanics at d: every d-dependent field (mass, restoring with the mooring, the mooring's
// own block, the external damping, the flaps' cg in platform axes) splined over the knots, the
// rest as the first knot's (the same at every knot: the flaps' own properties).
template <typename J>
hydro::SystemMechanics<J> SplineMechanics(const std::vector<hydro::SystemMechanics<double>>& k,
                                          const std::vector<double>& w,
                                          const std::vector<double>& dw, const J& d) {
  const hydro::SystemMechanics<double>& k0 = k.front();
  hydro::SystemMechanics<J> o;
  o.flap_count = k0.flap_count;
  o.platform_mode_count = k0.platform_mode_count;
  o.fixed = k0.fixed;
  o.drag_torque_coefficient = k0.drag_torque_coefficient;
  o.drag_force_coefficient = k0.drag_force_coefficient;
  o.flap_mass_kg = k0.flap_mass_kg;
  o.cg_dx_m = k0.cg_dx_m;
  o.cg_dz_m = k0.cg_dz_m;
  o.cg_z_m = k0.cg_z_m;
  auto matrix = [&](auto field) {
    const hydro::DenseMatrix<double>& m0 = k0.*field;
    hydro::DenseMatrix<J> out(m0.rows, m0.cols);
    for (int i = 0; i < m0.rows; ++i) {
      for (int j = 0; j < m0.cols; ++j) {
        out(i, j) = Spline<J>(w, dw, d, [&](int s) { return (k[s].*field)(i, j); });
      }
    }
    return out;
  };
  o.mass = matrix(&hydro::SystemMechanics<double>::mass);
  o.stiffness = matrix(&hydro::SystemMechanics<double>::stiffness);
  if (!k0.damping.Empty()) o.damping = matrix(&hydro::SystemMechanics<double>::damping);
  o.mooring_stiffness = matrix(&hydro::SystemMechanics<double>::mooring_stiffness);
  o.cg_x_m.resize(k0.cg_x_m.size());
  for (size_t i = 0; i < k0.cg_x_m.size(); ++i) {
    o.cg_x_m[i] = Spline<J>(w, dw, d, [&](int s) { return k[s].cg_x_m[i]; });
  }
  o.pto_damping.assign(o.flap_count, J(0.0));
  o.pto_stiffness.assign(o.flap_count, J(0.0));
  return o;
}

cost::MooringSystem MooringsAt(const FloatingSystemLoadsInputs& in, double separation_m) {
  hydro::FloatingPlatformGeometry g = in.geometry;
  g.separation_m = separation_m;
  std::vector<int> column_of_line;
  return cost::BuildMooringSpread(ColumnFairleads(g, in.spread, &column_of_line), in.line);
}

InputError DesignError(const std::string& message) {
  return InputError("", 0, "floating_design", message);
}

}  // namespace

bool FloatingDesignSpace::IsValid(std::string* error) const {
  std::ostringstream s;
  if (!(min_separation_m > 0.0 && max_separation_m > min_separation_m)) {
    s << "separation bounds must satisfy 0 < min < max, got [" << min_separation_m << ", "
      << max_separation_m << "] m";
  } else if (!(min_pto_damping_n_m_s_rad >= 0.0 &&
               max_pto_damping_n_m_s_rad > min_pto_damping_n_m_s_rad)) {
    s << "PTO damping bounds must satisfy 0 <= min < max, got [" << min_pto_damping_n_m_s_rad
      << ", " << max_pto_damping_n_m_s_rad << "] N m s/rad";
  } else if (!(max_pto_stiffness_n_m_rad >= min_pto_stiffness_n_m_rad)) {
    s << "PTO stiffness bounds must satisfy min <= max (equal: the stiffness is fixed), got ["
      << min_pto_stiffness_n_m_rad << ", " << max_pto_stiffness_n_m_rad << "] N m/rad";
  } else {
    return true;
  }
  *error = s.str();
  return false;
}

std::string KnotModelError::BriefReport() const {
  std::ostringstream s;
  s.precision(3);
  s << "d = " << separation_m << " m: AEP " << 100 * aep_relative << " %, steel "
    << 100 * steel_mass_relative << " %, design tension " << 100 * design_tension_relative
    << " % of the direct bridge";
  return s.str();
}

FloatingDesignProblem::FloatingDesignProblem(const FloatingSystemSurrogate& surrogate,
                                             const FloatingSystemLoadsInputs& inputs,
                                             const FloatingDesignSpace& space,
                                             const hydro::RatedPowerOptions& rated_power)
    : surrogate_(surrogate), inputs_(inputs), space_(space), rated_(rated_power) {
  std::string error;
  if (!space.IsValid(&error)) throw DesignError(error);
  if (!rated_power.IsValid(&error)) throw InputError("", 0, "rated_power", error);
  n_ = inputs.geometry.flap_count;
  if (n_ < 1 || n_ > kMaxFloatingDesignFlaps || surrogate.FlapCount() != n_ ||
      inputs.array.FlapCount() != n_) {
    throw DesignError("the floating design problem takes 1 to " +
                      std::to_string(kMaxFloatingDesignFlaps) +
                      " flaps, the same in the surrogate, the geometry and the array; got " +
                      std::to_string(n_) + ", " + std::to_string(surrogate.FlapCount()) + ", " +
                      std::to_string(inputs.array.FlapCount()));
  }
  if (space.min_separation_m < surrogate.MinSeparation() ||
      space.max_separation_m > surrogate.MaxSeparation()) {
    std::ostringstream s;
    s << "the separation range [" << space.min_separation_m << ", " << space.max_separation_m
      << "] m leaves the floating surrogate's [" << surrogate.MinSeparation() << ", "
      << surrogate.MaxSeparation() << "] m: the optimiser refuses to leave the range it was "
      << "built for";
    throw DesignError(s.str());
  }
  const std::vector<double>& knots = surrogate.Separations();
  basis_ = NaturalSplineBasis(knots);
  for (size_t s = 0; s < knots.size(); ++s) {
    FloatingSystemLoadsInputs in = inputs_;
    in.geometry.separation_m = knots[s];
    hydro::FloatingSystemMesh mesh = hydro::MakeFloatingSystem(in.geometry, in.flap_geometry);
    hydro::FloatingSystemModel model = hydro::BuildFloatingSystemModel(mesh);
    hydro::FloatingSystemDatabase db;
    surrogate.At(knots[s], &db);
    FloatingSystemLoads loads;
    const FloatingSystemLoadsSummary summary = EvaluateFloatingSystem(mesh, model, db, in, &loads);
    if (summary.termination != cost::Termination::kConverged) {
      throw DesignError("the bridge at the knot d = " + std::to_string(knots[s]) +
                        " m did not converge: " + summary.BriefReport());
    }
    cost::MooringLinearisation rest;
    const cost::MooringSummary rs =
        cost::LineariseMooring(MooringsAt(in, knots[s]), cost::Vector6d::Zero(),
                               Eigen::Vector3d::Zero(), in.catenary, &rest);
    if (rs.termination != cost::Termination::kConverged) {
      throw DesignError("the mooring at rest at d = " + std::to_string(knots[s]) +
                        " m: " + rs.message);
    }
    for (int storm = 0; storm < 2; ++storm) {
      hydro::FlapArray array = in.array;
      hydro::FloatingPlatform platform;
      if (!FloatingMechanicsInputs(in.geometry, loads.statics,
                                   storm ? loads.mooring.linearisation.stiffness : rest.stiffness,
                                   &array, &platform, &error)) {
        throw DesignError(error);
      }
      (storm ? storm_mech_ : rest_mech_)
          .push_back(hydro::FloatingPlatformMechanics<double>(array, platform, in.environment));
    }
    surge_mass_kg_.push_back(loads.statics.mass(0, 0));
    steel_kg_.push_back(loads.steel_mass_kg);
    loads.statics.bodies.clear();  // they borrow `mesh`, which ends here
    knot_loads_.push_back(std::move(loads));
    if (s == 0) {
      mesh0_ = std::move(mesh);
      model0_ = hydro::BuildFloatingSystemModel(mesh0_);
    }
  }
  transform_rate_ = FloatingTransformRate(model0_);
}

std::vector<std::string> FloatingDesignProblem::ObjectiveNames() const {
  return {"-AEP [MWh/year]", "steel mass [t]", "mooring design tension [kN]"};
}

void FloatingDesignProblem::Bounds(Eigen::VectorXd* u_lower, Eigen::VectorXd* u_upper,
                                   Eigen::VectorXd* g_lower, Eigen::VectorXd* g_upper) const {
  *u_lower = Eigen::VectorXd::Zero(VariableCount());
  *u_upper = Eigen::VectorXd::Ones(VariableCount());
  // Equal stiffness bounds: those variables are fixed at 0.
  if (space_.max_pto_stiffness_n_m_rad == space_.min_pto_stiffness_n_m_rad) {
    u_upper->tail(n_).setZero();
  }
  *g_lower = Eigen::VectorXd::Zero(1);
  *g_upper = Eigen::VectorXd::Constant(1, std::numeric_limits<double>::infinity());
}

FloatingDesign FloatingDesignProblem::Physical(const Eigen::VectorXd& u) const {
  FLAPFARM_CHECK(u.size() == VariableCount());
  FloatingDesign d;
  d.separation_m =
      space_.min_separation_m + u(0) * (space_.max_separation_m - space_.min_separation_m);
  for (int i = 0; i < n_; ++i) {
    d.pto_damping_n_m_s_rad.push_back(
        space_.min_pto_damping_n_m_s_rad +
        u(1 + i) * (space_.max_pto_damping_n_m_s_rad - space_.min_pto_damping_n_m_s_rad));
  }
  for (int i = 0; i < n_; ++i) {
    d.pto_stiffness_n_m_rad.push_back(
        space_.min_pto_stiffness_n_m_rad +
        u(1 + n_ + i) * (space_.max_pto_stiffness_n_m_rad - space_.min_pto_stiffness_n_m_rad));
  }
  return d;
}

Eigen::VectorXd FloatingDesignProblem::Normalised(const FloatingDesign& design) const {
  FLAPFARM_CHECK(static_cast<int>(design.pto_damping_n_m_s_rad.size()) == n_ &&
                 static_cast<int>(design.pto_stiffness_n_m_rad.size()) == n_);
  Eigen::VectorXd u(VariableCount());
  u(0) = (design.separation_m - space_.min_separation_m) /
         (space_.max_separation_m - space_.min_separation_m);
  for (int i = 0; i < n_; ++i) {
    u(1 + i) = (design.pto_damping_n_m_s_rad[i] - space_.min_pto_damping_n_m_s_rad) /
               (space_.max_pto_damping_n_m_s_rad - space_.min_pto_damping_n_m_s_rad);
    const double k_span = space_.max_pto_stiffness_n_m_rad - space_.min_pto_stiffness_n_m_rad;
    u(1 + n_ + i) =
        k_span > 0.0 ? (design.pto_stiffness_n_m_rad[i] - space_.min_pto_stiffness_n_m_rad) / k_span
                     : 0.0;
  }
  return u;
}

template <typename J>
bool FloatingDesignProblem::EvaluateJets(const Eigen::VectorXd& x, bool capped, Outputs* out,
                                         std::string* error) const {
  constexpr bool kJets = hydro::ScalarTraits<J>::kHasDerivatives;
  const int nv = VariableCount();
  std::vector<J> xj(nv);
  for (int k = 0; k < nv; ++k) {
    xj[k] = J(x(k));
    if constexpr (kJets) xj[k].v[k] = 1.0;
  }
  const J& d = xj[0];
  const double dv = x(0);
  const FloatingSystemLoadsInputs& in = inputs_;
  const hydro::Environment& env = in.environment;

  hydro::FloatingSystemDatabase db, d_db;
  surrogate_.At(dv, &db, &d_db);
  hydro::FloatingSystemModel model = model0_;
  model.transform += (dv - surrogate_.Separations().front()) * transform_rate_;
  const auto lift = [&](double v, double dvv) { return Lift<J>(v, dvv, d); };
  const std::vector<hydro::SystemCoefficients<J>> grid =
      FloatingSystemGrid<J>(model, db, &d_db, lift);
  const std::vector<double>& omega = db.hydro.omegas;
  const std::vector<double> weight = hydro::TrapezoidWeights(omega);

  std::vector<double> w, dw;
  basis_.Weights(dv, &w, &dw);
  hydro::SystemMechanics<J> rest = SplineMechanics<J>(rest_mech_, w, dw, d);
  hydro::SystemMechanics<J> storm = SplineMechanics<J>(storm_mech_, w, dw, d);
  for (int i = 0; i < n_; ++i) {
    rest.pto_damping[i] = storm.pto_damping[i] = xj[1 + i];
    rest.pto_stiffness[i] = storm.pto_stiffness[i] = xj[1 + n_ + i];
  }

  // The pontoon's length, (N - 1) d + 2 overhang: affine in d.
  hydro::FloatingPlatformGeometry g = in.geometry;
  g.separation_m = dv;
  hydro::FloatingPlatformGeometry g1 = g;
  g1.separation_m = dv + 1.0;
  const J length = Lift<J>(g.PontoonLength(), g1.PontoonLength() - g.PontoonLength(), d);
  PontoonDrag drag;
  drag.length_m = hydro::ValueOf(length);
  drag.width_m = g.pontoon_width_m;
  drag.drag_coefficient = in.pontoon_drag_coefficient;
  drag.rho_kg_m3 = env.rho_kg_m3;
  drag.tolerance = in.pontoon_drag_tolerance;

  J energy(0.0);
  if (!FloatingClimateEnergy<J>(grid, rest, in.climate, in.spectrum, omega, in.dynamics, drag,
                                &energy, error, nullptr, capped ? &rated_ : nullptr, &length)) {
    return false;
  }

  const hydro::WaveSpectrum spectrum =
      hydro::WaveSpectrum::FromEnergyPeriod(in.spectrum, in.storm_hs_m, in.storm_te_s);
  const FloatingSeaResponse<J> r =
      RespondInSea(grid, storm, spectrum, omega, in.dynamics, drag, weight, &length);
  if (r.summary.termination == hydro::DynamicsTermination::kNumericalFailure) {
    *error = "storm response: " + r.summary.message;
    return false;
  }
  const J surge_mass = Spline<J>(w, dw, d, [&](int s) { return surge_mass_kg_[s]; }) +
                       lift(db.hydro.added_mass[0](0, 0), d_db.hydro.added_mass[0](0, 0));
  std::vector<J> drift;
  const cost::CoupledMooringCase mc =
      StormMooringCase(omega, r.density, r.solutions, SurgeDriftForms<J>(db, &d_db, 0, env, lift),
                       surge_mass, n_, &drift);
  const auto analyse = [&](double separation_m, cost::CoupledMooringResult* result) {
    const cost::MooringSummary ms = cost::AnalyseCoupledMooring(MooringsAt(in, separation_m), mc,
                                                                in.mooring, in.catenary, result);
    if (ms.termination != cost::Termination::kConverged) {
      *error = "coupled mooring at d = " + std::to_string(separation_m) + " m: " + ms.message;
      return false;
    }
    return true;
  };
  cost::CoupledMooringResult mooring;
  if (!analyse(dv, &mooring)) return false;
  J tension(mooring.design_tension_n);
  if constexpr (kJets) {
    tension = DesignTension(mooring, r.solutions, drift, surge_mass, n_);
    // The fairleads move with d (the load case held): a central difference of the same analysis.
    cost::CoupledMooringResult plus, minus;
    if (!analyse(dv + kFairleadStep_m, &plus) || !analyse(dv - kFairleadStep_m, &minus)) {
      return false;
    }
    tension.v += ((plus.design_tension_n - minus.design_tension_n) / (2.0 * kFairleadStep_m)) * d.v;
  }
  const J utilisation = tension * (mooring.max_utilisation / mooring.design_tension_n);
  const J steel = Spline<J>(w, dw, d, [&](int s) { return steel_kg_[s]; });

  const J values[4] = {energy, steel, tension, utilisation};
  if constexpr (kJets) out->gradient.resize(4, nv);
  for (int q = 0; q < 4; ++q) {
    out->value[q] = hydro::ValueOf(values[q]);
    if constexpr (kJets) {
      for (int k = 0; k < nv; ++k) out->gradient(q, k) = values[q].v[k];
    }
  }
  out->extreme_offset_m = mooring.extreme_offset_m;
  return true;
}

bool FloatingDesignProblem::EvaluatePhysical(const Eigen::VectorXd& x, bool capped, Outputs* out,
                                             std::string* error) const {
  switch (n_) {
    case 1:
      return EvaluateJets<ceres::Jet<double, 3>>(x, capped, out, error);
    case 2:
      return EvaluateJets<ceres::Jet<double, 5>>(x, capped, out, error);
    case 3:
      return EvaluateJets<ceres::Jet<double, 7>>(x, capped, out, error);
    default:
      FLAPFARM_CHECK_MSG(false, "FloatingDesignProblem: flap count checked at construction");
  }
  return false;
}

bool FloatingDesignProblem::Evaluate(const Eigen::VectorXd& u, Eigen::VectorXd* objectives,
                                     Eigen::MatrixXd* objective_jacobian, Eigen::VectorXd* g,
                                     Eigen::MatrixXd* jacobian) const {
  // Ipopt relaxes the bounds by ~1e-10 (ipopt.bound_relax_factor): such a point is evaluated at
  // its projection on the bounds (the surrogate never extrapolates).
  Eigen::VectorXd ul, uu, gl, gu;
  Bounds(&ul, &uu, &gl, &gu);
  const FloatingDesign design = Physical(u.cwiseMax(ul).cwiseMin(uu));
  const int nv = VariableCount();
  Eigen::VectorXd x(nv);
  x(0) = design.separation_m;
  for (int i = 0; i < n_; ++i) {
    x(1 + i) = design.pto_damping_n_m_s_rad[i];
    x(1 + n_ + i) = design.pto_stiffness_n_m_rad[i];
  }
  Outputs out;
  std::string error;
  const bool derivatives = objective_jacobian != nullptr || jacobian != nullptr;
  const bool ok = derivatives ? EvaluatePhysical(x, true, &out, &error)
                              : EvaluateJets<double>(x, true, &out, &error);
  if (!ok) return false;
  // d(physical)/du per variable.
  Eigen::VectorXd span(nv);
  span(0) = space_.max_separation_m - space_.min_separation_m;
  for (int i = 0; i < n_; ++i) {
    span(1 + i) = space_.max_pto_damping_n_m_s_rad - space_.min_pto_damping_n_m_s_rad;
    span(1 + n_ + i) = space_.max_pto_stiffness_n_m_rad - space_.min_pto_stiffness_n_m_rad;
  }
  // -AEP [MWh], steel [t], tension [kN]; constraint 1 - utilisation.
  const double scale[3] = {-1e-6, 1e-3, 1e-3};
  if (objectives != nullptr) {
    objectives->resize(3);
    for (int q = 0; q < 3; ++q) (*objectives)(q) = scale[q] * out.value[q];
  }
  if (g != nullptr) *g = Eigen::VectorXd::Constant(1, 1.0 - out.value[3]);
  if (objective_jacobian != nullptr) {
    objective_jacobian->resize(3, nv);
    for (int q = 0; q < 3; ++q) {
      objective_jacobian->row(q) = scale[q] * out.gradient.row(q).cwiseProduct(span.transpose());
    }
  }
  if (jacobian != nullptr) {
    *jacobian = -out.gradient.row(3).cwiseProduct(span.transpose());
  }
  return true;
}

FloatingDesignEvaluation FloatingDesignProblem::EvaluateDesign(const FloatingDesign& design) const {
  Eigen::VectorXd x(VariableCount());
  x(0) = design.separation_m;
  for (int i = 0; i < n_; ++i) {
    x(1 + i) = design.pto_damping_n_m_s_rad[i];
    x(1 + n_ + i) = design.pto_stiffness_n_m_rad[i];
  }
  Outputs out;
  std::string error;
  if (!EvaluateJets<double>(x, true, &out, &error)) {
    throw DesignError("evaluation of the floating design at d = " +
                      std::to_string(design.separation_m) + " m failed: " + error);
  }
  FloatingDesignEvaluation e;
  e.design = design;
  e.aep_wh = out.value[0];
  e.steel_mass_kg = out.value[1];
  e.design_tension_n = out.value[2];
  e.utilisation = out.value[3];
  e.extreme_offset_m = out.extreme_offset_m;
  return e;
}

KnotModelError FloatingDesignProblem::MeasureKnotModelError(double separation_m) const {
  FloatingSystemLoadsInputs in = inputs_;
  in.geometry.separation_m = separation_m;
  const hydro::FloatingSystemMesh mesh = hydro::MakeFloatingSystem(in.geometry, in.flap_geometry);
  const hydro::FloatingSystemModel model = hydro::BuildFloatingSystemModel(mesh);
  hydro::FloatingSystemDatabase db;
  surrogate_.At(separation_m, &db);
  FloatingSystemLoads direct;
  const FloatingSystemLoadsSummary s = EvaluateFloatingSystem(mesh, model, db, in, &direct);
  if (s.termination != cost::Termination::kConverged) {
    throw DesignError("the direct bridge at d = " + std::to_string(separation_m) +
                      " m: " + s.BriefReport());
  }
  Eigen::VectorXd x(VariableCount());
  x(0) = separation_m;
  for (int i = 0; i < n_; ++i) {
    x(1 + i) = in.array.pto[i].damping_n_m_s_rad;
    x(1 + n_ + i) = in.array.pto[i].stiffness_n_m_rad;
  }
  Outputs out;
  std::string error;
  if (!EvaluateJets<double>(x, false, &out, &error)) throw DesignError(error);
  auto relative = [](double a, double b) { return std::abs(a / b - 1.0); };
  KnotModelError e;
  e.separation_m = separation_m;
  e.aep_relative = relative(out.value[0], direct.aep_wh);
  e.steel_mass_relative = relative(out.value[1], direct.steel_mass_kg);
  e.design_tension_relative = relative(out.value[2], direct.mooring.design_tension_n);
  return e;
}

}  // namespace flapfarm::opt
