// haptex.test.good_controller — a well-behaved controller with one parameter of every type, so
// the host's discovery, parameter resolution and stepping can be checked against known output.
//
// Parameters
//   stiffness_Nm_rad  NUMBER  default 2     range [0, 100]  N*m/rad
//   bias_Nm           NUMBER  default 0     range [-1, 1]   N*m
//   repeat            INTEGER default 1     range [1, 10]
//   enabled           BOOL    default true
//   finger            STRING  default "both"  ("left", "right" or "both")
//
// Step: for every commanded finger and joint, tau = -stiffness * q + repeat * bias; other fingers
// and a disabled controller get 0. Channels: steps (since reset), rng_sample (one uniform01 draw
// per step from the host's stream), tau_sum_Nm (sum of all commanded torques).
#include <haptex/plugin.hpp>

#include <stdexcept>
#include <string>

namespace {

class GoodController : public haptex::plugin::Controller {
 public:
  explicit GoodController(const haptex::plugin::Params& p)
      : stiffness_(p.number("stiffness_Nm_rad")),
        bias_(p.number("bias_Nm")),
        repeat_(p.integer("repeat")),
        enabled_(p.boolean("enabled")),
        finger_(p.string("finger")) {
    if (finger_ != "left" && finger_ != "right" && finger_ != "both")
      throw std::invalid_argument("finger must be left, right or both, not '" + finger_ + "'");
    channels_.count = 3;
    channels_.names[0] = "steps";
    channels_.names[1] = "rng_sample";
    channels_.names[2] = "tau_sum_Nm";
  }

  void reset(const haptex_world_view& /*initial_view*/) override {
    steps_ = 0;
    for (double& v : channels_.values) v = 0.0;
  }

  void step(const Input& in, Output& out) override {
    ++steps_;
    double sum = 0.0;
    for (int f = 0; f < HAPTEX_NUM_FINGERS; ++f) {
      const bool commanded = enabled_ && (finger_ == "both" || (finger_ == "left" && f == 0) ||
                                          (finger_ == "right" && f == 1));
      for (int j = 0; j < HAPTEX_JOINTS_PER_FINGER; ++j) {
        const double tau = commanded ? -stiffness_ * in.view->fingers[f].q_rad[j] +
                                           static_cast<double>(repeat_) * bias_
                                     : 0.0;
        out.joint_torque_Nm[f][j] = tau;
        sum += tau;
      }
    }
    channels_.values[0] = static_cast<double>(steps_);
    channels_.values[1] = in.rng.uniform01 ? in.rng.uniform01(in.rng.context) : -1.0;
    channels_.values[2] = sum;
  }

  const haptex_channels* channels() override { return &channels_; }

 private:
  double stiffness_;
  double bias_;
  long repeat_;
  bool enabled_;
  std::string finger_;
  long steps_ = 0;
  haptex_channels channels_{};
};

const haptex_param_decl kParams[] = {
    haptex::plugin::number_param("stiffness_Nm_rad", 2.0, 0.0, 100.0, "N*m/rad",
                                 "joint stiffness towards q = 0"),
    haptex::plugin::number_param("bias_Nm", 0.0, -1.0, 1.0, "N*m", "constant torque per joint"),
    haptex::plugin::integer_param("repeat", 1, 1, 10, "", "how many times the bias is added"),
    haptex::plugin::bool_param("enabled", true, "false commands zero torque"),
    haptex::plugin::string_param("finger", "both", "left, right or both"),
};

const haptex_plugin_descriptor kGoodController =
    haptex::plugin::describe<GoodController>("haptex.test.good_controller", "1.2.3",
                                             "test: a controller with every parameter type",
                                             kParams);

}  // namespace

HAPTEX_PLUGIN_LIBRARY(&kGoodController)
