// resolved_yaml(): the fully resolved experiment as YAML that load_experiment_from_string reads
// back to the same config, bit for bit.
//
// Every field is written (defaults included) in the order of fields.h, with the shortest decimal
// text that reads back as the same double, and angles in degrees chosen so that converting them
// back to radians gives exactly the stored value. The object is written inline (never `file:`),
// the controller with its params as given, and `provenance:` with the given entries.
#include "experiment/experiment.h"

#include "experiment/fields.h"
#include "experiment/numbers.h"

#include <yaml-cpp/yaml.h>

#include <string>
#include <type_traits>

namespace haptex {

namespace experiment_detail {
namespace {

class Writer {
 public:
  explicit Writer(YAML::Emitter& out) : out_(out) {}

  template <class F>
  void operator()(std::string_view key, F&& field) {
    out_ << YAML::Key << std::string(key) << YAML::Value;
    write(field);
  }
  void operator()(std::string_view, Ignored) {}  // provenance is written by resolved_yaml
  // The exploration section is written only when it differs from the defaults, so that a plain
  // trial's resolved config is the same as before the section existed.
  void operator()(std::string_view key, ExplorationConfig& field) {
    if (!field.enabled && section_text(field) == section_text(default_exploration())) return;
    out_ << YAML::Key << std::string(key) << YAML::Value;
    write(field);
  }

  void write(double v) { out_ << format_double(v); }
  void write(Degrees v) { out_ << format_double(degrees_for(v.rad)); }
  void write(int v) { out_ << std::to_string(v); }
  void write(uint64_t v) { out_ << std::to_string(v); }
  void write(bool v) { out_ << std::string(v ? "true" : "false"); }
  void write(const std::string& v) { out_ << v; }  // the emitter quotes where needed
  void write(MeshPath v) { out_ << v.path; }
  void write(MeshCollisionField v) {
    out_ << (v.mode == MeshCollision::file ? "file:" + v.file : std::string(enum_name(v.mode)));
  }
  // An object's `mesh:` only for a mesh object (other objects' resolved configs stay as they were).
  void operator()(std::string_view key, MeshConfig& field) {
    if (!write_mesh_) return;
    out_ << YAML::Key << std::string(key) << YAML::Value;
    write_map(field, YAML::Flow);
  }
  void write(ObjectConfig& v) {
    write_mesh_ = v.shape == ObjectShape::mesh;
    write_map(v, YAML::Block);
    write_mesh_ = false;
  }
  void write(const Vec2& v) {
    out_ << YAML::Flow << YAML::BeginSeq << format_double(v.x) << format_double(v.y) << YAML::EndSeq;
  }
  void write(const std::array<double, 3>& v) {
    out_ << YAML::Flow << YAML::BeginSeq;
    for (const double x : v) out_ << format_double(x);
    out_ << YAML::EndSeq;
  }
  template <class E>
    requires std::is_enum_v<E>
  void write(E v) {
    out_ << std::string(enum_name(v));
  }

  // Small records on one line, the rest as blocks.
  void write(Pose2& v) { write_map(v, YAML::Flow); }
  void write(SurfaceFeatureConfig& v) { write_map(v, YAML::Flow); }
  void write(MeshRotation& v) { write_map(v, YAML::Flow); }
  template <class T>
    requires HasFields<T>
  void write(T& v) {
    write_map(v, YAML::Block);
  }

  template <class T>
  void write(std::vector<T>& v) {
    if (v.empty()) {
      out_ << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
      return;
    }
    out_ << YAML::BeginSeq;
    for (T& item : v) write(item);
    out_ << YAML::EndSeq;
  }

  void write(PluginChoice& v) {
    out_ << YAML::BeginMap << YAML::Key << "plugin" << YAML::Value << v.name;
    out_ << YAML::Key << "params" << YAML::Value;
    if (v.params.empty()) {
      out_ << YAML::Flow << YAML::BeginMap << YAML::EndMap;
    } else {
      out_ << YAML::BeginMap;
      for (const auto& [name, param] : v.params) {
        out_ << YAML::Key << name << YAML::Value;
        write_param(param);
      }
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndMap;
  }

 private:
  template <class T>
  void write_map(T& v, YAML::EMITTER_MANIP style) {
    out_ << style << YAML::BeginMap;
    visit_fields(*this, v);
    out_ << YAML::EndMap;
  }

  // A scalar as its text; a sequence or mapping (kept as flow text by the loader) as YAML again.
  void write_param(const RawParam& param) {
    if (param.is_scalar) {
      out_ << param.value;
      return;
    }
    // (the node's own style, not the YAML::Flow manipulator: a node emitted as a whole does not
    // consume the manipulator, which would then apply to the next mapping written)
    YAML::Node node;
    try {
      node = YAML::Load(param.value);
    } catch (const YAML::Exception&) {
      out_ << param.value;
      return;
    }
    node.SetStyle(YAML::EmitterStyle::Flow);
    out_ << node;
  }

  static ExplorationConfig& default_exploration() {
    static ExplorationConfig defaults;
    return defaults;
  }
  static std::string section_text(ExplorationConfig& v) {
    YAML::Emitter e;
    Writer w(e);
    w.write(v);
    return e.c_str();
  }

  YAML::Emitter& out_;
  bool write_mesh_ = false;
};

}  // namespace
}  // namespace experiment_detail

void add_declared_params(ExperimentConfig& config, const DeclaredParams& declared) {
  auto add = [&](PluginChoice& choice, haptex_plugin_kind kind) {
    for (const auto& [name, text] : declared(choice, kind))
      if (!choice.params.count(name)) choice.params[name] = RawParam{text, true, {}};
  };
  add(config.controller, HAPTEX_KIND_CONTROLLER);
  for (PluginChoice& sensor : config.sensors) add(sensor, HAPTEX_KIND_SENSOR);
  // (a disabled section is written only when it differs from the defaults: leave it alone)
  if (config.exploration.enabled) {
    add(config.exploration.planner, HAPTEX_KIND_PLANNER);
    add(config.exploration.estimator, HAPTEX_KIND_ESTIMATOR);
  }
}

std::string resolved_yaml(const ExperimentConfig& config,
                          const std::map<std::string, std::string>& provenance) {
  using experiment_detail::Writer;
  ExperimentConfig copy = config;  // the visitor takes fields by non-const reference
  YAML::Emitter out;
  out.SetIndent(2);
  out << YAML::BeginMap;
  Writer writer(out);
  experiment_detail::visit_fields(writer, copy);
  out << YAML::Key << "provenance" << YAML::Value;
  if (provenance.empty()) {
    out << YAML::Flow << YAML::BeginMap << YAML::EndMap;
  } else {
    // Block style explicitly: a flow manipulator used for an earlier value can otherwise stick.
    out << YAML::Block << YAML::BeginMap;
    for (const auto& [key, value] : provenance) out << YAML::Key << key << YAML::Value << value;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(
             "# Fully resolved haptex experiment: every field, defaults included. Angles in "
             "degrees,\n# everything else in the unit its key names. Loading this file gives the "
             "same config.\n") +
         out.c_str() + "\n";
}

}  // namespace haptex
