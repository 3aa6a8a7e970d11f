#ifndef FLAPFARM_OPT_FLOATING_DESIGN_PROBLEM_H_
#define FLAPFARM_OPT_FLOATING_DESIGN_PROBLEM_H_

// The design problem of the moored floating N-flap system (issue 12, item 7) as a
// MultiObjectiveProblem, with gradients exact for the model it evaluates.
//
// Variables (normalised to [0, 1] between the space's bounds, in this order): the separation d,
// then each flap's PTO damping, then each flap's PTO stiffness. The heading is not a variable: the
// floating database holds heading 0 only (waves along +x), so the design faces the dominant waves.
// Objectives (all minimised): -AEP [MWh/year] (irregular, a spectrum per bin of the whole climate
// given in FloatingSystemLoadsInputs::climate, each flap capped by the rated power), the floating
// platform's steel mass [t], the worst mooring line's design tension in the storm [kN].
// Constraint (>= 0 when met): 1 - utilisation of the worst line (design tension over its
// characteristic strength, cost::CoupledLineResult::utilisation), so a design over it is never
// called feasible.
//
// The model the optimiser sees, and where it differs from opt::EvaluateFloatingSystem (the double
// bridge the studies report with):
//   - coefficients: the floating surrogate at d and its exact d-derivative, the force rows'
//   transform
//     affine in d (FloatingTransformRate), the drift forms' d-derivative (DriftQuadraticFormRate);
//   - the stages the bridge computes once per design and that depend on d only at a held PTO are
//     natural cubic splines in d over the surrogate's build separations ("knots"), each knot
//     computed by EvaluateFloatingSystem itself at the reference PTO (FloatingSystemLoadsInputs::
//     array's): the system mechanics (statics: structure + ballast mass, the restoring with the
//     flaps, hinge positions) on the mooring at rest (the climate bins) and on the mooring at the
//     storm's mean offset (the storm), the structure's surge mass, and the steel mass. Their
//     held-out error against the direct bridge is measured by MeasureKnotModelError;
//   - so the steel mass is the bridge's at the reference PTO: it depends on d, not on the PTO
//     (the hinge loads move with the PTO; the steel sizing has no gradient in the loads yet), and
//     the storm's mooring stiffness is the one of the reference PTO's mean offset;
//   - the response to the PTO and d (the flaps' and the pontoon's drag fixed points, with the
//     pontoon length's d-dependence) is the bridge's own code on Jets
//     (opt/floating_sea_response.h);
//   - the design tension is cost::AnalyseCoupledMooring on the storm's load case, its gradient by
//     cost's chain rule (DesignTension) plus the fairleads' own move with d (ColumnX grows with d,
//     the load case held): a central difference of the same analysis over kFairleadStep_m, as
//     cost's gradient already takes its mean-state part (cost/line_tension.h).
//
// Thread safety: immutable after construction; Evaluate may be called from several threads.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hydro/dynamics/rated_power.h"
#include "hydro/dynamics/system_model.h"
#include "opt/floating_surrogate.h"
#include "opt/floating_system_loads.h"
#include "opt/nlp_problem.h"
#include "opt/spline.h"

namespace flapfarm::opt {

enum FloatingObjectiveIndex {
  kFloatingNegativeAep = 0,
  kFloatingSteelMass,
  kFloatingDesignTension,
  kFloatingObjectiveCount
};

// The bounds of the design variables (physical units).
struct FloatingDesignSpace {
  double min_separation_m = 0.0;  // [m] inside the surrogate's range
  double max_separation_m = 0.0;  // [m]
  double min_pto_damping_n_m_s_rad = 0.0;
  double max_pto_damping_n_m_s_rad = 0.0;
  double min_pto_stiffness_n_m_rad = 0.0;
  double max_pto_stiffness_n_m_rad = 0.0;  // equal to min: the stiffness is fixed there
  bool IsValid(std::string* error) const;
};

struct FloatingDesign {
  double separation_m = 0.0;
  std::vector<double> pto_damping_n_m_s_rad;  // per flap
  std::vector<double> pto_stiffness_n_m_rad;  // per flap
};

struct FloatingDesignEvaluation {
  FloatingDesign design;
  double aep_wh = 0.0;            // [Wh/year] capped
  double steel_mass_kg = 0.0;     // [kg]
  double design_tension_n = 0.0;  // [N] worst line, storm
  double utilisation = 0.0;       // [-] worst line
  double extreme_offset_m = 0.0;  // [m] the storm's extreme offset along the waves
};

// A quantity of the knot model against the direct bridge at a separation between the knots.
struct KnotModelError {
  double separation_m = 0.0;
  double aep_relative = 0.0;  // the problem's (uncapped) AEP vs the bridge's
  double steel_mass_relative = 0.0;
  double design_tension_relative = 0.0;
  std::string BriefReport() const;
};

inline constexpr int kMaxFloatingDesignFlaps = 3;
// [m] half step of the fairleads' central difference in d (values ~1e6 N; see the file comment).
inline constexpr double kFairleadStep_m = 1e-2;

class FloatingDesignProblem : public MultiObjectiveProblem {
 public:
  // `surrogate` must outlive the problem. Evaluates the bridge at every knot (the surrogate's
  // separations; ~3 s each on the coarse setting). Throws InputError for an invalid space (key
  // "floating_design"), a separation range outside the surrogate's, more than
  // kMaxFloatingDesignFlaps flaps, and whatever EvaluateFloatingSystem throws; a knot whose bridge
  // does not converge is an InputError too (its message).
  FloatingDesignProblem(const FloatingSystemSurrogate& surrogate,
                        const FloatingSystemLoadsInputs& inputs, const FloatingDesignSpace& space,
                        const hydro::RatedPowerOptions& rated_power);

  int FlapCount() const { return n_; }
  int VariableCount() const override { return 1 + 2 * n_; }
  int ConstraintCount() const override { return 1; }
  int ObjectiveCount() const override { return kFloatingObjectiveCount; }
  std::vector<std::string> ObjectiveNames() const override;
  void Bounds(Eigen::VectorXd* u_lower, Eigen::VectorXd* u_upper, Eigen::VectorXd* g_lower,
              Eigen::VectorXd* g_upper) const override;
  bool Evaluate(const Eigen::VectorXd& u, Eigen::VectorXd* objectives,
                Eigen::MatrixXd* objective_jacobian, Eigen::VectorXd* g,
                Eigen::MatrixXd* jacobian) const override;

  FloatingDesign Physical(const Eigen::VectorXd& u) const;
  Eigen::VectorXd Normalised(const FloatingDesign& design) const;
  // Throws InputError (key "floating_design") when the evaluation fails.
  FloatingDesignEvaluation EvaluateDesign(const FloatingDesign& design) const;

  // The bridge at the knots (reference PTO).
  const std::vector<FloatingSystemLoads>& KnotLoads() const { return knot_loads_; }
  // The knot model (this problem without the rated power) against EvaluateFloatingSystem on the
  // surrogate's database at `separation_m` and the reference PTO.
  KnotModelError MeasureKnotModelError(double separation_m) const;

 private:
  struct Outputs;  // defined in the .cc
  template <typename J>
  bool EvaluateJets(const Eigen::VectorXd& x, bool capped, Outputs* out, std::string* error) const;
  bool EvaluatePhysical(const Eigen::VectorXd& x, bool capped, Outputs* out,
                        std::string* error) const;

  const FloatingSystemSurrogate& surrogate_;
  FloatingSystemLoadsInputs inputs_;
  FloatingDesignSpace space_;
  hydro::RatedPowerOptions rated_;
  int n_ = 0;
  NaturalSplineBasis basis_;
  hydro::FloatingSystemMesh mesh0_;  // at the first knot
  hydro::FloatingSystemModel model0_;
  Eigen::MatrixXd transform_rate_;
  std::vector<FloatingSystemLoads> knot_loads_;
  std::vector<hydro::SystemMechanics<double>> rest_mech_, storm_mech_;  // per knot
  std::vector<double> surge_mass_kg_, steel_kg_;                        // per knot
};

}  // namespace flapfarm::opt

#endif  // FLAPFARM_OPT_FLOATING_DESIGN_PROBLEM_H_
