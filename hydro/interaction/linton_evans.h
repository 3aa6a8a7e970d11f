#ifndef FLAPFARM_HYDRO_INTERACTION_LINTON_EVANS_H_
#define FLAPFARM_HYDRO_INTERACTION_LINTON_EVANS_H_

// The exact multiple-scattering solution of Linton & Evans (1990, J. Fluid Mech. 215, "The
// interaction of waves with arrays of vertical circular cylinders") for identical vertical
// circular cylinders of radius a standing on the sea bed and piercing the surface, in depth h,
// written for flapfarm's exp(+i omega t) (their exp(-i omega t) conjugated: H1 -> H2, i -> -i).
// Near cylinder k the scattered potential is (i g / omega) Z_0(z) sum_n A^k_n Z_n H2_n(k r_k)
// e^{i n t_k} with Z_n = J_n'(ka) / H2_n'(ka), and the A^k_n solve
//   A^k_m + sum_{j != k} sum_n A^j_n Z_n e^{i (n - m) a_jk} H2_{n-m}(k R_jk)
//       = -e^{-i k (x_k cos beta + y_k sin beta)} e^{-i m (pi/2 + beta)},
// R_jk, a_jk the distance and direction from cylinder j to cylinder k, orders |n|, |m| <= N.
// The horizontal force per unit wave amplitude on cylinder k then has the closed form
//   F_x = -2 i rho g tanh(kh) (A^k_1 - A^k_-1) / (k^2 H2_1'(ka)),
//   F_y =  2   rho g tanh(kh) (A^k_1 + A^k_-1) / (k^2 H2_1'(ka)).
// It is the reference the general interaction model (interaction_solver.h) is checked against.
// Plain double; pure function.

#include <Eigen/Core>
#include <complex>
#include <vector>

namespace flapfarm::hydro {

struct CylinderForce {
  std::complex<double> x;  // [N/m] per unit wave amplitude, exp(+i omega t)
  std::complex<double> y;  // [N/m]
};

// Forces on each cylinder (centres [m]) for wave number k [rad/m], depth h [m], radius a [m],
// heading beta [rad], truncation |n| <= max_order. Preconditions: k, h, a > 0, max_order >= 0,
// centres more than 2a apart (checked).
std::vector<CylinderForce> LintonEvansForces(double k, double depth, double radius,
                                             const std::vector<Eigen::Vector2d>& centres,
                                             double heading, int max_order, double rho, double g);

}  // namespace flapfarm::hydro

#endif  // FLAPFARM_HYDRO_INTERACTION_LINTON_EVANS_H_
