// The one list of every experiment field, by struct (private to the experiment module).
//
// visit_fields(v, s) calls v("key", field) once per field of s, in the order the resolved config
// writes them. The YAML reader, the resolved-config writer and the lists of allowed keys in error
// messages are all driven by these functions, so a field added here is read, written and
// suggested everywhere at once. Keys are exactly the struct field names, except:
//   - Pose2::theta_rad is `theta_deg` in the file (degrees there, radians in the struct);
//   - ExperimentConfig::scene is flattened: world, hand and object sit at the top level;
//   - `provenance` (top level) is accepted and ignored.
// No YAML types here.
#pragma once

#include "core/scene.h"
#include "experiment/experiment.h"

#include <cstddef>
#include <string_view>
#include <utility>

namespace haptex::experiment_detail {

// A radian field that the file gives in degrees.
struct Degrees {
  double& rad;
};

// A top-level key that is accepted and ignored by the reader (the writer writes it separately).
struct Ignored {};

// Enum names as written in the file, and what to call the enum in "'x' is not a <noun>".
template <class E>
struct EnumNames;

template <>
struct EnumNames<TipShape> {
  static constexpr std::string_view noun = "tip shape";
  static constexpr std::pair<std::string_view, TipShape> values[] = {{"flat", TipShape::flat},
                                                                     {"round", TipShape::round}};
};

template <>
struct EnumNames<ObjectShape> {
  static constexpr std::string_view noun = "shape";
  static constexpr std::pair<std::string_view, ObjectShape> values[] = {
      {"sphere", ObjectShape::sphere},
      {"disc", ObjectShape::disc},
      {"box", ObjectShape::box},
      {"bar", ObjectShape::bar},
      {"compound", ObjectShape::compound},
      {"mesh", ObjectShape::mesh}};
};

template <>
struct EnumNames<PlannerModelShape> {
  static constexpr std::string_view noun = "planner model";
  static constexpr std::pair<std::string_view, PlannerModelShape> values[] = {
      {"sphere", PlannerModelShape::sphere},
      {"disc", PlannerModelShape::disc},
      {"box", PlannerModelShape::box},
      {"ellipse", PlannerModelShape::ellipse}};
};

template <>
struct EnumNames<MeshUnits> {
  static constexpr std::string_view noun = "mesh unit";
  static constexpr std::pair<std::string_view, MeshUnits> values[] = {
      {"m", MeshUnits::m}, {"cm", MeshUnits::cm}, {"mm", MeshUnits::mm}};
};

template <>
struct EnumNames<Axis3> {
  static constexpr std::string_view noun = "rotation axis";
  static constexpr std::pair<std::string_view, Axis3> values[] = {
      {"x", Axis3::x}, {"y", Axis3::y}, {"z", Axis3::z}};
};

template <>
struct EnumNames<MeshOrigin> {
  static constexpr std::string_view noun = "mesh origin";
  static constexpr std::pair<std::string_view, MeshOrigin> values[] = {
      {"file", MeshOrigin::file}, {"centroid", MeshOrigin::centroid}, {"bounds_centre", MeshOrigin::bounds_centre}};
};

// `collision:` of a mesh is hull | decomposition | slabs | file:<path>; the names without the path.
template <>
struct EnumNames<MeshCollision> {
  static constexpr std::string_view noun = "mesh collision";
  static constexpr std::pair<std::string_view, MeshCollision> values[] = {
      {"hull", MeshCollision::hull},
      {"decomposition", MeshCollision::decomposition},
      {"file", MeshCollision::file},
      {"slabs", MeshCollision::slabs}};
};

// A file named by a mesh key: the reader resolves it against the folder of the YAML file that
// gives it (the object file, or the experiment) and stores it absolute; missing is an InputError.
struct MeshPath {
  std::string& path;
};

// `collision: hull | decomposition | file:<path>` (the path resolved like MeshPath).
struct MeshCollisionField {
  MeshCollision& mode;
  std::string& file;
};

template <>
struct EnumNames<FeatureKind> {
  static constexpr std::string_view noun = "feature kind";
  static constexpr std::pair<std::string_view, FeatureKind> values[] = {
      {"ridge", FeatureKind::ridge}, {"groove", FeatureKind::groove}};
};

template <>
struct EnumNames<PrimitiveKind> {
  static constexpr std::string_view noun = "part kind";
  static constexpr std::pair<std::string_view, PrimitiveKind> values[] = {
      {"sphere", PrimitiveKind::sphere},
      {"cylinder", PrimitiveKind::cylinder},
      {"box", PrimitiveKind::box}};
};

template <>
struct EnumNames<ExplorationDirection> {
  static constexpr std::string_view noun = "direction";
  static constexpr std::pair<std::string_view, ExplorationDirection> values[] = {
      {"clockwise", ExplorationDirection::clockwise},
      {"counter_clockwise", ExplorationDirection::counter_clockwise}};
};

template <>
struct EnumNames<TactileFormat> {
  static constexpr std::string_view noun = "tactile format";
  static constexpr std::pair<std::string_view, TactileFormat> values[] = {{"npy", TactileFormat::npy},
                                                                          {"csv", TactileFormat::csv}};
};

template <class E>
std::string_view enum_name(E value) {
  for (const auto& [name, v] : EnumNames<E>::values)
    if (v == value) return name;
  return "?";
}

// "sphere, disc, box, bar, compound"
template <class E>
std::string enum_list() {
  std::string out;
  for (const auto& [name, v] : EnumNames<E>::values) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

template <class V>
void visit_fields(V& v, Pose2& s) {
  v("x_m", s.x_m);
  v("y_m", s.y_m);
  v("theta_deg", Degrees{s.theta_rad});
}

template <class V>
void visit_fields(V& v, WorldConfig& s) {
  v("time_step_s", s.time_step_s);
  v("substeps", s.substeps);
  v("gravity_m_s2", s.gravity_m_s2);
  v("solver_iterations", s.solver_iterations);
}

template <class V>
void visit_fields(V& v, TipConfig& s) {
  v("shape", s.shape);
  v("radius_m", s.radius_m);
  v("half_width_m", s.half_width_m);
  v("thickness_m", s.thickness_m);
  v("stiffness_N_m", s.stiffness_N_m);
  v("damping_N_s_m", s.damping_N_s_m);
  v("friction", s.friction);
  v("friction_kinetic", s.friction_kinetic);
}

template <class V>
void visit_fields(V& v, FingerConfig& s) {
  v("base_W", s.base_W);
  v("link_lengths_m", s.link_lengths_m);
  v("link_masses_kg", s.link_masses_kg);
  v("link_radius_m", s.link_radius_m);
  v("joint_min_deg", s.joint_min_deg);
  v("joint_max_deg", s.joint_max_deg);
  v("initial_joint_deg", s.initial_joint_deg);
  v("joint_damping_Nm_s_rad", s.joint_damping_Nm_s_rad);
  v("link_friction", s.link_friction);
  v("tip", s.tip);
}

template <class V>
void visit_fields(V& v, PalmConfig& s) {
  v("enabled", s.enabled);
  v("width_m", s.width_m);
  v("thickness_m", s.thickness_m);
  v("top_y_m", s.top_y_m);
  v("friction", s.friction);
  v("friction_kinetic", s.friction_kinetic);
}

template <class V>
void visit_fields(V& v, HandConfig& s) {
  v("palm", s.palm);
  v("left", s.left);
  v("right", s.right);
}

template <class V>
void visit_fields(V& v, PrimitiveConfig& s) {
  v("kind", s.kind);
  v("radius_m", s.radius_m);
  v("half_extents_m", s.half_extents_m);
  v("half_depth_m", s.half_depth_m);
  v("X_OP", s.X_OP);
}

template <class V>
void visit_fields(V& v, SurfaceFeatureConfig& s) {
  v("kind", s.kind);
  v("angle_deg", s.angle_deg);
  v("height_m", s.height_m);
  v("width_m", s.width_m);
}

template <class V>
void visit_fields(V& v, MeshRotation& s) {
  v("axis", s.axis);
  v("angle_deg", s.angle_deg);
}

template <class V>
void visit_fields(V& v, MeshConfig& s) {
  v("file", MeshPath{s.file});
  v("scale", s.scale);
  v("units", s.units);
  v("collision", MeshCollisionField{s.collision, s.collision_file});
  v("rotations", s.rotations);
  v("origin", s.origin);
}

// The object mapping; the reader also accepts `file:` beside these keys (experiment file only).
// `mesh` is written only for shape: mesh.
template <class V>
void visit_fields(V& v, ObjectConfig& s) {
  v("name", s.name);
  v("shape", s.shape);
  v("radius_m", s.radius_m);
  v("size_m", s.size_m);
  v("depth_m", s.depth_m);
  v("features", s.features);
  v("parts", s.parts);
  v("mass_kg", s.mass_kg);
  v("friction_static", s.friction_static);
  v("friction_kinetic", s.friction_kinetic);
  v("collision_margin_m", s.collision_margin_m);
  v("X_WO", s.X_WO);
  v("mesh", s.mesh);
}

template <class V>
void visit_fields(V& v, OutputConfig& s) {
  v("timeseries_every_ticks", s.timeseries_every_ticks);
  v("tactile_format", s.tactile_format);
}

template <class V>
void visit_fields(V& v, PlannerObjectModel& s) {
  v("shape", s.shape);
  v("radius_m", s.radius_m);
  v("size_m", s.size_m);
  v("mass_kg", s.mass_kg);
}

template <class V>
void visit_fields(V& v, ExplorationConfig& s) {
  v("enabled", s.enabled);
  v("direction", s.direction);
  v("planner", s.planner);
  v("estimator", s.estimator);
  v("object_model", s.object_model);
  v("plan_with_estimate", s.plan_with_estimate);
  v("startup_duration_s", s.startup_duration_s);
  v("phase_time_limit_s", s.phase_time_limit_s);
  v("start_margin_deg", s.start_margin_deg);
  v("stop_margin_deg", s.stop_margin_deg);
  v("workspace_limit_margin_deg", s.workspace_limit_margin_deg);
  v("max_consecutive_bypasses", s.max_consecutive_bypasses);
  v("phase1_palm_contact", s.phase1_palm_contact);
  v("stop_after_rotation_deg", s.stop_after_rotation_deg);
  v("max_phase1_rotation_deg", s.max_phase1_rotation_deg);
  v("return_overshoot_deg", s.return_overshoot_deg);
  v("contact_travel_deg", s.contact_travel_deg);
  v("pad_recentre_speed_m_s", s.pad_recentre_speed_m_s);
  v("normal_force_N", s.normal_force_N);
  v("hold_force_N", s.hold_force_N);
  v("internal_force_N", s.internal_force_N);
  v("planner_mu", s.planner_mu);
  v("grasp_max_force_N", s.grasp_max_force_N);
}

// PluginChoice is read and written by hand (plugin name with its location, raw params); its keys
// are `plugin` and `params`.
inline constexpr std::string_view kPluginChoiceKeys[] = {"plugin", "params"};

template <class V>
void visit_fields(V& v, ExperimentConfig& s) {
  v("name", s.name);
  v("description", s.description);
  v("seed", s.seed);
  v("duration_s", s.duration_s);
  v("world", s.scene.world);
  v("hand", s.scene.hand);
  v("object", s.scene.object);
  v("controller", s.controller);
  v("sensors", s.sensors);
  v("output", s.output);
  v("exploration", s.exploration);
  v("provenance", Ignored{});
}

// Types with a visit_fields() above (read and written as mappings).
struct AnyFieldVisitor {
  template <class F>
  void operator()(std::string_view, F&&) {}
};
template <class T>
concept HasFields = requires(AnyFieldVisitor& v, T& t) { visit_fields(v, t); };

}  // namespace haptex::experiment_detail
