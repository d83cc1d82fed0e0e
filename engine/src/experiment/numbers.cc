#include "experiment/numbers.h"

#include "core/scene.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace haptex::experiment_detail {

namespace {

// Drops one leading '+', which YAML allows and from_chars does not; a sign after it is an error.
bool strip_plus(std::string_view& text) {
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
    if (!text.empty() && (text.front() == '+' || text.front() == '-')) return false;
  }
  return !text.empty();
}

}  // namespace

bool parse_double(std::string_view text, double& out) {
  if (!strip_plus(text)) return false;
  // from_chars also reads "inf", "nan" and "infinity"; only digits, '.', signs and exponents
  // are numbers here.
  for (const char c : text) {
    const bool ok = (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E';
    if (!ok) return false;
  }
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value, std::chars_format::general);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return false;
  out = value;
  return true;
}

bool parse_int(std::string_view text, int& out) {
  if (!strip_plus(text)) return false;
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value, 10);
  if (ec != std::errc() || ptr != end) return false;
  out = value;
  return true;
}

bool parse_uint64(std::string_view text, uint64_t& out) {
  if (!strip_plus(text) || text.front() == '-') return false;
  uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value, 10);
  if (ec != std::errc() || ptr != end) return false;
  out = value;
  return true;
}

bool parse_bool(std::string_view text, bool& out) {
  if (text == "true" || text == "True" || text == "TRUE") {
    out = true;
    return true;
  }
  if (text == "false" || text == "False" || text == "FALSE") {
    out = false;
    return true;
  }
  return false;
}

std::string format_double(double value) {
  // plain decimals for the magnitudes a config holds (0.0005, not 5e-04), exponents otherwise
  const double magnitude = std::fabs(value);
  const bool plain = magnitude == 0.0 || (magnitude >= 1e-5 && magnitude < 1e16);
  char buffer[400];  // fixed notation of any value below 1e16 with 17 significant digits fits
  const auto [ptr, ec] =
      plain ? std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::fixed)
            : std::to_chars(buffer, buffer + sizeof(buffer), value);
  if (ec != std::errc()) return "nan";  // cannot happen with this buffer
  return std::string(buffer, ptr);
}

double degrees_for(double rad) {
  const double centre = rad_to_deg(rad);
  if (!std::isfinite(centre)) return centre;
  double best = centre;
  std::string best_text;
  bool found = false;
  // rad_to_deg and deg_to_rad each round twice, so the double that maps back to `rad` (if any)
  // lies within a few units in the last place of `centre`; 64 on each side is ample.
  double below = centre;
  double above = centre;
  for (int step = 0; step <= 64; ++step) {
    for (const double candidate : {below, above}) {
      if (deg_to_rad(candidate) != rad) continue;
      const std::string text = format_double(candidate);
      if (!found || text.size() < best_text.size()) {
        best = candidate;
        best_text = text;
        found = true;
      }
    }
    below = std::nextafter(below, -std::numeric_limits<double>::infinity());
    above = std::nextafter(above, std::numeric_limits<double>::infinity());
  }
  return best;
}

}  // namespace haptex::experiment_detail
