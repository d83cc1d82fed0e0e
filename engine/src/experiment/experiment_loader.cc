// The experiment loader: YAML text -> ExperimentConfig (the only place that reads YAML).
//
// ---- The experiment file format ----------------------------------------------------------------
// Keys are exactly the field names of the structs in core/scene.h and experiment/experiment.h
// (the full list, in order, is experiment/fields.h). Every key is optional except `seed`; a key
// not given keeps the struct's default.
//
//   name: hold_ball          # string of [A-Za-z0-9_.-]+ (not "." or ".."); names run directories
//   description: "..."       # any string
//   seed: 1                  # REQUIRED in the file; unsigned 64-bit decimal integer
//   duration_s: 3.0          # (0, 3600]
//   world: {time_step_s: 0.001, substeps: 1, gravity_m_s2: [0, -9.81], solver_iterations: 10}
//   hand:
//     palm: {enabled: true, width_m: 0.08, thickness_m: 0.01, top_y_m: 0.0, friction: 1.0,
//            friction_kinetic: 1.0}
//     left:                  # FingerConfig; `right:` has the same keys
//       base_W: {x_m: -0.05, y_m: 0.0, theta_deg: 90}   # Pose2: degrees in the file, radians in
//                                                        # the struct
//       link_lengths_m: [0.045, 0.035, 0.025]           # exactly 3 numbers (also link_masses_kg,
//       link_masses_kg: [0.015, 0.010, 0.008]           # joint_min_deg, joint_max_deg,
//       link_radius_m: 0.006                            # initial_joint_deg)
//       joint_min_deg: [-15, -140, -100]
//       joint_max_deg: [95, -30, 10]
//       initial_joint_deg: [37.3, -83.5, -43.8]
//       joint_damping_Nm_s_rad: 0.0
//       link_friction: 1.0
//       tip: {shape: flat, radius_m: 0.025, half_width_m: 0.01, thickness_m: 0.004,
//             stiffness_N_m: 1000, damping_N_s_m: 5, friction: 1.0,   # shape: flat | round
//             friction_kinetic: 1.0}   # friction = μs; friction_kinetic = μk <= μs (not given:
//                                      # = friction; same for the palm's and the object's)
//   object:
//     file: ../objects/ball.yaml   # optional, relative to this file's folder; the object file's
//                                  # top level is an object mapping (the keys below, no `file`);
//                                  # the keys given beside `file:` override the file's values
//     name: ball
//     shape: sphere                # sphere | disc | box | bar | compound
//     radius_m: 0.023              # sphere, disc
//     size_m: [0.04, 0.04]         # box, bar (full size in x, y)
//     depth_m: 0.03                # disc, box, bar
//     features: [{kind: ridge, angle_deg: 90, height_m: 0.003, width_m: 0.004}]  # sphere, disc;
//                                  # kind: ridge | groove
//     mesh: {file: scan.obj, scale: 1, units: m, collision: hull,   # mesh only; collision:
//            rotations: [{axis: z, angle_deg: -70}, {axis: y, angle_deg: -90}],  # hull |
//            origin: centroid}     # decomposition | slabs | file:<path>; origin: file | centroid |
//                                  # bounds_centre; the rotations turn the file's coordinates
//                                  # about fixed axes, in order, before the origin moves
//     parts:                       # compound only; kind: sphere | cylinder | box
//       - {kind: box, radius_m: 0, half_extents_m: [0.01, 0.02], half_depth_m: 0.01,
//          X_OP: {x_m: 0, y_m: 0, theta_deg: 0}}
//     mass_kg: 0.03
//     friction_static: 1.0
//     friction_kinetic: 1.0        # <= friction_static; not given: = friction_static
//     collision_margin_m: 0.0005
//     X_WO: {x_m: 0, y_m: 0.06, theta_deg: 0}
//   controller:
//     plugin: haptex.controller.hold_impedance   # dotted plugin name
//     params: {normal_force_N: 0.3}              # kept raw (text + location of the name); the
//                                                # plugin host checks them against the plugin
//   output: {timeseries_every_ticks: 1}
//   provenance: {...}          # accepted and ignored (resolved_yaml writes it)
//
// Rules:
//   - Layers, each applied on top of the last: the struct defaults, the file, then every
//     `--set key.path=value` in order. A layer changes only the keys it gives. The value of a
//     --set is read as YAML (scalar or flow: `hand.left.initial_joint_deg=[1,2,3]`,
//     `world={substeps: 2}`) and is located as "--set key.path" in messages.
//   - Lists of mappings (object.features, object.parts) are replaced whole by a layer that gives
//     them; there is no indexing into them from --set.
//   - A layer that gives `object.file` (the file or a --set) resets the object to its defaults,
//     reads the object file (relative to the experiment file's folder), then applies the keys
//     given beside `file` in that layer.
//   - A layer that gives a `controller.plugin` different from the current one drops the params of
//     the earlier layers (they belonged to the other plugin); params given in the same or later
//     layers are kept. Params merge by name otherwise.
//   - Numbers are strict decimals ([+-]digits[.digits][e[+-]digits], finite); integers take no
//     fraction; booleans are true/false only; quoting a scalar does not change how it is read.
//     An empty value (`key:`) changes nothing for a mapping key (`world:`), empties a list of
//     mappings, gives "" for a string and is an error for a number, boolean or fixed-size list.
//   - Duplicate keys, non-scalar keys and a second YAML document are errors.
//   - Every problem is collected and reported at once (ConfigError, exit 3), one per line:
//     `file:line:col: key.path: what is wrong; what is allowed`, located at the value (at the
//     key for unknown or duplicate keys, for empty values and for controller params). A YAML
//     syntax error is reported alone, at its position. A missing experiment or object file is an
//     InputError (exit 4).
#include "experiment/experiment.h"

#include "core/errors.h"
#include "core/suggest.h"
#include "experiment/fields.h"
#include "experiment/load_state.h"
#include "experiment/numbers.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <type_traits>

namespace haptex {

std::string SourceLocation::str() const {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

namespace experiment_detail {
namespace {

namespace fs = std::filesystem;

// "'abc'", "a mapping", ...: what a node holds, for "expected X, got Y".
std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Null: return "an empty value";
    case YAML::NodeType::Undefined: break;
  }
  return "nothing";
}

std::string join_path(const std::string& prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string read_text_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw InputError("cannot read " + path.string());
  return text.str();
}

// Where a value is and what it is called.
struct Site {
  std::string path;
  SourceLocation at;
};

// One key of a mapping being applied.
struct Entry {
  std::string key;
  YAML::Node key_node;
  YAML::Node value;
  bool used = false;
};

// Every field name of T, in order (for "allowed keys" and "did you mean").
struct KeyLister {
  std::vector<std::string> names;
  template <class F>
  void operator()(std::string_view key, F&&) {
    names.emplace_back(key);
  }
};

template <class T>
std::vector<std::string> keys_of() {
  T dummy{};
  KeyLister lister;
  visit_fields(lister, dummy);
  return lister.names;
}
template <>
std::vector<std::string> keys_of<PluginChoice>() {
  return {std::begin(kPluginChoiceKeys), std::end(kPluginChoiceKeys)};
}

// Applies one layer (one YAML document, or the tree of one --set) onto the config.
class Reader {
 public:
  // `file` names the YAML text for marks; `override_label` ("--set key"), when not empty,
  // stands in for every location instead (a --set value has no useful line numbers).
  // `object_file_layer` marks the reader of an object file (which may not name another file).
  Reader(LoadState& state, std::string file, std::string override_label, fs::path base_dir,
         bool object_file_layer = false)
      : state_(state),
        file_(std::move(file)),
        override_label_(std::move(override_label)),
        base_dir_(std::move(base_dir)),
        object_file_layer_(object_file_layer) {}

  SourceLocation loc(const YAML::Node& node) const {
    if (!override_label_.empty()) return SourceLocation{override_label_, 0, 0};
    const YAML::Mark mark = node.Mark();
    if (mark.is_null()) return SourceLocation{file_, 0, 0};
    return SourceLocation{file_, mark.line + 1, mark.column + 1};
  }

  // The location of an entry's value; an empty value has no position of its own, so its key's.
  SourceLocation value_loc(const Entry& e) const {
    if (e.value.IsNull() || e.value.Mark().is_null()) return loc(e.key_node);
    return loc(e.value);
  }

  // The keys of a mapping, with non-scalar and duplicate keys reported and left out.
  std::vector<Entry> entries_of(const YAML::Node& map, const std::string& path) {
    std::vector<Entry> entries;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node key = it->first;  // a copy: `it->` yields a temporary
      if (!key.IsScalar()) {
        fail(Site{path, loc(key)}, "keys must be plain names, got " + describe(key));
        continue;
      }
      bool duplicate = false;
      for (const Entry& e : entries) {
        if (e.key != key.Scalar()) continue;
        state_.problem(loc(key), join_path(path, e.key),
                       "key given twice (first at " + loc(e.key_node).str() + "); allowed once");
        duplicate = true;
      }
      if (!duplicate) entries.push_back(Entry{key.Scalar(), key, it->second});
    }
    return entries;
  }

  void report_unknown(const std::vector<Entry>& entries, const std::string& path,
                      const std::vector<std::string>& allowed) {
    for (const Entry& e : entries) {
      if (e.used) continue;
      state_.problem(loc(e.key_node), join_path(path, e.key),
                     "unknown key" + did_you_mean(e.key, allowed) + "; allowed keys: " +
                         join_names(allowed));
    }
  }

  // Applies a mapping onto a struct: the keys it gives, through visit_fields. `extra` keys are
  // allowed too and handled by the caller (object.file).
  template <class T>
  void apply_mapping(const YAML::Node& node, const Site& site, T& target,
                     const std::vector<std::string>& extra = {}) {
    std::vector<std::string> allowed = keys_of<T>();
    allowed.insert(allowed.end(), extra.begin(), extra.end());
    if (node.IsNull()) return;  // `world:` with nothing under it changes nothing
    if (!node.IsMap()) {
      fail(site, "expected a mapping, got " + describe(node) + "; allowed keys: " + join_names(allowed));
      return;
    }
    if (!site.path.empty() && !state_.given(site.path)) state_.where[site.path] = site.at;
    std::vector<Entry> entries = entries_of(node, site.path);
    for (Entry& e : entries)
      for (const std::string& x : extra)
        if (e.key == x) e.used = true;
    FieldReader fields{*this, site.path, entries};
    visit_fields(fields, target);
    report_unknown(entries, site.path, allowed);
  }

  // Reads the top level of a document (the experiment, or an object file) onto `target`.
  template <class T>
  void apply_document(const YAML::Node& root, const std::string& path, T& target) {
    apply_mapping(root, Site{path, loc(root)}, target);
  }

  // The visitor that visit_fields drives while reading one mapping.
  struct FieldReader {
    Reader& reader;
    const std::string& path;
    std::vector<Entry>& entries;
    template <class F>
    void operator()(std::string_view key, F&& field) {
      for (Entry& e : entries) {
        if (e.used || e.key != key) continue;
        e.used = true;
        reader.read(e.value, Site{join_path(path, key), reader.value_loc(e)}, field);
        return;
      }
    }
  };

  // ---- leaves ---------------------------------------------------------------------------------

  void read(const YAML::Node& n, const Site& s, double& out) {
    double v = 0.0;
    if (!n.IsScalar() || !parse_double(n.Scalar(), v)) return fail(s, "expected a number, got " + describe(n));
    set(s, out, v);
  }

  void read(const YAML::Node& n, const Site& s, Degrees out) {
    double deg = 0.0;
    if (!n.IsScalar() || !parse_double(n.Scalar(), deg))
      return fail(s, "expected a number (degrees), got " + describe(n));
    set(s, out.rad, deg_to_rad(deg));
  }

  void read(const YAML::Node& n, const Site& s, int& out) {
    int v = 0;
    if (!n.IsScalar() || !parse_int(n.Scalar(), v)) return fail(s, "expected an integer, got " + describe(n));
    set(s, out, v);
  }

  void read(const YAML::Node& n, const Site& s, uint64_t& out) {
    uint64_t v = 0;
    if (!n.IsScalar() || !parse_uint64(n.Scalar(), v))
      return fail(s, "expected an unsigned 64-bit integer, got " + describe(n) +
                         "; allowed [0, 18446744073709551615]");
    set(s, out, v);
  }

  void read(const YAML::Node& n, const Site& s, bool& out) {
    bool v = false;
    if (!n.IsScalar() || !parse_bool(n.Scalar(), v)) return fail(s, "expected true or false, got " + describe(n));
    set(s, out, v);
  }

  void read(const YAML::Node& n, const Site& s, std::string& out) {
    if (n.IsNull()) return set(s, out, std::string());
    if (!n.IsScalar()) return fail(s, "expected a string, got " + describe(n));
    set(s, out, n.Scalar());
  }

  void read(const YAML::Node& n, const Site& s, Vec2& out) {
    double v[2] = {out.x, out.y};
    if (read_numbers(n, s, v, 2)) out = Vec2{v[0], v[1]};
  }

  void read(const YAML::Node& n, const Site& s, std::array<double, 3>& out) {
    std::array<double, 3> v = out;
    if (read_numbers(n, s, v.data(), 3)) out = v;
  }

  template <class E>
    requires std::is_enum_v<E>
  void read(const YAML::Node& n, const Site& s, E& out) {
    const std::string noun(EnumNames<E>::noun);
    if (!n.IsScalar())
      return fail(s, "expected a " + noun + ", got " + describe(n) + "; allowed: " + enum_list<E>());
    for (const auto& [name, value] : EnumNames<E>::values)
      if (name == n.Scalar()) return set(s, out, value);
    fail(s, "'" + n.Scalar() + "' is not a " + noun + "; allowed: " + enum_list<E>());
  }

  void read(const YAML::Node&, const Site&, Ignored) {}

  // A mesh file, relative to the folder of the YAML file that names it; stored absolute.
  void read(const YAML::Node& n, const Site& s, MeshPath out) {
    if (!n.IsScalar() || n.Scalar().empty()) return fail(s, "expected a mesh file name, got " + describe(n));
    set(s, out.path, resolve_mesh_file(n.Scalar(), s));
  }

  void read(const YAML::Node& n, const Site& s, MeshCollisionField out) {
    const std::string allowed = "; allowed: hull, decomposition, slabs, file:<path of a convex decomposition>";
    if (!n.IsScalar()) return fail(s, "expected a mesh collision, got " + describe(n) + allowed);
    const std::string v = n.Scalar();
    if (v.rfind("file:", 0) == 0) {
      const std::string name = v.substr(5);
      if (name.empty()) return fail(s, "'file:' names no file" + allowed);
      out.file = resolve_mesh_file(name, s);
      return set(s, out.mode, MeshCollision::file);
    }
    if (v == "hull" || v == "decomposition" || v == "slabs") {
      out.file.clear();
      return set(s, out.mode, v == "hull"            ? MeshCollision::hull
                              : v == "decomposition" ? MeshCollision::decomposition
                                                     : MeshCollision::slabs);
    }
    fail(s, "'" + v + "' is not a mesh collision" + allowed);
  }

  // ---- structs and lists ----------------------------------------------------------------------

  template <class T>
    requires HasFields<T>
  void read(const YAML::Node& n, const Site& s, T& out) {
    apply_mapping(n, s, out);
  }

  // A list of mappings is replaced whole; each element starts from its struct's defaults.
  template <class T>
  void read(const YAML::Node& n, const Site& s, std::vector<T>& out) {
    if (!n.IsNull() && !n.IsSequence())
      return fail(s, "expected a list of mappings, got " + describe(n) + "; allowed keys of each: " +
                         join_names(keys_of<T>()));
    state_.forget_inside(s.path);
    state_.where[s.path] = s.at;
    out.clear();
    if (n.IsNull()) return;
    for (size_t i = 0; i < n.size(); ++i) {
      T item{};
      read(n[i], Site{s.path + "[" + std::to_string(i) + "]", loc(n[i])}, item);
      out.push_back(item);
    }
  }

  void read(const YAML::Node& n, const Site& s, ObjectConfig& out);
  void read(const YAML::Node& n, const Site& s, PluginChoice& out);

 private:
  std::string resolve_mesh_file(const std::string& name, const Site& s) {
    fs::path p = name;
    if (p.is_relative()) p = base_dir_ / p;
    std::error_code ec;
    p = fs::absolute(p, ec).lexically_normal();
    if (!fs::exists(p, ec))
      throw InputError("mesh file not found: " + p.string() + " (" + s.path + " at " + s.at.str() + ")");
    if (!fs::is_regular_file(p, ec))
      throw InputError("mesh file is not a regular file: " + p.string() + " (" + s.path + " at " + s.at.str() + ")");
    return p.string();
  }

  void fail(const Site& s, const std::string& what) {
    state_.problem(s.at, s.path, what);
    state_.unreadable.insert(s.path);
  }

  template <class T, class V>
  void set(const Site& s, T& field, V&& value) {
    field = std::forward<V>(value);
    state_.where[s.path] = s.at;
  }

  // Exactly `count` numbers; nothing is changed unless all of them read.
  bool read_numbers(const YAML::Node& n, const Site& s, double* out, size_t count) {
    const std::string expected = "expected " + std::to_string(count) + " numbers";
    if (!n.IsSequence()) {
      fail(s, expected + ", got " + describe(n));
      return false;
    }
    if (n.size() != count) {
      fail(s, expected + ", got " + std::to_string(n.size()));
      return false;
    }
    bool ok = true;
    std::vector<double> values(count);
    for (size_t i = 0; i < count; ++i) {
      const Site element{s.path + "[" + std::to_string(i) + "]", loc(n[i])};
      if (n[i].IsScalar() && parse_double(n[i].Scalar(), values[i])) continue;
      fail(element, "expected a number, got " + describe(n[i]));
      ok = false;
    }
    if (!ok) return false;
    state_.where[s.path] = s.at;
    for (size_t i = 0; i < count; ++i) {
      out[i] = values[i];
      state_.where[s.path + "[" + std::to_string(i) + "]"] = loc(n[i]);
    }
    return true;
  }

  LoadState& state_;
  std::string file_;
  std::string override_label_;
  fs::path base_dir_;
  bool object_file_layer_ = false;
};

// Parses a whole YAML text, turning a syntax error into a ConfigError at its position.
YAML::Node parse_document(const std::string& text, const std::string& file) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    const SourceLocation at{file, e.mark.line + 1, e.mark.column + 1};
    throw ConfigError(at.str() + ": YAML syntax error: " + e.msg);
  }
  if (documents.size() > 1) {
    const YAML::Mark m = documents[1].Mark();
    const SourceLocation at{file, m.is_null() ? 0 : m.line + 1, m.is_null() ? 0 : m.column + 1};
    throw ConfigError(at.str() + ": a second YAML document is not allowed; allowed: one document per file");
  }
  if (documents.empty() || documents[0].IsNull()) return YAML::Node(YAML::NodeType::Null);
  return documents[0];
}

void Reader::read(const YAML::Node& n, const Site& s, ObjectConfig& out) {
  bool has_file = false;
  if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      if (!it->first.IsScalar() || it->first.Scalar() != "file") continue;
      has_file = true;
      const Entry e{"file", it->first, it->second};
      const Site fs_site{s.path + ".file", value_loc(e)};
      if (object_file_layer_) {
        state_.problem(loc(it->first), s.path + ".file",
                       "not allowed inside an object file; allowed only in the experiment's object mapping");
        break;
      }
      if (!e.value.IsScalar() || e.value.Scalar().empty()) {
        fail(fs_site, "expected a file name, got " + describe(e.value));
        break;
      }
      fs::path object_path = e.value.Scalar();
      if (object_path.is_relative()) object_path = base_dir_ / object_path;
      object_path = object_path.lexically_normal();
      const std::string name = object_path.string();
      const std::string referenced = " (" + fs_site.path + " at " + fs_site.at.str() + ")";
      std::error_code ec;
      if (!fs::exists(object_path, ec))
        throw InputError("object file not found: " + name + referenced);
      if (!fs::is_regular_file(object_path, ec))
        throw InputError("object file is not a regular file: " + name + referenced);
      const std::string text = read_text_file(object_path);
      out = ObjectConfig{};
      state_.forget_inside(s.path);
      state_.where[s.path + ".file"] = fs_site.at;
      state_.object_file = name;
      const YAML::Node root = parse_document(text, name);
      if (root.IsNull()) {
        state_.problem(SourceLocation{name, 1, 1}, s.path + ".file",
                       "the object file is empty; allowed: a mapping of object keys (" +
                           join_names(keys_of<ObjectConfig>()) + ")");
        break;
      }
      // keys in the object file are located there; an object file names no further file
      Reader object_reader(state_, name, "", object_path.parent_path(), true);
      object_reader.read(root, Site{s.path, object_reader.loc(root)}, out);
      break;
    }
  }
  // `file` is allowed beside the object keys of an experiment, not in an object file (where it
  // was reported above)
  apply_mapping(n, s, out, object_file_layer_ && !has_file ? std::vector<std::string>{}
                                                           : std::vector<std::string>{"file"});
}

void Reader::read(const YAML::Node& n, const Site& s, PluginChoice& out) {
  const std::vector<std::string> allowed(std::begin(kPluginChoiceKeys), std::end(kPluginChoiceKeys));
  out.key_path = s.path;
  if (n.IsNull()) return;
  if (!n.IsMap())
    return fail(s, "expected a mapping, got " + describe(n) + "; allowed keys: " + join_names(allowed));
  if (!state_.given(s.path)) state_.where[s.path] = s.at;
  std::vector<Entry> entries = entries_of(n, s.path);
  for (Entry& e : entries) {
    if (e.key != "plugin") continue;
    e.used = true;
    const Site site{s.path + ".plugin", value_loc(e)};
    if (!e.value.IsScalar() || e.value.Scalar().empty()) {
      fail(site, "expected a dotted plugin name, got " + describe(e.value) +
                     "; allowed: a name such as haptex.controller.hold_impedance");
      continue;
    }
    // the params of earlier layers belonged to the plugin chosen there
    if (e.value.Scalar() != out.name) out.params.clear();
    out.name = e.value.Scalar();
    out.location = site.at;
    state_.where[site.path] = site.at;
  }
  for (Entry& e : entries) {
    if (e.key != "params") continue;
    e.used = true;
    const Site site{s.path + ".params", value_loc(e)};
    if (e.value.IsNull()) continue;
    if (!e.value.IsMap()) {
      fail(site, "expected a mapping of parameter names to values, got " + describe(e.value));
      continue;
    }
    for (const Entry& p : entries_of(e.value, site.path)) {
      RawParam param;
      param.location = loc(p.key_node);  // the plugin host reports unknown names at the name
      param.is_scalar = p.value.IsScalar() || p.value.IsNull();
      if (p.value.IsScalar()) {
        param.value = p.value.Scalar();
      } else if (!param.is_scalar) {
        YAML::Emitter flow;
        flow << YAML::Flow << p.value;
        param.value = flow.c_str();
      }
      out.params[p.key] = param;
      state_.where[site.path + "." + p.key] = param.location;
    }
  }
  report_unknown(entries, s.path, allowed);
}

// {segments[i]: {segments[i+1]: ... value}}. (Built bottom-up by return value: assigning one
// yaml-cpp Node variable to another would re-point the node already linked into the tree.)
YAML::Node nest(const std::vector<std::string>& segments, size_t i, const YAML::Node& value) {
  if (i == segments.size()) return value;
  YAML::Node map(YAML::NodeType::Map);
  map[segments[i]] = nest(segments, i + 1, value);
  return map;
}

// Turns "--set a.b.c=value" into the YAML tree {a: {b: {c: value}}} and applies it.
void apply_override(const std::string& text, LoadState& state, const fs::path& base_dir,
                    ExperimentConfig& config) {
  const size_t eq = text.find('=');
  const std::string key = eq == std::string::npos ? text : text.substr(0, eq);
  const SourceLocation at{"--set " + key, 0, 0};
  if (eq == std::string::npos || key.empty()) {
    state.problems.push_back("--set " + text + ": expected key.path=value, got '" + text +
                             "'; allowed: e.g. --set object.radius_m=0.02");
    return;
  }
  std::vector<std::string> segments;
  for (size_t start = 0;;) {
    const size_t dot = key.find('.', start);
    segments.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  for (const std::string& segment : segments) {
    if (!segment.empty()) continue;
    state.problem(at, key, "not a key path; allowed: key names joined by '.', e.g. hand.left.tip.radius_m");
    return;
  }
  YAML::Node value;
  try {
    value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::ParserException& e) {
    state.problem(at, key, "cannot read the value '" + text.substr(eq + 1) + "' as YAML (" + e.msg +
                               "); allowed: a YAML scalar or flow value, e.g. 0.02 or [1, 2, 3]");
    return;
  }
  Reader reader(state, "", at.file, base_dir);
  reader.apply_document(nest(segments, 0, value), "", config);
}

ExperimentConfig load(const std::string& text, const std::string& source,
                      const std::vector<std::string>& overrides) {
  LoadState state;
  state.source = source;
  ExperimentConfig config;
  config.source_path = source;
  config.controller.location = SourceLocation{source, 0, 0};
  config.exploration.planner.location = SourceLocation{source, 0, 0};
  config.exploration.estimator.location = SourceLocation{source, 0, 0};
  fs::path base_dir = fs::path(source).parent_path();
  if (base_dir.empty()) base_dir = ".";

  const YAML::Node root = parse_document(text, source);
  if (root.IsNull())
    throw ConfigError(source + ":1:1: the experiment file is empty; allowed: a mapping of "
                      "experiment keys with at least 'seed' (" + join_names(keys_of<ExperimentConfig>()) + ")");
  if (!root.IsMap()) {
    const SourceLocation at = Reader(state, source, "", base_dir).loc(root);
    throw ConfigError(at.str() + ": expected a mapping of experiment keys, got " + describe(root) +
                      "; allowed keys: " + join_names(keys_of<ExperimentConfig>()));
  }

  // `--set object.file=F` replaces the file the experiment names, as if the experiment named F:
  // the experiment's own object keys beside `file` (pose, mass, ...) still apply on top of it,
  // so that a sweep over object files keeps the experiment's placement of the object.
  std::vector<std::string> other_overrides;
  std::string object_file_override;
  for (const std::string& o : overrides) {
    if (o.rfind("object.file=", 0) == 0) object_file_override = o.substr(std::string("object.file=").size());
    else other_overrides.push_back(o);
  }
  YAML::Node document = root;
  if (!object_file_override.empty()) {
    document = YAML::Clone(root);
    YAML::Node object = document["object"];
    if (!object.IsMap()) document["object"] = YAML::Node(YAML::NodeType::Map);
    YAML::Node value;
    try {
      value = YAML::Load(object_file_override);
    } catch (const YAML::ParserException& e) {
      state.problems.push_back("--set object.file: cannot read '" + object_file_override + "' as YAML (" + e.msg + ")");
    }
    document["object"]["file"] = value;
  }

  Reader(state, source, "", base_dir).apply_document(document, "", config);
  bool has_seed = false;
  for (auto it = root.begin(); it != root.end(); ++it)
    has_seed = has_seed || (it->first.IsScalar() && it->first.Scalar() == "seed");
  if (!has_seed)
    state.problem(SourceLocation{source, 1, 1}, "seed",
                  "required key is missing; allowed: an unsigned 64-bit integer, e.g. 'seed: 1'");

  for (const std::string& o : other_overrides) apply_override(o, state, base_dir, config);

  // A kinetic coefficient no layer gave follows its static one (μk = μs: no stick-slip), so that
  // lowering `friction` alone never makes μk > μs.
  auto follow = [&](const char* kinetic_path, double& kinetic, double mu_static) {
    if (!state.given(kinetic_path)) kinetic = mu_static;
  };
  HandConfig& hand = config.scene.hand;
  follow("hand.palm.friction_kinetic", hand.palm.friction_kinetic, hand.palm.friction);
  follow("hand.left.tip.friction_kinetic", hand.left.tip.friction_kinetic, hand.left.tip.friction);
  follow("hand.right.tip.friction_kinetic", hand.right.tip.friction_kinetic, hand.right.tip.friction);
  follow("object.friction_kinetic", config.scene.object.friction_kinetic, config.scene.object.friction_static);

  check_experiment(config, state);
  if (!state.problems.empty()) throw ConfigError(state.problems);
  config.object_file = state.object_file;
  return config;
}

}  // namespace
}  // namespace experiment_detail

ExperimentConfig load_experiment(const std::string& path, const std::vector<std::string>& overrides) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError("experiment file not found: " + path);
  if (!fs::is_regular_file(path, ec)) throw InputError("experiment file is not a regular file: " + path);
  return experiment_detail::load(experiment_detail::read_text_file(path), path, overrides);
}

ExperimentConfig load_experiment_from_string(const std::string& yaml_text,
                                             const std::string& name_for_messages,
                                             const std::vector<std::string>& overrides) {
  return experiment_detail::load(yaml_text, name_for_messages, overrides);
}

}  // namespace haptex
