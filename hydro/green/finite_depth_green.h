#ifndef FLAPFARM_HYDRO_GREEN_FINITE_DEPTH_GREEN_H_
#define FLAPFARM_HYDRO_GREEN_FINITE_DEPTH_GREEN_H_

#include <Eigen/Core>
#include <complex>
#include <vector>

#include "hydro/green/green_function.h"

namespace flapfarm::hydro {

// The free-surface Green function in water of constant depth h at one frequency omega, for the
// BEM solver: construct it once per (omega, h), then call WavePart for every pair of points.
// Conventions are those of GreenFunction (exp(+i omega t), G ~ 1/r, K = omega^2 / g):
//
//   G = 1/r + 1/r1 + 1/r2 + W,   r1 = |x - (xi_x, xi_y, -xi_z)|,  r2 = |x - (xi_x, xi_y, -2h -
//   xi_z)|,
//
// so Images() lists the source's mirror in the free surface and in the sea bed, both with
// coefficient +1. W is smooth in the fluid except for a logarithm -2 K log|x - xi_1| at the free
// surface image (only reached when both points lie on z = 0), like the infinite-depth W.
//
// Construction costs tens of milliseconds (it tabulates W for this frequency); each WavePart call
// then costs a fraction of a microsecond to a few microseconds. The object is immutable after
// construction, so one instance may be shared by threads. The tables' samples are computed by
// `threads` OpenMP threads (the table is the same for any count: each sample is computed alone).
class FiniteDepthGreen : public GreenFunction {
 public:
  // Precomputes the wave number, the evanescent roots and the near-field tables for angular
  // frequency omega [rad/s] in water of depth [m] under gravity g [m/s^2]. Preconditions (checked,
  // abort on failure): omega > 0, 0 < depth < inf, g > 0, threads >= 1.
  FiniteDepthGreen(double omega, double depth, double g, int threads = 1);

  double WaveNumber() const override { return k0_; }
  const std::vector<Image>& Images() const override { return images_; }
  // W(x, xi) and its gradient with respect to x; either output may be null. Preconditions: both
  // points in the fluid, -h <= z <= 0 (a rounding excursion of 1e-9 h is clamped).
  void WavePart(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, std::complex<double>* value,
                Eigen::Vector3cd* gradient_x) const override;
  // W with its x and xi gradients from one table evaluation (GreenFunction::WavePartPair).
  void WavePartPair(const Eigen::Vector3d& x, const Eigen::Vector3d& xi,
                    std::complex<double>* value, Eigen::Vector3cd* gradient_x,
                    Eigen::Vector3cd* gradient_xi) const override;

  // The same W from John's eigenfunction series alone, summed until the terms fall below 1e-15
  // relative; slow when R << h (about 12 h / R terms). Precondition R > 0. For tests.
  void WavePartBySeries(const Eigen::Vector3d& x, const Eigen::Vector3d& xi,
                        std::complex<double>* value, Eigen::Vector3cd* gradient_x) const;

  double Depth() const { return h_; }               // [m]
  double FrequencyParameter() const { return K_; }  // omega^2 / g [1/m]
  // Horizontal distance [m] beyond which WavePart uses the eigenfunction series: its evanescent
  // part from the far-field table below EvanescentDistance(), nothing beyond.
  double FarFieldDistance() const { return r_far_; }
  // Horizontal distance [m] beyond which the evanescent modes are below the tables' tolerance.
  double EvanescentDistance() const { return r_evanescent_; }
  // Number of Chebyshev patches in the tables (a measure of construction cost).
  int TablePatchCount() const {
    return static_cast<int>(p_table_.patches.size() + q_table_.patches.size() +
                            e_table_.patches.size());
  }

 private:
  // A tensor Chebyshev approximation on [a0, a1] x [b0, b1]. Cartesian patches use (a, b) =
  // (R, w) or (R, v); polar ones (rho, theta) around the free-surface image.
  struct Patch {
    double a0 = 0.0, a1 = 0.0, b0 = 0.0, b1 = 0.0;
    int n = 0;  // nodes (and coefficients) per dimension
    bool polar = false;
    std::vector<double> c;  // c[j * n + i] multiplies T_i(a) T_j(b)
  };
  // A binary space partition over (R, second coordinate); leaves point at patches.
  struct Node {
    int dim = -1;  // -1: leaf; 0: split in R; 1: split in the second coordinate
    double split = 0.0;
    int child[2] = {-1, -1};
    int patch = -1;
  };
  struct Table {
    std::vector<Node> nodes;
    std::vector<Patch> patches;
  };
  // kE: the evanescent modes of the far field, E(R, w) = 1/2 sum_n 4 C_n cos(k_n w) K0(k_n R) on
  // [R_far, R_evanescent] x [0, 2h] (see the .cc).
  enum class Part { kP, kQ, kE };

  // Real parts of the two functions W is made of in the near field (see the .cc):
  //   P(R, w) = Re Phi(R, w) / 2,  Q(R, v) = Re Phi(R, v + 2h) / 2 - 1 / sqrt(R^2 + v^2).
  double SlowP(double r, double w) const;
  double SlowQ(double r, double v) const;
  double SlowHalfRePhi(double r, double w, bool subtract_image) const;
  double SeriesHalfRePhi(double r, double w, bool subtract_image) const;
  double IntegralHalfRePhi(double r, double w, bool subtract_image) const;
  // The polar remainder S(rho, theta) = Q + 2 K e^{K v} J0(K R) log(rho / h).
  double SlowS(double rho, double theta) const;

  void BuildTable(Part part, Table* table) const;
  int BuildNode(Part part, double a0, double a1, double b0, double b1, int depth,
                Table* table) const;
  // Fits *patch (its domain set) from slow values; returns the largest coefficients of the last two
  // orders in each dimension.
  void FitPatch(Part part, Patch* patch, double* tail_a, double* tail_b) const;
  // Value and partial derivatives of a table at (r, s), s = w for P and v for Q.
  void EvalTable(Part part, const Table& table, double r, double s, double* f, double* f_r,
                 double* f_s) const;

  // C0 cosh(k0 w) and C0 sinh(k0 w) without overflow, for 0 <= w <= 2h.
  double C0Cosh(double w) const;
  double C0Sinh(double w) const;
  // Sums the eigenfunction series of W and its derivatives (d/dR, d/dz) at (R, u, v).
  void SeriesW(double r, double u, double v, std::complex<double>* w, std::complex<double>* w_r,
               std::complex<double>* w_z) const;
  // W at (R, z, zeta) from the tables and the propagating mode, with dW/dR, dW/dz and dW/dzeta.
  void TableW(double r, double z, double zeta, std::complex<double>* w, std::complex<double>* w_r,
              std::complex<double>* w_z, std::complex<double>* w_zeta) const;

  double omega_ = 0.0;      // [rad/s]
  int threads_ = 1;         // OpenMP threads for the tables' samples (construction only)
  double h_ = 0.0;          // [m]
  double g_ = 0.0;          // [m/s^2]
  double K_ = 0.0;          // omega^2 / g [1/m]
  double k0_ = 0.0;         // propagating wave number [1/m]
  double c0_den_ = 0.0;     // 4 k0 h e^{-2 k0 h} + 1 - e^{-4 k0 h}
  std::vector<double> kn_;  // evanescent roots k_n tan(k_n h) = -K [1/m]
  std::vector<double> cn_;  // 4 C_n = 4 (k_n^2 + K^2) / (h (k_n^2 + K^2) - K) [1/m]
  std::vector<Image> images_;
  double r_far_ = 0.0;         // [m] series beyond, tables below
  double r_series_ = 0.0;      // [m] table nodes below this use the wavenumber integral
  double r_evanescent_ = 0.0;  // [m] evanescent modes negligible beyond
  double tolerance_ = 0.0;     // absolute tolerance of the tables [1/m]
  Table p_table_;
  Table q_table_;
  Table e_table_;
};

}  // namespace flapfarm::hydro

#endif  // FLAPFARM_HYDRO_GREEN_FINITE_DEPTH_GREEN_H_
