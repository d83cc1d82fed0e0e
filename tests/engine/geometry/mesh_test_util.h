// Helpers for the mesh tests: a scratch folder and small files written into it.
#pragma once

#include "geometry/mesh.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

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

inline TriangleMesh translated(TriangleMesh m, double dx, double dy, double dz) {
  for (Vec3& v : m.vertices) v = {v.x + dx, v.y + dy, v.z + dz};
  return m;
}

}  // namespace haptex::test
