#include "hydro/green/finite_depth_green.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include "hydro/waves/dispersion.h"
#include "tests/unit/hydro/green/finite_depth_reference.h"

namespace flapfarm::hydro {
namespace {

using testing::FiniteDepthReference;

constexpr double kG = 9.81;
constexpr double kDepth = 10.0;  // [m]; every check is in terms of K h, R / h, z / h
// Issue 4: agreement with a slow independent evaluation to 1e-6 relative.
constexpr double kMaxRelErrorValue = 1e-6;
constexpr double kMaxRelErrorGradient = 1e-6;

double OmegaFor(double kh, double h) { return std::sqrt(kh / h * kG); }

// One object per K h, shared by the tests (construction tabulates the near field).
const FiniteDepthGreen& Green(double kh, double h = kDepth) {
  static std::map<std::pair<double, double>, std::unique_ptr<FiniteDepthGreen>> cache;
  auto& slot = cache[{kh, h}];
  if (!slot) slot = std::make_unique<FiniteDepthGreen>(OmegaFor(kh, h), h, kG);
  return *slot;
}

// Full G = 1/r + 1/r1 + 1/r2 + W and dG/dz.
void FullG(const FiniteDepthGreen& green, const Eigen::Vector3d& x, const Eigen::Vector3d& xi,
           std::complex<double>* g, std::complex<double>* g_z) {
  std::complex<double> w;
  Eigen::Vector3cd grad;
  green.WavePart(x, xi, &w, &grad);
  *g = w;
  *g_z = grad.z();
  const Eigen::Vector3d d0 = x - xi;
  *g += 1.0 / d0.norm();
  *g_z -= d0.z() / std::pow(d0.norm(), 3);
  for (const auto& image : green.Images()) {
    const Eigen::Vector3d d =
        x - Eigen::Vector3d(xi.x(), xi.y(), image.z_sign * xi.z() + image.z_shift);
    *g += image.coefficient / d.norm();
    *g_z -= image.coefficient * d.z() / std::pow(d.norm(), 3);
  }
}

TEST(FiniteDepthGreen, ListsTheFreeSurfaceAndSeaBedImages) {
  const FiniteDepthGreen& green = Green(1.0);
  ASSERT_EQ(green.Images().size(), 2u);
  EXPECT_EQ(green.Images()[0].z_sign, -1.0);
  EXPECT_EQ(green.Images()[0].z_shift, 0.0);
  EXPECT_EQ(green.Images()[0].coefficient, 1.0);
  EXPECT_EQ(green.Images()[1].z_sign, -1.0);
  EXPECT_DOUBLE_EQ(green.Images()[1].z_shift, -2.0 * kDepth);
  EXPECT_EQ(green.Images()[1].coefficient, 1.0);
  EXPECT_NEAR(green.WaveNumber(), WaveNumber(OmegaFor(1.0, kDepth), kDepth, kG), 1e-14);
}

TEST(FiniteDepthGreen, C0IsTheResidueOfTheWavenumberIntegrand) {
  // Residue of 2 (k+K) e^{-kh} / (k sinh kh - K cosh kh) at k0 is 2 C0 (per cosh cosh).
  const double h = kDepth, K = 1.0 / h;
  const double k0 = WaveNumber(std::sqrt(K * kG), h, kG);
  const double c0 = (k0 * k0 - K * K) / (h * (k0 * k0 - K * K) + K);
  const double eps = 1e-7 * k0;
  auto f = [&](double k) {
    return 2.0 * (k + K) * std::exp(-k * h) / (k * std::sinh(k * h) - K * std::cosh(k * h));
  };
  const double residue = 0.5 * eps * (f(k0 + eps) - f(k0 - eps));
  EXPECT_NEAR(residue, 2.0 * c0, 1e-10);
  EXPECT_NEAR(FiniteDepthReference(K, k0, h).C0(), c0, 1e-14);
}

TEST(FiniteDepthGreen, MatchesTheWavenumberIntegralOnAGrid) {
  double worst_value = 0.0, worst_gradient = 0.0;
  for (double kh : {0.05, 1.0, 5.0, 30.0}) {
    const FiniteDepthGreen& green = Green(kh);
    const double h = kDepth;
    const FiniteDepthReference reference(kh / h, green.WaveNumber(), h);
    for (double rh : {1e-3, 0.02, 0.2, 0.45, 0.55, 2.0, 20.0}) {
      for (double zh : {0.0, -0.002, -0.3, -0.8, -1.0}) {
        for (double zetah : {-0.001, -0.5, -1.0}) {
          const Eigen::Vector3d x(0.6 * rh * h, 0.8 * rh * h, zh * h), xi(0.0, 0.0, zetah * h);
          std::complex<double> w, w_ref;
          Eigen::Vector3cd grad, grad_ref;
          green.WavePart(x, xi, &w, &grad);
          reference.Evaluate(x, xi, &w_ref, &grad_ref);
          const double e_value = std::abs(w - w_ref) / std::abs(w_ref);
          const double e_gradient = (grad - grad_ref).norm() / grad_ref.norm();
          worst_value = std::max(worst_value, e_value);
          worst_gradient = std::max(worst_gradient, e_gradient);
          EXPECT_LT(e_value, kMaxRelErrorValue)
              << "K h " << kh << ", R/h " << rh << ", z/h " << zh << ", zeta/h " << zetah << ": W "
              << w << ", reference " << w_ref;
          EXPECT_LT(e_gradient, kMaxRelErrorGradient)
              << "K h " << kh << ", R/h " << rh << ", z/h " << zh << ", zeta/h " << zetah
              << ": grad W " << grad.transpose() << ", reference " << grad_ref.transpose();
        }
      }
    }
  }
  std::printf("max relative error vs the wavenumber integral: value %.2e, gradient %.2e\n",
              worst_value, worst_gradient);
}

TEST(FiniteDepthGreen, TablesAgreeWithTheEigenfunctionSeries) {
  for (double kh : {0.05, 1.0, 5.0, 30.0}) {
    const FiniteDepthGreen& green = Green(kh);
    const double h = kDepth;
    for (double rh : {0.03, 0.1, 0.3, 0.49}) {
      for (double zh : {0.0, -0.01, -0.3, -0.99, -1.0}) {
        for (double zetah : {-0.001, -0.2, -0.7, -1.0}) {
          const Eigen::Vector3d x(rh * h * 0.6, rh * h * 0.8, zh * h), xi(0.0, 0.0, zetah * h);
          std::complex<double> a, b;
          Eigen::Vector3cd ga, gb;
          green.WavePart(x, xi, &a, &ga);
          green.WavePartBySeries(x, xi, &b, &gb);
          EXPECT_LT(std::abs(a - b) / std::abs(b), 1e-7) << kh << " " << rh << " " << zh;
          EXPECT_LT((ga - gb).norm() / gb.norm(), 1e-7) << kh << " " << rh << " " << zh;
        }
      }
    }
  }
}

TEST(FiniteDepthGreen, FarFieldTableAgreesWithTheEigenfunctionSeries) {
  // The evanescent modes beyond R = h/2 come from a table fitted to 1e-10 (K + 1/h) absolute, and
  // are dropped beyond EvanescentDistance(); the series (to 1e-15) is the reference. Values: the
  // table tolerance, doubled (two table terms). Gradients: a Chebyshev derivative loses about
  // n^2 / width of the fit's accuracy, so they are checked relative to |grad W| to the bound the
  // near-field tables meet (TablesAgreeWithTheEigenfunctionSeries; worst here ~3e-8 at K h = 0.05),
  // |grad W| floored at 1e-3 (K + 1/h)^2 where it nearly vanishes (on the bed at K h = 30).
  constexpr double kMaxAbsError = 2e-10;  // times (K + 1/h) [1/m]
  constexpr double kMaxRelErrorGradientTable = 1e-7;
  double worst_value = 0.0, worst_gradient = 0.0;
  for (double kh : {0.05, 1.0, 5.0, 30.0}) {
    const FiniteDepthGreen& green = Green(kh);
    const double h = kDepth;
    const double scale = kh / h + 1.0 / h;
    EXPECT_GT(green.EvanescentDistance(), green.FarFieldDistance());
    EXPECT_LT(green.EvanescentDistance(), 20.0 * h);
    for (double rh : {0.5, 0.51, 0.7, 1.0, 1.6, 2.5, 4.0, 7.0, 12.0, 30.0}) {
      for (double zh : {0.0, -0.01, -0.3, -0.99, -1.0}) {
        for (double zetah : {0.0, -0.2, -0.7, -1.0}) {
          const Eigen::Vector3d x(rh * h * 0.6, rh * h * 0.8, zh * h), xi(0.0, 0.0, zetah * h);
          std::complex<double> a, b;
          Eigen::Vector3cd ga, gb;
          green.WavePart(x, xi, &a, &ga);
          green.WavePartBySeries(x, xi, &b, &gb);
          EXPECT_LT(std::abs(a - b), kMaxAbsError * scale) << kh << " " << rh << " " << zh;
          const double e_gradient = (ga - gb).norm() / std::max(gb.norm(), 1e-3 * scale * scale);
          EXPECT_LT(e_gradient, kMaxRelErrorGradientTable) << kh << " " << rh << " " << zh;
          worst_value = std::max(worst_value, std::abs(a - b) / scale);
          worst_gradient = std::max(worst_gradient, e_gradient);
        }
      }
    }
  }
  std::printf("far-field table vs series: value %.2e (K + 1/h), gradient %.2e relative\n",
              worst_value, worst_gradient);
}

TEST(FiniteDepthGreen, GradientMatchesFiniteDifferences) {
  for (double kh : {0.05, 1.0, 5.0, 30.0}) {
    const FiniteDepthGreen& green = Green(kh);
    const double h = kDepth, step = 1e-5 * h;
    for (double rh : {0.01, 0.2, 0.49, 0.51, 3.0}) {
      for (double zh : {-0.01, -0.4, -0.98}) {
        const Eigen::Vector3d x(0.8 * rh * h, -0.6 * rh * h, zh * h), xi(0.0, 0.0, -0.3 * h);
        std::complex<double> w;
        Eigen::Vector3cd grad, fd;
        green.WavePart(x, xi, &w, &grad);
        for (int d = 0; d < 3; ++d) {
          Eigen::Vector3d xp = x, xm = x;
          xp[d] += step;
          xm[d] -= step;
          std::complex<double> wp, wm;
          green.WavePart(xp, xi, &wp, nullptr);
          green.WavePart(xm, xi, &wm, nullptr);
          fd[d] = (wp - wm) / (2.0 * step);
        }
        EXPECT_LT((grad - fd).norm(), 1e-6 * (grad.norm() + std::abs(w) / h))
            << kh << " " << rh << " " << zh << ": " << grad.transpose() << " vs " << fd.transpose();
      }
    }
  }
}

// The tables' samples are computed on several threads (issue 13): the same object bit for bit
// whatever the count, so a BEM result does not depend on the thread count.
TEST(FiniteDepthGreen, TablesAreTheSameOnOneAndTwoThreads) {
  for (double kh : {0.05, 1.0, 30.0}) {
    const FiniteDepthGreen one(OmegaFor(kh, kDepth), kDepth, kG, 1);
    const FiniteDepthGreen two(OmegaFor(kh, kDepth), kDepth, kG, 2);
    ASSERT_EQ(one.TablePatchCount(), two.TablePatchCount()) << "K h = " << kh;
    for (double rh : {0.0, 0.01, 0.3, 0.9, 2.5, 7.0}) {
      for (double zh : {-0.999, -0.5, -0.02, 0.0}) {
        const Eigen::Vector3d x(rh * kDepth, 0.0, zh * kDepth), xi(0.0, 0.0, -0.3 * kDepth);
        std::complex<double> a, b;
        Eigen::Vector3cd ga, gb;
        one.WavePart(x, xi, &a, &ga);
        two.WavePart(x, xi, &b, &gb);
        EXPECT_EQ(a, b) << "K h = " << kh << ", R/h = " << rh << ", z/h = " << zh;
        EXPECT_EQ(ga, gb) << "K h = " << kh << ", R/h = " << rh << ", z/h = " << zh;
      }
    }
  }
}

TEST(FiniteDepthGreen, IsSymmetricInItsTwoPoints) {
  for (double kh : {0.05, 1.0, 30.0}) {
    const FiniteDepthGreen& green = Green(kh);
    const double h = kDepth;
    for (double rh : {0.001, 0.1, 0.4, 1.5}) {
      const Eigen::Vector3d x(rh * h, 0.3, -0.1 * h), xi(0.2, 0.3 + 0.1 * h, -0.7 * h);
      std::complex<double> a, b;
      green.WavePart(x, xi, &a, nullptr);
      green.WavePart(xi, x, &b, nullptr);
      EXPECT_LT(std::abs(a - b), 1e-12 * std::abs(a));
    }
  }
}

TEST(FiniteDepthGreen, SatisfiesTheFreeSurfaceAndBottomConditions) {
  for (double kh : {0.05, 1.0, 5.0, 30.0}) {
    const FiniteDepthGreen& green = Green(kh);
    const double h = kDepth, K = green.FrequencyParameter();
    for (double rh : {0.01, 0.2, 0.6, 4.0}) {
      for (double zetah : {-0.05, -0.5, -0.95}) {
        const Eigen::Vector3d xi(0.0, 0.0, zetah * h);
        std::complex<double> g, g_z;
        // -K G + dG/dz = 0 on z = 0, with dG/dz analytic and by a one-sided difference.
        const Eigen::Vector3d top(rh * h, 0.0, 0.0);
        FullG(green, top, xi, &g, &g_z);
        const double scale = std::abs(K * g) + std::abs(g_z);
        EXPECT_LT(std::abs(-K * g + g_z), 1e-7 * scale) << kh << " " << rh << " " << zetah;
        const double dz = 1e-4 * h;
        std::complex<double> g1, g2, unused;
        FullG(green, top - Eigen::Vector3d(0, 0, dz), xi, &g1, &unused);
        FullG(green, top - Eigen::Vector3d(0, 0, 2 * dz), xi, &g2, &unused);
        const std::complex<double> fd = (3.0 * g - 4.0 * g1 + g2) / (2.0 * dz);
        EXPECT_LT(std::abs(-K * g + fd), 1e-5 * scale) << kh << " " << rh << " " << zetah;
        // dG/dz = 0 on z = -h.
        const Eigen::Vector3d bottom(rh * h, 0.0, -h);
        FullG(green, bottom, xi, &g, &g_z);
        EXPECT_LT(std::abs(g_z), 1e-7 * std::abs(g) / h) << kh << " " << rh << " " << zetah;
      }
    }
  }
}

TEST(FiniteDepthGreen, FarFieldIsTheOutgoingPropagatingMode) {
  // At R >> h the evanescent modes vanish: G -> -2 pi i C0 cosh cosh H0^(2)(k0 R) ~ e^{-i k0 R}.
  for (double kh : {0.05, 1.0, 5.0}) {
    const FiniteDepthGreen& green = Green(kh);
    const double h = kDepth, k0 = green.WaveNumber();
    const FiniteDepthReference reference(kh / h, k0, h);
    for (double rh : {15.0, 40.0}) {
      const double r = rh * h, z = -0.2 * h, zeta = -0.6 * h;
      const Eigen::Vector3d x(r, 0.0, z), xi(0.0, 0.0, zeta);
      std::complex<double> w;
      green.WavePart(x, xi, &w, nullptr);
      const std::complex<double> h02(std::cyl_bessel_j(0.0, k0 * r),
                                     -std::cyl_neumann(0.0, k0 * r));
      const std::complex<double> mode = -2.0 * M_PI * std::complex<double>(0.0, 1.0) *
                                        reference.C0() * std::cosh(k0 * (z + h)) *
                                        std::cosh(k0 * (zeta + h)) * h02;
      const double rankine = 1.0 / std::hypot(r, z - zeta) + 1.0 / std::hypot(r, z + zeta) +
                             1.0 / std::hypot(r, z + zeta + 2 * h);
      EXPECT_LT(std::abs(w + rankine - mode), 1e-9 * std::abs(mode)) << kh << " " << rh;
    }
  }
}

TEST(FiniteDepthGreen, TendsToTheDeepWaterFunction) {
  // As h -> inf at fixed K and points, W -> W_deep - 1 / sqrt(R^2 + 4 h^2) + O(1 / (K h^2)),
  // W_deep = 2 K f(KR, -Kv) - 2 pi i K e^{Kv} J0(KR). Check the error falls as 1 / h^2.
  const double K = 1.0;
  double previous = 0.0;
  for (double kh : {10.0, 20.0, 40.0}) {
    const double h = kh / K;
    const FiniteDepthGreen& green = Green(kh, h);
    double worst = 0.0;
    for (double r : {0.01, 0.5, 2.0}) {
      for (double v_half : {-0.01, -0.5, -1.5}) {
        const Eigen::Vector3d x(r, 0.0, v_half), xi(0.0, 0.0, v_half);
        std::complex<double> w;
        green.WavePart(x, xi, &w, nullptr);
        const double v = 2.0 * v_half;
        const auto f = FiniteDepthReference::DeepWaterF(K * r, -K * v);
        const std::complex<double> deep(
            2.0 * K * f[0], -2.0 * M_PI * K * std::exp(K * v) * std::cyl_bessel_j(0.0, K * r));
        const double error = std::abs(w - deep + 1.0 / std::hypot(r, 2.0 * h)) / std::abs(deep);
        worst = std::max(worst, error);
      }
    }
    std::printf("K h = %g: |W - W_deep + 1/r3| / |W_deep| <= %.2e\n", kh, worst);
    EXPECT_LT(worst, 2.0 / (kh * kh));
    if (previous > 0.0) {
      EXPECT_LT(worst, 0.35 * previous);
    }
    previous = worst;
  }
}

}  // namespace
}  // namespace flapfarm::hydro
