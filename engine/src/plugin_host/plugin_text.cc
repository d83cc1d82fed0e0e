#include "plugin_host/plugin_text.h"

#include <charconv>
#include <cmath>
#include <cstring>

namespace haptex::plugin_host_detail {

std::string where(const SourceLocation& location) {
  if (location.line > 0) {
    std::string out = location.file + ":" + std::to_string(location.line);
    if (location.column > 0) out += ":" + std::to_string(location.column);
    return out;
  }
  if (!location.file.empty()) return location.file;
  return "(default)";
}

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[64];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  return std::string(text, result.ptr);
}

std::string allowed_text(const haptex_param_decl& decl) {
  const std::string unit = decl.unit ? decl.unit : "";
  const auto numeric = [&](const char* what) {
    const bool has_lo = std::isfinite(decl.min_value);
    const bool has_hi = std::isfinite(decl.max_value);
    std::string out = what;
    if (has_lo && has_hi)
      out += " in [" + format_number(decl.min_value) + ", " + format_number(decl.max_value) + "]";
    else if (has_lo)
      out += " >= " + format_number(decl.min_value);
    else if (has_hi)
      out += " <= " + format_number(decl.max_value);
    if (!unit.empty()) out += (has_lo || has_hi) ? " " + unit : " (in " + unit + ")";
    return out;
  };
  switch (decl.type) {
    case HAPTEX_PARAM_NUMBER: return numeric("a number");
    case HAPTEX_PARAM_INTEGER: return numeric("an integer");
    case HAPTEX_PARAM_BOOL: return "true or false";
    case HAPTEX_PARAM_STRING: return "any text";
    default: return "nothing (the parameter has an unknown type)";
  }
}

std::string join_comma(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

std::string join_and(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += (i + 1 == items.size()) ? " and " : ", ";
    out += items[i];
  }
  return out;
}

bool is_identifier(std::string_view name) {
  if (name.empty()) return false;
  const auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!alpha(name[0])) return false;
  for (char c : name)
    if (!alpha(c) && !(c >= '0' && c <= '9')) return false;
  return true;
}

std::string error_text(const haptex_error& error) {
  const size_t n = strnlen(error.message, sizeof(error.message));
  return n ? std::string(error.message, n) : std::string("(the plugin gave no message)");
}

}  // namespace haptex::plugin_host_detail
