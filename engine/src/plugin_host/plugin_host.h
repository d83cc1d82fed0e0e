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
#pragma once

#include <haptex/plugin_abi.h>

#include "experiment/experiment.h"

#include <memory>
#include <string>
#include <vector>

namespace haptex {

struct PluginSearchPath {
  std::vector<std::string> directories;
  // The build's plugin folder followed by the folders of HAPTEX_PLUGIN_PATH.
  static PluginSearchPath standard();
  std::string str() const;  // "dir1:dir2"
};

struct PluginLoadProblem {
  std::string library_path;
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

  const std::vector<DiscoveredPlugin>& plugins() const;
  const std::vector<PluginLoadProblem>& problems() const;
  const PluginSearchPath& search_path() const;

  // Finds a plugin of the requested kind by dotted name.
  // @throws ConfigError (exit 3) for a name with a path in it, or a plugin of the wrong kind;
  // InputError (exit 4) when no plugin of that name is found or the library that claims it failed
  // to load. Messages name the experiment key and location, the requested name, the search path,
  // the load problems and the plugins that were found, with a "did you mean".
  const DiscoveredPlugin& require(const PluginChoice& choice, haptex_plugin_kind kind) const;

  struct Impl;

 private:
  PluginRegistry();
  std::unique_ptr<Impl> impl_;
};

// Parameter values checked against the descriptor's declared parameters, with defaults filled in,
// in declaration order. Owns the strings the C values point to.
class ResolvedParams {
 public:
  // @throws ConfigError listing every unknown name ("did you mean"), wrong type and out-of-range
  // value, each with its file:line:col and key path (e.g. "controller.params.normal_force_N").
  static ResolvedParams resolve(const haptex_plugin_descriptor& descriptor,
                                const PluginChoice& choice);
  const std::vector<haptex_param_value>& values() const { return values_; }
  // name -> value as text, for the resolved config.
  std::vector<std::pair<std::string, std::string>> as_text() const;

 private:
  std::vector<std::string> names_;
  std::vector<std::string> strings_;
  std::vector<int> types_;
  std::vector<haptex_param_value> values_;
};

// One live plugin instance. Movable, not copyable; destroys itself through the plugin's own
// destroy function.
class PluginInstance {
 public:
  // @throws InputError naming the plugin when create fails (its message included).
  static PluginInstance create(const DiscoveredPlugin& plugin, const ResolvedParams& params);
  PluginInstance(PluginInstance&&) noexcept;
  PluginInstance& operator=(PluginInstance&&) noexcept;
  ~PluginInstance();

  const std::string& name() const { return name_; }
  // Both return an empty string on success, else "plugin 'name' step failed: message".
  std::string reset(const haptex_world_view& view);
  std::string step(const void* input, void* output);
  const haptex_channels* channels();

 private:
  PluginInstance() = default;
  const haptex_plugin_descriptor* descriptor_ = nullptr;
  void* instance_ = nullptr;
  std::string name_;
  haptex_error error_{};
};

const char* plugin_kind_name(int kind);  // "controller", "planner", ...

}  // namespace haptex
