#include "core/suggest.h"

#include <gtest/gtest.h>

namespace haptex {
namespace {

TEST(Suggest, EditDistanceKnownValues) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("same", "same"), 0u);
  EXPECT_EQ(edit_distance("time_stpe_s", "time_step_s"), 2u);
}

TEST(Suggest, ClosestPlausibleMatchOrNothing) {
  const std::vector<std::string> keys = {"time_step_s", "substeps", "gravity_m_s2"};
  EXPECT_EQ(closest_match("time_stpe_s", keys), "time_step_s");
  EXPECT_EQ(closest_match("substep", keys), "substeps");
  EXPECT_EQ(closest_match("completely_different", keys), "");
  EXPECT_EQ(did_you_mean("substep", keys), " (did you mean 'substeps'?)");
  EXPECT_EQ(did_you_mean("zzz", keys), "");
}

}  // namespace
}  // namespace haptex
