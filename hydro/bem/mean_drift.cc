#include "hydro/bem/mean_drift.h"

#include <cmath>
#include <complex>

#include "base/check.h"
#include "base/error.h"

namespace flapfarm::hydro {
namespace {

using StdComplex = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;
constexpr int kFineGridPoints = 2000;

}  // namespace

DriftQuadraticForm MeanDriftQuadraticForm(const KochinFunctions& kochin, int heading,
                                          const Environment& env) {
  FLAPFARM_CHECK(heading >= 0 && heading < static_cast<int>(kochin.headings.size()));
  const int nm = static_cast<int>(kochin.radiation.cols());
  const int count = static_cast<int>(kochin.angles.size());
  const double omega = kochin.omega, k = kochin.wave_number, g = env.g_m_s2;
  const double n = GroupToPhaseVelocityRatio(k, env.depth_m);
  const StdComplex c0(0.0, -omega / g), i_omega(0.0, omega);
  // F(theta) = a(theta) v, a = c0 (G_D, i omega G_1, ..., i omega G_M).
  auto row = [&](const StdComplex& gd, const Eigen::RowVectorXcd& gr) {
    Eigen::RowVectorXcd a(nm + 1);
    a(0) = c0 * gd;
    a.tail(nm) = c0 * i_omega * gr;
    return a;
  };
  const double dtheta = 2.0 * kPi / count;
  Eigen::MatrixXcd sx = Eigen::MatrixXcd::Zero(nm + 1, nm + 1), sy = sx;
  for (int t = 0; t < count; ++t) {
    const Eigen::RowVectorXcd a = row(kochin.diffraction(t, heading), kochin.radiation.row(t));
    const Eigen::MatrixXcd aa = a.adjoint() * a;  // |F|^2 = v^H a^H a v
    sx += dtheta * std::cos(kochin.angles[t]) * aa;
    sy += dtheta * std::sin(kochin.angles[t]) * aa;
  }
  const double beta = kochin.headings[heading];
  const Eigen::RowVectorXcd ab =
      row(kochin.diffraction_forward(heading), kochin.radiation_forward.row(heading));
  // Re{conj(a_beta v) e^{i pi/4}} = Re{v^H p v}, p = conj(a_beta)^T e^{i pi/4} e_0^T (v_0 = 1).
  Eigen::MatrixXcd p = Eigen::MatrixXcd::Zero(nm + 1, nm + 1);
  p.col(0) = ab.adjoint() * std::exp(StdComplex(0.0, 0.25 * kPi));
  const Eigen::MatrixXcd p_sym = 0.5 * (p + p.adjoint());
  const double scale = -env.rho_kg_m3 * g * n / (2.0 * k);
  const double cross = 2.0 * std::sqrt(2.0 * kPi);
  DriftQuadraticForm q;
  q.qx = scale * (sx + cross * std::cos(beta) * p_sym);
  q.qy = scale * (sy + cross * std::sin(beta) * p_sym);
  return q;
}

Eigen::Vector2d MeanDriftForce(const KochinFunctions& kochin, int heading,
                               const Eigen::VectorXcd& xi, const Environment& env) {
  const int nm = static_cast<int>(kochin.radiation.cols());
  FLAPFARM_CHECK(xi.size() == 0 || xi.size() == nm);
  const DriftQuadraticForm q = MeanDriftQuadraticForm(kochin, heading, env);
  std::vector<hydro::Complex<double>> x(xi.size());
  for (int j = 0; j < xi.size(); ++j) x[j] = {xi(j).real(), xi(j).imag()};
  auto dense = [](const Eigen::MatrixXcd& m) {
    DenseMatrix<hydro::Complex<double>> out(static_cast<int>(m.rows()), static_cast<int>(m.cols()));
    for (int i = 0; i < out.rows; ++i)
      for (int j = 0; j < out.cols; ++j) out(i, j) = {m(i, j).real(), m(i, j).imag()};
    return out;
  };
  return Eigen::Vector2d(DriftQuadraticValue(dense(q.qx), x), DriftQuadraticValue(dense(q.qy), x));
}

IrregularDriftSummary IrregularMeanDrift(const std::vector<double>& omegas,
                                         const std::vector<double>& drift,
                                         const WaveSpectrum& spectrum) {
  if (omegas.size() < 2 || omegas.size() != drift.size()) {
    throw InputError("", 0, "omegas",
                     "expected >= 2 frequencies with one drift value each, got " +
                         std::to_string(omegas.size()) + " and " + std::to_string(drift.size()));
  }
  for (size_t i = 0; i < omegas.size(); ++i) {
    if (!(omegas[i] > 0.0) || (i > 0 && !(omegas[i] > omegas[i - 1])) || !std::isfinite(drift[i])) {
      throw InputError("", 0, "omegas",
                       "expected strictly increasing frequencies > 0 rad/s and finite drift "
                       "values; entry " +
                           std::to_string(i) + " breaks it");
    }
  }
  IrregularDriftSummary out;
  const double lo = omegas.front(), hi = omegas.back();
  double integral = 0.0, covered = 0.0;
  size_t seg = 0;
  double prev_w = lo, prev_sd = 0.0, prev_s = 0.0;
  for (int i = 0; i < kFineGridPoints; ++i) {
    const double w = lo + (hi - lo) * i / (kFineGridPoints - 1);
    while (seg + 2 < omegas.size() && w > omegas[seg + 1]) ++seg;
    const double t = (w - omegas[seg]) / (omegas[seg + 1] - omegas[seg]);
    const double d = (1.0 - t) * drift[seg] + t * drift[seg + 1];
    const double s = spectrum.Density(w);
    if (i > 0) {
      integral += 0.5 * (w - prev_w) * (s * d + prev_sd);
      covered += 0.5 * (w - prev_w) * (s + prev_s);
    }
    prev_w = w, prev_sd = s * d, prev_s = s;
  }
  out.mean_force_n = 2.0 * integral;
  const std::vector<double> grid = OmegaGridAroundPeak(spectrum.tp_s(), 4000);
  const double m0 = SpectralMoment(grid, spectrum.Density(grid), 0);
  out.covered_energy_fraction = m0 > 0.0 ? covered / m0 : 0.0;
  return out;
}

}  // namespace flapfarm::hydro
