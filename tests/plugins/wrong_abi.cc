// A hand-written C table claiming ABI version 999. The host must reject it from the library
// header alone, without looking at (or calling into) the descriptors.
#include <haptex/plugin_abi.h>

namespace {
const haptex_plugin_library kLibrary = {999u, static_cast<uint32_t>(sizeof(double)), 0u, 0u, nullptr};
}  // namespace

extern "C" HAPTEX_PLUGIN_EXPORT const haptex_plugin_library* haptex_plugin_entry(void) {
  return &kLibrary;
}
