// Number text for the experiment module: strict parsing of YAML scalars and round-trippable
// formatting (private to the module).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace haptex::experiment_detail {

// A finite decimal number: [+-]digits[.digits][e[+-]digits] (also ".5" and "5."). Rejects
// .inf/.nan, hex, underscores and trailing text. Correctly rounded (from_chars).
bool parse_double(std::string_view text, double& out);
// A decimal integer in int range, optional sign.
bool parse_int(std::string_view text, int& out);
// A decimal unsigned 64-bit integer, optional '+'.
bool parse_uint64(std::string_view text, uint64_t& out);
// true/True/TRUE/false/False/FALSE (not yes/no/on/off).
bool parse_bool(std::string_view text, bool& out);

// The shortest text that reads back as exactly `value`: plain decimals from 1e-5 to 1e16
// ("0.001", "0.0005", "-9.81", "1000"), an exponent otherwise ("1e-07").
std::string format_double(double value);

// The degree value to write for an angle stored in radians: one whose deg_to_rad() gives back
// exactly `rad` (the shortest such text among the doubles next to rad_to_deg(rad)), so that a
// resolved config reloads bit for bit. Falls back to rad_to_deg(rad) when no such double exists
// (possible only for radian values that did not come from degrees).
double degrees_for(double rad);

}  // namespace haptex::experiment_detail
