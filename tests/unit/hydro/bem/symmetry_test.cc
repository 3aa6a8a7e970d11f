// The y = 0 symmetry of SolveFrequency: the symmetric and antisymmetric half problems give the
// full solve's coefficients, for symmetric and antisymmetric modes, oblique headings, two
// bodies, lids and finite depth.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hydro/bem/bem_solver.h"
#include "hydro/mesh/mesh_generators.h"
#include "hydro/mesh/mesh_transform.h"

namespace flapfarm::hydro {
namespace {

// Both paths do the same arithmetic in a different order: only rounding separates them.
constexpr double kMaxRelDifference = 1e-10;

double RelativeDifference(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(a.cwiseAbs().maxCoeff(), 1e-300);
}

void ExpectSymmetricSolveEqualsFullSolve(const Mesh& mesh, const std::vector<Mode>& modes,
                                         const Environment& env, bool expect_lid,
                                         bool expect_x_symmetry = true) {
  const std::vector<double> headings = {0.0, 0.5, 2.0};
  const double omega = 1.1;
  BemOptions full_options, half_options;
  full_options.use_symmetry = false;
  FrequencyResult full, half;
  const BemSummary sf = SolveFrequency(mesh, modes, env, omega, headings, full_options, &full);
  const BemSummary sh = SolveFrequency(mesh, modes, env, omega, headings, half_options, &half);
  ASSERT_EQ(sf.termination, Termination::kSuccess) << sf.BriefReport();
  ASSERT_EQ(sh.termination, Termination::kSuccess) << sh.BriefReport();
  EXPECT_FALSE(sf.used_symmetry);
  EXPECT_TRUE(sh.used_symmetry);
  EXPECT_EQ(sh.used_x_symmetry, expect_x_symmetry);
  // The y = 0 half problems alone (no x = const plane) give the same too.
  BemOptions y_only = half_options;
  y_only.use_x_symmetry = false;
  FrequencyResult y_half;
  const BemSummary sy = SolveFrequency(mesh, modes, env, omega, headings, y_only, &y_half);
  ASSERT_EQ(sy.termination, Termination::kSuccess) << sy.BriefReport();
  EXPECT_TRUE(sy.used_symmetry);
  EXPECT_FALSE(sy.used_x_symmetry);
  EXPECT_LT(RelativeDifference(full.excitation, y_half.excitation), kMaxRelDifference);
  EXPECT_LT(RelativeDifference(full.damping.cast<std::complex<double>>(),
                               y_half.damping.cast<std::complex<double>>()),
            kMaxRelDifference);
  EXPECT_EQ(sh.lid_panel_count > 0, expect_lid);
  EXPECT_LT(RelativeDifference(full.added_mass.cast<std::complex<double>>(),
                               half.added_mass.cast<std::complex<double>>()),
            kMaxRelDifference);
  EXPECT_LT(RelativeDifference(full.damping.cast<std::complex<double>>(),
                               half.damping.cast<std::complex<double>>()),
            kMaxRelDifference);
  EXPECT_LT(RelativeDifference(full.excitation, half.excitation), kMaxRelDifference);
  EXPECT_LT(RelativeDifference(full.diffraction, half.diffraction), kMaxRelDifference);
  EXPECT_LT(RelativeDifference(full.haskind, half.haskind), kMaxRelDifference);
}

TEST(BemSymmetry, HalfProblemsEqualTheFullSolveForSixRigidModesAndObliqueWaves) {
  HemisphereGeometry g;
  g.radius_m = 1.0;
  g.panel_size_m = 0.35;
  g.add_lid = true;
  Mesh mesh;
  mesh.bodies.push_back(MakeFloatingHemisphere(g));
  const std::vector<Mode> modes = RigidBodyModes(mesh, 0, Eigen::Vector3d(0.1, 0.0, -0.2));
  Environment env;
  env.depth_m = std::numeric_limits<double>::infinity();
  ExpectSymmetricSolveEqualsFullSolve(mesh, modes, env, /*expect_lid=*/true);
}

TEST(BemSymmetry, HalfProblemsEqualTheFullSolveForTwoBodiesInFiniteDepth) {
  FlapGeometry fg;
  fg.panel_size_m = 2.0;
  Mesh mesh = MeshOf(MakeFlapPair(fg, 10.0));
  std::vector<Mode> modes = {HingePitchMode(mesh, 0, -5.0, -fg.hinge_depth_m),
                             HingePitchMode(mesh, 1, 5.0, -fg.hinge_depth_m)};
  for (const Mode& m : RigidBodyModes(mesh, 1, Eigen::Vector3d(5.0, 0.0, -3.0))) {
    if (m.kind == ModeKind::kSway || m.kind == ModeKind::kYaw) modes.push_back(m);
  }
  Environment env;
  env.depth_m = 20.0;
  // The flaps carry their generator's default waterplane lids (symmetric too).
  ExpectSymmetricSolveEqualsFullSolve(mesh, modes, env, /*expect_lid=*/true);
}

TEST(BemSymmetry, TwoFlapsOffTheOriginAndANonSymmetricPairAreSolvedRight) {
  FlapGeometry fg;
  fg.panel_size_m = 2.0;
  // The pair's fore-aft mirror plane at x = 7, not 0.
  Mesh mesh;
  for (FlapMesh& f : MakeFlapPair(fg, 12.0)) {
    mesh.bodies.push_back(PlacedCopy(f.body, 7.0, f.body.name));
  }
  const std::vector<Mode> modes = {HingePitchMode(mesh, 0, 1.0, -fg.hinge_depth_m),
                                   HingePitchMode(mesh, 1, 13.0, -fg.hinge_depth_m)};
  Environment env;
  env.depth_m = std::numeric_limits<double>::infinity();
  // The generated flaps carry their default waterplane lids, so the quarter problems are checked
  // with lid unknowns too.
  ExpectSymmetricSolveEqualsFullSolve(mesh, modes, env, /*expect_lid=*/true);
  // A thinner back flap: symmetric about y = 0 only.
  FlapGeometry thin = fg;
  thin.thickness_m = 1.2;
  Mesh mixed;
  mixed.bodies.push_back(PlacedFlap(MakeFlap(fg), -6.0, "front_flap").body);
  mixed.bodies.push_back(PlacedFlap(MakeFlap(thin), 6.0, "back_flap").body);
  const std::vector<Mode> mixed_modes = {HingePitchMode(mixed, 0, -6.0, -fg.hinge_depth_m),
                                         HingePitchMode(mixed, 1, 6.0, -fg.hinge_depth_m)};
  ExpectSymmetricSolveEqualsFullSolve(mixed, mixed_modes, env, /*expect_lid=*/true,
                                      /*expect_x_symmetry=*/false);
}

// The optimise study's directional surrogate mirrors the BEM's headings: a pair symmetric about
// y = 0 (pitch about hinges along y) is excited alike by waves at beta and at -beta.
TEST(BemSymmetry, AFlapPairIsExcitedAlikeAtBetaAndMinusBeta) {
  FlapGeometry fg;
  fg.panel_size_m = 2.0;
  Mesh mesh;
  for (FlapMesh& f : MakeFlapPair(fg, 20.0)) mesh.bodies.push_back(f.body);
  const std::vector<Mode> modes = {HingePitchMode(mesh, 0, -10.0, -fg.hinge_depth_m),
                                   HingePitchMode(mesh, 1, 10.0, -fg.hinge_depth_m)};
  Environment env;
  env.depth_m = 70.0;
  const std::vector<double> headings = {0.5, -0.5, 1.2, -1.2};
  BemOptions options;
  options.use_symmetry = false;  // the whole mesh, so the mirror is not built in
  FrequencyResult r;
  const BemSummary s = SolveFrequency(mesh, modes, env, 0.7, headings, options, &r);
  ASSERT_EQ(s.termination, Termination::kSuccess) << s.BriefReport();
  for (int h = 0; h < 4; h += 2) {
    EXPECT_LT(RelativeDifference(r.excitation.col(h), r.excitation.col(h + 1)), kMaxRelDifference)
        << "heading " << headings[h];
  }
}

TEST(BemSymmetry, AnAsymmetricMeshIsSolvedWhole) {
  FlapGeometry fg;
  fg.panel_size_m = 2.0;
  Mesh mesh;
  mesh.bodies.push_back(PlacedCopy(MakeFlap(fg).body, 0.0, "flap"));
  mesh.bodies[0].panels.pop_back();  // no longer symmetric (and no longer closed: fine here)
  Environment env;
  env.depth_m = std::numeric_limits<double>::infinity();
  FrequencyResult r;
  const BemSummary s =
      SolveFrequency(mesh, {HingePitchMode(mesh, 0, 0.0, -8.9)}, env, 1.0, {0.0}, BemOptions{}, &r);
  ASSERT_EQ(s.termination, Termination::kSuccess) << s.BriefReport();
  EXPECT_FALSE(s.used_symmetry);
}

// Issue 13: the quarter and half problems are solved side by side on two threads; the results
// are the same bit for bit as on one thread (each problem's arithmetic does not change), so a
// cached block does not depend on the thread count (hydro/database's cache ignores it).
TEST(BemSymmetry, QuarterAndHalfProblemsGiveTheSameBitsOnOneAndTwoThreads) {
  FlapGeometry fg;
  fg.panel_size_m = 2.0;
  const Mesh mesh = MeshOf(MakeFlapPair(fg, 10.0));
  const std::vector<Mode> modes = {HingePitchMode(mesh, 0, -5.0, -fg.hinge_depth_m),
                                   HingePitchMode(mesh, 1, 5.0, -fg.hinge_depth_m)};
  for (const double depth : {20.0, std::numeric_limits<double>::infinity()}) {
    for (const bool x_planes : {true, false}) {
      Environment env;
      env.depth_m = depth;
      BemOptions one, two;
      one.threads = 1;
      two.threads = 2;
      one.use_x_symmetry = two.use_x_symmetry = x_planes;
      FrequencyResult r1, r2;
      const BemSummary s1 = SolveFrequency(mesh, modes, env, 1.1, {0.0, 0.5}, one, &r1);
      const BemSummary s2 = SolveFrequency(mesh, modes, env, 1.1, {0.0, 0.5}, two, &r2);
      ASSERT_EQ(s1.termination, Termination::kSuccess) << s1.BriefReport();
      ASSERT_EQ(s2.termination, Termination::kSuccess) << s2.BriefReport();
      EXPECT_TRUE(s2.used_symmetry);
      EXPECT_EQ(s2.used_x_symmetry, x_planes);
      EXPECT_EQ(r1.added_mass, r2.added_mass) << "depth " << depth << ", x planes " << x_planes;
      EXPECT_EQ(r1.damping, r2.damping) << "depth " << depth << ", x planes " << x_planes;
      EXPECT_EQ(r1.excitation, r2.excitation) << "depth " << depth << ", x planes " << x_planes;
      EXPECT_EQ(s1.reciprocal_condition, s2.reciprocal_condition);
    }
  }
}

}  // namespace
}  // namespace flapfarm::hydro
