// The interaction model feeding the one system model (array_coefficients.h): the absorbed power
// of a three-flap layout from the interaction model's coefficients against the same from the
// full BEM's, and its exact gradient with respect to the flaps' positions.

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hydro/bem/bem_solver.h"
#include "hydro/interaction/array_coefficients.h"
#include "hydro/interaction/bem_characteristics.h"
#include "hydro/mesh/mesh_io.h"
#include "hydro/mesh/mesh_transform.h"
#include "opt/jet_traits.h"

namespace flapfarm::hydro {
namespace {

constexpr double kHingeDepth = 8.9;  // [m] the reference flap's hinge (DESIGN.md)
constexpr double kOmega = 0.8;       // [rad/s]
constexpr double kHeading = 0.3;     // [rad]

Body CoarseFlap() {
  return ReadMeshFile(std::string(FLAPFARM_TEST_DATA_DIR) +
                      "/reference/peers_single_flap/meshes/flap_coarse_x0.gdf");
}

Environment SeventyMetres() {
  Environment env;
  env.depth_m = 70.0;
  return env;
}

BodyCharacteristics FlapCharacteristics() {
  const Environment env = SeventyMetres();
  Mesh single;
  single.bodies.push_back(CoarseFlap());
  BemSummary summary;
  const BodyCharacteristics c = BodyCharacteristicsFromBem(
      single, {HingePitchMode(single, 0, 0.0, -kHingeDepth)}, env,
      MakePartialWaveBasis(kOmega, env, 8, 10), CircumscribingRadius(single) * 1.0001, BemOptions{},
      nullptr, &summary);
  EXPECT_EQ(summary.termination, Termination::kSuccess) << summary.BriefReport();
  return c;
}

const std::vector<Eigen::Vector2d> kPositions = {{0.0, 0.0}, {27.0, 11.0}, {-7.0, 31.0}};

template <typename T>
std::vector<T> AbsorbedPower(const SystemCoefficients<T>& c) {
  const FlapArray array = FlapArray::Uniform(3, FlapProperties{}, PtoSettings{});
  const SystemMechanics<T> m = FixedPlatformMechanics<T>(array, SeventyMetres());
  SystemSolution<T> s;
  EXPECT_TRUE(SolveSystemEquation(c, m, 1.0, {}, std::vector<T>(3, T(0.0)), &s));
  return s.absorbed_power_w;
}

TEST(ArrayResponse, PowerFromTheInteractionModelMatchesTheFullBem) {
  // Measured 2026-12-24: -0.12 %, +0.13 %, +0.002 % for the three flaps; issue 14's 1 % for the
  // coefficients (flap_array_test.cc) is kept for the power they give.
  constexpr double kMaxRelErrorPower = 0.01;
  const BodyCharacteristics flap = FlapCharacteristics();
  std::vector<ArrayBody<double>> bodies;
  for (const Eigen::Vector2d& p : kPositions) bodies.push_back({0, p.x(), p.y(), 0.0});
  SystemCoefficients<double> from_interaction;
  ASSERT_TRUE(ArraySystemCoefficients({flap}, bodies, kHeading, &from_interaction));

  Mesh array;
  std::vector<Mode> modes;
  for (size_t b = 0; b < kPositions.size(); ++b) {
    Body copy = CoarseFlap();
    copy.name = "flap" + std::to_string(b);
    TranslateBody(Eigen::Vector3d(kPositions[b].x(), kPositions[b].y(), 0.0), &copy);
    array.bodies.push_back(copy);
    modes.push_back(HingePitchMode(array, static_cast<int>(b), kPositions[b].x(), -kHingeDepth));
  }
  FrequencyResult r;
  const BemSummary s =
      SolveFrequency(array, modes, SeventyMetres(), kOmega, {kHeading}, BemOptions{}, &r);
  ASSERT_EQ(s.termination, Termination::kSuccess) << s.BriefReport();
  HydroCoefficients h;
  h.omega = kOmega;
  h.added_mass = r.added_mass;
  h.radiation_damping = r.damping;
  h.excitation = r.excitation.col(0);
  const std::vector<double> p_interaction = AbsorbedPower(from_interaction);
  const std::vector<double> p_bem = AbsorbedPower(ToSystemCoefficients<double>(h));
  for (int i = 0; i < 3; ++i) {
    std::printf(
        "flap %d: absorbed power per unit amplitude %.6e W (interaction) %.6e W (full "
        "BEM), %+.3f %%\n",
        i, p_interaction[i], p_bem[i], 100 * (p_interaction[i] / p_bem[i] - 1));
    EXPECT_NEAR(p_interaction[i] / p_bem[i], 1.0, kMaxRelErrorPower) << "flap " << i;
  }
}

TEST(ArrayResponse, PowerGradientWithRespectToPositionsMatchesFiniteDifferences) {
  // Central differences with a 1e-4 m step on a power that varies over ~10 m: truncation
  // ~1e-10 relative, rounding ~1e-12; 1e-6 of P / (10 m) per metre is wide.
  constexpr double kMaxRelErrorFiniteDifference = 1e-6;
  using Jet = ceres::Jet<double, 6>;
  const BodyCharacteristics flap = FlapCharacteristics();
  std::vector<ArrayBody<Jet>> jets;
  for (int b = 0; b < 3; ++b) {
    jets.push_back({0, Jet(kPositions[b].x(), 2 * b), Jet(kPositions[b].y(), 2 * b + 1), Jet(0.0)});
  }
  SystemCoefficients<Jet> cj;
  ASSERT_TRUE(ArraySystemCoefficients({flap}, jets, kHeading, &cj));
  Jet total(0.0);
  for (const Jet& p : AbsorbedPower(cj)) total += p;
  auto power_at = [&](int k, double step) {
    std::vector<ArrayBody<double>> bodies;
    for (int b = 0; b < 3; ++b) bodies.push_back({0, kPositions[b].x(), kPositions[b].y(), 0.0});
    if (k % 2 == 0) {
      bodies[k / 2].x += step;
    } else {
      bodies[k / 2].y += step;
    }
    SystemCoefficients<double> c;
    EXPECT_TRUE(ArraySystemCoefficients({flap}, bodies, kHeading, &c));
    double sum = 0.0;
    for (double p : AbsorbedPower(c)) sum += p;
    return sum;
  };
  const double h = 1e-4;
  double worst = 0.0;
  for (int k = 0; k < 6; ++k) {
    const double fd = (power_at(k, h) - power_at(k, -h)) / (2 * h);
    worst = std::max(worst, std::abs(total.v[k] - fd) / (total.a / 10.0));
    std::printf("dP/d%s%d: %.6e W/m exact, %.6e W/m finite differences\n", k % 2 ? "y" : "x", k / 2,
                total.v[k], fd);
  }
  EXPECT_LT(worst, kMaxRelErrorFiniteDifference);
  // Moving the whole layout only shifts the incident wave's phase: the power cannot change, so
  // the gradients along x (and along y) sum to zero, to the rounding of the Jet arithmetic.
  constexpr double kMaxRelTranslationGradient = 1e-8;
  for (int axis = 0; axis < 2; ++axis) {
    double sum = 0.0, largest = 0.0;
    for (int b = 0; b < 3; ++b) {
      sum += total.v[2 * b + axis];
      largest = std::max(largest, std::abs(total.v[2 * b + axis]));
    }
    EXPECT_LT(std::abs(sum), kMaxRelTranslationGradient * largest) << "axis " << axis;
  }
}

}  // namespace
}  // namespace flapfarm::hydro
