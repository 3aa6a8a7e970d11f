#include "hydro/green/finite_depth_green.h"

// Method
// ------
// With K = omega^2 / g, R the horizontal distance, u = z - zeta, v = z + zeta, the finite-depth
// Green function (Wehausen and Laitone 1960, eq. 13.18; John 1950) is
//
//   G = 1/r + 1/r2 + PV int_0^inf F(k) J0(k R) dk  - i pi Res,
//   F(k) = 2 (k + K) e^{-kh} cosh k(z+h) cosh k(zeta+h) / (k sinh kh - K cosh kh),
//
// the path passing the pole k0 (k0 tanh k0h = K) so that G ~ exp(-i k0 R) for exp(+i omega t).
// Closing the contour gives John's (1950) eigenfunction series
//
//   G = -2 pi i C0 cosh k0(z+h) cosh k0(zeta+h) H0^(2)(k0 R)
//       + 4 sum_n C_n cos k_n(z+h) cos k_n(zeta+h) K0(k_n R),
//   C0 = (k0^2 - K^2) / (h (k0^2 - K^2) + K),  C_n = (k_n^2 + K^2) / (h (k_n^2 + K^2) - K),
//
// with k_n tan k_n h = -K. The terms decay as exp(-k_n R), (n - 1/2) pi / h < k_n < n pi / h, so
// the series is the method of choice for R >= h / 2 (Newman 1985, "Algorithms for the
// free-surface Green function", J. Eng. Math. 19, 57-67, uses it for R/h > 1/2 too), where at
// most ~25 terms reach 1e-15. Closer to the source it needs ~12 h / R terms, so there:
//
// Near field (R < h/2): tables per frequency. Since
//   cosh k(z+h) cosh k(zeta+h) = (cosh k u + cosh k(v + 2h)) / 2,
// W = G - 1/r - 1/r1 - 1/r2 splits into two functions of two variables each,
//
//   W = P(R, |u|) + Q(R, v) - 2 pi i C0 cosh k0(z+h) cosh k0(zeta+h) J0(k0 R),
//   P(R, w) = Re Phi(R, w) / 2,   Q(R, v) = Re Phi(R, v + 2h) / 2 - 1 / sqrt(R^2 + v^2),
//   Phi(R, w) = PV int_0^inf 2 (k + K) e^{-kh} cosh(k w) / (k sinh kh - K cosh kh) J0(k R) dk,
//
// (the imaginary part is exact and cheap). P is analytic on [0, h/2] x [0, h]: its integrand
// decays at least as e^{-kh}. Q carries the free-surface-image singularity at R = v = 0. For
// large k its integrand is that of the deep-water wave term, 2 K PV int e^{kv} J0(kR) / (k-K),
// up to terms O(e^{-2kh}) which are analytic; and the deep-water term, written through its
// ordinary differential equation in v (Havelock 1955; Newman 1985, eq. 6), is
//   -e^{Kv} J0(KR) log(rho - v) + rho B(R^2, v) + C(R^2, v)
// with B, C entire and rho = sqrt(R^2 + v^2). Hence in polar coordinates (rho, theta) about the
// image point the function S = Q + 2 K e^{Kv} J0(KR) log(rho / h) is analytic, log(rho - v) =
// log rho + log(1 + cos theta) being analytic for theta in [0, pi/2].
//
// P on (R, w), Q on (R, v) and S on (rho, theta) near the corner are approximated by tensor
// Chebyshev interpolants (Trefethen 2013, "Approximation Theory and Approximation Practice",
// ch. 8: geometric convergence for analytic functions) on patches of a binary partition that is
// refined until the last two coefficient orders are below 1e-10 (K + 1/h). The table values come
// from the eigenfunction series (R >= h/50, at most ~650 terms) or, closer to the axis, from the
// wavenumber integral itself (Gauss-Legendre, the pole removed by folding the integrand
// symmetrically about k0). This is in the spirit of the tabulations of Delhommeau's Aquadyn/NEMOH
// and of Newman's Chebyshev approximations, but built per frequency and with the singular part
// removed analytically, so no fit crosses a singularity.
//
// Far field (R >= h/2): the series, its evanescent part tabulated too. Per pair the series costs
// ~20 modified Bessel functions and ~80 trigonometric functions (~3 us, most of a two-flap
// device's assembly, whose flaps are 45 m apart in 70 m of water). With the same identity,
//   4 sum_n C_n cos k_n(z+h) cos k_n(zeta+h) K0(k_n R) = E(R, |u|) + E(R, v + 2h),
//   E(R, w) = 1/2 sum_n 4 C_n cos(k_n w) K0(k_n R),
// one function of two variables, analytic for R >= h/2 (its terms decay as exp(-k_n R)), fitted
// like P and Q on [h/2, R_e] x [0, 2h] to the same tolerance; beyond R_e, where the evanescent
// modes are below a hundredth of that tolerance, they are dropped. The propagating mode
// (J0, Y0 of k0 R) stays exact. This is the splitting Newman (1985) uses for his far-field
// approximation, tabulated here per frequency.
//
// The tests compare against an independent slow evaluation (the wavenumber integral with the
// deep-water term subtracted and evaluated from its Struve-function form) to 1e-6 relative.

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/check.h"
#include "hydro/green/chebyshev_table.h"
#include "hydro/green/special_functions.h"
#include "hydro/waves/dispersion.h"

namespace flapfarm::hydro {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kPatchNodes = 16;    // Chebyshev nodes per dimension and patch
constexpr int kMaxTreeDepth = 24;  // safety net for the partition
constexpr double kFarFieldOverDepth = 0.5;
constexpr double kSeriesNodeOverDepth = 0.02;
constexpr double kSeriesCutoff = 40.0;  // stop the series where k_n R exceeds this
constexpr double kTableRelTolerance = 1e-10;
// Evanescent modes are dropped where they (and h times their R derivative) are below this
// fraction of the table tolerance.
constexpr double kEvanescentFraction = 0.01;

// 16-point Gauss-Legendre rule on [-1, 1].
struct GaussLegendre16 {
  double x[16];
  double w[16];
  GaussLegendre16() {
    const int n = 16;
    for (int i = 0; i < n; ++i) {
      double t = std::cos(kPi * (i + 0.75) / (n + 0.5));
      double dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = t;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (t * p1 - p0) / (t * t - 1.0);
        const double dt = p1 / dp;
        t -= dt;
        if (std::abs(dt) < 1e-16) break;
      }
      x[i] = t;
      w[i] = 2.0 / ((1.0 - t * t) * dp * dp);
    }
  }
};

const GaussLegendre16& Gl16() {
  static const GaussLegendre16 rule;
  return rule;
}

}  // namespace

FiniteDepthGreen::FiniteDepthGreen(double omega, double depth, double g, int threads)
    : omega_(omega), threads_(threads), h_(depth), g_(g) {
  FLAPFARM_CHECK(threads >= 1);
  FLAPFARM_CHECK(omega > 0.0 && std::isfinite(omega));
  FLAPFARM_CHECK(depth > 0.0 && std::isfinite(depth));
  FLAPFARM_CHECK(g > 0.0 && std::isfinite(g));
  K_ = omega * omega / g;
  k0_ = hydro::WaveNumber(omega, depth, g);
  const double x = k0_ * h_;
  c0_den_ = 4.0 * x * std::exp(-2.0 * x) + 1.0 - std::exp(-4.0 * x);

  r_far_ = kFarFieldOverDepth * h_;
  r_series_ = kSeriesNodeOverDepth * h_;
  const int count = static_cast<int>(std::ceil(kSeriesCutoff / (kPi * kSeriesNodeOverDepth))) + 4;
  kn_ = EvanescentWaveNumbers(omega, depth, g, count);
  cn_.resize(kn_.size());
  for (size_t n = 0; n < kn_.size(); ++n) {
    const double s = kn_[n] * kn_[n] + K_ * K_;
    cn_[n] = 4.0 * s / (h_ * s - K_);
  }

  images_ = {Image{-1.0, 0.0, 1.0}, Image{-1.0, -2.0 * h_, 1.0}};
  tolerance_ = kTableRelTolerance * (K_ + 1.0 / h_);
  BuildTable(Part::kP, &p_table_);
  BuildTable(Part::kQ, &q_table_);
  // R_e: the bound sum_n 4 C_n (K0 + h k_n K1)(k_n R) / 2 of |E| and h |dE/dR| falls below a
  // hundredth of the tolerance (it decreases with R; doubling, then bisection).
  auto bound = [&](double r) {
    double sum = 0.0;
    for (size_t n = 0; n < kn_.size(); ++n) {
      double k0v, k1v;
      BesselK01(kn_[n] * r, &k0v, &k1v);
      sum += 0.5 * std::abs(cn_[n]) * (k0v + h_ * kn_[n] * k1v);
    }
    return sum;
  };
  const double target = kEvanescentFraction * tolerance_;
  double lo = r_far_, hi = 2.0 * r_far_;
  while (bound(hi) > target) {
    lo = hi;
    hi *= 2.0;
  }
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (bound(mid) > target ? lo : hi) = mid;
  }
  r_evanescent_ = hi;
  BuildTable(Part::kE, &e_table_);
}

double FiniteDepthGreen::C0Cosh(double w) const {
  return 2.0 * k0_ * std::exp(k0_ * (w - 2.0 * h_)) * (1.0 + std::exp(-2.0 * k0_ * w)) / c0_den_;
}

double FiniteDepthGreen::C0Sinh(double w) const {
  return 2.0 * k0_ * std::exp(k0_ * (w - 2.0 * h_)) * (1.0 - std::exp(-2.0 * k0_ * w)) / c0_den_;
}

// ---- slow evaluations used to build the tables ----

double FiniteDepthGreen::SeriesHalfRePhi(double r, double w, bool subtract_image) const {
  // Re Psi(R, w) = -2 pi C0 cosh(k0 w) Y0(k0 R) + 4 sum C_n cos(k_n w) K0(k_n R), and
  // Psi = 2 / sqrt(R^2 + w^2) + Phi.
  double sum = -2.0 * kPi * C0Cosh(w) * BesselY0(k0_ * r);
  for (size_t n = 0; n < kn_.size(); ++n) {
    const double xn = kn_[n] * r;
    if (xn > kSeriesCutoff) break;
    sum += cn_[n] * std::cos(kn_[n] * w) * BesselK0(xn);
  }
  double value = 0.5 * sum - 1.0 / std::hypot(r, w);
  if (subtract_image) value -= 1.0 / std::hypot(r, w - 2.0 * h_);
  return value;
}

double FiniteDepthGreen::IntegralHalfRePhi(double r, double w, bool subtract_image) const {
  const double h = h_, K = K_;
  const double lambda = 2.0 * h - w;  // decay rate of the integrand
  const double v = w - 2.0 * h;
  auto f = [&](double k) {
    const double d = (k - K) - (k + K) * std::exp(-2.0 * k * h);
    double value;
    if (subtract_image) {
      // (F - 2 e^{kv}) / 2: the 1/r1 part is subtracted analytically.
      value = std::exp(k * v) *
              (2.0 * K + (k + K) * (std::exp(-2.0 * k * w) + std::exp(-2.0 * k * h))) / d;
    } else {
      value = (k + K) * std::exp(-k * lambda) * (1.0 + std::exp(-2.0 * k * w)) / d;
    }
    return value * BesselJ0(k * r);
  };
  const GaussLegendre16& gl = Gl16();
  // Principal value over [0, 2 k0]: fold about the pole, int_0^k0 f(k0 - t) + f(k0 + t) dt.
  double delta = 1.0 / h;
  if (r > 0.0) delta = std::min(delta, 2.0 / r);
  const int m = std::max(1, static_cast<int>(std::ceil(k0_ / delta)));
  const double width = k0_ / m;
  double sum = 0.0;
  for (int p = 0; p < m; ++p) {
    const double t0 = p * width;
    double part = 0.0;
    for (int i = 0; i < 16; ++i) {
      const double t = t0 + 0.5 * width * (1.0 + gl.x[i]);
      part += gl.w[i] * (f(k0_ - t) + f(k0_ + t));
    }
    sum += 0.5 * width * part;
  }
  // The rest, on panels that widen geometrically where the integrand is smooth.
  double k = 2.0 * k0_;
  for (int panel = 0; panel < 1000000 && lambda * k < 40.0; ++panel) {
    double dk = std::max(1.0 / h, 0.25 * k);
    dk = std::min(dk, 4.0 / lambda);
    if (r > 0.0) dk = std::min(dk, 4.0 / r);
    double part = 0.0;
    for (int i = 0; i < 16; ++i) part += gl.w[i] * f(k + 0.5 * dk * (1.0 + gl.x[i]));
    sum += 0.5 * dk * part;
    k += dk;
  }
  return sum;
}

double FiniteDepthGreen::SlowHalfRePhi(double r, double w, bool subtract_image) const {
  return r >= r_series_ ? SeriesHalfRePhi(r, w, subtract_image)
                        : IntegralHalfRePhi(r, w, subtract_image);
}

double FiniteDepthGreen::SlowP(double r, double w) const {
  return SlowHalfRePhi(r, std::abs(w), false);
}

double FiniteDepthGreen::SlowQ(double r, double v) const {
  return SlowHalfRePhi(r, v + 2.0 * h_, true);
}

double FiniteDepthGreen::SlowS(double rho, double theta) const {
  const double r = rho * std::sin(theta);
  const double v = -rho * std::cos(theta);
  return SlowQ(r, v) + 2.0 * K_ * std::exp(K_ * v) * BesselJ0(K_ * r) * std::log(rho / h_);
}

// ---- tables ----

void FiniteDepthGreen::FitPatch(Part part, Patch* patch, double* tail_a, double* tail_b) const {
  const int n = kPatchNodes;
  patch->n = n;
  std::vector<double> nodes(n);
  for (int i = 0; i < n; ++i) nodes[i] = std::cos(kPi * (i + 0.5) / n);
  std::vector<double> values(n * n);
  // Columns of constant a in parallel: the serial part of a BEM frequency in finite depth is
  // mostly this construction (issue 13's 2-thread scaling); every sample is computed alone, so the
  // table does not depend on the thread count.
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads_) if (threads_ > 1)
  for (int i = 0; i < n; ++i) {
    std::vector<double> k0_column;
    const double a = 0.5 * (patch->a0 + patch->a1) + 0.5 * (patch->a1 - patch->a0) * nodes[i];
    if (part == Part::kE) {
      // E(R, w) = 1/2 sum_n 4 C_n cos(k_n w) K0(k_n R), along a column of constant R.
      k0_column.clear();
      for (size_t m = 0; m < kn_.size() && kn_[m] * a <= kSeriesCutoff; ++m) {
        k0_column.push_back(0.5 * cn_[m] * BesselK0(kn_[m] * a));
      }
      for (int j = 0; j < n; ++j) {
        const double w = 0.5 * (patch->b0 + patch->b1) + 0.5 * (patch->b1 - patch->b0) * nodes[j];
        double sum = 0.0;
        for (size_t m = 0; m < k0_column.size(); ++m) sum += k0_column[m] * std::cos(kn_[m] * w);
        values[i * n + j] = sum;
      }
      continue;
    }
    if (!patch->polar && a >= r_series_) {
      // Series along a column of constant R: the Bessel functions are shared by its nodes.
      k0_column.clear();
      for (size_t m = 0; m < kn_.size() && kn_[m] * a <= kSeriesCutoff; ++m) {
        k0_column.push_back(cn_[m] * BesselK0(kn_[m] * a));
      }
      const double y0 = -2.0 * kPi * BesselY0(k0_ * a);
      for (int j = 0; j < n; ++j) {
        const double b = 0.5 * (patch->b0 + patch->b1) + 0.5 * (patch->b1 - patch->b0) * nodes[j];
        const double w = part == Part::kP ? std::abs(b) : b + 2.0 * h_;
        double sum = y0 * C0Cosh(w);
        for (size_t m = 0; m < k0_column.size(); ++m) sum += k0_column[m] * std::cos(kn_[m] * w);
        double f = 0.5 * sum - 1.0 / std::hypot(a, w);
        if (part == Part::kQ) f -= 1.0 / std::hypot(a, b);
        values[i * n + j] = f;
      }
      continue;
    }
    for (int j = 0; j < n; ++j) {
      const double b = 0.5 * (patch->b0 + patch->b1) + 0.5 * (patch->b1 - patch->b0) * nodes[j];
      double f;
      if (patch->polar) {
        f = SlowS(a, b);
      } else {
        f = part == Part::kP ? SlowP(a, b) : SlowQ(a, b);
      }
      values[i * n + j] = f;
    }
  }
  // Discrete cosine transform in each dimension.
  std::vector<double> cosines(n * n);  // cos(i pi (k + 1/2) / n)
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < n; ++k) cosines[i * n + k] = std::cos(kPi * i * (k + 0.5) / n);
  }
  std::vector<double> half(n * n, 0.0);  // transform over j first
  for (int k = 0; k < n; ++k) {
    for (int jj = 0; jj < n; ++jj) {
      double s = 0.0;
      for (int l = 0; l < n; ++l) s += values[k * n + l] * cosines[jj * n + l];
      half[k * n + jj] = s * (jj == 0 ? 1.0 : 2.0) / n;
    }
  }
  patch->c.assign(n * n, 0.0);
  for (int ii = 0; ii < n; ++ii) {
    for (int jj = 0; jj < n; ++jj) {
      double s = 0.0;
      for (int k = 0; k < n; ++k) s += half[k * n + jj] * cosines[ii * n + k];
      patch->c[jj * n + ii] = s * (ii == 0 ? 1.0 : 2.0) / n;
    }
  }
  *tail_a = 0.0;
  *tail_b = 0.0;
  for (int ii = 0; ii < n; ++ii) {
    for (int jj = 0; jj < n; ++jj) {
      const double c = std::abs(patch->c[jj * n + ii]);
      if (ii >= n - 2) *tail_a = std::max(*tail_a, c);
      if (jj >= n - 2) *tail_b = std::max(*tail_b, c);
    }
  }
}

int FiniteDepthGreen::BuildNode(Part part, double a0, double a1, double b0, double b1, int depth,
                                Table* table) const {
  const int index = static_cast<int>(table->nodes.size());
  table->nodes.emplace_back();
  Patch patch;
  const bool corner = part == Part::kQ && a0 == 0.0 && b1 == 0.0;
  if (corner) {
    patch.polar = true;
    patch.a0 = 0.0;
    patch.a1 = std::hypot(a1, b0);
    patch.b0 = 0.0;
    patch.b1 = 0.5 * kPi;
  } else {
    patch.a0 = a0;
    patch.a1 = a1;
    patch.b0 = b0;
    patch.b1 = b1;
  }
  double tail_a = 0.0, tail_b = 0.0;
  FitPatch(part, &patch, &tail_a, &tail_b);
  if ((tail_a <= tolerance_ && tail_b <= tolerance_) || depth >= kMaxTreeDepth) {
    table->nodes[index].patch = static_cast<int>(table->patches.size());
    table->patches.push_back(std::move(patch));
    return index;
  }
  int dim;
  if (corner) {
    dim = (a1 - a0) >= (b1 - b0) ? 0 : 1;
  } else {
    dim = tail_a >= tail_b ? 0 : 1;
  }
  const double split = dim == 0 ? 0.5 * (a0 + a1) : 0.5 * (b0 + b1);
  int lo, hi;
  if (dim == 0) {
    lo = BuildNode(part, a0, split, b0, b1, depth + 1, table);
    hi = BuildNode(part, split, a1, b0, b1, depth + 1, table);
  } else {
    lo = BuildNode(part, a0, a1, b0, split, depth + 1, table);
    hi = BuildNode(part, a0, a1, split, b1, depth + 1, table);
  }
  Node& node = table->nodes[index];
  node.dim = dim;
  node.split = split;
  node.child[0] = lo;
  node.child[1] = hi;
  return index;
}

void FiniteDepthGreen::BuildTable(Part part, Table* table) const {
  table->nodes.clear();
  table->patches.clear();
  if (part == Part::kP) {
    BuildNode(part, 0.0, r_far_, 0.0, h_, 0, table);
    return;
  }
  if (part == Part::kE) {
    BuildNode(part, r_far_, r_evanescent_, 0.0, 2.0 * h_, 0, table);
    return;
  }
  // Q on [0, R_far] x [-2h, 0], split once at v = -h so the polar corner stays within w > 0.
  table->nodes.emplace_back();
  const int lo = BuildNode(part, 0.0, r_far_, -2.0 * h_, -h_, 1, table);
  const int hi = BuildNode(part, 0.0, r_far_, -h_, 0.0, 1, table);
  Node& root = table->nodes[0];
  root.dim = 1;
  root.split = -h_;
  root.child[0] = lo;
  root.child[1] = hi;
}

void FiniteDepthGreen::EvalTable(Part part, const Table& table, double r, double s, double* f,
                                 double* f_r, double* f_s) const {
  int index = 0;
  while (table.nodes[index].dim >= 0) {
    const Node& node = table.nodes[index];
    const double coordinate = node.dim == 0 ? r : s;
    index = node.child[coordinate >= node.split ? 1 : 0];
  }
  const Patch& patch = table.patches[table.nodes[index].patch];
  double a, b;
  double rho = 0.0, theta = 0.0;
  if (patch.polar) {
    rho = std::max(std::hypot(r, s), 1e-12 * h_);
    theta = std::atan2(r, -s);
    a = rho;
    b = theta;
  } else {
    a = r;
    b = s;
  }
  const int n = patch.n;
  const double sa = 2.0 / (patch.a1 - patch.a0), sb = 2.0 / (patch.b1 - patch.b0);
  const double xa = (a - patch.a0) * sa - 1.0, xb = (b - patch.b0) * sb - 1.0;
  double value = 0.0, d_a = 0.0, d_b = 0.0;
  EvaluateChebyshevSum(patch.c.data(), n, xa, xb, &value, &d_a, &d_b);
  d_a *= sa;
  d_b *= sb;
  if (!patch.polar) {
    *f = value;
    *f_r = d_a;
    *f_s = d_b;
    return;
  }
  // Q = S - 2 K e^{Kv} J0(KR) log(rho / h), back to (R, v).
  const double st = std::sin(theta), ct = std::cos(theta);
  const double s_r = d_a * st + d_b * ct / rho;
  const double s_v = -d_a * ct + d_b * st / rho;
  const double e = 2.0 * K_ * std::exp(K_ * s);
  const double j0 = BesselJ0(K_ * r), j1 = BesselJ1(K_ * r);
  const double lg = std::log(rho / h_);
  const double rho2 = rho * rho;
  *f = value - e * j0 * lg;
  *f_r = s_r - e * (-K_ * j1 * lg + j0 * r / rho2);
  *f_s = s_v - e * (K_ * j0 * lg + j0 * s / rho2);
  (void)part;
}

// ---- evaluation ----

void FiniteDepthGreen::SeriesW(double r, double u, double v, std::complex<double>* w,
                               std::complex<double>* w_r, std::complex<double>* w_z) const {
  const std::complex<double> i(0.0, 1.0);
  const double au = std::abs(u), su = u >= 0.0 ? 1.0 : -1.0;
  const double w2 = v + 2.0 * h_;
  const double a = 0.5 * (C0Cosh(au) + C0Cosh(w2));
  const double a_z = 0.5 * k0_ * (su * C0Sinh(au) + C0Sinh(w2));
  const double x0 = k0_ * r;
  double j0, j1, y0, y1;
  BesselJY(x0, &j0, &j1, &y0, &y1);
  const std::complex<double> h0(j0, -y0), h1(j1, -y1);
  std::complex<double> g = -2.0 * kPi * i * a * h0;
  std::complex<double> g_r = 2.0 * kPi * i * k0_ * a * h1;
  std::complex<double> g_z = -2.0 * kPi * i * a_z * h0;

  // Evanescent modes; extend the roots on demand for very small R (tests only).
  const std::vector<double>* kn = &kn_;
  std::vector<double> more;
  const double needed = kSeriesCutoff / r * h_ / kPi + 2.0;
  if (needed > static_cast<double>(kn_.size())) {
    more = EvanescentWaveNumbers(omega_, h_, g_, static_cast<int>(needed) + 1);
    kn = &more;
  }
  double e = 0.0, e_r = 0.0, e_z = 0.0;
  for (size_t n = 0; n < kn->size(); ++n) {
    const double k = (*kn)[n];
    const double xn = k * r;
    if (xn > kSeriesCutoff) break;
    const double s = k * k + K_ * K_;
    const double c = 4.0 * s / (h_ * s - K_);
    double k0v, k1v;
    BesselK01(xn, &k0v, &k1v);
    const double cc = 0.5 * (std::cos(k * u) + std::cos(k * w2));
    const double sc = -0.5 * k * (std::sin(k * u) + std::sin(k * w2));
    e += c * cc * k0v;
    e_r -= c * cc * k * k1v;
    e_z += c * sc * k0v;
  }
  g += e;
  g_r += e_r;
  g_z += e_z;
  const double r0 = std::hypot(r, u), r1 = std::hypot(r, v), r2 = std::hypot(r, w2);
  const double i0 = 1.0 / (r0 * r0 * r0), i1 = 1.0 / (r1 * r1 * r1), i2 = 1.0 / (r2 * r2 * r2);
  *w = g - 1.0 / r0 - 1.0 / r1 - 1.0 / r2;
  *w_r = g_r + r * (i0 + i1 + i2);
  *w_z = g_z + u * i0 + v * i1 + w2 * i2;
}

namespace {

// Clamps a vertical coordinate into [-h, 0], allowing rounding-level excursions only.
double ClampDepth(double z, double h) {
  FLAPFARM_CHECK(z <= 1e-9 * h && z >= -h * (1.0 + 1e-9));
  return std::clamp(z, -h, 0.0);
}

}  // namespace

void FiniteDepthGreen::WavePartBySeries(const Eigen::Vector3d& x, const Eigen::Vector3d& xi,
                                        std::complex<double>* value,
                                        Eigen::Vector3cd* gradient_x) const {
  const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
  const double r = std::hypot(dx, dy);
  FLAPFARM_CHECK(r > 0.0);
  const double z = ClampDepth(x.z(), h_), zeta = ClampDepth(xi.z(), h_);
  std::complex<double> w, w_r, w_z;
  SeriesW(r, z - zeta, z + zeta, &w, &w_r, &w_z);
  if (value) *value = w;
  if (gradient_x) *gradient_x << w_r * (dx / r), w_r * (dy / r), w_z;
}

void FiniteDepthGreen::TableW(double r, double z, double zeta, std::complex<double>* w_out,
                              std::complex<double>* w_r_out, std::complex<double>* w_z_out,
                              std::complex<double>* w_zeta_out) const {
  // W is a sum of functions of |u| = |z - zeta| and of v = z + zeta: d/dzeta is d/dz with the
  // sign of every |u| part reversed.
  const double u = z - zeta, v = z + zeta;
  const double au = std::abs(u), su = u >= 0.0 ? 1.0 : -1.0;
  const double w2 = v + 2.0 * h_;
  const double a = 0.5 * (C0Cosh(au) + C0Cosh(w2));
  const double a_u = 0.5 * k0_ * su * C0Sinh(au), a_v = 0.5 * k0_ * C0Sinh(w2);
  if (r >= r_far_) {
    // Propagating mode exactly, evanescent modes from the E table (zero beyond R_e), minus the
    // Rankine terms the series contains (as in SeriesW).
    double j0, j1, y0, y1;
    BesselJY(k0_ * r, &j0, &j1, &y0, &y1);
    // -2 pi i a H0^(2), H0^(2) = J0 - i Y0, and its derivatives.
    double re = -2.0 * kPi * a * y0, re_r = 2.0 * kPi * k0_ * a * y1;
    double re_u = -2.0 * kPi * a_u * y0, re_v = -2.0 * kPi * a_v * y0;
    if (r < r_evanescent_) {
      double e1, e1_r, e1_w, e2, e2_r, e2_w;
      EvalTable(Part::kE, e_table_, r, au, &e1, &e1_r, &e1_w);
      EvalTable(Part::kE, e_table_, r, w2, &e2, &e2_r, &e2_w);
      re += e1 + e2;
      re_r += e1_r + e2_r;
      re_u += su * e1_w;
      re_v += e2_w;
    }
    const double r0 = std::hypot(r, u), r1 = std::hypot(r, v), r2 = std::hypot(r, w2);
    const double i0 = 1.0 / (r0 * r0 * r0), i1 = 1.0 / (r1 * r1 * r1), i2 = 1.0 / (r2 * r2 * r2);
    re_u += u * i0;
    re_v += v * i1 + w2 * i2;
    *w_out = {re - 1.0 / r0 - 1.0 / r1 - 1.0 / r2, -2.0 * kPi * a * j0};
    *w_r_out = {re_r + r * (i0 + i1 + i2), 2.0 * kPi * k0_ * a * j1};
    *w_z_out = {re_u + re_v, -2.0 * kPi * (a_u + a_v) * j0};
    if (w_zeta_out) *w_zeta_out = {re_v - re_u, -2.0 * kPi * (a_v - a_u) * j0};
  } else {
    double p, p_r, p_w, q, q_r, q_v;
    EvalTable(Part::kP, p_table_, r, au, &p, &p_r, &p_w);
    EvalTable(Part::kQ, q_table_, r, v, &q, &q_r, &q_v);
    const double x0 = k0_ * r;
    const double j0 = BesselJ0(x0), j1 = BesselJ1(x0);
    *w_out = {p + q, -2.0 * kPi * a * j0};
    *w_r_out = {p_r + q_r, 2.0 * kPi * a * k0_ * j1};
    *w_z_out = {su * p_w + q_v, -2.0 * kPi * (a_u + a_v) * j0};
    if (w_zeta_out) *w_zeta_out = {q_v - su * p_w, -2.0 * kPi * (a_v - a_u) * j0};
  }
}

void FiniteDepthGreen::WavePart(const Eigen::Vector3d& x, const Eigen::Vector3d& xi,
                                std::complex<double>* value, Eigen::Vector3cd* gradient_x) const {
  const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
  const double r = std::hypot(dx, dy);
  const double z = ClampDepth(x.z(), h_), zeta = ClampDepth(xi.z(), h_);
  std::complex<double> w, w_r, w_z;
  TableW(r, z, zeta, &w, &w_r, &w_z, nullptr);
  if (value) *value = w;
  if (gradient_x) {
    if (r > 1e-14 * h_) {
      *gradient_x << w_r * (dx / r), w_r * (dy / r), w_z;
    } else {
      *gradient_x << 0.0, 0.0, w_z;
    }
  }
}

void FiniteDepthGreen::WavePartPair(const Eigen::Vector3d& x, const Eigen::Vector3d& xi,
                                    std::complex<double>* value, Eigen::Vector3cd* gradient_x,
                                    Eigen::Vector3cd* gradient_xi) const {
  const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
  const double r = std::hypot(dx, dy);
  const double z = ClampDepth(x.z(), h_), zeta = ClampDepth(xi.z(), h_);
  std::complex<double> w, w_r, w_z, w_zeta;
  TableW(r, z, zeta, &w, &w_r, &w_z, &w_zeta);
  *value = w;
  if (r > 1e-14 * h_) {
    *gradient_x << w_r * (dx / r), w_r * (dy / r), w_z;
    *gradient_xi << -w_r * (dx / r), -w_r * (dy / r), w_zeta;
  } else {
    *gradient_x << 0.0, 0.0, w_z;
    *gradient_xi << 0.0, 0.0, w_zeta;
  }
}

}  // namespace flapfarm::hydro
