// Objects with mesh geometry: convex collision parts, mass properties of the closed mesh and the
// outline of the fingertips' slab about z = 0 as the ground-truth contour.
#include "objects/mesh_object.h"

#include "core/errors.h"
#include "geometry/mesh.h"
#include "objects/polygon_union.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace haptex::objects_internal {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

PrimitiveConfig hull_part(const TriangleMesh& piece) {
  PrimitiveConfig p;
  p.kind = PrimitiveKind::convex_hull;
  p.points_O = piece.vertices;
  return p;
}

// The corners of a sampled outline: every stretch where the curvature stays above
// kCornerCurvature_1_m (a radius under 10 mm, much tighter than the pads) and the tangent turns by
// at least kCornerTurn_rad in all. One feature per stretch, where the turning reaches half its
// total (the corner's middle), as wide as the stretch; convex for a left turn (the loop is
// counter-clockwise). A scanned box's rounded edges are corners; a can's or a bottle's section has
// none.
constexpr double kCornerCurvature_1_m = 100.0;
constexpr double kCornerTurn_rad = 30.0 * kPi / 180.0;

std::vector<TrueFeature> outline_corners(const SampledLoop& s) {
  std::vector<TrueFeature> corners;
  const size_t n = s.points.size();
  if (n < 3) return corners;
  auto sharp = [&](size_t i) { return std::abs(s.curvature_1_m[i]) > kCornerCurvature_1_m; };
  // start where the outline is not sharp, so that no stretch straddles the start
  size_t start = 0;
  while (start < n && sharp(start)) ++start;
  if (start == n) return corners;  // sharp everywhere: a small round object, no corners
  for (size_t k = 1; k <= n; ++k) {
    const size_t i = (start + k) % n;
    if (!sharp(i)) continue;
    // the stretch [i, j): same sign of curvature, above the threshold
    const double sign = s.curvature_1_m[i] > 0.0 ? 1.0 : -1.0;
    size_t len = 0;
    double turn = 0.0;
    while (len < n && sharp((i + len) % n) && s.curvature_1_m[(i + len) % n] * sign > 0.0) {
      turn += s.curvature_1_m[(i + len) % n] * s.spacing_m;
      ++len;
    }
    k += len - 1;
    if (std::abs(turn) < kCornerTurn_rad) continue;
    double acc = 0.0;
    size_t mid = i;
    for (size_t d = 0; d < len; ++d) {
      acc += s.curvature_1_m[(i + d) % n] * s.spacing_m;
      if (std::abs(acc) >= 0.5 * std::abs(turn)) {
        mid = (i + d) % n;
        break;
      }
    }
    TrueFeature f;
    f.type = turn > 0.0 ? TrueFeature::Type::convex : TrueFeature::Type::concave;
    f.arc_length_m = s.arc_length_m[mid];
    f.p_O = s.points[mid];
    f.turning_angle_rad = turn;
    f.width_m = static_cast<double>(len) * s.spacing_m;
    f.label = "corner";
    corners.push_back(f);
  }
  std::sort(corners.begin(), corners.end(),
            [](const TrueFeature& a, const TrueFeature& b) { return a.arc_length_m < b.arc_length_m; });
  return corners;
}

// collision: slabs cuts the mesh outside the pads' slab into slabs this thick: as thick as the
// pads' slab, so a bottle's taper costs at most a slab's worth of bulge where the palm or a link
// meets it, with a dozen pieces for a 20 cm object.
constexpr double kCollisionSlabThickness_m = kFingertipPadDepth_m;

}  // namespace

std::vector<std::string> validate_mesh(const ObjectConfig& o) {
  std::vector<std::string> problems;
  const MeshConfig& m = o.mesh;
  if (m.file.empty()) problems.push_back("object.mesh.file: a mesh object needs a mesh file; allowed: a path");
  if (!(m.scale > 0.0 && m.scale <= 1e3) || !std::isfinite(m.scale))
    problems.push_back("object.mesh.scale: must be in (0, 1000] (got " + num(m.scale) + ")");
  if (m.collision == MeshCollision::file && m.collision_file.empty())
    problems.push_back("object.mesh.collision: file: needs a path, e.g. file:collision_vhacd.obj");
  if (!(o.mass_kg > 0.0)) problems.push_back("object.mass_kg: must be > 0 (got " + num(o.mass_kg) + ")");
  return problems;
}

ObjectGeometry build_mesh_geometry(const ObjectConfig& o) {
  const MeshConfig& mc = o.mesh;
  const double scale = mc.scale_to_m();
  MeshPlacement X_OM;
  const LoadedMesh mesh = load_placed_mesh(mc.file, scale, mc.rotations, mc.origin, &X_OM);
  MeshMassProperties mp;
  try {
    mp = mesh_mass_properties(mesh.mesh);
  } catch (const std::invalid_argument& e) {
    throw InputError(mc.file + ": " + e.what() + "; allowed: a closed mesh that bounds a solid");
  }
  ObjectGeometry g;
  g.mass_kg = o.mass_kg;
  g.volume_m3 = mp.volume_m3;
  g.com_O = {mp.com_m.x, mp.com_m.y};
  g.inertia_zz_kg_m2 = o.mass_kg * mp.inertia_zz_per_kg_m2;
  for (const Vec3& v : mesh.mesh.vertices)
    g.bounding_radius_m = std::max(g.bounding_radius_m, std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z));
  switch (mc.collision) {
    case MeshCollision::hull:
      g.parts.push_back(hull_part(mesh.mesh));
      break;
    case MeshCollision::decomposition:
      for (const TriangleMesh& p : mesh.pieces) g.parts.push_back(hull_part(p));
      break;
    case MeshCollision::slabs: {
      double z_min = mesh.mesh.vertices.front().z, z_max = z_min;
      for (const Vec3& v : mesh.mesh.vertices) {
        z_min = std::min(z_min, v.z);
        z_max = std::max(z_max, v.z);
      }
      const std::vector<double> planes =
          slab_planes(z_min, z_max, 0.5 * kFingertipPadDepth_m, kCollisionSlabThickness_m);
      for (size_t k = 0; k + 1 < planes.size(); ++k) {
        PrimitiveConfig p;
        p.kind = PrimitiveKind::convex_hull;
        p.points_O = slab_points(mesh.mesh, planes[k], planes[k + 1]);
        if (p.points_O.size() >= 4) g.parts.push_back(std::move(p));  // a slab the mesh only grazes
      }
      break;
    }
    case MeshCollision::file: {
      LoadedMesh pieces = load_mesh(mc.collision_file, scale);
      place_mesh(pieces, X_OM);
      for (const TriangleMesh& p : pieces.pieces) g.parts.push_back(hull_part(p));
      for (const PrimitiveConfig& p : g.parts)
        for (const Vec3& v : p.points_O)
          g.bounding_radius_m = std::max(g.bounding_radius_m, std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z));
      break;
    }
  }
  for (size_t i = 0; i < g.parts.size(); ++i) {
    if (g.parts[i].points_O.size() < 4)
      throw InputError((mc.collision == MeshCollision::file ? mc.collision_file : mc.file) + ": collision piece " +
                       std::to_string(i) + " has " + std::to_string(g.parts[i].points_O.size()) +
                       " points; allowed: at least 4 (a solid)");
  }
  if (g.parts.empty()) throw InputError(mc.file + ": no collision pieces");
  return g;
}

TrueContour mesh_true_contour(const ObjectConfig& o, double spacing_m) {
  const MeshConfig& mc = o.mesh;
  const LoadedMesh mesh = load_placed_mesh(mc.file, mc.scale_to_m(), mc.rotations, mc.origin);
  // The pads touch the mesh anywhere in the slab |z| <= kFingertipPadDepth_m / 2 (a scanned
  // object is no prism: the banana's section at z = 0 lies 3-8 mm inside where the pads touch
  // it). So the truth is the outline of the slab: the union of its sections, taken every
  // kSliceStep_m (between two slices a surface of slope s hides at most s * step / 2).
  constexpr double kSliceStep_m = 2.5e-4;
  const double half_slab_m = 0.5 * kFingertipPadDepth_m;
  const int num_slices = static_cast<int>(std::lround(2.0 * half_slab_m / kSliceStep_m));
  std::vector<std::vector<Vec2>> section_loops;
  size_t open_chains = 0;
  for (int k = 0; k <= num_slices; ++k) {
    MeshSection section = slice_mesh(mesh.mesh, -half_slab_m + k * (2.0 * half_slab_m / num_slices));
    open_chains += section.open_chains;
    for (std::vector<Vec2>& loop : section.loops) section_loops.push_back(std::move(loop));
  }
  std::vector<Vec2> loop = largest_union_outline(section_loops);
  if (loop.size() < 3)
    throw InputError(mc.file + ": the mesh has no closed cross-section within the fingertips' slab |z| <= " +
                     num(half_slab_m * 1e3) + " mm of the hand plane z = 0" +
                     (open_chains ? " (" + std::to_string(open_chains) + " open chains: the mesh is not closed there)"
                                  : std::string()) +
                     "; allowed: a closed mesh that crosses z = 0 of its own frame");
  const SampledLoop s = resample_loop(loop, spacing_m);
  TrueContour c;
  c.points_O = s.points;
  c.normals_O = s.normals;
  c.arc_length_m = s.arc_length_m;
  c.curvature_1_m = s.curvature_1_m;
  c.perimeter_m = s.perimeter_m;
  c.sample_spacing_m = s.spacing_m;
  c.features = outline_corners(s);
  // the exact boundary: the section's straight segments, from sample 0
  double at = 0.0;
  for (size_t i = 0; i < s.polyline.size(); ++i) {
    ContourPiece p;
    p.kind = ContourPiece::Kind::segment;
    p.start_O = s.polyline[i];
    p.end_O = s.polyline[(i + 1) % s.polyline.size()];
    p.length_m = std::hypot(p.end_O.x - p.start_O.x, p.end_O.y - p.start_O.y);
    if (p.length_m <= 0.0) continue;
    p.start_arc_length_m = at;
    at += p.length_m;
    c.pieces.push_back(p);
  }
  return c;
}

}  // namespace haptex::objects_internal
