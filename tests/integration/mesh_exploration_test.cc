// The exploration cycle on the shared YCB scans (experiments/meshes/explore_*.yaml) through the
// real `haptex` executable, asserting what the runs achieve on the true object (the rotation and
// coverage are measured on the truth; the controller and planner only see a circle model). Also
// checks that the shipped initial joint angles put both pads on the object's true section: they
// come from place_tip_on_contour (kinematics/placement.h), not from trial and error.
#include "support/csv.h"

#include "experiment/experiment.h"
#include "kinematics/placement.h"
#include "objects/objects.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <unistd.h>

namespace haptex::test {
namespace {

const std::string kHaptex = std::string(HAPTEX_BINARY_DIR) + "/bin/haptex";
const std::string kSource = HAPTEX_SOURCE_DIR;

std::string experiment(const std::string& object) {
  return kSource + "/experiments/meshes/explore_" + object + ".yaml";
}

// Runs the shipped experiment (with `extra` overrides) and returns its summary.json.
nlohmann::json run_summary(const std::string& object, const std::string& extra = "") {
  const std::string dir = std::filesystem::temp_directory_path() /
                          ("haptex_mesh_explore_" + object + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const CommandResult r = run_command(kHaptex + " run " + experiment(object) + " --out " + dir + " " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json s = nlohmann::json::parse(read_file(dir + "/summary.json"));
  std::filesystem::remove_all(dir);
  return s;
}


// Both pads start on the true section (0.5 mm preload, facing the surface), joints inside limits:
// the shipped angles are what the placement gives (0.2 mm samples, margin ≥ 40° preferred,
// contact normal near 10° below horizontal: a lifting grasp; the bottle's right pad near 15° above
// it, as its file says).
TEST(MeshExploration, InitialJointsPutBothPadsOnTheTrueSection) {
  for (const std::string object : {"tomato_soup_can", "foam_brick_side", "mustard_bottle", "banana"}) {
    SCOPED_TRACE(object);
    const ExperimentConfig cfg = load_experiment(experiment(object));
    const ObjectConfig& obj = cfg.scene.object;
    std::vector<Vec2> p, n;
    true_contour_W(obj, 2e-4, p, n);
    for (int side = 0; side < 2; ++side) {
      const FingerConfig& fc = side == 0 ? cfg.scene.hand.left : cfg.scene.hand.right;
      const haptex_finger_state f = finger_state_at_mid_range(fc);
      TipPlacementOptions o;
      const double e = deg_to_rad(object == "mustard_bottle" && side == 1 ? 15.0 : -10.0);
      o.preferred_normal_W = side == 0 ? Vec2{-std::cos(e), std::sin(e)} : Vec2{std::cos(e), std::sin(e)};
      o.max_normal_deviation_deg = 30.0;
      o.preload_m = 0.0005;
      o.min_joint_margin_deg = 40.0;
      const TipPlacement r = place_tip_on_contour(f, p, n, o);
      ASSERT_TRUE(r.found);
      for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(fc.initial_joint_deg[j], rad_to_deg(r.ik.q_rad[j]), 1e-6) << (side ? "right" : "left") << " joint " << j;
      // independently of the search: the shipped angles' tip is 0.5 mm inside the true section
      kinematics::JointVector q{};
      for (int j = 0; j < 3; ++j) q[j] = deg_to_rad(fc.initial_joint_deg[j]);
      const haptex_pose2 X = kinematics::tip_pose_W(f, q);
      double d_min = std::numeric_limits<double>::infinity();
      for (const Vec2& pt : p) d_min = std::min(d_min, std::hypot(pt.x - X.x_m, pt.y - X.y_m));
      EXPECT_NEAR(d_min, 0.0005, 0.0003) << (side ? "right" : "left");
    }
  }
}

// The end-on brick is the paper's square scaled by 1.35, hand and initial joints alike (see its
// file), so its angles are the square's, not a placement's. The square's pads start 0.3 mm inside
// its faces; the brick's start 1.3 and 1.6 mm off its scanned faces, which lie that much inside
// the section's bounding box at the pads' height (1.35 x 20 mm from the centre less the scaled
// 0.3 mm); the start-up phase (0.25 s) closes that gap before phase 1.
TEST(MeshExploration, TheEndOnBrickStartsWithThePaperSquaresGraspScaled) {
  const ExperimentConfig brick = load_experiment(experiment("foam_brick"));
  const ExperimentConfig square = load_experiment(kSource + "/experiments/paper/square.yaml");
  // signed distance of each pad centre from the true section (> 0 outside), per side
  auto pad_gaps = [](const ExperimentConfig& cfg) {
    std::vector<Vec2> p, n;
    true_contour_W(cfg.scene.object, 2e-4, p, n);
    std::array<double, 2> gap{};
    for (int side = 0; side < 2; ++side) {
      const FingerConfig& f = side == 0 ? cfg.scene.hand.left : cfg.scene.hand.right;
      kinematics::JointVector q{};
      for (int j = 0; j < 3; ++j) q[j] = deg_to_rad(f.initial_joint_deg[j]);
      const haptex_pose2 X = kinematics::tip_pose_W(finger_state_at_mid_range(f), q);
      size_t nearest = 0;
      for (size_t i = 0; i < p.size(); ++i)
        if (std::hypot(p[i].x - X.x_m, p[i].y - X.y_m) < std::hypot(p[nearest].x - X.x_m, p[nearest].y - X.y_m)) nearest = i;
      gap[side] = (X.x_m - p[nearest].x) * n[nearest].x + (X.y_m - p[nearest].y) * n[nearest].y;
    }
    return gap;
  };
  const std::array<double, 2> brick_gap = pad_gaps(brick), square_gap = pad_gaps(square);
  for (int side = 0; side < 2; ++side) {
    SCOPED_TRACE(side ? "right" : "left");
    const FingerConfig& fb = side == 0 ? brick.scene.hand.left : brick.scene.hand.right;
    const FingerConfig& fs = side == 0 ? square.scene.hand.left : square.scene.hand.right;
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(fb.initial_joint_deg[j], fs.initial_joint_deg[j]);
      EXPECT_NEAR(fb.link_lengths_m[j], 1.35 * fs.link_lengths_m[j], 1e-12);
    }
    EXPECT_NEAR(fb.base_W.x_m, 1.35 * fs.base_W.x_m, 1e-12);
    EXPECT_NEAR(fb.base_W.y_m, 1.35 * fs.base_W.y_m, 1e-12);
    RecordProperty(side ? "right_pad_gap_m" : "left_pad_gap_m", std::to_string(brick_gap[side]));
    RecordProperty(side ? "square_right_pad_gap_m" : "square_left_pad_gap_m", std::to_string(square_gap[side]));
    EXPECT_LT(square_gap[side], 0.0);
    EXPECT_GT(brick_gap[side], 0.0005);
    EXPECT_LT(brick_gap[side], 0.002);
  }
}

// The can (66 mm, 349 g, its real mass) goes through repeated cycles: in 20 s simulated every
// phase several times and the can turns clockwise well past a quarter turn (measured on the true
// body), with most of its perimeter touched.
TEST(MeshExploration, TomatoSoupCanTurnsThroughRepeatedCycles) {
  const nlohmann::json s = run_summary("tomato_soup_can", "--set duration_s=20");
  EXPECT_GE(s["phase_counts"]["phase1"].get<int>(), 5) << s["phase_counts"].dump();
  EXPECT_GE(s["phase_counts"]["phase2"].get<int>(), 5) << s["phase_counts"].dump();
  EXPECT_GE(s["phase_counts"]["phase3"].get<int>(), 5) << s["phase_counts"].dump();
  EXPECT_GE(s["cycles"].get<int>(), 5);
  EXPECT_LE(s["object_rotation_deg"].get<double>(), -60.0) << "clockwise is negative";
  EXPECT_GE(s["coverage"]["either"].get<double>(), 0.5) << s["coverage"].dump();
}

// The banana, long and thin (196 mm, 33 mm across where it is held), standing on its end: as the
// paper predicts for such objects the cycle ends for want of a stable grasp within the workspace,
// early and with little rotation.
TEST(MeshExploration, BananaEndsForWantOfAStableGrasp) {
  const nlohmann::json s = run_summary("banana");
  EXPECT_EQ(s["status"], "terminated") << s.dump(2);
  EXPECT_EQ(s["termination_reason"], "no stable grasp within the workspace");
  EXPECT_LT(std::abs(s["object_rotation_deg"].get<double>()), 20.0);
  EXPECT_LT(s["sim_time_s"].get<double>(), 5.0);
  // the pads touch the banana 3-8 mm outside its section at z = 0: only the outline of the pads'
  // slab puts their contacts on the truth, so coverage counts them (0 with the z = 0 section)
  EXPECT_GT(s["coverage"]["either"].get<double>(), 0.01) << s["coverage"].dump();
}

// The end-on brick behaves as the paper reports for its square (§4.1): the first phase 1 pivots
// it onto its palm corner by about the planned 25°; on that corner no stable grasp for phase 3
// exists, so phase 2 bypasses it (transition 4) and the cycle recovers at least once, until the
// workspace has no stable grasp left. The rotation is measured on the true body.
TEST(MeshExploration, EndOnFoamBrickPivotsOntoItsCornerAndBypassesLikeThePapersSquare) {
  const nlohmann::json s = run_summary("foam_brick");
  EXPECT_EQ(s["status"], "terminated") << s.dump(2);
  EXPECT_EQ(s["termination_reason"], "no stable grasp within the workspace");
  const nlohmann::json& first = s["phases"][0];
  EXPECT_EQ(first["phase"], "phase1");
  EXPECT_EQ(first["end_event"], "goal_reached");
  EXPECT_NEAR(first["object_rotation_deg"].get<double>(), -25.0, 5.0) << first.dump();
  EXPECT_GE(s["bypasses"]["count"].get<int>(), 2) << s["bypasses"].dump();
  EXPECT_GE(s["bypasses"]["recovered"].get<int>(), 1) << s["bypasses"].dump();
  EXPECT_EQ(s["phase_counts"]["phase3"].get<int>(), 0) << s["phase_counts"].dump();
  EXPECT_EQ(s["grasp_lost_events"].get<int>(), 0);
  EXPECT_LT(s["object_rotation_deg"].get<double>(), -20.0);
  EXPECT_GT(s["object_rotation_deg"].get<double>(), -40.0);
}

// What the side-lying brick and the bottle achieve now (not yet the paper's behaviour; see the
// experiment files): the 28 g brick, 20° off its face, is thrown out of the grasp within the first
// cycle; the 603 g oval bottle is rolled on the palm by phase 1 onto a flat of its section, 14° on,
// and no stable grasp is left to go on from there.
TEST(MeshExploration, SideLyingFoamBrickIsLostInTheFirstCycle) {
  const nlohmann::json s = run_summary("foam_brick_side");
  EXPECT_EQ(s["status"], "terminated") << s.dump(2);
  EXPECT_EQ(s["termination_reason"], "no stable grasp within the workspace");
  EXPECT_LE(s["cycles"].get<int>(), 1);
  EXPECT_GE(s["grasp_lost_events"].get<int>(), 1);
}

// The ellipse model's first phase 1 rolls the bottle on the palm onto the flat of its section at
// 14° (13.6-16.6° over the shipped file's hold-force x mass ensemble), short of the 33° planned,
// and ends at the right finger's workspace; nothing later turns it further.
TEST(MeshExploration, MustardBottleRollsOntoItsFlatInPhaseOne) {
  const nlohmann::json s = run_summary("mustard_bottle", "--set duration_s=5");
  const nlohmann::json& first = s["phases"].at(0);
  EXPECT_EQ(first["phase"], "phase1") << s.dump(2);
  EXPECT_NEAR(first["planned_rotation_deg"].get<double>(), -33.0, 0.5);
  EXPECT_EQ(first["end_event"], "workspace_limit");
  EXPECT_GT(-first["object_rotation_deg"].get<double>(), 12.0);
  EXPECT_LT(-first["object_rotation_deg"].get<double>(), 18.0);
  EXPECT_EQ(s["status"], "terminated");
  EXPECT_EQ(s["termination_reason"], "no stable grasp within the workspace");
  EXPECT_EQ(s["cycles"].get<int>(), 0);
}

}  // namespace
}  // namespace haptex::test

namespace haptex::test {
namespace {

// `haptex place` is how a user gets those angles for a new object: it prints the hand keys, the
// same numbers the shipped experiment holds; an object out of reach is exit 4 naming the finger.
TEST(PlaceCommand, PrintsTheShippedInitialJointsAndRefusesAnUnreachableObject) {
  const CommandResult r = run_command(kHaptex + " place " + experiment("tomato_soup_can"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const ExperimentConfig cfg = load_experiment(experiment("tomato_soup_can"));
  for (const FingerConfig* fc : {&cfg.scene.hand.left, &cfg.scene.hand.right}) {
    const std::string key = "initial_joint_deg: [";
    const size_t at = r.output.find(key, fc == &cfg.scene.hand.left ? 0 : r.output.find("right:"));
    ASSERT_NE(at, std::string::npos) << r.output;
    std::istringstream in(r.output.substr(at + key.size()));
    for (int j = 0; j < 3; ++j) {
      double v = 0;
      char sep = 0;
      in >> v >> sep;
      EXPECT_NEAR(v, fc->initial_joint_deg[j], 1e-9) << r.output;
    }
  }
  const CommandResult far = run_command(kHaptex + " place " + experiment("tomato_soup_can") + " --set object.X_WO.x_m=0.3");
  EXPECT_EQ(far.exit_code, 4) << far.output;
  EXPECT_NE(far.output.find("the left finger reaches no point"), std::string::npos) << far.output;
}

}  // namespace
}  // namespace haptex::test
