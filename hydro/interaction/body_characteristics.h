#ifndef FLAPFARM_HYDRO_INTERACTION_BODY_CHARACTERISTICS_H_
#define FLAPFARM_HYDRO_INTERACTION_BODY_CHARACTERISTICS_H_

// What the interaction model needs to know of one isolated body at one frequency, in its own
// frame (origin at the centre of its circumscribing circle, x along its axis) and in the partial
// waves of partial_waves.h (Kagemoto & Yue 1986; McNatt, Venugopal & Forehand 2015):
// - the diffraction transfer matrix (DTM) B: an incident field with regular-wave coefficients a
//   scatters the outgoing field with coefficients B a;
// - the force transfer matrix F: the force on each mode (excitation, from the incident field and
//   the body's own scattered one together) is F a;
// - the radiation characteristics R: the body moving in mode q with unit velocity radiates the
//   outgoing coefficients R(:, q); and its isolated added mass and damping.
// A fixed body has no modes (F may still name force components, e.g. surge and sway, with R
// empty). Coefficients are potentials at the free surface [m^2/s] (Z_m(0) = 1).
//
// Plain values; copied freely.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hydro/interaction/partial_waves.h"
#include "hydro/waves/environment.h"

namespace flapfarm::hydro {

struct BodyCharacteristics {
  PartialWaveBasis basis;
  double radius_m = 0.0;  // [m] circumscribing circle of the body in plan (the partial-wave
                          // expansions hold outside it)
  std::vector<std::string> force_names;   // one per row of force_transfer, e.g. "surge"
  Eigen::MatrixXcd diffraction_transfer;  // D x D [-]
  Eigen::MatrixXcd force_transfer;        // F x D [N (or N m) per m^2/s of incident coefficient]
  // Radiation, for a body whose force components are also its degrees of freedom (else empty):
  Eigen::MatrixXcd radiation;  // D x F [m^2/s per unit mode velocity]
  Eigen::MatrixXd added_mass;  // F x F [kg, kg m, kg m^2] isolated body
  Eigen::MatrixXd damping;     // F x F [kg/s, ...] isolated body
};

// The analytic characteristics of a vertical circular cylinder of radius a standing on the sea
// bed and piercing the free surface (MacCamy & Fuchs 1954 for the propagating mode; the same
// Neumann condition on r = a for the evanescent ones): the DTM is diagonal,
//   B_0n = -J_n'(k_0 a) / H2_n'(k_0 a),  B_mn = -I_n'(k_m a) / K_n'(k_m a),
// and the horizontal force (force names "surge", "sway") per unit incident coefficient follows
// from the Wronskians: the surface potential of order n is Z_m(z) e^{i n theta} times
// -2 i / (pi k_0 a H2_n'(k_0 a)) or -1 / (k_m a K_n'(k_m a)), and only n = +-1 push sideways.
// The cylinder is fixed (no radiation). Precondition: radius > 0.
BodyCharacteristics BottomMountedCylinderCharacteristics(const PartialWaveBasis& basis,
                                                         double radius_m,
                                                         const Environment& environment);

// The characteristics in the smaller basis (max_order, evanescent_modes) <= c's: the sub-blocks
// of its matrices (each entry is a projection on one pair of partial waves, independent of the
// truncation), so one BEM solve gives every smaller truncation. Precondition: not larger.
BodyCharacteristics TruncateCharacteristics(const BodyCharacteristics& c, int max_order,
                                            int evanescent_modes);

}  // namespace flapfarm::hydro

#endif  // FLAPFARM_HYDRO_INTERACTION_BODY_CHARACTERISTICS_H_
