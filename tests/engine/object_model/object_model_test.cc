// The object model builder (runner/object_model.h) on synthetic tick streams with exact
// kinematics: a ball turned by pure rolling between two flat pads (phase 1), then held by one pad
// and the palm while the other pad slides over it (phases 2 and 3). Checked against the truth:
// the builder's frame follows the true rotation although the runner's estimate is wrong, the
// radius is found, no features on a plain ball, friction, the planner model, the JSON schema,
// the scores. Also make_tick_sample, the tactile peak count, and the estimator plugins as the
// host loads them (kind, parameters, bad input).
#include <gtest/gtest.h>

#include "core/errors.h"
#include "experiment/experiment.h"
#include "plugin_host/plugin_host.h"
#include "runner/object_model.h"

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace haptex {
namespace {

constexpr double kR = 0.023;
constexpr double kDeg = kPi / 180.0;

Vec2 at(double a) { return {std::cos(a), std::sin(a)}; }

PluginRegistry registry() {
  PluginSearchPath p;
  p.directories = {HAPTEX_PLUGIN_DIR};
  return PluginRegistry::discover(p);
}

PluginInstance make_estimator(const PluginRegistry& reg, const std::string& name) {
  const DiscoveredPlugin* d = reg.find(name);
  if (!d) throw std::runtime_error("plugin " + name + " not found in " HAPTEX_PLUGIN_DIR);
  PluginChoice choice;
  choice.name = name;
  choice.key_path = "exploration.estimator";
  return PluginInstance::create(*d, ResolvedParams::resolve(*d->descriptor, choice));
}

ExperimentConfig config(double initial_radius_m = kR) {
  ExperimentConfig c;
  c.seed = 1;
  c.exploration.enabled = true;
  c.exploration.object_model.radius_m = initial_radius_m;
  c.scene.object.radius_m = kR;
  c.scene.object.friction_kinetic = 0.8;
  c.scene.hand.left.tip.friction_kinetic = 1.0;
  c.scene.hand.right.tip.friction_kinetic = 1.0;
  return c;
}

// The synthetic exploration. The ball's centre stays at C; in phase 1 it turns by `turn_rad` and
// both flat pads roll on it (left at 180°, right at 0° in W); in phase 2 the left pad and the palm
// hold it and the right pad slides from its contact 25° round (CCW on the ball); phase 3 the same
// for the left pad. The runner's estimate has the centre right and only 80 % of the rotation.
struct Scene {
  Vec2 C{0.0, kR};
  double theta = 0.0;  // true orientation
  double runner_theta = 0.0;
  double sigma_p = 20e-6, sigma_psi = 0.1 * kDeg;
  double mu = 0.8;
  std::mt19937_64 rng{5};
  std::normal_distribution<double> z{0.0, 1.0};
  double t = 0.0;
  uint64_t tick = 0, phase_index = 0;
  std::array<double, 2> contact_angle_O{kPi, 0.0};  // each pad's contact, as a polar angle in O
  std::array<double, 2> pad_u{0.0, 0.0};            // the contact's place on each pad

  TickFinger pad(int f, bool moving, bool holding, double phase_time, Vec2 v_W) {
    const double a_W = contact_angle_O[static_cast<size_t>(f)] + theta;
    TickFinger tf;
    tf.in_contact = tf.touching = true;
    const Vec2 p = {C.x + kR * std::cos(a_W), C.y + kR * std::sin(a_W)};
    tf.p_WC_W = {p.x + sigma_p * z(rng), p.y + sigma_p * z(rng)};
    tf.n_out_W = at(a_W + sigma_psi * z(rng));
    tf.normal_N = 0.3;
    tf.tangential_N = moving && phase_time > 0.3 ? -mu * 0.3 : 0.0;
    tf.is_moving = moving;
    tf.is_holding = holding;
    const double th = a_W + kPi;  // a flat pad faces the surface
    const Vec2 y_T{-std::sin(th), std::cos(th)};
    tf.X_WT = {p.x - pad_u[static_cast<size_t>(f)] * y_T.x, p.y - pad_u[static_cast<size_t>(f)] * y_T.y, th};
    tf.tip_shape = HAPTEX_TIP_FLAT;
    tf.tip_half_width_m = 0.01;
    tf.v_WCf_W = v_W;
    return tf;
  }

  TickSample sample(int phase, double phase_time, bool palm) {
    TickSample s;
    s.time_s = t;
    s.tick = tick;
    s.phase = phase;
    s.phase_index = phase_index;
    s.ramp_weight = std::min(1.0, phase_time / 0.25);
    s.palm_holds = palm;
    s.palm_touching = palm;
    s.p_WC_palm_W = {C.x, C.y - kR};
    s.X_WO_est = {C.x, C.y, runner_theta};
    s.estimate_valid = true;
    return s;
  }

  // one phase of `duration_s`, every tick handed to the builder
  void run_phase(ObjectModelBuilder& b, int phase, double duration_s, double turn_rad = 0.0) {
    ++phase_index;
    const int mover = phase == 2 ? 1 : phase == 3 ? 0 : -1;
    const double h = 1e-3;
    const int ticks = static_cast<int>(std::lround(duration_s / h));
    const double move_rad = 25 * kDeg;
    for (int k = 0; k < ticks; ++k) {
      const double pt = k * h;
      const double w = std::clamp((pt - 0.3) / (duration_s - 0.4), 0.0, 1.0);  // motion after the start-up
      std::array<Vec2, 2> v{};
      if (phase == 1) {
        const double d = turn_rad / ticks;
        theta += d;
        runner_theta += 0.8 * d;
        // pure rolling: the contacts stay put in W, so they move over the ball against the turn,
        // and along each pad by R Δθ
        for (int f = 0; f < 2; ++f) {
          contact_angle_O[static_cast<size_t>(f)] -= d;
          pad_u[static_cast<size_t>(f)] += kR * d;
        }
      } else if (pt >= 0.3 && w < 1.0) {
        const double d = move_rad / (duration_s - 0.4) * h;
        contact_angle_O[static_cast<size_t>(mover)] += d;
        const double a_W = contact_angle_O[static_cast<size_t>(mover)] + theta;
        v[static_cast<size_t>(mover)] = {-std::sin(a_W) * kR * d / h, std::cos(a_W) * kR * d / h};
      }
      TickSample s = sample(phase, pt, phase != 1);
      for (int f = 0; f < 2; ++f)
        s.fingers[static_cast<size_t>(f)] = pad(f, f == mover, f != mover, pt, v[static_cast<size_t>(f)]);
      ASSERT_EQ(b.add_tick(s), "");
      t += h;
      ++tick;
    }
  }
  void run_cycles(ObjectModelBuilder& b, int cycles) {
    for (int c = 0; c < cycles; ++c) {
      run_phase(b, 1, 1.0, -20 * kDeg);
      run_phase(b, 2, 1.2);
      run_phase(b, 3, 1.2);
    }
  }
};

TEST(ObjectModel, LearnsTheBallFromASyntheticExploration) {
  const PluginRegistry reg = registry();
  for (const char* name : {"haptex.estimator.profile_fit", "haptex.estimator.arc_fit"}) {
    PluginInstance est = make_estimator(reg, name);
    ObjectModelBuilder b(config(), &est);
    Scene scene;
    const PlannerModel before = b.model_for_planner();
    EXPECT_FALSE(before.from_data);
    EXPECT_EQ(before.radius_m, kR);
    scene.run_cycles(b, 6);
    ASSERT_EQ(b.finish(), "");
    // the frame follows the true rotation from the pads' rolling, not the runner's 80 %
    const haptex_pose2 X = b.frame_W();
    EXPECT_NEAR(X.theta_rad, scene.theta, 0.2 * kDeg) << name;
    EXPECT_NEAR(X.x_m, scene.C.x, 0.1e-3);
    EXPECT_NEAR(X.y_m, scene.C.y, 0.1e-3);
    const nlohmann::json m = b.object_model_json();
    ASSERT_TRUE(m["estimator"]["usable"].get<bool>()) << m["estimator"]["message"];
    EXPECT_NEAR(m["radius"]["radius_m"].get<double>(), kR, 0.01 * kR) << name;
    EXPECT_TRUE(m["features"].empty()) << m["features"].dump();
    ASSERT_GT(m["curvature"].size(), 10u);
    for (const auto& k : m["curvature"]) {  // the names the report plots
      ASSERT_TRUE(k.contains("s_m") && k.contains("kappa_1_m") && k.contains("sigma_1_m"));
      EXPECT_NEAR(k["kappa_1_m"].get<double>(), 1.0 / kR, 5.0 * k["sigma_1_m"].get<double>() + 2.0);
    }
    ASSERT_GT(m["contour_O"].size(), 100u);
    for (const auto& p : m["contour_O"]) EXPECT_NEAR(std::hypot(p[0].get<double>(), p[1].get<double>()), kR, 0.1e-3);
    EXPECT_TRUE(m["friction"]["usable"].get<bool>());
    EXPECT_NEAR(m["friction"]["mu_k"].get<double>(), scene.mu, 0.01);
    // the planner now gets the estimate
    const PlannerModel after = b.model_for_planner(Vec2{scene.C.x + kR, scene.C.y});
    EXPECT_TRUE(after.from_data) << after.message;
    EXPECT_NEAR(after.radius_m, kR, 0.01 * kR);
    EXPECT_NEAR(after.support_distance_m, kR, 0.2e-3);
    // scores against the truth
    ObjectConfig truth = config().scene.object;
    const nlohmann::json s = b.scores(truth, {scene.C.x, scene.C.y, scene.theta}, {scene.C.x, scene.C.y, scene.runner_theta});
    EXPECT_LT(std::abs(s["radius"]["error_rel"].get<double>()), 0.01);
    EXPECT_LT(s["as_estimated"]["shape"]["rms_m"].get<double>(), 0.1e-3);
    EXPECT_LT(s["aligned"]["shape"]["hausdorff_m"].get<double>(), 0.2e-3);
    EXPECT_NEAR(s["friction"]["mu_k_true"].get<double>(), 0.8, 1e-12);
    EXPECT_LT(std::abs(s["friction"]["error"].get<double>()), 0.01);
    EXPECT_EQ(s["aligned"]["features"]["detected"].get<int>(), 0);
    EXPECT_LT(std::abs(s["frame_error"]["builder"]["rotation_deg"].get<double>()), 0.2);
    EXPECT_GT(std::abs(s["frame_error"]["runner_estimate"]["rotation_deg"].get<double>()), 20.0);
  }
}

// A holding pad that slides is no rolling reference. After a learning exploration (μ̂_k = 0.8,
// below the planner's μ = 1) the ball rolls 10° CCW on the palm, its centre moving by −R Δθ, while
// the left pad slides along with it at μk: the pad's own kinematics read no turn at all, the
// palm's read the truth. The builder must take the palm's.
TEST(ObjectModel, AHolderSlidingAtTheLearnedFrictionIsNotReadAsRolling) {
  const PluginRegistry reg = registry();
  PluginInstance est = make_estimator(reg, "haptex.estimator.profile_fit");
  ObjectModelBuilder b(config(), &est);
  Scene scene;
  scene.run_cycles(b, 3);
  ASSERT_TRUE(b.object_model_json()["friction"]["usable"].get<bool>());
  ++scene.phase_index;
  const double h = 1e-3, turn = 10 * kDeg;
  const int ticks = 700;  // 0.3 s start-up, 0.3 s rolling, 0.1 s still
  const double theta_model_0 = b.frame_W().theta_rad, theta_0 = scene.theta;
  for (int k = 0; k < ticks; ++k) {
    const double pt = k * h;
    if (k >= 300 && k < 600) {  // after the start-up: roll on the palm
      const double d = turn / 300;
      scene.theta += d;
      scene.C.x -= kR * d;
    }
    scene.contact_angle_O[0] = kPi - scene.theta;  // the pad stays at 180° in W: it slides
    TickSample s = scene.sample(2, pt, true);
    s.palm_normal_N = 0.6;
    s.palm_tangential_N = 0.0;
    s.fingers[0] = scene.pad(0, false, true, pt, Vec2{});
    s.fingers[0].tangential_N = -scene.mu * s.fingers[0].normal_N;  // sliding at μk
    s.fingers[1] = scene.pad(1, true, false, pt, Vec2{});
    ASSERT_EQ(b.add_tick(s), "");
    scene.t += h;
    ++scene.tick;
  }
  EXPECT_NEAR(scene.theta - theta_0, turn, 1e-12);
  EXPECT_NEAR(b.frame_W().theta_rad - theta_model_0, turn, 0.3 * kDeg);
  EXPECT_NEAR(b.frame_W().x_m, scene.C.x, 0.05e-3);  // the centre from the palm, settled
}

TEST(ObjectModel, AWrongInitialModelIsReplacedByTheEstimate) {
  const PluginRegistry reg = registry();
  PluginInstance est = make_estimator(reg, "haptex.estimator.profile_fit");
  ObjectModelBuilder b(config(0.030), &est);
  Scene scene;
  EXPECT_EQ(b.model_for_planner().radius_m, 0.030);
  scene.run_cycles(b, 4);
  const PlannerModel pm = b.model_for_planner();
  EXPECT_TRUE(pm.from_data) << pm.message;
  EXPECT_NEAR(pm.radius_m, kR, 0.01 * kR);
}

TEST(ObjectModel, RefusesAPluginThatIsNotAnEstimatorAndBadOptions) {
  const PluginRegistry reg = registry();
  const DiscoveredPlugin* controller = nullptr;
  for (const DiscoveredPlugin& p : reg.plugins())
    if (p.descriptor->kind == HAPTEX_KIND_CONTROLLER) controller = &p;
  ASSERT_NE(controller, nullptr) << "no controller plugin in " HAPTEX_PLUGIN_DIR;
  PluginChoice choice;
  choice.name = controller->descriptor->name;
  PluginInstance c = PluginInstance::create(*controller, ResolvedParams::resolve(*controller->descriptor, choice));
  try {
    ObjectModelBuilder b(config(), &c);
    FAIL() << "accepted a controller";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("is a controller plugin, not an estimator"), std::string::npos) << e.what();
  }
  ObjectModelOptions bad;
  bad.sample_spacing_m = 0.0;
  EXPECT_THROW(ObjectModelBuilder(config(), nullptr, bad), ConfigError);
  // without an estimator: the contour only, and the model says so
  ObjectModelBuilder b(config(), nullptr);
  Scene scene;
  scene.run_cycles(b, 1);
  EXPECT_EQ(b.finish(), "");
  const nlohmann::json m = b.object_model_json();
  EXPECT_FALSE(m["estimator"]["usable"].get<bool>());
  EXPECT_EQ(m["estimator"]["message"], "no estimator plugin");
  EXPECT_GT(m["contour_O"].size(), 10u);
  EXPECT_FALSE(b.model_for_planner().from_data);
}

TEST(EstimatorPlugins, AreListedWithTheirKindAndRejectBadInput) {
  const PluginRegistry reg = registry();
  for (const char* name : {"haptex.estimator.arc_fit", "haptex.estimator.profile_fit"}) {
    const DiscoveredPlugin* d = reg.find(name);
    ASSERT_NE(d, nullptr) << name;
    EXPECT_EQ(d->descriptor->kind, HAPTEX_KIND_ESTIMATOR);
    EXPECT_STREQ(plugin_kind_name(d->descriptor->kind), "estimator");
    PluginInstance est = make_estimator(reg, name);
    auto out = std::make_unique<haptex_estimator_output>();
    haptex_estimator_input in{};
    in.struct_size = sizeof(in) - 8;  // a host built against another header
    const std::string err = est.step(&in, out.get());
    EXPECT_NE(err.find(std::string("plugin '") + name + "' failed in step: haptex_estimator_input.struct_size"), std::string::npos) << err;
    in.struct_size = sizeof(in);
    in.num_samples = 3;  // and no samples
    EXPECT_NE(est.step(&in, out.get()).find("num_samples > 0 but samples is NULL"), std::string::npos);
    in.num_samples = 0;  // nothing yet: not usable, and says why
    in.position_sigma_m = 1e-4;
    in.normal_sigma_rad = 0.01;
    EXPECT_EQ(est.step(&in, out.get()), "");
    EXPECT_EQ(out->usable, 0);
    EXPECT_NE(std::string(out->message).find("no usable still segment yet"), std::string::npos) << out->message;
  }
  // parameters are checked by the host against their declared ranges
  const DiscoveredPlugin* d = reg.find("haptex.estimator.arc_fit");
  PluginChoice choice;
  choice.name = "haptex.estimator.arc_fit";
  choice.key_path = "exploration.estimator";
  choice.params["window_m"] = RawParam{"-1", true, {}};
  EXPECT_THROW(ResolvedParams::resolve(*d->descriptor, choice), ConfigError);
  choice.params["window_m"] = RawParam{"0.0005", true, {}};  // below 2 * step_m
  try {
    PluginInstance::create(*d, ResolvedParams::resolve(*d->descriptor, choice));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("window_m = "), std::string::npos) << e.what();
  }
  choice.params.clear();
  choice.params["loss"] = RawParam{"square", true, {}};
  try {
    PluginInstance::create(*d, ResolvedParams::resolve(*d->descriptor, choice));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("loss = 'square'; allowed: huber, cauchy, none"), std::string::npos) << e.what();
  }
}

// ---- make_tick_sample and the tactile helpers

haptex_world_view flat_finger_view() {
  haptex_world_view v{};
  v.struct_size = sizeof(v);
  v.time_s = 1.25;
  v.tick = 1250;
  for (haptex_finger_state& f : v.fingers) {
    f.X_WB = {0.0, 0.0, 0.5 * kPi};
    for (int j = 0; j < 3; ++j) f.link_length_m[j] = 0.03;
    f.tip_shape = HAPTEX_TIP_FLAT;
    f.tip_offset_m = 0.004;
    f.tip_half_width_m = 0.01;
  }
  v.X_WO = {99.0, 99.0, 99.0};  // garbage: the truth must not be read
  return v;
}

TEST(MakeTickSample, FillsFromTheSensingAndNeverReadsTheTruth) {
  haptex_world_view v = flat_finger_view();
  // two contacts of the left pad on the object: differently oriented surfaces 5 mm apart
  auto contact = [](Vec2 p, Vec2 n) {
    haptex_contact c{};
    c.body_a = {HAPTEX_BODY_OBJECT, -1, -1, 0};
    c.body_b = {HAPTEX_BODY_FINGER_LINK, 0, 2, 0};
    c.p_W_on_a = {p.x, p.y};
    c.n_W = {n.x, n.y};
    c.normal_force_N = 0.2;
    return c;
  };
  v.num_contacts = 2;
  v.contacts[0] = contact({0.0, 0.1}, {0.0, 1.0});
  v.contacts[1] = contact({0.005, 0.1}, at(0.5 * kPi + 20 * kDeg));
  haptex_task task{};
  task.struct_size = sizeof(task);
  task.phase = HAPTEX_TASK_PHASE2;
  task.phase_index = 4;
  task.ramp_weight = 0.5;
  task.finger_holds[0] = 1;
  task.moving_finger = 1;
  task.palm_holds = 1;
  task.tip_in_contact[0] = 1;
  task.object.X_WO = {0.001, 0.02, 0.3};
  task.object.valid = 1;
  const std::array<Vec2, 2> p{Vec2{0.0025, 0.1}, Vec2{}}, n{Vec2{0.0, -2.0}, Vec2{}};
  const std::array<Vec2, 2> f{Vec2{0.1, 0.3}, Vec2{}};  // the pad's force on the object
  const TickSample s = make_tick_sample(v, task, {true, false}, p, n, f, true, Vec2{0.0, 0.0}, Vec2{0.1, 0.5});
  EXPECT_EQ(s.time_s, 1.25);
  EXPECT_EQ(s.phase, HAPTEX_TASK_PHASE2);
  EXPECT_EQ(s.phase_index, 4u);
  EXPECT_EQ(s.X_WO_est.x_m, 0.001);  // the estimate, not view.X_WO
  EXPECT_EQ(s.X_WO_est.theta_rad, 0.3);
  EXPECT_TRUE(s.palm_holds && s.palm_touching);
  EXPECT_EQ(s.palm_normal_N, 0.5);  // the palm's force on the object: +y normal, +x tangential
  EXPECT_EQ(s.palm_tangential_N, 0.1);
  const TickFinger& l = s.fingers[0];
  EXPECT_TRUE(l.touching && l.in_contact && l.is_holding && !l.is_moving);
  EXPECT_NEAR(l.n_out_W.y, -1.0, 1e-15);  // normalised
  EXPECT_NEAR(l.normal_N, 0.3, 1e-15);    // −f·n
  EXPECT_NEAR(l.tangential_N, 0.1, 1e-15);   // f·t, t = (−n.y, n.x) = (1, 0)
  EXPECT_NEAR(l.contact_spread_m, 0.005, 1e-12);
  EXPECT_TRUE(s.fingers[1].is_moving);
  EXPECT_FALSE(s.fingers[1].touching);
  EXPECT_TRUE(std::isnan(s.fingers[1].normal_N));
}

TEST(TactilePeakCount, OneBlobTwoBlobsAndNone) {
  haptex_tactile_frame fr{};
  fr.rows = fr.cols = 8;
  fr.pitch_m = 0.002;
  EXPECT_EQ(tactile_peak_count(fr), 0);
  auto column = [&](int c, double p) {
    for (int r = 0; r < 8; ++r) fr.pressure_Pa[r * 8 + c] = p;
  };
  column(3, 1000);
  column(4, 800);
  column(2, 300);
  EXPECT_EQ(tactile_peak_count(fr), 1);
  column(6, 0);
  column(7, 900);  // a second contact at the pad's edge, a dip between
  EXPECT_EQ(tactile_peak_count(fr), 2);
}

}  // namespace
}  // namespace haptex
