// Helpers for the mesh tests: a scratch folder and small files written into it.
#pragma once

#include "geometry/mesh.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace haptex::test {

// A fresh folder under the system temp dir, removed at the end of the test.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) {
    path_ = std::filesystem::temp_directory_path() /
            ("haptex_mesh_" + tag + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string write(const std::string& name, const std::string& content) const {
    const std::filesystem::path p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << content;
    return p.string();
  }
  std::string str() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

// A planar CCW polygon extruded over |z| <= hz, caps fanned from vertex `fan` (the polygon must
// be star-shaped from it).
inline TriangleMesh extrude(const std::vector<Vec2>& poly, double hz, uint32_t fan = 0) {
  TriangleMesh m;
  const uint32_t n = static_cast<uint32_t>(poly.size());
  for (const Vec2& p : poly) m.vertices.push_back({p.x, p.y, -hz});
  for (const Vec2& p : poly) m.vertices.push_back({p.x, p.y, hz});
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t j = (i + 1) % n;
    m.triangles.push_back({i, j, n + j});
    m.triangles.push_back({i, n + j, n + i});
  }
  for (uint32_t k = 1; k + 1 < n; ++k) {
    const uint32_t a = (fan + k) % n, b = (fan + k + 1) % n;
    m.triangles.push_back({n + fan, n + a, n + b});  // top, counter-clockwise from +z
    m.triangles.push_back({fan, b, a});              // bottom, reversed
  }
  return m;
}

// A closed solid of revolution about z: rings of `segments` vertices at the profile's (z, r)
// points (z ascending, r > 0; two points at one z make a step), capped at both ends.
inline TriangleMesh revolve(const std::vector<Vec2>& profile_zr, uint32_t segments) {
  TriangleMesh m;
  const uint32_t rings = static_cast<uint32_t>(profile_zr.size());
  for (const Vec2& zr : profile_zr)
    for (uint32_t k = 0; k < segments; ++k) {
      const double a = 2.0 * 3.14159265358979323846 * k / segments;
      m.vertices.push_back({zr.y * std::cos(a), zr.y * std::sin(a), zr.x});
    }
  const uint32_t bottom = static_cast<uint32_t>(m.vertices.size());
  m.vertices.push_back({0.0, 0.0, profile_zr.front().x});
  m.vertices.push_back({0.0, 0.0, profile_zr.back().x});
  for (uint32_t r = 0; r + 1 < rings; ++r)
    for (uint32_t k = 0; k < segments; ++k) {
      const uint32_t kn = (k + 1) % segments;
      const uint32_t a = r * segments + k, b = r * segments + kn, c = (r + 1) * segments + kn, d = (r + 1) * segments + k;
      m.triangles.push_back({a, b, c});  // outward: counter-clockwise seen from outside
      m.triangles.push_back({a, c, d});
    }
  const uint32_t top_ring = (rings - 1) * segments;
  for (uint32_t k = 0; k < segments; ++k) {
    const uint32_t kn = (k + 1) % segments;
    m.triangles.push_back({bottom, kn, k});
    m.triangles.push_back({bottom + 1, top_ring + k, top_ring + kn});
  }
  return m;
}

inline TriangleMesh translated(TriangleMesh m, double dx, double dy, double dz) {
  for (Vec3& v : m.vertices) v = {v.x + dx, v.y + dy, v.z + dz};
  return m;
}

}  // namespace haptex::test
