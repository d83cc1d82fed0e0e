// Private: the pieces of the profile model (residuals.h, profile_point) shared by the public
// evaluator and the caching evaluator of the fit's cost functions. No Ceres here.
#pragma once

#include <vector>

#include "estimation/residuals.h"

namespace haptex::estimation::detail {

// Quadrature sums over one segment, from its start s_j over a local extent h (Δs when full):
//   d = Σ_g h w_g t_g                    (so p(s_j + h) = p_j + d)
//   a = Σ_g h w_g perp(t_g) (u − u²/(2Δs))   falling half of hat j
//   b = Σ_g h w_g perp(t_g) u²/(2Δs)         rising half of hat j + 1
struct ProfileSegment {
  Vec2 d{0.0, 0.0};
  Vec2 a{0.0, 0.0};
  Vec2 b{0.0, 0.0};
};

ProfileSegment integrate_segment(double theta_start_rad, double kappa_start, double kappa_end,
                                 double node_spacing_m, double h_m);

// p(s), θ(s) and the optional Jacobians (layout of profile_point) for s in segment m at local
// offset h, from the node positions node_p[0..m], the full segments full[0..m−1] and the
// partial segment m, whose start angle is theta_m.
ProfilePoint assemble_profile_point(const ProfileGrid& grid, const double pose[3],
                                    const double* kappa, int m, double h, const Vec2* node_p,
                                    const ProfileSegment* full, const ProfileSegment& partial,
                                    double theta_m, double* dp_dpose, double* dtheta_dpose,
                                    double* dp_dkappa, double* dtheta_dkappa);

// Evaluates the model like profile_point, but keeps the nodes and full segments it computed and
// reuses them while the pose and the κ prefix they depend on are unchanged. A solver evaluates
// every sample at the same parameters in turn, so one pass costs O(nodes) trigonometry instead
// of O(samples × nodes). Not thread-safe: one cache per problem, solved on one thread.
class ProfileCache {
 public:
  explicit ProfileCache(const ProfileGrid& grid) : grid_(grid) {}
  // `kappa_blocks[k][0]` is κ_k for k = 0 .. grid.last_node(s).
  ProfilePoint point(const double pose[3], double const* const* kappa_blocks, double s,
                     double* dp_dpose, double* dtheta_dpose, double* dp_dkappa,
                     double* dtheta_dkappa);

 private:
  ProfileGrid grid_;
  double pose_[3] = {kNaN, kNaN, kNaN};
  std::vector<double> kappa_;         // κ values seen, in node order
  std::vector<Vec2> node_p_;          // p_j for j = 0 .. full_.size()
  std::vector<double> node_theta_;    // θ_j, same indices
  std::vector<ProfileSegment> full_;  // full segments 0 .. valid − 1
};

}  // namespace haptex::estimation::detail
