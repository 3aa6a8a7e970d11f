#include "hydro/interaction/interaction_solver.h"

#include <cmath>
#include <sstream>

namespace flapfarm::hydro {

namespace {

bool SameBasis(const PartialWaveBasis& a, const PartialWaveBasis& b) {
  return a.omega == b.omega && a.depth == b.depth && a.g == b.g && a.max_order == b.max_order &&
         a.evanescent_modes == b.evanescent_modes;
}

}  // namespace

void CheckArrayLayout(const std::vector<BodyCharacteristics>& types,
                      const std::vector<int>& body_types, const std::vector<double>& x,
                      const std::vector<double>& y) {
  FLAPFARM_CHECK(body_types.size() == x.size() && x.size() == y.size());
  if (types.empty() || body_types.empty()) {
    throw InputError("", 0, "layout", "an array needs at least one body and its characteristics");
  }
  for (const BodyCharacteristics& c : types) {
    if (!SameBasis(c.basis, types.front().basis)) {
      throw InputError("", 0, "layout",
                       "every body's characteristics must share one partial-wave basis (omega, "
                       "depth, max_order, evanescent_modes)");
    }
  }
  const int count = static_cast<int>(body_types.size());
  for (int j = 0; j < count; ++j) {
    if (body_types[j] < 0 || body_types[j] >= static_cast<int>(types.size())) {
      throw InputError("", 0, "layout",
                       "body " + std::to_string(j) + ": type " + std::to_string(body_types[j]) +
                           " is not one of the " + std::to_string(types.size()) +
                           " characteristics");
    }
    if (!std::isfinite(x[j]) || !std::isfinite(y[j])) {
      throw InputError("", 0, "layout", "body " + std::to_string(j) + ": position not finite");
    }
  }
  for (int j = 0; j < count; ++j) {
    for (int i = j + 1; i < count; ++i) {
      const double distance = std::hypot(x[i] - x[j], y[i] - y[j]);
      const double ri = types[body_types[i]].radius_m;
      const double rj = types[body_types[j]].radius_m;
      if (!(distance > ri + rj)) {
        std::ostringstream message;
        message << "bodies " << j << " and " << i << ": centres " << distance
                << " m apart, their circumscribing circles (radii " << rj << " m and " << ri
                << " m) overlap; the partial-wave interaction model does not hold there "
                   "(solve this layout with the full BEM)";
        throw InputError("", 0, "layout", message.str());
      }
    }
  }
}

}  // namespace flapfarm::hydro
