#ifndef FLAPFARM_HYDRO_INTERACTION_PARTIAL_WAVES_H_
#define FLAPFARM_HYDRO_INTERACTION_PARTIAL_WAVES_H_

// Cylindrical partial waves in water of finite depth h, the basis of the array interaction model
// (Kagemoto & Yue 1986, J. Fluid Mech. 166; Goo & Yoshida 1990). About a body's centre, in polar
// coordinates (r, theta) and with the time factor exp(+i omega t) (DESIGN.md), a potential that
// satisfies the free-surface and sea-bed conditions is a sum of
//   regular (incident) waves   Z_m(z) R_mn(r) exp(i n theta),  R_0n = J_n(k_0 r), R_mn = I_n(k_m
//   r), outgoing (scattered) waves Z_m(z) S_mn(r) exp(i n theta),  S_0n = H2_n(k_0 r), S_mn =
//   K_n(k_m r),
// with depth mode m = 0 the propagating one, Z_0 = cosh k_0 (z + h) / cosh k_0 h, and m >= 1 the
// evanescent ones, Z_m = cos k_m (z + h) / cos k_m h. k_0 solves omega^2 = g k tanh kh and k_m
// solves k tan kh = -omega^2 / g (hydro/waves/dispersion.h). H2_n = J_n - i Y_n is the Hankel
// function of the second kind: with exp(+i omega t) it is the outgoing one. Z_m(0) = 1 for every
// m, so a coefficient is the wave's potential at the free surface.
//
// A truncated basis holds the orders n = -N..N of the depth modes m = 0..M; a coefficient vector
// stores them mode after mode (Index). The radial functions are templated on the real scalar T
// (double, or ceres::Jet for exact derivatives with respect to r, see complex_dense.h): the
// Bessel functions are evaluated in double at the value part and the derivative part follows by
// the chain rule with the exact derivative recurrences, f(r) = f(r0) + f'(r0) (r - r0).
//
// Thread safety: plain values and pure functions; no shared state.

#include <Eigen/Core>
#include <complex>
#include <vector>

#include "hydro/dynamics/complex_dense.h"
#include "hydro/waves/environment.h"

namespace flapfarm::hydro {

enum class PartialWaveKind { kRegular, kOutgoing };

// The wave numbers and truncation of a partial-wave expansion at one frequency.
struct PartialWaveBasis {
  double omega = 0.0;                // [rad/s]
  double depth = 0.0;                // [m] finite
  double g = 9.81;                   // [m/s^2]
  int max_order = 0;                 // N: orders -N..N
  int evanescent_modes = 0;          // M: depth modes 1..M besides the propagating one
  std::vector<double> wave_numbers;  // [rad/m] k_0, k_1, ..., k_M

  int OrderCount() const { return 2 * max_order + 1; }
  int ModeCount() const { return evanescent_modes + 1; }
  int Size() const { return ModeCount() * OrderCount(); }
  // Position of (depth mode m, order n) in a coefficient vector. Precondition: in range.
  int Index(int mode, int order) const;
  // Z_m(z), z in [-h, 0].
  double DepthProfile(int mode, double z) const;
  // dZ_m / dz [1/m].
  double DepthProfileDerivative(int mode, double z) const;
  // int_{-h}^0 Z_m(z) dz [m]: tanh(k_0 h) / k_0, or tan(k_m h) / k_m.
  double DepthIntegral(int mode) const;
  // N_m = int_{-h}^0 Z_m(z)^2 dz [m]: (2 k h + sinh 2kh) / (4 k cosh^2 kh), or
  // (2 k_m h + sin 2 k_m h) / (4 k_m cos^2 k_m h). The Z_m are orthogonal on [-h, 0].
  double DepthNorm(int mode) const;
};

// The basis at omega [rad/s] in environment's finite depth. Throws InputError for deep water
// (the evanescent spectrum is then continuous; not supported), omega <= 0, max_order < 0 or
// evanescent_modes < 0.
PartialWaveBasis MakePartialWaveBasis(double omega, const Environment& environment, int max_order,
                                      int evanescent_modes);

// The radial function of `kind`, depth mode `mode` (wave number k) and integer order n at x = k r,
// and its derivative with respect to x, in double. Regular: J_n or I_n; outgoing: H2_n or K_n.
// Precondition x > 0 for outgoing waves, x >= 0 for regular ones.
Complex<double> RadialFunction(PartialWaveKind kind, int mode, int order, double x);
Complex<double> RadialFunctionDerivative(PartialWaveKind kind, int mode, int order, double x);

// Chain rule for a function of a scalar T evaluated in double: f(x0) + f'(x0) (x - x0), whose
// value is f(x0) and whose derivative parts are f'(x0) dx.
template <typename T>
T ChainRule(const T& x, double f, double df) {
  return T(f) + df * (x - T(ValueOf(x)));
}
template <typename T>
Complex<T> ChainRule(const T& x, const Complex<double>& f, const Complex<double>& df) {
  const T dx = x - T(ValueOf(x));
  return {T(f.re) + df.re * dx, T(f.im) + df.im * dx};
}

// The radial function of (kind, mode, order) at distance r [m] (T: value and derivatives).
template <typename T>
Complex<T> RadialFunctionAt(const PartialWaveBasis& basis, PartialWaveKind kind, int mode,
                            int order, const T& r) {
  const double k = basis.wave_numbers[mode];
  const T x = k * r;
  const double x0 = ValueOf(x);
  return ChainRule(x, RadialFunction(kind, mode, order, x0),
                   RadialFunctionDerivative(kind, mode, order, x0));
}

// exp(i n theta) from the direction (cos theta, sin theta) = (dx, dy) / |(dx, dy)|, by powers of
// the unit complex number, so derivatives with respect to dx, dy stay smooth. Precondition:
// (dx, dy) != 0.
template <typename T>
Complex<T> AngularFactor(int order, const T& dx, const T& dy) {
  using std::sqrt;
  const T r = sqrt(dx * dx + dy * dy);
  Complex<T> unit(dx / r, dy / r);
  if (order < 0) unit = Conj(unit);
  Complex<T> result(T(1.0), T(0.0));
  for (int i = 0; i < (order < 0 ? -order : order); ++i) result = result * unit;
  return result;
}

// Value at the free surface (Z_m(0) = 1) of the partial wave (kind, mode, order) centred at the
// origin, at the horizontal point (x, y) [m] != 0; multiply by DepthProfile(mode, z) for depth z.
template <typename T>
Complex<T> PartialWaveAt(const PartialWaveBasis& basis, PartialWaveKind kind, int mode, int order,
                         const T& x, const T& y) {
  using std::sqrt;
  const T r = sqrt(x * x + y * y);
  return RadialFunctionAt(basis, kind, mode, order, r) * AngularFactor(order, x, y);
}

// The 3-D partial wave Z_m(z) C_mn(k_m r) e^{i n theta} of `kind` centred at the origin, at the
// point p [m] of the fluid, and its gradient [1/m times the potential], in double (for the BEM's
// incident fields and Green-identity integrals). Precondition: p off the z axis.
void PartialWave3d(const PartialWaveBasis& basis, PartialWaveKind kind, int mode, int order,
                   const Eigen::Vector3d& p, std::complex<double>* value,
                   Eigen::Vector3cd* gradient);

}  // namespace flapfarm::hydro

#endif  // FLAPFARM_HYDRO_INTERACTION_PARTIAL_WAVES_H_
