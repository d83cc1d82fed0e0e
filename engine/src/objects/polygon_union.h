// Internal to engine/src/objects/: the union of planar polygons (the only place that includes
// Clipper, Debian's libpolyclipping). Not installed.
#pragma once

#include "objects/geometry2d.h"

#include <vector>

namespace haptex::objects_internal {

// The outer boundary of the largest connected region of the union of the areas that `loops`
// enclose (closed polylines in metres, either orientation: each loop counts as the area inside
// it, so a hole's loop fills the hole), counter-clockwise. Coordinates are rounded to 10 nm.
// Empty when the loops enclose no area.
std::vector<Vec2> largest_union_outline(const std::vector<std::vector<Vec2>>& loops);

}  // namespace haptex::objects_internal
