// A hand-written C table claiming a 4-byte scalar, as a plugin built against single-precision
// types would. The host must reject it.
#include <haptex/plugin_abi.h>

namespace {
const haptex_plugin_library kLibrary = {HAPTEX_PLUGIN_ABI_VERSION, 4u, 0u, 0u, nullptr};
}  // namespace

extern "C" HAPTEX_PLUGIN_EXPORT const haptex_plugin_library* haptex_plugin_entry(void) {
  return &kLibrary;
}
