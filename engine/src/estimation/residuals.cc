// Residual models of the curvature fits and their analytic Jacobians (derivations inline).
#include "estimation/residuals.h"

#include "estimation/profile_model.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace haptex::estimation {
namespace {

double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
Vec2 perp(Vec2 v) { return {-v.y, v.x}; }  // +90°

// q = p − p₀ with p₀ = m + e n₀, plus n₀ and n₀' = perp(n₀).
struct ArcFrame {
  Vec2 n0, n0p, q;
};

ArcFrame arc_frame(const double params[3], Vec2 centroid_O, Vec2 p_O) {
  // a solver evaluates every residual at the same θ₀ in turn: keep its sine and cosine
  thread_local double cached_theta = kNaN, cached_c = 1.0, cached_s = 0.0;
  if (!(params[0] == cached_theta)) {
    cached_theta = params[0];
    cached_c = std::cos(cached_theta);
    cached_s = std::sin(cached_theta);
  }
  const double c = cached_c;
  const double s = cached_s;
  ArcFrame f;
  f.n0 = {c, s};
  f.n0p = {-s, c};
  f.q = {p_O.x - centroid_O.x - params[1] * c, p_O.y - centroid_O.y - params[1] * s};
  return f;
}

// 3-point Gauss–Legendre on [0, 1].
constexpr double kGaussX[3] = {0.5 - 0.38729833462074168852, 0.5, 0.5 + 0.38729833462074168852};
constexpr double kGaussW[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};

}  // namespace

double wrap_angle_rad(double angle_rad) {
  double a = std::remainder(angle_rad, 2.0 * kPi);  // [−π, π]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

// a = κ|q|² − 2 q·n₀ and A = sqrt(1 + κ a) = κ · |p − centre|, so r = a / (1 + A) equals
// (A − 1)/κ = |p − centre| − 1/κ without the cancellation at small κ.
//   ∂a/∂θ₀ = −2 (1 + eκ) q·n₀'   (∂q/∂θ₀ = −e n₀', ∂n₀/∂θ₀ = n₀')
//   ∂a/∂e  = 2 − 2κ q·n₀         (∂q/∂e = −n₀)
//   ∂a/∂κ  = |q|²
//   ∂A/∂x  = (κ ∂a/∂x + [x = κ] a) / (2A),   ∂r/∂x = ∂a/∂x/(1 + A) − a ∂A/∂x/(1 + A)².
double arc_distance_m(const double params[3], Vec2 centroid_O, Vec2 p_O, double* jacobian) {
  const ArcFrame f = arc_frame(params, centroid_O, p_O);
  const double e = params[1];
  const double kappa = params[2];
  const double qq = dot(f.q, f.q);
  const double qn = dot(f.q, f.n0);
  const double a = kappa * qq - 2.0 * qn;
  const double big_a = std::sqrt(std::max(1.0 + kappa * a, 0.0));
  const double den = 1.0 + big_a;
  const double r = a / den;
  if (jacobian) {
    const double da[3] = {-2.0 * (1.0 + e * kappa) * dot(f.q, f.n0p), 2.0 - 2.0 * kappa * qn, qq};
    const double inv_2a = 1.0 / (2.0 * std::max(big_a, 1e-300));
    for (int k = 0; k < 3; ++k) {
      const double d_big_a = (kappa * da[k] + (k == 2 ? a : 0.0)) * inv_2a;
      jacobian[k] = da[k] / den - a * d_big_a / (den * den);
    }
  }
  return r;
}

// v = κq − n₀ points along the outward normal (for either sign of κ: at q = 0 it is −n₀, and
// for κ > 0 it is κ (p − centre)). ψ̂ = atan2(v), dψ̂ = cross(v, dv) / |v|², with
//   ∂v/∂θ₀ = −(1 + κe) n₀',  ∂v/∂e = −κ n₀,  ∂v/∂κ = q.
double arc_normal_angle_rad(const double params[3], Vec2 centroid_O, Vec2 p_O, double* jacobian) {
  const ArcFrame f = arc_frame(params, centroid_O, p_O);
  const double e = params[1];
  const double kappa = params[2];
  const Vec2 v{kappa * f.q.x - f.n0.x, kappa * f.q.y - f.n0.y};
  if (jacobian) {
    const double inv_vv = 1.0 / std::max(dot(v, v), 1e-300);
    const Vec2 dv[3] = {{-(1.0 + kappa * e) * f.n0p.x, -(1.0 + kappa * e) * f.n0p.y},
                        {-kappa * f.n0.x, -kappa * f.n0.y},
                        f.q};
    for (int k = 0; k < 3; ++k) jacobian[k] = cross(v, dv[k]) * inv_vv;
  }
  return std::atan2(v.y, v.x);
}

double rolling_residual_rad(double object_curvature_1_m, const RollingStep& step,
                            double* d_dkappa) {
  if (d_dkappa) *d_dkappa = step.dsigma_o_m;
  return step.tip_curvature_1_m * step.dsigma_f_m + object_curvature_1_m * step.dsigma_o_m -
         step.dphi_rel_rad;
}

int ProfileGrid::segment(double arc_length_m) const {
  const double t = (arc_length_m - start_arc_length_m) / node_spacing_m;
  const int last_segment = std::max(num_nodes - 2, 0);
  if (!(t > 0.0)) return 0;  // also NaN
  if (t >= static_cast<double>(last_segment)) return last_segment;
  return static_cast<int>(std::floor(t));
}

// The discrete model and its exact derivatives.
//
// On segment j (local u ∈ [0, Δs]) κ is linear, so θ(s_j + u) = θ_j + κ_j u + (κ_{j+1} − κ_j)
// u²/(2Δs) exactly, and p(s_j + h) = p_j + h Σ_g w_g t(θ(s_j + x_g h)) with t = (cos θ, sin θ).
// The point s lies in segment m at local offset h (h = Δs for the full segments before it).
//
// ∂θ/∂κ_k at a quadrature point of segment j is a constant c_k(j) from the earlier segments
// (hat function k integrates to Δs/2 over each of its two segments) plus a local part:
//   segment k:     u − u²/(2Δs)   (falling half of hat k),  c_k(k) = Δs/2 if k ≥ 1 else 0
//   segment k − 1: u²/(2Δs)       (rising half of hat k),   c_k(k − 1) = 0
//   segments after k: no local part, c_k = C_k = Δs/2 for k = 0, Δs otherwise.
// Hence, with the sums d, a, b of detail::ProfileSegment:
//   ∂p/∂κ_k = c_k(k) perp(d_k) + a_k + b_{k−1} + C_k perp(p(s) − p_{k+1}) [last term if k < m],
//   ∂p/∂θ₀ = perp(p(s) − p₀),   ∂p/∂(x₀, y₀) = I,
//   ∂θ/∂κ_k = c_k(m) + [k = m](h − h²/(2Δs)) + [k = m + 1] h²/(2Δs),   ∂θ/∂θ₀ = 1.
namespace detail {

ProfileSegment integrate_segment(double theta_start_rad, double kappa_start, double kappa_end,
                                 double node_spacing_m, double h_m) {
  const double slope = (kappa_end - kappa_start) / node_spacing_m;
  ProfileSegment seg;
  for (int g = 0; g < 3; ++g) {
    const double u = kGaussX[g] * h_m;
    const double th = theta_start_rad + kappa_start * u + 0.5 * slope * u * u;
    const double wt = h_m * kGaussW[g];
    const double c = std::cos(th);
    const double s = std::sin(th);
    const double rise = u * u / (2.0 * node_spacing_m);
    const double fall = u - rise;
    seg.d.x += wt * c;
    seg.d.y += wt * s;
    seg.a.x -= wt * s * fall;
    seg.a.y += wt * c * fall;
    seg.b.x -= wt * s * rise;
    seg.b.y += wt * c * rise;
  }
  return seg;
}

ProfilePoint assemble_profile_point(const ProfileGrid& grid, const double pose[3],
                                    const double* kappa, int m, double h, const Vec2* node_p,
                                    const ProfileSegment* full, const ProfileSegment& partial,
                                    double theta_m, double* dp_dpose, double* dtheta_dpose,
                                    double* dp_dkappa, double* dtheta_dkappa) {
  const double ds = grid.node_spacing_m;
  const double half_ds = 0.5 * ds;
  auto tail_constant = [&](int k) { return k == 0 ? half_ds : ds; };  // C_k
  auto own_constant = [&](int k) { return k >= 1 ? half_ds : 0.0; };  // c_k(k)
  const double slope = (kappa[m + 1] - kappa[m]) / ds;
  const Vec2 p{node_p[m].x + partial.d.x, node_p[m].y + partial.d.y};
  const double theta = theta_m + kappa[m] * h + 0.5 * slope * h * h;

  if (dp_dkappa) {
    const Vec2 ps = perp(p);
    for (int k = 0; k <= m + 1; ++k) {
      Vec2 g{0.0, 0.0};
      if (k <= m) {
        const ProfileSegment& own = k < m ? full[k] : partial;
        const Vec2 pd = perp(own.d);
        g.x += own_constant(k) * pd.x + own.a.x;
        g.y += own_constant(k) * pd.y + own.a.y;
      }
      if (k >= 1) {
        const ProfileSegment& before = k - 1 < m ? full[k - 1] : partial;
        g.x += before.b.x;
        g.y += before.b.y;
      }
      if (k < m) {
        const Vec2 pn = perp(node_p[k + 1]);
        g.x += tail_constant(k) * (ps.x - pn.x);
        g.y += tail_constant(k) * (ps.y - pn.y);
      }
      dp_dkappa[2 * k] = g.x;
      dp_dkappa[2 * k + 1] = g.y;
    }
  }
  if (dtheta_dkappa) {
    for (int k = 0; k < m; ++k) dtheta_dkappa[k] = tail_constant(k);
    dtheta_dkappa[m] = own_constant(m) + h - h * h / (2.0 * ds);
    dtheta_dkappa[m + 1] = h * h / (2.0 * ds);
  }
  if (dp_dpose) {
    const Vec2 rel_perp = perp({p.x - pose[0], p.y - pose[1]});
    dp_dpose[0] = 1.0;
    dp_dpose[1] = 0.0;
    dp_dpose[2] = rel_perp.x;
    dp_dpose[3] = 0.0;
    dp_dpose[4] = 1.0;
    dp_dpose[5] = rel_perp.y;
  }
  if (dtheta_dpose) {
    dtheta_dpose[0] = 0.0;
    dtheta_dpose[1] = 0.0;
    dtheta_dpose[2] = 1.0;
  }
  return {p, theta};
}

}  // namespace detail

ProfilePoint profile_point(const ProfileGrid& grid, const double pose[3], const double* kappa,
                           double arc_length_m, double* dp_dpose, double* dtheta_dpose,
                           double* dp_dkappa, double* dtheta_dkappa) {
  const double ds = grid.node_spacing_m;
  const int m = grid.segment(arc_length_m);
  const double h = arc_length_m - (grid.start_arc_length_m + m * ds);
  // nodes and full segments before s (scratch grows once per thread)
  thread_local std::vector<Vec2> node_p;
  thread_local std::vector<detail::ProfileSegment> full;
  node_p.resize(static_cast<size_t>(m) + 1);
  full.resize(static_cast<size_t>(m));
  node_p[0] = {pose[0], pose[1]};
  double theta = pose[2];
  for (int j = 0; j < m; ++j) {
    const size_t u = static_cast<size_t>(j);
    full[u] = detail::integrate_segment(theta, kappa[j], kappa[j + 1], ds, ds);
    node_p[u + 1] = {node_p[u].x + full[u].d.x, node_p[u].y + full[u].d.y};
    theta += (kappa[j] + kappa[j + 1]) * 0.5 * ds;
  }
  const detail::ProfileSegment partial =
      detail::integrate_segment(theta, kappa[m], kappa[m + 1], ds, h);
  return detail::assemble_profile_point(grid, pose, kappa, m, h, node_p.data(), full.data(),
                                        partial, theta, dp_dpose, dtheta_dpose, dp_dkappa,
                                        dtheta_dkappa);
}

}  // namespace haptex::estimation
