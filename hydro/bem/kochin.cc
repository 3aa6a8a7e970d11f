#include "hydro/bem/kochin.h"

#include <cmath>
#include <complex>

#include "base/check.h"
#include "hydro/bem/incident_wave.h"

namespace flapfarm::hydro {
namespace {

using Complex = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;

// int_{-h}^0 Z^2 dz [m].
double ProfileNorm(double k, double depth) {
  if (!std::isfinite(depth)) return 0.5 / k;
  return GroupToPhaseVelocityRatio(k, depth) * std::tanh(k * depth) / k;
}

}  // namespace

double GroupToPhaseVelocityRatio(double k, double depth) {
  if (!std::isfinite(depth)) return 0.5;
  const double x = 2.0 * k * depth;
  return 0.5 * (1.0 + (x > 700.0 ? 0.0 : x / std::sinh(x)));
}

KochinFunctions ComputeKochinFunctions(const Mesh& mesh, const std::vector<Mode>& modes,
                                       const Environment& env, const FrequencyResult& result,
                                       int angle_count) {
  FLAPFARM_CHECK(angle_count >= 8);
  const std::vector<WettedPanel> panels = WettedPanels(mesh, env.depth_m);
  const int nw = static_cast<int>(panels.size());
  const int nm = static_cast<int>(modes.size());
  const int nh = static_cast<int>(result.headings.size());
  FLAPFARM_CHECK_MSG(
      result.wetted_potential.rows() == nw && result.wetted_potential.cols() == nm + nh,
      "wetted_potential does not match the mesh and modes");
  const double omega = result.omega, g = env.g_m_s2;
  KochinFunctions out;
  out.omega = omega;
  out.headings = result.headings;
  // Normal derivatives on the body: n . u_j for radiation, -n . grad phi_I for diffraction.
  Eigen::MatrixXcd dphi_dn = Eigen::MatrixXcd::Zero(nw, nm + nh);
  for (int i = 0; i < nw; ++i) {
    for (int m = 0; m < nm; ++m) {
      if (modes[m].body == panels[i].body)
        dphi_dn(i, m) = NormalVelocity(modes[m], *panels[i].panel);
    }
  }
  for (int h = 0; h < nh; ++h) {
    const IncidentWave wave(omega, result.headings[h], env.depth_m, g);
    out.wave_number = wave.WaveNumber();
    for (int i = 0; i < nw; ++i) {
      const Panel& p = *panels[i].panel;
      dphi_dn(i, nm + h) = -p.normal.cast<Complex>().dot(wave.Velocity(p.centroid));
    }
  }
  if (nh == 0) out.wave_number = IncidentWave(omega, 0.0, env.depth_m, g).WaveNumber();
  const double k = out.wave_number;
  const Complex denominator = 2.0 * Complex(0.0, 1.0) * ProfileNorm(k, env.depth_m) *
                              std::sqrt(2.0 * kPi) * std::exp(Complex(0.0, -0.25 * kPi));
  // psi = phi_I(theta + pi) * omega / (i g): the plane wave coming from theta.
  const Complex to_psi = omega / Complex(0.0, g);
  auto kochin_at = [&](double theta) {
    const IncidentWave wave(omega, theta + kPi, env.depth_m, g);
    Eigen::VectorXcd psi(nw), dpsi(nw);
    for (int i = 0; i < nw; ++i) {
      const Panel& p = *panels[i].panel;
      psi(i) = to_psi * wave.Potential(p.centroid) * p.area;
      dpsi(i) = to_psi * p.normal.cast<Complex>().dot(wave.Velocity(p.centroid)) * p.area;
    }
    // sum_i (phi dpsi/dn - psi dphi/dn) A_i, for every column.
    const Eigen::RowVectorXcd row =
        dpsi.transpose() * result.wetted_potential - psi.transpose() * dphi_dn;
    return Eigen::RowVectorXcd(row / denominator);
  };
  out.radiation.resize(angle_count, nm);
  out.diffraction.resize(angle_count, nh);
  for (int a = 0; a < angle_count; ++a) {
    const double theta = 2.0 * kPi * a / angle_count;
    out.angles.push_back(theta);
    const Eigen::RowVectorXcd row = kochin_at(theta);
    out.radiation.row(a) = row.leftCols(nm);
    out.diffraction.row(a) = row.rightCols(nh);
  }
  out.radiation_forward.resize(nh, nm);
  out.diffraction_forward.resize(nh);
  for (int h = 0; h < nh; ++h) {
    const Eigen::RowVectorXcd row = kochin_at(result.headings[h]);
    out.radiation_forward.row(h) = row.leftCols(nm);
    out.diffraction_forward(h) = row(nm + h);
  }
  return out;
}

KochinFunctions TransformKochinModes(const KochinFunctions& kochin,
                                     const Eigen::MatrixXd& transform) {
  FLAPFARM_CHECK(transform.cols() == kochin.radiation.cols());
  KochinFunctions out = kochin;
  const Eigen::MatrixXcd t = transform.transpose().cast<Complex>();
  out.radiation = kochin.radiation * t;
  out.radiation_forward = kochin.radiation_forward * t;
  return out;
}

Eigen::MatrixXd DampingFromKochin(const KochinFunctions& kochin, const Environment& env) {
  const double k = kochin.wave_number, omega = kochin.omega;
  const double n = GroupToPhaseVelocityRatio(k, env.depth_m);
  const int count = static_cast<int>(kochin.angles.size());
  const double dtheta = 2.0 * kPi / count;
  // Trapezoid rule on the periodic grid (spectrally accurate).
  const Eigen::MatrixXcd gram = kochin.radiation.adjoint() * kochin.radiation;  // conj(G_i) G_j
  return env.rho_kg_m3 * omega * omega * omega * n / (env.g_m_s2 * k * k) * dtheta * gram.real();
}

}  // namespace flapfarm::hydro
