#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "base/error.h"
#include "hydro/interaction/bem_characteristics.h"
#include "hydro/interaction/body_characteristics.h"
#include "hydro/mesh/mesh_generators.h"

namespace flapfarm::hydro {
namespace {

Environment TenMetres() {
  Environment env;
  env.depth_m = 10.0;
  return env;
}

TEST(BodyCharacteristics, TruncatingGivesTheCharacteristicsOfTheSmallerBasis) {
  const Environment env = TenMetres();
  const BodyCharacteristics big =
      BottomMountedCylinderCharacteristics(MakePartialWaveBasis(1.3, env, 8, 3), 1.5, env);
  const BodyCharacteristics small =
      BottomMountedCylinderCharacteristics(MakePartialWaveBasis(1.3, env, 4, 1), 1.5, env);
  const BodyCharacteristics cut = TruncateCharacteristics(big, 4, 1);
  EXPECT_EQ(cut.basis.Size(), small.basis.Size());
  EXPECT_EQ(cut.basis.wave_numbers, small.basis.wave_numbers);
  // The same numbers from the same formulas: exactly equal.
  EXPECT_EQ((cut.diffraction_transfer - small.diffraction_transfer).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((cut.force_transfer - small.force_transfer).cwiseAbs().maxCoeff(), 0.0);
}

TEST(BodyCharacteristics, TheBemCharacterisationRefusesAMeshOutsideItsCircleAndDeepWater) {
  const Environment env = TenMetres();
  BottomMountedCylinderGeometry geometry;
  geometry.radius_m = 1.0;
  geometry.water_depth_m = env.depth_m;
  geometry.panel_size_m = 1.0;
  Mesh mesh;
  mesh.bodies.push_back(MakeBottomMountedCylinder(geometry));
  EXPECT_NEAR(CircumscribingRadius(mesh), 1.0, 1e-12);
  const PartialWaveBasis basis = MakePartialWaveBasis(1.0, env, 2, 1);
  BemSummary summary;
  try {
    BodyCharacteristicsFromBem(mesh, {}, env, basis, 0.9, BemOptions{}, nullptr, &summary);
    FAIL() << "a mesh reaching beyond its circle was characterised";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("beyond the circumscribing radius"), std::string::npos)
        << e.what();
  }
  Environment deep = env;
  deep.depth_m = std::numeric_limits<double>::infinity();
  EXPECT_THROW(
      BodyCharacteristicsFromBem(mesh, {}, deep, basis, 1.1, BemOptions{}, nullptr, &summary),
      InputError);
  Environment other = env;
  other.depth_m = 12.0;  // not the basis's depth
  EXPECT_THROW(
      BodyCharacteristicsFromBem(mesh, {}, other, basis, 1.1, BemOptions{}, nullptr, &summary),
      InputError);
}

}  // namespace
}  // namespace flapfarm::hydro
