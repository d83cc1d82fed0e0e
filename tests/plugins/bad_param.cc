// haptex.test.bad_param — declares a parameter whose default lies outside its own range; the
// host must reject the whole library before anyone can create it.
#include <haptex/plugin.hpp>

namespace {

class BadParam : public haptex::plugin::Controller {
 public:
  explicit BadParam(const haptex::plugin::Params&) {}
  void step(const Input&, Output&) override {}
};

const haptex_param_decl kParams[] = {
    haptex::plugin::number_param("gain", 12.0, 0.0, 10.0, "N/m", "default out of range"),
};
const haptex_plugin_descriptor kBadParam = haptex::plugin::describe<BadParam>(
    "haptex.test.bad_param", "0.0.1", "test: a bad parameter declaration", kParams);

}  // namespace

HAPTEX_PLUGIN_LIBRARY(&kBadParam)
