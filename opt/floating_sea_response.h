#ifndef FLAPFARM_OPT_FLOATING_SEA_RESPONSE_H_
#define FLAPFARM_OPT_FLOATING_SEA_RESPONSE_H_

// The floating system's response in one irregular sea state and its energy over a climate,
// written once on the scalar type T (double for opt::EvaluateFloatingSystem, ceres::Jet for the
// optimiser's exact gradients; hydro/dynamics/complex_dense.h says what T needs): the system model
// (hydro/dynamics/system_model.h) with the flaps' stochastic drag linearisation, plus the
// pontoon's quadratic drag in heave and pitch linearised the same way (an outer fixed point), and
// the mean absorbed power of the flaps (hydro::IrregularAbsorbedPower, the one formula).
//
// Derivatives: the pontoon's fixed point is iterated on the value parts; a T with derivative parts
// goes on for as many iterations again plus 19 once the values hold, as the flaps' drag fixed
// point does (hydro/dynamics/drag_linearisation.h): the derivative iterates of a contracting fixed
// point converge to the fixed point's derivative but lag the values.
//
// Thread safety: pure functions.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "hydro/dynamics/drag_linearisation.h"
#include "hydro/dynamics/dynamics_options.h"
#include "hydro/dynamics/system_model.h"
#include "hydro/waves/spectrum.h"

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
// Passes after the values hold, for a T with derivatives (drag_linearisation.h's rule).
inline constexpr int kDerivativePasses = 19;

// The response of the system in one sea state, per unit wave amplitude, with its spectrum.
template <typename T>
struct FloatingSeaResponse {
  std::vector<double> density;  // [m^2 s/rad] S(omega_k)
  std::vector<hydro::SystemSolution<T>> solutions;
  hydro::DynamicsSummary summary;
  std::array<T, 3> pontoon_damping{T(0.0), T(0.0), T(0.0)};  // (B33, B35, B55) added
};

// (B33, B35, B55) of the pontoon's drag implied by `solutions` (system order: N flaps first, then
// surge .. yaw).
template <typename T>
std::array<T, 3> PontoonDamping(const PontoonDrag& p, int n, const std::vector<double>& weight,
                                const std::vector<double>& density,
                                const std::vector<double>& omega,
                                const std::vector<hydro::SystemSolution<T>>& solutions) {
  using std::sqrt;
  std::array<T, 3> b{T(0.0), T(0.0), T(0.0)};
  const double dx = p.length_m / kPontoonStrips;
  const double c = hydro::kStochasticLinearisationFactor * 0.5 * p.rho_kg_m3 * p.drag_coefficient *
                   p.width_m * dx;
  for (int j = 0; j < kPontoonStrips; ++j) {
    const double x = -0.5 * p.length_m + (j + 0.5) * dx;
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

// The response in one sea state with the flaps' drag (hydro::SolveIrregularSystem) and the
// pontoon's (the outer fixed point, b <- (b + b_implied) / 2 after the first step, which settles
// the resonant case b_implied ~ 1 / b in a few steps). `weight`: TrapezoidWeights(omega).
template <typename T>
FloatingSeaResponse<T> RespondInSea(const std::vector<hydro::SystemCoefficients<T>>& grid,
                                    const hydro::SystemMechanics<T>& mech,
                                    const hydro::WaveSpectrum& spectrum,
                                    const std::vector<double>& omega,
                                    const hydro::DynamicsOptions& dynamics, const PontoonDrag& drag,
                                    const std::vector<double>& weight) {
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
  int converged_at = -1;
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
    if (converged_at >= 0 && it >= 2 * converged_at + kDerivativePasses) break;
    double change = 0.0, size = 0.0;
    for (int q = 0; q < 3; ++q) {
      const double d = hydro::ValueOf(implied[q]) - hydro::ValueOf(b[q]);
      change += d * d;
      size += hydro::ValueOf(implied[q]) * hydro::ValueOf(implied[q]);
    }
    if (converged_at < 0 && std::sqrt(change) <= drag.tolerance * std::sqrt(size)) {
      if (!hydro::ScalarTraits<T>::kHasDerivatives) break;
      converged_at = it;
    }
    for (int q = 0; q < 3; ++q) b[q] = it == 0 ? implied[q] : T(0.5 * (b[q] + implied[q]));
  }
  return r;
}

// Mean absorbed power of all flaps [W] in the sea state of `r`.
template <typename T>
T MeanAbsorbedPower(const FloatingSeaResponse<T>& r, const hydro::SystemMechanics<T>& mech,
                    const std::vector<double>& weight, const std::vector<double>& omega) {
  T total(0.0);
  for (const T& p : hydro::IrregularAbsorbedPower(weight, r.density, omega, r.solutions, mech)) {
    total += p;
  }
  return total;
}

// The flaps' energy over the climate [Wh/year] (8766 h per year, no rated power, no
// availability): each bin of non-zero probability and height, a spectrum of `spectrum`'s kind at
// its (Hs, Te), RespondInSea, MeanAbsorbedPower. `per_bin` (optional) sees every bin's response
// (fatigue loads). Returns false, with *error naming the bin, on a numerical failure.
template <typename T>
bool FloatingClimateEnergy(
    const std::vector<hydro::SystemCoefficients<T>>& grid, const hydro::SystemMechanics<T>& mech,
    const std::vector<SeaStateBin>& climate, const hydro::SpectrumOptions& spectrum,
    const std::vector<double>& omega, const hydro::DynamicsOptions& dynamics,
    const PontoonDrag& drag, T* energy_wh, std::string* error,
    const std::function<void(const SeaStateBin&, const FloatingSeaResponse<T>&)>& per_bin =
        nullptr) {
  constexpr double kHoursPerYear = 8766.0;
  const std::vector<double> weight = hydro::TrapezoidWeights(omega);
  *energy_wh = T(0.0);
  for (const SeaStateBin& bin : climate) {
    if (!(bin.probability > 0.0) || !(bin.hs_m > 0.0)) continue;
    const hydro::WaveSpectrum s =
        hydro::WaveSpectrum::FromEnergyPeriod(spectrum, bin.hs_m, bin.te_s);
    const FloatingSeaResponse<T> r = RespondInSea(grid, mech, s, omega, dynamics, drag, weight);
    if (r.summary.termination == hydro::DynamicsTermination::kNumericalFailure) {
      *error = "response in the bin Hs " + std::to_string(bin.hs_m) + " m, Te " +
               std::to_string(bin.te_s) + " s: " + r.summary.message;
      return false;
    }
    *energy_wh += (kHoursPerYear * bin.probability) * MeanAbsorbedPower(r, mech, weight, omega);
    if (per_bin) per_bin(bin, r);
  }
  return true;
}

}  // namespace flapfarm::opt

#endif  // FLAPFARM_OPT_FLOATING_SEA_RESPONSE_H_
