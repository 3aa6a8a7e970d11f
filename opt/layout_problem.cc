#include "opt/layout_problem.h"

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "base/check.h"
#include "base/error.h"
#include "hydro/dynamics/power_matrix.h"
#include "hydro/dynamics/system_model.h"
#include "hydro/interaction/array_coefficients.h"
#include "opt/jet_traits.h"

namespace flapfarm::opt {
namespace {

using Jet = ceres::Jet<double, kMaxLayoutVariables>;

// AEP per flap [Wh] of the layout whose units stand at (ux, uy), every flap with PTO damping b:
// the interaction model's coefficients at every omega, then the system model's irregular power in
// every sea state. False when the interaction system or a response fails.
template <typename T>
bool FlapEnergiesT(const LayoutProblemInputs& in, const std::vector<double>& along,
                   const std::vector<T>& ux, const std::vector<T>& uy, const T& b,
                   std::vector<T>* flap_wh) {
  const hydro::ArrayLayout& layout = in.start;
  std::vector<hydro::ArrayBody<T>> bodies;
  for (size_t k = 0; k < layout.flaps.size(); ++k) {
    const hydro::LayoutFlap& f = layout.flaps[k];
    const double c = std::cos(f.heading_rad), s = std::sin(f.heading_rad);
    bodies.push_back({0, ux[f.unit] + along[k] * c, uy[f.unit] + along[k] * s, T(f.heading_rad)});
  }
  const int n = static_cast<int>(bodies.size());
  std::vector<hydro::SystemCoefficients<T>> grid(in.flap_at_omega.size());
  for (size_t w = 0; w < grid.size(); ++w) {
    if (!hydro::ArraySystemCoefficients({in.flap_at_omega[w]}, bodies, in.heading_rad, &grid[w])) {
      return false;
    }
  }
  const hydro::FlapArray all =
      hydro::FlapArray::Uniform(n, in.one_flap.flaps[0], in.one_flap.pto[0]);
  hydro::SystemMechanics<T> m = hydro::FixedPlatformMechanics<T>(all, in.environment);
  for (int i = 0; i < n; ++i) m.pto_damping[i] = b;
  flap_wh->assign(n, T(0.0));
  std::vector<T> power;
  std::vector<hydro::SystemSolution<T>> work;
  for (const LayoutSeaState& sea : in.sea_states) {
    if (hydro::SolveIrregularPower(grid, sea.density, m, in.dynamics, &power, &work).termination ==
        hydro::DynamicsTermination::kNumericalFailure) {
      return false;
    }
    for (int i = 0; i < n; ++i) (*flap_wh)[i] += hydro::kHoursPerYear * sea.occurrence * power[i];
  }
  return true;
}

// The constraints of the header's list, in its order.
template <typename T>
std::vector<T> ConstraintsT(const LayoutProblemInputs& in, const std::vector<double>& along,
                            const std::vector<T>& ux, const std::vector<T>& uy,
                            double length_scale) {
  const hydro::ArrayLayout& layout = in.start;
  std::vector<T> g;
  for (size_t u = 0; u < layout.units.size(); ++u) {
    for (const T& margin :
         hydro::LeaseMargins(ux[u], uy[u], in.rules.lease_x_m, in.rules.lease_y_m)) {
      g.push_back(margin - layout.units[u].radius_m);
    }
  }
  const double l2 = length_scale * length_scale;
  for (size_t i = 0; i < layout.units.size(); ++i) {
    for (size_t j = i + 1; j < layout.units.size(); ++j) {
      const double r = layout.units[i].radius_m + layout.units[j].radius_m;
      g.push_back((hydro::SquaredDistance(ux[i], uy[i], ux[j], uy[j]) - r * r) / l2);
    }
  }
  const double s = in.rules.min_flap_spacing_m;
  if (s > 0.0) {
    std::vector<T> fx, fy;
    for (size_t k = 0; k < layout.flaps.size(); ++k) {
      const hydro::LayoutFlap& f = layout.flaps[k];
      fx.push_back(ux[f.unit] + along[k] * std::cos(f.heading_rad));
      fy.push_back(uy[f.unit] + along[k] * std::sin(f.heading_rad));
    }
    for (size_t p = 0; p < layout.flaps.size(); ++p) {
      for (size_t q = p + 1; q < layout.flaps.size(); ++q) {
        if (layout.flaps[p].unit == layout.flaps[q].unit) continue;
        g.push_back((hydro::SquaredDistance(fx[p], fy[p], fx[q], fy[q]) - s * s) / l2);
      }
    }
  }
  return g;
}

}  // namespace

LayoutAepProblem::LayoutAepProblem(LayoutProblemInputs inputs) : in_(std::move(inputs)) {
  const int k = static_cast<int>(in_.start.units.size());
  if (2 * k + 1 > kMaxLayoutVariables) {
    throw InputError("", 0, "layout.units",
                     "the layout optimiser holds at most " +
                         std::to_string((kMaxLayoutVariables - 1) / 2) + " units, got " +
                         std::to_string(k));
  }
  if (in_.rules.lease_x_m.size() < 3) {
    throw InputError("", 0, "layout.lease_x_m",
                     "the layout optimiser needs a lease polygon to bound the positions");
  }
  FLAPFARM_CHECK(!in_.flap_at_omega.empty() && in_.one_flap.flaps.size() == 1);
  for (const hydro::LayoutFlap& f : in_.start.flaps) {
    const hydro::LayoutUnit& u = in_.start.units[f.unit];
    offset_along_.push_back((f.x_m - u.x_m) * std::cos(f.heading_rad) +
                            (f.y_m - u.y_m) * std::sin(f.heading_rad));
  }
}

int LayoutAepProblem::VariableCount() const {
  return 2 * static_cast<int>(in_.start.units.size()) + 1;
}

int LayoutAepProblem::ConstraintCount() const {
  std::vector<double> ux, uy;
  for (const hydro::LayoutUnit& u : in_.start.units) {
    ux.push_back(u.x_m);
    uy.push_back(u.y_m);
  }
  return static_cast<int>(ConstraintsT(in_, offset_along_, ux, uy, kLengthScale).size());
}

void LayoutAepProblem::Bounds(Eigen::VectorXd* x_lower, Eigen::VectorXd* x_upper,
                              Eigen::VectorXd* g_lower, Eigen::VectorXd* g_upper) const {
  const int n = VariableCount();
  x_lower->resize(n);
  x_upper->resize(n);
  const auto& lx = in_.rules.lease_x_m;
  const auto& ly = in_.rules.lease_y_m;
  const double x0 = *std::min_element(lx.begin(), lx.end()),
               x1 = *std::max_element(lx.begin(), lx.end());
  const double y0 = *std::min_element(ly.begin(), ly.end()),
               y1 = *std::max_element(ly.begin(), ly.end());
  for (int u = 0; u < n / 2; ++u) {
    (*x_lower)(2 * u) = x0;
    (*x_upper)(2 * u) = x1;
    (*x_lower)(2 * u + 1) = y0;
    (*x_upper)(2 * u + 1) = y1;
  }
  (*x_lower)(n - 1) = in_.pto_min_n_m_s_rad / kPtoScale;
  (*x_upper)(n - 1) = in_.pto_max_n_m_s_rad / kPtoScale;
  const int m = ConstraintCount();
  *g_lower = Eigen::VectorXd::Zero(m);
  *g_upper = Eigen::VectorXd::Constant(m, std::numeric_limits<double>::infinity());
}

bool LayoutAepProblem::Evaluate(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* gradient,
                                Eigen::VectorXd* g, Eigen::MatrixXd* jacobian) const {
  const int n = VariableCount();
  FLAPFARM_CHECK(x.size() == n);
  std::vector<Jet> ux, uy;
  for (int u = 0; u < n / 2; ++u) {
    ux.push_back(Jet(x(2 * u), 2 * u));
    uy.push_back(Jet(x(2 * u + 1), 2 * u + 1));
  }
  if (f != nullptr || gradient != nullptr) {
    std::vector<Jet> flap_wh;
    if (gradient == nullptr) {
      std::vector<double> e;
      if (!FlapEnergies(x, &e)) return false;
      double total = 0.0;
      for (double v : e) total += v;
      *f = -total / in_.aep_scale_wh;
    } else {
      try {
        if (!FlapEnergiesT(in_, offset_along_, ux, uy, Jet(x(n - 1) * kPtoScale, n - 1),
                           &flap_wh)) {
          return false;
        }
      } catch (const InputError&) {
        return false;  // circumscribing circles overlap: the interaction model cannot hold it
      }
      Jet total(0.0);
      for (const Jet& v : flap_wh) total += v;
      if (!std::isfinite(total.a)) return false;
      if (f != nullptr) *f = -total.a / in_.aep_scale_wh;
      gradient->resize(n);
      for (int i = 0; i < n; ++i) (*gradient)(i) = -total.v[i] / in_.aep_scale_wh;
      // The PTO slot was seeded with d b / d b = 1: scale to the variable b / kPtoScale.
      (*gradient)(n - 1) *= kPtoScale;
    }
  }
  if (g != nullptr || jacobian != nullptr) {
    const std::vector<Jet> c = ConstraintsT(in_, offset_along_, ux, uy, kLengthScale);
    if (g != nullptr) {
      g->resize(static_cast<int>(c.size()));
      for (size_t i = 0; i < c.size(); ++i) (*g)(i) = c[i].a;
    }
    if (jacobian != nullptr) {
      jacobian->setZero(static_cast<int>(c.size()), n);
      for (size_t i = 0; i < c.size(); ++i) {
        for (int j = 0; j < n - 1; ++j) (*jacobian)(i, j) = c[i].v[j];
      }
    }
  }
  return true;
}

Eigen::VectorXd LayoutAepProblem::Variables(const hydro::ArrayLayout& layout,
                                            double pto_damping) const {
  FLAPFARM_CHECK(layout.units.size() == in_.start.units.size());
  Eigen::VectorXd x(VariableCount());
  for (size_t u = 0; u < layout.units.size(); ++u) {
    x(2 * u) = layout.units[u].x_m;
    x(2 * u + 1) = layout.units[u].y_m;
  }
  x(x.size() - 1) = pto_damping / kPtoScale;
  return x;
}

hydro::ArrayLayout LayoutAepProblem::LayoutAt(const Eigen::VectorXd& x) const {
  hydro::ArrayLayout layout = in_.start;
  for (size_t u = 0; u < layout.units.size(); ++u) {
    layout.units[u].x_m = x(2 * u);
    layout.units[u].y_m = x(2 * u + 1);
  }
  for (size_t k = 0; k < layout.flaps.size(); ++k) {
    hydro::LayoutFlap& f = layout.flaps[k];
    f.x_m = layout.units[f.unit].x_m + offset_along_[k] * std::cos(f.heading_rad);
    f.y_m = layout.units[f.unit].y_m + offset_along_[k] * std::sin(f.heading_rad);
  }
  return layout;
}

double LayoutAepProblem::PtoAt(const Eigen::VectorXd& x) const {
  return x(x.size() - 1) * kPtoScale;
}

bool LayoutAepProblem::FlapEnergies(const Eigen::VectorXd& x, std::vector<double>* flap_wh) const {
  std::vector<double> ux, uy;
  const int n = VariableCount();
  for (int u = 0; u < n / 2; ++u) {
    ux.push_back(x(2 * u));
    uy.push_back(x(2 * u + 1));
  }
  try {
    if (!FlapEnergiesT(in_, offset_along_, ux, uy, x(n - 1) * kPtoScale, flap_wh)) return false;
  } catch (const InputError&) {
    return false;  // circumscribing circles overlap: the interaction model cannot hold it
  }
  for (double v : *flap_wh) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace flapfarm::opt
