#include "hydro/interaction/graf.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "base/error.h"
#include "hydro/interaction/partial_waves.h"
#include "hydro/waves/dispersion.h"
#include "opt/jet_traits.h"

namespace flapfarm::hydro {
namespace {

// Graf's series for order n converges like (r_i / L)^|p| |p|^|n|: with r_i / L <= 0.5 and
// |n| <= 6 the terms beyond |p| = 60 are below 1e-11 of the result (measured: 1.6e-6 at
// |p| <= 40, 1e-11 at 60 for n = 6); rounding costs ~1e-14.
constexpr int kSeriesOrder = 60;
constexpr int kCheckedOrder = 6;
constexpr double kMaxRelErrorGraf = 1e-9;
// Central differences with step h = 1e-5 L: truncation ~h^2 f''' / 6 ~ 1e-10 relative, rounding
// ~eps / h ~ 1e-11 relative; the derivatives from Jets are exact, so 1e-6 has a wide margin.
constexpr double kMaxRelErrorFiniteDifference = 1e-6;

Environment SeventyMetres() {
  Environment env;
  env.depth_m = 70.0;
  return env;
}

double RelativeError(const Complex<double>& a, const Complex<double>& b) {
  return std::hypot(a.re - b.re, a.im - b.im) / std::max(std::hypot(b.re, b.im), 1e-300);
}

TEST(PartialWaveBasis, WaveNumbersSolveTheDispersionRelations) {
  const Environment env = SeventyMetres();
  const double omega = 2 * M_PI / 9.0;
  const PartialWaveBasis basis = MakePartialWaveBasis(omega, env, 3, 4);
  ASSERT_EQ(basis.wave_numbers.size(), 5u);
  const double nu = omega * omega / env.g_m_s2;
  const double k0 = basis.wave_numbers[0];
  EXPECT_NEAR(k0 * std::tanh(k0 * env.depth_m) / nu, 1.0, 1e-12);
  for (int m = 1; m <= 4; ++m) {
    const double k = basis.wave_numbers[m];
    EXPECT_NEAR(k * std::tan(k * env.depth_m) / -nu, 1.0, 1e-10) << "mode " << m;
    EXPECT_GT(k * env.depth_m, (m - 0.5) * M_PI);
    EXPECT_LT(k * env.depth_m, m * M_PI);
  }
  EXPECT_EQ(basis.Size(), 5 * 7);
  EXPECT_EQ(basis.Index(0, -3), 0);
  EXPECT_EQ(basis.Index(4, 3), 34);
  for (int m = 0; m <= 4; ++m) EXPECT_NEAR(basis.DepthProfile(m, 0.0), 1.0, 1e-12);
}

TEST(PartialWaveBasis, RefusesDeepWaterAndNegativeTruncation) {
  Environment deep;
  deep.depth_m = std::numeric_limits<double>::infinity();
  EXPECT_THROW(MakePartialWaveBasis(1.0, deep, 4, 2), InputError);
  EXPECT_THROW(MakePartialWaveBasis(1.0, SeventyMetres(), -1, 2), InputError);
  EXPECT_THROW(MakePartialWaveBasis(1.0, SeventyMetres(), 4, -1), InputError);
  EXPECT_THROW(MakePartialWaveBasis(0.0, SeventyMetres(), 4, 2), InputError);
}

TEST(PartialWaveBasis, DepthProfilesSatisfyTheFreeSurfaceAndSeaBedConditions) {
  // Z' = K Z at z = 0 with K = omega^2 / g (K = k tanh kh = -k tan kh), Z' = 0 at z = -h.
  const Environment env = SeventyMetres();
  const double omega = 0.8;
  const PartialWaveBasis basis = MakePartialWaveBasis(omega, env, 0, 3);
  const double nu = omega * omega / env.g_m_s2;
  const double h = 1e-5;
  for (int m = 0; m <= 3; ++m) {
    const double top = (basis.DepthProfile(m, 0.0) - basis.DepthProfile(m, -h)) / h;
    const double bed =
        (basis.DepthProfile(m, -env.depth_m + h) - basis.DepthProfile(m, -env.depth_m)) / h;
    EXPECT_NEAR(top / nu, 1.0, 1e-3) << "mode " << m;
    EXPECT_NEAR(bed, 0.0, 1e-3 * nu) << "mode " << m;
  }
}

TEST(PartialWaves, RadialDerivativesMatchFiniteDifferences) {
  for (PartialWaveKind kind : {PartialWaveKind::kRegular, PartialWaveKind::kOutgoing}) {
    for (int mode : {0, 1}) {
      for (int order : {-3, 0, 1, 4}) {
        for (double x : {0.3, 1.7, 6.0}) {
          const double h = 1e-6 * x;
          const Complex<double> up = RadialFunction(kind, mode, order, x + h);
          const Complex<double> down = RadialFunction(kind, mode, order, x - h);
          const Complex<double> fd((up.re - down.re) / (2 * h), (up.im - down.im) / (2 * h));
          const Complex<double> d = RadialFunctionDerivative(kind, mode, order, x);
          EXPECT_LT(RelativeError(fd, d), kMaxRelErrorFiniteDifference)
              << "kind " << static_cast<int>(kind) << " mode " << mode << " order " << order
              << " x " << x;
        }
      }
    }
  }
}

// Graf's series for one wave (kind, mode, n) about X_j, summed with the translation matrix,
// against the wave evaluated directly, at points around X_i.
void ExpectGrafIdentity(PartialWaveKind kind, double dx, double dy, double radius_ratio) {
  const Environment env = SeventyMetres();
  const PartialWaveBasis basis = MakePartialWaveBasis(0.9, env, kSeriesOrder, 2);
  DenseMatrix<Complex<double>> t;
  TranslationMatrix(basis, kind, dx, dy, &t);
  const double distance = std::hypot(dx, dy);
  double worst = 0.0;
  for (int mode = 0; mode <= 2; ++mode) {
    for (int n = -kCheckedOrder; n <= kCheckedOrder; ++n) {
      for (double angle : {0.3, 2.0, 4.4}) {
        // x - X_i = rho; x - X_j = rho + (X_i - X_j).
        const double rho = radius_ratio * distance;
        const double px = rho * std::cos(angle), py = rho * std::sin(angle);
        const Complex<double> direct = PartialWaveAt(basis, kind, mode, n, px + dx, py + dy);
        Complex<double> series;
        for (int p = -kSeriesOrder; p <= kSeriesOrder; ++p) {
          series += t(basis.Index(mode, p), basis.Index(mode, n)) *
                    PartialWaveAt(basis, PartialWaveKind::kRegular, mode, p, px, py);
        }
        const double e = RelativeError(series, direct);
        worst = std::max(worst, e);
        EXPECT_LT(e, kMaxRelErrorGraf) << "mode " << mode << " n " << n << " angle " << angle;
      }
    }
  }
  std::printf("Graf kind %d, L = %.1f m, r/L = %.2f: worst relative error %.2e\n",
              static_cast<int>(kind), distance, radius_ratio, worst);
}

TEST(Graf, OutgoingWavesReExpandAsRegularWavesAboutAnotherCentre) {
  ExpectGrafIdentity(PartialWaveKind::kOutgoing, 30.0, -12.0, 0.5);
  ExpectGrafIdentity(PartialWaveKind::kOutgoing, -8.0, 5.0, 0.3);
}

TEST(Graf, RegularWavesReExpandAboutAnotherCentre) {
  ExpectGrafIdentity(PartialWaveKind::kRegular, 30.0, -12.0, 0.5);
  ExpectGrafIdentity(PartialWaveKind::kRegular, -8.0, 5.0, 1.5);
}

TEST(Graf, TranslationDerivativesMatchFiniteDifferences) {
  using Jet = ceres::Jet<double, 2>;
  const PartialWaveBasis basis = MakePartialWaveBasis(1.1, SeventyMetres(), 5, 2);
  const double dx = 23.0, dy = 9.0;
  for (PartialWaveKind kind : {PartialWaveKind::kOutgoing, PartialWaveKind::kRegular}) {
    DenseMatrix<Complex<Jet>> tj;
    TranslationMatrix(basis, kind, Jet(dx, 0), Jet(dy, 1), &tj);
    const double h = 1e-5 * std::hypot(dx, dy);
    DenseMatrix<Complex<double>> t0, xp, xm, yp, ym;
    TranslationMatrix(basis, kind, dx, dy, &t0);
    TranslationMatrix(basis, kind, dx + h, dy, &xp);
    TranslationMatrix(basis, kind, dx - h, dy, &xm);
    TranslationMatrix(basis, kind, dx, dy + h, &yp);
    TranslationMatrix(basis, kind, dx, dy - h, &ym);
    const double distance = std::hypot(dx, dy);
    double worst = 0.0;
    for (size_t e = 0; e < tj.data.size(); ++e) {
      const Complex<Jet>& z = tj.data[e];
      EXPECT_EQ(z.re.a, t0.data[e].re);
      EXPECT_EQ(z.im.a, t0.data[e].im);
      const double magnitude = std::hypot(t0.data[e].re, t0.data[e].im);
      if (magnitude == 0.0) continue;  // between depth modes
      const Complex<double> fd_x((xp.data[e].re - xm.data[e].re) / (2 * h),
                                 (xp.data[e].im - xm.data[e].im) / (2 * h));
      const Complex<double> fd_y((yp.data[e].re - ym.data[e].re) / (2 * h),
                                 (yp.data[e].im - ym.data[e].im) / (2 * h));
      // Each entry on its own scale: its derivative, or its value over L where that vanishes.
      const double scale_x = std::max(std::hypot(fd_x.re, fd_x.im), 1e-3 * magnitude / distance);
      const double scale_y = std::max(std::hypot(fd_y.re, fd_y.im), 1e-3 * magnitude / distance);
      worst = std::max({worst, std::hypot(z.re.v[0] - fd_x.re, z.im.v[0] - fd_x.im) / scale_x,
                        std::hypot(z.re.v[1] - fd_y.re, z.im.v[1] - fd_y.im) / scale_y});
    }
    std::printf("Graf kind %d: worst relative derivative error %.2e over %zu entries\n",
                static_cast<int>(kind), worst, tj.data.size());
    EXPECT_LT(worst, kMaxRelErrorFiniteDifference);
  }
}

TEST(Graf, AnalyticTranslationGradientEqualsTheJetDerivatives) {
  using Jet = ceres::Jet<double, 2>;
  constexpr double kMaxRelError = 1e-12;  // two exact derivative formulas, rounding apart
  const PartialWaveBasis basis = MakePartialWaveBasis(0.7, SeventyMetres(), 6, 3);
  for (PartialWaveKind kind : {PartialWaveKind::kOutgoing, PartialWaveKind::kRegular}) {
    const double dx = -17.0, dy = 26.0;
    DenseMatrix<Complex<Jet>> tj;
    TranslationMatrix(basis, kind, Jet(dx, 0), Jet(dy, 1), &tj);
    DenseMatrix<Complex<double>> gx, gy;
    TranslationMatrixGradient(basis, kind, dx, dy, &gx, &gy);
    double worst = 0.0;
    for (size_t e = 0; e < tj.data.size(); ++e) {
      const Complex<Jet>& z = tj.data[e];
      const double scale =
          std::max({std::hypot(z.re.v[0], z.im.v[0]), std::hypot(z.re.v[1], z.im.v[1]), 1e-300});
      worst =
          std::max({worst, std::hypot(gx.data[e].re - z.re.v[0], gx.data[e].im - z.im.v[0]) / scale,
                    std::hypot(gy.data[e].re - z.re.v[1], gy.data[e].im - z.im.v[1]) / scale});
    }
    EXPECT_LT(worst, kMaxRelError) << "kind " << static_cast<int>(kind);
  }
}

}  // namespace
}  // namespace flapfarm::hydro
