// haptex.test.repeated — one library listing the same descriptor twice, which is harmless: the
// host registers it once and records no problem.
#include <haptex/plugin.hpp>

namespace {

class Repeated : public haptex::plugin::Controller {
 public:
  explicit Repeated(const haptex::plugin::Params&) {}
  void step(const Input&, Output&) override {}
};

const haptex_plugin_descriptor kRepeated = haptex::plugin::describe<Repeated>(
    "haptex.test.repeated", "0.0.1", "test: listed twice in its library");

}  // namespace

HAPTEX_PLUGIN_LIBRARY(&kRepeated, &kRepeated)
