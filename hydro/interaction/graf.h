#ifndef FLAPFARM_HYDRO_INTERACTION_GRAF_H_
#define FLAPFARM_HYDRO_INTERACTION_GRAF_H_

// Graf's addition theorem (A&S 9.1.79, DLMF 10.23.7, and for the modified functions DLMF 10.44.6
// with k -> i k), which re-expands a partial wave about one centre as partial waves about
// another: the translation matrices of the interaction model. With R = X_i - X_j = L (cos a,
// sin a) from centre j to centre i and rho = x - X_i = r_i (cos t_i, sin t_i),
//   H2_n(k r_j) e^{i n t_j} = sum_p H2_{n-p}(k L) e^{i (n-p) a} J_p(k r_i) e^{i p t_i},  r_i < L,
//   K_n(k r_j) e^{i n t_j}  = sum_p (-1)^p K_{n-p}(k L) e^{i (n-p) a} I_p(k r_i) e^{i p t_i},  r_i
//   < L, J_n(k r_j) e^{i n t_j}  = sum_p J_{n-p}(k L) e^{i (n-p) a} J_p(k r_i) e^{i p t_i},  any
//   r_i, I_n(k r_j) e^{i n t_j}  = sum_p I_{n-p}(k L) e^{i (n-p) a} I_p(k r_i) e^{i p t_i},  any
//   r_i.
// The (-1)^p of the K series follows from K_n(x) = (pi/2) i^{n+1} H1_n(i x) and
// I_n(x) = i^{-n} J_n(i x). Depth modes do not mix (each partial wave keeps its Z_m).
//
// The matrices are templated on the real scalar T of the positions, so ceres::Jet gives their
// exact derivatives with respect to the bodies' coordinates (tests/unit/hydro/interaction).
// Thread safety: pure functions.

#include <cmath>
#include <vector>

#include "base/check.h"
#include "hydro/dynamics/complex_dense.h"
#include "hydro/interaction/partial_waves.h"

namespace flapfarm::hydro {

// t(row = basis.Index(m, p), col = basis.Index(m, n)): the coefficient of the regular wave
// (m, p) about X_i in the re-expansion of the wave (m, n) of `kind` about X_j, where
// (dx, dy) = X_i - X_j [m]. kOutgoing: valid for |x - X_i| < |X_i - X_j| (precondition
// (dx, dy) != 0); kRegular: valid everywhere. Entries between different depth modes are zero.
template <typename T>
void TranslationMatrix(const PartialWaveBasis& basis, PartialWaveKind kind, const T& dx,
                       const T& dy, DenseMatrix<Complex<T>>* t) {
  using std::sqrt;
  FLAPFARM_CHECK(t != nullptr);
  const int size = basis.Size();
  const int n_max = basis.max_order;
  t->Resize(size, size);
  const T distance = sqrt(dx * dx + dy * dy);
  if (!(ValueOf(distance) > 0.0)) {
    FLAPFARM_CHECK_MSG(kind == PartialWaveKind::kRegular,
                       "outgoing waves cannot be translated to their own centre");
    for (int i = 0; i < size; ++i) (*t)(i, i) = Complex<T>(T(1.0));
    return;
  }
  // e^{i q a} for q = -2N..2N, by powers of the unit direction.
  const Complex<T> unit(dx / distance, dy / distance);
  std::vector<Complex<T>> angular(static_cast<size_t>(4 * n_max + 1));
  angular[2 * n_max] = Complex<T>(T(1.0));
  for (int q = 1; q <= 2 * n_max; ++q) {
    angular[2 * n_max + q] = angular[2 * n_max + q - 1] * unit;
    angular[2 * n_max - q] = angular[2 * n_max - q + 1] * Conj(unit);
  }
  std::vector<Complex<T>> factor(angular.size());
  for (int mode = 0; mode < basis.ModeCount(); ++mode) {
    for (int q = -2 * n_max; q <= 2 * n_max; ++q) {
      factor[q + 2 * n_max] =
          RadialFunctionAt(basis, kind, mode, q, distance) * angular[q + 2 * n_max];
    }
    const bool alternate = kind == PartialWaveKind::kOutgoing && mode > 0;
    for (int p = -n_max; p <= n_max; ++p) {
      const double sign = alternate && (p % 2 != 0) ? -1.0 : 1.0;
      for (int n = -n_max; n <= n_max; ++n) {
        (*t)(basis.Index(mode, p), basis.Index(mode, n)) = sign * factor[n - p + 2 * n_max];
      }
    }
  }
}

// The derivatives of TranslationMatrix(basis, kind, dx, dy) with respect to dx and dy, in double,
// from the chain rule on S_q(kL) e^{i q a}: d/d(dx) = [k S_q'(kL) cos a - i q S_q(kL) sin a / L]
// e^{i q a}, d/d(dy) = [k S_q'(kL) sin a + i q S_q(kL) cos a / L] e^{i q a}. The interaction
// solver differentiates through them (a few double matrix products instead of products of
// scalars with derivatives). Precondition: (dx, dy) != 0.
void TranslationMatrixGradient(const PartialWaveBasis& basis, PartialWaveKind kind, double dx,
                               double dy, DenseMatrix<Complex<double>>* t_dx,
                               DenseMatrix<Complex<double>>* t_dy);

}  // namespace flapfarm::hydro

#endif  // FLAPFARM_HYDRO_INTERACTION_GRAF_H_
