// Facts about this build, recorded with every run so old results stay interpretable.
#pragma once

#include <string>

namespace haptex {

const char* haptex_version();
const char* source_dir();        // the source tree this binary was built from
const char* build_plugin_dir();  // where the build puts its plugins
std::string compiler_id();       // "GCC 12.2.0"
std::string build_type();        // "RelWithDebInfo", "Release", ...

}  // namespace haptex
