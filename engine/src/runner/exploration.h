// An exploration trial: the paper's three-phase cycle (Okamura, Turner & Cutkosky 1997, §3.1–3.2)
// driving the simulation.
//
// The tick, in the order of trial.h:
//   1. sense: the fingertip and palm contacts with the object (points, normals, forces) from the
//      world view, the object model placed by them (centre = contact + model radius along the
//      normal; orientation integrated from the holding fingers' contact velocities), the fingers'
//      workspace margins and the grasp margins of the current and the next grasps;
//   2. the phase machine consumes the measurements; at the start of every phase the planner
//      plugin plans the phase from the model; the task (roles, ramp, targets) is updated;
//   3. the controller plugin turns the task into joint torques;
//   4. the world takes one step.
// Transitions come only from measured events (joint limits, grasp margins, goal, time); nothing
// is scripted. Every transition goes to events.jsonl with its reason.
#pragma once

#include "experiment/experiment.h"
#include "plugin_host/plugin_host.h"
#include "runner/trial.h"

namespace haptex {

// @pre config.exploration.enabled. Same contract as run_trial.
TrialSummary run_exploration_trial(const ExperimentConfig& config, const PluginRegistry& registry,
                                   const TrialOptions& options);

}  // namespace haptex
