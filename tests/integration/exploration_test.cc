// The exploration cycle end to end through the real `haptex` executable: the paper's ball run
// turns the ball a full revolution through cycles driven by measured events, logs every
// transition with its reason, and reports the exploration metrics.
#include "support/csv.h"
#include "support/stick_slip_oracle.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>

namespace haptex::test {
namespace {

const std::string kHaptex = std::string(HAPTEX_BINARY_DIR) + "/bin/haptex";
const std::string kSource = HAPTEX_SOURCE_DIR;

std::vector<nlohmann::json> read_events(const std::string& path) {
  std::vector<nlohmann::json> out;
  std::istringstream in(read_file(path));
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  return out;
}

// `haptex run` of a shipped experiment (path under experiments/) with extra arguments, into a
// temporary run directory that is removed again when the test is done with it.
struct TrialRun {
  std::string dir;
  CommandResult result;
  TrialRun(const std::string& experiment, const std::string& args, const std::string& tag)
      : dir(std::filesystem::temp_directory_path() / ("haptex_explore_" + tag + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(dir);
    result = run_command(kHaptex + " run " + kSource + "/experiments/" + experiment + " --out " + dir + " " + args);
  }
  ~TrialRun() { std::filesystem::remove_all(dir); }
  nlohmann::json summary() const { return nlohmann::json::parse(read_file(dir + "/summary.json")); }
};

// The paper's claim for the ball (§4.1), on the shipped experiment as a user runs it: the cycle
// repeats until the ball has turned a full revolution clockwise, every phase occurs at least
// twice, the fingertips touch at least 95 % of the perimeter, and no grasp is lost. The rotation
// and coverage are measured on the true object (the controller and planner never see it).
TEST(Exploration, BallTurnsAFullRevolutionWithoutLosingTheGrasp) {
  const TrialRun run("paper/ball.yaml", "", "ball");
  ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
  const std::string& dir = run.dir;
  const nlohmann::json s = run.summary();
  EXPECT_EQ(s["status"], "completed") << s.dump(2);
  EXPECT_EQ(s["termination_reason"], "object turned stop_after_rotation_deg and the cycle returned to phase 1");
  EXPECT_LE(s["object_rotation_deg"].get<double>(), -360.0) << "clockwise is negative";
  EXPECT_GE(s["cycles"].get<int>(), 2);
  EXPECT_GE(s["phase_counts"]["phase1"].get<int>(), 2);
  EXPECT_GE(s["phase_counts"]["phase2"].get<int>(), 2);
  EXPECT_GE(s["phase_counts"]["phase3"].get<int>(), 2);
  EXPECT_GE(s["coverage"]["either"].get<double>(), 0.95) << s["coverage"].dump();
  // μs = μk = 1 on every body: nothing can stick and slip, so the ground truth sees no onset
  // (whatever the force-drop detector reports)
  EXPECT_EQ(s["stick_slip_truth"]["left"]["slip_onsets"], 0);
  EXPECT_EQ(s["stick_slip_truth"]["right"]["slip_onsets"], 0);
  // ... and the detector claims none either: its single force drops (start-up transients) are
  // counted as isolated, not reported as stick-slip
  EXPECT_EQ(s["stick_slip_events"]["left"], 0) << s["stick_slip_events"].dump();
  EXPECT_EQ(s["stick_slip_events"]["right"], 0) << s["stick_slip_events"].dump();
  EXPECT_EQ(s["grasp_lost_events"].get<int>(), 0) << s.dump(2);
  // the ball stays where the hand holds it (it rolls in place, it is not pushed off the palm)
  EXPECT_LT(s["object_final_offset_m"].get<double>(), 0.005);
  EXPECT_TRUE(s["grasp_margin_deg"]["hold"].is_object());
  EXPECT_TRUE(s.contains("time_at_joint_limits_s"));

  int transitions = 0;
  for (const nlohmann::json& e : read_events(dir + "/events.jsonl")) {
    // every phase is planned to end in a grasp the model predicts stable (measured: 27-45 deg)
    if (e["event"] == "phase_start") {
      EXPECT_GE(e["predicted_final_margin_deg"].get<double>(), 10.0) << e.dump();
    }
    if (e["event"] != "phase_transition") continue;
    ++transitions;
    EXPECT_FALSE(e["reason"].get<std::string>().empty());
    EXPECT_NE(e["end_event"], "none");
    EXPECT_NE(e["end_event"], "time_limit") << e.dump();  // ended by workspace, stability or goal
  }
  EXPECT_EQ(transitions, s["transitions"].get<int>());

  // What the hand learned from touch (the truth is used only for these scores): the radius
  // within 5 % of 23 mm, no features on the plain ball, the kinetic friction, the model file.
  const nlohmann::json& om = s["object_model"];
  EXPECT_TRUE(om["radius"]["usable"].get<bool>()) << om["radius"].dump();
  EXPECT_NEAR(om["radius"]["estimate_m"].get<double>(), 0.023, 0.05 * 0.023) << om["radius"].dump();
  EXPECT_EQ(om["aligned"]["features"]["detected"].get<int>(), 0) << om["aligned"]["features"].dump();
  EXPECT_NEAR(om["friction"]["mu_k_estimate"].get<double>(), 1.0, 0.05) << om["friction"].dump();
  const nlohmann::json model = nlohmann::json::parse(read_file(dir + "/object_model.json"));
  EXPECT_EQ(model["schema"], "haptex.object_model/1");
  EXPECT_GE(model["coverage"].get<double>(), 0.9);
  EXPECT_TRUE(model["features"].empty()) << model["features"].dump();
  // a smooth ball never blocks the moving finger: it never hops
  const Table t = read_csv(dir + "/timeseries.csv");
  for (const char* hop : {"controller_left_hop", "controller_right_hop"})
    for (double v : t.column(hop)) ASSERT_EQ(v, 0.0) << hop;
}

// A fingertip sliding over a smooth surface sticks and slips only below the critical speed of
// its drive. The moving tip is pulled along the surface by the controller's tangential spring
// (300 N/m) and damped (0.5 N·s/m) as the planner moves its target at the contact speed, and it
// presses with 0.3 N. With μs − μk = 0.2 the closed form of the damped slip
// (support/stick_slip_oracle.h) puts the critical speed at 16.4–17.6 mm/s for a tip of 5–20 g
// (the drive's numbers are read back from the run's config.resolved.yaml).
// On the ball with μk = 0.8 (the ridge ball's coefficients, without the ridge), 20 s each: at
// 10 mm/s, below it, the world's own stick state shows the sliding flat pad sticking and slipping
// (measured: 64 onsets); at 25 mm/s, above it, neither pad does, and the detector reports nothing.
// The slides that stick and slip are the flat pad's re-centring on its contact (the contact stays
// put on the ball while the pad slides under it, at the contact speed): with the contact still
// going round at 10 mm/s but the re-centring at 40 mm/s (exploration.pad_recentre_speed_m_s),
// above the critical speed, no slide sticks and slips either (measured: 0 onsets).
TEST(Exploration, SlidingPadSticksAndSlipsOnlyBelowItsDrivesCriticalSpeed) {
  const double slow = 0.010, fast = 0.025;  // m/s
  const std::string common = "--set object.friction_kinetic=0.8 --set duration_s=20 "
                             "--set exploration.planner.params.contact_speed_m_s=";
  const TrialRun below("paper/ball.yaml", common + "0.010", "speed_below");
  const TrialRun above("paper/ball.yaml", common + "0.025", "speed_above");
  const double recentre = 0.040;  // m/s
  const TrialRun recentred("paper/ball.yaml", common + "0.010 --set exploration.pad_recentre_speed_m_s=0.040",
                           "recentre_above");
  ASSERT_EQ(below.result.exit_code, 0) << below.result.output;
  ASSERT_EQ(above.result.exit_code, 0) << above.result.output;
  ASSERT_EQ(recentred.result.exit_code, 0) << recentred.result.output;
  // the drive as the run resolved it (the controller's defaults, the exploration's press), so
  // the oracle follows them if they change
  const std::string resolved = read_file(below.dir + "/config.resolved.yaml");
  auto resolved_number = [&resolved](const std::string& key) {
    const size_t at = resolved.find(key + ": ");
    EXPECT_NE(at, std::string::npos) << key << " in config.resolved.yaml";
    return at == std::string::npos ? std::nan("") : std::stod(resolved.substr(at + key.size() + 2));
  };
  const double k = resolved_number("tangential_stiffness_N_m"), c = resolved_number("cartesian_damping_N_s_m");
  const double press_N = resolved_number("normal_force_N");
  double v_c_min = 1e9, v_c_max = 0.0;
  for (const double tip_mass_kg : {0.005, 0.01, 0.02}) {
    const test::DampedDrive drive{press_N, k, c / (2.0 * std::sqrt(k * tip_mass_kg)), tip_mass_kg, 0.2};
    v_c_min = std::min(v_c_min, drive.critical_speed_m_s());
    v_c_max = std::max(v_c_max, drive.critical_speed_m_s());
  }
  std::printf("[ critical speed ] k %.0f N/m, c %.2f N s/m, press %.2f N: V_c %.1f-%.1f mm/s\n", k, c, press_N,
              v_c_min * 1e3, v_c_max * 1e3);
  ASSERT_LT(slow, v_c_min / 1.3);
  ASSERT_GT(fast, v_c_max * 1.3);
  ASSERT_GT(recentre, v_c_max * 1.3);
  const nlohmann::json b = below.summary(), a = above.summary();
  EXPECT_EQ(b["status"], "completed") << b.dump(2);
  EXPECT_EQ(a["status"], "completed") << a.dump(2);
  EXPECT_GE(b["stick_slip_truth"]["left"]["stick_slip_onsets"].get<int>(), 20) << b["stick_slip_truth"].dump(2);
  EXPECT_EQ(a["stick_slip_truth"]["left"]["stick_slip_onsets"].get<int>(), 0) << a["stick_slip_truth"].dump(2);
  EXPECT_EQ(a["stick_slip_truth"]["right"]["stick_slip_onsets"].get<int>(), 0) << a["stick_slip_truth"].dump(2);
  EXPECT_EQ(a["stick_slip_events"]["left"], 0) << a["stick_slip_events"].dump();
  EXPECT_EQ(a["stick_slip_events"]["right"], 0) << a["stick_slip_events"].dump();
  const nlohmann::json r = recentred.summary();
  EXPECT_EQ(r["status"], "completed") << r.dump(2);
  EXPECT_EQ(r["stick_slip_truth"]["left"]["stick_slip_onsets"].get<int>(), 0) << r["stick_slip_truth"].dump(2);
  EXPECT_EQ(r["stick_slip_truth"]["right"]["stick_slip_onsets"].get<int>(), 0) << r["stick_slip_truth"].dump(2);
  EXPECT_EQ(r["stick_slip_events"]["left"], 0) << r["stick_slip_events"].dump();
  EXPECT_EQ(r["stick_slip_events"]["right"], 0) << r["stick_slip_events"].dump();
  // the flat pad still slid (from rest) in every phase it moved in
  EXPECT_GE(r["stick_slip_truth"]["left"]["slides_from_rest"].get<int>(), 3) << r["stick_slip_truth"].dump(2);
  // both pads slid in every run: the cycle went on
  EXPECT_GE(b["cycles"].get<int>(), 3);
  EXPECT_GE(a["cycles"].get<int>(), 3);
  EXPECT_GE(r["cycles"].get<int>(), 3);
}

// Joint range against object size (the paper's discussion: finger workspaces are the most
// serious limitation). A 40 mm ball (100 g) on the paper hand: with the paper's 110° joints the
// fingers run out of range within a few cycles and the run ends for want of a stable grasp
// within the workspace (measured: 6.6 s, −14°); the same start with 180° joints keeps turning
// (measured: −63° at 20 s, a full revolution in 108 s, no grasp lost).
TEST(Exploration, JointRangeLimitsTheLargerBall) {
  const TrialRun narrow("paper/ball_40mm.yaml", "--no-report", "ball40_110");
  ASSERT_EQ(narrow.result.exit_code, 0) << narrow.result.output;
  const nlohmann::json n = narrow.summary();
  EXPECT_EQ(n["status"], "terminated") << n.dump(2);
  EXPECT_EQ(n["termination_reason"], "no stable grasp within the workspace");
  const double narrow_deg = n["object_rotation_deg"].get<double>();
  EXPECT_GT(narrow_deg, -30.0);
  const TrialRun wide("paper/ball_40mm_180deg.yaml", "--no-report --set duration_s=20", "ball40_180");
  ASSERT_EQ(wide.result.exit_code, 0) << wide.result.output;
  const nlohmann::json w = wide.summary();
  EXPECT_NE(w["status"], "terminated") << w.dump(2);  // still exploring when the 20 s are up
  EXPECT_LT(w["object_rotation_deg"].get<double>(), narrow_deg - 30.0) << "180° joints get further";
  EXPECT_EQ(w["grasp_lost_events"].get<long>(), 0);
}

// The paper's square (§4.1): rotating about a sharp corner drives a finger to its workspace limit
// before a stable grasp for the next phase exists, and the cycle recovers by skipping that phase
// (transition 4). On the shipped experiment (a 40 mm box model, tracked from the contacts): the
// first phase 1 tips the square onto its palm corner (measured: -25.6 deg on the true body); with
// the square on that corner no grasp of the right finger and the palm holds it (that finger's face
// runs through the corner), so phase 2 ends without a stable grasp for phase 3 and bypasses it;
// the left finger runs into its joint limits; the run ends for want of a stable grasp within the
// workspace, no grasp lost. Every transition 4 is an events.jsonl line with figure2_label 4, and
// summary.json says which ones recovered. With 180 deg joints the same square turns further.
TEST(Exploration, SquareCornerForcesBypassesAndTheCycleRecovers) {
  const TrialRun run("paper/square.yaml", "--no-report", "square");
  ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
  const nlohmann::json s = run.summary();
  EXPECT_EQ(s["status"], "terminated") << s.dump(2);
  EXPECT_EQ(s["termination_reason"], "no stable grasp within the workspace");
  EXPECT_EQ(s["grasp_lost_events"].get<long>(), 0);
  EXPECT_LT(s["phases"][0]["object_rotation_deg"].get<double>(), -20.0) << "phase 1 tips the square onto its corner";
  const nlohmann::json& b = s["bypasses"];
  ASSERT_GE(b["count"].get<int>(), 1) << b.dump(2);
  EXPECT_GE(b["recovered"].get<int>(), 1) << b.dump(2);
  int bypass_lines = 0;
  for (const nlohmann::json& e : read_events(run.dir + "/events.jsonl"))
    if (e["event"] == "phase_transition" && e["figure2_label"] == 4) {
      ++bypass_lines;
      EXPECT_TRUE(e["bypass"].get<bool>());
      EXPECT_LT(e["next_grasp_margin_deg"].get<double>(), 10.0) << "no stable grasp for the next phase: " << e.dump();
    }
  EXPECT_EQ(bypass_lines, b["count"].get<int>());
  // some finger ended at its joint limits (the workspace margin of a phase reached the limit)
  double min_margin_deg = 1e9;
  for (const nlohmann::json& p : s["phases"])
    if (p.contains("min_workspace_margin_deg"))
      for (const nlohmann::json& m : p["min_workspace_margin_deg"]) min_margin_deg = std::min(min_margin_deg, m.get<double>());
  EXPECT_LT(min_margin_deg, 2.0);
  // the box model's pose, tracked from the contacts, stays on the true square (rotation included)
  EXPECT_LT(s["object_model"]["frame_error"]["runner_estimate"]["position_m"].get<double>(), 1e-3);
  EXPECT_LT(std::abs(s["object_model"]["frame_error"]["runner_estimate"]["rotation_deg"].get<double>()), 1.0);

  const TrialRun wide("paper/square_180deg.yaml", "--no-report", "square180");
  ASSERT_EQ(wide.result.exit_code, 0) << wide.result.output;
  const nlohmann::json w = wide.summary();
  EXPECT_LT(w["object_rotation_deg"].get<double>(), s["object_rotation_deg"].get<double>() - 3.0)
      << "180 deg joints turn the square further";
}

// The ridge (3 mm high, 4 mm wide, starting on top of the ball) reaches the right fingertip
// after about 90 degrees of clockwise turning. The round pad touches it beside the contact
// (two patches with different normals) and pushing on would drag the ball back, so the moving
// finger hops over it; the ball turns on past the point where the ridge meets the finger
// (measured: -133 deg in the first 20 s; the whole run ends at -253 deg after 35.7 s, once the
// ridge has rolled over the palm). The flat pad re-centres itself at 40 mm/s, above the critical
// speed, so nothing sticks and slips on the smooth ball (at the contact speed it does: the
// critical-speed test above).
TEST(Exploration, RidgeIsCrossedByHoppingAndTheObjectModelFindsIt) {
  const TrialRun run("paper/ball_ridge.yaml", "--no-report --set duration_s=20", "ridge");
  ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
  const std::string& dir = run.dir;
  const nlohmann::json s = run.summary();
  EXPECT_LE(s["object_rotation_deg"].get<double>(), -110.0) << "the ridge got past the right fingertip";
  const Table t = read_csv(dir + "/timeseries.csv");
  double hop_s = 0.0;
  for (double v : t.column("controller_right_hop")) hop_s += v * 0.01;  // rows every 10 ticks of 1 ms
  EXPECT_GT(hop_s, 0.1) << "the right finger hopped over the ridge";
  // The stick-slip ground truth beside the detector (world friction state, μs 1.0 / μk 0.8): it
  // agrees with its own event lines; both pads slide (from rest) and neither sticks and slips on
  // the smooth ball, and the detector reports nothing.
  const nlohmann::json& truth = s["stick_slip_truth"];
  long onset_lines = 0, stick_slip_lines = 0;
  for (const nlohmann::json& e : read_events(dir + "/events.jsonl"))
    if (e["event"] == "slip_onset_true") {
      ++onset_lines;
      stick_slip_lines += e["stick_slip"].get<bool>() ? 1 : 0;
      if (e["stick_slip"].get<bool>()) {
        EXPECT_LT(e["stick_before_s"].get<double>(), 0.2) << e.dump();
      }
    }
  long onsets = 0, stick_slip = 0;
  for (const char* f : {"left", "right"}) {
    onsets += truth[f]["slip_onsets"].get<long>();
    stick_slip += truth[f]["stick_slip_onsets"].get<long>();
    EXPECT_EQ(truth[f]["stick_slip_onsets"].get<long>(), truth[f]["stick_slip_onsets_near_features"].get<long>() +
                                                             truth[f]["stick_slip_onsets_elsewhere"].get<long>());
    EXPECT_LE(truth[f]["detected_matching_a_true_onset"].get<long>(), truth[f]["detected_events"].get<long>());
    EXPECT_GE(truth[f]["slides_from_rest"].get<long>(), 3) << f;
    EXPECT_LE(truth[f]["stick_slip_onsets_elsewhere"].get<long>(), 1) << truth.dump(1);
    EXPECT_EQ(s["stick_slip_events"][f].get<long>(), 0) << s["stick_slip_events"].dump();
  }
  EXPECT_EQ(onsets, onset_lines);
  EXPECT_EQ(stick_slip, stick_slip_lines);
  // What the hand learned (SCIENCE §2, issue "estimation"): the object model's frame agrees with
  // the truth, so the model has the ridge where it is (within 2 mm, its top centre, mapped with
  // the final poses), with a height and a width; measured 0.25° and 1.7 mm, height 3.05 mm (true
  // 3). Before the builder recognised sliding holders: 29° and no ridge matched.
  const nlohmann::json& om = s["object_model"];
  EXPECT_LT(std::abs(om["frame_error"]["builder"]["rotation_deg"].get<double>()), 3.0) << om["frame_error"].dump();
  EXPECT_LT(om["frame_error"]["builder"]["position_m"].get<double>(), 1e-3);
  const nlohmann::json& matched = om["as_estimated"]["features"]["matched"];
  ASSERT_EQ(matched.size(), 1u) << om["as_estimated"]["features"].dump(1);
  EXPECT_EQ(matched[0]["detected_type"], "ridge");
  EXPECT_LT(matched[0]["localisation_error_m"].get<double>(), 2e-3);
  EXPECT_LT(std::abs(matched[0]["height_error_m"].get<double>()), 1e-3);
  EXPECT_TRUE(std::isfinite(matched[0]["width_error_m"].get<double>()));
  EXPECT_LE(om["as_estimated"]["features"]["detected"].get<int>(), 3);
}

// The dynamic skin sensors (haptex.sensor.dynamic, a stress-rate film and a skin accelerometer
// at each pad's centre) on the ridge run, 12 s: they are last in the sensor list and read only,
// so every column ball_ridge.yaml writes is the same, bit for bit; and the round right pad's
// accelerometer reads more while its contact is within 5 mm of the ridge than elsewhere on the
// ball (measured: 0.83 against 0.25 m/s² RMS, over 328 and 563 sliding ticks).
TEST(Exploration, DynamicSensorsChangeNothingElseAndTheRightPadsAccelerometerReadsTheRidge) {
  const TrialRun plain("paper/ball_ridge.yaml", "--no-report --set duration_s=12", "ridge_plain");
  const TrialRun dynamic("paper/ball_ridge_dynamic.yaml", "--no-report --set duration_s=12", "ridge_dynamic");
  ASSERT_EQ(plain.result.exit_code, 0) << plain.result.output;
  ASSERT_EQ(dynamic.result.exit_code, 0) << dynamic.result.output;
  const Table a = read_csv(plain.dir + "/timeseries.csv"), b = read_csv(dynamic.dir + "/timeseries.csv");
  ASSERT_EQ(a.rows.size(), b.rows.size());
  size_t dynamic_columns = 0;
  for (const std::string& c : b.columns) dynamic_columns += c.find("_skin_accel_") != std::string::npos ? 1 : 0;
  EXPECT_EQ(dynamic_columns, 4u);  // measured and true, per finger
  for (const std::string& c : a.columns) {
    const std::vector<double> x = a.column(c), y = b.column(c);
    for (size_t i = 0; i < x.size(); ++i)
      if (!(x[i] == y[i] || (std::isnan(x[i]) && std::isnan(y[i])))) {
        ADD_FAILURE() << c << " differs at row " << i << ": " << x[i] << " vs " << y[i];
        break;
      }
  }
  const nlohmann::json summary = dynamic.summary();
  const nlohmann::json& d = summary["dynamic_sensors"];
  ASSERT_TRUE(d.contains("right")) << d.dump(1);
  const nlohmann::json& right = d["right"];
  ASSERT_GT(right["ticks_near_features"].get<long>(), 100) << right.dump(1);
  ASSERT_GT(right["ticks_elsewhere"].get<long>(), 100) << right.dump(1);
  EXPECT_GT(right["skin_accel_rms_near_features_m_s2"].get<double>(),
            1.5 * right["skin_accel_rms_elsewhere_m_s2"].get<double>())
      << right.dump(1);
  EXPECT_FALSE(plain.summary().contains("dynamic_sensors"));
}

// The radius estimate's spread over seeds against the SCIENCE.md §2.4 limit the estimator
// predicts for the samples, arc and noise model it used. Only the tactile noise differs between
// seeds (the controller does not read the arrays, so the physics is the same), and the noise
// model assumes 50 µm per contact point while the array's own noise moves its centroid by about
// 17 µm rms: the spread should come out near 0.35 of the prediction (measured: 0.020 against
// 0.056 1/m over seeds 1-5). It must be below the limit, and not zero (the seed reaches the fit).
TEST(Exploration, RadiusSpreadOverSeedsIsWithinTheStatisticalLimit) {
  std::vector<double> kappa_1_m;
  double predicted_sigma_1_m = 0.0;
  for (int seed = 1; seed <= 5; ++seed) {
    const TrialRun run("paper/ball.yaml", "--no-report --set duration_s=25 --seed " + std::to_string(seed),
                       "seeds_" + std::to_string(seed));
    ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
    const nlohmann::json s = run.summary();
    const nlohmann::json& radius = s["object_model"]["radius"];
    ASSERT_TRUE(radius["usable"].get<bool>()) << radius.dump();
    EXPECT_NEAR(radius["estimate_m"].get<double>(), 0.023, 0.05 * 0.023);
    kappa_1_m.push_back(radius["curvature_1_m"].get<double>());
    predicted_sigma_1_m += radius["curvature_predicted_sigma_1_m"].get<double>() / 5.0;
  }
  double mean = 0.0, var = 0.0;
  for (double k : kappa_1_m) mean += k / 5.0;
  for (double k : kappa_1_m) var += (k - mean) * (k - mean) / 4.0;
  const double spread_1_m = std::sqrt(var);
  EXPECT_LT(spread_1_m, 1.2 * predicted_sigma_1_m) << "spread " << spread_1_m << " 1/m";
  EXPECT_GT(spread_1_m, 0.15 * predicted_sigma_1_m) << "spread " << spread_1_m << " 1/m";
}

// Rolling alone wears the round fingertip out: with the pure-rolling planner the right contact
// walks along the tip's arc every cycle until no phase 1 can be planned, and the ball turns far
// less than with the paper's heuristic (which slides the tip back to its preferred orientation).
TEST(Exploration, PureRollingPlannerGetsLessFarThanTheHeuristic) {
  const TrialRun run("paper/ball.yaml",
                     "--no-report --set duration_s=40 --set exploration.planner.plugin=haptex.planner.pure_rolling",
                     "rolling");
  ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
  const nlohmann::json s = run.summary();
  EXPECT_GT(s["object_rotation_deg"].get<double>(), -180.0) << s.dump(2);
}

// The joint-space baseline (IK of the same targets + joint PD, no force feedback) against the
// impedance controller on the same ball: it runs the cycle but cannot keep the grasp through the
// phase changes (measured: phase 1 turns the ball 8 deg of the planned 15, phases 2 and 3 push it
// back, terminated after 2.7 s at +12 deg), where the impedance controller turns a revolution.
TEST(Exploration, JointSpaceBaselineGetsFarLessFarThanTheImpedanceController) {
  const TrialRun run("paper/ball.yaml", "--no-report --set controller.plugin=haptex.controller.joint_pd", "jointpd");
  ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
  const nlohmann::json s = run.summary();
  EXPECT_EQ(s["status"], "terminated") << s.dump(2);
  EXPECT_LT(std::abs(s["object_rotation_deg"].get<double>()), 90.0);
  EXPECT_GE(s["phase_counts"]["phase1"].get<int>(), 1);
  EXPECT_GE(s["phase_counts"]["phase2"].get<int>(), 1);
}

TEST(Exploration, PlainTrialHasNoExplorationSection) {
  const TrialRun run("hold_ball.yaml", "--set duration_s=0.05", "plain");
  ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
  const std::string& dir = run.dir;
  EXPECT_EQ(read_file(dir + "/config.resolved.yaml").find("exploration"), std::string::npos);
}

}  // namespace
}  // namespace haptex::test
