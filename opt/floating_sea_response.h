#ifndef FLAPFARM_OPT_FLOATING_SEA_RESPONSE_H_
#define FLAPFARM_OPT_FLOATING_SEA_RESPONSE_H_

// The floating system's response in one irregular sea state and its energy over a climate,
// written once on the scalar type T (double for opt::EvaluateFloatingSystem, ceres::Jet for the
// optimiser's exact gradients; hydro/dynamics/complex_dense.h says what T needs): the system model
// (hydro/dynamics/system_model.h) with the flaps' stochastic drag linearisation, plus the
// pontoon's quadratic drag in heave and pitch linearised the same way (an outer fixed point), and
// the mean absorbed power of the flaps (hydro::IrregularAbsorbedPower, the one formula).
//
// Derivatives (T = ceres::Jet): both fixed points -- the flaps' drag scales kappa and the
// pontoon's (B33, B35, B55) -- are solved together in double as the studies solve them, and
// differentiated at the converged point by the implicit-function theorem: with z = (kappa, b) and
// the map z_implied = G(z, x) of one linear solve per frequency, dz/dx = (I - dG/dz)^-1 dG/dx,
// dG/dz from one pass on Jets of z, dG/dx from one pass on T with z held; the response is then
// one more solve on T at z* + (dz/dx) dx. Exact to the fixed point's tolerance, three passes
// instead of iterating the derivative parts to convergence (60x the double cost, measured).
//
// Thread safety: pure functions.

#include <ceres/jet.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "hydro/dynamics/drag_linearisation.h"
#include "hydro/dynamics/dynamics_options.h"
#include "hydro/dynamics/rated_power.h"
#include "hydro/dynamics/system_model.h"
#include "hydro/waves/spectrum.h"
#include "opt/jet_traits.h"

namespace flapfarm::opt {

// One irregular sea state of the site's climate.
struct SeaStateBin {
  double hs_m = 0.0;         // [m] significant wave height
  double te_s = 0.0;         // [s] energy period
  double probability = 0.0;  // [-] fraction of the year
};

// The pontoon's quadratic drag in heave and pitch, F = 1/2 rho Cd W dx |w| w per strip of the
// pontoon (w the local vertical velocity, heave - x pitch), linearised stochastically per sea
// state (Borgman 1967: b = sqrt(8 / pi) 1/2 rho Cd W dx sigma_w) into the platform's heave-pitch
// damping block. drag_coefficient 0: none.
struct PontoonDrag {
  double length_m = 0.0;
  double width_m = 0.0;
  double drag_coefficient = 0.0;
  double rho_kg_m3 = 1025.0;
  // The fixed point ends when the implied (B33, B35, B55) changes by less than this, relative.
  double tolerance = 1e-4;
};
inline constexpr int kPontoonStrips = 40;
inline constexpr int kMaxViscousIterations = 60;

// The response of the system in one sea state, per unit wave amplitude, with its spectrum.
template <typename T>
struct FloatingSeaResponse {
  std::vector<double> density;  // [m^2 s/rad] S(omega_k)
  std::vector<hydro::SystemSolution<T>> solutions;
  hydro::DynamicsSummary summary;
  std::array<T, 3> pontoon_damping{T(0.0), T(0.0), T(0.0)};  // (B33, B35, B55) added
};

// (B33, B35, B55) of the pontoon's drag implied by `solutions` (system order: N flaps first, then
// surge .. yaw). `length` (optional): the pontoon's length as T (its value must be p.length_m),
// for a derivative through the length (it grows with the separation); null: p.length_m.
template <typename T>
std::array<T, 3> PontoonDamping(const PontoonDrag& p, int n, const std::vector<double>& weight,
                                const std::vector<double>& density,
                                const std::vector<double>& omega,
                                const std::vector<hydro::SystemSolution<T>>& solutions,
                                const T* length = nullptr) {
  using std::sqrt;
  std::array<T, 3> b{T(0.0), T(0.0), T(0.0)};
  const T l = length != nullptr ? *length : T(p.length_m);
  const T dx = l / double(kPontoonStrips);
  const T c =
      (hydro::kStochasticLinearisationFactor * 0.5 * p.rho_kg_m3 * p.drag_coefficient * p.width_m) *
      dx;
  for (int j = 0; j < kPontoonStrips; ++j) {
    const T x = -0.5 * l + (j + 0.5) * dx;
    T var(0.0);
    for (size_t k = 0; k < solutions.size(); ++k) {
      const hydro::Complex<T> w =
          omega[k] * (solutions[k].amplitude[n + 2] - x * solutions[k].amplitude[n + 4]);
      var += (weight[k] * density[k]) * hydro::Abs2(w);
    }
    if (!(hydro::ValueOf(var) > 0.0)) continue;  // still water: no drag, no derivative
    const T sigma = sqrt(var);
    b[0] += c * sigma;
    b[1] -= (c * x) * sigma;
    b[2] += (c * x * x) * sigma;
  }
  return b;
}

namespace internal {

// The fixed points by iteration on the value parts (see RespondInSea); *kappa_out (optional) the
// flaps' drag scales of the last solve.
template <typename T>
FloatingSeaResponse<T> RespondByIteration(
    const std::vector<hydro::SystemCoefficients<T>>& grid, const hydro::SystemMechanics<T>& mech,
    const hydro::WaveSpectrum& spectrum, const std::vector<double>& omega,
    const hydro::DynamicsOptions& dynamics, const PontoonDrag& drag,
    const std::vector<double>& weight, std::vector<T>* kappa_out = nullptr) {
  FloatingSeaResponse<T> r;
  r.density = spectrum.Density(omega);
  const int n = mech.flap_count, m = mech.ModeCount();
  hydro::SystemMechanics<T> mm = mech;
  if (mm.damping.Empty()) {
    mm.damping.Resize(m, m);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) mm.damping(i, j) = T(0.0);
  }
  const hydro::DenseMatrix<T> base = mm.damping;
  std::array<T, 3>& b = r.pontoon_damping;
  std::vector<T> kappa;
  for (int it = 0; it < kMaxViscousIterations; ++it) {
    mm.damping = base;
    mm.damping(n + 2, n + 2) += b[0];
    mm.damping(n + 2, n + 4) += b[1];
    mm.damping(n + 4, n + 2) += b[1];
    mm.damping(n + 4, n + 4) += b[2];
    r.summary = hydro::SolveIrregularSystem(grid, r.density, mm, dynamics, &r.solutions, &kappa);
    if (r.summary.termination == hydro::DynamicsTermination::kNumericalFailure) break;
    if (!(drag.drag_coefficient > 0.0)) break;
    const std::array<T, 3> implied = PontoonDamping(drag, n, weight, r.density, omega, r.solutions);
    double change = 0.0, size = 0.0;
    for (int q = 0; q < 3; ++q) {
      const double d = hydro::ValueOf(implied[q]) - hydro::ValueOf(b[q]);
      change += d * d;
      size += hydro::ValueOf(implied[q]) * hydro::ValueOf(implied[q]);
    }
    if (std::sqrt(change) <= drag.tolerance * std::sqrt(size)) break;
    for (int q = 0; q < 3; ++q) b[q] = it == 0 ? implied[q] : T(0.5 * (b[q] + implied[q]));
  }
  if (kappa_out != nullptr) *kappa_out = kappa;
  return r;
}

// The value parts of coefficients and mechanics, as S (double, or a Jet seeded elsewhere).
template <typename S, typename T>
hydro::DenseMatrix<S> ValueMatrix(const hydro::DenseMatrix<T>& m) {
  hydro::DenseMatrix<S> out(m.rows, m.cols);
  for (size_t k = 0; k < m.data.size(); ++k) out.data[k] = S(hydro::ValueOf(m.data[k]));
  return out;
}
template <typename S, typename T>
std::vector<hydro::Complex<S>> ValueComplex(const std::vector<hydro::Complex<T>>& v) {
  std::vector<hydro::Complex<S>> out(v.size());
  for (size_t k = 0; k < v.size(); ++k) {
    out[k] = {S(hydro::ValueOf(v[k].re)), S(hydro::ValueOf(v[k].im))};
  }
  return out;
}
template <typename S, typename T>
std::vector<S> ValueVector(const std::vector<T>& v) {
  std::vector<S> out(v.size());
  for (size_t k = 0; k < v.size(); ++k) out[k] = S(hydro::ValueOf(v[k]));
  return out;
}
template <typename S, typename T>
std::vector<hydro::SystemCoefficients<S>> ValueGrid(
    const std::vector<hydro::SystemCoefficients<T>>& grid) {
  std::vector<hydro::SystemCoefficients<S>> out(grid.size());
  for (size_t q = 0; q < grid.size(); ++q) {
    const hydro::SystemCoefficients<T>& c = grid[q];
    hydro::SystemCoefficients<S>& o = out[q];
    o.omega = c.omega;
    o.added_mass = ValueMatrix<S>(c.added_mass);
    o.radiation_damping = ValueMatrix<S>(c.radiation_damping);
    o.excitation = ValueComplex<S>(c.excitation);
    o.added_mass_force = ValueMatrix<S>(c.added_mass_force);
    o.radiation_damping_force = ValueMatrix<S>(c.radiation_damping_force);
    o.excitation_force = ValueComplex<S>(c.excitation_force);
    o.platform_excitation_force_x = {S(hydro::ValueOf(c.platform_excitation_force_x.re)),
                                     S(hydro::ValueOf(c.platform_excitation_force_x.im))};
    o.platform_added_mass_force_x = ValueVector<S>(c.platform_added_mass_force_x);
    o.platform_radiation_damping_force_x = ValueVector<S>(c.platform_radiation_damping_force_x);
  }
  return out;
}
template <typename S, typename T>
hydro::SystemMechanics<S> ValueMechanics(const hydro::SystemMechanics<T>& m) {
  hydro::SystemMechanics<S> o;
  o.flap_count = m.flap_count;
  o.platform_mode_count = m.platform_mode_count;
  o.mass = ValueMatrix<S>(m.mass);
  o.stiffness = ValueMatrix<S>(m.stiffness);
  o.damping = ValueMatrix<S>(m.damping);
  o.mooring_stiffness = ValueMatrix<S>(m.mooring_stiffness);
  o.pto_damping = ValueVector<S>(m.pto_damping);
  o.pto_stiffness = ValueVector<S>(m.pto_stiffness);
  o.fixed = m.fixed;
  o.drag_torque_coefficient = m.drag_torque_coefficient;
  o.drag_force_coefficient = m.drag_force_coefficient;
  o.flap_mass_kg = m.flap_mass_kg;
  o.cg_dx_m = m.cg_dx_m;
  o.cg_dz_m = m.cg_dz_m;
  o.cg_x_m = ValueVector<S>(m.cg_x_m);
  o.cg_z_m = m.cg_z_m;
  return o;
}

// The joint fixed point's variables z = (kappa_i of the N flaps if their drag is on, then B33,
// B35, B55 of the pontoon if its drag is on).
struct FixedPointLayout {
  int flaps = 0;  // N
  bool kappa = false;
  bool pontoon = false;
  int Size() const { return (kappa ? flaps : 0) + (pontoon ? 3 : 0); }
};

// One application of the map G: the linear response at z (amplitudes only) and the z it implies.
// Returns false on a numerical failure.
template <typename S>
bool ImpliedFixedPoint(const std::vector<hydro::SystemCoefficients<S>>& grid,
                       const hydro::SystemMechanics<S>& mech, const std::vector<double>& density,
                       const std::vector<double>& omega, const std::vector<double>& weight,
                       const PontoonDrag& drag, const FixedPointLayout& layout,
                       const std::vector<S>& z, std::vector<hydro::SystemSolution<S>>* solutions,
                       std::vector<S>* implied, bool amplitudes_only = true,
                       const S* pontoon_length = nullptr) {
  const int n = mech.flap_count, m = mech.ModeCount();
  std::vector<S> kappa(n, S(0.0));
  std::array<S, 3> b{S(0.0), S(0.0), S(0.0)};
  int k = 0;
  if (layout.kappa)
    for (int i = 0; i < n; ++i) kappa[i] = z[k++];
  if (layout.pontoon)
    for (int q = 0; q < 3; ++q) b[q] = z[k++];
  hydro::SystemMechanics<S> mm = mech;
  if (mm.damping.Empty()) {
    mm.damping.Resize(m, m);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) mm.damping(i, j) = S(0.0);
  }
  mm.damping(n + 2, n + 2) += b[0];
  mm.damping(n + 2, n + 4) += b[1];
  mm.damping(n + 4, n + 2) += b[1];
  mm.damping(n + 4, n + 4) += b[2];
  solutions->resize(grid.size());
  const std::vector<hydro::Complex<S>> none;
  for (size_t q = 0; q < grid.size(); ++q) {
    if (!hydro::SolveSystemEquation(grid[q], mm, 1.0, none, kappa, &(*solutions)[q],
                                    amplitudes_only)) {
      return false;
    }
  }
  implied->clear();
  if (layout.kappa) {
    for (int i = 0; i < n; ++i) {
      implied->push_back(hydro::kStochasticLinearisationFactor *
                         hydro::StandardDeviation(weight, density, omega, *solutions, i, 1));
    }
  }
  if (layout.pontoon) {
    const std::array<S, 3> p =
        PontoonDamping(drag, n, weight, density, omega, *solutions, pontoon_length);
    for (int q = 0; q < 3; ++q) implied->push_back(p[q]);
  }
  return true;
}

// Jets wide enough for z (N + 3 <= 12: up to nine flaps with the pontoon's drag).
inline constexpr int kMaxFixedPointVariables = 12;
using FixedPointJet = ceres::Jet<double, kMaxFixedPointVariables>;

}  // namespace internal

// The response in one sea state with the flaps' drag (hydro::SolveIrregularSystem) and the
// pontoon's (the outer fixed point, b <- (b + b_implied) / 2 after the first step, which settles
// the resonant case b_implied ~ 1 / b in a few steps). `weight`: TrapezoidWeights(omega). For a
// T with derivatives (ceres::Jet) the fixed points are differentiated by the implicit-function
// theorem at the converged point (the file comment). `pontoon_length` (optional): the pontoon's
// length as T, value drag.length_m (checked), so its derivative (in the separation) enters dG/dx.
template <typename T>
FloatingSeaResponse<T> RespondInSea(const std::vector<hydro::SystemCoefficients<T>>& grid,
                                    const hydro::SystemMechanics<T>& mech,
                                    const hydro::WaveSpectrum& spectrum,
                                    const std::vector<double>& omega,
                                    const hydro::DynamicsOptions& dynamics, const PontoonDrag& drag,
                                    const std::vector<double>& weight,
                                    const T* pontoon_length = nullptr) {
  FLAPFARM_CHECK_MSG(pontoon_length == nullptr || hydro::ValueOf(*pontoon_length) == drag.length_m,
                     "RespondInSea: pontoon_length's value must be drag.length_m");
  if constexpr (!hydro::ScalarTraits<T>::kHasDerivatives) {
    return internal::RespondByIteration(grid, mech, spectrum, omega, dynamics, drag, weight);
  } else {
    using internal::FixedPointJet;
    FloatingSeaResponse<T> r;
    // 1. The fixed points in double, as the studies solve them.
    const auto grid_v = internal::ValueGrid<double>(grid);
    const auto mech_v = internal::ValueMechanics<double>(mech);
    std::vector<double> kappa_v;
    const FloatingSeaResponse<double> rv = internal::RespondByIteration(
        grid_v, mech_v, spectrum, omega, dynamics, drag, weight, &kappa_v);
    r.density = rv.density;
    r.summary = rv.summary;
    if (rv.summary.termination == hydro::DynamicsTermination::kNumericalFailure) return r;
    internal::FixedPointLayout layout;
    layout.flaps = mech.flap_count;
    bool no_drag = false;
    layout.kappa = hydro::internal::WithoutDragWhenNoDrag(mech_v, dynamics, &no_drag).drag;
    layout.pontoon = drag.drag_coefficient > 0.0;
    const int nz = layout.Size();
    FLAPFARM_CHECK_MSG(
        nz <= internal::kMaxFixedPointVariables,
        "RespondInSea on Jets: more fixed-point variables than kMaxFixedPointVariables");
    std::vector<double> z_v;
    if (layout.kappa) z_v = kappa_v;
    if (layout.pontoon)
      for (int q = 0; q < 3; ++q) z_v.push_back(rv.pontoon_damping[q]);
    auto failed = [&](const std::string& what) {
      r.summary.termination = hydro::DynamicsTermination::kNumericalFailure;
      r.summary.message = "implicit differentiation of the drag fixed points: " + what;
      return r;
    };
    // 2. dG/dz: one pass on Jets of z at the values of the design.
    Eigen::MatrixXd dz(nz, 0);
    std::vector<T> z(nz);
    for (int k = 0; k < nz; ++k) z[k] = T(z_v[k]);
    if (nz > 0) {
      std::vector<FixedPointJet> zj(nz);
      for (int k = 0; k < nz; ++k) zj[k] = FixedPointJet(z_v[k], k);
      std::vector<hydro::SystemSolution<FixedPointJet>> sj;
      std::vector<FixedPointJet> gj;
      if (!internal::ImpliedFixedPoint(internal::ValueGrid<FixedPointJet>(grid_v),
                                       internal::ValueMechanics<FixedPointJet>(mech_v), r.density,
                                       omega, weight, drag, layout, zj, &sj, &gj)) {
        return failed("singular response in dG/dz");
      }
      Eigen::MatrixXd a = Eigen::MatrixXd::Identity(nz, nz);
      for (int i = 0; i < nz; ++i)
        for (int k = 0; k < nz; ++k) a(i, k) -= gj[i].v[k];
      // 3. dG/dx: one pass on T with z held.
      std::vector<hydro::SystemSolution<T>> st;
      std::vector<T> gt;
      if (!internal::ImpliedFixedPoint(grid, mech, r.density, omega, weight, drag, layout, z, &st,
                                       &gt, true, pontoon_length)) {
        return failed("singular response in dG/dx");
      }
      const int nx = static_cast<int>(gt[0].v.size());
      Eigen::MatrixXd gx(nz, nx);
      for (int i = 0; i < nz; ++i) gx.row(i) = gt[i].v.transpose();
      const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
      if (!lu.isInvertible()) return failed("I - dG/dz is singular");
      dz = lu.solve(gx);
      for (int k = 0; k < nz; ++k) z[k].v = dz.row(k).transpose();
    }
    // 4. The response on T at z* with its derivative.
    std::vector<T> implied;
    if (!internal::ImpliedFixedPoint(grid, mech, r.density, omega, weight, drag, layout, z,
                                     &r.solutions, &implied, false, pontoon_length)) {
      return failed("singular final response");
    }
    int k = layout.kappa ? layout.flaps : 0;
    if (layout.pontoon)
      for (int q = 0; q < 3; ++q) r.pontoon_damping[q] = z[k++];
    return r;
  }
}

// Mean absorbed power of all flaps [W] in the sea state of `r`; with `rated` (optional) each
// flap's power capped by hydro::CapPower first.
template <typename T>
T MeanAbsorbedPower(const FloatingSeaResponse<T>& r, const hydro::SystemMechanics<T>& mech,
                    const std::vector<double>& weight, const std::vector<double>& omega,
                    const hydro::RatedPowerOptions* rated = nullptr) {
  T total(0.0);
  for (const T& p : hydro::IrregularAbsorbedPower(weight, r.density, omega, r.solutions, mech)) {
    total += rated != nullptr ? hydro::CapPower(p, *rated) : p;
  }
  return total;
}

// The flaps' energy over the climate [Wh/year] (8766 h per year, no availability): each bin of
// non-zero probability and height, a spectrum of `spectrum`'s kind at its (Hs, Te), RespondInSea,
// MeanAbsorbedPower (each flap capped by `rated` when given; null: no rated power). `per_bin`
// (optional) sees every bin's response (fatigue loads); `pontoon_length` as RespondInSea's.
// Returns false, with *error naming the bin, on a numerical failure.
template <typename T>
bool FloatingClimateEnergy(
    const std::vector<hydro::SystemCoefficients<T>>& grid, const hydro::SystemMechanics<T>& mech,
    const std::vector<SeaStateBin>& climate, const hydro::SpectrumOptions& spectrum,
    const std::vector<double>& omega, const hydro::DynamicsOptions& dynamics,
    const PontoonDrag& drag, T* energy_wh, std::string* error,
    const std::function<void(const SeaStateBin&, const FloatingSeaResponse<T>&)>& per_bin = nullptr,
    const hydro::RatedPowerOptions* rated = nullptr, const T* pontoon_length = nullptr) {
  constexpr double kHoursPerYear = 8766.0;
  const std::vector<double> weight = hydro::TrapezoidWeights(omega);
  *energy_wh = T(0.0);
  for (const SeaStateBin& bin : climate) {
    if (!(bin.probability > 0.0) || !(bin.hs_m > 0.0)) continue;
    const hydro::WaveSpectrum s =
        hydro::WaveSpectrum::FromEnergyPeriod(spectrum, bin.hs_m, bin.te_s);
    const FloatingSeaResponse<T> r =
        RespondInSea(grid, mech, s, omega, dynamics, drag, weight, pontoon_length);
    if (r.summary.termination == hydro::DynamicsTermination::kNumericalFailure) {
      *error = "response in the bin Hs " + std::to_string(bin.hs_m) + " m, Te " +
               std::to_string(bin.te_s) + " s: " + r.summary.message;
      return false;
    }
    *energy_wh +=
        (kHoursPerYear * bin.probability) * MeanAbsorbedPower(r, mech, weight, omega, rated);
    if (per_bin) per_bin(bin, r);
  }
  return true;
}

}  // namespace flapfarm::opt

#endif  // FLAPFARM_OPT_FLOATING_SEA_RESPONSE_H_
