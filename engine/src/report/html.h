// Building blocks of the self-contained HTML reports: escaping, embedding data as JSON inside a
// <script> element, rounding numbers to keep files small, and downsampling long time series and
// contours. Pure functions; no I/O except write_text_file.
#pragma once

#include "core/scene.h"

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace haptex::report {

// Text for HTML element content and attribute values: & < > " ' escaped.
std::string html_escape(std::string_view text);

// JSON text made safe to place between <script type="application/json"> and </script>: every
// '<' becomes \u003c (only possible inside JSON strings), so no "</script>" or "<!--" can end or
// change the element. The result is still valid JSON that parses to the same value.
std::string json_for_script(std::string_view json_text);

// `value` rounded to `digits` significant decimal digits (NaN and infinities unchanged), so the
// JSON writer's shortest round-trip form is short ("0.12346" rather than "0.12345678901234568").
double round_significant(double value, int digits);

// A time series reduced to at most about 2 * buckets + 2 points that keeps what a plot shows:
// the time range is cut into `buckets` equal intervals and each keeps its minimum and its maximum
// sample (in time order), plus the first and last samples. NaN samples are gaps: a bucket with
// only NaN values keeps one NaN point so the plotted line breaks there. Series with at most
// 2 * buckets + 2 samples are returned unchanged. @pre t is non-decreasing, t.size() == y.size().
struct SeriesPoints {
  std::vector<double> t;
  std::vector<double> y;
};
SeriesPoints downsample_min_max(const std::vector<double>& t, const std::vector<double>& y,
                                size_t buckets);

// Indices of at most `count` rows spread evenly in time over t (always the first and the last),
// each the first row at or after its target time; no index twice. @pre t non-decreasing.
std::vector<size_t> evenly_spaced_rows(const std::vector<double>& t, size_t count);

// Douglas–Peucker simplification of a closed polygon: keeps a vertex unless every dropped vertex
// lies within `tolerance_m` of the chord that replaces it. Corners and narrow ridges survive; a
// circle of radius R keeps about pi / sqrt(2 tolerance / R) vertices.
std::vector<Vec2> simplify_closed_polygon(const std::vector<Vec2>& points, double tolerance_m);

// Writes through a temporary file and rename. @throws InputError naming the path.
void write_text_file(const std::string& path, std::string_view text);
// Reads a whole file. @throws InputError naming the path when it is missing or unreadable.
std::string read_text_file(const std::string& path);

}  // namespace haptex::report
