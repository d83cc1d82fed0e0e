// Polygon union through Clipper (libpolyclipping): integer coordinates, exact and robust.
#include "objects/polygon_union.h"

#include <polyclipping/clipper.hpp>

#include <cmath>

namespace haptex::objects_internal {

namespace {
constexpr double kUnitsPerMetre = 1e8;  // 10 nm: far below any mesh's detail, |x| < 10^10 units
}

std::vector<Vec2> largest_union_outline(const std::vector<std::vector<Vec2>>& loops) {
  ClipperLib::Paths subject;
  subject.reserve(loops.size());
  for (const std::vector<Vec2>& loop : loops) {
    ClipperLib::Path path;
    path.reserve(loop.size());
    for (const Vec2& p : loop)
      path.emplace_back(static_cast<ClipperLib::cInt>(std::llround(p.x * kUnitsPerMetre)),
                        static_cast<ClipperLib::cInt>(std::llround(p.y * kUnitsPerMetre)));
    // every loop counter-clockwise: loops of opposite orientation would cancel under the
    // non-zero rule (a hole, or a slice of a patch whose triangles face inward)
    if (!ClipperLib::Orientation(path)) ClipperLib::ReversePath(path);
    if (path.size() >= 3) subject.push_back(std::move(path));
  }
  ClipperLib::Clipper clipper;
  clipper.AddPaths(subject, ClipperLib::ptSubject, true);
  ClipperLib::Paths solution;
  clipper.Execute(ClipperLib::ctUnion, solution, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  // outer boundaries have positive area, holes negative (Clipper's orientation rule)
  const ClipperLib::Path* best = nullptr;
  double best_area = 0.0;
  for (const ClipperLib::Path& path : solution) {
    const double a = ClipperLib::Area(path);
    if (a > best_area) {
      best_area = a;
      best = &path;
    }
  }
  std::vector<Vec2> outline;
  if (!best) return outline;
  outline.reserve(best->size());
  for (const ClipperLib::IntPoint& p : *best)
    outline.push_back({static_cast<double>(p.X) / kUnitsPerMetre, static_cast<double>(p.Y) / kUnitsPerMetre});
  return outline;
}

}  // namespace haptex::objects_internal
