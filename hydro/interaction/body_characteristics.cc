#include "hydro/interaction/body_characteristics.h"

#include <cmath>
#include <complex>

#include "base/check.h"

namespace flapfarm::hydro {

namespace {

std::complex<double> ToStd(const Complex<double>& z) { return {z.re, z.im}; }

}  // namespace

BodyCharacteristics BottomMountedCylinderCharacteristics(const PartialWaveBasis& basis,
                                                         double radius_m,
                                                         const Environment& environment) {
  FLAPFARM_CHECK(radius_m > 0.0 && std::isfinite(radius_m));
  const int size = basis.Size();
  BodyCharacteristics c;
  c.basis = basis;
  c.radius_m = radius_m;
  c.force_names = {"surge", "sway"};
  c.diffraction_transfer = Eigen::MatrixXcd::Zero(size, size);
  c.force_transfer = Eigen::MatrixXcd::Zero(2, size);
  const std::complex<double> i(0.0, 1.0);
  const double omega = basis.omega;
  const double rho = environment.rho_kg_m3;
  for (int m = 0; m < basis.ModeCount(); ++m) {
    const double x = basis.wave_numbers[m] * radius_m;
    for (int n = -basis.max_order; n <= basis.max_order; ++n) {
      const int index = basis.Index(m, n);
      const std::complex<double> regular_prime =
          ToStd(RadialFunctionDerivative(PartialWaveKind::kRegular, m, n, x));
      const std::complex<double> outgoing_prime =
          ToStd(RadialFunctionDerivative(PartialWaveKind::kOutgoing, m, n, x));
      c.diffraction_transfer(index, index) = -regular_prime / outgoing_prime;
      if (n != 1 && n != -1) continue;
      // Surface potential per unit incident coefficient (Wronskians J Y' - J' Y = 2 / (pi x),
      // I K' - I' K = -1 / x, A&S 9.1.16, 9.6.15).
      const std::complex<double> surface =
          m == 0 ? -2.0 * i / (M_PI * x * outgoing_prime) : -1.0 / (x * outgoing_prime);
      // F = i omega rho int phi n dS with n = (cos theta, sin theta) into the fluid:
      // int e^{i n theta} cos theta = pi, int e^{i n theta} sin theta = i pi n for n = +-1.
      const std::complex<double> common =
          i * omega * rho * radius_m * basis.DepthIntegral(m) * M_PI * surface;
      c.force_transfer(0, index) = common;
      c.force_transfer(1, index) = i * static_cast<double>(n) * common;
    }
  }
  return c;
}

BodyCharacteristics TruncateCharacteristics(const BodyCharacteristics& c, int max_order,
                                            int evanescent_modes) {
  const PartialWaveBasis& big = c.basis;
  FLAPFARM_CHECK(max_order >= 0 && max_order <= big.max_order);
  FLAPFARM_CHECK(evanescent_modes >= 0 && evanescent_modes <= big.evanescent_modes);
  BodyCharacteristics out = c;
  PartialWaveBasis& small = out.basis;
  small.max_order = max_order;
  small.evanescent_modes = evanescent_modes;
  small.wave_numbers.resize(evanescent_modes + 1);
  std::vector<int> keep;  // indices into the big basis, in the small basis's order
  for (int m = 0; m < small.ModeCount(); ++m) {
    for (int n = -max_order; n <= max_order; ++n) keep.push_back(big.Index(m, n));
  }
  const int size = static_cast<int>(keep.size());
  out.diffraction_transfer.resize(size, size);
  for (int r = 0; r < size; ++r) {
    for (int k = 0; k < size; ++k)
      out.diffraction_transfer(r, k) = c.diffraction_transfer(keep[r], keep[k]);
  }
  out.force_transfer.resize(c.force_transfer.rows(), size);
  for (int k = 0; k < size; ++k) out.force_transfer.col(k) = c.force_transfer.col(keep[k]);
  if (c.radiation.size() > 0) {
    out.radiation.resize(size, c.radiation.cols());
    for (int r = 0; r < size; ++r) out.radiation.row(r) = c.radiation.row(keep[r]);
  }
  return out;
}

}  // namespace flapfarm::hydro
