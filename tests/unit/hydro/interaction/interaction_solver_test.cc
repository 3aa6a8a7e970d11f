#include "hydro/interaction/interaction_solver.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>

#include "base/error.h"
#include "hydro/interaction/body_characteristics.h"
#include "hydro/interaction/linton_evans.h"
#include "hydro/waves/dispersion.h"
#include "opt/jet_traits.h"

namespace flapfarm::hydro {
namespace {

using Cd = std::complex<double>;

constexpr double kRadius = 1.0;  // [m] cylinder radius a
constexpr double kDepth = 4.0;   // [m] h = 4a: kh from 1 to 8 over ka = 0.25..2
// The interaction model with the analytic cylinder DTM and Linton & Evans's system are the same
// algebra written twice (their A^k_n Z_n are the scattered coefficients): with the same
// truncation they agree to the rounding of two LU solves of condition ~1e3.
constexpr double kMaxRelErrorSameTruncation = 1e-10;
// One isolated cylinder: only n = +-1 push sideways and nothing couples orders, so the
// interaction model gives MacCamy & Fuchs's force to rounding.
constexpr double kMaxRelErrorIsolated = 1e-12;
// Energy conservation of the fixed array's scattered field (optical theorem), with a
// 256-point trapezoid rule in angle (exponentially accurate for the band-limited far field).
constexpr double kMaxRelErrorEnergy = 1e-9;
// Jets against central differences, step 1e-6 of the spacing.
constexpr double kMaxRelErrorFiniteDifference = 1e-6;

Environment CylinderSea() {
  Environment env;
  env.depth_m = kDepth;
  return env;
}

double OmegaForKa(double ka, const Environment& env) {
  return AngularFrequencyFromWaveNumber(ka / kRadius, env.depth_m, env.g_m_s2);
}

// MacCamy & Fuchs (1954), Beach Erosion Board Tech. Memo 69: |F| per unit wave amplitude on a
// bottom-mounted vertical cylinder, 4 rho g tanh(kh) / (k^2 |H_1'(ka)|).
double MacCamyFuchsForce(double k, double a, double h, double rho, double g) {
  const double x = k * a;
  const double j1p = std::cyl_bessel_j(0.0, x) - std::cyl_bessel_j(1.0, x) / x;
  const double y1p = std::cyl_neumann(0.0, x) - std::cyl_neumann(1.0, x) / x;
  return 4.0 * rho * g * std::tanh(k * h) / (k * k * std::hypot(j1p, y1p));
}

Cd ToStd(const Complex<double>& z) { return {z.re, z.im}; }

// Square of side s centred at the origin (Linton & Evans's four-cylinder layout), or a pair on
// the x axis.
std::vector<Eigen::Vector2d> Square(double side) {
  const double h = side / 2;
  return {{h, h}, {-h, h}, {-h, -h}, {h, -h}};
}
std::vector<Eigen::Vector2d> Pair(double spacing) {
  return {{-spacing / 2, 0.0}, {spacing / 2, 0.0}};
}

std::vector<ArrayBody<double>> Bodies(const std::vector<Eigen::Vector2d>& centres) {
  std::vector<ArrayBody<double>> bodies;
  for (const Eigen::Vector2d& c : centres) bodies.push_back({0, c.x(), c.y(), 0.0});
  return bodies;
}

TEST(InteractionSolver, OneCylinderFeelsTheMacCamyFuchsForce) {
  const Environment env = CylinderSea();
  for (double ka : {0.25, 1.0, 2.0}) {
    const double omega = OmegaForKa(ka, env);
    const PartialWaveBasis basis = MakePartialWaveBasis(omega, env, 6, 2);
    const std::vector<BodyCharacteristics> types = {
        BottomMountedCylinderCharacteristics(basis, kRadius, env)};
    ArraySolution<double> s;
    ASSERT_TRUE(SolveArray(types, Bodies({{3.0, -2.0}}), {0.0, M_PI / 2}, &s));
    const double ref =
        MacCamyFuchsForce(basis.wave_numbers[0], kRadius, kDepth, env.rho_kg_m3, env.g_m_s2);
    EXPECT_NEAR(std::abs(ToStd(s.excitation[0](0, 0))) / ref, 1.0, kMaxRelErrorIsolated);
    EXPECT_NEAR(std::abs(ToStd(s.excitation[0](1, 0))) / ref, 0.0, kMaxRelErrorIsolated);
    EXPECT_NEAR(std::abs(ToStd(s.excitation[0](1, 1))) / ref, 1.0, kMaxRelErrorIsolated);
    EXPECT_NEAR(std::abs(ToStd(s.excitation[0](0, 1))) / ref, 0.0, kMaxRelErrorIsolated);
  }
}

TEST(InteractionSolver, AgreesWithLintonEvansForTwoAndFourCylinders) {
  const Environment env = CylinderSea();
  constexpr int kOrder = 10;
  double worst = 0.0;
  for (const std::vector<Eigen::Vector2d>& centres : {Pair(4 * kRadius), Square(4 * kRadius)}) {
    for (double ka : {0.25, 0.5, 1.0, 1.5, 2.0}) {
      const double omega = OmegaForKa(ka, env);
      const PartialWaveBasis basis = MakePartialWaveBasis(omega, env, kOrder, 0);
      const std::vector<BodyCharacteristics> types = {
          BottomMountedCylinderCharacteristics(basis, kRadius, env)};
      const std::vector<double> headings = {0.0, M_PI / 4, M_PI / 2};
      ArraySolution<double> s;
      ASSERT_TRUE(SolveArray(types, Bodies(centres), headings, &s));
      for (int h = 0; h < 3; ++h) {
        const std::vector<CylinderForce> le =
            LintonEvansForces(basis.wave_numbers[0], kDepth, kRadius, centres, headings[h], kOrder,
                              env.rho_kg_m3, env.g_m_s2);
        const double ref =
            MacCamyFuchsForce(basis.wave_numbers[0], kRadius, kDepth, env.rho_kg_m3, env.g_m_s2);
        for (size_t c = 0; c < centres.size(); ++c) {
          const double ex = std::abs(ToStd(s.excitation[c](0, h)) - le[c].x) / ref;
          const double ey = std::abs(ToStd(s.excitation[c](1, h)) - le[c].y) / ref;
          worst = std::max({worst, ex, ey});
          EXPECT_LT(std::max(ex, ey), kMaxRelErrorSameTruncation)
              << centres.size() << " cylinders, ka " << ka << ", heading " << h << ", body " << c;
        }
      }
    }
  }
  std::printf(
      "interaction model against Linton & Evans, N = %d: worst difference %.2e of the "
      "isolated force\n",
      kOrder, worst);
}

// Linton & Evans's four cylinders at ka = 2, heading 45 deg: the forces as the truncation grows.
TEST(InteractionSolver, ForcesConvergeWithTheTruncationOrder) {
  const Environment env = CylinderSea();
  const double ka = 2.0;
  const double omega = OmegaForKa(ka, env);
  const std::vector<Eigen::Vector2d> centres = Square(4 * kRadius);
  auto forces = [&](int order) {
    const PartialWaveBasis basis = MakePartialWaveBasis(omega, env, order, 0);
    const std::vector<BodyCharacteristics> types = {
        BottomMountedCylinderCharacteristics(basis, kRadius, env)};
    ArraySolution<double> s;
    EXPECT_TRUE(SolveArray(types, Bodies(centres), {M_PI / 4}, &s));
    std::vector<Cd> f;
    for (size_t c = 0; c < centres.size(); ++c) {
      f.push_back(ToStd(s.excitation[c](0, 0)));
      f.push_back(ToStd(s.excitation[c](1, 0)));
    }
    return f;
  };
  const std::vector<Cd> reference = forces(24);
  double scale = 0.0;
  for (const Cd& f : reference) scale = std::max(scale, std::abs(f));
  std::printf("four cylinders, spacing 4a, ka = 2, heading 45 deg: truncation N, max change\n");
  double previous = 1.0;
  for (int order : {1, 2, 4, 6, 8, 12}) {
    const std::vector<Cd> f = forces(order);
    double e = 0.0;
    for (size_t i = 0; i < f.size(); ++i) e = std::max(e, std::abs(f[i] - reference[i]) / scale);
    std::printf("  N = %2d: %.2e\n", order, e);
    if (order >= 4) {
      EXPECT_LT(e, previous) << "N = " << order;
    }
    previous = e;
  }
  // Measured 2026-12-24: 5e-4 at N = 4, 5e-7 at N = 6, 4e-10 at N = 8, 7e-15 at N = 12 (ka = 2
  // is the hardest case here); 1e-11 leaves room for rounding on another machine.
  constexpr double kMaxChangeAtOrder12 = 1e-11;
  EXPECT_LT(previous, kMaxChangeAtOrder12);
}

TEST(InteractionSolver, ScatteredEnergyBalancesTheExtinctionOfTheIncidentWave) {
  // A fixed array absorbs nothing: with the far-field pattern f(t) = sum_j sum_n A_jn i^n
  // e^{i n t} e^{i k X_j . e(t)} (per unit incident coefficient i g / omega), energy
  // conservation reads (1 / 2 pi) int |f|^2 dt = -Re f(beta) (the optical theorem; for one
  // cylinder it is |1 + 2 B_n| = 1 order by order).
  const Environment env = CylinderSea();
  for (double ka : {0.5, 2.0}) {
    const double omega = OmegaForKa(ka, env);
    const PartialWaveBasis basis = MakePartialWaveBasis(omega, env, 12, 0);
    const std::vector<BodyCharacteristics> types = {
        BottomMountedCylinderCharacteristics(basis, kRadius, env)};
    const std::vector<Eigen::Vector2d> centres = {{0, 0}, {4, 1}, {-3, 5}, {2, -6}};
    const double beta = 0.4;
    ArraySolution<double> s;
    ASSERT_TRUE(SolveArray(types, Bodies(centres), {beta}, &s));
    const double k = basis.wave_numbers[0];
    const Cd unit_incident(0.0, env.g_m_s2 / omega);
    auto pattern = [&](double t) {
      Cd f = 0.0;
      for (size_t j = 0; j < centres.size(); ++j) {
        const Cd shift =
            std::exp(Cd(0, k * (centres[j].x() * std::cos(t) + centres[j].y() * std::sin(t))));
        for (int n = -basis.max_order; n <= basis.max_order; ++n) {
          f += ToStd(s.scattered[j](basis.Index(0, n), 0)) / unit_incident * std::pow(Cd(0, 1), n) *
               std::exp(Cd(0, n * t)) * shift;
        }
      }
      return f;
    };
    constexpr int kAngles = 256;
    double energy = 0.0;
    for (int q = 0; q < kAngles; ++q) energy += std::norm(pattern(2 * M_PI * q / kAngles));
    energy /= kAngles;
    const double extinction = -pattern(beta).real();
    std::printf("ka = %.1f: scattered %.12f, extinction %.12f\n", ka, energy, extinction);
    EXPECT_NEAR(energy / extinction, 1.0, kMaxRelErrorEnergy);
  }
}

TEST(InteractionSolver, TurningABodyTurnsItsForceComponents) {
  const Environment env = CylinderSea();
  const PartialWaveBasis basis = MakePartialWaveBasis(OmegaForKa(1.0, env), env, 8, 1);
  const std::vector<BodyCharacteristics> types = {
      BottomMountedCylinderCharacteristics(basis, kRadius, env)};
  std::vector<ArrayBody<double>> bodies = Bodies({{0, 0}, {5, 2}, {-1, 6}});
  ArraySolution<double> plain, turned;
  ASSERT_TRUE(SolveArray(types, bodies, {0.3}, &plain));
  const double psi = 0.7;
  bodies[1].orientation = psi;
  ASSERT_TRUE(SolveArray(types, bodies, {0.3}, &turned));
  const Cd fx = ToStd(plain.excitation[1](0, 0)), fy = ToStd(plain.excitation[1](1, 0));
  // Body frame: surge along (cos psi, sin psi), sway along (-sin psi, cos psi).
  EXPECT_LT(std::abs(ToStd(turned.excitation[1](0, 0)) - (std::cos(psi) * fx + std::sin(psi) * fy)),
            1e-10 * std::abs(fx));
  EXPECT_LT(
      std::abs(ToStd(turned.excitation[1](1, 0)) - (-std::sin(psi) * fx + std::cos(psi) * fy)),
      1e-10 * std::abs(fx));
  // The other bodies see the same waves: a cylinder scatters alike whichever way it points.
  EXPECT_LT(std::abs(ToStd(turned.excitation[0](0, 0)) - ToStd(plain.excitation[0](0, 0))),
            1e-10 * std::abs(fx));
}

TEST(InteractionSolver, RefusesOverlappingCircumscribingCircles) {
  const Environment env = CylinderSea();
  const PartialWaveBasis basis = MakePartialWaveBasis(OmegaForKa(1.0, env), env, 4, 0);
  const std::vector<BodyCharacteristics> types = {
      BottomMountedCylinderCharacteristics(basis, kRadius, env)};
  ArraySolution<double> s;
  try {
    SolveArray(types, Bodies({{0, 0}, {1.5, 0.5}, {8, 0}}), {0.0}, &s);
    FAIL() << "overlapping circles were solved";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bodies 0 and 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos) << e.what();
  }
  // Touching circles are refused too (Graf's series diverges on the circle).
  EXPECT_THROW(SolveArray(types, Bodies({{0, 0}, {2 * kRadius, 0}}), {0.0}, &s), InputError);
  EXPECT_TRUE(SolveArray(types, Bodies({{0, 0}, {2.01 * kRadius, 0}}), {0.0}, &s));
}

TEST(InteractionSolver, PositionDerivativesMatchFiniteDifferences) {
  using Jet = ceres::Jet<double, 6>;
  const Environment env = CylinderSea();
  const PartialWaveBasis basis = MakePartialWaveBasis(OmegaForKa(1.2, env), env, 8, 1);
  const std::vector<BodyCharacteristics> types = {
      BottomMountedCylinderCharacteristics(basis, kRadius, env)};
  const std::vector<double> xy = {0.0, 0.0, 4.5, 1.0, -1.5, 5.0};
  std::vector<ArrayBody<Jet>> jets;
  for (int b = 0; b < 3; ++b) {
    jets.push_back({0, Jet(xy[2 * b], 2 * b), Jet(xy[2 * b + 1], 2 * b + 1), Jet(0.0)});
  }
  ArraySolution<Jet> sj;
  ASSERT_TRUE(SolveArray(types, jets, {0.6}, &sj));
  auto solve = [&](const std::vector<double>& p) {
    std::vector<ArrayBody<double>> b;
    for (int i = 0; i < 3; ++i) b.push_back({0, p[2 * i], p[2 * i + 1], 0.0});
    ArraySolution<double> s;
    EXPECT_TRUE(SolveArray(types, b, {0.6}, &s));
    return s;
  };
  const double h = 1e-6 * 4.5;
  double worst = 0.0;
  for (int v = 0; v < 6; ++v) {
    std::vector<double> up = xy, down = xy;
    up[v] += h;
    down[v] -= h;
    const ArraySolution<double> su = solve(up), sd = solve(down);
    for (int b = 0; b < 3; ++b) {
      for (int f = 0; f < 2; ++f) {
        const Complex<Jet>& z = sj.excitation[b](f, 0);
        const Cd fd = (ToStd(su.excitation[b](f, 0)) - ToStd(sd.excitation[b](f, 0))) / (2 * h);
        const double scale = std::abs(ToStd({z.re.a, z.im.a})) / 4.5;  // force / spacing
        worst = std::max(worst, std::abs(Cd(z.re.v[v], z.im.v[v]) - fd) / scale);
      }
    }
  }
  std::printf("excitation position derivatives: worst error %.2e of |F| / spacing\n", worst);
  EXPECT_LT(worst, kMaxRelErrorFiniteDifference);
}

}  // namespace
}  // namespace flapfarm::hydro
