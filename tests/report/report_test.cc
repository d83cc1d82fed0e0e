// Unit tests of the report writer: escaping and embedding, number rounding, downsampling, polygon
// simplification, CSV parsing, and report.html / sweep.html built from small run and sweep
// directories written here (real files, the real writer; no browser: see browser_test.cc).
#include "report/csv.h"
#include "report/html.h"
#include "report/report.h"

#include "core/errors.h"
#include "experiment/experiment.h"
#include "sweep/plan.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>
#include <cstdlib>
#include <cstdio>
#include <cstring>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace haptex::report {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
void write(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}
size_t count(const std::string& haystack, const std::string& needle) {
  size_t n = 0;
  for (size_t p = haystack.find(needle); p != std::string::npos; p = haystack.find(needle, p + 1)) ++n;
  return n;
}
// The JSON embedded in a page, parsed.
json embedded_data(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"haptex-data\">";
  const size_t a = page.find(open);
  EXPECT_NE(a, std::string::npos);
  const size_t b = page.find("</script>", a);
  return json::parse(page.substr(a + open.size(), b - a - open.size()));
}

class TempDir {
 public:
  TempDir() {
    path_ = (fs::temp_directory_path() / ("haptex_report_unit_" + std::to_string(::getpid()) + "_" +
                                          std::to_string(counter_++))).string();
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const std::string& str() const { return path_; }

 private:
  static inline int counter_ = 0;
  std::string path_;
};

// ---- escaping and embedding ---------------------------------------------------------------------

TEST(HtmlEscape, EscapesMarkupCharacters) {
  EXPECT_EQ(html_escape("<b a=\"1\">'x' & y</b>"), "&lt;b a=&quot;1&quot;&gt;&#39;x&#39; &amp; y&lt;/b&gt;");
  EXPECT_EQ(html_escape("plain text"), "plain text");
}

TEST(JsonForScript, NoStringCanCloseTheScriptElement) {
  const json value = {{"name", "</script><script>alert(1)</script>"}, {"c", "<!-- x -->"}, {"ok", "a<b"}};
  const std::string text = json_for_script(value.dump());
  EXPECT_THAT(text, Not(HasSubstr("</")));
  EXPECT_THAT(text, Not(HasSubstr("<!--")));
  EXPECT_THAT(text, Not(HasSubstr("<")));
  EXPECT_EQ(json::parse(text), value);  // still the same JSON
  EXPECT_EQ(json_for_script("<"), "\\u003c");
  EXPECT_EQ(json_for_script("a<<b<"), "a\\u003c\\u003cb\\u003c");
  EXPECT_EQ(json_for_script("no angle"), "no angle");
  EXPECT_EQ(json_for_script(""), "");
}

TEST(HtmlPage, EmbedsTheDataOnceAndEscaped) {
  const json data = {{"title", "</SCRIPT>oops"}};
  const std::string page = html_page("t <1>", "<p>body</p>", data.dump(), "const x = 1;");
  EXPECT_EQ(count(page, "</script>"), 2u);  // the data element and the page script, nothing else
  EXPECT_THAT(page, HasSubstr("<title>t &lt;1&gt;</title>"));
  EXPECT_EQ(embedded_data(page), data);
  EXPECT_THAT(page, HasSubstr("Content-Security-Policy"));  // nothing may be fetched
}

// ---- numbers and downsampling -------------------------------------------------------------------

TEST(RoundSignificant, KeepsTheGivenDigits) {
  EXPECT_EQ(round_significant(0.123456789, 5), 0.12346);
  EXPECT_EQ(round_significant(-123456.0, 3), -123000.0);
  EXPECT_EQ(round_significant(0.0, 4), 0.0);
  EXPECT_TRUE(std::isnan(round_significant(std::numeric_limits<double>::quiet_NaN(), 4)));
  EXPECT_EQ(round_significant(1e-300, 4), 1e-300);
  EXPECT_EQ(json(round_significant(2.0 / 3.0, 4)).dump(), "0.6667");  // short in the page
}

// round_significant is snprintf("%.*g") read back with strtod, bit for bit, over random values of
// every magnitude and every digit count (it uses to_chars/from_chars, which are correctly rounded
// as glibc's printf and strtod are); only where the rounded decimal overflows does it keep the
// value instead of strtod's infinity.
TEST(RoundSignificant, IsPrintfAndStrtodBitForBit) {
  uint64_t state = 99;
  int compared = 0;
  for (int i = 0; i < 200000; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    uint64_t bits = state;
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v) || v == 0.0) continue;
    const int digits = 1 + static_cast<int>((state >> 7) % 17);
    char text[40];
    std::snprintf(text, sizeof(text), "%.*g", digits, v);
    const double expected = std::strtod(text, nullptr);
    if (std::isinf(expected)) continue;  // rounding up past DBL_MAX: round_significant keeps the value
    const double got = round_significant(v, digits);
    ASSERT_EQ(std::memcmp(&got, &expected, sizeof got), 0) << v << " digits " << digits << ": " << got << " vs " << text;
    ++compared;
  }
  EXPECT_GT(compared, 190000);
}

TEST(DownsampleMinMax, KeepsExtremesEndsAndBounds) {
  const size_t n = 120001;  // 120 s at 1 kHz
  std::vector<double> t(n), y(n);
  for (size_t i = 0; i < n; ++i) {
    t[i] = 1e-3 * static_cast<double>(i);
    y[i] = std::sin(t[i]);
  }
  y[54321] = 7.5;   // a one-sample spike must survive
  y[99999] = -3.0;  // and a dip
  const SeriesPoints s = downsample_min_max(t, y, 1000);
  EXPECT_LE(s.t.size(), 2 * 1000 + 2u);
  EXPECT_GT(s.t.size(), 1000u);
  ASSERT_EQ(s.t.size(), s.y.size());
  EXPECT_EQ(s.t.front(), 0.0);
  EXPECT_EQ(s.t.back(), t.back());
  for (size_t i = 1; i < s.t.size(); ++i) EXPECT_LE(s.t[i - 1], s.t[i]);
  const auto spike = std::find(s.y.begin(), s.y.end(), 7.5);
  ASSERT_NE(spike, s.y.end());
  EXPECT_EQ(s.t[static_cast<size_t>(spike - s.y.begin())], t[54321]);
  EXPECT_NE(std::find(s.y.begin(), s.y.end(), -3.0), s.y.end());
  // every kept point is a sample of the input
  for (size_t i = 0; i < s.t.size(); i += 97) {
    const size_t k = static_cast<size_t>(std::llround(s.t[i] * 1e3));
    EXPECT_EQ(y[k], s.y[i]);
  }
}

TEST(DownsampleMinMax, ShortSeriesUnchangedAndGapsKept) {
  const std::vector<double> t{0, 1, 2}, y{1, 2, 3};
  const SeriesPoints s = downsample_min_max(t, y, 10);
  EXPECT_EQ(s.t, t);
  EXPECT_EQ(s.y, y);
  std::vector<double> tt(10000), yy(10000, 1.0);
  for (size_t i = 0; i < tt.size(); ++i) tt[i] = static_cast<double>(i);
  for (size_t i = 4000; i < 6000; ++i) yy[i] = std::numeric_limits<double>::quiet_NaN();  // no data
  const SeriesPoints g = downsample_min_max(tt, yy, 100);
  EXPECT_TRUE(std::any_of(g.y.begin(), g.y.end(), [](double v) { return std::isnan(v); }))
      << "a stretch without data must stay a gap in the plotted line";
}

TEST(EvenlySpacedRows, SpansTheRunWithoutRepeats) {
  std::vector<double> t(5000);
  for (size_t i = 0; i < t.size(); ++i) t[i] = 0.01 * static_cast<double>(i);
  const std::vector<size_t> rows = evenly_spaced_rows(t, 300);
  ASSERT_FALSE(rows.empty());
  EXPECT_LE(rows.size(), 300u);
  EXPECT_GE(rows.size(), 295u);
  EXPECT_EQ(rows.front(), 0u);
  EXPECT_EQ(rows.back(), t.size() - 1);
  for (size_t i = 1; i < rows.size(); ++i) EXPECT_LT(rows[i - 1], rows[i]);
  EXPECT_EQ(evenly_spaced_rows(std::vector<double>{0, 1, 2}, 300).size(), 3u);
}

TEST(SimplifyClosedPolygon, KeepsCornersAndStaysWithinTolerance) {
  std::vector<Vec2> square;
  for (int side = 0; side < 4; ++side)
    for (int i = 0; i < 400; ++i) {
      const double u = -0.02 + 0.04 * i / 400.0;
      const Vec2 p = side == 0 ? Vec2{u, -0.02} : side == 1 ? Vec2{0.02, u} : side == 2 ? Vec2{-u, 0.02} : Vec2{-0.02, -u};
      square.push_back(p);
    }
  EXPECT_EQ(simplify_closed_polygon(square, 1e-6).size(), 4u);

  std::vector<Vec2> circle;
  const double R = 0.023, tol = 2e-5;
  for (int i = 0; i < 1445; ++i) circle.push_back({R * std::cos(2 * kPi * i / 1445), R * std::sin(2 * kPi * i / 1445)});
  const std::vector<Vec2> c = simplify_closed_polygon(circle, tol);
  EXPECT_GT(c.size(), 40u);
  EXPECT_LT(c.size(), 200u);
  for (size_t i = 0; i < c.size(); ++i) {  // the chords stay within the tolerance of the circle
    const Vec2 a = c[i], b = c[(i + 1) % c.size()];
    const double mid = std::hypot(0.5 * (a.x + b.x), 0.5 * (a.y + b.y));
    EXPECT_LT(R - mid, tol * 1.01);
  }
}

TEST(ParseCsvText, HandlesQuotes) {
  const auto rows = parse_csv_text("id,a,b\n0,\"[1, 2]\",\"say \"\"hi\"\"\"\n1,,x\n");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][1], "[1, 2]");
  EXPECT_EQ(rows[1][2], "say \"hi\"");
  EXPECT_EQ(rows[2][1], "");
  double v = 0;
  EXPECT_TRUE(parse_double("1e-3", v));
  EXPECT_EQ(v, 1e-3);
  EXPECT_FALSE(parse_double("1.5x", v));
  EXPECT_FALSE(parse_double("", v));
}

// ---- report.html from a run directory written here ------------------------------------------

// A run directory like the runner's: the default hand with every joint at q, the ball at rest.
void write_run(const std::string& dir, size_t rows, double dt_s, const std::string& experiment_name,
               double q_end_rad = 0.3) {
  ExperimentConfig config;
  config.name = "synthetic";
  config.seed = 7;
  write(dir + "/config.resolved.yaml", resolved_yaml(config));
  write(dir + "/summary.json", json{{"experiment", experiment_name}, {"status", "completed"},
                                    {"termination_reason", "duration reached"}, {"sim_time_s", dt_s * static_cast<double>(rows)},
                                    {"seed", 7}, {"object_rotation_deg", 1.5}}.dump());
  std::ostringstream ts;
  ts << "time_s,tick,object_x_m,object_y_m,object_theta_rad";
  for (const char* f : {"left", "right"})
    ts << "," << f << "_q0_rad," << f << "_q1_rad," << f << "_q2_rad," << f << "_tip_normal_force_N," << f
       << "_tip_tangential_force_N";
  ts << "\n";
  for (size_t i = 0; i < rows; ++i) {
    const double t = dt_s * static_cast<double>(i), q = q_end_rad * static_cast<double>(i) / static_cast<double>(rows - 1);
    ts << t << "," << i << ",0,0.06," << 0.01 * t;
    for (int f = 0; f < 2; ++f) ts << "," << (f ? -q : q) << ",0,0," << 0.3 + 0.01 * std::sin(t) << "," << 0.1;
    ts << "\n";
  }
  write(dir + "/timeseries.csv", ts.str());
  write(dir + "/events.jsonl",
        "{\"event\":\"trial_start\",\"t_s\":0}\n"
        "{\"event\":\"phase_start\",\"phase\":\"phase1\",\"t_s\":0.0}\n"
        "{\"event\":\"phase_transition\",\"from\":\"phase1\",\"to\":\"phase2\",\"reason\":\"goal </script> reached\",\"t_s\":" +
            std::to_string(dt_s * static_cast<double>(rows / 2)) + "}\n"
        "{\"event\":\"phase_start\",\"phase\":\"phase2\",\"t_s\":" + std::to_string(dt_s * static_cast<double>(rows / 2)) + "}\n"
        "not json at all\n");
}

TEST(RunReport, EmbedsGeometryPhasesAndEscapedText) {
  TempDir dir;
  write_run(dir.str(), 500, 1e-3, "</script><script>alert('x')</script>");
  const ReportResult r = write_run_report(dir.str());
  EXPECT_EQ(r.path, dir.str() + "/report.html");
  const std::string page = read(r.path);
  EXPECT_EQ(page.size(), r.bytes);
  EXPECT_EQ(count(page, "</script>"), 2u) << "the experiment name must not close a script element";
  EXPECT_THAT(page, HasSubstr("&lt;/script&gt;&lt;script&gt;alert(&#39;x&#39;)"));  // header, escaped
  const json data = embedded_data(page);
  EXPECT_EQ(data["summary"]["experiment"], "</script><script>alert('x')</script>");
  EXPECT_TRUE(data["has_hand"].get<bool>());

  // two phases from events.jsonl, the second ending at the end of the run
  ASSERT_EQ(data["phases"].size(), 2u);
  EXPECT_EQ(data["phases"][0]["phase"], "phase1");
  EXPECT_EQ(data["phases"][0]["reason"], "goal </script> reached");
  EXPECT_NEAR(data["phases"][1]["end_s"].get<double>(), 0.499, 1e-9);
  EXPECT_THAT(r.warnings, ::testing::Contains(HasSubstr("events.jsonl:5")));  // the bad line

  // forward kinematics: at q = 0 the left finger points straight along its base direction
  const HandConfig hand = default_hand();
  const json& pts = data["frames"][0]["fingers"][0]["pts"];
  const double L = hand.left.link_lengths_m[0] + hand.left.link_lengths_m[1] + hand.left.link_lengths_m[2];
  const double th = hand.left.base_W.theta_rad;
  EXPECT_NEAR(pts[0].get<double>(), hand.left.base_W.x_m, 1e-6);
  EXPECT_NEAR(pts[6].get<double>(), hand.left.base_W.x_m + L * std::cos(th), 2e-6);
  EXPECT_NEAR(pts[7].get<double>(), hand.left.base_W.y_m + L * std::sin(th), 2e-6);
  // and the last frame differs (the joints moved)
  const json& last = data["frames"].back()["fingers"][0]["pts"];
  EXPECT_GT(std::abs(last[6].get<double>() - pts[6].get<double>()), 1e-3);

  // the true contour of the default ball (radius 23 mm) is drawn
  const json& contour = data["scene"]["object"]["contour_O"];
  ASSERT_GT(contour.size(), 20u);
  for (const json& p : contour) EXPECT_NEAR(std::hypot(p[0].get<double>(), p[1].get<double>()), 0.023, 1e-5);
  EXPECT_TRUE(data["model"].is_null());  // no object_model.json: "not estimated in this run"
  EXPECT_TRUE(data["tactile"].is_null());
  bool normal_force_plot = false;
  for (const json& p : data["plots"]) normal_force_plot = normal_force_plot || p["id"] == "normal_force";
  EXPECT_TRUE(normal_force_plot);
}

TEST(RunReport, A120SecondRunAt1kHzStaysSmall) {
  TempDir dir;
  write_run(dir.str(), 120001, 1e-3, "long");
  RunReportOptions options;
  const ReportResult r = write_run_report(dir.str(), options);
  EXPECT_LT(r.bytes, 3u * 1024 * 1024) << "a 120 s run at 1 kHz must stay a few MB";
  const json data = embedded_data(read(r.path));
  EXPECT_LE(data["frames"].size(), options.animation_frames);
  EXPECT_GE(data["frames"].size(), options.animation_frames - 5);
  for (const json& p : data["plots"])
    for (const json& s : p["series"]) EXPECT_LE(s["t"].size(), 2 * options.plot_buckets + 2) << p["id"];
  EXPECT_NEAR(data["frames"].back()["t"].get<double>(), 120.0, 1e-9);
}

TEST(RunReport, ObjectModelIsReadTolerantly) {
  TempDir dir;
  write_run(dir.str(), 50, 1e-2, "m");
  write(dir.str() + "/object_model.json",
        R"({"curvature": [{"s_m": 0.01, "kappa_1_m": 43.0, "sigma_1_m": 2.0}, {"s_m": "bad"}, {"kappa_1_m": 1}],
            "features": [{"type": "ridge", "s_m": 0.036, "p_O": [0, 0.026], "height_m": 0.003}],
            "message": "ok"})");
  json data = embedded_data(read(write_run_report(dir.str()).path));
  ASSERT_TRUE(data["model"].is_object());
  ASSERT_EQ(data["model"]["curvature"].size(), 1u);  // the malformed entries are dropped
  EXPECT_EQ(data["model"]["curvature"][0]["kappa_1_m"], 43.0);
  EXPECT_EQ(data["model"]["features"][0]["type"], "ridge");
  EXPECT_FALSE(data["model"].contains("friction"));  // absent: shown as "not estimated"
  EXPECT_EQ(data["model"]["info"]["message"], "ok");

  write(dir.str() + "/object_model.json", "{ not json");
  const ReportResult r = write_run_report(dir.str());
  data = embedded_data(read(r.path));
  EXPECT_TRUE(data["model"].contains("error"));
  EXPECT_THAT(r.warnings, ::testing::Contains(HasSubstr("object_model.json")));
}

TEST(RunReport, TactileFramesAreSampledPerArray) {
  TempDir dir;
  write_run(dir.str(), 1000, 1e-3, "tactile");
  std::ostringstream tc;
  tc << "time_s,tick,sensor,finger,rows,cols,pitch_m,in_contact,centroid_u_m,centroid_v_m,true_contact_u_m,total_force_N";
  for (int k = 0; k < 4; ++k) tc << ",p" << k << "_Pa";
  for (int k = 0; k < 4; ++k) tc << ",true_p" << k << "_Pa";
  tc << "\n";
  for (int i = 0; i < 1000; ++i)
    for (int f = 0; f < 2; ++f) {
      tc << 1e-3 * i << "," << i << ",0," << f << ",2,2,0.002,1,0.0001,nan,0,0.3";
      for (int k = 0; k < 8; ++k) tc << "," << 100 * (k + i % 7);
      tc << "\n";
    }
  write(dir.str() + "/tactile.csv", tc.str());
  RunReportOptions options;
  options.tactile_frames = 50;
  const json data = embedded_data(read(write_run_report(dir.str(), options).path));
  ASSERT_EQ(data["tactile"].size(), 2u);
  for (const json& a : data["tactile"]) {
    EXPECT_EQ(a["rows"], 2);
    EXPECT_LE(a["frames"].size(), 51u);
    EXPECT_GE(a["frames"].size(), 45u);
    EXPECT_EQ(a["frames"][0]["p"].size(), 4u);     // measured pressures only, not the truth
    EXPECT_TRUE(a["frames"][0]["centroid_v_m"].is_null());  // nan -> null
  }
}

TEST(RunReport, MissingInputsAreErrorsNamingTheFile) {
  TempDir dir;
  try {
    write_run_report(dir.str() + "/nope");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.exit_code(), kExitMissingInput);
    EXPECT_THAT(e.what(), HasSubstr("nope"));
  }
  write(dir.str() + "/summary.json", "{\"status\":\"completed\"}");
  try {
    write_run_report(dir.str());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.exit_code(), kExitMissingInput);
    EXPECT_THAT(e.what(), HasSubstr("timeseries.csv"));
  }
  write(dir.str() + "/timeseries.csv", "time_s,a\n0,1\n0.1,x\n");
  EXPECT_THROW(
      {
        try {
          write_run_report(dir.str());
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(), HasSubstr("timeseries.csv:3"));
          throw;
        }
      },
      InputError);
  EXPECT_EQ(detect_directory(dir.str()), DirectoryKind::run);
  TempDir empty;
  EXPECT_THROW(detect_directory(empty.str()), InputError);
}

TEST(RunReport, WithoutConfigStillWritesAPage) {
  TempDir dir;
  write_run(dir.str(), 100, 1e-2, "noconfig");
  fs::remove(dir.str() + "/config.resolved.yaml");
  const ReportResult r = write_run_report(dir.str());
  EXPECT_THAT(r.warnings, ::testing::Contains(HasSubstr("config.resolved.yaml")));
  const json data = embedded_data(read(r.path));
  EXPECT_TRUE(data["scene"].is_null());
  EXPECT_FALSE(data["plots"].empty());
}

// ---- sweep.html --------------------------------------------------------------------------------

std::string write_sweep(const std::string& dir) {
  sweep::SweepSpec spec;
  spec.name = "unit_sweep";
  spec.experiment_path = "/nowhere/hold_ball.yaml";
  spec.base_seed = 1;
  spec.repeats = 2;
  spec.axes.push_back({{"controller.plugin"}, {{"lab.controller.a"}, {"lab.controller.b"}}});
  spec.axes.push_back({{"object.friction_static", "object.friction_kinetic"}, {{"0.5", "0.5"}, {"1.0", "0.8"}}});
  spec.axes.push_back({{"object.radius_m"}, {{"0.02"}, {"0.025"}, {"0.03"}}});
  spec.metrics = {"object_max_drift_m", "not_in_csv"};
  const sweep::Plan plan = sweep::expand(spec);
  write(dir + "/plan.json", sweep::plan_json(plan));
  std::ostringstream csv;
  csv << "id,controller.plugin,object.friction_static,object.friction_kinetic,object.radius_m,repeat,seed,status,"
         "termination_reason,object_max_drift_m,path\n";
  for (const sweep::Point& p : plan.points) {
    csv << p.id;
    for (const std::string& v : p.values) csv << "," << v;
    csv << "," << p.repeat << "," << p.seed << "," << (p.id == 5 ? "failed" : "completed") << ",r,"
        << (p.id == 5 ? "" : std::to_string(0.001 * static_cast<double>(p.id))) << ",points/" << p.id << "\n";
  }
  write(dir + "/summary.csv", csv.str());
  return dir;
}

TEST(SweepReport, AxesRowsAndDefaults) {
  TempDir dir;
  write_sweep(dir.str());
  EXPECT_EQ(detect_directory(dir.str()), DirectoryKind::sweep);
  const ReportResult r = write_sweep_report(dir.str());
  EXPECT_EQ(r.path, dir.str() + "/sweep.html");
  const json data = embedded_data(read(r.path));
  ASSERT_EQ(data["axes"].size(), 3u);
  EXPECT_TRUE(data["axes"][0]["plugin"].get<bool>());
  EXPECT_FALSE(data["axes"][0]["numeric"].get<bool>());
  EXPECT_TRUE(data["axes"][1]["numeric"].get<bool>());
  EXPECT_EQ(data["axes"][1]["values"][1], "1.0 | 0.8");  // a zipped value
  EXPECT_EQ(data["axes"][1]["values"][0], "0.5");
  // default heatmap: the first two numeric axes, skipping the plugin axis
  EXPECT_EQ(data["defaults"]["x"], 1);
  EXPECT_EQ(data["defaults"]["y"], 2);
  EXPECT_EQ(data["defaults"]["metric"], "object_max_drift_m");
  EXPECT_EQ(data["metrics"], json::array({"object_max_drift_m"}));  // the plan's metric not in the CSV is left out
  ASSERT_EQ(data["rows"].size(), 24u);
  // point 7 = grid index 3 (plugin a, friction (0.5,0.5), radius 0.02 is 0; 3 -> a, (1.0,0.8), 0.02), repeat 1
  EXPECT_EQ(data["rows"][7]["axis"], json::array({0, 1, 0}));
  EXPECT_EQ(data["rows"][7]["values"]["object_max_drift_m"], 0.007);
  EXPECT_TRUE(data["rows"][5]["values"]["object_max_drift_m"].is_null());
  EXPECT_EQ(data["rows"][5]["status"], "failed");
}

TEST(SweepReport, OptionsAreChecked) {
  TempDir dir;
  write_sweep(dir.str());
  SweepReportOptions o;
  o.x_axis = "object.radius_m";
  o.y_axis = "0";
  o.metric = "ok";
  json data = embedded_data(read(write_sweep_report(dir.str(), o).path));
  EXPECT_EQ(data["defaults"]["x"], 2);
  EXPECT_EQ(data["defaults"]["y"], 0);
  EXPECT_EQ(data["defaults"]["metric"], "ok");
  o.metric = "no_such_metric";
  try {
    write_sweep_report(dir.str(), o);
    FAIL() << "expected a UsageError";
  } catch (const UsageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("object_max_drift_m"));  // lists what is allowed
  }
  o.metric.clear();
  o.x_axis = "object.nothing";
  EXPECT_THROW(write_sweep_report(dir.str(), o), UsageError);
  fs::remove(dir.str() + "/summary.csv");
  try {
    write_sweep_report(dir.str());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.exit_code(), kExitMissingInput);
    EXPECT_THAT(e.what(), HasSubstr("summary.csv"));
    EXPECT_THAT(e.what(), HasSubstr("sweep merge"));
  }
}

}  // namespace
}  // namespace haptex::report
