// Mesh checks, mass properties, plane sections and the test meshes (no assimp here).
#include "geometry/mesh.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace haptex {

namespace {

Vec3 sub(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 add(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 mul(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
Vec3 cross3(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot3(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double norm3(Vec3 a) { return std::sqrt(dot3(a, a)); }

struct Bounds {
  Vec3 lo{};
  Vec3 hi{};
  double diagonal() const { return norm3(sub(hi, lo)); }
};

Bounds bounds_of(const TriangleMesh& m) {
  Bounds b;
  if (m.vertices.empty()) return b;
  b.lo = b.hi = m.vertices.front();
  for (const Vec3& v : m.vertices) {
    b.lo = {std::min(b.lo.x, v.x), std::min(b.lo.y, v.y), std::min(b.lo.z, v.z)};
    b.hi = {std::max(b.hi.x, v.x), std::max(b.hi.y, v.y), std::max(b.hi.z, v.z)};
  }
  return b;
}

uint64_t edge_key(uint32_t a, uint32_t b) { return (static_cast<uint64_t>(a) << 32) | b; }

}  // namespace

double MeshReport::max_size_m() const {
  return std::max({max_m.x - min_m.x, max_m.y - min_m.y, max_m.z - min_m.z});
}

TriangleMesh weld_vertices(const TriangleMesh& mesh) {
  struct Key {
    double x, y, z;
    bool operator<(const Key& o) const {
      if (x != o.x) return x < o.x;
      if (y != o.y) return y < o.y;
      return z < o.z;
    }
  };
  std::map<Key, uint32_t> index;
  TriangleMesh out;
  std::vector<uint32_t> remap(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& v = mesh.vertices[i];
    // +0.0 for −0.0, so both weld
    const Key k{v.x + 0.0, v.y + 0.0, v.z + 0.0};
    auto [it, inserted] = index.emplace(k, static_cast<uint32_t>(out.vertices.size()));
    if (inserted) out.vertices.push_back(v);
    remap[i] = it->second;
  }
  out.triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) out.triangles.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
  return out;
}

MeshReport inspect_mesh(const TriangleMesh& mesh) {
  MeshReport r;
  r.vertices = mesh.vertices.size();
  r.triangles = mesh.triangles.size();
  const Bounds b = bounds_of(mesh);
  r.min_m = b.lo;
  r.max_m = b.hi;
  const double d = b.diagonal();
  const double area_tol = 1e-14 * d * d;  // relative to the mesh size: rounding-level areas
  std::unordered_map<uint64_t, int> directed;  // directed edge -> uses
  directed.reserve(mesh.triangles.size() * 3);
  double volume6 = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& p1 = mesh.vertices[t[1]];
    const Vec3& p2 = mesh.vertices[t[2]];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
        0.5 * norm3(cross3(sub(p1, a), sub(p2, a))) <= area_tol) {
      ++r.degenerate_triangles;
    }
    volume6 += dot3(a, cross3(p1, p2));
    for (int k = 0; k < 3; ++k) {
      const uint32_t u = t[static_cast<size_t>(k)], v = t[static_cast<size_t>((k + 1) % 3)];
      if (u != v) ++directed[edge_key(u, v)];
    }
  }
  r.signed_volume_m3 = volume6 / 6.0;
  // undirected edge use counts, and the same-direction uses
  for (const auto& [key, uses] : directed) {
    const uint32_t u = static_cast<uint32_t>(key >> 32), v = static_cast<uint32_t>(key & 0xffffffffu);
    const auto rev = directed.find(edge_key(v, u));
    const int back = rev == directed.end() ? 0 : rev->second;
    if (u < v || back == 0) {  // count each undirected edge once
      const int total = uses + back;
      if (total == 1) ++r.boundary_edges;
      else if (total > 2) ++r.non_manifold_edges;
      else if (uses == 2 || back == 2) ++r.inconsistent_edges;
    }
  }
  r.closed = r.triangles > 0 && r.boundary_edges == 0 && r.non_manifold_edges == 0;
  r.consistent_orientation = r.triangles > 0 && r.inconsistent_edges == 0;
  return r;
}

MeshMassProperties mesh_mass_properties(const TriangleMesh& mesh) {
  const Bounds b = bounds_of(mesh);
  // integrate relative to the box centre: less cancellation for meshes far from the origin
  const Vec3 o = mul(0.5, add(b.lo, b.hi));
  double v6 = 0.0;
  Vec3 first{};
  double sxx = 0.0, syy = 0.0;  // ∫x², ∫y² times 120 (with the det factor)
  for (const auto& t : mesh.triangles) {
    const Vec3 a = sub(mesh.vertices[t[0]], o);
    const Vec3 p = sub(mesh.vertices[t[1]], o);
    const Vec3 c = sub(mesh.vertices[t[2]], o);
    const double det = dot3(a, cross3(p, c));  // 6 × signed tetra volume (apex at o)
    v6 += det;
    first = add(first, mul(det, add(add(a, p), c)));  // × 1/24
    const Vec3 s = add(add(a, p), c);
    sxx += det * (a.x * a.x + p.x * p.x + c.x * c.x + s.x * s.x);
    syy += det * (a.y * a.y + p.y * p.y + c.y * c.y + s.y * s.y);
  }
  double volume = v6 / 6.0;
  const double box = (b.hi.x - b.lo.x) * (b.hi.y - b.lo.y) * (b.hi.z - b.lo.z);
  if (!(std::abs(volume) > 1e-9 * box) || !std::isfinite(volume))
    throw std::invalid_argument("the mesh encloses no volume (zero-volume or open geometry)");
  const double sign = volume < 0.0 ? -1.0 : 1.0;  // a flipped mesh: same solid
  volume *= sign;
  MeshMassProperties mp;
  mp.volume_m3 = volume;
  const Vec3 com_rel = mul(sign / (24.0 * volume), first);
  mp.com_m = add(o, com_rel);
  const double izz_o = sign * (sxx + syy) / 120.0;  // ∫(x² + y²) dV about o
  mp.inertia_zz_per_kg_m2 = izz_o / volume - (com_rel.x * com_rel.x + com_rel.y * com_rel.y);
  return mp;
}

// ---- placement in the object frame ----------------------------------------------------------------

Vec3 MeshPlacement::apply(const Vec3& p) const {
  const auto& R = R_OM;
  return {R[0][0] * p.x + R[0][1] * p.y + R[0][2] * p.z + p_OM_m.x,
          R[1][0] * p.x + R[1][1] * p.y + R[1][2] * p.z + p_OM_m.y,
          R[2][0] * p.x + R[2][1] * p.y + R[2][2] * p.z + p_OM_m.z};
}

MeshPlacement mesh_placement(const TriangleMesh& mesh_M, const std::vector<MeshRotation>& rotations,
                             MeshOrigin origin) {
  using Mat = std::array<std::array<double, 3>, 3>;
  MeshPlacement X;
  for (const MeshRotation& r : rotations) {
    // exact quarter turns (cos 90° is not 0 in floating point): a turned box stays axis-aligned
    const double a = r.angle_deg;
    double c = std::cos(a * (M_PI / 180.0)), s = std::sin(a * (M_PI / 180.0));
    if (std::fmod(a, 90.0) == 0.0) {
      const int quarter = static_cast<int>(std::lround(a / 90.0)) & 3;
      c = quarter == 0 ? 1.0 : quarter == 2 ? -1.0 : 0.0;
      s = quarter == 1 ? 1.0 : quarter == 3 ? -1.0 : 0.0;
    }
    Mat turn{};
    const int i = r.axis == Axis3::x ? 0 : r.axis == Axis3::y ? 1 : 2;
    const int j = (i + 1) % 3, k = (i + 2) % 3;  // turn j towards k
    turn[i][i] = 1.0;
    turn[j][j] = c;
    turn[j][k] = -s;
    turn[k][j] = s;
    turn[k][k] = c;
    Mat next{};
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 3; ++col)
        for (int m = 0; m < 3; ++m) next[row][col] += turn[row][m] * X.R_OM[m][col];
    X.R_OM = next;
  }
  if (origin == MeshOrigin::file) return X;
  TriangleMesh turned;
  turned.triangles = mesh_M.triangles;
  turned.vertices.reserve(mesh_M.vertices.size());
  for (const Vec3& v : mesh_M.vertices) turned.vertices.push_back(X.apply(v));
  Vec3 at{};
  if (origin == MeshOrigin::centroid) {
    at = mesh_mass_properties(turned).com_m;
  } else {
    const Bounds b = bounds_of(turned);
    at = mul(0.5, add(b.lo, b.hi));
  }
  X.p_OM_m = mul(-1.0, at);
  return X;
}

void place_mesh(LoadedMesh& mesh, const MeshPlacement& X_OM) {
  for (Vec3& v : mesh.mesh.vertices) v = X_OM.apply(v);
  for (TriangleMesh& piece : mesh.pieces)
    for (Vec3& v : piece.vertices) v = X_OM.apply(v);
}

MeshPrincipalAxes mesh_principal_axes(const TriangleMesh& mesh) {
  const MeshMassProperties mp = mesh_mass_properties(mesh);  // throws for no volume
  // second moments about the centroid from signed tetrahedra (apex at the centroid):
  // ∫ x_i x_j dV = Σ det/120 · (a_i a_j + b_i b_j + c_i c_j + s_i s_j), s = a + b + c
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const auto& t : mesh.triangles) {
    const Vec3 a = sub(mesh.vertices[t[0]], mp.com_m), b = sub(mesh.vertices[t[1]], mp.com_m),
               c = sub(mesh.vertices[t[2]], mp.com_m);
    const double det = dot3(a, cross3(b, c));
    const Vec3 sum = add(add(a, b), c);
    const Eigen::Vector3d va(a.x, a.y, a.z), vb(b.x, b.y, b.z), vc(c.x, c.y, c.z), vs(sum.x, sum.y, sum.z);
    second += det / 120.0 * (va * va.transpose() + vb * vb.transpose() + vc * vc.transpose() + vs * vs.transpose());
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(second);  // (same axes as the inertia's)
  MeshPrincipalAxes out;
  out.centroid_m = mp.com_m;
  auto extent_along = [&mesh](const Eigen::Vector3d& e) {  // max − min projection of the vertices
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Vec3& v : mesh.vertices) {
      const double p = e.x() * v.x + e.y() * v.y + e.z() * v.z;
      lo = std::min(lo, p);
      hi = std::max(hi, p);
    }
    return hi - lo;
  };
  std::array<int, 3> order{0, 1, 2};
  std::array<double, 3> extent{};
  for (int k = 0; k < 3; ++k) extent[static_cast<size_t>(k)] = extent_along(eig.eigenvectors().col(k));
  std::sort(order.begin(), order.end(), [&](int i, int j) { return extent[static_cast<size_t>(i)] < extent[static_cast<size_t>(j)]; });
  // R · axis = its target: the middle axis → x, the shortest → y, the longest → z. Axes whose
  // extents differ by less than kTie are interchangeable (a can's two across, all three of a
  // sphere): among the assignments the extents allow, and the sign choices that keep R proper,
  // the smallest turn wins (the largest trace: trace = 1 + 2 cos(angle)), so a mesh already
  // aligned is left alone.
  constexpr double kTie = 0.02;
  constexpr int kRowOfRank[3] = {1, 0, 2};  // target row of the shortest, middle, longest axis
  for (int k = 0; k < 3; ++k)
    out.extent_m[static_cast<size_t>(k)] = extent[static_cast<size_t>(order[static_cast<size_t>(k)])];
  auto clearly_shorter = [&](int i, int j) {  // sorted axes i, j
    return out.extent_m[static_cast<size_t>(i)] < (1.0 - kTie) * out.extent_m[static_cast<size_t>(j)];
  };
  // the sorted axes; within a tie any direction of their plane is a principal axis: take the
  // file's axis nearest the plane and its perpendicular there (all three tie: the file's axes)
  std::array<Eigen::Vector3d, 3> sorted_axes;
  for (int k = 0; k < 3; ++k) sorted_axes[static_cast<size_t>(k)] = eig.eigenvectors().col(order[static_cast<size_t>(k)]);
  auto tie = [&](int i, int j) { return !clearly_shorter(i, j) && !clearly_shorter(j, i); };
  if (tie(0, 1) && tie(1, 2) && tie(0, 2)) {
    for (int k = 0; k < 3; ++k) sorted_axes[static_cast<size_t>(k)] = Eigen::Vector3d::Unit(k);
  } else {
    for (int i = 0; i < 2; ++i) {
      const int j = i + 1;  // (sorted: only neighbours can tie without all three tying)
      if (!tie(i, j)) continue;
      const Eigen::Vector3d n = sorted_axes[static_cast<size_t>(i)].cross(sorted_axes[static_cast<size_t>(j)]).normalized();
      Eigen::Vector3d u = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d p = Eigen::Vector3d::Unit(k) - n * n(k);  // file axis k in the plane
        if (p.norm() > u.norm()) u = p;
      }
      u.normalize();
      sorted_axes[static_cast<size_t>(i)] = u;
      sorted_axes[static_cast<size_t>(j)] = n.cross(u);
    }
  }
  Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
  double best_trace = -std::numeric_limits<double>::infinity();
  std::array<int, 3> rank{0, 1, 2};
  do {
    bool allowed = true;  // a clearly shorter axis keeps a lower rank
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (clearly_shorter(i, j) && rank[static_cast<size_t>(i)] > rank[static_cast<size_t>(j)]) allowed = false;
    if (!allowed) continue;
    Eigen::Matrix3d M;
    for (int k = 0; k < 3; ++k)
      M.row(kRowOfRank[rank[static_cast<size_t>(k)]]) = sorted_axes[static_cast<size_t>(k)].transpose();
    if (M.determinant() < 0.0) M.row(2) *= -1.0;
    const Eigen::Matrix3d candidates[4] = {M, Eigen::Vector3d(-1, -1, 1).asDiagonal() * M,
                                           Eigen::Vector3d(-1, 1, -1).asDiagonal() * M,
                                           Eigen::Vector3d(1, -1, -1).asDiagonal() * M};
    for (const Eigen::Matrix3d& candidate : candidates)
      if (candidate.trace() > best_trace + 1e-12) {
        best_trace = candidate.trace();
        R = candidate;
      }
  } while (std::next_permutation(rank.begin(), rank.end()));
  // the axes as R maps them (signs chosen) in the order of their targets' rank, and the mesh's
  // extent along each
  for (int r = 0; r < 3; ++r) {
    const int row = kRowOfRank[r];
    out.axes_M[static_cast<size_t>(r)] = {R(row, 0), R(row, 1), R(row, 2)};
    out.extent_m[static_cast<size_t>(r)] = extent_along(R.row(row).transpose());
  }
  // R = Rx(γ) Ry(β) Rz(α): row 0 = (cβ cα, −cβ sα, sβ), R12 = −sγ cβ, R22 = cγ cβ
  const double beta = std::asin(std::clamp(R(0, 2), -1.0, 1.0));
  double alpha, gamma;
  if (std::abs(R(0, 2)) < 1.0 - 1e-9) {  // (cβ > 4e-5: α and γ well determined)
    alpha = std::atan2(-R(0, 1), R(0, 0));
    gamma = std::atan2(-R(1, 2), R(2, 2));
  } else {  // β = ±90°: only α ± γ is determined; take γ = 0
    gamma = 0.0;
    alpha = std::atan2(R(1, 0), R(1, 1));
  }
  auto degrees = [](double rad) { return rad * (180.0 / M_PI); };
  const std::pair<Axis3, double> turns[3] = {{Axis3::z, degrees(alpha)}, {Axis3::y, degrees(beta)}, {Axis3::x, degrees(gamma)}};
  for (const auto& [axis, deg] : turns)
    if (std::abs(deg) >= 0.005) out.rotations.push_back({axis, deg});  // (what 0.01° printing would show)
  return out;
}

// ---- sections ----------------------------------------------------------------------------------

MeshSection slice_mesh(const TriangleMesh& mesh, double z_plane) {
  MeshSection out;
  auto above = [&](uint32_t i) { return mesh.vertices[i].z >= z_plane; };
  auto crossing = [&](uint32_t i, uint32_t j) {
    const Vec3& p = mesh.vertices[i];
    const Vec3& q = mesh.vertices[j];
    const double t = (z_plane - p.z) / (q.z - p.z);
    return Vec2{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)};
  };
  auto ukey = [](uint32_t i, uint32_t j) { return i < j ? edge_key(i, j) : edge_key(j, i); };
  // directed segments, keyed by the edge they start on
  struct Seg {
    uint64_t from;
    uint64_t to;
    Vec2 a;
    Vec2 b;
  };
  std::unordered_map<uint64_t, size_t> by_start;
  std::vector<Seg> segs;
  for (const auto& t : mesh.triangles) {
    const bool up[3] = {above(t[0]), above(t[1]), above(t[2])};
    if (up[0] == up[1] && up[1] == up[2]) continue;
    // the lone vertex k (on its own side); by the triangle's counter-clockwise order the contour
    // (material on its left seen from +z) runs from edge (k, k+1) to edge (k-1, k) when k is
    // above, the other way when k is below. Topological, so segments of zero length (through a
    // vertex on the plane) are oriented too.
    size_t k = 0;
    if (up[1] != up[0] && up[1] != up[2]) k = 1;
    else if (up[2] != up[0] && up[2] != up[1]) k = 2;
    const uint32_t vk = t[k], vn = t[(k + 1) % 3], vp = t[(k + 2) % 3];
    uint64_t ka = ukey(vk, vn), kb = ukey(vp, vk);
    Vec2 a = crossing(vk, vn), b = crossing(vp, vk);
    if (!up[k]) {
      std::swap(a, b);
      std::swap(ka, kb);
    }
    by_start.emplace(ka, segs.size());
    segs.push_back({ka, kb, a, b});
  }
  std::vector<char> used(segs.size(), 0);
  for (size_t s0 = 0; s0 < segs.size(); ++s0) {
    if (used[s0]) continue;
    std::vector<Vec2> loop;
    size_t s = s0;
    bool closed = false;
    while (true) {
      used[s] = 1;
      loop.push_back(segs[s].a);
      const auto it = by_start.find(segs[s].to);
      if (it == by_start.end()) break;
      if (it->second == s0) {
        closed = true;
        break;
      }
      if (used[it->second]) break;
      s = it->second;
    }
    if (closed && loop.size() >= 3) out.loops.push_back(std::move(loop));
    else ++out.open_chains;
  }
  return out;
}

std::vector<Vec3> slab_points(const TriangleMesh& mesh, double z_low, double z_high) {
  std::vector<Vec3> points;
  for (const Vec3& v : mesh.vertices)
    if (v.z >= z_low && v.z <= z_high) points.push_back(v);
  const double planes[2] = {z_low, z_high};
  for (const auto& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) {
      // every edge twice (once per triangle): duplicates do not change a hull, and skipping by
      // direction would lose edges of an inconsistently oriented mesh
      const Vec3& p = mesh.vertices[t[e]];
      const Vec3& q = mesh.vertices[t[(e + 1) % 3]];
      for (double z : planes) {
        if ((p.z - z) * (q.z - z) >= 0.0) continue;  // same side, or a vertex on the plane (kept above)
        const double s = (z - p.z) / (q.z - p.z);
        points.push_back({p.x + s * (q.x - p.x), p.y + s * (q.y - p.y), z});
      }
    }
  }
  return points;
}

std::vector<double> slab_planes(double z_min, double z_max, double centre_half_m, double thickness_m) {
  if (!(thickness_m > 0.0) || !(centre_half_m > 0.0) || !(z_min < z_max))
    throw std::invalid_argument("slab_planes: need thickness > 0, centre half > 0 and z_min < z_max");
  // a slab thinner than this at either end joins its neighbour
  const double sliver_m = 0.25 * thickness_m;
  std::vector<double> planes{z_min};
  const double reach_m = std::max(std::abs(z_min), std::abs(z_max));
  const auto steps = static_cast<long>(std::ceil((reach_m - centre_half_m) / thickness_m));
  std::vector<double> inner;
  for (long k = 0; k <= std::max(0L, steps); ++k) {
    const double z = centre_half_m + static_cast<double>(k) * thickness_m;
    for (double zp : {-z, z})
      if (zp > z_min + sliver_m && zp < z_max - sliver_m) inner.push_back(zp);
  }
  std::sort(inner.begin(), inner.end());
  planes.insert(planes.end(), inner.begin(), inner.end());
  planes.push_back(z_max);
  return planes;
}

double polygon_area(const std::vector<Vec2>& loop) {
  double a = 0.0;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vec2& p = loop[i];
    const Vec2& q = loop[(i + 1) % loop.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

SampledLoop resample_loop(const std::vector<Vec2>& input, double spacing_m, double window_m) {
  if (input.size() < 3) throw std::invalid_argument("resample_loop: fewer than 3 points");
  if (!(spacing_m > 0.0) || !std::isfinite(spacing_m))
    throw std::invalid_argument("resample_loop: spacing_m must be > 0");
  // drop repeated points
  std::vector<Vec2> loop;
  for (const Vec2& p : input)
    if (loop.empty() || p.x != loop.back().x || p.y != loop.back().y) loop.push_back(p);
  while (loop.size() > 1 && loop.front().x == loop.back().x && loop.front().y == loop.back().y) loop.pop_back();
  if (loop.size() < 3) throw std::invalid_argument("resample_loop: fewer than 3 distinct points");
  const size_t m = loop.size();

  // start: where the +x ray leaves the loop (largest crossing x > 0), else smallest polar angle
  size_t start_edge = 0;
  double start_t = 0.0;
  double best_x = 0.0;
  bool found = false;
  for (size_t i = 0; i < m; ++i) {
    const Vec2& p = loop[i];
    const Vec2& q = loop[(i + 1) % m];
    if ((p.y < 0.0) == (q.y < 0.0)) continue;  // y = 0 counts as above, like the slice
    const double t = p.y / (p.y - q.y);
    const double x = p.x + t * (q.x - p.x);
    if (x > 0.0 && (!found || x > best_x)) {
      found = true;
      best_x = x;
      start_edge = i;
      start_t = t;
    }
  }
  if (!found) {
    double best_angle = 10.0;
    for (size_t i = 0; i < m; ++i) {
      double a = std::atan2(loop[i].y, loop[i].x);
      if (a < 0.0) a += 2.0 * kPi;
      if (a < best_angle) {
        best_angle = a;
        start_edge = i;
        start_t = 0.0;
      }
    }
  }
  // the polyline from the start point once around
  std::vector<Vec2> poly;
  poly.reserve(m + 2);
  {
    const Vec2& p = loop[start_edge];
    const Vec2& q = loop[(start_edge + 1) % m];
    poly.push_back({p.x + start_t * (q.x - p.x), p.y + start_t * (q.y - p.y)});
    for (size_t k = 1; k <= m; ++k) poly.push_back(loop[(start_edge + k) % m]);
    poly.push_back(poly.front());
  }
  std::vector<double> cum(poly.size(), 0.0);
  for (size_t i = 1; i < poly.size(); ++i)
    cum[i] = cum[i - 1] + std::hypot(poly[i].x - poly[i - 1].x, poly[i].y - poly[i - 1].y);
  const double perimeter = cum.back();
  const double n_real = std::round(perimeter / spacing_m);
  if (n_real > 1e8) throw std::invalid_argument("resample_loop: more than 1e8 samples");
  const size_t n = static_cast<size_t>(std::max(3.0, n_real));
  const double ds = perimeter / static_cast<double>(n);

  SampledLoop out;
  out.polyline.assign(poly.begin(), poly.end() - 1);
  out.perimeter_m = perimeter;
  out.spacing_m = ds;
  size_t seg = 0;
  for (size_t i = 0; i < n; ++i) {
    const double u = ds * static_cast<double>(i);
    while (seg + 2 < cum.size() && cum[seg + 1] <= u) ++seg;
    const double len = cum[seg + 1] - cum[seg];
    const double t = len > 0.0 ? (u - cum[seg]) / len : 0.0;
    const Vec2& p = poly[seg];
    const Vec2& q = poly[seg + 1];
    out.points.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
    out.arc_length_m.push_back(u);
  }
  // Tangent direction φ_i from the chord p[i+a] − p[i−a] (exactly the tangent at p_i on a circle
  // sampled uniformly), unwrapped around the loop; κ_i = (φ[i+a] − φ[i−a]) / (2 a Δs), which is
  // exact on a circle and sums to the turning number: Σ κ Δs = 2π on any simple closed loop, so
  // noise (a scanned surface) averages out instead of biasing the radius. The window covers
  // 6 a Δs = window_m (chords of 2a, their differences over 2a more, the box filter 2a).
  const size_t a = std::clamp<size_t>(static_cast<size_t>(std::lround(window_m / (6.0 * ds))), 1, (n - 1) / 4);
  std::vector<double> phi(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec2& p = out.points[(i + a) % n];
    const Vec2& q = out.points[(i + n - a) % n];
    phi[i] = std::atan2(p.y - q.y, p.x - q.x);
  }
  for (size_t i = 1; i < n; ++i) phi[i] = phi[i - 1] + std::remainder(phi[i] - phi[i - 1], 2.0 * kPi);
  const double total_turn = phi[n - 1] + std::remainder(phi[0] - phi[n - 1], 2.0 * kPi) - phi[0];
  auto phi_at = [&](std::ptrdiff_t j) {  // unwrapped continuation past the ends
    const std::ptrdiff_t nn = static_cast<std::ptrdiff_t>(n);
    const std::ptrdiff_t wraps = j >= 0 ? j / nn : -((-j + nn - 1) / nn);
    return phi[static_cast<size_t>(j - wraps * nn)] + static_cast<double>(wraps) * total_turn;
  };
  // κ_i as the mean of (φ[j+a] − φ[j−a]) / (2aΔs) over j in [i−a, i+a] (a box filter: it keeps
  // Σ κ Δs and takes out the ripple of the polygon's vertices)
  std::vector<double> raw(n);
  const std::ptrdiff_t aa = static_cast<std::ptrdiff_t>(a);
  for (size_t i = 0; i < n; ++i) {
    const std::ptrdiff_t ii = static_cast<std::ptrdiff_t>(i);
    raw[i] = (phi_at(ii + aa) - phi_at(ii - aa)) / (2.0 * static_cast<double>(a) * ds);
  }
  for (size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (std::ptrdiff_t k = -aa; k <= aa; ++k)
      sum += raw[static_cast<size_t>((static_cast<std::ptrdiff_t>(i) + k + static_cast<std::ptrdiff_t>(n)) %
                                     static_cast<std::ptrdiff_t>(n))];
    out.curvature_1_m.push_back(sum / static_cast<double>(2 * a + 1));
    out.normals.push_back({std::sin(phi[i]), -std::cos(phi[i])});  // tangent turned −90°
  }
  return out;
}

// ---- test meshes -------------------------------------------------------------------------------

TriangleMesh make_icosphere(double radius_m, int subdivisions) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                         {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  std::vector<std::array<uint32_t, 3>> f = {
      {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
      {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (Vec3& p : v) p = mul(1.0 / norm3(p), p);
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    auto midpoint = [&](uint32_t a, uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      Vec3 p = mul(0.5, add(v[a], v[b]));
      p = mul(1.0 / norm3(p), p);
      v.push_back(p);
      const uint32_t i = static_cast<uint32_t>(v.size() - 1);
      mid[key] = i;
      return i;
    };
    std::vector<std::array<uint32_t, 3>> next;
    for (const auto& t : f) {
      const uint32_t a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
      next.push_back({t[0], a, c});
      next.push_back({t[1], b, a});
      next.push_back({t[2], c, b});
      next.push_back({a, b, c});
    }
    f = std::move(next);
  }
  TriangleMesh m;
  for (const Vec3& p : v) m.vertices.push_back(mul(radius_m, p));
  m.triangles = std::move(f);
  return m;
}

TriangleMesh make_box_mesh(double hx, double hy, double hz) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back({(i & 1) ? hx : -hx, (i & 2) ? hy : -hy, (i & 4) ? hz : -hz});
  // faces counter-clockwise from outside
  const uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

TriangleMesh make_cylinder_mesh(double radius_m, double half_height_m, int segments) {
  TriangleMesh m;
  const uint32_t n = static_cast<uint32_t>(segments);
  for (uint32_t i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    m.vertices.push_back({radius_m * std::cos(a), radius_m * std::sin(a), -half_height_m});
    m.vertices.push_back({radius_m * std::cos(a), radius_m * std::sin(a), half_height_m});
  }
  const uint32_t bottom = 2 * n, top = 2 * n + 1;
  m.vertices.push_back({0, 0, -half_height_m});
  m.vertices.push_back({0, 0, half_height_m});
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t j = (i + 1) % n;
    const uint32_t b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * j, t1 = 2 * j + 1;
    m.triangles.push_back({b0, b1, t1});
    m.triangles.push_back({b0, t1, t0});
    m.triangles.push_back({bottom, b1, b0});
    m.triangles.push_back({top, t0, t1});
  }
  return m;
}

std::string to_obj(const std::vector<TriangleMesh>& pieces) {
  std::ostringstream s;
  s.precision(17);
  size_t base = 1;
  for (size_t k = 0; k < pieces.size(); ++k) {
    s << "o piece" << k << "\n";
    for (const Vec3& v : pieces[k].vertices) s << "v " << v.x << " " << v.y << " " << v.z << "\n";
    for (const auto& t : pieces[k].triangles)
      s << "f " << t[0] + base << " " << t[1] + base << " " << t[2] + base << "\n";
    base += pieces[k].vertices.size();
  }
  return s.str();
}

}  // namespace haptex
