// Plugin discovery: search path, dlopen, ABI and descriptor checks, duplicate rules, and the
// messages require() gives when a requested plugin cannot be used.
#include "core/build_info.h"
#include "core/errors.h"
#include "core/suggest.h"
#include "plugin_host/plugin_host.h"
#include "plugin_host/plugin_text.h"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <system_error>
#include <utility>

namespace haptex {

namespace fs = std::filesystem;
using namespace plugin_host_detail;

namespace {

constexpr uint32_t kHostScalarSize = static_cast<uint32_t>(sizeof(double));
constexpr uint32_t kMaxDescriptors = 1024;  // more than this means the table is garbage
constexpr uint32_t kMaxParams = 1024;

std::string abi_mismatch(uint32_t abi, uint32_t scalar) {
  return "ABI mismatch (plugin abi=" + std::to_string(abi) + " scalar=" + std::to_string(scalar) +
         ", host abi=" + std::to_string(HAPTEX_PLUGIN_ABI_VERSION) +
         " scalar=" + std::to_string(kHostScalarSize) + ")";
}

std::string dl_error_text() {
  const char* e = dlerror();
  return e ? e : "(no dlerror text)";
}

// Checks one declared parameter; returns the problem or "".
std::string check_param(const haptex_param_decl& p, uint32_t index) {
  if (!p.name) return "parameter #" + std::to_string(index) + " has no name";
  const std::string name = p.name;
  if (!is_identifier(name))
    return "parameter '" + name + "' has an invalid name (letters, digits and '_' only)";
  const auto range = [&] {
    return "[" + format_number(p.min_value) + ", " + format_number(p.max_value) + "]";
  };
  switch (p.type) {
    case HAPTEX_PARAM_NUMBER:
    case HAPTEX_PARAM_INTEGER:
      if (std::isnan(p.min_value) || std::isnan(p.max_value) || p.min_value > p.max_value)
        return "parameter '" + name + "' has an empty range " + range();
      if (!std::isfinite(p.default_number))
        return "parameter '" + name + "' has a non-finite default " +
               format_number(p.default_number);
      if (p.type == HAPTEX_PARAM_INTEGER && std::trunc(p.default_number) != p.default_number)
        return "parameter '" + name + "' is an integer but its default " +
               format_number(p.default_number) + " is not";
      if (p.default_number < p.min_value || p.default_number > p.max_value)
        return "parameter '" + name + "' default " + format_number(p.default_number) +
               " is outside its range " + range();
      return "";
    case HAPTEX_PARAM_BOOL:
      if (p.default_number != 0.0 && p.default_number != 1.0)
        return "parameter '" + name + "' is a bool but its default " +
               format_number(p.default_number) + " is neither 0 nor 1";
      return "";
    case HAPTEX_PARAM_STRING:
      return "";  // a NULL default_string means ""
    default:
      return "parameter '" + name + "' has unknown type " + std::to_string(p.type);
  }
}

// Checks one descriptor whose abi_version/scalar_size already matched; returns the problem or "".
std::string check_descriptor(const haptex_plugin_descriptor& d) {
  const std::string who = "plugin '" + std::string(d.name) + "'";
  if (!d.create) return who + " has no create function";
  if (!d.destroy) return who + " has no destroy function";
  if (!d.step) return who + " has no step function";
  if (std::strcmp(plugin_kind_name(d.kind), "unknown") == 0)
    return who + " has unknown kind " + std::to_string(d.kind);
  if (d.num_params > 0 && !d.params)
    return who + " declares " + std::to_string(d.num_params) + " parameters but no table";
  if (d.num_params > kMaxParams)
    return who + " declares an implausible " + std::to_string(d.num_params) + " parameters";
  std::set<std::string> seen;
  for (uint32_t i = 0; i < d.num_params; ++i) {
    const std::string problem = check_param(d.params[i], i);
    if (!problem.empty()) return who + ": " + problem;
    if (!seen.insert(d.params[i].name).second)
      return who + ": parameter '" + std::string(d.params[i].name) + "' is declared twice";
  }
  return "";
}

// Two descriptors are "the same registration" when they are the same object or carry the same
// functions and parameter table (a library listing one descriptor twice is harmless).
bool same_registration(const haptex_plugin_descriptor* a, const haptex_plugin_descriptor* b) {
  if (a == b) return true;
  return a->kind == b->kind && a->create == b->create && a->destroy == b->destroy &&
         a->reset == b->reset && a->step == b->step && a->channels == b->channels &&
         a->params == b->params && a->num_params == b->num_params;
}

std::string canonical_or_same(const std::string& dir) {
  std::error_code ec;
  const fs::path c = fs::canonical(dir, ec);
  return ec ? dir : c.string();
}

}  // namespace

// ------------------------------------------------------------------------------- names & kinds

const char* plugin_kind_name(int kind) {
  switch (kind) {
    case HAPTEX_KIND_CONTROLLER: return "controller";
    case HAPTEX_KIND_PLANNER: return "planner";
    case HAPTEX_KIND_SENSOR: return "sensor";
    case HAPTEX_KIND_ESTIMATOR: return "estimator";
    default: return "unknown";
  }
}

bool is_plugin_name(std::string_view name) {
  // "x.so" matches the pattern but is a file name; refusing it here also stops a plugin from
  // registering a name that require() would never accept
  if (name.size() >= 3 && name.substr(name.size() - 3) == ".so") return false;
  size_t parts = 0;
  size_t part_length = 0;
  for (char c : name) {
    if (c == '.') {
      if (part_length == 0) return false;
      ++parts;
      part_length = 0;
    } else if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_') {
      ++part_length;
    } else {
      return false;
    }
  }
  if (part_length == 0) return false;
  return parts + 1 >= 2;
}

// ------------------------------------------------------------------------------- search path

PluginSearchPath PluginSearchPath::standard() {
  PluginSearchPath path;
  path.directories.push_back(build_plugin_dir());
  path.may_be_missing.push_back(build_plugin_dir());
  if (const char* env = std::getenv("HAPTEX_PLUGIN_PATH")) {
    const std::string text = env;
    size_t start = 0;
    while (start <= text.size()) {
      const size_t end = std::min(text.find(':', start), text.size());
      if (end > start) path.directories.push_back(text.substr(start, end - start));
      start = end + 1;
    }
  }
  return path;
}

std::string PluginSearchPath::str() const {
  std::string out;
  for (const std::string& d : directories) {
    if (d.empty()) continue;
    out += (out.empty() ? "" : ":") + d;
  }
  return out.empty() ? std::string("(empty)") : out;
}

// ------------------------------------------------------------------------------- registry

struct PluginRegistry::Impl {
  PluginSearchPath search_path;
  std::vector<void*> handles;  // libraries that were accepted; closed in reverse on destruction
  std::vector<DiscoveredPlugin> plugins;
  std::vector<PluginLoadProblem> problems;
  // Names that cannot be used, each with why ("duplicate plugin name ...", "its library ...").
  std::map<std::string, std::vector<std::string>, std::less<>> unusable;

  ~Impl() {
    for (auto it = handles.rbegin(); it != handles.rend(); ++it) dlclose(*it);
  }

  void load_library(const std::string& path, std::vector<DiscoveredPlugin>& claims);
};

// Opens one library and checks it; on success appends its descriptors to `claims` and keeps the
// handle, on failure records a problem (and what names it claimed) and closes it.
void PluginRegistry::Impl::load_library(const std::string& path,
                                        std::vector<DiscoveredPlugin>& claims) {
  dlerror();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    problems.push_back({path, "cannot be loaded: " + dl_error_text()});
    return;
  }
  if (std::find(handles.begin(), handles.end(), handle) != handles.end()) {
    dlclose(handle);  // the same file reached through another name: already registered
    return;
  }

  std::vector<std::string> claimed_names;  // for messages when the library is rejected
  const auto reject = [&](const std::string& reason) {
    problems.push_back({path, reason});
    for (const std::string& name : claimed_names)
      unusable[name].push_back("its library " + path + " failed to load: " + reason);
    dlclose(handle);
  };

  dlerror();
  void* symbol = dlsym(handle, HAPTEX_PLUGIN_ENTRY_SYMBOL);
  if (!symbol) {
    reject(std::string("no entry point '") + HAPTEX_PLUGIN_ENTRY_SYMBOL + "': " + dl_error_text());
    return;
  }
  haptex_plugin_entry_fn entry = nullptr;
  static_assert(sizeof(entry) == sizeof(symbol));
  std::memcpy(&entry, &symbol, sizeof(entry));

  const haptex_plugin_library* library = entry();
  if (!library) {
    reject(std::string("entry point '") + HAPTEX_PLUGIN_ENTRY_SYMBOL + "' returned no table");
    return;
  }
  if (library->abi_version != HAPTEX_PLUGIN_ABI_VERSION || library->scalar_size != kHostScalarSize) {
    reject(abi_mismatch(library->abi_version, library->scalar_size));
    return;
  }
  if (library->num_descriptors == 0) {
    reject("the library declares no plugins");
    return;
  }
  if (!library->descriptors || library->num_descriptors > kMaxDescriptors) {
    reject("the library's descriptor table is invalid (" +
           std::to_string(library->num_descriptors) + " descriptors)");
    return;
  }

  std::vector<const haptex_plugin_descriptor*> accepted;
  for (uint32_t i = 0; i < library->num_descriptors; ++i) {
    const haptex_plugin_descriptor* d = library->descriptors[i];
    const std::string which = "descriptor #" + std::to_string(i);
    if (!d) return reject(which + " is null");
    if (d->abi_version != HAPTEX_PLUGIN_ABI_VERSION || d->scalar_size != kHostScalarSize)
      return reject(which + ": " + abi_mismatch(d->abi_version, d->scalar_size));
    if (!d->name) return reject(which + " has no name");
    if (!is_plugin_name(d->name))
      return reject(which + ": '" + std::string(d->name) +
                    "' is not a dotted plugin name (lower-case words of [a-z0-9_] joined by dots, "
                    "e.g. lab.controller.mine)");
    claimed_names.push_back(d->name);
    const std::string problem = check_descriptor(*d);
    if (!problem.empty()) return reject(problem);
    const bool repeated = std::any_of(accepted.begin(), accepted.end(), [&](const auto* a) {
      return std::strcmp(a->name, d->name) == 0 && same_registration(a, d);
    });
    if (!repeated) accepted.push_back(d);
  }

  handles.push_back(handle);
  for (const haptex_plugin_descriptor* d : accepted) claims.push_back({d, path});
}

PluginRegistry::PluginRegistry() : impl_(std::make_unique<Impl>()) {}
PluginRegistry::PluginRegistry(PluginRegistry&&) noexcept = default;
PluginRegistry& PluginRegistry::operator=(PluginRegistry&&) noexcept = default;
PluginRegistry::~PluginRegistry() = default;

PluginRegistry PluginRegistry::discover(const PluginSearchPath& path) {
  PluginRegistry registry;
  Impl& impl = *registry.impl_;
  impl.search_path = path;

  // every library on the path, folder by folder, in file-name order
  std::vector<DiscoveredPlugin> claims;
  std::set<std::string> scanned;
  for (const std::string& dir : path.directories) {
    if (dir.empty()) continue;
    std::error_code ec;
    const fs::file_status status = fs::status(dir, ec);
    if (!fs::exists(status)) {
      const bool optional = std::find(path.may_be_missing.begin(), path.may_be_missing.end(),
                                      dir) != path.may_be_missing.end();
      if (!optional) impl.problems.push_back({dir, "plugin folder does not exist"});
      continue;
    }
    if (!fs::is_directory(status)) {
      impl.problems.push_back({dir, "is on the plugin search path but is not a folder"});
      continue;
    }
    if (!scanned.insert(canonical_or_same(dir)).second) continue;  // listed twice

    std::vector<std::string> files;
    fs::directory_iterator it(dir, ec);
    for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
      const std::string file = it->path().filename().string();
      std::error_code file_ec;
      if (file.size() > 3 && file.compare(file.size() - 3, 3, ".so") == 0 &&
          it->is_regular_file(file_ec))
        files.push_back(file);
    }
    if (ec) impl.problems.push_back({dir, "cannot list the plugin folder: " + ec.message()});
    std::sort(files.begin(), files.end());
    for (const std::string& file : files) impl.load_library((fs::path(dir) / file).string(), claims);
  }

  // duplicate rule: a name claimed by two different registrations is unusable, for everyone
  std::map<std::string, std::vector<const DiscoveredPlugin*>> by_name;
  for (const DiscoveredPlugin& c : claims) by_name[c.descriptor->name].push_back(&c);
  std::set<std::string> duplicated;
  for (const auto& [name, list] : by_name) {
    bool conflict = false;
    for (const DiscoveredPlugin* c : list)
      if (!same_registration(c->descriptor, list.front()->descriptor)) conflict = true;
    if (!conflict) continue;
    duplicated.insert(name);
    std::vector<std::string> libraries;
    for (const DiscoveredPlugin* c : list)
      if (std::find(libraries.begin(), libraries.end(), c->library_path) == libraries.end())
        libraries.push_back(c->library_path);
    const std::string reason =
        libraries.size() == 1
            ? "duplicate plugin name '" + name + "' declared twice in " + libraries.front()
            : "duplicate plugin name '" + name + "' in " + join_and(libraries);
    for (const std::string& library : libraries) impl.problems.push_back({library, reason});
    impl.unusable[name].push_back(reason);
  }
  std::set<std::string> taken;
  for (const DiscoveredPlugin& c : claims) {
    const std::string name = c.descriptor->name;
    if (duplicated.count(name) || !taken.insert(name).second) continue;
    impl.plugins.push_back(c);
  }
  return registry;
}

const std::vector<DiscoveredPlugin>& PluginRegistry::plugins() const { return impl_->plugins; }
const std::vector<PluginLoadProblem>& PluginRegistry::problems() const { return impl_->problems; }
const PluginSearchPath& PluginRegistry::search_path() const { return impl_->search_path; }

const DiscoveredPlugin* PluginRegistry::find(std::string_view name) const {
  for (const DiscoveredPlugin& p : impl_->plugins)
    if (name == p.descriptor->name) return &p;
  return nullptr;
}

// ------------------------------------------------------------------------------- require

namespace {

// The context block of an InputError: search path, problems, what was found.
std::string context_lines(const PluginRegistry& registry) {
  std::string out = "\n  search path: " + registry.search_path().str();
  const auto& problems = registry.problems();
  if (problems.empty()) {
    out += "\n  load problems: none";
  } else {
    out += "\n  load problems (" + std::to_string(problems.size()) + "):";
    for (const PluginLoadProblem& p : problems) out += "\n    " + p.library_path + ": " + p.reason;
  }
  const auto& plugins = registry.plugins();
  if (plugins.empty()) {
    out += "\n  plugins found: none";
  } else {
    out += "\n  plugins found (" + std::to_string(plugins.size()) + "):";
    for (const DiscoveredPlugin& p : plugins) {
      const haptex_plugin_descriptor& d = *p.descriptor;
      out += "\n    " + std::string(d.name) + " (" + plugin_kind_name(d.kind) +
             (d.version ? std::string(" ") + d.version : std::string()) + ") in " + p.library_path;
    }
  }
  return out;
}

std::vector<std::string> found_names(const PluginRegistry& registry, int kind = 0) {
  std::vector<std::string> names;
  for (const DiscoveredPlugin& p : registry.plugins())
    if (kind == 0 || p.descriptor->kind == kind) names.push_back(p.descriptor->name);
  return names;
}

// For a file-path-like request ("plugins/hold_impedance.so"), the plugin the user probably meant.
std::string path_suggestion(const std::string& requested, const std::vector<std::string>& names) {
  std::string stem = requested.substr(requested.find_last_of('/') + 1);
  if (stem.size() > 3 && stem.compare(stem.size() - 3, 3, ".so") == 0) stem.resize(stem.size() - 3);
  std::vector<std::string> matches;
  for (const std::string& n : names) {
    const std::string last = n.substr(n.find_last_of('.') + 1);
    if (n == stem || last == stem) matches.push_back(n);
  }
  if (matches.size() == 1) return " (did you mean '" + matches.front() + "'?)";
  return did_you_mean(stem, names);
}

}  // namespace

const DiscoveredPlugin& PluginRegistry::require(const PluginChoice& choice,
                                                haptex_plugin_kind kind) const {
  const std::string key = (choice.key_path.empty() ? std::string() : choice.key_path + ".") + "plugin";
  const std::string prefix = where(choice.location) + ": " + key + ": ";
  const std::string& name = choice.name;

  if (!is_plugin_name(name))
    throw ConfigError(prefix + "'" + name +
                      "' is not a plugin name; plugins are named by their dotted name (e.g. "
                      "haptex.controller.hold_impedance), never by a file path" +
                      path_suggestion(name, found_names(*this)));

  if (const DiscoveredPlugin* plugin = find(name)) {
    if (plugin->descriptor->kind != kind) {
      const std::vector<std::string> right_kind = found_names(*this, kind);
      throw ConfigError(prefix + "'" + name + "' is a " + plugin_kind_name(plugin->descriptor->kind) +
                        " plugin (in " + plugin->library_path + "), not a " +
                        plugin_kind_name(kind) + " plugin; " +
                        (right_kind.empty() ? std::string("no ") + plugin_kind_name(kind) +
                                                  " plugins were found"
                                            : std::string(plugin_kind_name(kind)) +
                                                  " plugins found: " + join_comma(right_kind)));
    }
    return *plugin;
  }

  const auto unusable = impl_->unusable.find(name);
  if (unusable != impl_->unusable.end()) {
    std::vector<std::string> reasons;
    for (const std::string& r : unusable->second)
      if (std::find(reasons.begin(), reasons.end(), r) == reasons.end()) reasons.push_back(r);
    std::string why;
    for (size_t i = 0; i < reasons.size(); ++i) why += (i ? "; " : "") + reasons[i];
    throw InputError(prefix + "plugin '" + name + "' cannot be used: " + why + context_lines(*this));
  }

  // suggest among the usable names and those that exist but failed (which then explain why)
  std::vector<std::string> candidates = found_names(*this);
  for (const auto& entry : impl_->unusable) candidates.push_back(entry.first);
  throw InputError(prefix + "no plugin named '" + name + "'" + did_you_mean(name, candidates) +
                   context_lines(*this));
}

}  // namespace haptex
