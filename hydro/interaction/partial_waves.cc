#include "hydro/interaction/partial_waves.h"

#include <cmath>
#include <limits>
#include <string>

#include "base/check.h"
#include "base/error.h"
#include "hydro/waves/dispersion.h"

namespace flapfarm::hydro {

namespace {

// (-1)^n for any integer n.
double Parity(int n) { return (n % 2 == 0) ? 1.0 : -1.0; }

// The functions of order |n| >= 0 in double from the C++17 library.
double BesselJ(int n, double x) { return std::cyl_bessel_j(static_cast<double>(n), x); }
double BesselY(int n, double x) { return std::cyl_neumann(static_cast<double>(n), x); }
double BesselI(int n, double x) { return std::cyl_bessel_i(static_cast<double>(n), x); }
double BesselK(int n, double x) { return std::cyl_bessel_k(static_cast<double>(n), x); }

// Any integer order from the non-negative ones: J_{-n} = (-1)^n J_n, likewise Y and H2;
// I_{-n} = I_n and K_{-n} = K_n (A&S 9.1.5, 9.6.6).
Complex<double> RadialAnyOrder(PartialWaveKind kind, int mode, int order, double x) {
  const int n = order < 0 ? -order : order;
  if (mode == 0) {
    const double s = order < 0 ? Parity(n) : 1.0;
    if (kind == PartialWaveKind::kRegular) return {s * BesselJ(n, x), 0.0};
    return {s * BesselJ(n, x), -s * BesselY(n, x)};
  }
  if (kind == PartialWaveKind::kRegular) return {BesselI(n, x), 0.0};
  return {BesselK(n, x), 0.0};
}

}  // namespace

int PartialWaveBasis::Index(int mode, int order) const {
  FLAPFARM_CHECK(mode >= 0 && mode <= evanescent_modes);
  FLAPFARM_CHECK(order >= -max_order && order <= max_order);
  return mode * OrderCount() + order + max_order;
}

double PartialWaveBasis::DepthProfile(int mode, double z) const {
  FLAPFARM_CHECK(mode >= 0 && mode <= evanescent_modes);
  const double k = wave_numbers[mode];
  if (mode == 0) {
    // cosh k(z + h) / cosh kh without overflow for large kh.
    return (std::exp(k * z) + std::exp(-k * (z + 2.0 * depth))) /
           (1.0 + std::exp(-2.0 * k * depth));
  }
  return std::cos(k * (z + depth)) / std::cos(k * depth);
}

double PartialWaveBasis::DepthProfileDerivative(int mode, double z) const {
  FLAPFARM_CHECK(mode >= 0 && mode <= evanescent_modes);
  const double k = wave_numbers[mode];
  if (mode == 0) {
    return k * (std::exp(k * z) - std::exp(-k * (z + 2.0 * depth))) /
           (1.0 + std::exp(-2.0 * k * depth));
  }
  return -k * std::sin(k * (z + depth)) / std::cos(k * depth);
}

double PartialWaveBasis::DepthNorm(int mode) const {
  FLAPFARM_CHECK(mode >= 0 && mode <= evanescent_modes);
  const double k = wave_numbers[mode];
  const double kh = k * depth;
  if (mode == 0) {
    // (2kh + sinh 2kh) / (4k cosh^2 kh) = (2kh sech^2 kh + 2 tanh kh) / (4k), overflow-free.
    const double sech = 2.0 * std::exp(-kh) / (1.0 + std::exp(-2.0 * kh));
    return (2.0 * kh * sech * sech + 2.0 * std::tanh(kh)) / (4.0 * k);
  }
  const double c = std::cos(kh);
  return (2.0 * kh + std::sin(2.0 * kh)) / (4.0 * k * c * c);
}

double PartialWaveBasis::DepthIntegral(int mode) const {
  FLAPFARM_CHECK(mode >= 0 && mode <= evanescent_modes);
  const double k = wave_numbers[mode];
  if (mode == 0) return std::tanh(k * depth) / k;
  return std::tan(k * depth) / k;
}

PartialWaveBasis MakePartialWaveBasis(double omega, const Environment& environment, int max_order,
                                      int evanescent_modes) {
  if (!(omega > 0.0) || !std::isfinite(omega)) {
    throw InputError("", 0, "omega", "partial waves need omega > 0, got " + std::to_string(omega));
  }
  if (environment.IsDeep() || !(environment.depth_m > 0.0)) {
    throw InputError("", 0, "depth_m",
                     "the partial-wave interaction model needs a finite water depth > 0 (deep "
                     "water has a continuous evanescent spectrum), got " +
                         std::to_string(environment.depth_m));
  }
  if (max_order < 0 || evanescent_modes < 0) {
    throw InputError(
        "", 0, "max_order",
        "partial-wave truncation needs max_order >= 0 and evanescent_modes >= 0, got " +
            std::to_string(max_order) + " and " + std::to_string(evanescent_modes));
  }
  PartialWaveBasis basis;
  basis.omega = omega;
  basis.depth = environment.depth_m;
  basis.g = environment.g_m_s2;
  basis.max_order = max_order;
  basis.evanescent_modes = evanescent_modes;
  basis.wave_numbers.push_back(WaveNumber(omega, basis.depth, basis.g));
  for (double k : EvanescentWaveNumbers(omega, basis.depth, basis.g, evanescent_modes)) {
    basis.wave_numbers.push_back(k);
  }
  return basis;
}

Complex<double> RadialFunction(PartialWaveKind kind, int mode, int order, double x) {
  FLAPFARM_CHECK(x >= 0.0 && std::isfinite(x));
  FLAPFARM_CHECK(kind == PartialWaveKind::kRegular || x > 0.0);
  return RadialAnyOrder(kind, mode, order, x);
}

Complex<double> RadialFunctionDerivative(PartialWaveKind kind, int mode, int order, double x) {
  FLAPFARM_CHECK(x >= 0.0 && std::isfinite(x));
  FLAPFARM_CHECK(kind == PartialWaveKind::kRegular || x > 0.0);
  const Complex<double> below = RadialAnyOrder(kind, mode, order - 1, x);
  const Complex<double> above = RadialAnyOrder(kind, mode, order + 1, x);
  // C_n' = (C_{n-1} - C_{n+1}) / 2 for J, Y, H2 (A&S 9.1.27); I_n' = (I_{n-1} + I_{n+1}) / 2,
  // K_n' = -(K_{n-1} + K_{n+1}) / 2 (A&S 9.6.26).
  if (mode == 0) return 0.5 * (below - above);
  if (kind == PartialWaveKind::kRegular) return 0.5 * (below + above);
  return -0.5 * (below + above);
}

void PartialWave3d(const PartialWaveBasis& basis, PartialWaveKind kind, int mode, int order,
                   const Eigen::Vector3d& p, std::complex<double>* value,
                   Eigen::Vector3cd* gradient) {
  FLAPFARM_CHECK(value != nullptr && gradient != nullptr);
  const double r = std::hypot(p.x(), p.y());
  FLAPFARM_CHECK_MSG(r > 1e-9 * basis.depth, "a partial wave is evaluated on its axis");
  const double k = basis.wave_numbers[mode];
  const double c = p.x() / r, s = p.y() / r;
  const Complex<double> f = RadialFunction(kind, mode, order, k * r);
  const Complex<double> df = RadialFunctionDerivative(kind, mode, order, k * r);
  const std::complex<double> radial(f.re, f.im), radial_prime(df.re, df.im);
  const std::complex<double> angular =
      std::exp(std::complex<double>(0.0, order * std::atan2(s, c)));
  const double z = basis.DepthProfile(mode, p.z()), dz = basis.DepthProfileDerivative(mode, p.z());
  *value = z * radial * angular;
  const std::complex<double> d_r = z * k * radial_prime * angular;
  const std::complex<double> d_t = z * radial * angular * std::complex<double>(0.0, order / r);
  (*gradient)(0) = c * d_r - s * d_t;
  (*gradient)(1) = s * d_r + c * d_t;
  (*gradient)(2) = dz * radial * angular;
}

}  // namespace flapfarm::hydro
