// Placing a fingertip on an object's cross-section by inverse kinematics within the joint limits:
// which point of the contour the pad centre can touch, with the pad facing the surface (the tip's
// x axis along the inward normal), and the joint angles that do it. Used to compute the initial
// finger joint angles of an experiment (both tips on the object) instead of finding them by trial.
// Plain types in the interface (core's Vec2, the ABI's finger state).
#pragma once

#include "core/scene.h"
#include "kinematics/kinematics.h"

#include <cstddef>
#include <vector>

namespace haptex {

struct TipPlacementOptions {
  // The outward object normal the contact should have (the direction from the object toward the
  // finger, e.g. (−1, 0) for a finger on the object's left); need not be unit length.
  Vec2 preferred_normal_W{-1.0, 0.0};
  // Contour samples whose outward normal is further than this from preferred_normal_W are not
  // considered; (0, 180].
  double max_normal_deviation_deg = 60.0;
  // The pad centre goes this far inside the surface (along −n), to start with a small squeeze on
  // a soft pad; [0, 0.01].
  double preload_m = 0.0;
  // A placement is "comfortable" when every joint is at least this far inside its limits; among
  // the comfortable ones the one whose normal is closest to preferred_normal_W wins, otherwise
  // the one furthest inside its limits; [0, 90].
  double min_joint_margin_deg = 10.0;
  TipIkOptions ik;  // match_angle is forced on: the pad must face the surface
};

struct TipPlacement {
  bool found = false;            // some candidate sample was reached exactly by the IK
  std::size_t contour_index = 0; // the chosen sample
  Vec2 contact_W;                // that sample's point and outward normal
  Vec2 normal_W;
  double normal_deviation_deg = 0.0;  // angle between normal_W and preferred_normal_W
  double joint_margin_deg = 0.0;      // smallest distance of a joint to its limit
  TipIkResult ik;                     // the joint angles (ik.q_rad) and the tip pose they give
  int candidates = 0;                 // samples within max_normal_deviation_deg
};

// The finger state the world reports for a finger config (as world.cc builds it), with every
// joint at the middle of its range: the start the placement's IK searches from.
haptex_finger_state finger_state_at_mid_range(const FingerConfig& finger);

// Tries every contour sample (points and outward unit normals in W, same length) within the
// normal window, solving the tip IK for X_WT = {p − preload·n, atan2(−n)} from the finger's
// current joint angles (finger.q_rad, e.g. mid-range). Deterministic; O(samples × IK).
// @throws std::invalid_argument for mismatched or empty inputs or options out of range.
TipPlacement place_tip_on_contour(const haptex_finger_state& finger, const std::vector<Vec2>& points_W,
                                  const std::vector<Vec2>& normals_W, const TipPlacementOptions& options = {});

}  // namespace haptex
