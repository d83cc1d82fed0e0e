// The module's public headers speak project types only: including them must not pull in Ceres,
// glog, gflags or Eigen (SCIENCE/STYLE habit 14). Ceres' headers live in /usr/include, which is
// always on the include path, so a compile-only check would prove nothing; the include guards
// of those libraries are checked instead.
#include "estimation/curvature_fit.h"
#include "estimation/jacobian_check.h"
#include "estimation/residuals.h"

#include <gtest/gtest.h>

#if defined(CERES_PUBLIC_CERES_H_) || defined(CERES_PUBLIC_PROBLEM_H_) || \
    defined(CERES_PUBLIC_COST_FUNCTION_H_)
#error "an estimation public header includes Ceres"
#endif
#if defined(GLOG_LOGGING_H)
#error "an estimation public header includes glog"
#endif
#if defined(GFLAGS_GFLAGS_H_)
#error "an estimation public header includes gflags"
#endif
#if defined(EIGEN_CORE_H) || defined(EIGEN_CORE_MODULE_H)
#error "an estimation public header includes Eigen"
#endif

namespace haptex::estimation {
namespace {

TEST(HeaderHygiene, PublicHeadersAreStandaloneAndThirdPartyFree) {
  // compiled means standalone; the #error checks above mean free of Ceres, glog and Eigen
  ArcFit arc;
  RollingFit rolling;
  ProfileFit profile;
  EXPECT_FALSE(arc.summary.usable);
  EXPECT_FALSE(rolling.summary.usable);
  EXPECT_FALSE(profile.summary.usable);
  EXPECT_TRUE(std::isnan(arc.curvature_1_m.value));  // unset estimates are NaN, not 0
  EXPECT_EQ(arc.summary.message, "fit not run");
}

}  // namespace
}  // namespace haptex::estimation
