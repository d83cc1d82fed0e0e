#include "report/html.h"

#include "core/errors.h"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace haptex::report {

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string json_for_script(std::string_view json_text) {
  std::string out;
  out.reserve(json_text.size() + 64);
  // the text between '<'s in whole pieces (a reports' JSON is megabytes; one append per character
  // was a twentieth of the report's time)
  for (size_t from = 0; from < json_text.size();) {
    const size_t lt = json_text.find('<', from);
    out.append(json_text.substr(from, lt == std::string_view::npos ? std::string_view::npos : lt - from));
    if (lt == std::string_view::npos) break;
    out += "\\u003c";
    from = lt + 1;
  }
  return out;
}

double round_significant(double value, int digits) {
  if (!std::isfinite(value) || value == 0.0) return value;
  // the decimal of `digits` significant digits nearest the value, read back: std::to_chars in
  // general format is "%.*g" and std::from_chars is strtod, both correctly rounded, so the same
  // bits as snprintf + strtod at a fraction of the cost (no locale, no format parsing). A value
  // whose rounding overflows (1.7e308 to one digit) keeps its value, where strtod gave infinity.
  char text[40];
  const std::to_chars_result written =
      std::to_chars(text, text + sizeof(text), value, std::chars_format::general, std::clamp(digits, 1, 17));
  double rounded = value;
  std::from_chars(text, written.ptr, rounded);
  return rounded;
}

SeriesPoints downsample_min_max(const std::vector<double>& t, const std::vector<double>& y,
                                size_t buckets) {
  SeriesPoints out;
  const size_t n = std::min(t.size(), y.size());
  if (buckets == 0 || n <= 2 * buckets + 2) {
    out.t.assign(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(n));
    out.y.assign(y.begin(), y.begin() + static_cast<std::ptrdiff_t>(n));
    return out;
  }
  const double t0 = t.front(), t1 = t.back();
  const double width = (t1 - t0) / static_cast<double>(buckets);
  auto push = [&](size_t i) {
    if (!out.t.empty() && out.t.back() == t[i] && (out.y.back() == y[i] || (std::isnan(out.y.back()) && std::isnan(y[i]))))
      return;
    out.t.push_back(t[i]);
    out.y.push_back(y[i]);
  };
  push(0);
  size_t i = 1;
  const size_t last = n - 1;
  for (size_t b = 0; b < buckets && i < last; ++b) {
    const double end = b + 1 == buckets ? t1 : t0 + width * static_cast<double>(b + 1);
    size_t lo = last, hi = last, first_nan = last;
    for (; i < last && (t[i] < end || b + 1 == buckets); ++i) {
      if (std::isnan(y[i])) {
        if (first_nan == last) first_nan = i;
        continue;
      }
      if (lo == last || y[i] < y[lo]) lo = i;
      if (hi == last || y[i] > y[hi]) hi = i;
    }
    if (lo == last) {
      if (first_nan != last) push(first_nan);  // only gaps in this bucket: keep the break
      continue;
    }
    if (first_nan != last && first_nan < std::min(lo, hi)) push(first_nan);
    push(std::min(lo, hi));
    if (hi != lo) push(std::max(lo, hi));
    if (first_nan != last && first_nan > std::max(lo, hi)) push(first_nan);
  }
  push(last);
  return out;
}

std::vector<size_t> evenly_spaced_rows(const std::vector<double>& t, size_t count) {
  std::vector<size_t> rows;
  if (t.empty() || count == 0) return rows;
  if (t.size() <= count) {
    for (size_t i = 0; i < t.size(); ++i) rows.push_back(i);
    return rows;
  }
  const double t0 = t.front(), t1 = t.back();
  size_t i = 0;
  for (size_t k = 0; k < count; ++k) {
    const double target = count == 1 ? t0 : t0 + (t1 - t0) * static_cast<double>(k) / static_cast<double>(count - 1);
    while (i + 1 < t.size() && t[i] < target) ++i;
    if (k + 1 == count) i = t.size() - 1;
    if (rows.empty() || rows.back() != i) rows.push_back(i);
  }
  return rows;
}

namespace {

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double s = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return std::hypot(p.x - (a.x + s * dx), p.y - (a.y + s * dy));
}

// Marks the vertices of points[first..last] (inclusive, indices modulo n) to keep.
void douglas_peucker(const std::vector<Vec2>& points, size_t first, size_t last, double tolerance,
                     std::vector<char>& keep) {
  const size_t n = points.size();
  std::vector<std::pair<size_t, size_t>> stack{{first, last}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    if (b <= a + 1) continue;
    double worst = -1.0;
    size_t at = a;
    for (size_t k = a + 1; k < b; ++k) {
      const double d = distance_to_segment(points[k % n], points[a % n], points[b % n]);
      if (d > worst) {
        worst = d;
        at = k;
      }
    }
    if (worst > tolerance) {
      keep[at % n] = 1;
      stack.push_back({a, at});
      stack.push_back({at, b});
    }
  }
}

}  // namespace

std::vector<Vec2> simplify_closed_polygon(const std::vector<Vec2>& points, double tolerance_m) {
  const size_t n = points.size();
  if (n <= 4) return points;
  // split the loop at vertex 0 and at the vertex farthest from it: both are kept
  size_t far = 0;
  double best = -1.0;
  for (size_t i = 1; i < n; ++i) {
    const double d = std::hypot(points[i].x - points[0].x, points[i].y - points[0].y);
    if (d > best) {
      best = d;
      far = i;
    }
  }
  std::vector<char> keep(n, 0);
  keep[0] = keep[far] = 1;
  douglas_peucker(points, 0, far, tolerance_m, keep);
  douglas_peucker(points, far, n, tolerance_m, keep);
  std::vector<Vec2> out;
  for (size_t i = 0; i < n; ++i)
    if (keep[i]) out.push_back(points[i]);
  return out;
}

void write_text_file(const std::string& path, std::string_view text) {
  const std::string temp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot write the report (cannot create " + temp + ")");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) {
      std::remove(temp.c_str());
      throw InputError(path + ": cannot write the report (disk full?)");
    }
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    throw InputError(path + ": cannot write the report (rename failed)");
  }
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": missing or unreadable");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read error");
  return s.str();
}

}  // namespace haptex::report
