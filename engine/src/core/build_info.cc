#include "core/build_info.h"

namespace haptex {

const char* haptex_version() { return HAPTEX_VERSION; }
const char* source_dir() { return HAPTEX_SOURCE_DIR; }
const char* build_plugin_dir() { return HAPTEX_BUILD_PLUGIN_DIR; }

std::string compiler_id() {
#if defined(__clang__)
  return std::string("Clang ") + __clang_version__;
#elif defined(__GNUC__)
  return "GCC " + std::to_string(__GNUC__) + "." + std::to_string(__GNUC_MINOR__) + "." +
         std::to_string(__GNUC_PATCHLEVEL__);
#else
  return "unknown";
#endif
}

std::string build_type() {
#ifdef NDEBUG
  return "optimised (NDEBUG)";
#else
  return "debug (assertions on)";
#endif
}

}  // namespace haptex
