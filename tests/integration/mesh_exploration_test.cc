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

// The finger state the world reports for a finger config (world.cc), at mid-range.
haptex_finger_state finger_state_of(const FingerConfig& fc) {
  haptex_finger_state s{};
  s.X_WB = {fc.base_W.x_m, fc.base_W.y_m, fc.base_W.theta_rad};
  for (int j = 0; j < 3; ++j) {
    s.link_length_m[j] = fc.link_lengths_m[j];
    s.link_mass_kg[j] = fc.link_masses_kg[j];
    s.link_com_m[j] = 0.5 * fc.link_lengths_m[j];
    s.q_min_rad[j] = deg_to_rad(fc.joint_min_deg[j]);
    s.q_max_rad[j] = deg_to_rad(fc.joint_max_deg[j]);
    s.q_rad[j] = 0.5 * (s.q_min_rad[j] + s.q_max_rad[j]);
  }
  s.tip_shape = fc.tip.shape == TipShape::round ? HAPTEX_TIP_ROUND : HAPTEX_TIP_FLAT;
  s.tip_radius_m = fc.tip.shape == TipShape::round ? fc.tip.radius_m : 0.0;
  s.tip_offset_m = fc.tip.thickness_m;
  s.tip_half_width_m = fc.tip.half_width_m;
  return s;
}

// Both pads start on the true section (0.5 mm preload, facing the surface), joints inside limits:
// the shipped angles are what the placement gives (0.2 mm samples, margin ≥ 40° preferred,
// contact normal near 10° below horizontal: a lifting grasp).
TEST(MeshExploration, InitialJointsPutBothPadsOnTheTrueSection) {
  for (const std::string object : {"tomato_soup_can", "foam_brick", "mustard_bottle", "banana"}) {
    SCOPED_TRACE(object);
    const ExperimentConfig cfg = load_experiment(experiment(object));
    const ObjectConfig& obj = cfg.scene.object;
    const TrueContour c = true_contour(obj, 2e-4);
    const double ct = std::cos(obj.X_WO.theta_rad), st = std::sin(obj.X_WO.theta_rad);
    std::vector<Vec2> p, n;
    for (std::size_t i = 0; i < c.points_O.size(); ++i) {
      const Vec2 q = c.points_O[i], m = c.normals_O[i];
      p.push_back({obj.X_WO.x_m + ct * q.x - st * q.y, obj.X_WO.y_m + st * q.x + ct * q.y});
      n.push_back({ct * m.x - st * m.y, st * m.x + ct * m.y});
    }
    for (int side = 0; side < 2; ++side) {
      const FingerConfig& fc = side == 0 ? cfg.scene.hand.left : cfg.scene.hand.right;
      const haptex_finger_state f = finger_state_of(fc);
      TipPlacementOptions o;
      const double e = deg_to_rad(-10.0);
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
}

// What the brick and the bottle achieve now (not yet the paper's behaviour; see the experiment
// files): the 28 g brick is thrown out of the grasp within the first cycle, and the 603 g oval
// bottle is never lifted off the palm, so phase 1 does not turn it (it only settles, about 8°)
// and the cycle alternates bypasses.
TEST(MeshExploration, FoamBrickIsLostInTheFirstCycle) {
  const nlohmann::json s = run_summary("foam_brick");
  EXPECT_EQ(s["status"], "terminated") << s.dump(2);
  EXPECT_EQ(s["termination_reason"], "no stable grasp within the workspace");
  EXPECT_LE(s["cycles"].get<int>(), 1);
  EXPECT_GE(s["grasp_lost_events"].get<int>(), 1);
}

TEST(MeshExploration, MustardBottleIsNotTurnedByPhaseOne) {
  const nlohmann::json s = run_summary("mustard_bottle", "--set duration_s=5");
  EXPECT_LT(std::abs(s["object_rotation_deg"].get<double>()), 15.0) << s.dump(2);
  EXPECT_GE(s["bypass_count"].get<int>(), 1);
  EXPECT_EQ(s["cycles"].get<int>(), 0);
}

}  // namespace
}  // namespace haptex::test
