#include "hydro/interaction/graf.h"

#include <cmath>
#include <complex>

namespace flapfarm::hydro {

void TranslationMatrixGradient(const PartialWaveBasis& basis, PartialWaveKind kind, double dx,
                               double dy, DenseMatrix<Complex<double>>* t_dx,
                               DenseMatrix<Complex<double>>* t_dy) {
  using Cd = std::complex<double>;
  FLAPFARM_CHECK(t_dx != nullptr && t_dy != nullptr);
  const double distance = std::hypot(dx, dy);
  FLAPFARM_CHECK_MSG(distance > 0.0, "a translation's gradient needs two distinct centres");
  const int size = basis.Size();
  const int n_max = basis.max_order;
  t_dx->Resize(size, size);
  t_dy->Resize(size, size);
  const double c = dx / distance, s = dy / distance;
  std::vector<Cd> fx(4 * n_max + 1), fy(4 * n_max + 1);
  for (int mode = 0; mode < basis.ModeCount(); ++mode) {
    const double k = basis.wave_numbers[mode];
    for (int q = -2 * n_max; q <= 2 * n_max; ++q) {
      const Complex<double> f = RadialFunction(kind, mode, q, k * distance);
      const Complex<double> df = RadialFunctionDerivative(kind, mode, q, k * distance);
      const Cd value(f.re, f.im), slope(df.re, df.im);
      const Cd angular = std::polar(1.0, q * std::atan2(dy, dx));
      const Cd iq(0.0, static_cast<double>(q));
      fx[q + 2 * n_max] = (k * slope * c - iq * value * s / distance) * angular;
      fy[q + 2 * n_max] = (k * slope * s + iq * value * c / distance) * angular;
    }
    const bool alternate = kind == PartialWaveKind::kOutgoing && mode > 0;
    for (int p = -n_max; p <= n_max; ++p) {
      const double sign = alternate && (p % 2 != 0) ? -1.0 : 1.0;
      for (int n = -n_max; n <= n_max; ++n) {
        const Cd ex = sign * fx[n - p + 2 * n_max], ey = sign * fy[n - p + 2 * n_max];
        (*t_dx)(basis.Index(mode, p), basis.Index(mode, n)) = {ex.real(), ex.imag()};
        (*t_dy)(basis.Index(mode, p), basis.Index(mode, n)) = {ey.real(), ey.imag()};
      }
    }
  }
}

}  // namespace flapfarm::hydro
