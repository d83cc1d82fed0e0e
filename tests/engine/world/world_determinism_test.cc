// Two fresh worlds stepped with the same commands give bit-identical views.
#include "world/world.h"

#include "world_test_scenes.h"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>

namespace haptex {
namespace {

class Determinism : public ::testing::TestWithParam<int> {};

TEST_P(Determinism, FreshWorldsGiveBitIdenticalViews) {
  SceneConfig s;  // default grasp scene: pads start on the ball
  s.world.substeps = GetParam();
  auto a = std::make_unique<World>(s);
  auto b = std::make_unique<World>(s);
  ASSERT_EQ(std::memcmp(&a->view(), &b->view(), sizeof(haptex_world_view)), 0);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> noise(-0.003, 0.003);
  haptex_commands c{};
  int ticks_with_finger_contact = 0;
  for (int k = 0; k < 2000; ++k) {
    // a grasp (gravity compensation, 0.3 N squeeze, damping) plus noise; computed from world a's
    // view so both worlds see the same command bits
    c = test::squeeze_commands(a->view(), 0.3, 2e-4);
    for (int j = 0; j < 3; ++j) {
      c.joint_torque_Nm[0][j] += noise(rng);
      c.joint_torque_Nm[1][j] += noise(rng);
    }
    const StepReport ra = a->step(c);
    const StepReport rb = b->step(c);
    ASSERT_EQ(ra.ok, rb.ok);
    ASSERT_EQ(ra.reason, rb.reason);
    ASSERT_EQ(std::memcmp(&a->view(), &b->view(), sizeof(haptex_world_view)), 0) << "tick " << k;
    const haptex_world_view& v = a->view();
    for (int i = 0; i < v.num_contacts; ++i) {
      if (v.contacts[i].body_a.kind == HAPTEX_BODY_FINGER_LINK ||
          v.contacts[i].body_b.kind == HAPTEX_BODY_FINGER_LINK) {
        ++ticks_with_finger_contact;
        break;
      }
    }
  }
  EXPECT_EQ(a->internal_steps(), 2000L * GetParam());
  EXPECT_GT(ticks_with_finger_contact, 1000);  // the comparison covered contact dynamics
}

INSTANTIATE_TEST_SUITE_P(Substeps, Determinism, ::testing::Values(1, 4));

}  // namespace
}  // namespace haptex
