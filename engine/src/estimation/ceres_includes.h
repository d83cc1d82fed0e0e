// Private to engine/src/estimation/: the one place that includes Ceres, glog and Eigen.
//
// Their headers do not compile cleanly under the project's warning set (-Wshadow, -Wconversion,
// -Wextra ...). This wrapper marks itself as a system header so that warnings attributed to the
// lines below, and to the libraries' own inline code, are not reported; our own code that
// includes it keeps every warning. Never include it from a public header (curvature_fit.h,
// residuals.h, jacobian_check.h speak project types only).
#pragma once
#pragma GCC system_header

// libceres is prebuilt (not sanitized) with Eigen's default assumption that malloc returns
// 16-byte aligned memory, so its Eigen objects are freed with std::free. Eigen drops that
// assumption when it sees AddressSanitizer and frees with its own aligned scheme instead: an
// Eigen object allocated inside libceres and destroyed in our code (GradientChecker's
// ProbeResults) then corrupts the heap in the asan presets. Keep the two sides in agreement.
#if defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_MALLOC_ALREADY_ALIGNED)
#define EIGEN_MALLOC_ALREADY_ALIGNED 1
#endif

#include <ceres/ceres.h>
#include <ceres/gradient_checker.h>
#include <glog/logging.h>

#include <Eigen/Core>
#include <Eigen/Dense>
