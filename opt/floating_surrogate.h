#ifndef FLAPFARM_OPT_FLOATING_SURROGATE_H_
#define FLAPFARM_OPT_FLOATING_SURROGATE_H_

// A model of the floating system's coupled BEM database (hydro/database/floating_system.h: the
// platform's six modes and the N hinge modes, the bodies' rigid-body rows for the hinge forces,
// the Kochin functions for the mean drift) that is continuous and differentiable in the
// separation d, built from the BEM at a handful of separations.
//
// Form: the cubic-spline form of opt/surrogate.h (a natural cubic spline in d of every real and
// imaginary part, on the same NaturalSplineBasis, opt/spline.h), for any N. Quantities of one
// flap carry the phase of the incident wave at its hinge, exp(-i k x_i(d) cos beta), which is
// taken out before the spline and put back exactly (as the two-flap surrogate does): the
// excitation of hinge mode i and of flap body i's rigid-body rows; for the Kochin functions the
// far-field phase of a source at the hinge, exp(+i k x_i(d) cos theta), of hinge mode i's
// radiation column. Everything else (the platform's modes move every body; the diffraction is
// the whole system's) is splined as it is. The fitted forms of opt/surrogate.h (wave phase,
// resonator) are written for two flaps on a fixed platform and are not offered here.
//
// At(d) returns a FloatingSystemDatabase on the build grid (omegas, headings, Kochin angles)
// that opt::EvaluateFloatingSystem takes as it takes a direct BEM database, and optionally its
// derivative in d in the same layout. It never extrapolates.
//
//   std::vector<FloatingSystemSample> samples = ...;  // SolveFloatingSystem at 4-8 separations
//   FloatingSystemSurrogate s = FloatingSystemSurrogate::Build(samples);
//   hydro::FloatingSystemDatabase db, d_db;
//   s.At(40.0, &db, &d_db);
//
// Thread safety: immutable after Build; At may be called from several threads at once.

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "hydro/database/floating_system.h"

namespace flapfarm::opt {

// The BEM of the floating system at one separation (hinges at FloatingPlatformGeometry::HingeX).
struct FloatingSystemSample {
  double separation_m = 0.0;  // [m]
  hydro::FloatingSystemDatabase database;
};

class FloatingSystemSurrogate {
 public:
  // Throws InputError (key "floating_surrogate") naming the first broken rule: fewer than 3
  // samples, a separation twice or <= 0, samples that differ in omegas, headings, modes, bodies,
  // Kochin angles or flap count, or non-finite coefficients (a failed BEM frequency).
  static FloatingSystemSurrogate Build(const std::vector<FloatingSystemSample>& samples);

  // The database at separation d [m] (hydro: added_mass, damping, excitation; bodies: the same;
  // kochin: radiation, diffraction and their forward values; names, omegas, headings, angles
  // copied; froude_krylov, diffraction, haskind and restoring left empty/zero, summaries empty).
  // *d_database (optional): d/dd of the same fields. Throws InputError (key "separation_m")
  // outside [MinSeparation, MaxSeparation].
  void At(double separation_m, hydro::FloatingSystemDatabase* database,
          hydro::FloatingSystemDatabase* d_database = nullptr) const;

  double MinSeparation() const { return separations_.front(); }
  double MaxSeparation() const { return separations_.back(); }
  const std::vector<double>& Separations() const { return separations_; }
  int FlapCount() const { return flap_count_; }

  struct Table;  // one frequency's complex entries over the samples; defined in the .cc

 private:
  std::vector<double> separations_;  // sorted
  int flap_count_ = 0;
  hydro::FloatingSystemDatabase layout_;  // names, grids, sizes (values of the first sample)
  std::vector<std::shared_ptr<const Table>> tables_;  // one per frequency
};

inline constexpr double kAllFrequencies = std::numeric_limits<double>::infinity();

// The surrogate's error against a direct BEM at a separation it was not built from: the largest
// |surrogate - BEM| over the frequencies up to max_omega_rad_s, each entry relative to its own
// scale (mode types mix units): the radiation as q = A - i B / omega (the impedance over
// i omega), entry (i, j) of the coupled q by sqrt(|q_ii q_jj|); each mode's X, each flap's surge
// and heave force row (q and X) and each mode's Kochin function by its own largest magnitude at
// that frequency; every scale floored at 1e-6 of its block's largest
// (entries zero by symmetry).
struct FloatingSurrogateError {
  double separation_m = 0.0;
  double max_omega_rad_s = 0.0;     // [rad/s] the frequencies measured
  double radiation_relative = 0.0;  // the coupled A and B (q = A - i B / omega)
  double excitation_relative = 0.0;
  double body_force_relative = 0.0;  // the flaps' surge and heave rows of `bodies` (q and X)
  double kochin_relative = 0.0;
  std::string BriefReport() const;
};
FloatingSurrogateError MeasureFloatingSurrogateError(const FloatingSystemSurrogate& surrogate,
                                                     const FloatingSystemSample& held_out,
                                                     double max_omega_rad_s = kAllFrequencies);

}  // namespace flapfarm::opt

#endif  // FLAPFARM_OPT_FLOATING_SURROGATE_H_
