#ifndef FLAPFARM_HYDRO_INTERACTION_ARRAY_COEFFICIENTS_H_
#define FLAPFARM_HYDRO_INTERACTION_ARRAY_COEFFICIENTS_H_

// The bridge from the interaction model to the one system model (hydro/dynamics/system_model.h):
// the hinge coefficients of a layout at one frequency and heading, as SystemCoefficients<T> of a
// fixed-platform array whose modes are every body's degrees of freedom in order (body 0's, then
// body 1's, ...). With T = ceres::Jet the response, power and AEP of the system model carry exact
// derivatives with respect to the layout. The hinge force rows (hinge reactions) and platform
// modes are not provided yet (left empty).
// Thread safety: pure function.

#include <vector>

#include "hydro/dynamics/system_model.h"
#include "hydro/interaction/body_characteristics.h"
#include "hydro/interaction/interaction_solver.h"

namespace flapfarm::hydro {

// Fills *out (added mass, damping, excitation over all degrees of freedom) for the layout at
// heading [rad]. Every body must have radiation characteristics (a fixed body has no place in
// the system model's mode list yet: InputError). Throws InputError as SolveArray; returns false
// when the interaction system is singular.
template <typename T>
bool ArraySystemCoefficients(const std::vector<BodyCharacteristics>& types,
                             const std::vector<ArrayBody<T>>& bodies, double heading,
                             SystemCoefficients<T>* out) {
  FLAPFARM_CHECK(out != nullptr);
  for (size_t b = 0; b < bodies.size(); ++b) {
    const int type = bodies[b].type;
    if (type >= 0 && type < static_cast<int>(types.size()) && types[type].radiation.size() == 0) {
      throw InputError("", 0, "layout",
                       "body " + std::to_string(b) +
                           " has no radiation characteristics (a fixed body): the system model "
                           "needs every body's degrees of freedom");
    }
  }
  ArraySolution<T> s;
  if (!SolveArray(types, bodies, {heading}, &s)) return false;
  const int dofs = s.radiation_force.rows;
  const double omega = types.front().basis.omega;
  out->omega = omega;
  out->added_mass.Resize(dofs, dofs);
  out->radiation_damping.Resize(dofs, dofs);
  out->excitation.assign(dofs, Complex<T>());
  for (int i = 0; i < dofs; ++i) {
    for (int j = 0; j < dofs; ++j) {
      // -(i omega A + B) = radiation_force.
      out->added_mass(i, j) = -(1.0 / omega) * s.radiation_force(i, j).im;
      out->radiation_damping(i, j) = -s.radiation_force(i, j).re;
    }
  }
  for (size_t b = 0; b < bodies.size(); ++b) {
    for (int p = 0; p < s.excitation[b].rows; ++p) {
      out->excitation[s.dof_offset[b] + p] = s.excitation[b](p, 0);
    }
  }
  out->added_mass_force = DenseMatrix<T>();
  out->radiation_damping_force = DenseMatrix<T>();
  out->excitation_force.clear();
  out->platform_added_mass_force_x.clear();
  out->platform_radiation_damping_force_x.clear();
  return true;
}

}  // namespace flapfarm::hydro

#endif  // FLAPFARM_HYDRO_INTERACTION_ARRAY_COEFFICIENTS_H_
