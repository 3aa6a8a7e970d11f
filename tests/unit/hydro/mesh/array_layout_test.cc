#include "hydro/mesh/array_layout.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "base/error.h"

namespace flapfarm::hydro {
namespace {

// Positions are built from sums and products of the options: only rounding separates them from
// the hand values.
constexpr double kPositionTolerance = 1e-9;  // [m]

std::string ErrorOf(const LayoutOptions& o) {
  try {
    BuildArrayLayout(o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ArrayLayout, DefaultOptionsAreValid) {
  std::string error;
  EXPECT_TRUE(LayoutOptions{}.IsValid(&error)) << error;
}

// Five dual-flap platforms in a line across the waves, 150 m apart, centred on the origin: the
// flaps at x = -/+ d/2 of each platform, y = -300 ... 300 m.
TEST(ArrayLayout, ALineOfDualFlapPlatformsAcrossTheWaves) {
  LayoutOptions o;
  o.units = 5;
  o.spacing_y_m = 150.0;
  o.flap_separation_m = 45.0;
  const ArrayLayout a = BuildArrayLayout(o);
  ASSERT_EQ(a.units.size(), 5u);
  ASSERT_EQ(a.flaps.size(), 10u);
  for (int u = 0; u < 5; ++u) {
    EXPECT_NEAR(a.units[u].x_m, 0.0, kPositionTolerance);
    EXPECT_NEAR(a.units[u].y_m, -300.0 + 150.0 * u, kPositionTolerance);
    EXPECT_NEAR(a.flaps[2 * u].x_m, -22.5, kPositionTolerance);
    EXPECT_NEAR(a.flaps[2 * u + 1].x_m, 22.5, kPositionTolerance);
    EXPECT_EQ(a.flaps[2 * u].unit, u);
  }
  // Footprint: half the diagonal of 18 m x 1.8 m; a unit adds half its flaps' span.
  EXPECT_NEAR(a.flap_radius_m, 0.5 * std::hypot(18.0, 1.8), kPositionTolerance);
  EXPECT_NEAR(a.units[0].radius_m, 22.5 + a.flap_radius_m, kPositionTolerance);
}

// A staggered layout of 5 units in 2 rows: 3 in the front row, 2 behind shifted by half the
// spacing; a unit heading of 90 deg puts a unit's flaps along y.
TEST(ArrayLayout, StaggeredRowsAndTurnedUnits) {
  LayoutOptions o;
  o.generator = LayoutGenerator::kStaggered;
  o.units = 5;
  o.rows = 2;
  o.spacing_x_m = 200.0;
  o.spacing_y_m = 160.0;
  o.unit_heading_deg = 90.0;
  const ArrayLayout a = BuildArrayLayout(o);
  ASSERT_EQ(a.units.size(), 5u);
  // Row 0 (x = -100): units at y = -160, 0, 160; row 1 (x = 100): y = -80 + 80, 80 + 80.
  EXPECT_NEAR(a.units[0].x_m, -100.0, kPositionTolerance);
  EXPECT_NEAR(a.units[0].y_m, -160.0, kPositionTolerance);
  EXPECT_NEAR(a.units[2].y_m, 160.0, kPositionTolerance);
  EXPECT_NEAR(a.units[3].x_m, 100.0, kPositionTolerance);
  EXPECT_NEAR(a.units[3].y_m, 0.0, kPositionTolerance);
  EXPECT_NEAR(a.units[4].y_m, 160.0, kPositionTolerance);
  EXPECT_NEAR(a.flaps[0].x_m, -100.0, kPositionTolerance);
  EXPECT_NEAR(a.flaps[0].y_m, -160.0 - 22.5, kPositionTolerance);
  EXPECT_NEAR(a.flaps[1].y_m, -160.0 + 22.5, kPositionTolerance);
}

TEST(ArrayLayout, ExplicitUnitsOnTheSeaBedAndAGrid) {
  LayoutOptions o;
  o.generator = LayoutGenerator::kExplicit;
  o.mount = UnitMount::kSeaBed;
  o.flaps_per_unit = 1;
  o.unit_x_m = {0.0, 30.0, 10.0};
  o.unit_y_m = {0.0, 5.0, 40.0};
  o.unit_heading_list_deg = {0.0, 10.0, -20.0};
  const ArrayLayout a = BuildArrayLayout(o);
  ASSERT_EQ(a.flaps.size(), 3u);
  EXPECT_NEAR(a.flaps[1].x_m, 30.0, kPositionTolerance);
  EXPECT_NEAR(a.flaps[2].heading_rad, -20.0 * M_PI / 180.0, kPositionTolerance);
  LayoutOptions g;
  g.generator = LayoutGenerator::kGrid;
  g.units = 6;
  g.rows = 3;
  const ArrayLayout grid = BuildArrayLayout(g);
  EXPECT_EQ(grid.units.size(), 6u);
  g.units = 7;
  EXPECT_NE(ErrorOf(g).find("'layout.units'"), std::string::npos) << ErrorOf(g);
}

// Impossible layouts are refused with the key and the units: overlapping platforms, flaps closer
// than the minimum spacing, a unit outside the lease, a non-convex lease, one platform's flaps
// overlapping each other (thinner separation than the flap), explicit lists of two lengths.
TEST(ArrayLayout, RefusesImpossibleLayoutsNamingTheKey) {
  LayoutOptions close;
  close.spacing_y_m = 15.0;  // the footprints' circles are 9.04 m in radius each
  close.flaps_per_unit = 1;
  close.mount = UnitMount::kSeaBed;
  const std::string overlap = ErrorOf(close);
  EXPECT_NE(overlap.find("'layout.spacing_y_m'"), std::string::npos) << overlap;
  EXPECT_NE(overlap.find("unit 1 and unit 2 are 15 m apart"), std::string::npos) << overlap;

  LayoutOptions spaced;
  spaced.min_flap_spacing_m = 200.0;
  const std::string spacing = ErrorOf(spaced);
  EXPECT_NE(spacing.find("'layout.min_flap_spacing_m'"), std::string::npos) << spacing;

  LayoutOptions lease;
  lease.lease_x_m = {-500.0, 500.0, 500.0, -500.0};
  lease.lease_y_m = {-200.0, -200.0, 200.0, 200.0};  // the line reaches y = +/- 331.5 m
  const std::string outside = ErrorOf(lease);
  EXPECT_NE(outside.find("'layout.lease_x_m'"), std::string::npos) << outside;
  EXPECT_NE(outside.find("unit 1 at (0, -300) m"), std::string::npos) << outside;
  lease.lease_y_m = {-400.0, -400.0, 400.0, 400.0};
  EXPECT_EQ(ErrorOf(lease), "");

  LayoutOptions concave = lease;
  concave.lease_x_m = {-500.0, 500.0, 0.0, 500.0, -500.0};
  concave.lease_y_m = {-400.0, -400.0, 0.0, 400.0, 400.0};
  std::string error;
  EXPECT_FALSE(concave.IsValid(&error));
  EXPECT_NE(error.find("convex"), std::string::npos) << error;

  LayoutOptions thin;
  thin.flap_separation_m = 1.0;  // the flaps are 1.8 m thick
  EXPECT_NE(ErrorOf(thin).find("'layout.flap_separation_m'"), std::string::npos) << ErrorOf(thin);

  LayoutOptions lists;
  lists.generator = LayoutGenerator::kExplicit;
  lists.unit_x_m = {0.0, 300.0};
  lists.unit_y_m = {0.0};
  EXPECT_NE(ErrorOf(lists).find("'layout.unit_y_m'"), std::string::npos) << ErrorOf(lists);
  LayoutOptions stray;
  stray.unit_x_m = {0.0};
  stray.unit_y_m = {0.0};
  EXPECT_NE(ErrorOf(stray).find("'layout.unit_x_m'"), std::string::npos) << ErrorOf(stray);
}

// The lease margins are signed distances (positive inside) for either orientation of the
// polygon, and their derivatives with respect to the position are exact on Jets.
TEST(ArrayLayout, LeaseMarginsAreSignedDistancesWithExactDerivatives) {
  const std::vector<double> px = {0.0, 100.0, 100.0, 0.0}, py = {0.0, 0.0, 50.0, 50.0};
  const std::vector<double> m = LeaseMargins(30.0, 10.0, px, py);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_NEAR(m[0], 10.0, kPositionTolerance);  // from y = 0
  EXPECT_NEAR(m[1], 70.0, kPositionTolerance);  // from x = 100
  EXPECT_NEAR(m[2], 40.0, kPositionTolerance);  // from y = 50
  EXPECT_NEAR(m[3], 30.0, kPositionTolerance);  // from x = 0
  const std::vector<double> rx(px.rbegin(), px.rend()), ry(py.rbegin(), py.rend());
  const std::vector<double> r = LeaseMargins(30.0, 10.0, rx, ry);
  EXPECT_NEAR(*std::min_element(r.begin(), r.end()), 10.0, kPositionTolerance);
  EXPECT_LT(LeaseMargins(-5.0, 10.0, px, py)[3], 0.0);
  using J = ceres::Jet<double, 2>;
  const std::vector<J> mj = LeaseMargins(J(30.0, 0), J(10.0, 1), px, py);
  EXPECT_DOUBLE_EQ(mj[0].v[1], 1.0);   // d/dy of the distance from y = 0
  EXPECT_DOUBLE_EQ(mj[1].v[0], -1.0);  // d/dx of the distance from x = 100
  const J d2 = SquaredDistance(J(1.0, 0), J(2.0, 1), J(4.0), J(6.0));
  EXPECT_DOUBLE_EQ(d2.a, 25.0);
  EXPECT_DOUBLE_EQ(d2.v[0], -6.0);
  EXPECT_DOUBLE_EQ(d2.v[1], -8.0);
}

}  // namespace
}  // namespace flapfarm::hydro
