// 3-D convex hull of a point set (incremental, with conflict lists: the quickhull order) and the
// exact signed distance to it; see ConvexHullShape in objects.h.
//
// Robustness: a point counts as above a face only if it is more than eps = 1e-12 · (extent of the
// points) · a few above its plane, so coplanar and duplicate points (scanned meshes have many)
// never split a face; the hull is then the exact hull up to eps. Deterministic: faces and points
// are visited in index order, ties go to the lowest index.
#include "objects/objects.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace haptex {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Vec3 sub(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 cross(const Vec3& a, const Vec3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

struct Face {
  std::array<int, 3> v{};  // counter-clockwise seen from outside
  Vec3 n{};
  double d = 0.0;
  std::vector<int> outside;  // points above this face
  bool alive = true;
};

class Hull {
 public:
  explicit Hull(const std::vector<Vec3>& p) : p_(p) {}

  std::vector<Face> build() {
    const int n = static_cast<int>(p_.size());
    if (n < 4) throw std::invalid_argument("convex hull: needs at least 4 points, got " + std::to_string(n));
    double extent = 0.0;
    for (const Vec3& q : p_) {
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
        throw std::invalid_argument("convex hull: a point is not finite");
      extent = std::max({extent, std::abs(q.x), std::abs(q.y), std::abs(q.z)});
    }
    eps_ = 1e-12 * std::max(extent, 1e-300) * 8.0;
    initial_tetrahedron();
    for (;;) {
      int f = -1;
      for (size_t i = 0; i < faces_.size(); ++i)
        if (faces_[i].alive && !faces_[i].outside.empty()) {
          f = static_cast<int>(i);
          break;
        }
      if (f < 0) break;
      add_point(f);
    }
    std::vector<Face> out;
    for (Face& face : faces_)
      if (face.alive) out.push_back(std::move(face));
    return out;
  }

 private:
  double above(const Face& f, int i) const { return dot(f.n, p_[static_cast<size_t>(i)]) - f.d; }

  // A face a, b, c (counter-clockwise seen from outside). Returns its index.
  int make_face(int a, int b, int c) {
    Face f;
    f.v = {a, b, c};
    const Vec3 nn = cross(sub(p_[static_cast<size_t>(b)], p_[static_cast<size_t>(a)]),
                          sub(p_[static_cast<size_t>(c)], p_[static_cast<size_t>(a)]));
    const double len = norm(nn);
    f.n = len > 0.0 ? Vec3{nn.x / len, nn.y / len, nn.z / len} : Vec3{0.0, 0.0, 0.0};
    f.d = dot(f.n, p_[static_cast<size_t>(a)]);
    faces_.push_back(std::move(f));
    const int id = static_cast<int>(faces_.size()) - 1;
    for (int k = 0; k < 3; ++k) edges_[{faces_.back().v[k], faces_.back().v[(k + 1) % 3]}] = id;
    return id;
  }

  void kill_face(int id) {
    Face& f = faces_[static_cast<size_t>(id)];
    f.alive = false;
    for (int k = 0; k < 3; ++k) {
      const auto it = edges_.find({f.v[k], f.v[(k + 1) % 3]});
      if (it != edges_.end() && it->second == id) edges_.erase(it);
    }
  }

  // The four points of largest spread; every other point goes to the outside set of the first
  // face it is above.
  void initial_tetrahedron() {
    const int n = static_cast<int>(p_.size());
    int i0 = 0, i1 = 0;
    for (int i = 1; i < n; ++i) {  // extremes along x (then the farthest pair among axis extremes)
      if (p_[static_cast<size_t>(i)].x < p_[static_cast<size_t>(i0)].x) i0 = i;
      if (p_[static_cast<size_t>(i)].x > p_[static_cast<size_t>(i1)].x) i1 = i;
    }
    double best = norm(sub(p_[static_cast<size_t>(i1)], p_[static_cast<size_t>(i0)]));
    for (int axis = 1; axis < 3; ++axis) {
      int lo = 0, hi = 0;
      auto c = [&](int i) { return axis == 1 ? p_[static_cast<size_t>(i)].y : p_[static_cast<size_t>(i)].z; };
      for (int i = 1; i < n; ++i) {
        if (c(i) < c(lo)) lo = i;
        if (c(i) > c(hi)) hi = i;
      }
      const double len = norm(sub(p_[static_cast<size_t>(hi)], p_[static_cast<size_t>(lo)]));
      if (len > best) {
        best = len;
        i0 = lo;
        i1 = hi;
      }
    }
    if (!(best > eps_)) throw std::invalid_argument("convex hull: all points coincide");
    const Vec3 axis = sub(p_[static_cast<size_t>(i1)], p_[static_cast<size_t>(i0)]);
    int i2 = -1;
    best = 0.0;
    for (int i = 0; i < n; ++i) {
      const double dist = norm(cross(axis, sub(p_[static_cast<size_t>(i)], p_[static_cast<size_t>(i0)]))) / norm(axis);
      if (dist > best) {
        best = dist;
        i2 = i;
      }
    }
    if (i2 < 0 || !(best > eps_)) throw std::invalid_argument("convex hull: the points are collinear");
    const Vec3 normal = cross(axis, sub(p_[static_cast<size_t>(i2)], p_[static_cast<size_t>(i0)]));
    const double nlen = norm(normal);
    int i3 = -1;
    best = 0.0;
    double side = 0.0;
    for (int i = 0; i < n; ++i) {
      const double h = dot(normal, sub(p_[static_cast<size_t>(i)], p_[static_cast<size_t>(i0)])) / nlen;
      if (std::abs(h) > best) {
        best = std::abs(h);
        i3 = i;
        side = h;
      }
    }
    if (i3 < 0 || !(best > eps_)) throw std::invalid_argument("convex hull: the points are coplanar (no volume)");
    // orient the base so that i3 lies below it (the base's outward normal points away from i3)
    int a = i0, b = i1, c = i2;
    if (side > 0.0) std::swap(b, c);
    make_face(a, b, c);
    make_face(a, i3, b);
    make_face(b, i3, c);
    make_face(c, i3, a);
    for (int i = 0; i < n; ++i) {
      if (i == i0 || i == i1 || i == i2 || i == i3) continue;
      for (int f = 0; f < 4; ++f) {
        if (above(faces_[static_cast<size_t>(f)], i) > eps_) {
          faces_[static_cast<size_t>(f)].outside.push_back(i);
          break;
        }
      }
    }
  }

  // Adds the farthest outside point of face f: removes the faces it sees, joins it to the horizon.
  void add_point(int f) {
    const Face& face = faces_[static_cast<size_t>(f)];
    int eye = face.outside.front();
    double far = above(face, eye);
    for (const int i : face.outside) {
      const double h = above(face, i);
      if (h > far) {
        far = h;
        eye = i;
      }
    }
    // the faces the eye sees, connected to f
    std::vector<int> visible{f};
    std::vector<char> seen(faces_.size(), 0);
    seen[static_cast<size_t>(f)] = 1;
    for (size_t k = 0; k < visible.size(); ++k) {
      const Face& vf = faces_[static_cast<size_t>(visible[k])];
      for (int e = 0; e < 3; ++e) {
        const auto it = edges_.find({vf.v[(e + 1) % 3], vf.v[e]});  // the neighbour across edge e
        if (it == edges_.end()) continue;
        const int g = it->second;
        if (seen[static_cast<size_t>(g)]) continue;
        seen[static_cast<size_t>(g)] = 1;
        if (above(faces_[static_cast<size_t>(g)], eye) > eps_) visible.push_back(g);
      }
    }
    // horizon: edges of visible faces whose neighbour is not visible, in a fixed order
    std::vector<std::pair<int, int>> horizon;
    std::vector<char> is_visible(faces_.size(), 0);
    for (const int g : visible) is_visible[static_cast<size_t>(g)] = 1;
    for (const int g : visible) {
      const Face& vf = faces_[static_cast<size_t>(g)];
      for (int e = 0; e < 3; ++e) {
        const int a = vf.v[e], b = vf.v[(e + 1) % 3];
        const auto it = edges_.find({b, a});
        if (it == edges_.end() || !is_visible[static_cast<size_t>(it->second)]) horizon.emplace_back(a, b);
      }
    }
    std::vector<int> orphans;
    for (const int g : visible) {
      for (const int i : faces_[static_cast<size_t>(g)].outside)
        if (i != eye) orphans.push_back(i);
      faces_[static_cast<size_t>(g)].outside.clear();
      kill_face(g);
    }
    std::vector<int> created;
    for (const auto& [a, b] : horizon) created.push_back(make_face(a, b, eye));
    std::sort(orphans.begin(), orphans.end());
    for (const int i : orphans) {
      for (const int g : created) {
        if (above(faces_[static_cast<size_t>(g)], i) > eps_) {
          faces_[static_cast<size_t>(g)].outside.push_back(i);
          break;
        }
      }
    }
  }

  const std::vector<Vec3>& p_;
  double eps_ = 0.0;
  std::vector<Face> faces_;
  std::map<std::pair<int, int>, int> edges_;  // directed edge -> the face that has it
};

// Squared distance from p to the triangle (a, b, c) (Ericson, Real-Time Collision Detection §5.1.5).
double triangle_distance2(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  auto d2of = [&](const Vec3& q) {
    const Vec3 r = sub(p, q);
    return dot(r, r);
  };
  if (d1 <= 0.0 && d2 <= 0.0) return d2of(a);
  const Vec3 bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return d2of(b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return d2of({a.x + v * ab.x, a.y + v * ab.y, a.z + v * ab.z});
  }
  const Vec3 cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return d2of(c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return d2of({a.x + w * ac.x, a.y + w * ac.y, a.z + w * ac.z});
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return d2of({b.x + w * (c.x - b.x), b.y + w * (c.y - b.y), b.z + w * (c.z - b.z)});
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return d2of({a.x + ab.x * v + ac.x * w, a.y + ab.y * v + ac.y * w, a.z + ab.z * v + ac.z * w});
}

}  // namespace

ConvexHullShape convex_hull_shape(const std::vector<Vec3>& points) {
  Hull hull(points);
  const std::vector<Face> faces = hull.build();
  ConvexHullShape s;
  for (const Face& f : faces) {
    if (f.n.x == 0.0 && f.n.y == 0.0 && f.n.z == 0.0) continue;  // a sliver of no area
    const Vec3 a = points[static_cast<size_t>(f.v[0])], b = points[static_cast<size_t>(f.v[1])],
               c = points[static_cast<size_t>(f.v[2])];
    s.nx.push_back(f.n.x);
    s.ny.push_back(f.n.y);
    s.nz.push_back(f.n.z);
    s.offset.push_back(f.d);
    s.triangles.push_back({a, b, c});
    const Vec3 centre{(a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0, (a.z + b.z + c.z) / 3.0};
    s.centres.push_back(centre);
    s.radii.push_back(std::max({norm(sub(a, centre)), norm(sub(b, centre)), norm(sub(c, centre))}));
  }
  return s;
}

double ConvexHullShape::signed_distance_m(double x, double y, double z) const {
  const size_t nf = offset.size();
  if (nf == 0) return kInf;
  double s_max = -kInf;
  size_t best_face = 0;
  for (size_t f = 0; f < nf; ++f) {
    const double s = nx[f] * x + ny[f] * y + nz[f] * z - offset[f];
    if (s > s_max) {
      s_max = s;
      best_face = f;
    }
  }
  // inside (or on the surface): the nearest face plane is the distance to the boundary
  if (s_max <= 0.0) return s_max;
  // outside: the nearest point lies on a face whose plane the point is above; its distance is at
  // least the plane distance and at least |p − centre| − radius, so most faces are skipped
  const Vec3 p{x, y, z};
  const auto& t0 = triangles[best_face];
  double best2 = triangle_distance2(p, t0[0], t0[1], t0[2]);
  double best = std::sqrt(best2);
  for (size_t f = 0; f < nf; ++f) {
    if (f == best_face) continue;
    const double s = nx[f] * x + ny[f] * y + nz[f] * z - offset[f];
    if (!(s > 0.0) || s >= best) continue;
    const Vec3 dc = sub(p, centres[f]);
    const double lower = std::sqrt(dot(dc, dc)) - radii[f];
    if (lower >= best) continue;
    const auto& t = triangles[f];
    const double d2 = triangle_distance2(p, t[0], t[1], t[2]);
    if (d2 < best2) {
      best2 = d2;
      best = std::sqrt(d2);
    }
  }
  return best;
}

}  // namespace haptex
