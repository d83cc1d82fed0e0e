// Checks of meaning on a fully read experiment: every documented range of scene.h and
// experiment.h, and the constraints between fields. Each problem names the key path and the
// location of the offending value, says what is wrong and what is allowed:
//   x.yaml:12:7: hand.left.tip.radius_m: 0.5 is out of range; allowed [0.002, 0.2] m
// A value that was never given (a default) is shown with "(default)" and located at the nearest
// enclosing key that was given.
#include "experiment/fields.h"
#include "experiment/load_state.h"
#include "experiment/numbers.h"

#include <cmath>
#include <limits>
#include <string>

namespace haptex::experiment_detail {

// ---- LoadState -------------------------------------------------------------------------------

bool encloses(const std::string& prefix, const std::string& path) {
  if (prefix.empty()) return true;
  if (path.compare(0, prefix.size(), prefix) != 0) return false;
  return path.size() == prefix.size() || path[prefix.size()] == '.' || path[prefix.size()] == '[';
}

void LoadState::problem(const SourceLocation& at, const std::string& path,
                        const std::string& what) {
  problems.push_back(at.str() + ": " + (path.empty() ? "" : path + ": ") + what);
}

SourceLocation LoadState::locate(const std::string& path, bool* own) const {
  std::string p = path;
  for (bool first = true;; first = false) {
    const auto it = where.find(p);
    if (it != where.end()) {
      if (own) *own = first;
      return it->second;
    }
    if (p.empty()) break;
    const size_t cut = p.find_last_of(".[");
    p = cut == std::string::npos ? std::string() : p.substr(0, cut);
  }
  if (own) *own = false;
  return SourceLocation{source, 0, 0};
}

bool LoadState::is_unreadable(const std::string& path) const {
  for (const std::string& bad : unreadable)
    if (encloses(bad, path) || encloses(path, bad)) return true;
  return false;
}

void LoadState::forget_inside(const std::string& path) {
  for (auto it = where.begin(); it != where.end();) {
    if (it->first != path && encloses(path, it->first))
      it = where.erase(it);
    else
      ++it;
  }
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// An interval of allowed values; prints as "(0, 0.3]" or "[1, 64]".
struct Interval {
  double lo;
  double hi;
  bool lo_open;
  bool hi_open;
  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string str() const {
    return std::string(lo_open ? "(" : "[") + format_double(lo) + ", " +
           (std::isinf(hi) ? std::string("inf") : format_double(hi)) + (hi_open ? ")" : "]");
  }
};

constexpr Interval open_closed(double lo, double hi) { return {lo, hi, true, false}; }
constexpr Interval closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr Interval open(double lo, double hi) { return {lo, hi, true, true}; }
constexpr Interval kPositive{0.0, kInf, true, true};

std::string indexed(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

class Checker {
 public:
  explicit Checker(LoadState& state) : state_(state) {}

  // Adds "location: path: what", located at the value of `path` (or its nearest given parent).
  void report(const std::string& path, const std::string& what) {
    state_.problem(state_.locate(path), path, what);
  }

  // The value as shown in a message, marked when it is a default.
  std::string shown(const std::string& path, const std::string& text) const {
    bool own = false;
    state_.locate(path, &own);
    return own ? text : text + " (default)";
  }
  std::string shown(const std::string& path, double v) const { return shown(path, format_double(v)); }

  // Of two paths a constraint involves, the one to report at: the first that was given.
  std::string pick(const std::string& a, const std::string& b) const {
    if (state_.given(a) || !state_.given(b)) return a;
    return b;
  }

  bool skip(const std::string& path) const { return state_.is_unreadable(path); }

  void range(const std::string& path, double v, const Interval& allowed, const char* unit) {
    if (skip(path) || allowed.contains(v)) return;
    report(path, shown(path, v) + " is out of range; allowed " + allowed.str() +
                     (*unit ? std::string(" ") + unit : std::string()));
  }
  void range(const std::string& path, int v, int lo, int hi) {
    if (skip(path) || (v >= lo && v <= hi)) return;
    report(path, shown(path, std::to_string(v)) + " is out of range; allowed [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  void each(const std::string& path, const std::array<double, 3>& v, const Interval& allowed,
            const char* unit) {
    for (size_t i = 0; i < v.size(); ++i) range(indexed(path, i), v[i], allowed, unit);
  }

  void name(const std::string& path, const std::string& value);
  void kinetic_friction(const std::string& static_path, double mu_static, const std::string& kinetic_path,
                        double mu_kinetic);
  void tip(const std::string& path, const TipConfig& tip);
  void finger(const std::string& path, const FingerConfig& finger);
  void object(const std::string& path, const ObjectConfig& object);
  void exploration(const std::string& path, const ExplorationConfig& e);

 private:
  LoadState& state_;
};

void Checker::name(const std::string& path, const std::string& value) {
  if (skip(path)) return;
  bool ok = !value.empty() && value != "." && value != "..";
  for (const char c : value) {
    const bool allowed = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                         c == '_' || c == '.' || c == '-';
    ok = ok && allowed;
  }
  if (!ok)
    report(path, "'" + value + "' is not a valid name; allowed: letters, digits, '_', '.' and '-' "
                 "(at least one, not '.' or '..'), since it names run directories");
}

// μk in [0, 10] and not above μs (the static coefficient at static_path).
void Checker::kinetic_friction(const std::string& ms, double mu_static, const std::string& mk, double mu_kinetic) {
  range(mk, mu_kinetic, closed(0.0, 10.0), "");
  const std::string static_key = ms.substr(ms.find_last_of('.') + 1);
  const std::string kinetic_key = mk.substr(mk.find_last_of('.') + 1);
  if (!skip(ms) && !skip(mk) && mu_kinetic > mu_static && mu_kinetic >= 0.0 && mu_static >= 0.0) {
    const std::string at = pick(mk, ms);
    report(at, at == mk ? shown(mk, mu_kinetic) + " is greater than " + static_key + " = " +
                              format_double(mu_static) + "; allowed " + kinetic_key + " <= " + static_key
                        : shown(ms, mu_static) + " is less than " + kinetic_key + " = " +
                              format_double(mu_kinetic) + "; allowed " + static_key + " >= " + kinetic_key);
  }
}

void Checker::tip(const std::string& path, const TipConfig& tip) {
  range(path + ".radius_m", tip.radius_m, closed(0.002, 0.2), "m");
  range(path + ".half_width_m", tip.half_width_m, open_closed(0.0, 0.05), "m");
  range(path + ".thickness_m", tip.thickness_m, open_closed(0.0, 0.03), "m");
  range(path + ".stiffness_N_m", tip.stiffness_N_m, open_closed(0.0, 1e7), "N/m");
  range(path + ".damping_N_s_m", tip.damping_N_s_m, closed(0.0, 1e4), "N s/m");
  range(path + ".friction", tip.friction, closed(0.0, 10.0), "");
  kinetic_friction(path + ".friction", tip.friction, path + ".friction_kinetic", tip.friction_kinetic);
  // a round pad is an arc across the pad's width: its radius cannot be smaller than the half width
  const std::string r = path + ".radius_m";
  const std::string w = path + ".half_width_m";
  if (tip.shape == TipShape::round && !skip(r) && !skip(w) && !skip(path + ".shape") &&
      tip.radius_m < tip.half_width_m) {
    const std::string at = pick(r, w);
    report(at, std::string(at == r ? "radius_m " + shown(r, tip.radius_m) + " is smaller than half_width_m " +
                                         format_double(tip.half_width_m)
                                   : "half_width_m " + shown(w, tip.half_width_m) +
                                         " is larger than radius_m " + format_double(tip.radius_m)) +
                   "; allowed for a round tip: radius_m >= half_width_m");
  }
}

void Checker::finger(const std::string& path, const FingerConfig& f) {
  each(path + ".link_lengths_m", f.link_lengths_m, open_closed(0.0, 0.3), "m");
  each(path + ".link_masses_kg", f.link_masses_kg, open_closed(0.0, 1.0), "kg");
  range(path + ".link_radius_m", f.link_radius_m, open_closed(0.0, 0.05), "m");
  for (size_t i = 0; i < 3; ++i) {
    const std::string lo = indexed(path + ".joint_min_deg", i);
    const std::string hi = indexed(path + ".joint_max_deg", i);
    const std::string init = indexed(path + ".initial_joint_deg", i);
    if (skip(lo) || skip(hi)) continue;
    const double min = f.joint_min_deg[i];
    const double max = f.joint_max_deg[i];
    const std::string index = "[" + std::to_string(i) + "]";
    if (!(min < max)) {
      const std::string at = pick(lo, hi);
      report(at, at == lo ? shown(lo, min) + " is not below joint_max_deg" + index + " = " +
                                format_double(max) + "; allowed joint_min_deg" + index +
                                " < joint_max_deg" + index
                          : shown(hi, max) + " is not above joint_min_deg" + index + " = " +
                                format_double(min) + "; allowed joint_max_deg" + index +
                                " > joint_min_deg" + index);
      continue;
    }
    if (max - min > 180.0) {
      const std::string at = pick(hi, lo);
      report(at, "joint range " + format_double(max - min) + " deg (from " + format_double(min) +
                     " to " + format_double(max) + ") is too wide; allowed joint_max_deg" + index +
                     " - joint_min_deg" + index + " <= 180 deg");
    }
    if (skip(init)) continue;
    const double q0 = f.initial_joint_deg[i];
    if (q0 < min || q0 > max)
      report(init, shown(init, q0) + " is outside the joint limits; allowed [" + format_double(min) +
                       ", " + format_double(max) + "] deg (joint_min_deg" + index +
                       ", joint_max_deg" + index + ")");
  }
  range(path + ".joint_damping_Nm_s_rad", f.joint_damping_Nm_s_rad, closed(0.0, 10.0), "N m s/rad");
  range(path + ".link_friction", f.link_friction, closed(0.0, 10.0), "");
  tip(path + ".tip", f.tip);
}

void Checker::object(const std::string& path, const ObjectConfig& o) {
  const std::string shape_path = path + ".shape";
  if (!skip(path + ".name") && o.name.empty())
    report(path + ".name", "'' is not a valid name; allowed: any non-empty text");
  const bool round = o.shape == ObjectShape::sphere || o.shape == ObjectShape::disc;
  const bool boxy = o.shape == ObjectShape::box || o.shape == ObjectShape::bar;
  const std::string shape_name(enum_name(o.shape));
  const bool shape_ok = !skip(shape_path);

  // sizes of the shape in use must be positive; the others are ignored
  if (shape_ok && round) range(path + ".radius_m", o.radius_m, kPositive, "m");
  if (shape_ok && boxy) {
    range(path + ".size_m[0]", o.size_m.x, kPositive, "m");
    range(path + ".size_m[1]", o.size_m.y, kPositive, "m");
  }
  if (shape_ok && o.shape != ObjectShape::sphere && o.shape != ObjectShape::compound &&
      o.shape != ObjectShape::mesh)
    range(path + ".depth_m", o.depth_m, kPositive, "m");

  // features: sphere or disc only, each smaller than the radius
  const std::string features = path + ".features";
  if (shape_ok && !skip(features) && !o.features.empty() && !round)
    report(pick(features, shape_path), "features are only allowed on a sphere or disc, not on a " +
                                           shape_name + "; allowed: shape sphere or disc, or no features");
  if (shape_ok && round && !skip(path + ".radius_m") && o.radius_m > 0.0) {
    const Interval below_radius = open(0.0, o.radius_m);
    for (size_t i = 0; i < o.features.size(); ++i) {
      const std::string fp = indexed(features, i);
      const SurfaceFeatureConfig& feature = o.features[i];
      if (!skip(fp + ".height_m") && !below_radius.contains(feature.height_m))
        report(fp + ".height_m", shown(fp + ".height_m", feature.height_m) +
                                     " is out of range; allowed " + below_radius.str() +
                                     " m (below the object's radius_m)");
      if (!skip(fp + ".width_m") && !below_radius.contains(feature.width_m))
        report(fp + ".width_m", shown(fp + ".width_m", feature.width_m) +
                                    " is out of range; allowed " + below_radius.str() +
                                    " m (below the object's radius_m)");
    }
  }

  // parts: compound only, at least one, each with positive sizes for its kind
  const std::string parts = path + ".parts";
  if (shape_ok && !skip(parts)) {
    if (o.shape == ObjectShape::compound && o.parts.empty())
      report(pick(parts, shape_path),
             "a compound object has no parts; allowed: a list of at least one part "
             "(sphere, cylinder or box)");
    if (o.shape != ObjectShape::compound && !o.parts.empty())
      report(pick(parts, shape_path), "parts are only used by a compound object, not by a " +
                                          shape_name + "; allowed: shape compound, or no parts");
  }
  if (shape_ok && o.shape == ObjectShape::compound) {
    for (size_t i = 0; i < o.parts.size(); ++i) {
      const std::string pp = indexed(parts, i);
      const PrimitiveConfig& part = o.parts[i];
      if (skip(pp + ".kind")) continue;
      if (part.kind != PrimitiveKind::box) range(pp + ".radius_m", part.radius_m, kPositive, "m");
      if (part.kind == PrimitiveKind::box) {
        range(pp + ".half_extents_m[0]", part.half_extents_m.x, kPositive, "m");
        range(pp + ".half_extents_m[1]", part.half_extents_m.y, kPositive, "m");
      }
      if (part.kind != PrimitiveKind::sphere)
        range(pp + ".half_depth_m", part.half_depth_m, kPositive, "m");
    }
  }

  // mesh: a file, a scale or a unit (not both)
  const std::string mesh = path + ".mesh";
  if (shape_ok && o.shape == ObjectShape::mesh && !skip(mesh)) {
    if (o.mesh.file.empty())
      report(pick(mesh + ".file", shape_path), "a mesh object names no mesh file; allowed: mesh: {file: "
                                               "<path relative to the object file>, ...}");
    range(mesh + ".scale", o.mesh.scale, open_closed(0.0, 1000.0), "");
    if (state_.given(mesh + ".scale") && state_.given(mesh + ".units") && o.mesh.scale != 1.0 &&
        o.mesh.units != MeshUnits::m)
      report(mesh + ".scale", "both scale (" + format_double(o.mesh.scale) + ") and units (" +
                                  std::string(enum_name(o.mesh.units)) +
                                  ") are given; allowed: one of them (scale: 0.001 or units: mm)");
    for (size_t i = 0; i < o.mesh.rotations.size(); ++i)
      range(indexed(mesh + ".rotations", i) + ".angle_deg", o.mesh.rotations[i].angle_deg, closed(-360.0, 360.0),
            "deg");
  }
  if (shape_ok && o.shape != ObjectShape::mesh && !skip(mesh) && state_.given(mesh + ".file"))
    report(mesh + ".file", "a mesh file is only used by a mesh object, not by a " + shape_name +
                               "; allowed: shape mesh, or no mesh");

  range(path + ".mass_kg", o.mass_kg, open_closed(0.0, 10.0), "kg");
  range(path + ".friction_static", o.friction_static, closed(0.0, 10.0), "");
  kinetic_friction(path + ".friction_static", o.friction_static, path + ".friction_kinetic", o.friction_kinetic);
  range(path + ".collision_margin_m", o.collision_margin_m, closed(0.0, 0.005), "m");
}

void Checker::exploration(const std::string& path, const ExplorationConfig& e) {
  range(path + ".object_model.radius_m", e.object_model.radius_m, open_closed(0.0, 0.2), "m");
  range(path + ".object_model.size_m[0]", e.object_model.size_m.x, open_closed(0.0, 0.4), "m");
  range(path + ".object_model.size_m[1]", e.object_model.size_m.y, open_closed(0.0, 0.4), "m");
  range(path + ".object_model.mass_kg", e.object_model.mass_kg, closed(0.0, 10.0), "kg");
  range(path + ".phase_time_limit_s", e.phase_time_limit_s, open_closed(0.0, 3600.0), "s");
  const std::string startup = path + ".startup_duration_s";
  if (!skip(path + ".phase_time_limit_s"))
    range(startup, e.startup_duration_s, Interval{0.0, e.phase_time_limit_s, false, true}, "s");
  range(path + ".stop_margin_deg", e.stop_margin_deg, Interval{-90.0, 90.0, false, true}, "deg");
  const std::string start = path + ".start_margin_deg";
  if (!skip(path + ".stop_margin_deg"))
    range(start, e.start_margin_deg, Interval{e.stop_margin_deg, 90.0, true, false}, "deg");
  range(path + ".workspace_limit_margin_deg", e.workspace_limit_margin_deg,
        Interval{0.0, 90.0, false, true}, "deg");
  range(path + ".max_consecutive_bypasses", e.max_consecutive_bypasses, 0, 100);
  range(path + ".stop_after_rotation_deg", e.stop_after_rotation_deg, open_closed(0.0, 36000.0), "deg");
  range(path + ".max_phase1_rotation_deg", e.max_phase1_rotation_deg, open_closed(0.0, 180.0), "deg");
  range(path + ".return_overshoot_deg", e.return_overshoot_deg, closed(0.0, 90.0), "deg");
  range(path + ".contact_travel_deg", e.contact_travel_deg, open_closed(0.0, 180.0), "deg");
  range(path + ".pad_recentre_speed_m_s", e.pad_recentre_speed_m_s, closed(0.0, 1.0), "m/s");
  range(path + ".normal_force_N", e.normal_force_N, open_closed(0.0, 5.0), "N");
  range(path + ".hold_force_N", e.hold_force_N, open_closed(0.0, 5.0), "N");
  range(path + ".internal_force_N", e.internal_force_N, open_closed(0.0, 5.0), "N");
  range(path + ".planner_mu", e.planner_mu, closed(0.0, 10.0), "");
  range(path + ".grasp_max_force_N", e.grasp_max_force_N, open_closed(0.0, 100.0), "N");
}

}  // namespace

void check_experiment(const ExperimentConfig& c, LoadState& state) {
  Checker check(state);
  check.name("name", c.name);
  check.range("duration_s", c.duration_s, open_closed(0.0, 3600.0), "s");

  const WorldConfig& w = c.scene.world;
  check.range("world.time_step_s", w.time_step_s, open_closed(0.0, 0.01), "s");
  check.range("world.substeps", w.substeps, 1, 64);
  check.range("world.solver_iterations", w.solver_iterations, 1, 1000);

  const PalmConfig& palm = c.scene.hand.palm;
  check.range("hand.palm.width_m", palm.width_m, open_closed(0.0, 1.0), "m");
  check.range("hand.palm.thickness_m", palm.thickness_m, open_closed(0.0, 0.1), "m");
  check.range("hand.palm.friction", palm.friction, closed(0.0, 10.0), "");
  check.kinetic_friction("hand.palm.friction", palm.friction, "hand.palm.friction_kinetic", palm.friction_kinetic);
  check.finger("hand.left", c.scene.hand.left);
  check.finger("hand.right", c.scene.hand.right);

  check.object("object", c.scene.object);

  check.range("output.timeseries_every_ticks", c.output.timeseries_every_ticks, 1, 100000);
  check.exploration("exploration", c.exploration);
}

}  // namespace haptex::experiment_detail
