// The sweep file reader (yaml-cpp). Strict like the experiment loader: unknown keys with "did you
// mean", wrong types and bad values are all collected and reported at once.
#include "core/errors.h"
#include "core/suggest.h"
#include "sweep/plan.h"
#include "sweep/text.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace haptex::sweep {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kTopKeys = {"name",  "description", "experiment", "base_seed", "repeats",
                                           "set",   "axes",        "metrics",    "time_limit_s"};
const std::vector<std::string> kAxisKeys = {"key", "keys", "values", "linspace"};
const std::vector<std::string> kLinspaceKeys = {"from", "to", "count"};

bool is_key_path(const std::string& key) {
  if (key.empty() || key.front() == '.' || key.back() == '.') return false;
  for (size_t i = 0; i < key.size(); ++i) {
    const char c = key[i];
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || (c == '.' && key[i + 1] != '.');
    if (!ok) return false;
  }
  return true;
}

bool is_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '-';
    if (!ok) return false;
  }
  return true;
}

std::string quoted_yaml(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  std::string where(const YAML::Node& node) const {
    const YAML::Mark m = node.Mark();
    if (m.is_null()) return file_;
    return file_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
  }
  void problem(const YAML::Node& node, const std::string& key, const std::string& what) {
    problems_.push_back(where(node) + ": " + key + ": " + what);
  }
  const std::vector<std::string>& problems() const { return problems_; }

  // A value as YAML flow text for --set (scalars as written; quoted scalars stay quoted).
  bool flow_text(const YAML::Node& n, const std::string& key, std::string& out) {
    switch (n.Type()) {
      case YAML::NodeType::Scalar:
        out = n.Tag() == "!" ? quoted_yaml(n.Scalar()) : n.Scalar();
        return true;
      case YAML::NodeType::Sequence: {
        out = "[";
        bool first = true;
        for (const YAML::Node& child : n) {
          std::string text;
          if (!flow_text(child, key, text)) return false;
          out += (first ? "" : ", ") + text;
          first = false;
        }
        out += "]";
        return true;
      }
      case YAML::NodeType::Map: {
        out = "{";
        bool first = true;
        for (auto it = n.begin(); it != n.end(); ++it) {
          const YAML::Node k = it->first;
          const YAML::Node v = it->second;
          std::string ktext, vtext;
          if (!k.IsScalar()) {
            problem(k, key, "a mapping key must be a scalar");
            return false;
          }
          if (!flow_text(v, key, vtext)) return false;
          out += (first ? "" : ", ") + k.Scalar() + ": " + vtext;
          first = false;
        }
        out += "}";
        return true;
      }
      default:
        problem(n, key, "an empty value; allowed: a scalar, [sequence] or {mapping}");
        return false;
    }
  }

  bool string_of(const YAML::Node& n, const std::string& key, std::string& out) {
    if (!n.IsScalar()) {
      problem(n, key, "expected a string");
      return false;
    }
    out = n.Scalar();
    return true;
  }

  // Checks a mapping's keys against the allowed ones (unknown -> "did you mean", duplicates).
  void check_keys(const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed) {
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node k = it->first;
      const std::string full = path.empty() ? (k.IsScalar() ? k.Scalar() : "?") : path + "." + (k.IsScalar() ? k.Scalar() : "?");
      if (!k.IsScalar()) {
        problem(k, path.empty() ? "(top level)" : path, "keys must be scalars");
        continue;
      }
      if (!seen.insert(k.Scalar()).second) {
        problem(k, full, "duplicate key");
        continue;
      }
      if (std::find(allowed.begin(), allowed.end(), k.Scalar()) == allowed.end()) {
        std::string list;
        for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
        problem(k, full, "unknown key" + did_you_mean(k.Scalar(), allowed) + "; allowed: " + list);
      }
    }
  }

 private:
  std::string file_;
  std::vector<std::string> problems_;
};

}  // namespace

SweepSpec parse_sweep(const std::string& yaml_text, const std::string& name_for_messages,
                      const std::string& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(name_for_messages + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
  Reader r(name_for_messages);
  SweepSpec spec;
  spec.source_text = yaml_text;
  spec.name = fs::path(name_for_messages).stem().string();
  if (!root.IsMap()) {
    r.problem(root, "(top level)", "expected a mapping with experiment, base_seed and axes");
    throw ConfigError(r.problems());
  }
  r.check_keys(root, "", kTopKeys);

  if (const YAML::Node n = root["name"]) {
    std::string name;
    if (r.string_of(n, "name", name)) {
      if (is_name(name))
        spec.name = name;
      else
        r.problem(n, "name", "'" + name + "' is not a name; allowed: letters, digits, _ . -");
    }
  }
  if (const YAML::Node n = root["description"]) r.string_of(n, "description", spec.description);

  if (const YAML::Node n = root["experiment"]) {
    std::string path;
    if (r.string_of(n, "experiment", path)) {
      fs::path p(path);
      if (p.is_relative()) p = fs::path(base_dir) / p;
      p = p.lexically_normal();
      spec.experiment_path = p.string();
      if (!fs::is_regular_file(p))
        throw InputError(r.where(n) + ": experiment: no experiment file '" + spec.experiment_path + "'");
    }
  } else {
    r.problem(root, "experiment", "missing; the base experiment file, relative to the sweep file");
  }

  if (const YAML::Node n = root["base_seed"]) {
    const auto v = n.IsScalar() ? parse_unsigned(n.Scalar()) : std::nullopt;
    if (v)
      spec.base_seed = *v;
    else
      r.problem(n, "base_seed", "expected an unsigned 64-bit integer");
  } else {
    r.problem(root, "base_seed", "missing; every point's seed is derived from it");
  }

  if (const YAML::Node n = root["repeats"]) {
    const auto v = n.IsScalar() ? parse_unsigned(n.Scalar()) : std::nullopt;
    if (v && *v >= 1 && *v <= 1'000'000)
      spec.repeats = static_cast<int>(*v);
    else
      r.problem(n, "repeats", "expected an integer; allowed [1, 1000000]");
  }

  if (const YAML::Node n = root["time_limit_s"]) {
    const auto v = n.IsScalar() ? parse_number(n.Scalar()) : std::nullopt;
    if (v && *v > 0)
      spec.time_limit_s = *v;
    else
      r.problem(n, "time_limit_s", "expected a number of seconds; allowed > 0");
  }

  std::set<std::string> used_keys;
  auto claim_key = [&](const YAML::Node& at, const std::string& where_key, const std::string& key) {
    if (!is_key_path(key)) {
      r.problem(at, where_key, "'" + key + "' is not a key path; allowed: dotted names such as object.radius_m");
      return false;
    }
    if (key == "seed") {
      r.problem(at, where_key, "'seed' cannot be set: each point's seed is derive_seed(base_seed, id)");
      return false;
    }
    if (!used_keys.insert(key).second) {
      r.problem(at, where_key, "'" + key + "' is given twice (in set or another axis)");
      return false;
    }
    return true;
  };

  if (const YAML::Node n = root["set"]) {
    if (!n.IsMap()) {
      r.problem(n, "set", "expected a mapping of key.path: value");
    } else {
      for (auto it = n.begin(); it != n.end(); ++it) {
        const YAML::Node k = it->first;
        const YAML::Node v = it->second;
        if (!k.IsScalar()) {
          r.problem(k, "set", "keys must be scalars");
          continue;
        }
        if (!claim_key(k, "set." + k.Scalar(), k.Scalar())) continue;
        std::string text;
        if (r.flow_text(v, "set." + k.Scalar(), text)) spec.fixed.emplace_back(k.Scalar(), text);
      }
    }
  }

  if (const YAML::Node axes = root["axes"]) {
    if (!axes.IsSequence() || axes.size() == 0) {
      r.problem(axes, "axes", "expected a non-empty sequence of {key, values}");
    } else {
      for (size_t a = 0; a < axes.size(); ++a) {
        const YAML::Node node = axes[a];
        const std::string path = "axes[" + std::to_string(a) + "]";
        if (!node.IsMap()) {
          r.problem(node, path, "expected a mapping {key: k, values: [...]}");
          continue;
        }
        r.check_keys(node, path, kAxisKeys);
        Axis axis;
        bool ok = true;
        const YAML::Node key = node["key"], keys = node["keys"];
        if (key && keys) {
          r.problem(node, path, "give either key or keys, not both");
          ok = false;
        } else if (key) {
          std::string k;
          ok = r.string_of(key, path + ".key", k) && claim_key(key, path + ".key", k);
          axis.keys.push_back(k);
        } else if (keys) {
          if (!keys.IsSequence() || keys.size() == 0) {
            r.problem(keys, path + ".keys", "expected a non-empty sequence of key paths");
            ok = false;
          } else {
            for (const YAML::Node& k : keys) {
              std::string text;
              ok = r.string_of(k, path + ".keys", text) && claim_key(k, path + ".keys", text) && ok;
              axis.keys.push_back(text);
            }
          }
        } else {
          r.problem(node, path, "missing key (or keys for a zipped axis)");
          ok = false;
        }
        const YAML::Node values = node["values"], linspace = node["linspace"];
        if (values && linspace) {
          r.problem(node, path, "give either values or linspace, not both");
          ok = false;
        } else if (linspace) {
          if (axis.keys.size() > 1) {
            r.problem(linspace, path + ".linspace", "linspace needs a single key; use values for zipped keys");
            ok = false;
          } else if (!linspace.IsMap()) {
            r.problem(linspace, path + ".linspace", "expected {from: a, to: b, count: n}");
            ok = false;
          } else {
            r.check_keys(linspace, path + ".linspace", kLinspaceKeys);
            const YAML::Node f = linspace["from"], t = linspace["to"], c = linspace["count"];
            // Plain values rather than optionals: GCC 12 warns falsely about optionals here.
            double from = 0, to = 0;
            uint64_t count = 0;
            const bool numbers = f && f.IsScalar() && parse_number(f.Scalar()) && t && t.IsScalar() &&
                                 parse_number(t.Scalar());
            if (numbers) {
              from = parse_number(f.Scalar()).value_or(0.0);
              to = parse_number(t.Scalar()).value_or(0.0);
            } else {
              r.problem(linspace, path + ".linspace", "from and to must be numbers");
              ok = false;
            }
            if (c && c.IsScalar()) count = parse_unsigned(c.Scalar()).value_or(0);
            if (count < 1 || count > 1'000'000) {
              r.problem(c ? c : linspace, path + ".linspace.count", "expected an integer; allowed [1, 1000000]");
              ok = false;
            }
            for (uint64_t i = 0; ok && i < count; ++i) {
              double v = from;  // the ends exactly as written, the inside evenly spaced
              if (count > 1)
                v = i + 1 == count ? to : from + (to - from) * static_cast<double>(i) / static_cast<double>(count - 1);
              axis.values.push_back({format_number(v)});
            }
          }
        } else if (values) {
          if (!values.IsSequence() || values.size() == 0) {
            r.problem(values, path + ".values", "expected a non-empty sequence");
            ok = false;
          } else {
            for (const YAML::Node& v : values) {
              std::vector<std::string> texts;
              if (axis.keys.size() > 1) {
                if (!v.IsSequence() || v.size() != axis.keys.size()) {
                  r.problem(v, path + ".values",
                            "each value of a zipped axis is a sequence of " + std::to_string(axis.keys.size()) +
                                " values, one per key");
                  ok = false;
                  continue;
                }
                for (const YAML::Node& part : v) {
                  std::string text;
                  ok = r.flow_text(part, path + ".values", text) && ok;
                  texts.push_back(text);
                }
              } else {
                std::string text;
                ok = r.flow_text(v, path + ".values", text) && ok;
                texts.push_back(text);
              }
              axis.values.push_back(std::move(texts));
            }
          }
        } else {
          r.problem(node, path, "missing values (or linspace)");
          ok = false;
        }
        if (ok) spec.axes.push_back(std::move(axis));
      }
    }
  } else {
    r.problem(root, "axes", "missing; a sequence of {key, values}");
  }

  if (const YAML::Node n = root["metrics"]) {
    if (!n.IsSequence()) {
      r.problem(n, "metrics", "expected a sequence of dotted summary.json paths");
    } else {
      std::set<std::string> seen;
      for (const YAML::Node& m : n) {
        std::string text;
        if (!r.string_of(m, "metrics", text)) continue;
        if (!is_key_path(text))
          r.problem(m, "metrics", "'" + text + "' is not a dotted path such as hold.force_balance_rel_error");
        else if (!seen.insert(text).second)
          r.problem(m, "metrics", "'" + text + "' is listed twice");
        else
          spec.metrics.push_back(text);
      }
    }
  }

  if (!r.problems().empty()) throw ConfigError(r.problems());
  return spec;
}

SweepSpec load_sweep_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in || !fs::is_regular_file(path)) throw InputError("no sweep file '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  const fs::path absolute = fs::absolute(path).lexically_normal();
  SweepSpec spec = parse_sweep(text.str(), path, absolute.parent_path().string());
  spec.source_path = absolute.string();
  return spec;
}

}  // namespace haptex::sweep
