// Plugin discovery, loading and instances.
//
// Plugins are shared libraries found by name on a search path: the build's plugin folder, then
// each folder of HAPTEX_PLUGIN_PATH (colon-separated). Every *.so in those folders is opened with
// dlopen(RTLD_NOW | RTLD_LOCAL) and asked for its descriptor table through the single C entry point
// haptex_plugin_entry. Libraries that fail (no entry point, wrong ABI version or scalar size,
// duplicate names) are kept as "problems" with their reason, so that `haptex plugins` can show
// them and a request for a name can explain what went wrong. Nothing outside the search path is
// ever loaded: a requested name containing '/' or a file suffix is rejected.
//
// Exceptions never cross the C boundary (the adapter in plugin.hpp stops them); the host turns a
// failing status into a message naming the plugin instance.
//
// Lifetime: the registry keeps every library it accepted open until it is destroyed. Descriptors,
// DiscoveredPlugin references and PluginInstances point into those libraries, so none of them may
// outlive the registry they came from (destroy instances first).
#pragma once

#include <haptex/plugin_abi.h>

#include "experiment/experiment.h"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace haptex {

struct PluginSearchPath {
  std::vector<std::string> directories;  // searched in this order; empty entries are ignored
  // Directories whose absence is not a problem (the build's plugin folder, which exists only once
  // a plugin was built). Any other missing directory is recorded as a load problem.
  std::vector<std::string> may_be_missing = {};
  // The build's plugin folder followed by the folders of HAPTEX_PLUGIN_PATH.
  static PluginSearchPath standard();
  std::string str() const;  // "dir1:dir2"
};

struct PluginLoadProblem {
  std::string library_path;  // the library (or the search-path folder) with the problem
  std::string reason;  // includes dlerror() text where there is one
};

struct DiscoveredPlugin {
  const haptex_plugin_descriptor* descriptor = nullptr;
  std::string library_path;
};

class PluginRegistry {
 public:
  // Opens every library on the path. Never throws for a bad library; records a problem instead.
  static PluginRegistry discover(const PluginSearchPath& path);
  PluginRegistry(PluginRegistry&&) noexcept;
  PluginRegistry& operator=(PluginRegistry&&) noexcept;
  ~PluginRegistry();

  // Usable plugins in discovery order (folder order, then file name, then table order). Names
  // claimed by more than one library are not in here; they are problems.
  const std::vector<DiscoveredPlugin>& plugins() const;
  const std::vector<PluginLoadProblem>& problems() const;
  const PluginSearchPath& search_path() const;

  // Finds a plugin of the requested kind by dotted name.
  // @throws ConfigError (exit 3) for a name with a path in it, or a plugin of the wrong kind;
  // InputError (exit 4) when no plugin of that name is found or the library that claims it failed
  // to load. Messages name the experiment key and location, the requested name, the search path,
  // the load problems and the plugins that were found, with a "did you mean".
  const DiscoveredPlugin& require(const PluginChoice& choice, haptex_plugin_kind kind) const;

  // The usable plugin with this exact name, or nullptr.
  const DiscoveredPlugin* find(std::string_view name) const;

  struct Impl;

 private:
  PluginRegistry();
  std::unique_ptr<Impl> impl_;
};

// Parameter values checked against the descriptor's declared parameters, with defaults filled in,
// in declaration order. Owns the strings the C values point to.
class ResolvedParams {
 public:
  ResolvedParams() = default;  // no values (for a plugin without parameters)
  ResolvedParams(const ResolvedParams& other);
  ResolvedParams& operator=(const ResolvedParams& other);
  ResolvedParams(ResolvedParams&&) noexcept = default;
  ResolvedParams& operator=(ResolvedParams&&) noexcept = default;

  // @throws ConfigError listing every unknown name ("did you mean"), wrong type and out-of-range
  // value, each with its file:line:col and key path (e.g. "controller.params.normal_force_N").
  static ResolvedParams resolve(const haptex_plugin_descriptor& descriptor,
                                const PluginChoice& choice);
  const std::vector<haptex_param_value>& values() const { return values_; }
  // name -> value as text, for the resolved config.
  // NUMBER: shortest round-trip text; INTEGER: digits; BOOL: true/false; STRING: as given. Each
  // reads back through resolve() to the same value.
  std::vector<std::pair<std::string, std::string>> as_text() const;
  // Where the plugin was chosen, "file:line:col: key.path" (empty when not from a choice): the
  // place PluginInstance::create names when the plugin refuses these values.
  const std::string& origin() const { return origin_; }

 private:
  void link_values();  // points values_ at names_/strings_ (after building or copying)
  std::string origin_;
  std::vector<std::string> names_;
  std::vector<std::string> strings_;
  std::vector<int> types_;
  std::vector<haptex_param_value> values_;
};

// One live plugin instance. Movable, not copyable; destroys itself through the plugin's own
// destroy function.
class PluginInstance {
 public:
  // @pre `params` came from ResolvedParams::resolve on this plugin's descriptor (else
  // std::invalid_argument). The instance must not outlive the registry `plugin` came from.
  // @throws InputError naming the plugin when create fails (its message included):
  //   "plugin 'name' (from /path/lib.so) failed in create: message".
  static PluginInstance create(const DiscoveredPlugin& plugin, const ResolvedParams& params);
  PluginInstance(PluginInstance&&) noexcept;
  PluginInstance& operator=(PluginInstance&&) noexcept;
  ~PluginInstance();

  const std::string& name() const { return name_; }
  // The plugin's kind (haptex_plugin_kind) and version; 0 and "" for a moved-from instance.
  int kind() const { return descriptor_ ? descriptor_->kind : 0; }
  std::string version() const { return descriptor_ && descriptor_->version ? descriptor_->version : ""; }
  // Both return an empty string on success (without allocating), else
  // "plugin 'name' failed in reset: message" / "plugin 'name' failed in step: message".
  // They never throw. A plugin without a reset function succeeds trivially.
  std::string reset(const haptex_world_view& view);
  std::string step(const void* input, void* output);
  // The plugin's published channels, or nullptr when it publishes none (or hands back a table
  // whose count is outside [0, HAPTEX_MAX_CHANNELS]).
  const haptex_channels* channels();

 private:
  PluginInstance() = default;
  const haptex_plugin_descriptor* descriptor_ = nullptr;
  void* instance_ = nullptr;
  std::string name_;
  haptex_error error_{};
};

const char* plugin_kind_name(int kind);  // "controller", "planner", ...; "unknown" otherwise

// True for a dotted plugin name: [a-z0-9_]+(\.[a-z0-9_]+)+, e.g. "haptex.controller.hold_impedance",
// that does not end in ".so" (that is a file name).
bool is_plugin_name(std::string_view name);

}  // namespace haptex
