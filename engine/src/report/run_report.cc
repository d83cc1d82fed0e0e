// report.html of one run directory: reads the run's files, derives what the page draws (finger
// link positions by forward kinematics, the true contour at the object's pose, contact points,
// downsampled series) and embeds it as JSON next to the page script.
#include "report/csv.h"
#include "report/html.h"
#include "report/report.h"

#include "core/errors.h"
#include "core/npy.h"
#include "experiment/experiment.h"
#include "objects/objects.h"

#include <haptex/finger_kinematics.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <cstring>
#include <sstream>

namespace haptex::report {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

constexpr const char* kFingerNames[2] = {"left", "right"};
constexpr double kContactForce_N = 0.005;   // below this a tip or the palm counts as not touching
constexpr double kContactSearch_m = 0.004;  // a contact point farther than this from the pad is dropped
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- number formatting: short JSON numbers --------------------------------------------------

json num(double v, int digits = 5) {
  if (!std::isfinite(v)) return nullptr;
  return round_significant(v, digits);
}
// Fixed absolute resolution of 1 / per_unit (per_unit 1e6: 1 µm for positions, 1 µs for times).
json fixed(double v, double per_unit) {
  if (!std::isfinite(v)) return nullptr;
  return std::round(v * per_unit) / per_unit;
}
json pos(double v) { return fixed(v, 1e6); }

// ---- the run's inputs ----------------------------------------------------------------------

struct Phase {
  int index = 0;
  std::string name;  // phase1 | phase2 | phase3 (or "trial" for a run without phases)
  double start_s = 0.0;
  double end_s = kNaN;
  std::string end_event, reason;
  bool bypass = false;
  json start_info = json::object(), end_info = json::object();
};

struct Inputs {
  std::string dir;
  json summary = json::object();
  std::vector<json> events;
  std::optional<ExperimentConfig> config;
  std::string config_text;
  NumericTable ts;
  std::optional<TrueContour> truth;
  std::vector<Vec2> contact_contour_O;  // the true contour resampled every ~0.5 mm
  std::vector<Phase> phases;
  std::vector<std::string> warnings;
};

json parse_json_file(const std::string& path) {
  const std::string text = read_text_file(path);
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
}

std::vector<json> read_events(const std::string& path, std::vector<std::string>& warnings) {
  std::vector<json> events;
  std::string text;
  try {
    text = read_text_file(path);
  } catch (const InputError&) {
    warnings.push_back("events.jsonl: missing; no phases or contact events shown");
    return events;
  }
  std::istringstream in(text);
  std::string line;
  int line_no = 0, bad = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    try {
      json e = json::parse(line);
      if (e.is_object()) events.push_back(std::move(e));
    } catch (const json::parse_error&) {
      if (bad++ == 0) warnings.push_back("events.jsonl:" + std::to_string(line_no) + ": not JSON; such lines skipped");
    }
  }
  return events;
}

double number_or(const json& j, const char* key, double fallback) {
  if (!j.is_object()) return fallback;
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : fallback;
}
std::string string_or(const json& j, const char* key, const std::string& fallback = "") {
  if (!j.is_object()) return fallback;
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : fallback;
}

// Phases from events.jsonl (phase_start / phase_transition), else from summary.json's "phases".
std::vector<Phase> collect_phases(const std::vector<json>& events, const json& summary, double end_time_s) {
  std::vector<Phase> phases;
  for (const json& e : events) {
    const std::string kind = string_or(e, "event");
    if (kind == "phase_start") {
      if (!phases.empty() && std::isnan(phases.back().end_s)) phases.back().end_s = number_or(e, "t_s", kNaN);
      Phase p;
      p.index = static_cast<int>(phases.size()) + 1;
      p.name = string_or(e, "phase", "phase");
      p.start_s = number_or(e, "t_s", 0.0);
      p.start_info = e;
      phases.push_back(std::move(p));
    } else if (kind == "phase_transition" && !phases.empty() && std::isnan(phases.back().end_s)) {
      Phase& p = phases.back();
      p.end_s = number_or(e, "t_s", kNaN);
      p.end_event = string_or(e, "end_event");
      p.reason = string_or(e, "reason");
      p.bypass = e.value("bypass", false);
      p.end_info = e;
    } else if ((kind == "exploration_terminated" || kind == "trial_end") && !phases.empty() &&
               std::isnan(phases.back().end_s)) {
      Phase& p = phases.back();
      p.end_s = number_or(e, "t_s", kNaN);
      p.end_event = kind;
      p.reason = string_or(e, "reason");
    }
  }
  if (phases.empty() && summary.contains("phases") && summary["phases"].is_array()) {
    for (const json& s : summary["phases"]) {
      Phase p;
      p.index = static_cast<int>(phases.size()) + 1;
      p.name = string_or(s, "phase", "phase");
      p.start_s = number_or(s, "start_s", 0.0);
      p.end_s = p.start_s + number_or(s, "duration_s", kNaN);
      p.end_event = string_or(s, "end_event");
      phases.push_back(std::move(p));
    }
  }
  for (Phase& p : phases)
    if (std::isnan(p.end_s)) p.end_s = end_time_s;
  return phases;
}

bool wanted_column(const std::string& c) {
  static const std::set<std::string> exact = {
      "time_s", "tick", "phase", "object_x_m", "object_y_m", "object_theta_rad", "est_x_m", "est_y_m",
      "est_theta_rad", "model_theta_rad", "hold_margin_deg", "next_margin_deg", "bypass_margin_deg", "palm_normal_force_N"};
  if (exact.count(c)) return true;
  for (const char* f : kFingerNames) {
    const std::string p = std::string(f) + "_";
    if (c.rfind(p, 0) == 0) {
      const std::string rest = c.substr(p.size());
      return rest == "q0_rad" || rest == "q1_rad" || rest == "q2_rad" || rest == "tip_normal_force_N" ||
             rest == "tip_tangential_force_N" || rest == "workspace_margin_deg";
    }
  }
  if (c.rfind("sensor", 0) == 0) {
    for (const char* s : {"_tactile_centroid_u_m", "_tactile_true_contact_u_m", "_force_normal_N", "_stress_rate_Pa_s",
                          "_stress_rate_true_Pa_s", "_skin_accel_m_s2", "_skin_accel_true_m_s2"})
      if (c.size() > std::strlen(s) && c.compare(c.size() - std::strlen(s), std::string::npos, s) == 0) return true;
  }
  return false;
}

Inputs read_inputs(const std::string& dir) {
  Inputs in;
  in.dir = dir;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir + ": no such run directory");
  in.summary = parse_json_file(dir + "/summary.json");
  if (!in.summary.is_object()) throw InputError(dir + "/summary.json: not a JSON object");
  in.ts = read_numeric_csv(dir + "/timeseries.csv", wanted_column);
  if (!in.ts.has("time_s")) throw InputError(dir + "/timeseries.csv: no time_s column");
  if (in.ts.rows == 0) in.warnings.push_back("timeseries.csv: no rows; nothing to plot");
  in.events = read_events(dir + "/events.jsonl", in.warnings);

  const std::string config_path = dir + "/config.resolved.yaml";
  if (fs::exists(config_path, ec)) {
    try {
      in.config_text = read_text_file(config_path);
      in.config = load_experiment(config_path);
    } catch (const HaptexError& e) {
      in.warnings.push_back("config.resolved.yaml: cannot be loaded, so no hand or object is drawn: " +
                            std::string(e.what()).substr(0, 400));
    }
  } else {
    in.warnings.push_back("config.resolved.yaml: missing; no hand or object is drawn");
  }
  if (in.config) {
    try {
      in.truth = true_contour(in.config->scene.object, 1e-4);
      const TrueContour& t = *in.truth;
      const size_t step = std::max<size_t>(1, static_cast<size_t>(std::lround(5e-4 / std::max(t.sample_spacing_m, 1e-9))));
      for (size_t i = 0; i < t.points_O.size(); i += step) in.contact_contour_O.push_back(t.points_O[i]);
    } catch (const std::exception& e) {
      in.warnings.push_back(std::string("object contour: cannot be derived: ") + e.what());
    }
  }
  const std::vector<double>& t = in.ts.at("time_s");
  const double end_s = t.empty() ? number_or(in.summary, "sim_time_s", 0.0) : t.back();
  in.phases = collect_phases(in.events, in.summary, end_s);
  return in;
}

// ---- geometry of one recorded instant -------------------------------------------------------

struct FingerFrame {
  std::array<Vec2, 4> points_W{};  // base, joint 1, joint 2, end of the distal link
  double normal_force_N = kNaN;
  double tangential_force_N = kNaN;
  bool contact = false;
  Vec2 contact_W{}, normal_W{};    // contact point on the object and the pad's outward normal
  Vec2 contact_O{};
};

struct Frame {
  double t_s = 0.0;
  Pose2 X_WO;
  std::optional<Pose2> X_WO_est;
  std::array<FingerFrame, 2> fingers;
  std::optional<Vec2> palm_contact_W;
  double phase = kNaN;
};

Vec2 to_world(const Pose2& X, Vec2 p) {
  const double c = std::cos(X.theta_rad), s = std::sin(X.theta_rad);
  return {X.x_m + c * p.x - s * p.y, X.y_m + s * p.x + c * p.y};
}
Vec2 to_object(const Pose2& X, Vec2 p_W) {
  const double c = std::cos(X.theta_rad), s = std::sin(X.theta_rad);
  const double dx = p_W.x - X.x_m, dy = p_W.y - X.y_m;
  return {c * dx + s * dy, -s * dx + c * dy};
}

class FrameBuilder {
 public:
  explicit FrameBuilder(const Inputs& in) : in_(in), ts_(in.ts) {
    auto col = [&](const std::string& name) -> const std::vector<double>* {
      return ts_.has(name) ? &ts_.at(name) : nullptr;
    };
    t_ = col("time_s");
    ox_ = col("object_x_m"), oy_ = col("object_y_m"), oth_ = col("object_theta_rad");
    ex_ = col("est_x_m"), ey_ = col("est_y_m"), eth_ = col("est_theta_rad");
    palm_ = col("palm_normal_force_N");
    phase_ = col("phase");
    for (int f = 0; f < 2; ++f) {
      const std::string p = kFingerNames[f];
      for (int j = 0; j < 3; ++j) q_[f][j] = col(p + "_q" + std::to_string(j) + "_rad");
      fn_[f] = col(p + "_tip_normal_force_N");
      ft_[f] = col(p + "_tip_tangential_force_N");
    }
    has_hand_ = in.config.has_value();
    for (int f = 0; f < 2; ++f)
      for (int j = 0; j < 3; ++j) has_hand_ = has_hand_ && q_[f][j];
    has_object_ = ox_ && oy_ && oth_;
  }
  bool has_hand() const { return has_hand_; }
  bool has_object() const { return has_object_; }

  Frame at(size_t row) const {
    Frame fr;
    fr.t_s = (*t_)[row];
    if (has_object_) fr.X_WO = {(*ox_)[row], (*oy_)[row], (*oth_)[row]};
    if (ex_ && ey_ && eth_ && std::isfinite((*ex_)[row])) fr.X_WO_est = Pose2{(*ex_)[row], (*ey_)[row], (*eth_)[row]};
    if (phase_) fr.phase = (*phase_)[row];
    if (!has_hand_) return fr;
    const HandConfig& hand = in_.config->scene.hand;
    for (int f = 0; f < 2; ++f) {
      const FingerConfig& fc = f == 0 ? hand.left : hand.right;
      haptex_finger_state s{};
      s.X_WB = {fc.base_W.x_m, fc.base_W.y_m, fc.base_W.theta_rad};
      for (int j = 0; j < 3; ++j) {
        s.link_length_m[j] = fc.link_lengths_m[j];
        s.q_rad[j] = (*q_[f][j])[row];
      }
      const kinematics::FingerPoints_W pts = kinematics::joint_positions_W(s);
      FingerFrame& ff = fr.fingers[f];
      for (int j = 0; j < 3; ++j) ff.points_W[j] = {pts.p_WJ[j].x, pts.p_WJ[j].y};
      ff.points_W[3] = {pts.p_WE.x, pts.p_WE.y};
      if (fn_[f]) ff.normal_force_N = (*fn_[f])[row];
      if (ft_[f]) ff.tangential_force_N = (*ft_[f])[row];
      if (has_object_ && ff.normal_force_N > kContactForce_N) find_tip_contact(fc, fr.X_WO, ff);
    }
    if (has_object_ && palm_ && (*palm_)[row] > kContactForce_N && hand.palm.enabled) {
      // the palm is the line y = top_y_m: the contact is the contour's lowest point
      double best = std::numeric_limits<double>::infinity();
      Vec2 at{};
      for (const Vec2& p : in_.contact_contour_O) {
        const Vec2 w = to_world(fr.X_WO, p);
        if (w.y < best) {
          best = w.y;
          at = w;
        }
      }
      if (std::isfinite(best) && std::abs(best - hand.palm.top_y_m) < kContactSearch_m) fr.palm_contact_W = at;
    }
    return fr;
  }

 private:
  // The contact point is the contour point (at the object's pose) nearest to the pad's surface.
  void find_tip_contact(const FingerConfig& fc, const Pose2& X_WO, FingerFrame& ff) const {
    const Vec2 j2 = ff.points_W[2], e = ff.points_W[3];
    double ux = e.x - j2.x, uy = e.y - j2.y;
    const double len = std::hypot(ux, uy);
    if (!(len > 0.0)) return;
    ux /= len, uy /= len;
    const Vec2 v{-uy, ux};
    const TipConfig& tip = fc.tip;
    const double hw = tip.half_width_m;
    const Vec2 face{e.x + tip.thickness_m * ux, e.y + tip.thickness_m * uy};  // tip surface centre
    double best = std::numeric_limits<double>::infinity();
    Vec2 best_p{}, best_n{ux, uy};
    const double reach2 = (hw + kContactSearch_m) * (hw + kContactSearch_m);  // cheap pre-filter
    const double co = std::cos(X_WO.theta_rad), si = std::sin(X_WO.theta_rad);
    const double R = tip.radius_m;
    const double cos_alpha = R > hw ? std::sqrt(1.0 - (hw / R) * (hw / R)) : 1.0;
    for (const Vec2& p_O : in_.contact_contour_O) {
      const Vec2 p{X_WO.x_m + co * p_O.x - si * p_O.y, X_WO.y_m + si * p_O.x + co * p_O.y};
      if ((p.x - face.x) * (p.x - face.x) + (p.y - face.y) * (p.y - face.y) > reach2) continue;
      double d;
      Vec2 n{ux, uy};
      if (tip.shape == TipShape::round && R > hw) {
        const Vec2 c{face.x - R * ux, face.y - R * uy};
        const double dx = p.x - c.x, dy = p.y - c.y;
        const double r = std::sqrt(dx * dx + dy * dy);
        const double along = dx * ux + dy * uy, across = dx * v.x + dy * v.y;
        const double alpha = std::asin(hw / R);
        if (r > 0.0 && along >= r * cos_alpha) {  // within the arc's angular span
          d = std::abs(r - R);
          n = {dx / r, dy / r};
        } else {
          const double s = across >= 0.0 ? 1.0 : -1.0;
          const Vec2 end{c.x + R * (std::cos(alpha) * ux + s * std::sin(alpha) * v.x),
                         c.y + R * (std::cos(alpha) * uy + s * std::sin(alpha) * v.y)};
          d = std::hypot(p.x - end.x, p.y - end.y);
        }
      } else {
        const double dx = p.x - face.x, dy = p.y - face.y;
        const double across = std::clamp(dx * v.x + dy * v.y, -hw, hw);
        d = std::hypot(dx - across * v.x, dy - across * v.y);
      }
      if (d < best) {
        best = d;
        best_p = p;
        best_n = n;
      }
    }
    if (best > kContactSearch_m) return;
    ff.contact = true;
    ff.contact_W = best_p;
    ff.normal_W = best_n;
    ff.contact_O = to_object(X_WO, best_p);
  }

  const Inputs& in_;
  const NumericTable& ts_;
  const std::vector<double>* t_ = nullptr;
  const std::vector<double>*ox_ = nullptr, *oy_ = nullptr, *oth_ = nullptr;
  const std::vector<double>*ex_ = nullptr, *ey_ = nullptr, *eth_ = nullptr;
  const std::vector<double>* palm_ = nullptr;
  const std::vector<double>* phase_ = nullptr;
  std::array<std::array<const std::vector<double>*, 3>, 2> q_{};
  std::array<const std::vector<double>*, 2> fn_{}, ft_{};
  bool has_hand_ = false, has_object_ = false;
};

size_t row_at_time(const std::vector<double>& t, double time_s) {
  if (t.empty()) return 0;
  const auto it = std::lower_bound(t.begin(), t.end(), time_s);
  if (it == t.end()) return t.size() - 1;
  const size_t i = static_cast<size_t>(it - t.begin());
  if (i > 0 && time_s - t[i - 1] < t[i] - time_s) return i - 1;
  return i;
}

json vec(Vec2 p) { return json::array({pos(p.x), pos(p.y)}); }

json frame_json(const Frame& fr) {
  json j;
  j["t"] = fixed(fr.t_s, 1e6);
  j["obj"] = json::array({pos(fr.X_WO.x_m), pos(fr.X_WO.y_m), fixed(fr.X_WO.theta_rad, 1e5)});
  j["est"] = fr.X_WO_est ? json::array({pos(fr.X_WO_est->x_m), pos(fr.X_WO_est->y_m), fixed(fr.X_WO_est->theta_rad, 1e5)})
                         : json(nullptr);
  json fingers = json::array();
  for (const FingerFrame& ff : fr.fingers) {
    json pts = json::array();
    for (const Vec2& p : ff.points_W) {
      pts.push_back(pos(p.x));
      pts.push_back(pos(p.y));
    }
    json f;
    f["pts"] = std::move(pts);
    f["fn"] = num(ff.normal_force_N, 4);
    f["c"] = ff.contact ? json::array({pos(ff.contact_W.x), pos(ff.contact_W.y), fixed(ff.normal_W.x, 1e4),
                                       fixed(ff.normal_W.y, 1e4)})
                        : json(nullptr);
    fingers.push_back(std::move(f));
  }
  j["fingers"] = std::move(fingers);
  j["palm_c"] = fr.palm_contact_W ? vec(*fr.palm_contact_W) : json(nullptr);
  return j;
}

// ---- scene -----------------------------------------------------------------------------------

const char* shape_name(ObjectShape s) {
  switch (s) {
    case ObjectShape::sphere: return "sphere";
    case ObjectShape::disc: return "disc";
    case ObjectShape::box: return "box";
    case ObjectShape::bar: return "bar";
    case ObjectShape::compound: return "compound";
    case ObjectShape::mesh: return "mesh";
  }
  return "object";
}

json scene_json(const Inputs& in) {
  json scene;
  if (!in.config) return nullptr;
  const ExperimentConfig& c = *in.config;
  const HandConfig& hand = c.scene.hand;
  scene["palm"] = {{"enabled", hand.palm.enabled}, {"width_m", hand.palm.width_m},
                   {"thickness_m", hand.palm.thickness_m}, {"top_y_m", hand.palm.top_y_m}};
  json fingers = json::array();
  for (int f = 0; f < 2; ++f) {
    const FingerConfig& fc = f == 0 ? hand.left : hand.right;
    fingers.push_back({{"name", kFingerNames[f]},
                       {"link_radius_m", fc.link_radius_m},
                       {"link_lengths_m", fc.link_lengths_m},
                       {"joint_min_deg", fc.joint_min_deg},
                       {"joint_max_deg", fc.joint_max_deg},
                       {"tip",
                        {{"shape", fc.tip.shape == TipShape::round ? "round" : "flat"},
                         {"radius_m", fc.tip.radius_m},
                         {"half_width_m", fc.tip.half_width_m},
                         {"thickness_m", fc.tip.thickness_m}}}});
  }
  scene["fingers"] = std::move(fingers);
  json object = {{"name", c.scene.object.name}, {"shape", shape_name(c.scene.object.shape)},
                 {"friction_static", c.scene.object.friction_static}, {"friction_kinetic", c.scene.object.friction_kinetic}};
  if (in.truth) {
    const std::vector<Vec2> outline = simplify_closed_polygon(in.truth->points_O, 2e-5);
    json pts = json::array();
    for (const Vec2& p : outline) pts.push_back(vec(p));
    object["contour_O"] = std::move(pts);
    object["perimeter_m"] = in.truth->perimeter_m;
  }
  scene["object"] = std::move(object);
  if (c.exploration.enabled) {
    // what the planner assumed, drawn at the estimated pose: a circle, or a box or an ellipse of
    // size_m turned by the estimated orientation
    const PlannerObjectModel& m = c.exploration.object_model;
    const char* shape = m.shape == PlannerModelShape::box       ? "box"
                        : m.shape == PlannerModelShape::ellipse ? "ellipse"
                                                                 : "circle";
    scene["planner_model"] = {{"shape", shape}, {"radius_m", m.radius_m}, {"size_m", {m.size_m.x, m.size_m.y}}};
  }
  return scene;
}

// Bounds in W of everything drawn over the run (so every panel and frame shares one scale).
json bounds_json(const Inputs& in, const std::vector<Frame>& frames) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  auto grow = [&](double x, double y, double r) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x - r), x1 = std::max(x1, x + r);
    y0 = std::min(y0, y - r), y1 = std::max(y1, y + r);
  };
  double object_r = 0.0;
  if (in.truth)
    for (const Vec2& p : in.truth->points_O) object_r = std::max(object_r, std::hypot(p.x, p.y));
  double link_r = 0.01;
  if (in.config) {
    const HandConfig& h = in.config->scene.hand;
    link_r = std::max({h.left.link_radius_m, h.right.link_radius_m, h.left.tip.half_width_m + 0.005,
                       h.right.tip.half_width_m + 0.005});
    if (h.palm.enabled) {
      grow(-0.5 * h.palm.width_m, h.palm.top_y_m - h.palm.thickness_m, 0.0);
      grow(0.5 * h.palm.width_m, h.palm.top_y_m, 0.0);
    }
  }
  for (const Frame& fr : frames) {
    if (in.truth) grow(fr.X_WO.x_m, fr.X_WO.y_m, object_r);
    for (const FingerFrame& ff : fr.fingers)
      for (const Vec2& p : ff.points_W) grow(p.x, p.y, link_r);
  }
  if (!std::isfinite(x0)) return nullptr;
  const double pad = 0.004;
  return json::array({pos(x0 - pad), pos(x1 + pad), pos(y0 - pad), pos(y1 + pad)});
}

// ---- plots -------------------------------------------------------------------------------------

json series_json(const std::string& name, const std::vector<double>& t, const std::vector<double>& y,
                 size_t buckets, int finger, const std::string& style = "") {
  const SeriesPoints s = downsample_min_max(t, y, buckets);
  json tj = json::array(), yj = json::array();
  for (size_t i = 0; i < s.t.size(); ++i) {
    tj.push_back(fixed(s.t[i], 1e6));
    yj.push_back(num(s.y[i], 5));
  }
  json out = {{"name", name}, {"t", std::move(tj)}, {"y", std::move(yj)}};
  if (finger >= 0) out["finger"] = finger;
  if (!style.empty()) out["style"] = style;
  return out;
}

std::vector<double> scaled(const std::vector<double>& v, double k) {
  std::vector<double> out(v.size());
  for (size_t i = 0; i < v.size(); ++i) out[i] = v[i] * k;
  return out;
}

std::vector<double> unwrapped_deg(const std::vector<double>& rad) {
  std::vector<double> out(rad.size());
  double offset = 0.0, prev = kNaN;
  for (size_t i = 0; i < rad.size(); ++i) {
    if (std::isfinite(prev) && std::isfinite(rad[i])) {
      const double d = rad[i] - prev;
      if (d > kPi) offset -= 2.0 * kPi;
      if (d < -kPi) offset += 2.0 * kPi;
    }
    if (std::isfinite(rad[i])) prev = rad[i];
    out[i] = rad_to_deg(rad[i] + offset);
  }
  return out;
}

std::optional<double> controller_number(const ExperimentConfig& c, const std::string& key) {
  const auto it = c.controller.params.find(key);
  double v = 0.0;
  if (it != c.controller.params.end() && parse_double(it->second.value, v)) return v;
  return std::nullopt;
}

json plots_json(const Inputs& in, size_t buckets) {
  json plots = json::array();
  const NumericTable& ts = in.ts;
  const std::vector<double>& t = ts.at("time_s");
  const bool exploring = in.config && in.config->exploration.enabled;
  auto add = [&](json plot) {
    if (!plot["series"].empty()) plots.push_back(std::move(plot));
  };

  // tip forces (Fig. 4): one plot for normal, one for tangential, each finger its colour
  {
    json p = {{"id", "normal_force"}, {"title", "Normal force on the object"}, {"ylabel", "normal force [N]"},
              {"series", json::array()}, {"hlines", json::array()}};
    for (int f = 0; f < 2; ++f) {
      const std::string c = std::string(kFingerNames[f]) + "_tip_normal_force_N";
      if (ts.has(c)) p["series"].push_back(series_json(std::string(kFingerNames[f]) + " tip", t, ts.at(c), buckets, f));
    }
    for (int s = 0; s < 8; ++s)
      for (int f = 0; f < 2; ++f) {
        const std::string c = "sensor" + std::to_string(s) + "_" + kFingerNames[f] + "_force_normal_N";
        if (ts.has(c))
          p["series"].push_back(series_json(std::string(kFingerNames[f]) + " force sensor", t, ts.at(c), buckets, f, "light"));
      }
    if (ts.has("palm_normal_force_N")) p["series"].push_back(series_json("palm", t, ts.at("palm_normal_force_N"), buckets, 2));
    if (exploring) {
      p["hlines"].push_back({{"y", in.config->exploration.normal_force_N}, {"label", "commanded (moving finger)"}});
    } else if (in.config) {
      if (auto v = controller_number(*in.config, "normal_force_N"))
        p["hlines"].push_back({{"y", *v}, {"label", "commanded"}});
    }
    add(std::move(p));
  }
  {
    json p = {{"id", "tangential_force"}, {"title", "Tangential force on the object"},
              {"ylabel", "tangential force [N]"}, {"series", json::array()}, {"hlines", json::array()}};
    p["hlines"].push_back(json{{"y", 0.0}, {"label", ""}});
    for (int f = 0; f < 2; ++f) {
      const std::string c = std::string(kFingerNames[f]) + "_tip_tangential_force_N";
      if (ts.has(c)) p["series"].push_back(series_json(std::string(kFingerNames[f]) + " tip", t, ts.at(c), buckets, f));
    }
    // stick-slip along the force trace: the detector's events and, beside them, the true slip
    // onsets of the world's friction model (events.jsonl stick_slip / slip_onset_true)
    json marks = json::array();
    for (const json& e : in.events) {
      const std::string kind = string_or(e, "event");
      if (kind != "stick_slip" && kind != "slip_onset_true") continue;
      int finger = -1;
      if (e.contains("finger") && e["finger"].is_number_integer()) finger = e["finger"].get<int>();
      if (e.contains("finger") && e["finger"].is_string()) finger = e["finger"].get<std::string>() == "left" ? 0 : 1;
      const double t_s = kind == "stick_slip" ? number_or(e, "slip_time_s", number_or(e, "t_s", kNaN)) : number_or(e, "t_s", kNaN);
      if (finger < 0 || !std::isfinite(t_s)) continue;
      marks.push_back({{"t", num(t_s, 7)}, {"finger", finger}, {"kind", kind == "stick_slip" ? "detected" : "true"}});
      if (marks.size() >= 4000) break;
    }
    if (!marks.empty()) p["marks"] = std::move(marks);
    add(std::move(p));
  }
  if (ts.has("object_theta_rad")) {
    json p = {{"id", "rotation"}, {"title", "Object rotation"}, {"ylabel", "rotation [deg]"}, {"series", json::array()},
              {"hlines", json::array()}};
    p["series"].push_back(series_json("true", t, unwrapped_deg(ts.at("object_theta_rad")), buckets, 3));
    if (ts.has("est_theta_rad"))
      p["series"].push_back(series_json("estimated", t, unwrapped_deg(ts.at("est_theta_rad")), buckets, 3, "dashed"));
    if (ts.has("model_theta_rad"))  // the object model's frame: what places the touched contour
      p["series"].push_back(series_json("object model", t, unwrapped_deg(ts.at("model_theta_rad")), buckets, 4, "dotted"));
    add(std::move(p));
  }
  if (ts.has("object_x_m") && ts.has("object_y_m") && !t.empty()) {
    // displacement from the initial position: drift of millimetres stays visible
    const double x0 = ts.at("object_x_m").front(), y0 = ts.at("object_y_m").front();
    auto from = [&](const std::string& c, double origin) {
      std::vector<double> v = ts.at(c);
      for (double& e : v) e = 1e3 * (e - origin);
      return v;
    };
    json p = {{"id", "position"}, {"title", "Object displacement from its initial position"}, {"ylabel", "displacement [mm]"},
              {"series", json::array()}, {"hlines", json::array()}};
    p["series"].push_back(series_json("x", t, from("object_x_m", x0), buckets, 4));
    p["series"].push_back(series_json("y", t, from("object_y_m", y0), buckets, 5));
    if (ts.has("est_x_m") && ts.has("est_y_m")) {
      p["series"].push_back(series_json("x estimated", t, from("est_x_m", x0), buckets, 4, "dashed"));
      p["series"].push_back(series_json("y estimated", t, from("est_y_m", y0), buckets, 5, "dashed"));
    }
    add(std::move(p));
  }
  {
    json p = {{"id", "grasp_margin"}, {"title", "Grasp margins"}, {"ylabel", "margin [deg]"}, {"series", json::array()},
              {"hlines", json::array()}};
    const std::array<std::pair<const char*, const char*>, 3> margins{
        {{"hold_margin_deg", "current grasp"}, {"next_margin_deg", "next phase's grasp"}, {"bypass_margin_deg", "bypass grasp"}}};
    int k = 6;
    for (const auto& [c, label] : margins)
      if (ts.has(c)) p["series"].push_back(series_json(label, t, ts.at(c), buckets, k++));
    if (exploring) {
      p["hlines"].push_back({{"y", in.config->exploration.start_margin_deg}, {"label", "start margin"}});
      p["hlines"].push_back({{"y", in.config->exploration.stop_margin_deg}, {"label", "stop margin"}});
    }
    add(std::move(p));
  }
  {
    json p = {{"id", "workspace_margin"}, {"title", "Workspace margin (nearest joint limit)"}, {"ylabel", "margin [deg]"},
              {"series", json::array()}, {"hlines", json::array()}};
    for (int f = 0; f < 2; ++f) {
      const std::string name = kFingerNames[f];
      const std::string c = name + "_workspace_margin_deg";
      if (ts.has(c)) {
        p["series"].push_back(series_json(name + " finger", t, ts.at(c), buckets, f));
      } else if (in.config && ts.has(name + "_q0_rad") && ts.has(name + "_q1_rad") && ts.has(name + "_q2_rad")) {
        const FingerConfig& fc = f == 0 ? in.config->scene.hand.left : in.config->scene.hand.right;
        std::vector<double> m(t.size());
        for (size_t i = 0; i < t.size(); ++i) {
          double v = std::numeric_limits<double>::infinity();
          for (int j = 0; j < 3; ++j) {
            const double q = rad_to_deg(ts.at(name + "_q" + std::to_string(j) + "_rad")[i]);
            v = std::min({v, q - fc.joint_min_deg[j], fc.joint_max_deg[j] - q});
          }
          m[i] = v;
        }
        p["series"].push_back(series_json(name + " finger", t, m, buckets, f));
      }
    }
    p["hlines"].push_back({{"y", exploring ? in.config->exploration.workspace_limit_margin_deg : 0.0}, {"label", "limit"}});
    add(std::move(p));
  }
  {
    json p = {{"id", "tactile_location"}, {"title", "Contact location on the pad (tactile centroid)"},
              {"ylabel", "u across the pad [mm]"}, {"series", json::array()}, {"hlines", json::array()}};
    for (int s = 0; s < 8; ++s)
      for (int f = 0; f < 2; ++f) {
        const std::string base = "sensor" + std::to_string(s) + "_" + kFingerNames[f] + "_tactile_";
        if (ts.has(base + "centroid_u_m"))
          p["series"].push_back(series_json(std::string(kFingerNames[f]) + " measured", t,
                                            scaled(ts.at(base + "centroid_u_m"), 1e3), buckets, f));
        if (ts.has(base + "true_contact_u_m"))
          p["series"].push_back(series_json(std::string(kFingerNames[f]) + " true", t,
                                            scaled(ts.at(base + "true_contact_u_m"), 1e3), buckets, f, "dashed"));
      }
    add(std::move(p));
  }
  // the dynamic skin sensors (haptex.sensor.dynamic), when the run has them: measured (light)
  // and noise-free, per finger
  const std::array<std::array<const char*, 4>, 2> dynamic_plots{{
      {"stress_rate", "Stress rate (dynamic sensor, PVDF film)", "stress rate [kPa/s]", "_stress_rate_"},
      {"skin_accel", "Skin acceleration (dynamic sensor)", "acceleration [m/s²]", "_skin_accel_"}}};
  for (const auto& [id, title, ylabel, stem] : dynamic_plots) {
    json p = {{"id", id}, {"title", title}, {"ylabel", ylabel}, {"series", json::array()}, {"hlines", json::array()}};
    const bool rate = std::strcmp(id, "stress_rate") == 0;
    const std::string unit = rate ? "Pa_s" : "m_s2";
    const double k = rate ? 1e-3 : 1.0;
    for (int s = 0; s < 8; ++s)
      for (int f = 0; f < 2; ++f) {
        const std::string base = "sensor" + std::to_string(s) + "_" + kFingerNames[f] + stem;
        if (ts.has(base + unit))
          p["series"].push_back(series_json(std::string(kFingerNames[f]) + " measured", t, scaled(ts.at(base + unit), k),
                                            buckets, f, "light"));
        if (ts.has(base + "true_" + unit))
          p["series"].push_back(series_json(std::string(kFingerNames[f]) + " noise-free", t,
                                            scaled(ts.at(base + "true_" + unit), k), buckets, f));
      }
    add(std::move(p));
  }
  return plots;
}

// ---- tactile.npy / tactile.csv -----------------------------------------------------------------

json tactile_json(const Inputs& in, size_t max_frames, std::vector<std::string>& warnings) {
  std::error_code ec;
  const bool npy = fs::exists(in.dir + "/tactile.npy", ec);
  const std::string file = npy ? "tactile.npy" : "tactile.csv";
  const std::string path = in.dir + "/" + file;
  if (!fs::exists(path, ec)) return nullptr;
  const double end_s = number_or(in.summary, "sim_time_s", in.ts.rows ? in.ts.at("time_s").back() : 1.0);
  const double dt = std::max(end_s, 1e-9) / static_cast<double>(std::max<size_t>(max_frames, 1));
  struct Array {
    int sensor = 0, finger = 0, rows = 0, cols = 0;
    double pitch_m = 0.0;
    long last_bucket = -1;
    json frames = json::array();
  };
  std::map<std::pair<int, int>, Array> arrays;
  size_t ip0 = 0;
  std::map<std::string, size_t> index;
  try {
    auto on_header = [&](const std::vector<std::string>& h) {
      for (size_t i = 0; i < h.size(); ++i) index[h[i]] = i;
      // (the first element: p0_Pa in the CSV, p_Pa[0] of the .npy's image field)
      const char* first_element = npy ? "p_Pa[0]" : "p0_Pa";
      for (const char* need : {"time_s", "sensor", "finger", "rows", "cols", first_element})
        if (!index.count(need)) throw InputError(path + ": no " + (npy ? "field " : "column ") + need);
      ip0 = index[first_element];
    };
    auto get = [&](const std::vector<double>& row, const char* name) {
      const auto it = index.find(name);
      return it == index.end() ? kNaN : row[it->second];
    };
    auto on_row = [&](const std::vector<double>& row) {
      const double t = get(row, "time_s");
      const double sensor_d = get(row, "sensor"), finger_d = get(row, "finger");
      const double rows_d = get(row, "rows"), cols_d = get(row, "cols");
      auto small = [](double v) { return std::isfinite(v) && v >= 0.0 && v <= 1024.0; };
      if (!std::isfinite(t) || t < 0.0 || !small(sensor_d) || !small(finger_d) || !small(rows_d) || !small(cols_d))
        return true;  // not a frame this page can show
      const int sensor = static_cast<int>(sensor_d), finger = static_cast<int>(finger_d);
      const long bucket = static_cast<long>(std::floor(t / dt));
      Array& a = arrays[{sensor, finger}];
      if (bucket <= a.last_bucket) return true;
      a.last_bucket = bucket;
      a.sensor = sensor, a.finger = finger;
      a.rows = static_cast<int>(rows_d), a.cols = static_cast<int>(cols_d);
      a.pitch_m = get(row, "pitch_m");
      const size_t n = static_cast<size_t>(std::max(a.rows, 0) * std::max(a.cols, 0));
      if (ip0 + n > row.size()) return true;
      json p = json::array();
      for (size_t k = 0; k < n; ++k) p.push_back(num(row[ip0 + k], 4));
      a.frames.push_back({{"t", fixed(t, 1e6)},
                          {"in_contact", get(row, "in_contact") > 0.5},
                          {"force_N", num(get(row, "total_force_N"), 4)},
                          {"centroid_u_m", num(get(row, "centroid_u_m"), 4)},
                          {"centroid_v_m", num(get(row, "centroid_v_m"), 4)},
                          {"p", std::move(p)}});
      return true;
    };
    if (npy)
      read_npy_records(path, on_header, on_row);
    else
      stream_numeric_csv(path, on_header, on_row);
  } catch (const InputError& e) {
    warnings.push_back(file + ": not shown: " + e.what());
    return nullptr;
  }
  json out = json::array();
  for (auto& [key, a] : arrays)
    out.push_back({{"sensor", a.sensor}, {"finger", a.finger}, {"rows", a.rows}, {"cols", a.cols},
                   {"pitch_m", a.pitch_m}, {"frames", std::move(a.frames)}});
  return out;
}

// ---- object model and truth --------------------------------------------------------------------

json truth_json(const Inputs& in) {
  if (!in.truth) return nullptr;
  const TrueContour& t = *in.truth;
  const SeriesPoints k = downsample_min_max(t.arc_length_m, t.curvature_1_m, 800);
  json s = json::array(), kappa = json::array();
  for (size_t i = 0; i < k.t.size(); ++i) {
    s.push_back(pos(k.t[i]));
    kappa.push_back(num(k.y[i], 5));
  }
  json features = json::array();
  for (const TrueFeature& f : t.features)
    features.push_back({{"label", f.label.empty() ? (f.type == TrueFeature::Type::convex ? "convex" : "concave") : f.label},
                        {"s_m", pos(f.arc_length_m)},
                        {"p_O", vec(f.p_O)},
                        {"turning_deg", num(rad_to_deg(f.turning_angle_rad), 4)},
                        {"source", f.source_feature}});
  return {{"s_m", std::move(s)}, {"kappa_1_m", std::move(kappa)}, {"features", std::move(features)},
          {"perimeter_m", t.perimeter_m}};
}

// object_model.json, kept tolerant: only well-formed entries are passed on.
json model_json(const Inputs& in, std::vector<std::string>& warnings) {
  const std::string path = in.dir + "/object_model.json";
  std::error_code ec;
  if (!fs::exists(path, ec)) return nullptr;
  json m;
  try {
    m = parse_json_file(path);
  } catch (const InputError& e) {
    warnings.push_back(std::string("object_model.json: not shown: ") + e.what());
    return {{"error", e.what()}};
  }
  if (!m.is_object()) {
    warnings.push_back("object_model.json: not a JSON object; not shown");
    return {{"error", "not a JSON object"}};
  }
  json out = json::object();
  auto xy = [](const json& p) { return p.is_array() && p.size() >= 2 && p[0].is_number() && p[1].is_number(); };
  if (m.contains("contour_O") && m["contour_O"].is_array()) {
    json c = json::array();
    for (const json& p : m["contour_O"])
      if (xy(p)) c.push_back(json::array({pos(p[0].get<double>()), pos(p[1].get<double>())}));
    out["contour_O"] = std::move(c);
  }
  if (m.contains("curvature") && m["curvature"].is_array()) {
    json c = json::array();
    for (const json& k : m["curvature"]) {
      const double s = number_or(k, "s_m", kNaN), kappa = number_or(k, "kappa_1_m", kNaN);
      if (std::isfinite(s) && std::isfinite(kappa))
        c.push_back({{"s_m", pos(s)}, {"kappa_1_m", num(kappa)}, {"sigma_1_m", num(number_or(k, "sigma_1_m", kNaN))}});
    }
    out["curvature"] = std::move(c);
  }
  if (m.contains("features") && m["features"].is_array()) {
    json c = json::array();
    for (const json& f : m["features"]) {
      if (!f.is_object()) continue;
      json g = {{"type", string_or(f, "type", "feature")}, {"s_m", num(number_or(f, "s_m", kNaN), 6)},
                {"height_m", num(number_or(f, "height_m", kNaN))}, {"width_m", num(number_or(f, "width_m", kNaN))}};
      if (f.contains("p_O") && xy(f["p_O"])) g["p_O"] = json::array({pos(f["p_O"][0].get<double>()), pos(f["p_O"][1].get<double>())});
      c.push_back(std::move(g));
    }
    out["features"] = std::move(c);
  }
  if (m.contains("friction") && m["friction"].is_object()) {
    json c = json::object();
    for (const auto& [k, v] : m["friction"].items())
      if (v.is_number()) c[k] = num(v.get<double>());
    out["friction"] = std::move(c);
  }
  json info = json::object();  // any other scalars (e.g. an estimator's message), shown as a table
  for (const auto& [k, v] : m.items())
    if (!out.contains(k) && (v.is_primitive())) info[k] = v;
  out["info"] = std::move(info);
  return out;
}

// ---- the static part of the page ---------------------------------------------------------------

std::string format_value(const json& v) {
  if (v.is_number_float()) {
    char text[40];
    std::snprintf(text, sizeof(text), "%.6g", v.get<double>());
    return text;
  }
  if (v.is_string()) return v.get<std::string>();
  return v.dump(-1, ' ', false, json::error_handler_t::replace);
}

void flatten(const json& j, const std::string& prefix, std::vector<std::pair<std::string, std::string>>& out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) {
      if (prefix.empty() && k == "phases") continue;  // its own table
      flatten(v, prefix.empty() ? k : prefix + "." + k, out);
    }
  } else if (j.is_array() && !j.empty() && (j[0].is_object() || j.size() > 12)) {
    out.emplace_back(prefix, "(" + std::to_string(j.size()) + " entries)");
  } else if (j.is_array()) {
    std::string s = "[";
    for (size_t i = 0; i < j.size(); ++i) s += (i ? ", " : "") + format_value(j[i]);
    out.emplace_back(prefix, s + "]");
  } else {
    out.emplace_back(prefix, format_value(j));
  }
}

std::string body_html(const Inputs& in, const std::vector<std::string>& warnings) {
  const json& s = in.summary;
  const std::string experiment = string_or(s, "experiment", in.config ? in.config->name : fs::path(in.dir).filename().string());
  const std::string status = string_or(s, "status", "unknown");
  std::ostringstream h;
  h << "<header class=\"page\"><div class=\"title\"><h1>" << html_escape(experiment) << "</h1>";
  h << "<span class=\"badge status-" << html_escape(status) << "\" id=\"status\">" << html_escape(status) << "</span></div>";
  if (in.config && !in.config->description.empty()) h << "<p class=\"desc\">" << html_escape(in.config->description) << "</p>";
  h << "<p class=\"reason\">" << html_escape(string_or(s, "termination_reason", "")) << "</p>";
  h << "<p class=\"meta\">run directory <code>" << html_escape(fs::path(in.dir).filename().string()) << "</code>";
  if (s.contains("seed")) h << " · seed " << html_escape(format_value(s["seed"]));
  if (s.contains("controller") && s["controller"].is_object())
    h << " · controller <code>" << html_escape(string_or(s["controller"], "name")) << "</code>";
  if (s.contains("planner") && s["planner"].is_object())
    h << " · planner <code>" << html_escape(string_or(s["planner"], "name")) << "</code>";
  h << "</p></header>\n";
  h << "<nav><a href=\"#sec-metrics\">Metrics</a><a href=\"#sec-snapshots\">Phases</a><a href=\"#sec-animation\">Animation</a>"
       "<a href=\"#sec-plots\">Forces &amp; margins</a><a href=\"#sec-tactile\">Tactile</a><a href=\"#sec-curvature\">Curvature</a>"
       "<a href=\"#sec-events\">Events</a></nav>\n";
  h << "<main>\n";
  if (!warnings.empty()) {
    h << "<div class=\"warnings\" id=\"warnings\"><b>Left out of this report:</b><ul>";
    for (const std::string& w : warnings) h << "<li>" << html_escape(w) << "</li>";
    h << "</ul></div>\n";
  }
  // key metrics first, then everything
  h << "<section id=\"sec-metrics\"><h2>Metrics</h2><div class=\"cards\" id=\"cards\"></div>";
  std::vector<std::pair<std::string, std::string>> rows;
  flatten(s, "", rows);
  h << "<details><summary>All metrics of summary.json (" << rows.size() << ")</summary><table class=\"metrics\" id=\"metrics-table\"><thead><tr><th>metric</th><th>value</th></tr></thead><tbody>";
  for (const auto& [k, v] : rows) h << "<tr><td><code>" << html_escape(k) << "</code></td><td>" << html_escape(v) << "</td></tr>";
  h << "</tbody></table></details></section>\n";
  h << "<section id=\"sec-snapshots\"><h2>Phases</h2><p class=\"caption\">One panel per phase, as in Fig. 3 of the "
       "paper: fingers and object at the start of the phase dotted, at its end solid; dots are the contacts at the end "
       "(where the pad meets the object outline), the grey bar is the palm.</p><div id=\"phase-panels\" class=\"panels\"></div></section>\n";
  h << "<section id=\"sec-animation\"><h2>Animation</h2><div id=\"animation\"></div></section>\n";
  h << "<section id=\"sec-plots\"><h2>Forces and margins</h2><p class=\"caption\">Against simulated time; the "
       "background shows the phases. Click a plot to move the animation there.</p><div id=\"plots\" class=\"plots\"></div></section>\n";
  h << "<section id=\"sec-tactile\"><h2>Tactile images</h2><div id=\"tactile\"></div></section>\n";
  h << "<section id=\"sec-curvature\"><h2>Curvature and features</h2><div id=\"curvature\"></div></section>\n";
  h << "<section id=\"sec-events\"><h2>Phase transitions and events</h2><div id=\"events\"></div></section>\n";
  h << "</main>\n<div id=\"selftest\" hidden></div>\n";
  h << "<footer>haptex report";
  if (in.config_text.find("haptex_version:") != std::string::npos) {
    const size_t p = in.config_text.find("haptex_version:");
    const size_t e = in.config_text.find('\n', p);
    h << " · " << html_escape(in.config_text.substr(p, e == std::string::npos ? std::string::npos : e - p));
  }
  h << " · self-contained: no network, data embedded</footer>\n";
  return h.str();
}

json events_json(const Inputs& in) {
  json out = json::array();
  for (const json& e : in.events) {
    const std::string kind = string_or(e, "event");
    if (kind == "phase_start") continue;  // shown through the phases
    json j = {{"t_s", num(number_or(e, "t_s", kNaN), 7)}, {"event", kind}};
    for (const char* k : {"from", "to", "reason", "finger", "status", "detail", "end_event"})
      if (e.contains(k) && e[k].is_string() && !e[k].get<std::string>().empty()) j[k] = e[k];
    if (e.contains("bypass") && e["bypass"].is_boolean()) j["bypass"] = e["bypass"];
    if (e.contains("stick_slip") && e["stick_slip"].is_boolean()) j["stick_slip"] = e["stick_slip"];
    for (const char* k : {"hold_margin_deg", "next_grasp_margin_deg", "drop_N", "frequency_Hz", "normal_N",
                          "stick_before_s", "feature_distance_m"})
      if (e.contains(k) && e[k].is_number()) j[k] = num(e[k].get<double>(), 4);
    // stick_slip lines name the finger by index (0 left, 1 right)
    if (kind == "stick_slip" && e.contains("finger") && e["finger"].is_number_integer())
      j["finger"] = e["finger"].get<int>() == 0 ? "left" : "right";
    out.push_back(std::move(j));
    if (out.size() >= 5000) break;  // a pathological log: the rest is in events.jsonl
  }
  return out;
}

}  // namespace

ReportResult write_run_report(const std::string& run_dir, const RunReportOptions& options) {
  Inputs in = read_inputs(run_dir);
  ReportResult result;
  result.path = options.out_path.empty() ? run_dir + "/report.html" : options.out_path;
  std::vector<std::string>& warnings = in.warnings;

  const std::vector<double>& t = in.ts.at("time_s");
  FrameBuilder builder(in);
  if (!builder.has_hand() && in.config) warnings.push_back("timeseries.csv: no joint angles; no hand drawn");

  json data;
  data["format"] = "haptex-report-run/1";
  data["summary"] = in.summary;
  data["scene"] = scene_json(in);
  data["has_hand"] = builder.has_hand();

  // animation frames and the phase snapshots
  std::vector<Frame> frames;
  if (!t.empty()) {
    for (size_t row : evenly_spaced_rows(t, options.animation_frames)) frames.push_back(builder.at(row));
  }
  json frames_j = json::array(), contact_trace = json::array();
  for (const Frame& fr : frames) {
    frames_j.push_back(frame_json(fr));
    json c = json::array();
    for (const FingerFrame& ff : fr.fingers) c.push_back(ff.contact ? vec(ff.contact_O) : json(nullptr));
    contact_trace.push_back(std::move(c));
  }
  data["frames"] = std::move(frames_j);
  data["contact_trace_O"] = std::move(contact_trace);  // per frame, per finger: contact in O
  std::vector<Frame> snapshot_frames;
  json phases = json::array();
  for (const Phase& p : in.phases) {
    json j = {{"index", p.index}, {"phase", p.name}, {"start_s", fixed(p.start_s, 1e6)}, {"end_s", fixed(p.end_s, 1e6)},
              {"end_event", p.end_event}, {"reason", p.reason}, {"bypass", p.bypass}};
    if (p.start_info.contains("region") && p.start_info["region"].is_number()) j["region"] = p.start_info["region"];
    if (p.start_info.contains("planned_rotation_deg") && p.start_info["planned_rotation_deg"].is_number())
      j["planned_rotation_deg"] = num(p.start_info["planned_rotation_deg"].get<double>(), 4);
    if (!t.empty()) {
      const Frame a = builder.at(row_at_time(t, p.start_s));
      const Frame b = builder.at(row_at_time(t, p.end_s));
      j["rotation_deg"] = num(rad_to_deg(b.X_WO.theta_rad - a.X_WO.theta_rad), 4);
      j["start"] = frame_json(a);
      j["end"] = frame_json(b);
      snapshot_frames.push_back(a);
      snapshot_frames.push_back(b);
    }
    phases.push_back(std::move(j));
  }
  data["phases"] = std::move(phases);
  std::vector<Frame> all = frames;
  all.insert(all.end(), snapshot_frames.begin(), snapshot_frames.end());
  data["bounds_m"] = bounds_json(in, all);
  if (t.empty()) {
    data["plots"] = json::array();
    data["time_range_s"] = json::array({0.0, 0.0});
  } else {
    data["plots"] = plots_json(in, options.plot_buckets);
    data["time_range_s"] = json::array({fixed(t.front(), 1e6), fixed(t.back(), 1e6)});
  }
  data["tactile"] = tactile_json(in, options.tactile_frames, warnings);
  data["truth"] = truth_json(in);
  data["model"] = model_json(in, warnings);
  data["events"] = events_json(in);
  if (in.config && in.config->exploration.enabled) {
    data["exploration"] = {{"direction", in.config->exploration.direction == ExplorationDirection::clockwise ? "clockwise" : "counter-clockwise"},
                           {"stop_after_rotation_deg", in.config->exploration.stop_after_rotation_deg}};
  }
  data["warnings"] = warnings;

  const std::string title = "haptex report: " + string_or(in.summary, "experiment", fs::path(run_dir).filename().string());
  const std::string page = html_page(title, body_html(in, warnings),
                                     data.dump(-1, ' ', false, json::error_handler_t::replace), run_report_script());
  write_text_file(result.path, page);
  result.bytes = page.size();
  result.warnings = warnings;
  return result;
}

DirectoryKind detect_directory(const std::string& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw InputError(dir + ": no such directory");
  if (!fs::is_directory(dir, ec)) throw InputError(dir + ": not a directory (give a run or a sweep directory)");
  if (fs::exists(fs::path(dir) / "plan.json", ec)) return DirectoryKind::sweep;
  if (fs::exists(fs::path(dir) / "summary.json", ec) || fs::exists(fs::path(dir) / "timeseries.csv", ec))
    return DirectoryKind::run;
  throw InputError(dir + ": neither a run directory (no summary.json or timeseries.csv) nor a sweep directory (no plan.json)");
}

}  // namespace haptex::report
