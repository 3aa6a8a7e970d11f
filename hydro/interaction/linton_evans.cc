#include "hydro/interaction/linton_evans.h"

#include <Eigen/LU>
#include <cmath>

#include "base/check.h"

namespace flapfarm::hydro {

namespace {

using Cd = std::complex<double>;

// H2_n(x) = J_n(x) - i Y_n(x) for any integer n (H2_{-n} = (-1)^n H2_n).
Cd Hankel2(int n, double x) {
  const int m = n < 0 ? -n : n;
  const double s = (n < 0 && m % 2 != 0) ? -1.0 : 1.0;
  return s * Cd(std::cyl_bessel_j(m, x), -std::cyl_neumann(m, x));
}
Cd Hankel2Prime(int n, double x) { return 0.5 * (Hankel2(n - 1, x) - Hankel2(n + 1, x)); }
double BesselJPrime(int n, double x) {
  auto j = [x](int order) {
    const int m = order < 0 ? -order : order;
    const double s = (order < 0 && m % 2 != 0) ? -1.0 : 1.0;
    return s * std::cyl_bessel_j(m, x);
  };
  return 0.5 * (j(n - 1) - j(n + 1));
}

}  // namespace

std::vector<CylinderForce> LintonEvansForces(double k, double depth, double radius,
                                             const std::vector<Eigen::Vector2d>& centres,
                                             double heading, int max_order, double rho, double g) {
  FLAPFARM_CHECK(k > 0.0 && depth > 0.0 && radius > 0.0 && max_order >= 0);
  const int count = static_cast<int>(centres.size());
  const int orders = 2 * max_order + 1;
  for (int j = 0; j < count; ++j) {
    for (int i = j + 1; i < count; ++i) {
      FLAPFARM_CHECK_MSG((centres[i] - centres[j]).norm() > 2.0 * radius, "cylinders overlap");
    }
  }
  const double ka = k * radius;
  std::vector<Cd> z(orders);
  for (int n = -max_order; n <= max_order; ++n) {
    z[n + max_order] = BesselJPrime(n, ka) / Hankel2Prime(n, ka);
  }
  const Cd i(0.0, 1.0);
  Eigen::MatrixXcd system = Eigen::MatrixXcd::Identity(count * orders, count * orders);
  Eigen::VectorXcd rhs(count * orders);
  for (int c = 0; c < count; ++c) {  // cylinder k of the paper
    const double phase =
        k * (centres[c].x() * std::cos(heading) + centres[c].y() * std::sin(heading));
    for (int m = -max_order; m <= max_order; ++m) {
      const int row = c * orders + m + max_order;
      rhs(row) = -std::exp(-i * phase) * std::exp(-i * (m * (M_PI / 2 + heading)));
      for (int j = 0; j < count; ++j) {
        if (j == c) continue;
        const Eigen::Vector2d d = centres[c] - centres[j];
        const double distance = d.norm();
        const double angle = std::atan2(d.y(), d.x());
        for (int n = -max_order; n <= max_order; ++n) {
          system(row, j * orders + n + max_order) +=
              z[n + max_order] * std::exp(i * ((n - m) * angle)) * Hankel2(n - m, k * distance);
        }
      }
    }
  }
  const Eigen::VectorXcd a = system.partialPivLu().solve(rhs);
  const Cd h1p = Hankel2Prime(1, ka);
  const double scale = 2.0 * rho * g * std::tanh(k * depth) / (k * k);
  std::vector<CylinderForce> forces(count);
  for (int c = 0; c < count; ++c) {
    const Cd a_plus = max_order >= 1 ? a(c * orders + max_order + 1) : Cd(0.0);
    const Cd a_minus = max_order >= 1 ? a(c * orders + max_order - 1) : Cd(0.0);
    forces[c].x = -i * scale * (a_plus - a_minus) / h1p;
    forces[c].y = scale * (a_plus + a_minus) / h1p;
  }
  return forces;
}

}  // namespace flapfarm::hydro
