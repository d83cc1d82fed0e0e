// The reports in a real browser: runs short real experiments and a small sweep with the real
// haptex binary, then opens report.html and sweep.html in headless Chromium. The pages' own
// self-test (URL fragment #selftest) moves the animation slider and checks that the drawn finger
// outlines changed, presses play, sorts the sweep table; this test reads its verdict from the
// dumped DOM, counts the page's elements against the run's own files, requires a console free of
// errors, and takes screenshots (kept in the build folder for people to look at).
// Chromium missing is a failure, not a skip: tools/deps.txt lists it and tools/setup installs it.
#include "support/csv.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace haptex {
namespace {

namespace fs = std::filesystem;
using test::read_file;
using test::run_command;

const std::string kHaptex = std::string(HAPTEX_BINARY_DIR) + "/bin/haptex";
const std::string kSource = HAPTEX_SOURCE_DIR;
// Screenshots stay in the build tree after the test, for a person to look at.
const std::string kShots = std::string(HAPTEX_BINARY_DIR) + "/tests/report/screenshots";

std::string quote(const std::string& s) { return "'" + s + "'"; }

std::string find_chromium() {
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    const test::CommandResult r = run_command(std::string("command -v ") + name);
    if (r.exit_code == 0 && !r.output.empty()) return r.output.substr(0, r.output.find('\n'));
  }
  return "";
}

class BrowserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    chromium_ = find_chromium();
    ASSERT_FALSE(chromium_.empty()) << "chromium not found: the report tests need a real browser (Debian package "
                                       "'chromium', listed in tools/deps.txt; run tools/setup)";
    dir_ = (fs::temp_directory_path() / ("haptex_report_browser_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name())).string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::create_directories(kShots);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);  // kept on failure, to look at
  }

  struct Page {
    std::string dom;
    std::string log;  // chromium's stderr
  };
  // Loads `file` (+ fragment) with virtual time, returns the DOM after the scripts ran.
  Page load(const std::string& file, const std::string& fragment) {
    const std::string profile = dir_ + "/profile-" + std::to_string(loads_++);
    const std::string out = dir_ + "/dom.html", err = dir_ + "/chromium.log";
    const std::string cmd = quote(chromium_) + " --headless --no-sandbox --disable-gpu --no-first-run --user-data-dir=" +
                            quote(profile) + " --enable-logging=stderr --v=0 --virtual-time-budget=5000 --dump-dom " +
                            quote("file://" + file + fragment) + " > " + quote(out) + " 2> " + quote(err);
    const test::CommandResult r = run_command(cmd);
    EXPECT_EQ(r.exit_code, 0) << cmd << "\n" << r.output << read_file(err);
    return {read_file(out), read_file(err)};
  }
  void screenshot(const std::string& file, const std::string& png) {
    const std::string profile = dir_ + "/profile-" + std::to_string(loads_++);
    const std::string cmd = quote(chromium_) + " --headless --no-sandbox --disable-gpu --no-first-run --hide-scrollbars --user-data-dir=" +
                            quote(profile) + " --virtual-time-budget=3000 --window-size=1400,2000 --screenshot=" +
                            quote(png) + " " + quote("file://" + file) + " 2>/dev/null";
    const test::CommandResult r = run_command(cmd);
    ASSERT_EQ(r.exit_code, 0) << cmd << "\n" << r.output;
    const std::string bytes = read_file(png);
    ASSERT_GT(bytes.size(), 24u) << png;
    ASSERT_EQ(bytes.substr(1, 3), "PNG");
    auto be32 = [&](size_t at) {
      return (static_cast<unsigned>(static_cast<unsigned char>(bytes[at])) << 24) |
             (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
             (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
             static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 3]));
    };
    EXPECT_EQ(be32(16), 1400u);
    EXPECT_EQ(be32(20), 2000u);
    // an empty or unstyled page compresses to a few kB; the report's first screen has figures
    EXPECT_GT(bytes.size(), 60u * 1024) << png << " looks blank";
  }

  // The page reported no error to the console and its self-test passed.
  void expect_clean_pass(const Page& page, const std::string& what) {
    std::istringstream log(page.log);
    for (std::string line; std::getline(log, line);) {
      EXPECT_EQ(line.find(":CONSOLE"), std::string::npos) << what << ": console output: " << line;
      EXPECT_EQ(line.find("Uncaught"), std::string::npos) << what << ": " << line;
    }
    std::smatch m;
    ASSERT_TRUE(std::regex_search(page.dom, m, std::regex("<div id=\"selftest\" data-status=\"([a-z]+)\">([^<]*)</div>")))
        << what << ": the self-test did not report (did the page script run?)";
    EXPECT_EQ(m[1].str(), "pass") << what << ": " << m[2].str();
  }

  std::string chromium_, dir_;
  int loads_ = 0;
};

size_t count(const std::string& haystack, const std::string& needle) {
  size_t n = 0;
  for (size_t p = haystack.find(needle); p != std::string::npos; p = haystack.find(needle, p + 1)) ++n;
  return n;
}

TEST_F(BrowserTest, ExplorationRunReport) {
  const std::string run = dir_ + "/run";
  const test::CommandResult r = run_command(quote(kHaptex) + " run " + quote(kSource + "/experiments/paper/ball.yaml") +
                                            " --set duration_s=4 --out " + quote(run));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(run + "/report.html")) << "haptex run writes the report itself\n" << r.output;

  // the phases the run logged, counted from its own event log
  size_t phases = 0;
  std::istringstream events(read_file(run + "/events.jsonl"));
  for (std::string line; std::getline(events, line);)
    if (nlohmann::json::parse(line).value("event", "") == "phase_start") ++phases;
  ASSERT_GE(phases, 2u) << "a 4 s exploration runs through several phases";

  const Page page = load(run + "/report.html", "#selftest");
  expect_clean_pass(page, "report.html");
  EXPECT_EQ(count(page.dom, "class=\"phase-panel\""), phases);
  EXPECT_NE(page.dom.find("id=\"anim-slider\""), std::string::npos);
  EXPECT_NE(page.dom.find("id=\"anim-play\""), std::string::npos);
  EXPECT_NE(page.dom.find("id=\"plot-normal_force\""), std::string::npos);
  EXPECT_NE(page.dom.find("id=\"plot-tangential_force\""), std::string::npos);
  EXPECT_NE(page.dom.find("id=\"plot-rotation\""), std::string::npos);
  EXPECT_NE(page.dom.find("id=\"plot-grasp_margin\""), std::string::npos);
  EXPECT_NE(page.dom.find("id=\"plot-curvature\""), std::string::npos);
  EXPECT_NE(page.dom.find("not estimated in this run"), std::string::npos) << "no object_model.json yet";
  EXPECT_GT(count(page.dom, "class=\"contact\""), 0u) << "contact points are drawn";
  // the planner's circle model at the estimated pose
  EXPECT_TRUE(std::regex_search(page.dom, std::regex("<circle[^>]*class=\"model\"")));
  screenshot(run + "/report.html", kShots + "/exploration_report.png");
}

// An ellipse (or box) planner model is drawn as its outline at the estimated pose, turned by the
// estimated orientation, not as a circle: the mustard bottle's 89 x 50 mm ellipse.
TEST_F(BrowserTest, AnEllipseModelIsDrawnAsItsOutline) {
  const std::string run = dir_ + "/run";
  const test::CommandResult r = run_command(quote(kHaptex) + " run " +
                                            quote(kSource + "/experiments/meshes/explore_mustard_bottle.yaml") +
                                            " --set duration_s=0.6 --out " + quote(run));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Page page = load(run + "/report.html", "#selftest");
  expect_clean_pass(page, "report.html");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(page.dom, m, std::regex("<path d=\"(M[^\"]*Z)\"[^>]*class=\"model\""))) << "no model outline";
  EXPECT_EQ(count(m[1].str(), "L"), 71u) << "72 points round the ellipse";
  EXPECT_FALSE(std::regex_search(page.dom, std::regex("<circle[^>]*class=\"model\"")));
  screenshot(run + "/report.html", kShots + "/ellipse_model_report.png");
}

// The ridge run's stick-slip, as Fig. 4 marks it on the force trace: every detected event and
// every true slip onset of events.jsonl is drawn on the tangential-force plot (the self-test
// counts them against the data), and the events table explains the true ones. The run is
// ball_ridge_dynamic.yaml (the same physics, with the dynamic skin sensors), so the page also
// plots their stress rate and skin acceleration; its flat pad re-centres at the contact speed
// here, below the critical speed, so that it sticks and slips on the smooth ball.
TEST_F(BrowserTest, StickSlipIsMarkedOnTheTangentialForcePlot) {
  const std::string run = dir_ + "/run";
  const test::CommandResult r = run_command(quote(kHaptex) + " run " + quote(kSource + "/experiments/paper/ball_ridge_dynamic.yaml") +
                                            " --set duration_s=7 --set exploration.pad_recentre_speed_m_s=0 --out " + quote(run));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  size_t detected = 0, onsets = 0;
  std::istringstream events(read_file(run + "/events.jsonl"));
  for (std::string line; std::getline(events, line);) {
    const std::string kind = nlohmann::json::parse(line).value("event", "");
    detected += kind == "stick_slip" ? 1 : 0;
    onsets += kind == "slip_onset_true" ? 1 : 0;
  }
  ASSERT_GT(detected, 0u) << "the flat pad sticks and slips on the ball at about 6.2-6.8 s";
  ASSERT_GT(onsets, detected);
  const Page page = load(run + "/report.html", "#selftest");
  expect_clean_pass(page, "ridge report.html");
  EXPECT_EQ(count(page.dom, "class=\"mark-detected\""), detected);
  EXPECT_EQ(count(page.dom, "class=\"mark-true\""), onsets);
  EXPECT_NE(page.dom.find("broke loose (world friction state, ground truth)"), std::string::npos);
  EXPECT_NE(page.dom.find("id=\"plot-stress_rate\""), std::string::npos);
  EXPECT_NE(page.dom.find("id=\"plot-skin_accel\""), std::string::npos);
  screenshot(run + "/report.html", kShots + "/ridge_report.png");
}

TEST_F(BrowserTest, TactileRunReportAndRebuild) {
  const std::string run = dir_ + "/run";
  test::CommandResult r = run_command(quote(kHaptex) + " run " + quote(kSource + "/experiments/hold_ball_tactile.yaml") +
                                      " --set duration_s=0.5 --out " + quote(run) + " --no-report");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(run + "/report.html")) << "--no-report";
  r = run_command(quote(kHaptex) + " report " + quote(run));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(run + "/report.html"), std::string::npos) << r.output;
  const Page page = load(run + "/report.html", "#selftest");
  expect_clean_pass(page, "tactile report.html");
  EXPECT_NE(page.dom.find("tactile frame picker changes the image"), std::string::npos) << "tactile section checked";
  EXPECT_EQ(count(page.dom, "class=\"phase-panel\""), 1u) << "a hold has no phases: one whole-trial panel";
  EXPECT_GE(count(page.dom, "class=\"tactile-image\""), 4u);
  screenshot(run + "/report.html", kShots + "/tactile_report.png");
}

TEST_F(BrowserTest, SweepReportWithAPluginAxis) {
  const std::string file = dir_ + "/sweep.yaml", sweep = dir_ + "/sweep";
  std::ofstream(file) << "name: report_browser_test\n"
                         "experiment: " << kSource << "/experiments/hold_ball.yaml\n"
                         "base_seed: 3\nrepeats: 2\nset: {duration_s: 0.2}\n"
                         "axes:\n"
                         "  - {key: controller.plugin, values: [haptex.controller.hold_impedance]}\n"
                         "  - {key: object.mass_kg, values: [0.02, 0.03]}\n"
                         "  - keys: [object.friction_static, object.friction_kinetic]\n"
                         "    values: [[0.5, 0.5], [1.0, 1.0]]\n"
                         "metrics: [object_max_drift_m, hold.force_balance_rel_error]\n";
  test::CommandResult r = run_command(quote(kHaptex) + " sweep plan " + quote(file) + " --out " + quote(sweep));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command(quote(kHaptex) + " sweep run " + quote(sweep) + " --jobs 2 --progress quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command(quote(kHaptex) + " sweep merge " + quote(sweep));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(sweep + "/sweep.html")) << "merge writes sweep.html\n" << r.output;
  const Page page = load(sweep + "/sweep.html", "#selftest");
  expect_clean_pass(page, "sweep.html");
  EXPECT_EQ(count(page.dom, "class=\"cell\""), 4u) << "mass x friction";
  EXPECT_EQ(count(page.dom, "class=\"compare-group\""), 1u) << "one plugin choice";
  EXPECT_EQ(count(page.dom, "href=\"points/"), 8u) << "every point links to its report";
  screenshot(sweep + "/sweep.html", kShots + "/sweep_report.png");

  // choosing the heatmap from the command line; a wrong metric is a usage error naming it
  r = run_command(quote(kHaptex) + " report " + quote(sweep) + " --metric ok --x object.mass_kg --y 2");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  r = run_command(quote(kHaptex) + " report " + quote(sweep) + " --metric nothing_like_it");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("nothing_like_it"), std::string::npos) << r.output;
}

// Not a browser test: the command's errors for directories it cannot report on.
TEST(ReportCommand, BadInputNamesTheFile) {
  const std::string dir_ = (fs::temp_directory_path() / ("haptex_report_cli_" + std::to_string(::getpid()))).string();
  fs::remove_all(dir_);
  fs::create_directories(dir_);
  test::CommandResult r = run_command(quote(kHaptex) + " report " + quote(dir_ + "/missing"));
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find(dir_ + "/missing"), std::string::npos) << r.output;
  fs::create_directories(dir_ + "/half");
  std::ofstream(dir_ + "/half/summary.json") << "{\"status\": \"completed\"}";
  r = run_command(quote(kHaptex) + " report " + quote(dir_ + "/half"));
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("timeseries.csv"), std::string::npos) << r.output;
  fs::create_directories(dir_ + "/sweepish");
  std::ofstream(dir_ + "/sweepish/plan.json") << "{}";
  r = run_command(quote(kHaptex) + " report " + quote(dir_ + "/sweepish"));
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("plan.json"), std::string::npos) << r.output;
  fs::remove_all(dir_);
}

}  // namespace
}  // namespace haptex
