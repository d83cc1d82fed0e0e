// The part of a tick that every trial runs alike (runner/trial.cc, runner/exploration.cc).
#ifndef HAPTEX_RUNNER_TICK_H
#define HAPTEX_RUNNER_TICK_H

#include "plugin_host/plugin_host.h"
#include "runner/sensor_set.h"
#include "world/world.h"

#include <string>

namespace haptex {

// The controller's commands from `input`, one physics step with them, then the sensors reading
// the state that step produced (step 1 of the next tick, so that the row a runner logs after
// this holds the state and its measurements together). Returns why the tick failed (the
// controller's, the world's or a sensor's message), empty when it went through.
inline std::string control_step_and_sense(PluginInstance& controller, const haptex_controller_input& input,
                                          haptex_commands& commands, World& world, SensorSet& sensors) {
  commands = haptex_commands{};
  std::string error = controller.step(&input, &commands);
  if (!error.empty()) return error;
  StepReport report = world.step(commands);
  if (!report.ok) return std::move(report.reason);
  return sensors.sense(world.view());
}

}  // namespace haptex

#endif  // HAPTEX_RUNNER_TICK_H
