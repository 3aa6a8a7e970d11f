#ifndef FLAPFARM_HYDRO_MESH_ARRAY_LAYOUT_H_
#define FLAPFARM_HYDRO_MESH_ARRAY_LAYOUT_H_

// Where the flaps of an array are (issue 14, item 1): K units, each a platform (fixed or floating
// and moored, as the system model of issue 12) carrying its flaps along its own axis, or a single
// flap on the sea bed; the units placed explicitly or by a generator (a line across the waves,
// staggered rows, a grid). BuildArrayLayout turns LayoutOptions into unit and flap positions;
// CheckArrayLayout refuses what cannot be built (two units' footprints overlapping, flaps closer
// than the minimum spacing, a unit outside the lease area) with an InputError naming the key and
// the units. The same distances and lease margins are written on the scalar type, so a layout
// optimiser can hold them as constraints with exact gradients (ceres::Jet).
//
// Frame (DESIGN.md): x along the waves' direction at heading 0, y across, origin anywhere the
// user likes (the lease polygon is in the same frame). A unit's heading turns its axis (the x axis
// of the seed's platform, front flap at -d/2) counter-clockwise from +x.
//
// Thread safety: pure functions.

#include <cmath>
#include <string>
#include <vector>

#include "base/options.h"

namespace flapfarm::hydro {

enum class LayoutGenerator { kExplicit, kLine, kStaggered, kGrid };
std::string ToString(LayoutGenerator g);
bool FromString(const std::string& text, LayoutGenerator* g);

enum class UnitMount { kSeaBed, kFixedPlatform, kFloatingPlatform };
std::string ToString(UnitMount m);
bool FromString(const std::string& text, UnitMount* m);

// [layout]: the array's units and how they are placed.
struct LayoutOptions {
  LayoutGenerator generator = LayoutGenerator::kLine;
  UnitMount mount = UnitMount::kFloatingPlatform;
  int units = 5;                    // line, staggered, grid: how many units
  int flaps_per_unit = 2;           // sea_bed: 1
  double flap_separation_m = 45.0;  // [m] between neighbouring flaps of a unit (the seed's d)
  double unit_heading_deg = 0.0;    // [deg] every unit's axis from +x (generated layouts)
  double spacing_y_m = 150.0;       // [m] between units across the waves (line, rows, grid)
  double spacing_x_m = 150.0;       // [m] between rows along the waves (staggered, grid)
  int rows = 2;                     // staggered, grid: rows along x
  double origin_x_m = 0.0;          // [m] centre of the generated layout
  double origin_y_m = 0.0;          // [m]
  // explicit: one entry per unit (the same length; heading may be empty: all 0).
  std::vector<double> unit_x_m;
  std::vector<double> unit_y_m;
  std::vector<double> unit_heading_list_deg;
  // The flap's plan footprint for the checks: width across its axis and thickness along it. Not
  // in the option table: a study copies them from [flap] (one key, one place).
  double flap_width_m = 18.0;     // [m] the seed's flap (DESIGN.md)
  double flap_thickness_m = 1.8;  // [m]
  // Smallest centre distance between flaps of different units [m] (0: only no overlap).
  double min_flap_spacing_m = 0.0;
  // Lease area: a convex polygon (vertices in order, either direction); empty: no lease limit.
  std::vector<double> lease_x_m;
  std::vector<double> lease_y_m;

  bool IsValid(std::string* error) const;
};
const OptionTable<LayoutOptions>& LayoutOptionTable();

struct LayoutUnit {
  double x_m = 0.0, y_m = 0.0;  // [m] centre of the unit (the platform centre)
  double heading_rad = 0.0;     // [rad] axis from +x, counter-clockwise
  double radius_m = 0.0;        // [m] circumscribing circle of its flaps' footprints, in plan
};

struct LayoutFlap {
  int unit = 0;                 // index into ArrayLayout::units
  double x_m = 0.0, y_m = 0.0;  // [m] centre of the flap's footprint (its hinge line's middle)
  double heading_rad = 0.0;     // [rad] the unit's
};

struct ArrayLayout {
  UnitMount mount = UnitMount::kFloatingPlatform;
  std::vector<LayoutUnit> units;
  std::vector<LayoutFlap> flaps;  // unit after unit, front (most negative along the axis) first
  double flap_radius_m = 0.0;     // [m] circumscribing circle of one flap's footprint
};

// The layout `options` describe. Throws InputError (key "layout.<field>") for options that are
// not valid or describe an impossible layout (CheckArrayLayout).
ArrayLayout BuildArrayLayout(const LayoutOptions& options);

// Overlap of unit footprints (their circumscribing circles), the minimum flap spacing and the
// lease area; throws InputError naming the units, the distance found and the limit.
void CheckArrayLayout(const ArrayLayout& layout, const LayoutOptions& options);

// Signed distances of point (x, y) from each edge of the convex polygon (px, py), positive inside:
// the lease constraints of a unit of radius r are LeaseMargins(...) >= r. Precondition: a convex
// polygon of >= 3 vertices (LayoutOptions::IsValid checks it), either orientation.
template <typename T>
std::vector<T> LeaseMargins(const T& x, const T& y, const std::vector<double>& px,
                            const std::vector<double>& py) {
  const size_t n = px.size();
  double area2 = 0.0;  // twice the signed area: > 0 counter-clockwise
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    area2 += px[i] * py[j] - px[j] * py[i];
  }
  const double orientation = area2 > 0.0 ? 1.0 : -1.0;
  std::vector<T> margins;
  margins.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    const double ex = px[j] - px[i], ey = py[j] - py[i];
    const double length = std::hypot(ex, ey);
    // Left of the edge (inside for a counter-clockwise polygon): cross(e, p - a) > 0.
    margins.push_back(orientation * (ex * (y - py[i]) - ey * (x - px[i])) / length);
  }
  return margins;
}

// Squared centre distance of two points, for spacing constraints that stay smooth at any layout.
template <typename T>
T SquaredDistance(const T& x0, const T& y0, const T& x1, const T& y1) {
  return (x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0);
}

}  // namespace flapfarm::hydro

#endif  // FLAPFARM_HYDRO_MESH_ARRAY_LAYOUT_H_
