#include "hydro/mesh/array_layout.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "base/error.h"

namespace flapfarm::hydro {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
// A polygon turning by less than this (relative to its size) at a vertex counts as straight
// there, so collinear vertices of a user's rectangle do not make it "not convex".
constexpr double kConvexityTolerance = 1e-9;

std::string Number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::string UnitName(int k) { return "unit " + std::to_string(k + 1); }

// An IsValid message "layout.key: what" as an InputError with the key apart, so the message
// names it once.
[[noreturn]] void ThrowOptionError(const std::string& why) {
  const size_t colon = why.find(": ");
  if (why.rfind("layout.", 0) == 0 && colon != std::string::npos) {
    throw InputError("", 0, why.substr(0, colon), why.substr(colon + 2));
  }
  throw InputError("", 0, "layout", why);
}

}  // namespace

std::string ToString(LayoutGenerator g) {
  switch (g) {
    case LayoutGenerator::kExplicit:
      return "explicit";
    case LayoutGenerator::kLine:
      return "line";
    case LayoutGenerator::kStaggered:
      return "staggered";
    case LayoutGenerator::kGrid:
      return "grid";
  }
  return "?";
}

bool FromString(const std::string& text, LayoutGenerator* g) {
  for (LayoutGenerator v : {LayoutGenerator::kExplicit, LayoutGenerator::kLine,
                            LayoutGenerator::kStaggered, LayoutGenerator::kGrid}) {
    if (text == ToString(v)) {
      *g = v;
      return true;
    }
  }
  return false;
}

std::string ToString(UnitMount m) {
  switch (m) {
    case UnitMount::kSeaBed:
      return "sea_bed";
    case UnitMount::kFixedPlatform:
      return "fixed_platform";
    case UnitMount::kFloatingPlatform:
      return "floating_platform";
  }
  return "?";
}

bool FromString(const std::string& text, UnitMount* m) {
  for (UnitMount v :
       {UnitMount::kSeaBed, UnitMount::kFixedPlatform, UnitMount::kFloatingPlatform}) {
    if (text == ToString(v)) {
      *m = v;
      return true;
    }
  }
  return false;
}

const OptionTable<LayoutOptions>& LayoutOptionTable() {
  using O = LayoutOptions;
  static const OptionTable<O> table = {
      EnumOption<O>("generator", "how the units are placed: explicit lists or a generator",
                    &O::generator,
                    {LayoutGenerator::kExplicit, LayoutGenerator::kLine,
                     LayoutGenerator::kStaggered, LayoutGenerator::kGrid}),
      EnumOption<O>("mount", "what carries the flaps of a unit", &O::mount,
                    {UnitMount::kSeaBed, UnitMount::kFixedPlatform, UnitMount::kFloatingPlatform}),
      IntOption<O>("units", "-", "units of a generated layout", &O::units, 1, 1000),
      IntOption<O>("flaps_per_unit", "-", "flaps along each unit's axis (sea_bed: 1)",
                   &O::flaps_per_unit, 1, 20),
      DoubleOption<O>("flap_separation_m", "m", "distance between neighbouring flaps of a unit",
                      &O::flap_separation_m, 0.0, 1000.0),
      DoubleOption<O>("unit_heading_deg", "deg", "every generated unit's axis from +x",
                      &O::unit_heading_deg, -360.0, 360.0),
      DoubleOption<O>("spacing_y_m", "m", "between units across the waves", &O::spacing_y_m, 0.0,
                      1e5),
      DoubleOption<O>("spacing_x_m", "m", "between rows along the waves (staggered, grid)",
                      &O::spacing_x_m, 0.0, 1e5),
      IntOption<O>("rows", "-", "rows along x (staggered, grid)", &O::rows, 1, 100),
      DoubleOption<O>("origin_x_m", "m", "centre of a generated layout", &O::origin_x_m, -1e6, 1e6),
      DoubleOption<O>("origin_y_m", "m", "centre of a generated layout", &O::origin_y_m, -1e6, 1e6),
      DoubleListOption<O>("unit_x_m", "m", "explicit: x of each unit's centre", &O::unit_x_m, -1e6,
                          1e6, true),
      DoubleListOption<O>("unit_y_m", "m", "explicit: y of each unit's centre", &O::unit_y_m, -1e6,
                          1e6, true),
      DoubleListOption<O>("unit_heading_list_deg", "deg",
                          "explicit: each unit's axis from +x (empty: all 0)",
                          &O::unit_heading_list_deg, -360.0, 360.0, true),
      DoubleOption<O>("min_flap_spacing_m", "m",
                      "smallest centre distance between flaps of different units (0: no overlap "
                      "only)",
                      &O::min_flap_spacing_m, 0.0, 1e5),
      DoubleListOption<O>("lease_x_m", "m", "lease area: x of a convex polygon's vertices",
                          &O::lease_x_m, -1e6, 1e6, true),
      DoubleListOption<O>("lease_y_m", "m", "lease area: y of a convex polygon's vertices",
                          &O::lease_y_m, -1e6, 1e6, true),
  };
  return table;
}

bool LayoutOptions::IsValid(std::string* error) const {
  if (!CheckOptionBounds(LayoutOptionTable(), *this, "layout", error)) return false;
  if (mount == UnitMount::kSeaBed && flaps_per_unit != 1) {
    *error =
        "layout.flaps_per_unit: a sea_bed unit is one flap, got " + std::to_string(flaps_per_unit);
    return false;
  }
  if (flaps_per_unit > 1 && !(flap_separation_m > flap_thickness_m)) {
    *error = "layout.flap_separation_m: expected more than the flap thickness (" +
             Number(flap_thickness_m) + " m) so a unit's flaps do not overlap, got " +
             Number(flap_separation_m) + " m";
    return false;
  }
  if (generator == LayoutGenerator::kExplicit) {
    if (unit_x_m.empty() || unit_x_m.size() != unit_y_m.size()) {
      *error =
          "layout.unit_y_m: an explicit layout needs unit_x_m and unit_y_m of one length "
          "(>= 1), got " +
          std::to_string(unit_x_m.size()) + " and " + std::to_string(unit_y_m.size());
      return false;
    }
    if (!unit_heading_list_deg.empty() && unit_heading_list_deg.size() != unit_x_m.size()) {
      *error = "layout.unit_heading_list_deg: expected one heading per unit (" +
               std::to_string(unit_x_m.size()) + ") or none, got " +
               std::to_string(unit_heading_list_deg.size());
      return false;
    }
  } else if (!unit_x_m.empty() || !unit_y_m.empty() || !unit_heading_list_deg.empty()) {
    *error = "layout.unit_x_m: explicit positions are given but layout.generator is '" +
             ToString(generator) + "' (set generator = \"explicit\" or remove the lists)";
    return false;
  }
  if (generator == LayoutGenerator::kGrid && units % rows != 0) {
    *error = "layout.units: a grid of " + std::to_string(rows) +
             " rows needs a multiple of rows units, got " + std::to_string(units);
    return false;
  }
  if (generator != LayoutGenerator::kExplicit && units > 1 && !(spacing_y_m > 0.0)) {
    *error = "layout.spacing_y_m: expected > 0 m for " + std::to_string(units) + " units";
    return false;
  }
  if (lease_x_m.size() != lease_y_m.size()) {
    *error = "layout.lease_y_m: expected as many vertices as lease_x_m (" +
             std::to_string(lease_x_m.size()) + "), got " + std::to_string(lease_y_m.size());
    return false;
  }
  if (!lease_x_m.empty()) {
    const size_t n = lease_x_m.size();
    if (n < 3) {
      *error = "layout.lease_x_m: a lease polygon needs >= 3 vertices, got " + std::to_string(n);
      return false;
    }
    double scale = 0.0;
    for (size_t i = 0; i < n; ++i) {
      scale = std::max(scale, std::hypot(lease_x_m[i] - lease_x_m[0], lease_y_m[i] - lease_y_m[0]));
    }
    double sign = 0.0, area2 = 0.0;
    for (size_t i = 0; i < n; ++i) {
      const size_t j = (i + 1) % n, k = (i + 2) % n;
      area2 += lease_x_m[i] * lease_y_m[j] - lease_x_m[j] * lease_y_m[i];
      const double cross = (lease_x_m[j] - lease_x_m[i]) * (lease_y_m[k] - lease_y_m[j]) -
                           (lease_y_m[j] - lease_y_m[i]) * (lease_x_m[k] - lease_x_m[j]);
      if (std::abs(cross) <= kConvexityTolerance * scale * scale) continue;
      if (sign != 0.0 && cross * sign < 0.0) {
        *error =
            "layout.lease_x_m: the lease polygon must be convex (its lease margins are the "
            "optimiser's constraints); it turns the other way at vertex " +
            std::to_string(j + 1);
        return false;
      }
      sign = cross;
    }
    if (!(std::abs(area2) > kConvexityTolerance * scale * scale)) {
      *error = "layout.lease_x_m: the lease polygon has no area";
      return false;
    }
  }
  return true;
}

ArrayLayout BuildArrayLayout(const LayoutOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) ThrowOptionError(why);
  ArrayLayout layout;
  layout.mount = o.mount;
  layout.flap_radius_m = 0.5 * std::hypot(o.flap_width_m, o.flap_thickness_m);
  const double half_length = 0.5 * (o.flaps_per_unit - 1) * o.flap_separation_m;
  const double unit_radius = half_length + layout.flap_radius_m;
  auto add_unit = [&](double x, double y, double heading) {
    layout.units.push_back({x, y, heading, unit_radius});
  };
  const double heading = o.unit_heading_deg * kDegToRad;
  switch (o.generator) {
    case LayoutGenerator::kExplicit:
      for (size_t k = 0; k < o.unit_x_m.size(); ++k) {
        const double h =
            o.unit_heading_list_deg.empty() ? 0.0 : o.unit_heading_list_deg[k] * kDegToRad;
        add_unit(o.unit_x_m[k], o.unit_y_m[k], h);
      }
      break;
    case LayoutGenerator::kLine:
      for (int k = 0; k < o.units; ++k) {
        add_unit(o.origin_x_m, o.origin_y_m + (k - 0.5 * (o.units - 1)) * o.spacing_y_m, heading);
      }
      break;
    case LayoutGenerator::kStaggered:
    case LayoutGenerator::kGrid: {
      // Units dealt to rows in turn (row r gets units r, r + rows, ...); a staggered layout shifts
      // every other row by half the spacing across the waves.
      const bool staggered = o.generator == LayoutGenerator::kStaggered;
      for (int r = 0; r < o.rows; ++r) {
        int in_row = 0;
        for (int k = r; k < o.units; k += o.rows) ++in_row;
        const double x = o.origin_x_m + (r - 0.5 * (o.rows - 1)) * o.spacing_x_m;
        const double shift = staggered && r % 2 == 1 ? 0.5 * o.spacing_y_m : 0.0;
        for (int c = 0; c < in_row; ++c) {
          add_unit(x, o.origin_y_m + (c - 0.5 * (in_row - 1)) * o.spacing_y_m + shift, heading);
        }
      }
      break;
    }
  }
  for (size_t u = 0; u < layout.units.size(); ++u) {
    const LayoutUnit& unit = layout.units[u];
    for (int f = 0; f < o.flaps_per_unit; ++f) {
      const double along = -half_length + f * o.flap_separation_m;
      layout.flaps.push_back({static_cast<int>(u), unit.x_m + along * std::cos(unit.heading_rad),
                              unit.y_m + along * std::sin(unit.heading_rad), unit.heading_rad});
    }
  }
  CheckArrayLayout(layout, o);
  return layout;
}

void CheckArrayLayout(const ArrayLayout& layout, const LayoutOptions& o) {
  const int n = static_cast<int>(layout.units.size());
  // Units' footprints: disjoint circumscribing circles (the interaction model's condition too).
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      const LayoutUnit& ua = layout.units[a];
      const LayoutUnit& ub = layout.units[b];
      const double d = std::sqrt(SquaredDistance(ua.x_m, ua.y_m, ub.x_m, ub.y_m));
      if (!(d > ua.radius_m + ub.radius_m)) {
        const char* key = o.generator == LayoutGenerator::kExplicit    ? "layout.unit_x_m"
                          : layout.units[a].x_m == layout.units[b].x_m ? "layout.spacing_y_m"
                                                                       : "layout.spacing_x_m";
        throw InputError("", 0, key,
                         UnitName(a) + " and " + UnitName(b) + " are " + Number(d) +
                             " m apart, closer than their footprints' radii " +
                             Number(ua.radius_m) + " + " + Number(ub.radius_m) +
                             " m (circles around each unit's flaps); move them apart "
                             "(spacing_y_m, spacing_x_m or the explicit positions)");
      }
    }
  }
  if (o.min_flap_spacing_m > 0.0) {
    for (size_t i = 0; i < layout.flaps.size(); ++i) {
      for (size_t j = i + 1; j < layout.flaps.size(); ++j) {
        const LayoutFlap& fi = layout.flaps[i];
        const LayoutFlap& fj = layout.flaps[j];
        if (fi.unit == fj.unit) continue;
        const double d = std::sqrt(SquaredDistance(fi.x_m, fi.y_m, fj.x_m, fj.y_m));
        if (d < o.min_flap_spacing_m) {
          throw InputError("", 0, "layout.min_flap_spacing_m",
                           "flaps of " + UnitName(fi.unit) + " and " + UnitName(fj.unit) + " are " +
                               Number(d) + " m apart, less than " + Number(o.min_flap_spacing_m) +
                               " m");
        }
      }
    }
  }
  if (!o.lease_x_m.empty()) {
    for (int u = 0; u < n; ++u) {
      const LayoutUnit& unit = layout.units[u];
      const std::vector<double> m = LeaseMargins(unit.x_m, unit.y_m, o.lease_x_m, o.lease_y_m);
      const double worst = *std::min_element(m.begin(), m.end());
      if (worst < unit.radius_m) {
        throw InputError("", 0, "layout.lease_x_m",
                         UnitName(u) + " at (" + Number(unit.x_m) + ", " + Number(unit.y_m) +
                             ") m reaches outside the lease area: its " + "footprint's radius is " +
                             Number(unit.radius_m) + " m, the nearest edge " + Number(worst) +
                             " m from its centre");
      }
    }
  }
}

}  // namespace flapfarm::hydro
