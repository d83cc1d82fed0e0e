// Checking an experiment's raw plugin parameters against the plugin's declarations.
#include "core/errors.h"
#include "core/suggest.h"
#include "plugin_host/plugin_host.h"
#include "plugin_host/plugin_text.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <optional>

namespace haptex {

using namespace plugin_host_detail;

namespace {

// Whole-text parses; nullopt when the text is not exactly one value of the type.
// A leading '+' is accepted (YAML allows it; from_chars does not), "+-1" is not.
std::string_view strip_plus(std::string_view text) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  return text;
}

std::optional<double> parse_double(std::string_view text) {
  text = strip_plus(text);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || end != text.data() + text.size()) return std::nullopt;
  if (ec == std::errc::result_out_of_range) return HUGE_VAL;  // reported as not finite
  if (ec != std::errc()) return std::nullopt;
  return value;
}

std::optional<long long> parse_integer(std::string_view text) {
  text = strip_plus(text);
  long long value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

std::optional<bool> parse_bool(std::string_view text) {
  // the YAML 1.2 core-schema spellings
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  return std::nullopt;
}

}  // namespace

ResolvedParams::ResolvedParams(const ResolvedParams& other)
    : origin_(other.origin_), names_(other.names_), strings_(other.strings_), types_(other.types_), values_(other.values_) {
  link_values();
}

ResolvedParams& ResolvedParams::operator=(const ResolvedParams& other) {
  if (this != &other) {
    origin_ = other.origin_;
    names_ = other.names_;
    strings_ = other.strings_;
    types_ = other.types_;
    values_ = other.values_;
    link_values();
  }
  return *this;
}

void ResolvedParams::link_values() {
  for (size_t i = 0; i < values_.size(); ++i) {
    values_[i].name = names_[i].c_str();
    values_[i].string = types_[i] == HAPTEX_PARAM_STRING ? strings_[i].c_str() : nullptr;
  }
}

ResolvedParams ResolvedParams::resolve(const haptex_plugin_descriptor& descriptor,
                                       const PluginChoice& choice) {
  ResolvedParams out;
  if (!choice.key_path.empty()) out.origin_ = where(choice.location) + ": " + choice.key_path;
  const std::string plugin = descriptor.name ? descriptor.name : "?";
  const uint32_t n = descriptor.params ? descriptor.num_params : 0;

  // defaults, in declaration order
  std::vector<std::string> declared;
  for (uint32_t i = 0; i < n; ++i) {
    const haptex_param_decl& d = descriptor.params[i];
    declared.push_back(d.name);
    out.names_.push_back(d.name);
    out.types_.push_back(d.type);
    out.strings_.push_back(d.type == HAPTEX_PARAM_STRING && d.default_string ? d.default_string : "");
    out.values_.push_back({nullptr, d.type == HAPTEX_PARAM_STRING ? 0.0 : d.default_number, nullptr});
  }

  // the values written in the experiment, reported in the order they appear there
  std::vector<const std::pair<const std::string, RawParam>*> raws;
  for (const auto& entry : choice.params) raws.push_back(&entry);
  std::stable_sort(raws.begin(), raws.end(), [](const auto* a, const auto* b) {
    const auto key = [](const SourceLocation& l) {
      return std::pair<int, int>(l.line > 0 ? l.line : INT_MAX, l.column);
    };
    return key(a->second.location) < key(b->second.location);
  });

  const std::string key_prefix =
      (choice.key_path.empty() ? std::string() : choice.key_path + ".") + "params.";
  std::vector<std::string> problems;
  for (const auto* entry : raws) {
    const std::string& name = entry->first;
    const RawParam& raw = entry->second;
    const std::string prefix = where(raw.location) + ": " + key_prefix + name + ": ";
    const auto found = std::find(declared.begin(), declared.end(), name);
    if (found == declared.end()) {
      problems.push_back(prefix + "unknown parameter of plugin '" + plugin + "'" +
                         did_you_mean(name, declared) +
                         (declared.empty() ? "; the plugin declares no parameters"
                                           : "; declared parameters: " + join_comma(declared)));
      continue;
    }
    const size_t i = static_cast<size_t>(found - declared.begin());
    const haptex_param_decl& d = descriptor.params[i];
    const std::string expected = "; expected " + allowed_text(d);
    if (!raw.is_scalar) {
      problems.push_back(prefix + "must be a single value, not a list or mapping" + expected);
      continue;
    }
    const std::string quoted = "'" + raw.value + "'";
    double number = 0.0;
    switch (d.type) {
      case HAPTEX_PARAM_NUMBER: {
        const std::optional<double> v = parse_double(raw.value);
        if (!v) {
          problems.push_back(prefix + quoted + " is not a number" + expected);
          continue;
        }
        if (!std::isfinite(*v)) {
          problems.push_back(prefix + quoted + " is not a finite number" + expected);
          continue;
        }
        number = *v;
        break;
      }
      case HAPTEX_PARAM_INTEGER: {
        const std::optional<long long> v = parse_integer(raw.value);
        if (!v) {
          problems.push_back(prefix + quoted + " is not an integer" + expected);
          continue;
        }
        number = static_cast<double>(*v);
        break;
      }
      case HAPTEX_PARAM_BOOL: {
        const std::optional<bool> v = parse_bool(raw.value);
        if (!v) {
          problems.push_back(prefix + quoted + " is not a boolean" + expected);
          continue;
        }
        number = *v ? 1.0 : 0.0;
        break;
      }
      case HAPTEX_PARAM_STRING:
        out.strings_[i] = raw.value;
        continue;
      default:
        problems.push_back(prefix + "the plugin declares this parameter with unknown type " +
                           std::to_string(d.type));
        continue;
    }
    if (d.type != HAPTEX_PARAM_BOOL && (number < d.min_value || number > d.max_value)) {
      problems.push_back(prefix + raw.value + " is out of range" + expected);
      continue;
    }
    out.values_[i].number = number;
  }
  if (!problems.empty()) throw ConfigError(problems);
  out.link_values();
  return out;
}

std::vector<std::pair<std::string, std::string>> ResolvedParams::as_text() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (size_t i = 0; i < values_.size(); ++i) {
    std::string text;
    switch (types_[i]) {
      case HAPTEX_PARAM_INTEGER: text = std::to_string(std::llround(values_[i].number)); break;
      case HAPTEX_PARAM_BOOL: text = values_[i].number != 0.0 ? "true" : "false"; break;
      case HAPTEX_PARAM_STRING: text = strings_[i]; break;
      default: text = format_number(values_[i].number); break;
    }
    out.emplace_back(names_[i], text);
  }
  return out;
}

}  // namespace haptex
