// The union of planar loops (Clipper) that the mesh contour takes over the pads' slab.
#include "objects/polygon_union.h"

#include "geometry/mesh.h"
#include "objects/geometry2d.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace haptex::objects_internal {
namespace {

double signed_area(const std::vector<Vec2>& loop) { return polygon_area(loop); }

std::vector<Vec2> square(double cx, double cy, double half, bool counter_clockwise = true) {
  std::vector<Vec2> s = {{cx - half, cy - half}, {cx + half, cy - half}, {cx + half, cy + half}, {cx - half, cy + half}};
  if (!counter_clockwise) std::reverse(s.begin(), s.end());
  return s;
}

// Two 20 mm squares, the second shifted (10, 5) mm: they overlap in 10 x 15 mm, so the union has
// 2 * 400 - 150 mm^2 and an 8-vertex outline, counter-clockwise (positive area).
TEST(PolygonUnion, OverlappingSquaresGiveTheirOutline) {
  const std::vector<Vec2> u = largest_union_outline({square(0.0, 0.0, 0.01), square(0.01, 0.005, 0.01)});
  EXPECT_NEAR(signed_area(u) * 1e6, 400.0 + 400.0 - 10.0 * 15.0, 1e-6);
  EXPECT_EQ(u.size(), 8u);
}

// Loops of either orientation count as the area they enclose (a mesh section of inward-facing
// triangles comes out clockwise): they do not cancel.
TEST(PolygonUnion, OrientationDoesNotMatter) {
  const std::vector<Vec2> u = largest_union_outline({square(0.0, 0.0, 0.01, true), square(0.0, 0.0, 0.01, false)});
  EXPECT_NEAR(signed_area(u) * 1e6, 400.0, 1e-6);
}

// Disjoint loops: the largest region's outline; a hole's loop fills the hole.
TEST(PolygonUnion, TheLargestRegionWithoutHoles) {
  const std::vector<Vec2> u = largest_union_outline(
      {square(0.0, 0.0, 0.01), square(0.0, 0.0, 0.005, false), square(0.05, 0.0, 0.002)});
  EXPECT_NEAR(signed_area(u) * 1e6, 400.0, 1e-6);
  for (const Vec2& p : u) EXPECT_LT(std::abs(p.x), 0.0100001);
  EXPECT_TRUE(largest_union_outline({}).empty());
  EXPECT_TRUE(largest_union_outline({{{0, 0}, {0.01, 0}, {0.02, 0}}}).empty());  // no area
}

}  // namespace
}  // namespace haptex::objects_internal
