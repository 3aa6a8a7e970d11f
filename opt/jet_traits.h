#ifndef FLAPFARM_OPT_JET_TRAITS_H_
#define FLAPFARM_OPT_JET_TRAITS_H_

// Lets hydro's templated system model (hydro/dynamics/system_model.h) run on ceres::Jet, so the
// optimiser's exact gradients come from the same code as the studies' double results. hydro/
// knows no automatic-differentiation type by name; this specialisation is the only link.

#include <ceres/jet.h>

#include "hydro/dynamics/complex_dense.h"

namespace flapfarm::hydro {

template <int N>
struct ScalarTraits<ceres::Jet<double, N>> {
  static constexpr bool kHasDerivatives = true;
  static double Value(const ceres::Jet<double, N>& x) { return x.a; }
  static constexpr int kDimension = N;
  static double Derivative(const ceres::Jet<double, N>& x, int k) { return x.v[k]; }
  static ceres::Jet<double, N> FromParts(double value, const double* derivatives) {
    ceres::Jet<double, N> x(value);
    for (int k = 0; k < N; ++k) x.v[k] = derivatives[k];
    return x;
  }
};

}  // namespace flapfarm::hydro

#endif  // FLAPFARM_OPT_JET_TRAITS_H_
