// haptex.test.create_fails — its constructor always throws; the adapter must turn that into an
// error status and the host into an InputError carrying this exact message.
#include <haptex/plugin.hpp>

#include <stdexcept>

namespace {

class CreateFails : public haptex::plugin::Controller {
 public:
  explicit CreateFails(const haptex::plugin::Params&) {
    throw std::runtime_error("create_fails: refusing to start on purpose");
  }
  void step(const Input&, Output&) override {}
};

const haptex_plugin_descriptor kCreateFails = haptex::plugin::describe<CreateFails>(
    "haptex.test.create_fails", "0.0.1", "test: create always fails");

}  // namespace

HAPTEX_PLUGIN_LIBRARY(&kCreateFails)
