// Triangle meshes: import from files (the only module that includes assimp), checks, mass
// properties of the closed mesh, and the cross-section where the mesh meets the plane z = 0.
// Public header: project types only (no assimp, no Bullet).
//
// Untrusted input. load_mesh() refuses, before assimp reads a byte, a file larger than
// MeshLimits::max_file_bytes, an extension outside {stl, obj, ply, off, gltf, glb}, an OBJ
// `mtllib` or glTF `uri` that points outside the mesh's own folder (absolute, `..` leaving it,
// or a symlink leaving it), and (where the header says) more than max_triangles triangles; assimp
// then reads through an IOSystem that refuses any other path outside the folder. After import it
// refuses non-finite coordinates, |coordinate| > max_abs_coordinate_m (after scale), more than
// max_triangles triangles and meshes with no triangles. Every refusal is an InputError (exit 4)
// whose message starts with the file name. Missing material libraries or textures are warnings.
#pragma once

#include "core/scene.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace haptex {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<uint32_t, 3>> triangles;  // counter-clockwise seen from outside
};

struct MeshLimits {
  uint64_t max_file_bytes = 64ull << 20;  // 64 MiB
  size_t max_triangles = 2'000'000;
  double max_abs_coordinate_m = 10.0;     // after scale
};

struct LoadedMesh {
  std::string path;
  TriangleMesh mesh;                 // all pieces together, vertices welded by position
  std::vector<TriangleMesh> pieces;  // one per object/group/mesh of the file (welded each)
  std::vector<std::string> warnings; // "file: material library x.mtl not found (ignored)", ...
};

// Reads, triangulates, applies `scale` (file units → metres), welds vertices of identical
// position. @throws InputError (exit 4) naming the file for every problem listed above and for
// assimp's own errors (its message is included); std::invalid_argument if scale is not > 0.
LoadedMesh load_mesh(const std::string& path, double scale, const MeshLimits& limits = {});

// Vertices welded by exact position (so a mesh split by normals/UVs, or an STL, is connected).
TriangleMesh weld_vertices(const TriangleMesh& mesh);

// Where a mesh file's coordinates go in the object frame O: p_O = R_OM p_M + p_OM_m.
struct MeshPlacement {
  std::array<std::array<double, 3>, 3> R_OM{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};  // row-major
  Vec3 p_OM_m{};  // the file's origin in O
  Vec3 apply(const Vec3& p_M) const;
};
// The placement that turns mesh_M by `rotations` (in order, about O's fixed axes) and then moves
// `origin` of the turned mesh to O's origin. @throws std::invalid_argument for origin centroid
// when the mesh encloses no volume (see mesh_mass_properties).
MeshPlacement mesh_placement(const TriangleMesh& mesh_M, const std::vector<MeshRotation>& rotations,
                             MeshOrigin origin);
// Every vertex of the mesh and of its pieces moved by `X_OM` (a rotation keeps the triangles'
// orientation: outward stays outward).
void place_mesh(LoadedMesh& mesh, const MeshPlacement& X_OM);

// load_mesh(path, scale), then placed by mesh_placement(rotations, origin); the placement is
// returned in *X_OM (for a collision file that must follow). @throws as load_mesh, and an
// InputError naming the file when origin centroid finds no volume.
LoadedMesh load_placed_mesh(const std::string& path, double scale, const std::vector<MeshRotation>& rotations,
                            MeshOrigin origin, MeshPlacement* X_OM = nullptr);

// The principal axes of the solid a closed mesh bounds (eigenvectors of its second moments about
// the volume's centroid, uniform density), sorted by the mesh's extent along them, shortest first;
// and the smallest turn that puts the longest axis normal to the hand plane (z), the shortest
// vertical (y: the object rests on its widest side) and the middle one across the hand (x). A can
// or a bottle then shows its round section, a brick its end.
struct MeshPrincipalAxes {
  Vec3 centroid_m{};
  std::array<Vec3, 3> axes_M{};          // unit, in the file's frame, signed as the turn maps them
  std::array<double, 3> extent_m{};     // size of the mesh along each axis (max − min projection)
  std::vector<MeshRotation> rotations;  // about z, then y, then x (fixed axes): axes_M → y, x, z
  // (extents within 2 % of each other count as equal: of those axes, the smallest turn decides
  // which goes where, so a sphere or an aligned can is not turned)
};
// @throws std::invalid_argument if the mesh encloses no volume.
MeshPrincipalAxes mesh_principal_axes(const TriangleMesh& mesh);

// What import-mesh reports.
struct MeshReport {
  size_t vertices = 0;
  size_t triangles = 0;
  size_t degenerate_triangles = 0;   // zero area (relative to the mesh size) or repeated vertex
  size_t boundary_edges = 0;         // used by one triangle: the mesh is open there
  size_t non_manifold_edges = 0;     // used by more than two triangles
  size_t inconsistent_edges = 0;     // used twice in the same direction: flipped neighbours
  bool closed = false;               // no boundary or non-manifold edges
  bool consistent_orientation = false;
  Vec3 min_m{};
  Vec3 max_m{};
  double signed_volume_m3 = 0.0;     // > 0 when the triangles face outward
  double max_size_m() const;         // largest extent of the bounding box
};
MeshReport inspect_mesh(const TriangleMesh& mesh);

// Mass properties of the solid the closed mesh bounds, uniform density, from signed tetrahedra.
// Exact for a closed, consistently oriented mesh (a flipped mesh gives the same values: the
// volume's sign is taken out).
struct MeshMassProperties {
  double volume_m3 = 0.0;
  Vec3 com_m{};
  double inertia_zz_per_kg_m2 = 0.0;  // I_zz about the axis through com_m parallel to z, per kg
};
// @throws std::invalid_argument if the volume is not > 0 (relative to the bounding box: below
// 1e-9 of it counts as zero).
MeshMassProperties mesh_mass_properties(const TriangleMesh& mesh);

// The cross-section at z = z_plane: closed polylines (counter-clockwise around material when the
// mesh faces outward). Vertices exactly on the plane count as above it. Open chains (an open
// mesh) are dropped; `open_chains` says how many there were.
struct MeshSection {
  std::vector<std::vector<Vec2>> loops;
  size_t open_chains = 0;
};
MeshSection slice_mesh(const TriangleMesh& mesh, double z_plane = 0.0);

// The points whose convex hull is the convex hull of the part of the solid between the planes
// z = z_low and z = z_high (z_low < z_high): the mesh's vertices in that slab and the points where
// its edges cross the two planes (each edge once). Empty when the mesh does not reach the slab.
std::vector<Vec3> slab_points(const TriangleMesh& mesh, double z_low, double z_high);

// The planes that cut a mesh spanning [z_min, z_max] into slabs for collision: one slab
// |z| <= centre_half_m about the hand plane (where the pads touch), then slabs of thickness_m
// outward until the mesh ends (the outermost ones end at z_min / z_max). Sorted ascending; a
// mesh that does not cross z = 0 gets slabs of thickness_m from z_min. @pre thickness_m > 0,
// centre_half_m > 0, z_min < z_max.
std::vector<double> slab_planes(double z_min, double z_max, double centre_half_m, double thickness_m);

// Signed area (> 0 counter-clockwise) of a closed polyline.
double polygon_area(const std::vector<Vec2>& loop);

// A closed polyline resampled uniformly in arc length with a local-fit curvature.
// Sample 0 is where the ray from the origin along +x leaves the loop (the outermost crossing),
// or the vertex of smallest polar angle if the ray misses. Curvature: the turning of the chord
// tangent over a window of window_m of arc length (κ = Δφ / Δs between the chords around p[i±a],
// box-filtered over ±a; 6a samples = window_m): exact on a circle, Σ κ Δs = 2π on any simple closed loop (noise of a scanned
// surface averages out instead of biasing the radius), 0 on straight stretches away from corners;
// a corner is spread over the window. Normals: the chord tangent turned −90° (outward).
struct SampledLoop {
  std::vector<Vec2> points;
  std::vector<Vec2> normals;  // outward
  std::vector<double> arc_length_m;
  std::vector<double> curvature_1_m;
  double perimeter_m = 0.0;
  double spacing_m = 0.0;
  std::vector<Vec2> polyline;  // the input loop, starting at sample 0 (closed implicitly)
};
// @pre loop counter-clockwise with >= 3 points; @throws std::invalid_argument otherwise or if the
// spacing gives more than 1e8 samples.
SampledLoop resample_loop(const std::vector<Vec2>& loop, double spacing_m, double window_m = 0.004);

// Test helpers: closed, outward-facing meshes.
TriangleMesh make_icosphere(double radius_m, int subdivisions);
TriangleMesh make_box_mesh(double hx, double hy, double hz);
TriangleMesh make_cylinder_mesh(double radius_m, double half_height_m, int segments);

// Writes a mesh as OBJ (for import-mesh tests and tools); `groups` = one `o` per piece.
std::string to_obj(const std::vector<TriangleMesh>& pieces);

}  // namespace haptex
