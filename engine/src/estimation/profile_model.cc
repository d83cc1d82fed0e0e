#include "estimation/profile_model.h"

#include <algorithm>

namespace haptex::estimation::detail {

ProfilePoint ProfileCache::point(const double pose[3], double const* const* kappa_blocks,
                                 double s, double* dp_dpose, double* dtheta_dpose,
                                 double* dp_dkappa, double* dtheta_dkappa) {
  const double ds = grid_.node_spacing_m;
  const int m = grid_.segment(s);
  const size_t needed = static_cast<size_t>(m) + 2;  // κ_0 .. κ_{m+1}

  // which cached full segments are still valid: segment j used the pose and κ_j, κ_{j+1}
  size_t valid = full_.size();
  if (!(pose[0] == pose_[0] && pose[1] == pose_[1] && pose[2] == pose_[2])) {
    valid = 0;
    std::copy(pose, pose + 3, pose_);
  }
  const size_t known = std::min(kappa_.size(), needed);
  for (size_t k = 0; k < known; ++k) {
    if (!(kappa_blocks[k][0] == kappa_[k])) {
      valid = std::min(valid, k == 0 ? size_t{0} : k - 1);
      break;
    }
  }
  if (kappa_.size() < needed) kappa_.resize(needed);
  for (size_t k = 0; k < needed; ++k) kappa_[k] = kappa_blocks[k][0];

  // extend the nodes up to segment m
  full_.resize(valid);
  node_p_.resize(valid + 1);
  node_theta_.resize(valid + 1);
  if (valid == 0) {
    node_p_[0] = {pose[0], pose[1]};
    node_theta_[0] = pose[2];
  }
  for (size_t j = valid; j < static_cast<size_t>(m); ++j) {
    full_.push_back(integrate_segment(node_theta_[j], kappa_[j], kappa_[j + 1], ds, ds));
    node_p_.push_back({node_p_[j].x + full_[j].d.x, node_p_[j].y + full_[j].d.y});
    node_theta_.push_back(node_theta_[j] + (kappa_[j] + kappa_[j + 1]) * 0.5 * ds);
  }

  const size_t mu = static_cast<size_t>(m);
  const double h = s - (grid_.start_arc_length_m + m * ds);
  const ProfileSegment partial =
      integrate_segment(node_theta_[mu], kappa_[mu], kappa_[mu + 1], ds, h);
  return assemble_profile_point(grid_, pose, kappa_.data(), m, h, node_p_.data(), full_.data(),
                                partial, node_theta_[mu], dp_dpose, dtheta_dpose, dp_dkappa,
                                dtheta_dkappa);
}

}  // namespace haptex::estimation::detail
