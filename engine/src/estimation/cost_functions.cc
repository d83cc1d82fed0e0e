#include "estimation/cost_functions.h"

#include "estimation/object_estimators.h"

namespace haptex::estimation::detail {

bool FrictionCost::Evaluate(double const* const* parameters, double* residuals,
                            double** jacobians) const {
  double d = 0.0;
  residuals[0] = friction_residual(parameters[0][0], normal_N_, tangential_N_, sigma_N_, &d);
  if (jacobians && jacobians[0]) jacobians[0][0] = d;
  return true;
}

bool ProfileSampleCost::Evaluate(double const* const* parameters, double* residuals,
                                 double** jacobians) const {
  // Jacobian scratch (grows once per thread)
  thread_local std::vector<double> dp_dkappa, dtheta_dkappa;
  const size_t n = static_cast<size_t>(num_kappa_);
  if (dtheta_dkappa.size() < n) {
    dp_dkappa.resize(2 * n);
    dtheta_dkappa.resize(n);
  }
  bool want_kappa = false;
  if (jacobians) {
    for (size_t k = 0; k < n; ++k) want_kappa = want_kappa || jacobians[1 + k] != nullptr;
  }
  const bool want_pose = jacobians && jacobians[0];
  double dp_dpose[6];
  double dtheta_dpose[3];
  const ProfilePoint pt = cache_->point(
      parameters[0], parameters + 1, s_, want_pose ? dp_dpose : nullptr,
      want_pose ? dtheta_dpose : nullptr, want_kappa ? dp_dkappa.data() : nullptr,
      want_kappa ? dtheta_dkappa.data() : nullptr);

  if (kind_ == Kind::position) {
    residuals[0] = (pt.p_O.x - p_O_.x) * inv_sigma_;
    residuals[1] = (pt.p_O.y - p_O_.y) * inv_sigma_;
    if (want_pose) {
      for (int i = 0; i < 6; ++i) jacobians[0][i] = dp_dpose[i] * inv_sigma_;
    }
    if (want_kappa) {
      for (size_t k = 0; k < n; ++k) {
        if (!jacobians[1 + k]) continue;
        jacobians[1 + k][0] = dp_dkappa[2 * k] * inv_sigma_;
        jacobians[1 + k][1] = dp_dkappa[2 * k + 1] * inv_sigma_;
      }
    }
  } else {
    const double predicted = pt.tangent_angle_rad - 0.5 * kPi;
    residuals[0] = wrap_angle_rad(psi_ - predicted) * inv_sigma_;
    if (want_pose) {
      for (int i = 0; i < 3; ++i) jacobians[0][i] = -dtheta_dpose[i] * inv_sigma_;
    }
    if (want_kappa) {
      for (size_t k = 0; k < n; ++k) {
        if (jacobians[1 + k]) jacobians[1 + k][0] = -dtheta_dkappa[k] * inv_sigma_;
      }
    }
  }
  return true;
}

}  // namespace haptex::estimation::detail
