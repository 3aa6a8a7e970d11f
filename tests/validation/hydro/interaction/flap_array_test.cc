// Issue 14's acceptance check of the interaction model on flaps: three coarse flaps (the 302-panel
// box flap of peers_single_flap, copied to tests/data) at non-symmetric positions in 70 m of
// water, solved by the interaction model from one isolated flap's BEM characteristics and by
// flapfarm's full three-body BEM on the same panels. Hinge added inertia, damping and excitation
// must agree within 1 % (issue 14), coupling terms relative to the diagonal; the truncation's
// effect is printed as a table.

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <string>

#include "hydro/bem/bem_solver.h"
#include "hydro/interaction/bem_characteristics.h"
#include "hydro/interaction/body_characteristics.h"
#include "hydro/interaction/interaction_solver.h"
#include "hydro/mesh/mesh_io.h"
#include "hydro/mesh/mesh_transform.h"
#include "opt/jet_traits.h"

namespace flapfarm::hydro {
namespace {

using Cd = std::complex<double>;

// Issue 14's acceptance: A, B and X within 1 %. Measured 2026-12-24 at N = 8, M = 10, worst over
// omega = 0.5, 0.8, 1.1 rad/s: A 0.19 %, B 0.35 %, X 0.61 % (at 1.1 rad/s). The remainder does not
// fall with N or M but with the panels: the same case on the 1208-panel fine flap gives A 0.067 %,
// B 0.062 %, X 0.25 % at 1.1 rad/s (the centroid quadrature of the characteristics' projections
// and of the full BEM's own integrals).
constexpr double kMaxRelError = 0.01;
constexpr double kHingeDepth = 8.9;  // [m] the reference flap's hinge (DESIGN.md)
// The largest truncation solved; smaller ones are its sub-blocks (TruncateCharacteristics).
constexpr int kMaxOrder = 10;
constexpr int kMaxEvanescent = 12;
// The truncation the acceptance is checked at.
constexpr int kOrder = 8;
constexpr int kEvanescent = 10;

Cd ToStd(const Complex<double>& z) { return {z.re, z.im}; }

Body CoarseFlap() {
  return ReadMeshFile(std::string(FLAPFARM_TEST_DATA_DIR) +
                      "/reference/peers_single_flap/meshes/flap_coarse_x0.gdf");
}

struct Errors {
  double added_mass = 0.0, damping = 0.0, excitation = 0.0;
};

// |a_ij - b_ij| / max(|b_ii|, |b_jj|), worst over i, j.
double CouplingError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  double e = 0.0;
  for (int i = 0; i < b.rows(); ++i) {
    for (int j = 0; j < b.cols(); ++j) {
      const double scale = std::max(std::abs(b(i, i)), std::abs(b(j, j)));
      e = std::max(e, std::abs(a(i, j) - b(i, j)) / scale);
    }
  }
  return e;
}

// The interaction model against the full BEM for flaps at `positions` (all facing +x: the full
// BEM's hinge modes turn about y), at each omega; prints the truncation table and returns the
// worst errors at the checked truncation (kOrder, kEvanescent).
Errors CompareWithFullBem(const std::vector<Eigen::Vector2d>& positions,
                          const std::vector<double>& omegas) {
  Environment env;
  env.depth_m = 70.0;
  const std::vector<double> headings = {0.0, 30.0 * M_PI / 180.0};
  const Body flap = CoarseFlap();
  Mesh single;
  single.bodies.push_back(flap);
  const double radius = CircumscribingRadius(single) * 1.0001;
  const std::vector<Mode> single_modes = {HingePitchMode(single, 0, 0.0, -kHingeDepth)};
  Mesh array;
  std::vector<Mode> array_modes;
  for (size_t b = 0; b < positions.size(); ++b) {
    Body copy = flap;
    copy.name = "flap" + std::to_string(b);
    TranslateBody(Eigen::Vector3d(positions[b].x(), positions[b].y(), 0.0), &copy);
    array.bodies.push_back(copy);
    array_modes.push_back(
        HingePitchMode(array, static_cast<int>(b), positions[b].x(), -kHingeDepth));
  }
  double closest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < positions.size(); ++i) {
    for (size_t j = i + 1; j < positions.size(); ++j) {
      closest = std::min(closest, (positions[i] - positions[j]).norm());
    }
  }
  std::printf("%zu flaps, radius %.3f m, closest centres %.1f m apart\n", positions.size(), radius,
              closest);
  Errors worst_accepted;
  for (double omega : omegas) {
    FrequencyResult full;
    const BemSummary fs =
        SolveFrequency(array, array_modes, env, omega, headings, BemOptions{}, &full);
    EXPECT_EQ(fs.termination, Termination::kSuccess) << fs.BriefReport();
    const PartialWaveBasis basis = MakePartialWaveBasis(omega, env, kMaxOrder, kMaxEvanescent);
    BemSummary cs;
    const BodyCharacteristics big = BodyCharacteristicsFromBem(single, single_modes, env, basis,
                                                               radius, BemOptions{}, nullptr, &cs);
    EXPECT_EQ(cs.termination, Termination::kSuccess) << cs.BriefReport();
    if (fs.termination != Termination::kSuccess || cs.termination != Termination::kSuccess) {
      return {1.0, 1.0, 1.0};  // fails the caller's checks
    }
    std::printf(
        "omega = %.2f rad/s (k a = %.2f): full BEM %.2f s, one flap's characteristics %.2f s\n"
        "   N   M   A err    B err    X err   (coupling relative to the diagonal)\n",
        omega, basis.wave_numbers[0] * radius, fs.wall_time_s, cs.wall_time_s);
    for (int order : {2, 4, 6, 8, 10}) {
      for (int evanescent : {0, 2, 4, 6, 10, 12}) {
        if (order != kOrder && evanescent != kEvanescent) continue;  // a cross, not the square
        const std::vector<BodyCharacteristics> types = {
            TruncateCharacteristics(big, order, evanescent)};
        std::vector<ArrayBody<double>> bodies;
        for (const Eigen::Vector2d& p : positions) bodies.push_back({0, p.x(), p.y(), 0.0});
        ArraySolution<double> s;
        EXPECT_TRUE(SolveArray(types, bodies, headings, &s));
        const int n = static_cast<int>(positions.size());
        Eigen::MatrixXd a(n, n), b(n, n);
        for (int i = 0; i < n; ++i) {
          for (int j = 0; j < n; ++j) {
            const Cd z = ToStd(s.radiation_force(i, j));
            a(i, j) = -z.imag() / omega;
            b(i, j) = -z.real();
          }
        }
        Errors e;
        e.added_mass = CouplingError(a, full.added_mass);
        e.damping = CouplingError(b, full.damping);
        for (int i = 0; i < n; ++i) {
          for (size_t h = 0; h < headings.size(); ++h) {
            const Cd x = ToStd(s.excitation[i](0, static_cast<int>(h)));
            e.excitation = std::max(e.excitation, std::abs(x - full.excitation(i, h)) /
                                                      std::abs(full.excitation(i, h)));
          }
        }
        std::printf("  %2d  %2d  %.2e %.2e %.2e%s\n", order, evanescent, e.added_mass, e.damping,
                    e.excitation,
                    order == kOrder && evanescent == kEvanescent ? "  <- checked" : "");
        if (order == kOrder && evanescent == kEvanescent) {
          worst_accepted.added_mass = std::max(worst_accepted.added_mass, e.added_mass);
          worst_accepted.damping = std::max(worst_accepted.damping, e.damping);
          worst_accepted.excitation = std::max(worst_accepted.excitation, e.excitation);
        }
      }
    }
  }
  return worst_accepted;
}

TEST(FlapArrayInteraction, ThreeFlapsMatchTheFullBemIn70Metres) {
  const Errors e = CompareWithFullBem({{0.0, 0.0}, {27.0, 11.0}, {-7.0, 31.0}}, {0.5, 0.8, 1.1});
  EXPECT_LT(e.added_mass, kMaxRelError);
  EXPECT_LT(e.damping, kMaxRelError);
  EXPECT_LT(e.excitation, kMaxRelError);
}

// Measured 2026-12-24 (closest centres 27.5 m): A 0.19 %, B 0.72 %, X 0.53 % worst over
// omega = 0.6, 1.0 rad/s.
TEST(FlapArrayInteraction, FiveFlapsMatchTheFullBemIn70Metres) {
  const Errors e = CompareWithFullBem(
      {{0.0, 0.0}, {26.0, -9.0}, {-5.0, 28.0}, {33.0, 24.0}, {-30.0, 6.0}}, {0.6, 1.0});
  EXPECT_LT(e.added_mass, kMaxRelError);
  EXPECT_LT(e.damping, kMaxRelError);
  EXPECT_LT(e.excitation, kMaxRelError);
}

// One flap's characteristics at omega in 70 m, truncated at (order, evanescent).
BodyCharacteristics CoarseFlapCharacteristics(double omega, int order, int evanescent) {
  Environment env;
  env.depth_m = 70.0;
  Mesh single;
  single.bodies.push_back(CoarseFlap());
  const std::vector<Mode> modes = {HingePitchMode(single, 0, 0.0, -kHingeDepth)};
  BemSummary summary;
  const BodyCharacteristics c = BodyCharacteristicsFromBem(
      single, modes, env, MakePartialWaveBasis(omega, env, order, evanescent),
      CircumscribingRadius(single) * 1.0001, BemOptions{}, nullptr, &summary);
  EXPECT_EQ(summary.termination, Termination::kSuccess) << summary.BriefReport();
  return c;
}

// The hinge coefficients of a layout: radiation force -(i omega A + B) and excitation per
// heading, flattened for comparisons.
template <typename T>
std::vector<Complex<T>> LayoutCoefficients(const BodyCharacteristics& flap,
                                           const std::vector<ArrayBody<T>>& bodies,
                                           const std::vector<double>& headings) {
  ArraySolution<T> s;
  EXPECT_TRUE(SolveArray({flap}, bodies, headings, &s));
  std::vector<Complex<T>> out = s.radiation_force.data;
  for (const DenseMatrix<Complex<T>>& x : s.excitation) {
    out.insert(out.end(), x.data.begin(), x.data.end());
  }
  return out;
}

// The whole problem turned by psi about the vertical (positions, every flap's orientation and
// the heading) is the same problem: the hinge coefficients must not change. This checks the
// turning of the characteristics into the global frame on a body that is not axisymmetric.
TEST(FlapArrayInteraction, TurningTheWholeProblemChangesNothing) {
  constexpr double kMaxRelChange = 1e-9;  // rounding of two interaction solves
  const BodyCharacteristics flap = CoarseFlapCharacteristics(0.9, 6, 4);
  const std::vector<Eigen::Vector2d> positions = {{0.0, 0.0}, {27.0, 11.0}, {-7.0, 31.0}};
  const std::vector<double> orientations = {0.0, 0.3, -0.5};
  const double beta = 0.2;
  for (double psi : {0.7, 2.0}) {
    std::vector<ArrayBody<double>> plain, turned;
    for (size_t b = 0; b < positions.size(); ++b) {
      const Eigen::Vector2d p = positions[b];
      plain.push_back({0, p.x(), p.y(), orientations[b]});
      turned.push_back({0, std::cos(psi) * p.x() - std::sin(psi) * p.y(),
                        std::sin(psi) * p.x() + std::cos(psi) * p.y(), orientations[b] + psi});
    }
    const std::vector<Complex<double>> a = LayoutCoefficients(flap, plain, {beta});
    const std::vector<Complex<double>> b = LayoutCoefficients(flap, turned, {beta + psi});
    double scale = 0.0, change = 0.0;
    for (size_t i = 0; i < a.size(); ++i) {
      scale = std::max(scale, std::abs(ToStd(a[i])));
      change = std::max(change, std::abs(ToStd(a[i]) - ToStd(b[i])));
    }
    // An orientation that is wrongly applied changes them by O(1): the flaps' own orientations
    // differ, so no symmetry hides it.
    EXPECT_LT(change / scale, kMaxRelChange) << "psi = " << psi;
  }
}

TEST(FlapArrayInteraction, DerivativesWithRespectToPositionsAndOrientationsMatchFiniteDifferences) {
  // Central differences with a 1e-5 m (1e-6 rad) step: truncation ~1e-10 relative, rounding
  // ~1e-16 / 1e-5 ~ 1e-11 of |f| / step, so 1e-6 of the coefficient scale per metre is wide.
  constexpr double kMaxRelErrorFiniteDifference = 1e-6;
  using Jet = ceres::Jet<double, 9>;
  const BodyCharacteristics flap = CoarseFlapCharacteristics(0.9, 4, 4);
  const std::vector<double> x = {0.0, 0.0, 0.1, 27.0, 11.0, 0.3, -7.0, 31.0, -0.5};
  const std::vector<double> headings = {0.0, 0.6};
  std::vector<ArrayBody<Jet>> jets;
  for (int b = 0; b < 3; ++b) {
    jets.push_back(
        {0, Jet(x[3 * b], 3 * b), Jet(x[3 * b + 1], 3 * b + 1), Jet(x[3 * b + 2], 3 * b + 2)});
  }
  const std::vector<Complex<Jet>> f = LayoutCoefficients(flap, jets, headings);
  auto at = [&](const std::vector<double>& v) {
    std::vector<ArrayBody<double>> bodies;
    for (int b = 0; b < 3; ++b) bodies.push_back({0, v[3 * b], v[3 * b + 1], v[3 * b + 2]});
    return LayoutCoefficients(flap, bodies, headings);
  };
  double worst = 0.0;
  for (int k = 0; k < 9; ++k) {
    const bool angle = k % 3 == 2;
    const double h = angle ? 1e-6 : 1e-5;
    const double unit = angle ? 1.0 : 30.0;  // [m per unit]: the coefficient scale per metre
                                             // is |f| / spacing, per radian |f|
    std::vector<double> up = x, down = x;
    up[k] += h;
    down[k] -= h;
    const std::vector<Complex<double>> fu = at(up), fd = at(down);
    for (size_t i = 0; i < f.size(); ++i) {
      const Cd numeric = (ToStd(fu[i]) - ToStd(fd[i])) / (2 * h);
      const Cd exact(f[i].re.v[k], f[i].im.v[k]);
      const double scale = std::abs(Cd(f[i].re.a, f[i].im.a)) / unit;
      worst = std::max(worst, std::abs(exact - numeric) / scale);
    }
  }
  std::printf("hinge A, B, X derivatives (x, y, orientation of 3 flaps): worst %.2e\n", worst);
  EXPECT_LT(worst, kMaxRelErrorFiniteDifference);
}

// The radiation characteristics carry the radiated energy: far from the body the outgoing
// propagating waves R_0n(q) H2_n(kr) e^{i n theta} Z_0 per unit velocity of mode q carry the
// mean power 2 omega rho N_0 sum_n |R_0n|^2 (|H2_n(kr)|^2 -> 2 / (pi k r)), which is B_qq / 2:
//   B_pq = 4 omega rho N_0 Re sum_n R_0n(p) conj(R_0n(q)),
// against the BEM's near-field damping of the same solve.
TEST(FlapArrayInteraction, RadiationCharacteristicsCarryTheRadiatedEnergy) {
  // The far-field and near-field damping of one coarse BEM solve differ by its discretisation
  // (hydro/bem/kochin.h's DampingFromKochin: the same relation through Kochin functions);
  // measured 2026-12-24: -0.18 % at each of the three frequencies.
  constexpr double kMaxRelErrorEnergy = 0.01;
  Environment env;
  env.depth_m = 70.0;
  for (double omega : {0.5, 0.8, 1.1}) {
    const BodyCharacteristics c = CoarseFlapCharacteristics(omega, 10, 0);
    const PartialWaveBasis& basis = c.basis;
    double sum = 0.0;
    for (int n = -basis.max_order; n <= basis.max_order; ++n) {
      sum += std::norm(c.radiation(basis.Index(0, n), 0));
    }
    const double far = 4.0 * omega * env.rho_kg_m3 * basis.DepthNorm(0) * sum;
    std::printf("omega = %.2f: damping near field %.6e, far field %.6e (%+.3f %%)\n", omega,
                c.damping(0, 0), far, 100 * (far / c.damping(0, 0) - 1));
    EXPECT_NEAR(far / c.damping(0, 0), 1.0, kMaxRelErrorEnergy) << "omega " << omega;
  }
}

// A cluster characterised whole: the reference dual flap (two flaps 15 m apart, one body of the
// interaction model with two modes, as issue 14 asks for a platform's flaps) beside a third
// single flap, against the full BEM of all three flaps (measured 2026-12-24: A 0.018 %, B 0.29 %,
// X 0.15 % worst; the acceptance's 1 %).
TEST(FlapArrayInteraction, AClusterOfTwoFlapsBesideASingleFlapMatchesTheFullBem) {
  constexpr double kSeparation = 15.0;  // [m] inside the pair (DESIGN.md: front at -d/2)
  Environment env;
  env.depth_m = 70.0;
  const Body flap = CoarseFlap();
  Mesh pair;
  pair.bodies.push_back(PlacedCopy(flap, -kSeparation / 2, "front"));
  pair.bodies.push_back(PlacedCopy(flap, +kSeparation / 2, "back"));
  const std::vector<Mode> pair_modes = {HingePitchMode(pair, 0, -kSeparation / 2, -kHingeDepth),
                                        HingePitchMode(pair, 1, +kSeparation / 2, -kHingeDepth)};
  Mesh single;
  single.bodies.push_back(flap);
  const std::vector<Mode> single_modes = {HingePitchMode(single, 0, 0.0, -kHingeDepth)};
  const Eigen::Vector2d third(10.0, 36.0);  // the single flap's centre [m]
  Mesh full;
  full.bodies = pair.bodies;
  Body moved = flap;
  moved.name = "third";
  TranslateBody(Eigen::Vector3d(third.x(), third.y(), 0.0), &moved);
  full.bodies.push_back(moved);
  std::vector<Mode> full_modes = pair_modes;
  full_modes.push_back(HingePitchMode(full, 2, third.x(), -kHingeDepth));
  const std::vector<double> headings = {0.0, 0.5};
  double worst = 0.0;
  for (double omega : {0.6, 1.0}) {
    const PartialWaveBasis basis = MakePartialWaveBasis(omega, env, kOrder, kEvanescent);
    BemSummary s1, s2;
    const BodyCharacteristics cluster =
        BodyCharacteristicsFromBem(pair, pair_modes, env, basis,
                                   CircumscribingRadius(pair) * 1.0001, BemOptions{}, nullptr, &s1);
    const BodyCharacteristics lone = BodyCharacteristicsFromBem(
        single, single_modes, env, basis, CircumscribingRadius(single) * 1.0001, BemOptions{},
        nullptr, &s2);
    ASSERT_EQ(s1.termination, Termination::kSuccess) << s1.BriefReport();
    ASSERT_EQ(s2.termination, Termination::kSuccess) << s2.BriefReport();
    ArraySolution<double> s;
    ASSERT_TRUE(SolveArray({cluster, lone}, {{0, 0.0, 0.0, 0.0}, {1, third.x(), third.y(), 0.0}},
                           headings, &s));
    FrequencyResult r;
    const BemSummary fs = SolveFrequency(full, full_modes, env, omega, headings, BemOptions{}, &r);
    ASSERT_EQ(fs.termination, Termination::kSuccess) << fs.BriefReport();
    Eigen::MatrixXd a(3, 3), b(3, 3);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const Cd z = ToStd(s.radiation_force(i, j));
        a(i, j) = -z.imag() / omega;
        b(i, j) = -z.real();
      }
    }
    double ex = 0.0;
    for (size_t h = 0; h < headings.size(); ++h) {
      const Cd x[3] = {ToStd(s.excitation[0](0, static_cast<int>(h))),
                       ToStd(s.excitation[0](1, static_cast<int>(h))),
                       ToStd(s.excitation[1](0, static_cast<int>(h)))};
      for (int i = 0; i < 3; ++i) {
        ex = std::max(ex, std::abs(x[i] - r.excitation(i, h)) / std::abs(r.excitation(i, h)));
      }
    }
    const double ea = CouplingError(a, r.added_mass), eb = CouplingError(b, r.damping);
    std::printf("cluster + flap, omega = %.2f: A %.2e, B %.2e, X %.2e\n", omega, ea, eb, ex);
    worst = std::max({worst, ea, eb, ex});
  }
  EXPECT_LT(worst, kMaxRelError);
}

// The generalised Haskind relation ties the force transfer (pressure of the diffraction
// solutions) to the radiation characteristics (Green-identity projections of the radiation
// solutions): with X_q = i omega rho int (phi_I dphi_q/dn - phi_q dphi_I/dn) dS (bem_solver.h)
// and the projections of bem_characteristics.h, an incident partial wave (m, n) exerts
//   F_q(0, n) = 4 omega rho N_0 (-1)^n R_{0,-n}(q),   F_q(m, n) = -2 pi i omega rho N_m
//   R_{m,-n}(q).
// Checked for the propagating and the evanescent modes of one flap.
TEST(FlapArrayInteraction, ForceTransferAndRadiationCharacteristicsSatisfyHaskind) {
  // The BEM's direct and Haskind excitations differ by the discretisation (identities_test.cc);
  // measured 2026-12-24 on the coarse flap: 8e-5 (propagating) to 4.4e-4 (4th evanescent mode)
  // of each mode's largest force transfer; 1e-3 leaves twice that.
  constexpr double kMaxRelErrorHaskind = 1e-3;
  Environment env;
  env.depth_m = 70.0;
  const BodyCharacteristics c = CoarseFlapCharacteristics(0.8, 6, 4);
  const PartialWaveBasis& basis = c.basis;
  double worst = 0.0;
  for (int m = 0; m < basis.ModeCount(); ++m) {
    const double norm = basis.DepthNorm(m);
    double scale = 0.0, error = 0.0;
    for (int n = -basis.max_order; n <= basis.max_order; ++n) {
      const Cd r = c.radiation(basis.Index(m, -n), 0);
      const Cd predicted = m == 0
                               ? 4.0 * 0.8 * env.rho_kg_m3 * norm * ((n % 2 == 0) ? 1.0 : -1.0) * r
                               : Cd(0.0, -2.0 * M_PI * 0.8 * env.rho_kg_m3 * norm) * r;
      const Cd direct = c.force_transfer(0, basis.Index(m, n));
      scale = std::max(scale, std::abs(direct));
      error = std::max(error, std::abs(predicted - direct));
    }
    std::printf("depth mode %d: Haskind error %.2e of the largest force transfer %.3e\n", m,
                error / scale, scale);
    worst = std::max(worst, error / scale);
  }
  EXPECT_LT(worst, kMaxRelErrorHaskind);
}

TEST(FlapArrayInteraction, RefusesFlapsWhoseCirclesOverlap) {
  Environment env;
  env.depth_m = 70.0;
  Mesh single;
  single.bodies.push_back(CoarseFlap());
  const double radius = CircumscribingRadius(single) * 1.0001;
  const PartialWaveBasis basis = MakePartialWaveBasis(0.8, env, 2, 1);
  BodyCharacteristics c;
  c.basis = basis;
  c.radius_m = radius;
  // Two flaps side by side 15 m apart (18 m wide): their circles overlap though the flaps do not.
  EXPECT_THROW(CheckArrayLayout({c}, {0, 0}, {0.0, 0.0}, {0.0, 15.0}), InputError);
  CheckArrayLayout({c}, {0, 0}, {0.0, 0.0}, {0.0, 2.0 * radius + 0.1});
}

}  // namespace
}  // namespace flapfarm::hydro
