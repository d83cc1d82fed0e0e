// haptex.test.duplicate — compiled into two separate libraries (duplicate_a, duplicate_b) so
// that two libraries claim one name; the host must refuse the name and report both files.
// HAPTEX_TEST_DUPLICATE_VARIANT ("a" or "b") tells the copies apart.
#include <haptex/plugin.hpp>

namespace {

class Duplicate : public haptex::plugin::Controller {
 public:
  explicit Duplicate(const haptex::plugin::Params&) {}
  void step(const Input&, Output& out) override { out = haptex_commands{}; }
};

const haptex_plugin_descriptor kDuplicate = haptex::plugin::describe<Duplicate>(
    "haptex.test.duplicate", "0.0.1", "test: variant " HAPTEX_TEST_DUPLICATE_VARIANT);

}  // namespace

HAPTEX_PLUGIN_LIBRARY(&kDuplicate)
