// haptex.test.step_throws — creates and resets fine, then throws in every step; the host must
// report the message and the process must carry on.
#include <haptex/plugin.hpp>

#include <stdexcept>

namespace {

class StepThrows : public haptex::plugin::Controller {
 public:
  explicit StepThrows(const haptex::plugin::Params&) {}
  void step(const Input&, Output&) override {
    throw std::runtime_error("step_throws: tick failed on purpose");
  }
};

const haptex_plugin_descriptor kStepThrows = haptex::plugin::describe<StepThrows>(
    "haptex.test.step_throws", "0.0.1", "test: step always throws");

}  // namespace

HAPTEX_PLUGIN_LIBRARY(&kStepThrows)
