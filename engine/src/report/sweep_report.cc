// sweep.html of one sweep directory: plan.json gives the axes and metrics, summary.csv the rows.
#include "report/csv.h"
#include "report/html.h"
#include "report/report.h"

#include "core/errors.h"
#include "sweep/plan.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

namespace haptex::report {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// A key chooses a plugin when its last component is `plugin` (controller.plugin,
// exploration.planner.plugin, ...).
bool is_plugin_key(const std::string& key) {
  const size_t dot = key.rfind('.');
  return (dot == std::string::npos ? key : key.substr(dot + 1)) == "plugin";
}

std::string value_label(const std::vector<std::string>& tuple) {
  bool same = true;
  for (const std::string& v : tuple) same = same && v == tuple.front();
  if (same && !tuple.empty()) return tuple.front();
  std::string out;
  for (size_t i = 0; i < tuple.size(); ++i) out += (i ? " | " : "") + tuple[i];
  return out;
}

// "a + b" for a zipped axis; keys sharing a prefix are shortened: object.friction_static + _kinetic
std::string axis_label(const std::vector<std::string>& keys) {
  std::string out;
  for (size_t i = 0; i < keys.size(); ++i) out += (i ? " + " : "") + keys[i];
  return out;
}

int resolve_axis(const std::string& wanted, const sweep::Plan& plan, const char* option) {
  const auto& axes = plan.spec.axes;
  double index = 0;
  if (parse_double(wanted, index) && index >= 0 && index < static_cast<double>(axes.size()) &&
      index == static_cast<int>(index))
    return static_cast<int>(index);
  for (size_t a = 0; a < axes.size(); ++a)
    for (const std::string& k : axes[a].keys)
      if (k == wanted) return static_cast<int>(a);
  std::string allowed;
  for (size_t a = 0; a < axes.size(); ++a) allowed += (a ? ", " : "") + std::to_string(a) + " (" + axis_label(axes[a].keys) + ")";
  throw UsageError(std::string(option) + " " + wanted + ": no such axis; allowed " + allowed);
}

std::string body_html(const sweep::Plan& plan, size_t rows, size_t ok, const std::string& dir) {
  std::ostringstream h;
  h << "<header class=\"page\"><div class=\"title\"><h1>" << html_escape(plan.spec.name) << "</h1>"
    << "<span class=\"badge " << (ok == rows ? "status-completed" : "status-failed") << "\">" << ok << " of " << rows
    << " points ok</span></div>";
  if (!plan.spec.description.empty()) h << "<p class=\"desc\">" << html_escape(plan.spec.description) << "</p>";
  h << "<p class=\"meta\">sweep directory <code>" << html_escape(fs::path(dir).filename().string())
    << "</code> · experiment <code>" << html_escape(fs::path(plan.spec.experiment_path).filename().string())
    << "</code> · base seed " << plan.spec.base_seed << " · " << plan.spec.repeats << " repeat"
    << (plan.spec.repeats == 1 ? "" : "s") << " per grid point</p>";
  h << "<ul class=\"axes\">";
  for (const sweep::Axis& a : plan.spec.axes) {
    h << "<li><code>" << html_escape(axis_label(a.keys)) << "</code>: ";
    for (size_t v = 0; v < a.values.size(); ++v) h << (v ? " · " : "") << html_escape(value_label(a.values[v]));
    h << "</li>";
  }
  h << "</ul></header>\n<nav><a href=\"#sec-heatmap\">Heatmap</a><a href=\"#sec-compare\">Comparison</a>"
       "<a href=\"#sec-table\">Summary table</a></nav>\n<main>\n";
  h << "<section id=\"sec-heatmap\"><h2>Metric over two axes</h2><div id=\"heatmap-controls\" class=\"controls\"></div>"
       "<div id=\"heatmap\"></div></section>\n";
  h << "<section id=\"sec-compare\"><h2>Side by side</h2><div id=\"compare\"></div></section>\n";
  h << "<section id=\"sec-table\"><h2>Summary table</h2><p class=\"caption\">summary.csv; click a column header to "
       "sort. Points with a report link to it.</p><div id=\"table\"></div></section>\n";
  h << "</main>\n<div id=\"selftest\" hidden></div>\n<footer>haptex sweep report · self-contained: no network, data embedded</footer>\n";
  return h.str();
}

}  // namespace

ReportResult write_sweep_report(const std::string& sweep_dir, const SweepReportOptions& options) {
  std::error_code ec;
  if (!fs::is_directory(sweep_dir, ec)) throw InputError(sweep_dir + ": no such sweep directory");
  const std::string plan_path = sweep_dir + "/plan.json";
  const sweep::Plan plan = sweep::parse_plan_json(read_text_file(plan_path), plan_path);
  const std::string csv_path = sweep_dir + "/summary.csv";
  if (!fs::exists(csv_path, ec))
    throw InputError(csv_path + ": missing; run `haptex sweep merge " + sweep_dir + "` first");
  const std::vector<std::vector<std::string>> cells = parse_csv_text(read_text_file(csv_path));
  if (cells.empty()) throw InputError(csv_path + ": empty");
  const std::vector<std::string>& header = cells[0];
  std::map<std::string, size_t> col;
  for (size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  for (const char* need : {"id", "status"})
    if (!col.count(need)) throw InputError(csv_path + ": no column '" + need + "'");

  // wall times (not in summary.csv, which must stay the same bytes on every run)
  std::map<std::string, double> wall_s;
  if (fs::exists(sweep_dir + "/timing.csv", ec)) {
    const auto timing = parse_csv_text(read_text_file(sweep_dir + "/timing.csv"));
    for (size_t r = 1; r < timing.size(); ++r) {
      double v = 0;
      if (timing[r].size() >= 2 && parse_double(timing[r][1], v)) wall_s[timing[r][0]] = v;
    }
  }

  json data;
  data["format"] = "haptex-report-sweep/1";
  data["name"] = plan.spec.name;
  json axes = json::array();
  std::vector<size_t> offsets;
  size_t offset = 0;
  std::vector<int> numeric_axes;
  for (size_t a = 0; a < plan.spec.axes.size(); ++a) {
    const sweep::Axis& ax = plan.spec.axes[a];
    offsets.push_back(offset);
    offset += ax.keys.size();
    json labels = json::array(), numbers = json::array();
    bool numeric = !ax.values.empty();
    for (const auto& tuple : ax.values) {
      labels.push_back(value_label(tuple));
      double v = 0;
      if (!tuple.empty() && parse_double(tuple.front(), v)) {
        numbers.push_back(v);
      } else {
        numeric = false;
        numbers.push_back(nullptr);
      }
    }
    bool plugin = false;
    for (const std::string& k : ax.keys) plugin = plugin || is_plugin_key(k);
    if (numeric) numeric_axes.push_back(static_cast<int>(a));
    axes.push_back({{"keys", ax.keys}, {"label", axis_label(ax.keys)}, {"values", std::move(labels)},
                    {"numbers", std::move(numbers)}, {"numeric", numeric}, {"plugin", plugin}});
  }
  data["axes"] = std::move(axes);

  // metric columns: the plan's, as they appear in summary.csv
  json metrics = json::array();
  for (const std::string& m : plan.spec.metrics)
    if (col.count(m)) metrics.push_back(m);
  if (!wall_s.empty()) metrics.push_back("wall_time_s (timing.csv)");
  data["metrics"] = metrics;
  data["columns"] = header;

  json rows = json::array();
  size_t ok = 0;
  for (size_t r = 1; r < cells.size(); ++r) {
    const std::vector<std::string>& row = cells[r];
    if (row.size() != header.size()) {
      if (row.size() == 1 && row[0].empty()) continue;
      throw InputError(csv_path + ":" + std::to_string(r + 1) + ": " + std::to_string(row.size()) +
                       " cells, the header has " + std::to_string(header.size()));
    }
    const std::string& id_text = row[col["id"]];
    double id_d = -1;
    if (!parse_double(id_text, id_d) || !(id_d >= 0 && id_d < 1e15) || id_d != std::floor(id_d)) throw InputError(csv_path + ":" + std::to_string(r + 1) + ": id '" + id_text + "' is not a point id");
    const size_t id = static_cast<size_t>(id_d);
    json axis_index = json::array();
    for (size_t a = 0; a < plan.spec.axes.size(); ++a) {
      const sweep::Axis& ax = plan.spec.axes[a];
      int found = -1;
      if (id < plan.points.size()) {
        const std::vector<std::string>& values = plan.points[id].values;
        for (size_t v = 0; v < ax.values.size() && found < 0; ++v) {
          bool match = offsets[a] + ax.keys.size() <= values.size();
          for (size_t k = 0; match && k < ax.keys.size(); ++k) match = values[offsets[a] + k] == ax.values[v][k];
          if (match) found = static_cast<int>(v);
        }
      }
      axis_index.push_back(found);
    }
    json values = json::object();
    for (const auto& m : metrics) {
      const std::string name = m.get<std::string>();
      if (name == "wall_time_s (timing.csv)") {
        const auto it = wall_s.find(id_text);
        values[name] = it == wall_s.end() ? json(nullptr) : json(round_significant(it->second, 4));
        continue;
      }
      const std::string& cell = row[col[name]];
      double v = 0;
      if (cell.empty()) {
        values[name] = nullptr;
      } else if (cell == "true" || cell == "false") {
        values[name] = cell == "true" ? 1.0 : 0.0;
      } else if (parse_double(cell, v)) {
        values[name] = std::isfinite(v) ? json(v) : json(cell);
      } else {
        values[name] = cell;
      }
    }
    const std::string status = row[col["status"]];
    if (status == "completed" || status == "terminated") ++ok;
    const std::string rel = col.count("path") ? row[col["path"]] : "points/" + id_text;
    rows.push_back({{"id", id}, {"axis", std::move(axis_index)}, {"cells", row}, {"status", status},
                    {"values", std::move(values)}, {"path", rel},
                    {"report", fs::exists(fs::path(sweep_dir) / rel / "report.html", ec)}});
  }
  data["rows"] = rows;

  // first view: the options, else the first two numeric axes (then any) and the first metric
  int x = -1, y = -1;
  if (!options.x_axis.empty()) x = resolve_axis(options.x_axis, plan, "--x");
  if (!options.y_axis.empty()) y = resolve_axis(options.y_axis, plan, "--y");
  std::vector<int> order = numeric_axes;
  for (int a = 0; a < static_cast<int>(plan.spec.axes.size()); ++a)
    if (std::find(order.begin(), order.end(), a) == order.end()) order.push_back(a);
  for (int a : order) {
    if (x < 0 && a != y) x = a;
    else if (y < 0 && a != x) y = a;
  }
  std::string metric = options.metric;
  if (!metric.empty()) {
    bool known = metric == "ok" || metric == "completed";
    for (const auto& m : metrics) known = known || m == metric;
    if (!known) {
      std::string allowed = "ok, completed";
      for (const auto& m : metrics) allowed += ", " + m.get<std::string>();
      throw UsageError("--metric " + metric + ": not a metric of this sweep; allowed " + allowed);
    }
  } else {
    metric = metrics.empty() ? "ok" : metrics[0].get<std::string>();
  }
  data["defaults"] = {{"metric", metric}, {"x", x}, {"y", y}};

  ReportResult result;
  result.path = options.out_path.empty() ? sweep_dir + "/sweep.html" : options.out_path;
  const std::string page = html_page("haptex sweep: " + plan.spec.name, body_html(plan, rows.size(), ok, sweep_dir),
                                     data.dump(-1, ' ', false, json::error_handler_t::replace), sweep_report_script());
  write_text_file(result.path, page);
  result.bytes = page.size();
  return result;
}

}  // namespace haptex::report
