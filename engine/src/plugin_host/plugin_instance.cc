// One live plugin instance: create/destroy through the plugin's own functions, and status
// codes turned into messages that name the plugin. Nothing here throws after create.
#include "core/errors.h"
#include "plugin_host/plugin_host.h"
#include "plugin_host/plugin_text.h"

#include <cstring>
#include <exception>
#include <stdexcept>
#include <utility>

namespace haptex {

using namespace plugin_host_detail;

namespace {

// An exception that escaped a plugin not built with the adapter (same libstdc++, so it can be
// caught here); it is reported like an error status.
std::string escaped(const char* phase) {
  try {
    throw;
  } catch (const std::exception& e) {
    return std::string("exception escaped from ") + phase + ": " + e.what();
  } catch (...) {
    return std::string("non-standard exception escaped from ") + phase;
  }
}

// Destroy must not throw out of a destructor; a hand-written plugin that does is ignored here.
void destroy_quietly(const haptex_plugin_descriptor* d, void* instance) noexcept {
  try {
    d->destroy(instance);
  } catch (...) {
  }
}

}  // namespace

PluginInstance PluginInstance::create(const DiscoveredPlugin& plugin, const ResolvedParams& params) {
  if (!plugin.descriptor) throw std::invalid_argument("PluginInstance::create: no descriptor");
  const haptex_plugin_descriptor& d = *plugin.descriptor;
  const std::vector<haptex_param_value>& values = params.values();
  bool matches = values.size() == d.num_params;
  for (size_t i = 0; matches && i < values.size(); ++i)
    matches = std::strcmp(values[i].name, d.params[i].name) == 0;
  if (!matches)
    throw std::invalid_argument(std::string("PluginInstance::create: the parameters were not "
                                            "resolved for plugin '") + d.name + "'");

  PluginInstance instance;
  instance.descriptor_ = &d;
  instance.name_ = d.name;
  std::string failure;
  try {
    instance.instance_ = d.create(values.data(), static_cast<uint32_t>(values.size()), &instance.error_);
    if (!instance.instance_) failure = error_text(instance.error_);
  } catch (...) {
    failure = escaped("create");
  }
  if (!instance.instance_)
    throw InputError((params.origin().empty() ? "" : params.origin() + ": ") + "plugin '" + instance.name_ +
                     "' (from " + plugin.library_path + ") failed in create: " + failure);
  return instance;
}

PluginInstance::PluginInstance(PluginInstance&& other) noexcept
    : descriptor_(std::exchange(other.descriptor_, nullptr)),
      instance_(std::exchange(other.instance_, nullptr)),
      name_(other.name_),  // copied: a moved-from instance still names its plugin in messages
      error_(other.error_) {}

PluginInstance& PluginInstance::operator=(PluginInstance&& other) noexcept {
  if (this != &other) {
    if (instance_) destroy_quietly(descriptor_, instance_);
    descriptor_ = std::exchange(other.descriptor_, nullptr);
    instance_ = std::exchange(other.instance_, nullptr);
    name_ = other.name_;
    error_ = other.error_;
  }
  return *this;
}

PluginInstance::~PluginInstance() {
  if (instance_) destroy_quietly(descriptor_, instance_);
}

std::string PluginInstance::reset(const haptex_world_view& view) {
  if (!instance_) return "plugin '" + name_ + "' has no live instance (moved from)";
  if (!descriptor_->reset) return {};
  error_.message[0] = '\0';
  int32_t status = HAPTEX_ERROR;
  try {
    status = descriptor_->reset(instance_, &view, &error_);
  } catch (...) {
    return "plugin '" + name_ + "' failed in reset: " + escaped("reset");
  }
  if (status == HAPTEX_OK) return {};
  return "plugin '" + name_ + "' failed in reset: " + error_text(error_);
}

std::string PluginInstance::step(const void* input, void* output) {
  if (!instance_) return "plugin '" + name_ + "' has no live instance (moved from)";
  error_.message[0] = '\0';
  int32_t status = HAPTEX_ERROR;
  try {
    status = descriptor_->step(instance_, input, output, &error_);
  } catch (...) {
    return "plugin '" + name_ + "' failed in step: " + escaped("step");
  }
  if (status == HAPTEX_OK) return {};
  return "plugin '" + name_ + "' failed in step: " + error_text(error_);
}

const haptex_channels* PluginInstance::channels() {
  if (!instance_ || !descriptor_->channels) return nullptr;
  const haptex_channels* c = nullptr;
  try {
    c = descriptor_->channels(instance_);
  } catch (...) {
    return nullptr;
  }
  if (!c || c->count < 0 || c->count > HAPTEX_MAX_CHANNELS) return nullptr;
  return c;
}

}  // namespace haptex
