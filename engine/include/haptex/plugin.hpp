// Header-only C++ adapter over the C plugin ABI (plugin_abi.h).
//
// A plugin author writes an ordinary class and lets this header fill the C descriptor:
//
//   class MyController : public haptex::plugin::Controller {
//    public:
//     explicit MyController(const haptex::plugin::Params& p) : gain_(p.number("gain")) {}
//     void step(const haptex_controller_input& in, haptex_commands& out) override { ... }
//   };
//   static const haptex_param_decl kParams[] = {
//       haptex::plugin::number_param("gain", 1.0, 0.0, 10.0, "N/m", "what it does"),
//   };
//   static const haptex_plugin_descriptor kMyController =
//       haptex::plugin::describe<MyController>("lab.controller.mine", "1.0.0", "one line", kParams);
//   HAPTEX_PLUGIN_LIBRARY(&kMyController)
//
// Exceptions thrown by the class (constructor, reset, step) are caught here and turned into an
// error status plus message; they never cross the C boundary. Instance state lives in the object;
// the descriptor is constant data.
#ifndef HAPTEX_PLUGIN_HPP
#define HAPTEX_PLUGIN_HPP

#include <haptex/plugin_abi.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <array>
#include <exception>
#include <limits>
#include <stdexcept>
#include <string>

namespace haptex::plugin {

// Read-only access to the resolved parameter values handed to create().
class Params {
 public:
  Params(const haptex_param_value* values, uint32_t count) : values_(values), count_(count) {}

  // @throws std::invalid_argument when the host did not pass `name` (a plugin bug).
  double number(const char* name) const { return find(name).number; }
  long integer(const char* name) const { return static_cast<long>(std::llround(find(name).number)); }
  bool boolean(const char* name) const { return find(name).number != 0.0; }
  std::string string(const char* name) const {
    const haptex_param_value& v = find(name);
    return v.string ? std::string(v.string) : std::string();
  }

 private:
  const haptex_param_value& find(const char* name) const {
    for (uint32_t i = 0; i < count_; ++i)
      if (values_[i].name && std::strcmp(values_[i].name, name) == 0) return values_[i];
    throw std::invalid_argument(std::string("parameter '") + name + "' was not passed by the host");
  }
  const haptex_param_value* values_;
  uint32_t count_;
};

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

constexpr haptex_param_decl number_param(const char* name, double def, double lo, double hi,
                                         const char* unit, const char* description) {
  return haptex_param_decl{name, HAPTEX_PARAM_NUMBER, 0, def, nullptr, lo, hi, unit, description};
}
constexpr haptex_param_decl integer_param(const char* name, long def, long lo, long hi,
                                          const char* unit, const char* description) {
  return haptex_param_decl{name,   HAPTEX_PARAM_INTEGER, 0, static_cast<double>(def),
                           nullptr, static_cast<double>(lo), static_cast<double>(hi),
                           unit,   description};
}
constexpr haptex_param_decl bool_param(const char* name, bool def, const char* description) {
  return haptex_param_decl{name, HAPTEX_PARAM_BOOL, 0, def ? 1.0 : 0.0, nullptr, 0.0, 1.0, "",
                           description};
}
constexpr haptex_param_decl string_param(const char* name, const char* def,
                                         const char* description) {
  return haptex_param_decl{name, HAPTEX_PARAM_STRING, 0, 0.0, def, -kUnbounded, kUnbounded, "",
                           description};
}

// The `fingers` parameter of a sensor ("both", "left" or "right") as which fingertips carry it,
// indexed by haptex_finger_id. @throws std::invalid_argument naming the value and what is allowed.
inline std::array<bool, HAPTEX_NUM_FINGERS> fingers_from_param(const std::string& fingers) {
  if (fingers == "both") return {true, true};
  if (fingers == "left") return {true, false};
  if (fingers == "right") return {false, true};
  throw std::invalid_argument("fingers = '" + fingers + "'; violated constraint fingers in {both, left, right}");
}

// Appends a published channel (value NaN until the plugin writes it). @pre count < HAPTEX_MAX_CHANNELS.
inline void add_channel(haptex_channels& channels, const char* name) {
  channels.names[channels.count] = name;
  channels.values[channels.count] = std::numeric_limits<double>::quiet_NaN();
  ++channels.count;
}

// Whether a body is finger `finger`'s distal link (the one that carries the fingertip pad).
inline bool is_distal_link_of(const haptex_body_ref& body, int finger) {
  return body.kind == HAPTEX_BODY_FINGER_LINK && body.finger == finger && body.link == HAPTEX_JOINTS_PER_FINGER - 1;
}

// Base class of a plugin of one kind: `Input`/`Output` are the C structs the host passes to step
// for that kind. `channels()` may return published scalar channels.
template <haptex_plugin_kind Kind, class InputT, class OutputT>
class PluginBase {
 public:
  static constexpr haptex_plugin_kind kind = Kind;
  using Input = InputT;
  using Output = OutputT;
  virtual ~PluginBase() = default;
  virtual void reset(const haptex_world_view& /*initial_view*/) {}
  virtual void step(const Input& input, Output& output) = 0;
  virtual const haptex_channels* channels() { return nullptr; }
};

// Controller: world view in, joint torques out.
using Controller = PluginBase<HAPTEX_KIND_CONTROLLER, haptex_controller_input, haptex_commands>;
// Sensor: world view and shape query in, tactile frames and channels out.
using Sensor = PluginBase<HAPTEX_KIND_SENSOR, haptex_sensor_input, haptex_sensor_output>;
// Planner: object model and measured contacts in, the phase's plan out (once per phase).
using Planner = PluginBase<HAPTEX_KIND_PLANNER, haptex_planner_input, haptex_planner_output>;
// Estimator: the object model's contact samples in, curvature, features and friction out (at
// phase ends and at the end of the trial, not every tick).
using Estimator = PluginBase<HAPTEX_KIND_ESTIMATOR, haptex_estimator_input, haptex_estimator_output>;

namespace detail {

inline void set_error(haptex_error* error, const char* what) noexcept {
  if (!error) return;
  std::snprintf(error->message, sizeof(error->message), "%s", what ? what : "unknown error");
}

template <class T>
struct Adapter {
  static void* create(const haptex_param_value* values, uint32_t count,
                      haptex_error* error) noexcept {
    try {
      return new T(Params(values, count));
    } catch (const std::exception& e) {
      set_error(error, e.what());
    } catch (...) {
      set_error(error, "non-standard exception in create");
    }
    return nullptr;
  }
  static void destroy(void* instance) noexcept { delete static_cast<T*>(instance); }
  static int32_t reset(void* instance, const haptex_world_view* view,
                       haptex_error* error) noexcept {
    try {
      static_cast<T*>(instance)->reset(*view);
      return HAPTEX_OK;
    } catch (const std::exception& e) {
      set_error(error, e.what());
    } catch (...) {
      set_error(error, "non-standard exception in reset");
    }
    return HAPTEX_ERROR;
  }
  static int32_t step(void* instance, const void* input, void* output,
                      haptex_error* error) noexcept {
    try {
      static_cast<T*>(instance)->step(*static_cast<const typename T::Input*>(input),
                                      *static_cast<typename T::Output*>(output));
      return HAPTEX_OK;
    } catch (const std::exception& e) {
      set_error(error, e.what());
    } catch (...) {
      set_error(error, "non-standard exception in step");
    }
    return HAPTEX_ERROR;
  }
  static const haptex_channels* channels(void* instance) noexcept {
    try {
      return static_cast<T*>(instance)->channels();
    } catch (...) {
      return nullptr;
    }
  }
};

}  // namespace detail

// Builds the C descriptor for class T (derived from one of the kind base classes).
template <class T, size_t N>
constexpr haptex_plugin_descriptor describe(const char* name, const char* version,
                                            const char* description,
                                            const haptex_param_decl (&params)[N]) {
  return haptex_plugin_descriptor{HAPTEX_PLUGIN_ABI_VERSION,
                                  static_cast<uint32_t>(sizeof(double)),
                                  T::kind,
                                  0,
                                  name,
                                  version,
                                  description,
                                  params,
                                  static_cast<uint32_t>(N),
                                  0,
                                  &detail::Adapter<T>::create,
                                  &detail::Adapter<T>::destroy,
                                  &detail::Adapter<T>::reset,
                                  &detail::Adapter<T>::step,
                                  &detail::Adapter<T>::channels};
}

// For plugins without parameters.
template <class T>
constexpr haptex_plugin_descriptor describe(const char* name, const char* version,
                                            const char* description) {
  return haptex_plugin_descriptor{HAPTEX_PLUGIN_ABI_VERSION,
                                  static_cast<uint32_t>(sizeof(double)),
                                  T::kind,
                                  0,
                                  name,
                                  version,
                                  description,
                                  nullptr,
                                  0,
                                  0,
                                  &detail::Adapter<T>::create,
                                  &detail::Adapter<T>::destroy,
                                  &detail::Adapter<T>::reset,
                                  &detail::Adapter<T>::step,
                                  &detail::Adapter<T>::channels};
}

}  // namespace haptex::plugin

// Defines the library's single exported entry point from a list of descriptor addresses.
#define HAPTEX_PLUGIN_LIBRARY(...)                                                          \
  extern "C" HAPTEX_PLUGIN_EXPORT const haptex_plugin_library* haptex_plugin_entry(void) {  \
    static const haptex_plugin_descriptor* const descriptors[] = {__VA_ARGS__};             \
    static const haptex_plugin_library library = {                                          \
        HAPTEX_PLUGIN_ABI_VERSION, static_cast<uint32_t>(sizeof(double)),                   \
        static_cast<uint32_t>(sizeof(descriptors) / sizeof(descriptors[0])), 0, descriptors}; \
    return &library;                                                                        \
  }

#endif  // HAPTEX_PLUGIN_HPP
