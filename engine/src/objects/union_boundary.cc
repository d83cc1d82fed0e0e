// Union boundary of convex planar sections by splitting and classification.
//
// Each part's boundary (a circle, or a rectangle's four edges) is split at every point where
// another part's boundary meets it. A piece is kept when its midpoint lies outside every other
// part; a piece lying on another part's boundary is kept once when the two boundaries run the same
// way there (flush faces, duplicate parts: the lower part index keeps it) and dropped when they
// run opposite ways (faces pressed together, which are interior to the union). The kept pieces
// are chained end to start into loops; the only counter-clockwise loop is the outer boundary.
#include "objects/union_boundary.h"

#include "core/errors.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace haptex::objects_internal {

BoundaryPiece BoundaryPiece::head(double l) const {
  BoundaryPiece p = *this;
  if (is_arc) {
    p.sweep = l / radius;
  }
  p.b = point_at(l);
  return p;
}

BoundaryPiece BoundaryPiece::tail(double l) const {
  BoundaryPiece p = *this;
  if (is_arc) {
    p.start_angle = start_angle + l / radius;
    p.sweep = sweep - l / radius;
  }
  p.a = point_at(l);
  return p;
}

double turning_angle(const BoundaryPiece& before, const BoundaryPiece& after) {
  const Vec2 t1 = before.tangent_at(before.length());
  const Vec2 t2 = after.tangent_at(0.0);
  return std::atan2(cross(t1, t2), dot(t1, t2));
}

namespace {

std::vector<Vec2> section_crossings(const Circle2& c, const PartSection& other, double tol) {
  if (other.is_round()) return intersect(c, Circle2{other.centre_O, other.radius_m}, tol);
  std::vector<Vec2> out;
  for (int k = 0; k < 4; ++k) {
    const Segment2 e{other.corners_O[k], other.corners_O[(k + 1) % 4]};
    for (Vec2 p : intersect(e, c, tol)) out.push_back(p);
  }
  return out;
}

std::vector<Vec2> section_crossings(const Segment2& s, const PartSection& other, double tol) {
  if (other.is_round()) return intersect(s, Circle2{other.centre_O, other.radius_m}, tol);
  std::vector<Vec2> out;
  for (int k = 0; k < 4; ++k) {
    const Segment2 e{other.corners_O[k], other.corners_O[(k + 1) % 4]};
    for (Vec2 p : intersect(s, e, tol)) out.push_back(p);
  }
  return out;
}

void sorted_unique(std::vector<double>& v, double tol) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v)
    if (out.empty() || x - out.back() > tol) out.push_back(x);
  v = std::move(out);
}

double loop_area(const std::vector<BoundaryPiece>& loop) {
  // Green: A = ½ ∮ (x dy − y dx)
  double twice = 0.0;
  for (const BoundaryPiece& p : loop) {
    if (p.is_arc) {
      const double t0 = p.start_angle;
      const double t1 = p.start_angle + p.sweep;
      twice += p.radius * p.radius * p.sweep +
               p.radius * p.centre.x * (std::sin(t1) - std::sin(t0)) -
               p.radius * p.centre.y * (std::cos(t1) - std::cos(t0));
    } else {
      twice += cross(p.a, p.b);
    }
  }
  return 0.5 * twice;
}

bool mergeable(const BoundaryPiece& p, const BoundaryPiece& q, double tol) {
  if (p.is_arc != q.is_arc) return false;
  if (p.is_arc) return norm(p.centre - q.centre) < tol && std::abs(p.radius - q.radius) < tol;
  const Vec2 u = unit(p.b - p.a);
  const Vec2 v = unit(q.b - q.a);
  return std::abs(cross(u, v)) < 1e-12 && dot(u, v) > 0.0;
}

BoundaryPiece merged(const BoundaryPiece& p, const BoundaryPiece& q) {
  BoundaryPiece m = p;
  m.b = q.b;
  if (p.is_arc) m.sweep = p.sweep + q.sweep;
  return m;
}

}  // namespace

std::vector<BoundaryPiece> union_boundary(const std::vector<PrimitiveConfig>& parts) {
  std::vector<PartSection> sections;
  for (const PrimitiveConfig& p : parts) sections.push_back(make_section(p));

  double extent = 0.0;
  for (const PartSection& s : sections) {
    extent = std::max(extent, norm(s.centre_O) + (s.is_round() ? s.radius_m : norm(s.half_extents_m)));
  }
  const double tol_cross = 1e-11 * extent;   // two curves touch
  const double tol_on = 1e-9 * extent;       // a midpoint lies on another boundary
  const double tol_chain = 1e-8 * extent;    // two piece ends are the same point
  const double tol_short = 1e-11 * extent;   // pieces shorter than this are split noise

  // split every part boundary into pieces, keep those on the union's boundary
  std::vector<BoundaryPiece> kept;
  auto classify_and_keep = [&](const BoundaryPiece& piece, int i) {
    if (piece.length() < tol_short) return;
    const double l_mid = 0.5 * piece.length();
    const Vec2 m = piece.point_at(l_mid);
    const Vec2 n_i = piece.normal_at(l_mid);
    for (int j = 0; j < static_cast<int>(sections.size()); ++j) {
      if (j == i) continue;
      const double sd = signed_distance(sections[j], m);
      if (sd < -tol_on) return;  // inside another part
      if (sd <= tol_on) {        // on another part's boundary
        const bool same_way = dot(n_i, outward_normal(sections[j], m)) > 0.0;
        if (!same_way || j < i) return;
      }
    }
    kept.push_back(piece);
  };

  for (int i = 0; i < static_cast<int>(sections.size()); ++i) {
    const PartSection& s = sections[i];
    if (s.is_round()) {
      const Circle2 c{s.centre_O, s.radius_m};
      std::vector<double> angles;
      for (int j = 0; j < static_cast<int>(sections.size()); ++j) {
        if (j == i) continue;
        for (Vec2 p : section_crossings(c, sections[j], tol_cross))
          angles.push_back(wrap_2pi(std::atan2(p.y - c.centre.y, p.x - c.centre.x)));
      }
      sorted_unique(angles, 1e-13);
      if (angles.size() > 1 && angles.back() - angles.front() > 2.0 * kPi - 1e-13) angles.pop_back();
      if (angles.empty()) angles.push_back(0.0);
      for (size_t k = 0; k < angles.size(); ++k) {
        BoundaryPiece piece;
        piece.is_arc = true;
        piece.centre = c.centre;
        piece.radius = c.radius;
        piece.start_angle = angles[k];
        piece.sweep = (k + 1 < angles.size() ? angles[k + 1] : angles[0] + 2.0 * kPi) - angles[k];
        piece.a = c.centre + polar(c.radius, piece.start_angle);
        piece.b = c.centre + polar(c.radius, piece.start_angle + piece.sweep);
        piece.part = i;
        classify_and_keep(piece, i);
      }
    } else {
      for (int k = 0; k < 4; ++k) {
        const Segment2 e{s.corners_O[k], s.corners_O[(k + 1) % 4]};
        const Vec2 d = e.b - e.a;
        std::vector<double> ts{0.0, 1.0};
        for (int j = 0; j < static_cast<int>(sections.size()); ++j) {
          if (j == i) continue;
          for (Vec2 p : section_crossings(e, sections[j], tol_cross))
            ts.push_back(std::clamp(dot(p - e.a, d) / dot(d, d), 0.0, 1.0));
        }
        sorted_unique(ts, 1e-13);
        ts.back() = 1.0;
        for (size_t m = 0; m + 1 < ts.size(); ++m) {
          BoundaryPiece piece;
          piece.a = e.a + ts[m] * d;
          piece.b = e.a + ts[m + 1] * d;
          piece.part = i;
          classify_and_keep(piece, i);
        }
      }
    }
  }

  // chain the kept pieces into loops; at a point where several pieces start, take the leftmost
  // turn, which keeps regions that only touch at a point apart
  std::vector<std::vector<BoundaryPiece>> loops;
  std::vector<bool> used(kept.size(), false);
  for (size_t first = 0; first < kept.size(); ++first) {
    if (used[first]) continue;
    used[first] = true;
    std::vector<BoundaryPiece> loop{kept[first]};
    bool closed = false;
    for (size_t guard = 0; guard <= kept.size() && !closed; ++guard) {
      const BoundaryPiece& last = loop.back();
      int best = -1;  // index into kept; first means "close the loop"
      double best_turn = -10.0;
      for (size_t k = 0; k < kept.size(); ++k) {
        if (used[k] && k != first) continue;
        if (norm(kept[k].a - last.b) > tol_chain) continue;
        const double turn = turning_angle(last, kept[k]);
        if (turn > best_turn) {
          best_turn = turn;
          best = static_cast<int>(k);
        }
      }
      if (best < 0) break;
      if (best == static_cast<int>(first)) {
        closed = true;
      } else {
        used[static_cast<size_t>(best)] = true;
        loop.push_back(kept[static_cast<size_t>(best)]);
      }
    }
    if (!closed)
      throw ConfigError("object: internal error: the boundary of the parts' union does not close");
    loops.push_back(std::move(loop));
  }

  std::vector<BoundaryPiece>* outer = nullptr;
  int num_outer = 0;
  for (auto& loop : loops) {
    if (loop_area(loop) > 0.0) {
      ++num_outer;
      outer = &loop;
    }
  }
  if (num_outer != 1)
    throw ConfigError("object.parts: the parts' cross-sections at z = 0 form " +
                      std::to_string(num_outer) +
                      " separate regions; they must overlap to form one connected region");

  // merge consecutive pieces of one line or one circle (splits where nothing happens)
  std::vector<BoundaryPiece> out = *outer;
  bool changed = true;
  while (changed && out.size() > 1) {
    changed = false;
    for (size_t k = 0; k < out.size() && out.size() > 1; ++k) {
      const size_t next = (k + 1) % out.size();
      if (mergeable(out[k], out[next], tol_chain)) {
        out[k] = merged(out[k], out[next]);
        out.erase(out.begin() + static_cast<std::ptrdiff_t>(next));
        if (next < k) --k;  // wrapped: the merged piece moved one place down
        changed = true;
      }
    }
  }
  return out;
}

}  // namespace haptex::objects_internal
