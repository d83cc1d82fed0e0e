#include "core/scene.h"

namespace haptex {

HandConfig default_hand() {
  HandConfig hand;
  // Left finger: base at the palm's left edge, zero angle pointing up (+y). It curls toward +x
  // (clockwise, negative joint angles at the middle and distal joints). The initial angles put
  // its flat pad exactly on the left side of the default ball (R = 23 mm at (0, 60 mm)).
  FingerConfig& l = hand.left;
  l.base_W = Pose2{-0.05, 0.0, deg_to_rad(90.0)};
  l.joint_min_deg = {-15.0, -140.0, -100.0};
  l.joint_max_deg = {95.0, -30.0, 10.0};
  l.initial_joint_deg = {37.311620060733595, -83.54741467999811, -43.76420538073548};
  l.tip.shape = TipShape::flat;

  // Right finger: the mirror image, with the paper's round tip of 25 mm radius.
  FingerConfig& r = hand.right;
  r = l;
  r.base_W = Pose2{0.05, 0.0, deg_to_rad(90.0)};
  for (int i = 0; i < 3; ++i) {
    r.joint_min_deg[i] = -l.joint_max_deg[i];
    r.joint_max_deg[i] = -l.joint_min_deg[i];
    r.initial_joint_deg[i] = -l.initial_joint_deg[i];
  }
  r.tip.shape = TipShape::round;
  r.tip.radius_m = 0.025;
  return hand;
}

}  // namespace haptex
