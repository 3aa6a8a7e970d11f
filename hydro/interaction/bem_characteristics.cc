#include "hydro/interaction/bem_characteristics.h"

#include <cmath>
#include <complex>
#include <sstream>

#include "base/check.h"
#include "base/error.h"

namespace flapfarm::hydro {

namespace {

using Cd = std::complex<double>;

}  // namespace

double CircumscribingRadius(const Mesh& mesh) {
  double r = 0.0;
  for (const Body& b : mesh.bodies) {
    for (const Panel& p : b.panels) {
      for (int k = 0; k < p.vertex_count; ++k) {
        r = std::max(r, std::hypot(p.vertices[k].x(), p.vertices[k].y()));
      }
    }
  }
  return r;
}

BodyCharacteristics BodyCharacteristicsFromBem(const Mesh& mesh, const std::vector<Mode>& modes,
                                               const Environment& environment,
                                               const PartialWaveBasis& basis, double radius_m,
                                               const BemOptions& options, BemCache* cache,
                                               BemSummary* summary) {
  FLAPFARM_CHECK(summary != nullptr);
  if (environment.IsDeep() || environment.depth_m != basis.depth || environment.g_m_s2 != basis.g) {
    throw InputError("", 0, "environment",
                     "the partial-wave basis and the BEM environment differ (depth or g)");
  }
  const double reach = CircumscribingRadius(mesh);
  if (reach > radius_m) {
    std::ostringstream m;
    m << "the mesh reaches " << reach << " m from the z axis, beyond the circumscribing radius "
      << radius_m << " m";
    throw InputError("", 0, "radius_m", m.str());
  }
  const int size = basis.Size();
  std::vector<IncidentField> fields;
  for (int m = 0; m < basis.ModeCount(); ++m) {
    for (int n = -basis.max_order; n <= basis.max_order; ++n) {
      fields.push_back(
          [&basis, m, n](const Eigen::Vector3d& x, Cd* potential, Eigen::Vector3cd* velocity) {
            PartialWave3d(basis, PartialWaveKind::kRegular, m, n, x, potential, velocity);
          });
    }
  }
  FrequencyResult result;
  *summary = SolveFrequencyForIncidentFields(mesh, modes, environment, basis.omega, fields, options,
                                             cache, &result);
  BodyCharacteristics c;
  c.basis = basis;
  c.radius_m = radius_m;
  if (summary->termination != Termination::kSuccess) return c;
  const int nm = static_cast<int>(modes.size());
  for (const Mode& mode : modes) c.force_names.push_back(mode.name);

  const std::vector<WettedPanel> panels = WettedPanels(mesh, environment.depth_m);
  const int nw = static_cast<int>(panels.size());
  FLAPFARM_CHECK(result.wetted_potential.rows() == nw &&
                 result.wetted_potential.cols() == nm + size);
  // Normal derivatives on S: n . u_q for radiation, -n . grad psi for the incident wave.
  Eigen::MatrixXcd dphi_dn = Eigen::MatrixXcd::Zero(nw, nm + size);
  for (int i = 0; i < nw; ++i) {
    for (int q = 0; q < nm; ++q) {
      if (modes[q].body == panels[i].body)
        dphi_dn(i, q) = NormalVelocity(modes[q], *panels[i].panel);
    }
    for (int f = 0; f < size; ++f) {
      Cd potential;
      Eigen::Vector3cd velocity;
      fields[f](panels[i].panel->centroid, &potential, &velocity);
      dphi_dn(i, nm + f) = -panels[i].panel->normal.cast<Cd>().dot(velocity);
    }
  }
  // Outgoing coefficient (m, p) of every solved potential, from the regular wave (m, -p).
  Eigen::MatrixXcd coefficients(size, nm + size);
  for (int m = 0; m < basis.ModeCount(); ++m) {
    const double norm = basis.DepthNorm(m);
    for (int p = -basis.max_order; p <= basis.max_order; ++p) {
      const Cd factor = m == 0 ? ((p % 2 == 0) ? 1.0 : -1.0) / (Cd(0.0, 4.0) * norm)
                               : Cd(1.0 / (2.0 * M_PI * norm));
      Eigen::VectorXcd psi(nw), dpsi_dn(nw);
      for (int i = 0; i < nw; ++i) {
        const Panel& panel = *panels[i].panel;
        Cd value;
        Eigen::Vector3cd gradient;
        PartialWave3d(basis, PartialWaveKind::kRegular, m, -p, panel.centroid, &value, &gradient);
        psi(i) = value * panel.area;
        dpsi_dn(i) = panel.normal.cast<Cd>().dot(gradient) * panel.area;
      }
      coefficients.row(basis.Index(m, p)) =
          factor * (dpsi_dn.transpose() * result.wetted_potential - psi.transpose() * dphi_dn);
    }
  }
  c.diffraction_transfer = coefficients.rightCols(size);
  c.force_transfer = result.excitation;  // M x D
  if (nm > 0) {
    c.radiation = coefficients.leftCols(nm);
    c.added_mass = result.added_mass;
    c.damping = result.damping;
  }
  return c;
}

}  // namespace flapfarm::hydro
