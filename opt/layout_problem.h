#ifndef FLAPFARM_OPT_LAYOUT_PROBLEM_H_
#define FLAPFARM_OPT_LAYOUT_PROBLEM_H_

// Layout optimisation (issue 14, item 3): maximise the irregular-sea AEP of an array over the
// positions of its units and one PTO damping shared by every flap, subject to the layout's rules
// as smooth constraints: every unit's footprint inside the convex lease polygon
// (hydro::LeaseMargins >= radius), no two units' footprints overlapping and no two flaps of
// different units closer than the minimum spacing (hydro::SquaredDistance). The AEP is the one
// chain of the array_layout study: the interaction model (hydro::ArraySystemCoefficients) into
// the system model's irregular power (hydro::SolveIrregularPower) over the climate's bins, summed
// with their occurrence, written once on ceres::Jet so the gradient is exact (implicit
// differentiation of the interaction system, Graf's theorem differentiated).
//
// Variables x = (x_0, y_0, ..., x_{K-1}, y_{K-1} [m], b_pto / pto_scale [-]); unit headings and
// the flaps' places on their units stay as in the starting layout. Objective: -AEP / aep_scale.
// Constraints, in order: per unit, per lease edge, margin - radius [m] >= 0; per unit pair,
// (d^2 - (r_i + r_j)^2) / length_scale^2 >= 0; per pair of flaps of different units (when a
// minimum spacing is set), (d^2 - s_min^2) / length_scale^2 >= 0.

#include <string>
#include <vector>

#include "hydro/dynamics/dynamics_options.h"
#include "hydro/dynamics/flap_array.h"
#include "hydro/interaction/body_characteristics.h"
#include "hydro/mesh/array_layout.h"
#include "hydro/waves/environment.h"
#include "opt/nlp_problem.h"

namespace flapfarm::opt {

// One sea state of the climate: its occurrence and its spectrum on the frequency grid.
struct LayoutSeaState {
  double occurrence = 0.0;      // fraction of the year
  std::vector<double> density;  // [m^2 s/rad] S(omega_k) on the characteristics' grid
};

struct LayoutProblemInputs {
  std::vector<hydro::BodyCharacteristics> flap_at_omega;  // one flap, increasing omega
  double heading_rad = 0.0;                               // wave heading
  std::vector<LayoutSeaState> sea_states;
  hydro::FlapArray one_flap;  // the flap's properties and PTO (count 1)
  hydro::Environment environment;
  hydro::DynamicsOptions dynamics;
  hydro::ArrayLayout start;        // units, flaps and headings; positions are the variables
  hydro::LayoutOptions rules;      // lease polygon and minimum flap spacing
  double pto_min_n_m_s_rad = 1e6;  // [N m s/rad] bounds of the shared PTO damping
  double pto_max_n_m_s_rad = 5e7;
  double aep_scale_wh = 1e9;  // objective scale [Wh]
};

// Largest number of variables (2 K + 1) the exact gradient holds: K <= 7 units.
inline constexpr int kMaxLayoutVariables = 15;

class LayoutAepProblem : public NlpProblem {
 public:
  // Throws InputError when the layout has more units than kMaxLayoutVariables allows, or no
  // lease polygon (the positions would be unbounded).
  explicit LayoutAepProblem(LayoutProblemInputs inputs);
  int VariableCount() const override;
  int ConstraintCount() const override;
  void Bounds(Eigen::VectorXd* x_lower, Eigen::VectorXd* x_upper, Eigen::VectorXd* g_lower,
              Eigen::VectorXd* g_upper) const override;
  bool Evaluate(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* gradient, Eigen::VectorXd* g,
                Eigen::MatrixXd* jacobian) const override;

  // The variables of `layout`'s unit positions and the PTO damping [N m s/rad].
  Eigen::VectorXd Variables(const hydro::ArrayLayout& layout, double pto_damping) const;
  // The layout at x (units and flaps moved; headings kept) and its PTO damping [N m s/rad].
  hydro::ArrayLayout LayoutAt(const Eigen::VectorXd& x) const;
  double PtoAt(const Eigen::VectorXd& x) const;
  // AEP per flap [Wh] at x (double, no gradient); false when a response fails or two flaps'
  // circumscribing circles overlap.
  bool FlapEnergies(const Eigen::VectorXd& x, std::vector<double>* flap_wh) const;
  double pto_scale() const { return kPtoScale; }

 private:
  static constexpr double kPtoScale = 1e7;       // [N m s/rad] per unit of the PTO variable
  static constexpr double kLengthScale = 100.0;  // [m] of the spacing constraints
  LayoutProblemInputs in_;
  std::vector<double> offset_along_;  // per flap: its distance along its unit's axis [m]
};

}  // namespace flapfarm::opt

#endif  // FLAPFARM_OPT_LAYOUT_PROBLEM_H_
