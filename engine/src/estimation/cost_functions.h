// Private: the Ceres cost functions of the fits. Each wraps a residual model of residuals.h
// (analytic Jacobian) and whitens it by its σ. Used by the fits and by jacobian_check.cc.
#pragma once

#include <memory>
#include <vector>

#include "estimation/ceres_includes.h"
#include "estimation/profile_model.h"
#include "estimation/residuals.h"

namespace haptex::estimation::detail {

// (A) The arc parameter block is {θ₀, e/S, κ S}, with S a length of the data's size (the fit
// uses the RMS distance of the points from the reference point), so that the three parameters
// are O(1) and Ceres' relative tolerances mean the same for each. S = 1 gives {θ₀, e, κ}.
struct ArcScaling {
  double scale_m = 1.0;
  void to_physical(const double* scaled, double physical[3]) const {
    physical[0] = scaled[0];
    physical[1] = scaled[1] * scale_m;
    physical[2] = scaled[2] / scale_m;
  }
  void scale_jacobian(const double physical_jac[3], double factor, double* out) const {
    out[0] = physical_jac[0] * factor;
    out[1] = physical_jac[1] * scale_m * factor;
    out[2] = physical_jac[2] / scale_m * factor;
  }
};

// (A) distance to the arc / σ_p; one parameter block (scaled, see ArcScaling).
class ArcPositionCost final : public ceres::SizedCostFunction<1, 3> {
 public:
  ArcPositionCost(Vec2 reference_O, Vec2 p_O, double sigma_m, ArcScaling scaling = {})
      : reference_O_(reference_O), p_O_(p_O), inv_sigma_(1.0 / sigma_m), scaling_(scaling) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    double x[3], jac[3];
    scaling_.to_physical(parameters[0], x);
    const bool want = jacobians && jacobians[0];
    residuals[0] = arc_distance_m(x, reference_O_, p_O_, want ? jac : nullptr) * inv_sigma_;
    if (want) scaling_.scale_jacobian(jac, inv_sigma_, jacobians[0]);
    return true;
  }

 private:
  Vec2 reference_O_, p_O_;
  double inv_sigma_;
  ArcScaling scaling_;
};

// (A) wrap(ψ_i − ψ̂_i) / σ_ψ.
class ArcNormalCost final : public ceres::SizedCostFunction<1, 3> {
 public:
  ArcNormalCost(Vec2 reference_O, Vec2 p_O, double normal_angle_rad, double sigma_rad,
                ArcScaling scaling = {})
      : reference_O_(reference_O), p_O_(p_O), psi_(normal_angle_rad), inv_sigma_(1.0 / sigma_rad),
        scaling_(scaling) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    double x[3], jac[3];
    scaling_.to_physical(parameters[0], x);
    const bool want = jacobians && jacobians[0];
    const double predicted = arc_normal_angle_rad(x, reference_O_, p_O_, want ? jac : nullptr);
    residuals[0] = wrap_angle_rad(psi_ - predicted) * inv_sigma_;
    if (want) scaling_.scale_jacobian(jac, -inv_sigma_, jacobians[0]);
    return true;
  }

 private:
  Vec2 reference_O_, p_O_;
  double psi_, inv_sigma_;
  ArcScaling scaling_;
};

// (B) (κ_f Δσ_f + κ_o Δσ_o − Δφ_rel) / σ_k; one parameter κ_o.
class RollingCost final : public ceres::SizedCostFunction<1, 1> {
 public:
  RollingCost(const RollingStep& step, double sigma_rad)
      : step_(step), inv_sigma_(1.0 / sigma_rad) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    double d = 0.0;
    residuals[0] = rolling_residual_rad(parameters[0][0], step_, &d) * inv_sigma_;
    if (jacobians && jacobians[0]) jacobians[0][0] = d * inv_sigma_;
    return true;
  }

 private:
  RollingStep step_;
  double inv_sigma_;
};

// Friction: (|f_t| − μ f_n) / σ for one sliding sample; one parameter μ (object_estimators.h).
class FrictionCost final : public ceres::SizedCostFunction<1, 1> {
 public:
  FrictionCost(double normal_N, double tangential_N, double sigma_N)
      : normal_N_(normal_N), tangential_N_(tangential_N), sigma_N_(sigma_N) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  double normal_N_, tangential_N_, sigma_N_;
};

// (C) a measured point or normal at arc length s. Parameter blocks: the pose {x₀, y₀, θ₀}, then
// κ_0 .. κ_last (one block of size 1 each; last = grid.last_node(s)).
class ProfileSampleCost final : public ceres::CostFunction {
 public:
  enum class Kind { position, normal };
  // position: residual (p(s) − p_O) / σ (2 values); normal: wrap(ψ − (θ(s) − π/2)) / σ.
  // All cost functions of one problem share one cache (see ProfileCache).
  ProfileSampleCost(Kind kind, std::shared_ptr<ProfileCache> cache, const ProfileGrid& grid,
                    double arc_length_m, Vec2 p_O, double normal_angle_rad, double sigma)
      : kind_(kind), cache_(std::move(cache)), s_(arc_length_m), p_O_(p_O),
        psi_(normal_angle_rad), inv_sigma_(1.0 / sigma),
        num_kappa_(grid.last_node(arc_length_m) + 1) {
    set_num_residuals(kind == Kind::position ? 2 : 1);
    mutable_parameter_block_sizes()->push_back(3);
    for (int k = 0; k < num_kappa_; ++k) mutable_parameter_block_sizes()->push_back(1);
  }
  int num_kappa() const { return num_kappa_; }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Kind kind_;
  std::shared_ptr<ProfileCache> cache_;
  double s_;
  Vec2 p_O_;
  double psi_;
  double inv_sigma_;
  int num_kappa_;
};

// (C) smoothness prior λ (κ_{j+1} − κ_j) / Δs on two node blocks.
class SmoothnessCost final : public ceres::SizedCostFunction<1, 1, 1> {
 public:
  explicit SmoothnessCost(double weight_per_m) : weight_(weight_per_m) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    residuals[0] = weight_ * (parameters[1][0] - parameters[0][0]);
    if (jacobians) {
      if (jacobians[0]) jacobians[0][0] = -weight_;
      if (jacobians[1]) jacobians[1][0] = weight_;
    }
    return true;
  }

 private:
  double weight_;  // λ / Δs
};

}  // namespace haptex::estimation::detail
