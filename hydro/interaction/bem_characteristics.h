#ifndef FLAPFARM_HYDRO_INTERACTION_BEM_CHARACTERISTICS_H_
#define FLAPFARM_HYDRO_INTERACTION_BEM_CHARACTERISTICS_H_

// A body's (or a cluster's) interaction characteristics (body_characteristics.h) from flapfarm's
// BEM, as McNatt, Venugopal & Forehand (2015, Ocean Eng. / J. Ocean Eng. Mar. Energy) and
// Fabregas Flavia, McNatt, Rongere, Babarit & Clement (2016, J. Ocean Eng. Mar. Energy) derive
// them: every regular partial wave of the basis (propagating and evanescent) is an incident
// field of one BEM solve (SolveFrequencyForIncidentFields, one factorisation for all); the
// excitation of each gives the force transfer matrix, and the outgoing coefficients of each
// scattered and radiated potential follow from Green's second identity on the body surface S with
// the regular wave of the opposite order (the identity over the fluid between S and a large
// cylinder, where the orthogonality of e^{i n theta} and of the Z_m leaves one coefficient):
//   A_0p = (-1)^p / (4 i N_0) int_S (phi dpsi_{0,-p}/dn - psi_{0,-p} dphi/dn) dS,
//   A_mp = 1 / (2 pi N_m)       int_S (phi dpsi_{m,-p}/dn - psi_{m,-p} dphi/dn) dS,  m >= 1,
// with n into the fluid, from the Wronskians of (J, H2) and (I, K) (N_m: PartialWaveBasis::
// DepthNorm). Centroid quadrature on each panel, as the BEM's own integrals and Kochin functions.
//
// The mesh is given in the body frame with the centre of its circumscribing circle at x = y = 0;
// `modes` are its degrees of freedom (none for a fixed body: forces are then not available, and
// force_transfer is empty).

#include <vector>

#include "hydro/bem/bem_solver.h"
#include "hydro/bem/modes.h"
#include "hydro/interaction/body_characteristics.h"
#include "hydro/mesh/mesh.h"

namespace flapfarm::hydro {

// The characteristics of `mesh` with degrees of freedom `modes` at basis.omega. radius_m: the
// circumscribing circle; throws InputError when a wetted panel vertex lies outside it, and as
// SolveFrequency for bad input. On a failed solve (*summary not kSuccess) the returned value is
// empty (Size 0 matrices).
BodyCharacteristics BodyCharacteristicsFromBem(const Mesh& mesh, const std::vector<Mode>& modes,
                                               const Environment& environment,
                                               const PartialWaveBasis& basis, double radius_m,
                                               const BemOptions& options, BemCache* cache,
                                               BemSummary* summary);

// The smallest radius about the z axis holding every wetted panel vertex of `mesh` [m].
double CircumscribingRadius(const Mesh& mesh);

}  // namespace flapfarm::hydro

#endif  // FLAPFARM_HYDRO_INTERACTION_BEM_CHARACTERISTICS_H_
