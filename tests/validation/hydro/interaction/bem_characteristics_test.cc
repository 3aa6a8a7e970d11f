// The interaction model's characteristics derived from flapfarm's BEM (McNatt et al. 2015;
// Fabregas Flavia et al. 2016), against the analytic ones of a bottom-mounted cylinder
// (MacCamy & Fuchs 1954 and its evanescent analogue, body_characteristics.h) and, through the
// interaction model, against Linton & Evans's (1990) exact cylinder-array solution.

#include "hydro/interaction/bem_characteristics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>

#include "hydro/interaction/body_characteristics.h"
#include "hydro/interaction/interaction_solver.h"
#include "hydro/interaction/linton_evans.h"
#include "hydro/mesh/mesh_generators.h"
#include "hydro/mesh/mesh_transform.h"
#include "hydro/waves/dispersion.h"

namespace flapfarm::hydro {
namespace {

using Cd = std::complex<double>;

constexpr double kRadius = 1.0;  // [m]
constexpr double kDepth = 4.0;   // [m]
constexpr double kPanel = 0.15;  // [m] as finite_depth_test.cc's MacCamy-Fuchs check: 1296 panels

Cd ToStd(const Complex<double>& z) { return {z.re, z.im}; }

struct CylinderCase {
  Environment env;
  PartialWaveBasis basis;
  BodyCharacteristics analytic, bem;
  BemSummary summary;
};

CylinderCase SolveCylinder(double ka, int max_order, int evanescent_modes) {
  CylinderCase c;
  c.env.depth_m = kDepth;
  const double omega = AngularFrequencyFromWaveNumber(ka / kRadius, kDepth, c.env.g_m_s2);
  c.basis = MakePartialWaveBasis(omega, c.env, max_order, evanescent_modes);
  c.analytic = BottomMountedCylinderCharacteristics(c.basis, kRadius, c.env);
  BottomMountedCylinderGeometry geometry;
  geometry.radius_m = kRadius;
  geometry.water_depth_m = kDepth;
  geometry.panel_size_m = kPanel;
  Mesh mesh;
  mesh.bodies.push_back(MakeBottomMountedCylinder(geometry));
  // Surge and sway as degrees of freedom, so the BEM's excitation gives the force transfer.
  const std::vector<Mode> rigid = RigidBodyModes(mesh, 0, Eigen::Vector3d::Zero());
  c.bem = BodyCharacteristicsFromBem(mesh, {rigid[0], rigid[1]}, c.env, c.basis, kRadius * 1.0001,
                                     BemOptions{}, nullptr, &c.summary);
  return c;
}

// At 0.15 m panels the BEM's MacCamy-Fuchs force is within 2 % (finite_depth_test.cc), and the
// DTM, a far-field quantity of the same potentials, carries the same discretisation error; it
// shrinks with the panels (measured 2026-12-24 at ka = 1, propagating block: 1.5 % at 0.25 m,
// 0.48 % at 0.15 m, 0.48 % at 0.125 m; coupling between depth modes, zero for the exact cylinder,
// 2.4 %, 0.69 %, 0.69 % of the block; forces 0.82 % worst at 0.15 m). 1.5 %: twice the worst.
constexpr double kMaxRelErrorDtm = 0.015;
constexpr double kMaxRelErrorForceTransfer = 0.015;

TEST(BemCharacteristics, CylinderDtmMatchesTheAnalyticOne) {
  for (double ka : {0.5, 1.0}) {
    const CylinderCase c = SolveCylinder(ka, 4, 2);
    ASSERT_EQ(c.summary.termination, Termination::kSuccess) << c.summary.BriefReport();
    const Eigen::MatrixXcd& a = c.analytic.diffraction_transfer;
    const Eigen::MatrixXcd& b = c.bem.diffraction_transfer;
    ASSERT_EQ(a.rows(), b.rows());
    // Each depth mode's block on its own scale (the evanescent entries are ~1e-2 of the
    // propagating ones).
    std::printf("ka = %.1f, %d panels + %d lid, %.2f s: per mode, max |B_bem - B| / max |B|\n", ka,
                c.summary.panel_count, c.summary.lid_panel_count, c.summary.wall_time_s);
    for (int m = 0; m < c.basis.ModeCount(); ++m) {
      const int o = c.basis.Index(m, -c.basis.max_order), w = c.basis.OrderCount();
      const double scale = a.block(o, o, w, w).cwiseAbs().maxCoeff();
      const double e = (b.block(o, o, w, w) - a.block(o, o, w, w)).cwiseAbs().maxCoeff() / scale;
      // Between depth modes the analytic DTM is zero (the cylinder spans the depth).
      double leak = 0.0;
      for (int m2 = 0; m2 < c.basis.ModeCount(); ++m2) {
        if (m2 == m) continue;
        const int o2 = c.basis.Index(m2, -c.basis.max_order);
        leak = std::max(leak, b.block(o2, o, w, w).cwiseAbs().maxCoeff() / scale);
      }
      std::printf("  mode %d: |B|max %.3e, error %.2e, coupling to other modes %.2e\n", m, scale, e,
                  leak);
      EXPECT_LT(e, kMaxRelErrorDtm) << "ka " << ka << " mode " << m;
      EXPECT_LT(leak, kMaxRelErrorDtm) << "ka " << ka << " mode " << m;
    }
    const Eigen::MatrixXcd& fa = c.analytic.force_transfer;
    const Eigen::MatrixXcd& fb = c.bem.force_transfer;
    ASSERT_EQ(fb.rows(), 2);
    for (int m = 0; m < c.basis.ModeCount(); ++m) {
      const int o = c.basis.Index(m, -c.basis.max_order), w = c.basis.OrderCount();
      const double scale = fa.middleCols(o, w).cwiseAbs().maxCoeff();
      const double e = (fb.middleCols(o, w) - fa.middleCols(o, w)).cwiseAbs().maxCoeff() / scale;
      std::printf("  force transfer mode %d: error %.2e of %.3e\n", m, e, scale);
      EXPECT_LT(e, kMaxRelErrorForceTransfer) << "ka " << ka << " mode " << m;
    }
  }
}

// The interaction model on the BEM cylinder's characteristics against Linton & Evans with the
// same truncation: the difference is the BEM's discretisation error of one cylinder (measured
// 0.70 % of the largest force at 0.15 m panels, 0.87 % at 0.25 m).
constexpr double kMaxRelErrorArrayFromBem = 0.015;

TEST(BemCharacteristics, CylinderArraysFromTheBemDtmMatchLintonEvans) {
  const double ka = 1.0;
  const CylinderCase c = SolveCylinder(ka, 6, 0);
  ASSERT_EQ(c.summary.termination, Termination::kSuccess) << c.summary.BriefReport();
  // The BEM body's circle is 1.0001 a; the interaction model needs only disjoint circles.
  const std::vector<BodyCharacteristics> types = {c.bem};
  const double k = c.basis.wave_numbers[0];
  double worst = 0.0;
  for (const std::vector<Eigen::Vector2d>& centres :
       {std::vector<Eigen::Vector2d>{{-2, 0}, {2, 0}},
        std::vector<Eigen::Vector2d>{{2, 2}, {-2, 2}, {-2, -2}, {2, -2}}}) {
    std::vector<ArrayBody<double>> bodies;
    for (const Eigen::Vector2d& p : centres) bodies.push_back({0, p.x(), p.y(), 0.0});
    const std::vector<double> headings = {0.0, M_PI / 4, M_PI / 2};
    ArraySolution<double> s;
    ASSERT_TRUE(SolveArray(types, bodies, headings, &s));
    for (int h = 0; h < 3; ++h) {
      const std::vector<CylinderForce> le = LintonEvansForces(
          k, kDepth, kRadius, centres, headings[h], 6, c.env.rho_kg_m3, c.env.g_m_s2);
      double scale = 0.0;
      for (const CylinderForce& f : le) scale = std::max({scale, std::abs(f.x), std::abs(f.y)});
      for (size_t b = 0; b < centres.size(); ++b) {
        const double e = std::max(std::abs(ToStd(s.excitation[b](0, h)) - le[b].x),
                                  std::abs(ToStd(s.excitation[b](1, h)) - le[b].y)) /
                         scale;
        worst = std::max(worst, e);
        EXPECT_LT(e, kMaxRelErrorArrayFromBem)
            << centres.size() << " cylinders, heading " << h << ", body " << b;
      }
    }
  }
  std::printf(
      "cylinder arrays (spacing 4a, ka = 1) from the BEM DTM against Linton & Evans: "
      "worst %.2e of the largest force\n",
      worst);
}

}  // namespace
}  // namespace flapfarm::hydro

namespace flapfarm::hydro {
namespace {

// flapfarm's full many-body BEM on Linton & Evans's arrays (2 and 4 cylinders, spacing 4a): the
// same exact solution, now through the BEM alone. The difference is the BEM's discretisation
// error, as for one cylinder (finite_depth_test.cc: < 2 % at 0.15 m panels). Measured 2026-12-24,
// worst over headings 0/45/90 deg and cylinders, relative to the largest force:
//   ka                  0.5      1.0      2.0
//   2 cyl, 0.15 m, lid  0.48 %   1.05 %   2.50 %
//   4 cyl, 0.25 m, lid  0.44 %   0.31 %   3.65 %
//   2 cyl, no lid                0.18 %   1.07 %
//   4 cyl, no lid                0.42 %   1.96 %
// The default interior lid (irregular-frequency removal) costs accuracy at ka = 2, as issue 14
// reports for one cylinder (1.4-1.8 % with the lid, 0.4 % without, on fine meshes): an open BEM
// question, not the interaction model's. Below the first irregular frequency (J0(ka) = 0, ka =
// 2.405) the lid is not needed, so ka = 2 is checked without it.
constexpr double kMaxRelErrorFullBem = 0.015;       // with the lid, ka <= 1: 3x the worst
constexpr double kMaxRelErrorFullBemNoLid = 0.025;  // without, ka <= 2: the 4-cylinder 0.25 m
                                                    // mesh's 1.96 % with a margin

void ExpectFullBemMatchesLintonEvans(const std::vector<Eigen::Vector2d>& centres, double panel,
                                     double ka, bool lid, double tolerance) {
  Environment env;
  env.depth_m = kDepth;
  const double k = ka / kRadius;
  const double omega = AngularFrequencyFromWaveNumber(k, kDepth, env.g_m_s2);
  BottomMountedCylinderGeometry geometry;
  geometry.radius_m = kRadius;
  geometry.water_depth_m = kDepth;
  geometry.panel_size_m = panel;
  Mesh mesh;
  std::vector<Mode> modes;
  for (size_t b = 0; b < centres.size(); ++b) {
    Body body = MakeBottomMountedCylinder(geometry, "cylinder" + std::to_string(b));
    TranslateBody(Eigen::Vector3d(centres[b].x(), centres[b].y(), 0.0), &body);
    mesh.bodies.push_back(body);
    const Eigen::Vector3d centre(centres[b].x(), centres[b].y(), 0.0);
    const std::vector<Mode> rigid = RigidBodyModes(mesh, static_cast<int>(b), centre);
    modes.push_back(rigid[0]);
    modes.push_back(rigid[1]);
  }
  const std::vector<double> headings = {0.0, M_PI / 4, M_PI / 2};
  FrequencyResult r;
  BemOptions options;
  options.remove_irregular_frequencies = lid;
  const BemSummary s = SolveFrequency(mesh, modes, env, omega, headings, options, &r);
  ASSERT_EQ(s.termination, Termination::kSuccess) << s.BriefReport();
  double worst = 0.0;
  for (int h = 0; h < 3; ++h) {
    const std::vector<CylinderForce> le =
        LintonEvansForces(k, kDepth, kRadius, centres, headings[h], 12, env.rho_kg_m3, env.g_m_s2);
    double scale = 0.0;
    for (const CylinderForce& f : le) scale = std::max({scale, std::abs(f.x), std::abs(f.y)});
    for (size_t b = 0; b < centres.size(); ++b) {
      const double e = std::max(std::abs(r.excitation(2 * b, h) - le[b].x),
                                std::abs(r.excitation(2 * b + 1, h) - le[b].y)) /
                       scale;
      worst = std::max(worst, e);
      EXPECT_LT(e, tolerance) << centres.size() << " cylinders, ka " << ka << ", heading " << h
                              << ", body " << b;
    }
  }
  std::printf(
      "%zu cylinders, ka = %.1f, %.2f m panels (%d + %d lid), %.1f s: full BEM against "
      "Linton & Evans, worst %.2e of the largest force\n",
      centres.size(), ka, panel, s.panel_count, s.lid_panel_count, s.wall_time_s, worst);
}

const std::vector<Eigen::Vector2d> kPair = {{-2, 0}, {2, 0}};
const std::vector<Eigen::Vector2d> kSquare = {{2, 2}, {-2, 2}, {-2, -2}, {2, -2}};

TEST(CylinderArrays, FullBemWithItsDefaultLidMatchesLintonEvansUpToKaOne) {
  for (double ka : {0.5, 1.0}) {
    ExpectFullBemMatchesLintonEvans(kPair, 0.15, ka, true, kMaxRelErrorFullBem);
    ExpectFullBemMatchesLintonEvans(kSquare, 0.25, ka, true, kMaxRelErrorFullBem);
  }
}

// Issue 14's acceptance, 0.5 % against Linton & Evans, on a finer mesh: two cylinders at 0.1 m
// panels (5120), measured 2026-12-24 without the lid 0.16 % (ka = 1) and 0.44 % (ka = 2); with
// the default lid 0.71 % and 1.60 %, the lid's error issue 14 reports (not fixed here).
TEST(CylinderArrays, FullBemOnAFineMeshWithoutTheLidIsWithinHalfAPercentOfLintonEvans) {
  constexpr double kMaxRelErrorIssue14 = 0.005;
  for (double ka : {1.0, 2.0}) {
    ExpectFullBemMatchesLintonEvans(kPair, 0.1, ka, false, kMaxRelErrorIssue14);
  }
}

TEST(CylinderArrays, FullBemWithoutTheLidMatchesLintonEvansUpToKaTwo) {
  for (double ka : {1.0, 2.0}) {
    ExpectFullBemMatchesLintonEvans(kPair, 0.15, ka, false, kMaxRelErrorFullBemNoLid);
    ExpectFullBemMatchesLintonEvans(kSquare, 0.25, ka, false, kMaxRelErrorFullBemNoLid);
  }
}

}  // namespace
}  // namespace flapfarm::hydro
