// Private helpers of the plugin host: message formatting shared by the registry, the parameter
// resolver and the instance wrapper. Not part of the module's interface.
#pragma once

#include "experiment/experiment.h"

#include <haptex/plugin_abi.h>

#include <string>
#include <string_view>
#include <vector>

namespace haptex::plugin_host_detail {

// "file:line:col" for a location in a file, the bare file ("--set") when there is no line, and
// "(default)" for a value nobody wrote. (Kept local so the host does not depend on the
// experiment module's implementation, only on its structs.)
std::string where(const SourceLocation& location);

// Shortest text that reads back to the same double ("0.3", "1e-06", "inf").
std::string format_number(double value);

// What a declared parameter accepts, e.g. "a number in [0, 10] N/m", "an integer >= 1",
// "true or false", "any text".
std::string allowed_text(const haptex_param_decl& decl);

// "a, b and c"
std::string join_and(const std::vector<std::string>& items);

// "a, b, c"
std::string join_comma(const std::vector<std::string>& items);

// A [A-Za-z_][A-Za-z0-9_]* identifier (parameter names).
bool is_identifier(std::string_view name);

// Reads a plugin's fixed-size error buffer safely (it may not be terminated).
std::string error_text(const haptex_error& error);

}  // namespace haptex::plugin_host_detail
