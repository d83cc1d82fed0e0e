#include "sweep/merge.h"

#include "core/errors.h"
#include "sweep/layout.h"
#include "sweep/plan.h"
#include "sweep/text.h"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace haptex::sweep {

int MergeReport::exit_code() const { return written ? kExitOk : kExitRunsFailed; }

namespace {

std::string metric_cell(const nlohmann::json& summary, const std::string& path) {
  const nlohmann::json* node = &summary;
  size_t start = 0;
  while (start <= path.size()) {
    const size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!node->is_object() || !node->contains(part)) return "";
    node = &(*node)[part];
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  switch (node->type()) {
    case nlohmann::json::value_t::number_integer: return std::to_string(node->get<int64_t>());
    case nlohmann::json::value_t::number_unsigned: return std::to_string(node->get<uint64_t>());
    case nlohmann::json::value_t::number_float: return format_number(node->get<double>());
    case nlohmann::json::value_t::boolean: return node->get<bool>() ? "true" : "false";
    case nlohmann::json::value_t::string: return node->get<std::string>();
    case nlohmann::json::value_t::null: return "";
    default: return node->dump();
  }
}

}  // namespace

std::string summary_csv_text(const Plan& plan, const std::vector<PointRecord>& records,
                             const std::vector<std::string>& summaries) {
  const SweepDir relative;
  std::string out = "id";
  for (const std::string& c : plan.columns) out += "," + csv_cell(c);
  out += ",repeat,seed,status,termination_reason";
  for (const std::string& m : plan.spec.metrics) out += "," + csv_cell(m);
  out += ",path\n";
  for (size_t i = 0; i < plan.points.size(); ++i) {
    const Point& p = plan.points[i];
    const PointRecord& r = records[i];
    nlohmann::json summary;
    if (!summaries[i].empty()) {
      try {
        summary = nlohmann::json::parse(summaries[i]);
      } catch (const nlohmann::json::exception&) {
        summary = nullptr;
      }
    }
    out += std::to_string(p.id);
    for (const std::string& v : p.values) out += "," + csv_cell(v);
    out += "," + std::to_string(p.repeat) + "," + std::to_string(p.seed) + "," + csv_cell(r.status) + "," +
           csv_cell(one_line(r.termination_reason));
    for (const std::string& m : plan.spec.metrics) out += "," + csv_cell(metric_cell(summary, m));
    out += "," + csv_cell(relative.relative_point_dir(p.id)) + "\n";
  }
  return out;
}

MergeReport merge_sweep(const std::string& dir_path) {
  SweepDir dir{dir_path};
  const Plan plan = parse_plan_json(read_text_file(dir.plan_file()), dir.plan_file());
  MergeReport report;
  report.points = plan.points.size();

  const PointsListing listing = list_points(dir);
  for (const auto& [id, paths] : listing.temporaries) report.unfinished_temporaries += paths.size();
  for (const std::string& s : listing.strangers) report.warnings.push_back("points/" + s + ": not a point folder (ignored)");
  for (uint64_t id : listing.finished)
    if (id >= plan.points.size())
      report.problems.push_back("points/" + std::to_string(id) + ": not in the plan (" +
                                std::to_string(plan.points.size()) + " points)");

  std::vector<PointRecord> records(plan.points.size());
  std::vector<std::string> summaries(plan.points.size());
  for (const Point& p : plan.points) {
    if (!point_done(dir, p.id)) {
      report.missing.push_back(p.id);
      continue;
    }
    const std::string where = dir.relative_point_dir(p.id);
    try {
      PointRecord r = parse_point_record(read_text_file(dir.point_record(p.id)), where + "/point.json");
      if (r.id != p.id || r.seed != p.seed || r.overrides != p.overrides) {
        report.problems.push_back(where + ": holds point " + std::to_string(r.id) + " (seed " + std::to_string(r.seed) +
                                  ") where the plan has point " + std::to_string(p.id) + " (seed " +
                                  std::to_string(p.seed) + ")");
        continue;
      }
      (r.ok() ? report.ok : report.failed) += 1;
      records[p.id] = std::move(r);
    } catch (const HaptexError& e) {
      report.problems.push_back(e.what());
      continue;
    }
    const std::string summary_path = dir.point_dir(p.id) + "/summary.json";
    std::error_code ec;
    if (std::filesystem::is_regular_file(summary_path, ec)) summaries[p.id] = read_text_file(summary_path);
  }
  if (!report.missing.empty() || !report.problems.empty()) return report;

  write_text_atomically(dir.summary_csv(), summary_csv_text(plan, records, summaries));
  std::string timing = "id,wall_time_s,host\n";
  for (const PointRecord& r : records)
    timing += std::to_string(r.id) + "," + format_number(r.wall_time_s) + "," + csv_cell(r.host) + "\n";
  write_text_atomically(dir.timing_csv(), timing);
  report.written = true;
  return report;
}

}  // namespace haptex::sweep
