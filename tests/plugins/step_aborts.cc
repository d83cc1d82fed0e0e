// haptex.test.step_aborts — creates and resets fine, then calls abort() in its first step: the
// process dies by SIGABRT with no summary written. The sweep runner must record the point as
// failed ("crashed: killed by signal 6 (SIGABRT)") and carry on with the others.
#include <haptex/plugin.hpp>

#include <cstdlib>

namespace {

class StepAborts : public haptex::plugin::Controller {
 public:
  explicit StepAborts(const haptex::plugin::Params&) {}
  void step(const Input&, Output&) override { std::abort(); }
};

const haptex_plugin_descriptor kStepAborts = haptex::plugin::describe<StepAborts>(
    "haptex.test.step_aborts", "0.0.1", "test: step calls abort()");

}  // namespace

HAPTEX_PLUGIN_LIBRARY(&kStepAborts)
