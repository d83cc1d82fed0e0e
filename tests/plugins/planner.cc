// haptex.test.planner — a planner-kind plugin (hand-written C table, since the ABI has no planner
// I/O yet), used to check that asking for it as a controller is refused.
#include <haptex/plugin_abi.h>

namespace {

int g_instance_token = 0;  // create hands out its address; there is no state

void* create(const haptex_param_value*, uint32_t, haptex_error*) { return &g_instance_token; }
void destroy(void*) {}
int32_t reset(void*, const haptex_world_view*, haptex_error*) { return HAPTEX_OK; }
int32_t step(void*, const void*, void*, haptex_error*) { return HAPTEX_OK; }

const haptex_plugin_descriptor kPlanner = {
    HAPTEX_PLUGIN_ABI_VERSION, static_cast<uint32_t>(sizeof(double)), HAPTEX_KIND_PLANNER, 0,
    "haptex.test.planner", "0.0.1", "test: a planner", nullptr, 0, 0,
    &create, &destroy, &reset, &step, nullptr};
const haptex_plugin_descriptor* const kDescriptors[] = {&kPlanner};
const haptex_plugin_library kLibrary = {HAPTEX_PLUGIN_ABI_VERSION,
                                        static_cast<uint32_t>(sizeof(double)), 1u, 0u,
                                        kDescriptors};

}  // namespace

extern "C" HAPTEX_PLUGIN_EXPORT const haptex_plugin_library* haptex_plugin_entry(void) {
  return &kLibrary;
}
