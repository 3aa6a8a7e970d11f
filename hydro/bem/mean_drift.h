#ifndef FLAPFARM_HYDRO_BEM_MEAN_DRIFT_H_
#define FLAPFARM_HYDRO_BEM_MEAN_DRIFT_H_

// The mean (second-order) drift force on the bodies of a BEM problem from the far field
// (Maruo 1960, "The drift of a body floating on waves", J. Ship Res. 4; Newman 1967, "The drift
// force and moment on ships in waves", J. Ship Res. 11): the mean horizontal momentum flux of the
// total wave field through a control surface far away. With the elevation of the body's waves
// eta_P ~ a F(theta) exp(-i k r) / sqrt(k r) (exp(+i omega t)) in an incident wave of amplitude a
// and heading beta, the mean force per unit amplitude squared [N/m^2] is
//   Dx = -(rho g n / 2k) [ int_0^2pi |F|^2 cos(theta) dtheta + 2 sqrt(2 pi) cos(beta)
//                          Re{conj(F(beta)) exp(i pi / 4)} ],
// Dy the same with sin; n = c_g / c (finite depth). The body's waves are the diffracted plus the
// radiated ones, F = -(i omega / g) [G_D + sum_j i omega xi_j G_j] (kochin.h), so D is a
// quadratic form in v = (1, xi_1, ..., xi_M) (xi_j: motion amplitude of mode j per unit wave
// amplitude, [m/m] or [rad/m]): D = v^H Q v with Q Hermitian, which a templated response model
// can evaluate with any scalar. In irregular seas (Newman's mean part) the mean force is
// 2 int S(omega) D(omega) d omega.
//
// Derivation and check: tests/validation/hydro/bem/mean_drift_test.cc reproduces the closed form
// for a bottom-mounted vertical cylinder (Havelock 1940 in deep water, with the finite-depth
// factor 1 + 2kh / sinh 2kh).

#include <Eigen/Core>
#include <vector>

#include "base/check.h"
#include "hydro/bem/kochin.h"
#include "hydro/dynamics/complex_dense.h"
#include "hydro/waves/environment.h"
#include "hydro/waves/spectrum.h"

namespace flapfarm::hydro {

// D_x = v^H qx v, D_y = v^H qy v [N/m^2], v = (1, xi_1..xi_M); (M + 1) x (M + 1), Hermitian.
struct DriftQuadraticForm {
  Eigen::MatrixXcd qx;
  Eigen::MatrixXcd qy;
};

// The quadratic form at heading index `heading` of `kochin` (its M radiation modes).
DriftQuadraticForm MeanDriftQuadraticForm(const KochinFunctions& kochin, int heading,
                                          const Environment& environment);

// v^H q v [N/m^2] for v = (1, xi_1, ..., xi_M), q one of a DriftQuadraticForm's (M + 1)^2
// matrices, on any scalar type T (hydro/dynamics/complex_dense.h): the drift of a templated
// response model; MeanDriftForce below is its double instance. xi empty: bodies held fixed.
template <typename T>
T DriftQuadraticValue(const DenseMatrix<Complex<T>>& q, const std::vector<Complex<T>>& xi) {
  const int nv = q.rows;
  FLAPFARM_CHECK(q.cols == nv && (xi.empty() || static_cast<int>(xi.size()) == nv - 1));
  auto v = [&](int i) { return i == 0 ? Complex<T>{T(1.0), T(0.0)} : xi[i - 1]; };
  const int used = xi.empty() ? 1 : nv;
  T total(0.0);
  for (int i = 0; i < used; ++i) {
    Complex<T> row;  // (q v)_i
    for (int j = 0; j < used; ++j) row += q(i, j) * v(j);
    total += (Conj(v(i)) * row).re;
  }
  return total;
}

// The mean drift force per unit wave amplitude squared (D_x, D_y) [N/m^2] for the motions `xi`
// (M complex amplitudes per unit wave amplitude, or empty for bodies held fixed).
Eigen::Vector2d MeanDriftForce(const KochinFunctions& kochin, int heading,
                               const Eigen::VectorXcd& xi, const Environment& environment);

struct IrregularDriftSummary {
  double mean_force_n = 0.0;  // [N] 2 int S D d omega over the covered range
  // Fraction of the spectrum's m0 inside [omegas.front(), omegas.back()] (the rest has no D and
  // adds nothing); a caller should widen the frequency grid when it is well below 1.
  double covered_energy_fraction = 0.0;
};

// 2 int S(omega) D(omega) d omega [N] for the regular-wave drift D [N/m^2] tabulated at `omegas`
// [rad/s] (strictly increasing, >= 2 points), linearly interpolated on a fine grid (2000 points)
// and integrated with the trapezoidal rule. Throws InputError on a bad grid.
IrregularDriftSummary IrregularMeanDrift(const std::vector<double>& omegas,
                                         const std::vector<double>& drift_n_m2,
                                         const WaveSpectrum& spectrum);

}  // namespace flapfarm::hydro

#endif  // FLAPFARM_HYDRO_BEM_MEAN_DRIFT_H_
