// Header-only tactile array model (SCIENCE.md §4): contact geometry -> surface pressure ->
// sub-surface stress at the sensing depth -> element averages -> gain, noise, saturation and
// quantisation -> contact location and force. Standard library only, so plugins can use it
// without linking any engine module.
//
// Pipeline of ArrayModel, per image (SCIENCE §4.1):
//  1. Gap g(u, v): distance along the pad's outward normal from the undeformed pad surface to the
//     object, on a fine sub-grid over the array plus a margin (ArrayConfig::subsamples per element
//     and per axis). The caller supplies it as a function of sub-grid indices; +inf = no surface
//     (off the pad, or the ray misses the object). ray_gap_m() computes it from a signed distance.
//  2. Winkler elastic foundation (Johnson, Contact Mechanics §5.8; SCIENCE §4.2):
//     p = k_w · max(0, δ − g), with the rigid approach δ solved so that Σ p·h² = F_n, the normal
//     force the physics applied. Σ p·h² is convex, piecewise linear and increasing in δ, so Newton
//     started above the root decreases monotonically onto it and is exact after finitely many
//     steps. Only the connected region around the seeds (Bullet's contact points) is searched:
//     a descent to the local gap minimum, then a flood fill over {g <= τ} with τ grown until
//     Σ k_w·max(0, τ − g)·h² >= F_n. A separate patch with no seed in it is not found.
//  3. Skin: the 3-D Boussinesq vertical-stress kernel at depth d,
//     K₃(r) = (3/2π) d³/(r² + d²)^{5/2}, averaged over each sub-grid cell, truncated to cells whose
//     centre lies within kernel_radius_m (default 4 d) and then scaled so that Σ K·h² = 1 exactly
//     (force conservation on the grid). The continuous kernel has the fraction
//     d³/(R² + d²)^{3/2} of its mass beyond radius R (1.4 % at R = 4 d); the scaling spreads
//     that tail back over the kept cells in proportion. The sub-grid extends the array by the
//     kernel radius on every side, so every surface pressure that can load an element is on it.
//  4. Element integration: the mean sub-surface stress over a box of width w_e = element_fill ·
//     pitch centred on each element (sub-cells partly inside count by their overlap).
//     Steps 3 and 4 are one linear map from the sub-grid to the elements; it is tabulated once at
//     construction (per sub-cell phase and element offset), so rendering costs one multiply-add
//     per (loaded sub-cell, element within reach), two lanes at a time (rows padded to even).
//  5. Measurement: gain, Gaussian noise σ_n (from a caller-supplied standard-normal source, i.e.
//     the trial's haptex_rng), saturation at ±saturation_Pa and quantisation to `bits` over that
//     range, rounding to the nearest code (ties to even). This is a tared, offset-subtracted
//     reading: unloaded elements read zero-mean noise, so the force sum is not biased by
//     clipping noise at zero.
//  6. Estimates: thresholded centroid (weights p − T over the elements above
//     T = threshold_fraction · max; subtracting T keeps the estimate continuous as elements cross
//     the threshold — with raw weights a noise-free sphere contact jumps by up to 0.13 mm at a
//     10 % threshold), an optional 3-point parabolic peak fit, the force Σ image·pitch²/gain (each
//     element stands for its pitch × pitch cell), and shape measures (peak fraction, RMS spread).
//
// Units: SI. Array frame A (plugin_abi.h, haptex_tactile_frame): origin at the pad centre, u
// across the pad in the hand plane, v along z; column c at u = (c − (cols − 1)/2)·pitch, row r at
// v = (r − (rows − 1)/2)·pitch; element (r, c) at index r·cols + c.
//
// Allocation: the constructor sizes every buffer; solve/render/measure/estimates allocate
// nothing. Not thread-safe per instance (one model per fingertip).
//
// Cost (tests/benchmarks/sensors_bench.cc): an 8×8 image of a ball contact is ~44 ray marches of
// ~2.7 signed-distance calls each, the Winkler search and solve, the render and 64 noise draws;
// the ray marches (dependent chains through the caller's distance function) and the draws
// dominate.
#ifndef HAPTEX_TACTILE_MODEL_HPP
#define HAPTEX_TACTILE_MODEL_HPP

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace haptex::tactile {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ================================================================ Hertz (SCIENCE §4.2) [V]

// Effective radius R*: 1/R* = 1/r1 + 1/r2. Pass +inf for a flat surface; a concave surface has a
// negative radius. Returns +inf for two flats.
inline double effective_radius_m(double r1_m, double r2_m) {
  const double k = (std::isinf(r1_m) ? 0.0 : 1.0 / r1_m) + (std::isinf(r2_m) ? 0.0 : 1.0 / r2_m);
  return k == 0.0 ? kInf : 1.0 / k;
}

// Effective modulus E*: 1/E* = (1 − ν1²)/E1 + (1 − ν2²)/E2. Pass E = +inf for a rigid body.
inline double effective_modulus_Pa(double E1_Pa, double nu1, double E2_Pa, double nu2) {
  const double c = (std::isinf(E1_Pa) ? 0.0 : (1.0 - nu1 * nu1) / E1_Pa) +
                   (std::isinf(E2_Pa) ? 0.0 : (1.0 - nu2 * nu2) / E2_Pa);
  return c == 0.0 ? kInf : 1.0 / c;
}

struct HertzContact {
  double radius_m = kNaN;          // a: contact radius
  double approach_m = kNaN;        // δ: mutual approach of distant points
  double peak_pressure_Pa = kNaN;  // p₀
};

// Sphere on sphere (or on a plane): a = (3 F R*/(4 E*))^{1/3}, δ = a²/R*, p₀ = 3F/(2π a²).
inline HertzContact hertz_sphere(double force_N, double R_star_m, double E_star_Pa) {
  HertzContact c;
  c.radius_m = std::cbrt(3.0 * force_N * R_star_m / (4.0 * E_star_Pa));
  c.approach_m = c.radius_m * c.radius_m / R_star_m;
  c.peak_pressure_Pa = 3.0 * force_N / (2.0 * kPi * c.radius_m * c.radius_m);
  return c;
}

// p(r) = p₀ sqrt(1 − r²/a²) inside the contact, 0 outside.
inline double hertz_sphere_pressure_Pa(const HertzContact& c, double r_m) {
  const double q = 1.0 - (r_m * r_m) / (c.radius_m * c.radius_m);
  return q > 0.0 ? c.peak_pressure_Pa * std::sqrt(q) : 0.0;
}

struct HertzLineContact {
  double half_width_m = kNaN;      // a
  double peak_pressure_Pa = kNaN;  // p₀
};

// Cylinders in plane strain, load F′ per unit length [K]: a² = 4 F′ R*/(π E*), p₀ = 2F′/(π a).
inline HertzLineContact hertz_cylinder(double force_per_length_N_m, double R_star_m, double E_star_Pa) {
  HertzLineContact c;
  c.half_width_m = std::sqrt(4.0 * force_per_length_N_m * R_star_m / (kPi * E_star_Pa));
  c.peak_pressure_Pa = 2.0 * force_per_length_N_m / (kPi * c.half_width_m);
  return c;
}

// ================================================================ Winkler foundation (§4.2)

// k_w = E_eff/h with the laterally confined modulus E_eff = E(1 − ν)/((1 + ν)(1 − 2ν)) [K];
// diverges as ν -> 0.5 (calibrate k_w instead for a nearly incompressible skin).
inline double winkler_stiffness_Pa_m(double E_Pa, double nu, double thickness_m) {
  return E_Pa * (1.0 - nu) / ((1.0 + nu) * (1.0 - 2.0 * nu)) / thickness_m;
}

// Closed forms for a sphere (paraboloid gap g = r²/2R) [D]: F = π k_w R δ², a = sqrt(2Rδ),
// p(r) = k_w (δ − r²/2R).
inline double winkler_sphere_force_N(double k_w_Pa_m, double R_m, double approach_m) {
  return kPi * k_w_Pa_m * R_m * approach_m * approach_m;
}
inline double winkler_sphere_approach_m(double k_w_Pa_m, double R_m, double force_N) {
  return std::sqrt(force_N / (kPi * k_w_Pa_m * R_m));
}
inline double winkler_sphere_radius_m(double R_m, double approach_m) { return std::sqrt(2.0 * R_m * approach_m); }
inline double winkler_sphere_pressure_Pa(double k_w_Pa_m, double R_m, double approach_m, double r_m) {
  return std::max(0.0, k_w_Pa_m * (approach_m - r_m * r_m / (2.0 * R_m)));
}
// Cylinder per unit length: F′ = (4/3) k_w sqrt(2R) δ^{3/2}.
inline double winkler_cylinder_force_per_length_N_m(double k_w_Pa_m, double R_m, double approach_m) {
  return 4.0 / 3.0 * k_w_Pa_m * std::sqrt(2.0 * R_m) * std::pow(approach_m, 1.5);
}

// ================================================================ skin kernels (§4.3) [D]

// 2-D (Flamant, line load): K₂(x) = (2/π) d³/(x² + d²)², 1/m; integrates to 1 over the line.
inline double flamant_kernel_1_m(double x_m, double depth_m) {
  const double q = x_m * x_m + depth_m * depth_m;
  return 2.0 / kPi * depth_m * depth_m * depth_m / (q * q);
}
// ∫_{−∞}^{x} K₂ = 1/2 + (atan(x/d) + x d/(x² + d²))/π.
inline double flamant_cumulative(double x_m, double depth_m) {
  return 0.5 + (std::atan(x_m / depth_m) + x_m * depth_m / (x_m * x_m + depth_m * depth_m)) / kPi;
}
// Fraction of a line load that the box [x_lo, x_hi] at depth d receives.
inline double flamant_box_fraction(double x_lo_m, double x_hi_m, double depth_m) {
  return flamant_cumulative(x_hi_m, depth_m) - flamant_cumulative(x_lo_m, depth_m);
}
// Transfer function of K₂ (verified numerically, SCIENCE §4.3): K̂(k) = (1 + kd) e^{−kd}.
inline double flamant_transfer(double wavenumber_1_m, double depth_m) {
  const double kd = std::abs(wavenumber_1_m) * depth_m;
  return (1.0 + kd) * std::exp(-kd);
}

// 3-D (Boussinesq, point load): K₃(r) = (3/2π) d³/(r² + d²)^{5/2}, 1/m²; integrates to 1.
inline double boussinesq_kernel_1_m2(double r_m, double depth_m) {
  const double q = r_m * r_m + depth_m * depth_m;
  return 1.5 / kPi * depth_m * depth_m * depth_m / (q * q * std::sqrt(q));
}
// Fraction of K₃'s mass within radius R: 1 − d³/(R² + d²)^{3/2}.
inline double boussinesq_fraction_within(double R_m, double depth_m) {
  const double q = R_m * R_m + depth_m * depth_m;
  return 1.0 - depth_m * depth_m * depth_m / (q * std::sqrt(q));
}

// Sparrow limits for two equal loads at depth d (SCIENCE §4.3): resolvable (a dip between them in
// the stress field) when the separation exceeds 2d/√5 (line loads) or 2d/√6 (point loads).
inline double two_line_load_resolution_m(double depth_m) { return 2.0 * depth_m / std::sqrt(5.0); }
inline double two_point_load_resolution_m(double depth_m) { return 2.0 * depth_m / std::sqrt(6.0); }

// ================================================================ small estimators

// Mean of `positions` weighted by max(0, value − T), T = threshold_fraction · max(values) (with
// T = 0, simply the positive values). NaN when no value is positive. @pre n >= 0, threshold < 1.
inline double thresholded_centroid(const double* values, const double* positions, int n,
                                   double threshold_fraction) {
  double peak = 0.0;
  for (int i = 0; i < n; ++i) peak = std::max(peak, values[i]);
  if (!(peak > 0.0)) return kNaN;
  const double floor = threshold_fraction * peak;
  double num = 0.0, den = 0.0;
  for (int i = 0; i < n; ++i) {
    const double w = values[i] - floor;
    if (w > 0.0) {
      num += w * positions[i];
      den += w;
    }
  }
  return den > 0.0 ? num / den : kNaN;
}

// Vertex offset (in samples, within [−0.5, 0.5]) of the parabola through (−1, a), (0, b), (1, c)
// with b the largest; 0 when the three are collinear or b is not a maximum.
inline double parabolic_peak_offset(double a, double b, double c) {
  const double den = a - 2.0 * b + c;
  if (!(den < 0.0)) return 0.0;
  return std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
}

// ================================================================ geometry helpers

// Gap along a ray from a signed distance `sdf(x, y, z)` (negative inside; |sdf| no larger than
// the true distance to the surface, as for a union of convex parts): returns t with
// sdf(p + t n) ≈ 0, the first surface met going along +n from a point outside (t > 0), or going
// back along −n from a point inside (t < 0). +inf when the ray goes beyond max_gap_m without
// meeting the surface. n must be a unit vector; the ray stays at height z. From a point outside,
// the march stops early once it has proven the gap larger than cutoff_m and returns that proof, a
// lower bound of the gap above cutoff_m (the Winkler search needs exact gaps only up to its
// current compression level).
// Method: the first step is a sphere-tracing step (by sdf, which cannot cross the surface); then
// secant steps on the last two samples, each limited to 16 sphere-tracing steps, or a plain
// sphere-tracing step when the two samples do not approach the surface. A step that crosses the
// surface brackets the root, which regula falsi (Illinois) then refines. Where the ray meets the
// surface within 60° of its normal (|slope| > 0.5) and the last sample is within 0.5 µm, the
// secant estimate is returned without a further evaluation (its error is second order, ~1e-11 m
// on the ball; at most 1 µm if the surface changed part between the samples). Pad rays near a
// contact take 2 evaluations; plain sphere tracing took 3–4, and stalls on rays grazing a wall.
// A ray from outside that has not converged after max_iterations (creeping along a wall it
// passes) is counted as a miss (+inf).
// ray_gap_from_m: the same, given f0 = sdf(px, py, pz) already evaluated (the same value, bit for
// bit, as ray_gap_m computes).
template <class Sdf>
inline double ray_gap_from_m(Sdf&& sdf, double px, double py, double pz, double nx, double ny, double f0,
                             double max_gap_m, double cutoff_m = kInf, double tol_m = 1e-9,
                             int max_iterations = 32) {
  double t0 = 0.0;
  if (std::abs(f0) < tol_m) return 0.0;
  if (!std::isfinite(f0)) return kInf;
  // outside, the empty ball of radius f0 proves gap >= f0 (inside, f0 < 0 bounds it from above)
  if (f0 > 0.0 && f0 > cutoff_m) return f0 > max_gap_m ? kInf : f0;
  const double side = f0 > 0.0 ? 1.0 : -1.0;
  double t1 = f0;
  for (int i = 1; i < max_iterations; ++i) {
    if (t1 > max_gap_m) return kInf;
    const double f1 = sdf(px + t1 * nx, py + t1 * ny, pz);
    if (std::abs(f1) < tol_m) return t1;
    if (!std::isfinite(f1)) return kInf;
    if (side > 0.0 && f1 > 0.0 && t1 + f1 > cutoff_m) return t1 + f1 > max_gap_m ? kInf : t1 + f1;
    if (f1 * side < 0.0) {
      // crossed: the root lies between t0 (f0, on the start side) and t1 (f1, across)
      double ta = t0, fa = f0, tb = t1, fb = f1;
      int stale = 0;
      for (int k = i + 1; k < max_iterations; ++k) {
        const double t = tb - fb * (tb - ta) / (fb - fa);
        const double f = sdf(px + t * nx, py + t * ny, pz);
        if (std::abs(f) < tol_m) return t;
        if (f * side > 0.0) {  // still on the start side: replaces a
          ta = t;
          fa = f;
          if (++stale >= 2) fb *= 0.5;  // Illinois: stop the far end from sticking
        } else {
          tb = t;
          fb = f;
          stale = 0;
        }
      }
      return ta - fa * (tb - ta) / (fb - fa);
    }
    // df/dt < 0 where the ray meets the surface, from either side (f > 0 before it, f < 0 after)
    const double slope = (f1 - f0) / (t1 - t0);
    double next = t1 + f1;  // sphere-tracing step
    if (slope < -1e-3) {
      const double secant = t1 - f1 / slope;
      if (std::abs(f1) < 5e-7 && std::abs(slope) > 0.5) return secant;
      const double limit = t1 + 16.0 * f1;
      next = side > 0.0 ? std::min(secant, limit) : std::max(secant, limit);
    }
    t0 = t1;
    f0 = f1;
    t1 = next;
  }
  // not converged (a ray creeping along a wall): from outside, counted as a miss; from inside,
  // the last point, which lies between the start and the exit
  return side > 0.0 ? kInf : t1;
}

template <class Sdf>
inline double ray_gap_m(Sdf&& sdf, double px, double py, double pz, double nx, double ny,
                        double max_gap_m, double cutoff_m = kInf, double tol_m = 1e-9,
                        int max_iterations = 32) {
  return ray_gap_from_m(sdf, px, py, pz, nx, ny, sdf(px, py, pz), max_gap_m, cutoff_m, tol_m, max_iterations);
}

// Planar rigid transform helper: (x, y, theta) of frame B in frame A.
struct Pose2d {
  double x_m = 0.0;
  double y_m = 0.0;
  double theta_rad = 0.0;
};

// X_OT = X_WO⁻¹ · X_WT.
inline Pose2d relative_pose(const Pose2d& X_WO, const Pose2d& X_WT) {
  const double c = std::cos(X_WO.theta_rad), s = std::sin(X_WO.theta_rad);
  const double dx = X_WT.x_m - X_WO.x_m, dy = X_WT.y_m - X_WO.y_m;
  return {c * dx + s * dy, -s * dx + c * dy, X_WT.theta_rad - X_WO.theta_rad};
}

// Rays from the pad surface along its outward normal, one per sub-grid column, in the object
// frame O. The pad is the tip frame T's surface (plugin_abi.h): origin at the pad centre, x_T the
// outward normal, u along y_T, v along z.
//  - flat pad: the plane x_T = 0; the point at (u, v) is (0, u, v) in T, normal x_T;
//  - round pad: the cylinder of radius R with axis z through (−R, 0) in T (the tip arc extruded
//    along z); u is the arc length from the pad centre, the point at angle φ = u/R is
//    (−R + R cos φ, R sin φ, v) and the normal is (cos φ, sin φ, 0).
// Columns beyond the pad's half width (for a round pad: arc length R·asin(half_width/R)) or rows
// beyond the half depth are off the pad. Sized once; set_pose() only stores the pose, and a
// column's ray is computed (a few flops) the first time one of its gaps is asked for.
class PadRays {
 public:
  PadRays() = default;
  // Allocates for a sub-grid with these column u and row v coordinates (copied).
  PadRays(const std::vector<double>& grid_u_m, const std::vector<double>& grid_v_m)
      : u_(grid_u_m), v_(grid_v_m), tx_(u_.size()), ty_(u_.size()), tnx_(u_.size()),
        tny_(u_.size()), px_(u_.size()), py_(u_.size()), nx_(u_.size()), ny_(u_.size()),
        column_epoch_(u_.size(), 0u), on_pad_(u_.size()) {}

  // Pad shape. Recomputes the per-column points in T only when the shape changed.
  void set_shape(bool round, double radius_m, double half_width_m, double half_depth_m) {
    if (round == round_ && radius_m == radius_m_ && half_width_m == half_width_m_ &&
        half_depth_m == half_depth_m_ && shaped_)
      return;
    round_ = round;
    radius_m_ = radius_m;
    half_width_m_ = half_width_m;
    half_depth_m_ = half_depth_m;
    shaped_ = true;
    std::fill(column_epoch_.begin(), column_epoch_.end(), 0u);  // the rays depend on the shape
    const double u_max = round ? radius_m * std::asin(std::min(1.0, half_width_m / radius_m)) : half_width_m;
    for (size_t i = 0; i < u_.size(); ++i) {
      on_pad_[i] = std::abs(u_[i]) <= u_max ? 1 : 0;
      if (round) {
        const double phi = u_[i] / radius_m;
        tnx_[i] = std::cos(phi);
        tny_[i] = std::sin(phi);
        tx_[i] = -radius_m + radius_m * tnx_[i];
        ty_[i] = radius_m * tny_[i];
      } else {
        tnx_[i] = 1.0;
        tny_[i] = 0.0;
        tx_[i] = 0.0;
        ty_[i] = u_[i];
      }
    }
  }

  // Pose of the tip frame in the object frame, X_OT. A column's ray is computed when a gap of it
  // is first asked for (a contact touches a few of the columns).
  void set_pose(const Pose2d& X_OT) { set_pose(X_OT, std::cos(X_OT.theta_rad), std::sin(X_OT.theta_rad)); }
  // The same with cos and sin of X_OT.theta_rad given (a caller that has them from its own
  // rotations saves the trigonometry).
  void set_pose(const Pose2d& X_OT, double cos_theta, double sin_theta) {
    pose_ = X_OT;
    cos_ = cos_theta;
    sin_ = sin_theta;
    if (++epoch_ == 0) {  // (wrapped: forget every column)
      std::fill(column_epoch_.begin(), column_epoch_.end(), 0u);
      epoch_ = 1;
    }
  }

  // The gap at sub-grid cell (iu, iv) by ray_gap_m on `sdf`; +inf off the pad or on a miss
  // (beyond max_gap_m); above cutoff_m possibly only a lower bound (see ray_gap_m).
  template <class Sdf>
  double gap_m(Sdf&& sdf, int iu, int iv, double max_gap_m, double cutoff_m = kInf) const {
    const size_t i = static_cast<size_t>(iu);
    const double v = v_[static_cast<size_t>(iv)];
    if (!on_pad_cell(i, v)) return kInf;
    return ray_gap_m(sdf, px_[i], py_[i], v, nx_[i], ny_[i], max_gap_m, cutoff_m);
  }

  // The gap at sub-grid cell (iu, iv) from an exact ray query, ray_gap(px, py, pz, nx, ny) with
  // the cell's pad point and outward normal in O (haptex_shape_query::ray_gap_m); +inf off the pad.
  template <class RayGap>
  double gap_by_query_m(RayGap&& ray_gap, int iu, int iv) const {
    const size_t i = static_cast<size_t>(iu);
    const double v = v_[static_cast<size_t>(iv)];
    if (!on_pad_cell(i, v)) return kInf;
    return ray_gap(px_[i], py_[i], v, nx_[i], ny_[i]);
  }

  // The signed distance sdf(p) at the pad point of cell (iu, iv), +inf off the pad: the first
  // evaluation gap_m makes, which gap_from_m then continues from.
  template <class Sdf>
  double surface_distance_m(Sdf&& sdf, int iu, int iv) const {
    const size_t i = static_cast<size_t>(iu);
    const double v = v_[static_cast<size_t>(iv)];
    if (!on_pad_cell(i, v)) return kInf;
    return sdf(px_[i], py_[i], v);
  }
  // gap_m(sdf, iu, iv, ...), given f0 = surface_distance_m(sdf, iu, iv) (the same value, bit for
  // bit, one evaluation fewer). @pre the cell is on the pad.
  template <class Sdf>
  double gap_from_m(Sdf&& sdf, int iu, int iv, double f0, double max_gap_m, double cutoff_m = kInf) const {
    const size_t i = static_cast<size_t>(iu);
    ray(i);
    return ray_gap_from_m(sdf, px_[i], py_[i], v_[static_cast<size_t>(iv)], nx_[i], ny_[i], f0, max_gap_m, cutoff_m);
  }

  // Coordinates in A of a point given in T (x_T, y_T): u (flat: y_T; round: arc length of its
  // projection on the arc, R·atan2(y_T, x_T + R)).
  double u_of_point_T(double x_T, double y_T) const {
    return round_ ? radius_m_ * std::atan2(y_T, x_T + radius_m_) : y_T;
  }

 private:
  // Whether column i at height v lies on the pad; if so its ray is made current (ray(i)).
  bool on_pad_cell(size_t i, double v) const {
    if (!on_pad_[i] || std::abs(v) > half_depth_m_) return false;
    ray(i);
    return true;
  }

  // Column i's ray point and normal in O for the current pose (computed once per pose).
  void ray(size_t i) const {
    if (column_epoch_[i] == epoch_) return;
    const double c = cos_, s = sin_;
    px_[i] = pose_.x_m + c * tx_[i] - s * ty_[i];
    py_[i] = pose_.y_m + s * tx_[i] + c * ty_[i];
    nx_[i] = c * tnx_[i] - s * tny_[i];
    ny_[i] = s * tnx_[i] + c * tny_[i];
    column_epoch_[i] = epoch_;
  }

  std::vector<double> u_, v_;
  std::vector<double> tx_, ty_, tnx_, tny_;  // per column, in T
  // per column, in O, for the pose of epoch column_epoch_[i] (filled on demand by gap_m)
  mutable std::vector<double> px_, py_, nx_, ny_;
  mutable std::vector<uint32_t> column_epoch_;
  Pose2d pose_{};
  double cos_ = 1.0, sin_ = 0.0;
  uint32_t epoch_ = 1;  // 0 marks a column never computed
  std::vector<uint8_t> on_pad_;
  bool round_ = false;
  bool shaped_ = false;
  double radius_m_ = 0.0;
  double half_width_m_ = 0.0;
  double half_depth_m_ = kInf;
};

// ================================================================ the array model

struct ArrayConfig {
  int rows = 8;                        // elements along v; rows·cols in [1, 4096]
  int cols = 8;                        // elements along u
  double pitch_m = 0.002;              // element spacing; > 0 (SCIENCE: 2 mm assumed [A])
  double element_fill = 1.0;           // w_e / pitch, (0, 1]; 1 = box elements of full pitch
  double skin_depth_m = 0.001;         // sensing depth d below the surface; > 0
  // Winkler stiffness k_w = E_eff/h. Default [A]: h = 1 mm (the skin depth) and E_eff = 1.5 MPa,
  // chosen so that a 23 mm ball on a flat pad under 0.3 N gets the Hertz contact radius of the
  // SCIENCE §4.2 table for a 1 MPa skin (Winkler a = (4RF/(π k_w))^{1/4} = 1.56 mm vs Hertz 1.57 mm).
  double winkler_stiffness_Pa_m = 1.5e9;
  int subsamples = 3;                  // sub-grid cells per element per axis, [1, 64]
  double kernel_radius_m = 0.0;        // truncation radius of K₃; 0 = 4 · skin_depth_m
  double gain = 1.0;                   // output / sub-surface stress; > 0
  double noise_Pa = 0.0;               // σ_n of the additive Gaussian noise (after gain); >= 0
  double saturation_Pa = 1e5;          // output range ±saturation_Pa; > 0
  int bits = 12;                       // quantisation over [−sat, sat): LSB = sat / 2^(bits−1); [1, 30]
  double threshold_fraction = 0.05;    // centroid threshold, fraction of the peak element; [0, 1)
};

// Describes the first violated constraint, "ArrayConfig::field = value; violated constraint ...",
// or returns an empty string when the configuration is valid.
inline std::string validate(const ArrayConfig& c) {
  std::ostringstream m;
  auto fail = [&](const char* field, double value, const char* constraint) {
    m << "ArrayConfig::" << field << " = " << value << "; violated constraint " << constraint;
    return m.str();
  };
  if (!(c.rows >= 1)) return fail("rows", c.rows, "rows >= 1");
  if (!(c.cols >= 1)) return fail("cols", c.cols, "cols >= 1");
  if (!(static_cast<long>(c.rows) * c.cols <= 4096)) return fail("rows", c.rows, "rows * cols <= 4096");
  if (!(c.pitch_m > 0.0) || !std::isfinite(c.pitch_m)) return fail("pitch_m", c.pitch_m, "pitch_m > 0");
  if (!(c.element_fill > 0.0 && c.element_fill <= 1.0))
    return fail("element_fill", c.element_fill, "0 < element_fill <= 1");
  if (!(c.skin_depth_m > 0.0) || !std::isfinite(c.skin_depth_m))
    return fail("skin_depth_m", c.skin_depth_m, "skin_depth_m > 0");
  if (!(c.winkler_stiffness_Pa_m > 0.0) || !std::isfinite(c.winkler_stiffness_Pa_m))
    return fail("winkler_stiffness_Pa_m", c.winkler_stiffness_Pa_m, "winkler_stiffness_Pa_m > 0");
  if (!(c.subsamples >= 1 && c.subsamples <= 64)) return fail("subsamples", c.subsamples, "1 <= subsamples <= 64");
  if (!(c.kernel_radius_m >= 0.0) || !std::isfinite(c.kernel_radius_m))
    return fail("kernel_radius_m", c.kernel_radius_m, "kernel_radius_m >= 0");
  if (!(c.gain > 0.0) || !std::isfinite(c.gain)) return fail("gain", c.gain, "gain > 0");
  if (!(c.noise_Pa >= 0.0) || !std::isfinite(c.noise_Pa)) return fail("noise_Pa", c.noise_Pa, "noise_Pa >= 0");
  if (!(c.saturation_Pa > 0.0) || !std::isfinite(c.saturation_Pa))
    return fail("saturation_Pa", c.saturation_Pa, "saturation_Pa > 0");
  if (!(c.bits >= 1 && c.bits <= 30)) return fail("bits", c.bits, "1 <= bits <= 30");
  if (!(c.threshold_fraction >= 0.0 && c.threshold_fraction < 1.0))
    return fail("threshold_fraction", c.threshold_fraction, "0 <= threshold_fraction < 1");
  return {};
}

// Sub-grid cell (column iu along u, row iv along v).
struct GridPoint {
  int iu = 0;
  int iv = 0;
};

struct ContactSolution {
  enum class Status { no_load, ok, no_surface };
  Status status = Status::no_load;  // no_load: F_n <= 0; no_surface: no finite gap near the seeds
  double approach_m = kNaN;         // δ, in the gap's own datum
  double min_gap_m = kNaN;          // smallest gap found
  double indentation_m = kNaN;      // δ − min gap: the deepest Winkler compression
  double force_N = 0.0;             // Σ p·h² (= F_n when ok)
  int loaded_cells = 0;             // sub-grid cells with p > 0
  int evaluated_cells = 0;          // gap evaluations made (a cell re-evaluated counts twice)
  int newton_iterations = 0;
};

struct Centroid {
  double u_m = kNaN;
  double v_m = kNaN;
};

struct ImageShape {
  double peak_Pa = kNaN;        // largest element
  double peak_fraction = kNaN;  // peak / Σ elements (signed, so noise averages out): 1 for a single
                                // loaded element, 1/N for a uniform image
  double spread_u_m = kNaN;     // RMS width along u, same weights as the centroid
  double spread_v_m = kNaN;
};

class ArrayModel {
 public:
  // @throws std::invalid_argument with validate()'s message for an invalid configuration.
  explicit ArrayModel(const ArrayConfig& config) : c_(config) {
    const std::string problem = validate(config);
    if (!problem.empty()) throw std::invalid_argument(problem);
    n_ = c_.subsamples;
    h_ = c_.pitch_m / n_;
    kernel_radius_ = c_.kernel_radius_m > 0.0 ? c_.kernel_radius_m : 4.0 * c_.skin_depth_m;
    kk_ = static_cast<int>(std::floor(kernel_radius_ / h_ + 1e-9));
    margin_ = kk_;
    gcols_ = c_.cols * n_ + 2 * margin_;
    grows_ = c_.rows * n_ + 2 * margin_;
    lsb_ = c_.saturation_Pa / std::ldexp(1.0, c_.bits - 1);
    build_kernel();
    build_element_table();
    // padded accumulator of render(): margin cells belong to elements up to ceil(margin / n)
    // outside the array, and each reaches ke elements further
    pad_ = (margin_ + n_ - 1) / n_ + ke_;
    // (+1 column: the table rows are padded to an even width, see build_element_table)
    work_.assign(static_cast<size_t>(c_.rows + 2 * pad_) * static_cast<size_t>(c_.cols + 2 * pad_ + 1), 0.0);
    noise_.assign(static_cast<size_t>(elements()), 0.0);
    const size_t cells = static_cast<size_t>(gcols_) * static_cast<size_t>(grows_);
    gap_.assign(cells, kInf);
    state_.assign(cells, 0);
    visited_.resize(cells);
    queue_.resize(cells + kMaxSeeds);
    candidates_.resize(cells);
    loaded_.resize(cells);
    grid_u_.resize(static_cast<size_t>(gcols_));
    grid_v_.resize(static_cast<size_t>(grows_));
    coarse_u_.resize(static_cast<size_t>(gcols_));
    phase_u_.resize(static_cast<size_t>(gcols_));
    coarse_v_.resize(static_cast<size_t>(grows_));
    phase_v_.resize(static_cast<size_t>(grows_));
    for (int i = 0; i < gcols_; ++i) {
      grid_u_[static_cast<size_t>(i)] = (i - margin_ + 0.5) * h_ - 0.5 * c_.cols * c_.pitch_m;
      split(i, coarse_u_[static_cast<size_t>(i)], phase_u_[static_cast<size_t>(i)]);
    }
    for (int i = 0; i < grows_; ++i) {
      grid_v_[static_cast<size_t>(i)] = (i - margin_ + 0.5) * h_ - 0.5 * c_.rows * c_.pitch_m;
      split(i, coarse_v_[static_cast<size_t>(i)], phase_v_[static_cast<size_t>(i)]);
    }
    element_u_.resize(static_cast<size_t>(c_.cols));
    element_v_.resize(static_cast<size_t>(c_.rows));
    for (int j = 0; j < c_.cols; ++j) element_u_[static_cast<size_t>(j)] = (j - 0.5 * (c_.cols - 1)) * c_.pitch_m;
    for (int j = 0; j < c_.rows; ++j) element_v_[static_cast<size_t>(j)] = (j - 0.5 * (c_.rows - 1)) * c_.pitch_m;
  }

  const ArrayConfig& config() const { return c_; }
  int rows() const { return c_.rows; }
  int cols() const { return c_.cols; }
  int elements() const { return c_.rows * c_.cols; }
  double element_u_m(int col) const { return element_u_[static_cast<size_t>(col)]; }
  double element_v_m(int row) const { return element_v_[static_cast<size_t>(row)]; }
  double element_area_m2() const { return c_.pitch_m * c_.pitch_m; }  // tributary area per element
  double lsb_Pa() const { return lsb_; }

  // ---- sub-grid
  int grid_cols() const { return gcols_; }
  int grid_rows() const { return grows_; }
  double grid_spacing_m() const { return h_; }
  int margin_cells() const { return margin_; }
  double grid_u_m(int iu) const { return grid_u_[static_cast<size_t>(iu)]; }
  double grid_v_m(int iv) const { return grid_v_[static_cast<size_t>(iv)]; }
  const std::vector<double>& grid_u() const { return grid_u_; }
  const std::vector<double>& grid_v() const { return grid_v_; }
  // Nearest sub-grid cell to (u, v), clamped to the grid.
  GridPoint nearest_cell(double u_m, double v_m) const {
    auto index = [&](double x, double x0, int count) {
      const double i = std::floor((x - x0) / h_);
      return static_cast<int>(std::clamp(i, 0.0, static_cast<double>(count - 1)));
    };
    return {index(u_m, grid_u_[0] - 0.5 * h_, gcols_), index(v_m, grid_v_[0] - 0.5 * h_, grows_)};
  }

  // ---- kernel
  double kernel_radius_m() const { return kernel_radius_; }
  int kernel_radius_cells() const { return kk_; }
  // Σ over the kept cells of the cell-averaged continuous K₃ times h², before the scaling to 1.
  double kernel_mass_before_normalisation() const { return kernel_raw_mass_; }
  // Discrete kernel value (1/m²) at a cell offset; 0 beyond the truncation. Σ value·h² = 1.
  double kernel_1_m2(int du, int dv) const {
    if (std::abs(du) > kk_ || std::abs(dv) > kk_) return 0.0;
    return kernel_[static_cast<size_t>((dv + kk_) * (2 * kk_ + 1) + (du + kk_))];
  }

  // ---- step 1 + 2: contact pressure

  // Solves the Winkler contact for normal force F_n (N). `gap` gives the gap (m) at a sub-grid
  // cell, +inf where there is no surface, as gap(iu, iv) or gap(iu, iv, cutoff_m). With a cutoff,
  // it must return the exact gap when that is <= cutoff_m, and otherwise any lower bound of the
  // gap above cutoff_m (so that a ray need not be traced to its end: ray_gap_m's cutoff). Each
  // cell is evaluated once, or again when the search later needs its exact value. Seeds are cells
  // at or near the contact (out-of-grid seeds are clamped; seeds beyond the first kMaxSeeds are
  // ignored). The first threshold of the search comes from the last solve's indentation (a
  // contact changes little from one tick to the next); that saves gap evaluations and changes
  // the solution only by round-off (the Newton iteration starts elsewhere). Allocation free.
  template <class GapFn>
  ContactSolution solve(GapFn&& gap, double normal_force_N, const GridPoint* seeds, int num_seeds) {
    clear();
    ContactSolution s;
    const double warm_indentation_m = warm_indentation_m_;
    warm_indentation_m_ = kNaN;  // set again below by a solve that finds the contact
    if (!(normal_force_N > 0.0) || num_seeds <= 0) return s;
    num_seeds = std::min(num_seeds, kMaxSeeds);
    // descend from every seed to a local minimum of the gap (8-neighbours, exact gaps)
    double g_min = kInf;
    int nq = 0;
    for (int k = 0; k < num_seeds; ++k) {
      int iu = std::clamp(seeds[k].iu, 0, gcols_ - 1);
      int iv = std::clamp(seeds[k].iv, 0, grows_ - 1);
      double g = eval(gap, iu, iv, kInf);
      for (int steps = 0; steps < gcols_ + grows_; ++steps) {
        int bu = iu, bv = iv;
        double bg = g;
        for (int dv = -1; dv <= 1; ++dv) {
          for (int du = -1; du <= 1; ++du) {
            const int u2 = iu + du, v2 = iv + dv;
            if ((du == 0 && dv == 0) || u2 < 0 || v2 < 0 || u2 >= gcols_ || v2 >= grows_) continue;
            const double g2 = eval(gap, u2, v2, kInf);
            if (g2 < bg) {
              bg = g2;
              bu = u2;
              bv = v2;
            }
          }
        }
        if (bu == iu && bv == iv) break;
        iu = bu;
        iv = bv;
        g = bg;
      }
      if (std::isfinite(g)) {
        queue_[static_cast<size_t>(nq++)] = index(iu, iv);
        g_min = std::min(g_min, g);
      }
    }
    if (!std::isfinite(g_min)) {
      s.status = ContactSolution::Status::no_surface;
      s.evaluated_cells = num_evaluations_;
      return s;
    }
    // flood fill over {g <= tau}, growing tau until the candidates can carry F_n
    const double unit = c_.winkler_stiffness_Pa_m * h_ * h_;  // N per metre of compression per cell
    const double target = normal_force_N / unit;              // Σ max(0, δ − g) needed (m)
    // first threshold: a little above the last solve's indentation, scaled as a Hertzian contact's
    // (δ ∝ √F), which the search then need not grow on a contact that changes slowly; else the
    // indentation of a sphere of kReferenceRadius_m, with margin. Only the work depends on it.
    const double first_excess_m =
        std::isfinite(warm_indentation_m)
            ? kWarmMargin * warm_indentation_m * std::sqrt(normal_force_N / warm_force_N_)
            : 1.25 * std::sqrt(normal_force_N / (kPi * c_.winkler_stiffness_Pa_m * kReferenceRadius_m));
    double tau = g_min + first_excess_m;
    num_candidates_ = 0;
    int head = 0, tail = 0;
    auto admit = [&](int idx) {
      state_[static_cast<size_t>(idx)] = kCandidate;
      candidates_[static_cast<size_t>(num_candidates_++)] = idx;
      queue_[static_cast<size_t>(tail++)] = idx;
    };
    for (int k = 0; k < nq; ++k) {  // the local minima (exact), each at most once
      const int idx = queue_[static_cast<size_t>(k)];
      queue_[static_cast<size_t>(k)] = -1;
      if (state_[static_cast<size_t>(idx)] != kCandidate && gap_[static_cast<size_t>(idx)] <= tau) {
        state_[static_cast<size_t>(idx)] = kCandidate;
        candidates_[static_cast<size_t>(num_candidates_++)] = idx;
        queue_[static_cast<size_t>(k)] = idx;
      }
    }
    tail = nq;
    for (;;) {
      // breadth-first expansion of the candidates pushed so far
      while (head < tail) {
        const int idx = queue_[static_cast<size_t>(head++)];
        if (idx < 0) continue;
        const int iu = idx % gcols_, iv = idx / gcols_;
        auto visit = [&](int u2, int v2) {
          const int j = index(u2, v2);
          if (state_[static_cast<size_t>(j)] == kCandidate) return;
          const double g = eval(gap, u2, v2, tau);
          if (g <= tau) {
            admit(j);
            g_min = std::min(g_min, g);
          }
        };
        if (iu > 0) visit(iu - 1, iv);
        if (iu + 1 < gcols_) visit(iu + 1, iv);
        if (iv > 0) visit(iu, iv - 1);
        if (iv + 1 < grows_) visit(iu, iv + 1);
      }
      const double supported = compression_sum(tau, nullptr);
      if (supported >= target) break;
      // grow tau and re-admit the visited cells now below it; if none is, admit the nearest one
      const double factor = std::clamp(1.2 * std::sqrt(target / std::max(supported, 1e-300)), 1.3, 4.0);
      tau = g_min + (tau - g_min) * factor;
      double nearest_out = kInf;
      for (int k = 0; k < num_visited_; ++k) {
        const int idx = visited_[static_cast<size_t>(k)];
        if (state_[static_cast<size_t>(idx)] != kCandidate)
          nearest_out = std::min(nearest_out, gap_[static_cast<size_t>(idx)]);
      }
      if (!std::isfinite(nearest_out)) {
        // every reachable cell is a candidate: from here on the force grows linearly
        tau += (target - compression_sum(tau, nullptr)) / num_candidates_;
        break;
      }
      tau = std::max(tau, nearest_out);
      for (int k = 0; k < num_visited_; ++k) {
        const int idx = visited_[static_cast<size_t>(k)];
        const uint8_t st = state_[static_cast<size_t>(idx)];
        if (st == kCandidate || gap_[static_cast<size_t>(idx)] > tau) continue;
        // a bound below tau is made exact first; it may then lie above tau
        const double g = st == kBound ? eval(gap, idx % gcols_, idx / gcols_, tau) : gap_[static_cast<size_t>(idx)];
        if (g <= tau) admit(idx);
      }
    }
    // Newton from above on the convex, piecewise-linear Σ max(0, δ − g) = target
    double delta = tau;
    int it = 0;
    for (; it < 200; ++it) {
      int count = 0;
      const double sum = compression_sum(delta, &count);
      const double excess = sum - target;
      if (excess <= 1e-13 * target || count == 0) break;
      delta -= excess / count;
    }
    finish(s, delta, g_min, it);
    warm_indentation_m_ = s.indentation_m > 0.0 ? s.indentation_m : kNaN;
    warm_force_N_ = normal_force_N;
    return s;
  }

  // The same over every sub-grid cell (no seeds, no search): the reference for tests.
  template <class GapFn>
  ContactSolution solve_everywhere(GapFn&& gap, double normal_force_N) {
    clear();
    ContactSolution s;
    if (!(normal_force_N > 0.0)) return s;
    double g_min = kInf, sum = 0.0;
    num_candidates_ = 0;
    for (int iv = 0; iv < grows_; ++iv) {
      for (int iu = 0; iu < gcols_; ++iu) {
        const double g = eval(gap, iu, iv, kInf);
        if (std::isfinite(g)) {
          state_[static_cast<size_t>(index(iu, iv))] = kCandidate;
          candidates_[static_cast<size_t>(num_candidates_++)] = index(iu, iv);
          g_min = std::min(g_min, g);
          sum += g;
        }
      }
    }
    if (num_candidates_ == 0) {
      s.status = ContactSolution::Status::no_surface;
      s.evaluated_cells = num_evaluations_;
      return s;
    }
    const double target = normal_force_N / (c_.winkler_stiffness_Pa_m * h_ * h_);
    // start above the root: Σ max(0, δ − g) >= Σ (δ − g) = target at this δ
    double delta = (target + sum) / num_candidates_;
    int it = 0;
    for (; it < 200; ++it) {
      int count = 0;
      const double excess = compression_sum(delta, &count) - target;
      if (excess <= 1e-13 * target || count == 0) break;
      delta -= excess / count;
    }
    finish(s, delta, g_min, it);
    return s;
  }

  // Removes every load (the next render gives a zero image).
  void clear() {
    for (int k = 0; k < num_visited_; ++k) {
      const size_t idx = static_cast<size_t>(visited_[static_cast<size_t>(k)]);
      state_[idx] = kUnvisited;
      gap_[idx] = kInf;
    }
    num_visited_ = 0;
    num_evaluations_ = 0;
    num_candidates_ = 0;
    num_loaded_ = 0;
  }

  // Adds a concentrated load: force_N spread uniformly over one sub-grid cell (tests, two-load
  // resolution). Cells are not merged: adding twice to one cell lists it twice.
  void add_cell_load(int iu, int iv, double force_N) {
    if (num_loaded_ >= static_cast<int>(loaded_.size())) return;
    loaded_[static_cast<size_t>(num_loaded_++)] = {index(iu, iv), force_N / (h_ * h_)};
  }

  // Loaded cells of the last solve (or of add_cell_load): cell and surface pressure (Pa).
  int num_loaded_cells() const { return num_loaded_; }
  GridPoint loaded_cell(int k) const {
    const int idx = loaded_[static_cast<size_t>(k)].index;
    return {idx % gcols_, idx / gcols_};
  }
  double loaded_pressure_Pa(int k) const { return loaded_[static_cast<size_t>(k)].pressure_Pa; }

  // ---- step 3: sub-surface stress (diagnostic; O(loaded cells))
  // σ_z at depth d under the centre of sub-grid cell (iu, iv): Σ p_j h² K(cell − j).
  double stress_at_Pa(int iu, int iv) const {
    double sigma = 0.0;
    for (int k = 0; k < num_loaded_; ++k) {
      const int idx = loaded_[static_cast<size_t>(k)].index;
      sigma += loaded_[static_cast<size_t>(k)].pressure_Pa * kernel_1_m2(iu - idx % gcols_, iv - idx / gcols_);
    }
    return sigma * h_ * h_;
  }

  // ---- step 4: noise-free image (Pa at the sensing depth, mean over each element's box)
  // image must hold rows·cols values. Returns the image's largest value, or 0 if none is above 0.
  double render(double* image_Pa) const {
    // accumulate into an image padded on every side by the reach of the margin's cells (no
    // clipping in the inner loops), then copy its interior out
    const int span = 2 * ke_ + 1;
    const int wcols = c_.cols + 2 * pad_ + 1;
    double* work = work_.data();
    std::memset(work, 0, sizeof(double) * work_.size());  // (all-zero bytes are +0.0)
    const size_t phase_stride = static_cast<size_t>(span) * static_cast<size_t>(row_width_);
    for (int k = 0; k < num_loaded_; ++k) {
      const int idx = loaded_[static_cast<size_t>(k)].index;
      const int iu = idx % gcols_, iv = idx / gcols_;
      const double f = loaded_[static_cast<size_t>(k)].pressure_Pa * h_ * h_;
      const double* t = &table_[phase_stride * static_cast<size_t>(phase_v_[static_cast<size_t>(iv)] * n_ +
                                                                 phase_u_[static_cast<size_t>(iu)])];
      // element (m + d) of table offset d + ke sits at work index m + d + pad
      double* out = work + (coarse_v_[static_cast<size_t>(iv)] - ke_ + pad_) * wcols +
                    (coarse_u_[static_cast<size_t>(iu)] - ke_ + pad_);
      switch (span) {  // fixed spans, rows padded to even widths: the loops unroll and vectorise
        case 3: accumulate<3, 4>(out, t, f, wcols); break;
        case 5: accumulate<5, 6>(out, t, f, wcols); break;
        case 7: accumulate<7, 8>(out, t, f, wcols); break;
        case 9: accumulate<9, 10>(out, t, f, wcols); break;
        default:
          for (int r = 0; r < span; ++r, out += wcols, t += row_width_)
            for (int c = 0; c < span; ++c) out[c] += f * t[c];
      }
    }
    double peak_Pa = 0.0;
    for (int r = 0; r < c_.rows; ++r) {
      for (int c = 0; c < c_.cols; ++c) {
        const double p = work[(r + pad_) * wcols + (c + pad_)];
        image_Pa[r * c_.cols + c] = p;
        peak_Pa = std::max(peak_Pa, p);
      }
    }
    return peak_Pa;
  }

  // ---- step 5: measurement. `normal()` returns a standard normal draw; it is called once per
  // element when noise_Pa > 0 and never otherwise.
  template <class NormalFn>
  void measure(const double* true_Pa, double* measured_Pa, NormalFn&& normal) const {
    measure_batch(true_Pa, measured_Pa, [&normal](double* z, int n) {
      for (int i = 0; i < n; ++i) z[i] = normal();
    });
  }
  // The same with the draws taken in one batch: fill(z, n) writes n standard normal draws (the
  // host's haptex_rng::normal_fill). Called once, when noise_Pa > 0.
  template <class FillFn>
  void measure_batch(const double* true_Pa, double* measured_Pa, FillFn&& fill) const {
    const int ne = elements();
    const double top = c_.saturation_Pa - lsb_;  // largest code of the bipolar converter
    // the draws first, in element order (the same stream as one draw per element in the loop);
    // the arithmetic below then has no call in it
    double* z = noise_.data();
    if (c_.noise_Pa > 0.0) fill(z, ne);
    for (int i = 0; i < ne; ++i) {
      double x = c_.gain * true_Pa[i];
      if (c_.noise_Pa > 0.0) x += c_.noise_Pa * z[i];
      x = std::clamp(x, -c_.saturation_Pa, top);
      // round to the nearest code (ties to even) without a libm call: adding and subtracting
      // 1.5·2^52 leaves the integer part in the default rounding mode; |x / lsb| <= 2^29 here
      constexpr double kRound = 6755399441055744.0;
      measured_Pa[i] = lsb_ * ((x / lsb_ + kRound) - kRound);
    }
  }

  // ---- step 6: estimates
  // Smallest peak an image must exceed to be called a contact: with noise, 5 σ_n or one LSB,
  // whichever is larger; without noise, 0 (a noise-free or a noise-free quantised image).
  double detection_floor_Pa() const { return c_.noise_Pa > 0.0 ? std::max(5.0 * c_.noise_Pa, lsb_) : 0.0; }

  // Thresholded centroid in A (weights p − T above T = threshold_fraction · peak); NaN when the
  // peak is at or below detection_floor_Pa().
  Centroid centroid(const double* image_Pa) const {
    Centroid out;
    const int ne = elements();
    double peak = -kInf;
    for (int i = 0; i < ne; ++i) peak = std::max(peak, image_Pa[i]);
    if (!(peak > detection_floor_Pa())) return out;
    const double floor = c_.threshold_fraction * peak;
    double su = 0.0, sv = 0.0, sw = 0.0;
    for (int r = 0; r < c_.rows; ++r) {
      for (int c = 0; c < c_.cols; ++c) {
        const double p = image_Pa[r * c_.cols + c] - floor;
        if (p > 0.0) {
          su += p * element_u_[static_cast<size_t>(c)];
          sv += p * element_v_[static_cast<size_t>(r)];
          sw += p;
        }
      }
    }
    out.u_m = su / sw;
    out.v_m = sv / sw;
    return out;
  }

  // Peak element refined by a 3-point parabola along u and along v (no refinement on an axis
  // where the peak is at the array's edge); NaN as centroid().
  Centroid peak_fit(const double* image_Pa) const {
    Centroid out;
    const int ne = elements();
    int best = 0;
    for (int i = 1; i < ne; ++i)
      if (image_Pa[i] > image_Pa[best]) best = i;
    const double peak = image_Pa[best];
    if (!(peak > detection_floor_Pa())) return out;
    const int r = best / c_.cols, c = best % c_.cols;
    double du = 0.0, dv = 0.0;
    if (c > 0 && c < c_.cols - 1) du = parabolic_peak_offset(image_Pa[best - 1], peak, image_Pa[best + 1]);
    if (r > 0 && r < c_.rows - 1)
      dv = parabolic_peak_offset(image_Pa[best - c_.cols], peak, image_Pa[best + c_.cols]);
    out.u_m = element_u_[static_cast<size_t>(c)] + du * c_.pitch_m;
    out.v_m = element_v_[static_cast<size_t>(r)] + dv * c_.pitch_m;
    return out;
  }

  // Force (N) read from an image: Σ image · pitch² / gain (signed values included, so that zero-mean
  // noise averages out).
  double image_force_N(const double* image_Pa) const {
    double sum = 0.0;
    for (int i = 0; i < elements(); ++i) sum += image_Pa[i];
    return sum * element_area_m2() / c_.gain;
  }

  // centroid() (or peak_fit()), shape() and image_force_N() of one image in two passes over it;
  // the same values, bit for bit, as the three calls.
  struct Estimates {
    Centroid centroid;
    ImageShape shape;
    double force_N = kNaN;
  };
  Estimates estimate(const double* image_Pa, bool use_peak_fit = false) const {
    Estimates out;
    const int ne = elements();
    double peak = -kInf, sum = 0.0;
    for (int i = 0; i < ne; ++i) {
      peak = std::max(peak, image_Pa[i]);
      sum += image_Pa[i];
    }
    out.force_N = sum * element_area_m2() / c_.gain;
    out.shape.peak_Pa = peak;
    if (use_peak_fit) out.centroid = peak_fit(image_Pa);
    if (!(peak > 0.0)) return out;
    out.shape.peak_fraction = sum > 0.0 ? peak / sum : kNaN;
    const double floor = c_.threshold_fraction * peak;
    double sw = 0.0, su = 0.0, sv = 0.0, suu = 0.0, svv = 0.0;
    for (int r = 0; r < c_.rows; ++r) {
      for (int c = 0; c < c_.cols; ++c) {
        // weight p − T above the floor, 0 below it (and for NaN): branch-free, since noise makes
        // the pattern unpredictable; a zero term adds nothing, so the sums are those of the
        // elements above the floor, bit for bit
        const double d = image_Pa[r * c_.cols + c] - floor;
        const double p = d > 0.0 ? d : 0.0;
        const double u = element_u_[static_cast<size_t>(c)], v = element_v_[static_cast<size_t>(r)];
        sw += p;
        su += p * u;
        sv += p * v;
        suu += p * u * u;
        svv += p * v * v;
      }
    }
    const double mu = su / sw, mv = sv / sw;
    out.shape.spread_u_m = std::sqrt(std::max(0.0, suu / sw - mu * mu));
    out.shape.spread_v_m = std::sqrt(std::max(0.0, svv / sw - mv * mv));
    if (!use_peak_fit && peak > detection_floor_Pa()) out.centroid = {mu, mv};
    return out;
  }

  ImageShape shape(const double* image_Pa) const {
    ImageShape out;
    const int ne = elements();
    double peak = -kInf, sum = 0.0;
    for (int i = 0; i < ne; ++i) {
      peak = std::max(peak, image_Pa[i]);
      sum += image_Pa[i];
    }
    out.peak_Pa = peak;
    if (!(peak > 0.0)) return out;
    out.peak_fraction = sum > 0.0 ? peak / sum : kNaN;
    const double floor = c_.threshold_fraction * peak;
    double sw = 0.0, su = 0.0, sv = 0.0, suu = 0.0, svv = 0.0;
    for (int r = 0; r < c_.rows; ++r) {
      for (int c = 0; c < c_.cols; ++c) {
        // weight p − T above the floor, 0 below it (and for NaN): branch-free, since noise makes
        // the pattern unpredictable; a zero term adds nothing, so the sums are those of the
        // elements above the floor, bit for bit
        const double d = image_Pa[r * c_.cols + c] - floor;
        const double p = d > 0.0 ? d : 0.0;
        const double u = element_u_[static_cast<size_t>(c)], v = element_v_[static_cast<size_t>(r)];
        sw += p;
        su += p * u;
        sv += p * v;
        suu += p * u * u;
        svv += p * v * v;
      }
    }
    const double mu = su / sw, mv = sv / sw;
    out.spread_u_m = std::sqrt(std::max(0.0, suu / sw - mu * mu));
    out.spread_v_m = std::sqrt(std::max(0.0, svv / sw - mv * mv));
    return out;
  }

 private:
  static constexpr uint8_t kUnvisited = 0;
  static constexpr uint8_t kOut = 1;
  static constexpr uint8_t kCandidate = 2;
  static constexpr uint8_t kBound = 3;  // visited, value only a lower bound of the gap
  // Curvature radius used for the first guess of the compression depth (only a starting point:
  // the search grows it until the load is carried).
  static constexpr double kReferenceRadius_m = 0.02;
  // The warm start's first threshold: this times the last indentation (scaled to the new force).
  static constexpr double kWarmMargin = 1.05;

 public:
  static constexpr int kMaxSeeds = 64;

 private:

  struct Loaded {
    int index = 0;
    double pressure_Pa = 0.0;
  };

  int index(int iu, int iv) const { return iv * gcols_ + iu; }

  // out[r·stride + c] += f · t[r·W + c] over S rows of W >= S columns (the table's zero padding
  // adds +0 to a column of the work buffer that is never copied out, so an even W changes no
  // value; it lets the inner loop run in whole SSE2 pairs).
  template <int S, int W>
  static void accumulate(double* __restrict out, const double* __restrict t, double f, int stride) {
#if defined(__GNUC__)
    // two lanes per operation (GCC/Clang vector extension; the same IEEE multiply and add per
    // element as the scalar loop, so the same bits)
    typedef double pair __attribute__((vector_size(16)));
    static_assert(W % 2 == 0, "even row width");
    for (int r = 0; r < S; ++r, out += stride, t += W) {
      for (int c = 0; c < W; c += 2) {
        pair o, k;
        std::memcpy(&o, out + c, sizeof o);
        std::memcpy(&k, t + c, sizeof k);
        o += f * k;
        std::memcpy(out + c, &o, sizeof o);
      }
    }
#else
    for (int r = 0; r < S; ++r, out += stride, t += W)
      for (int c = 0; c < W; ++c) out[c] += f * t[c];
#endif
  }

  // Sub-grid index i -> element index m (may be outside [0, count)) and phase s in [0, n).
  void split(int i, int& m, int& s) const {
    const int k = i - margin_;
    m = (k >= 0 ? k : k - n_ + 1) / n_;
    s = k - m * n_;
  }

  // The gap at a cell, exact if it is <= cutoff (else possibly a lower bound above cutoff),
  // evaluating only when the stored value cannot answer that.
  template <class GapFn>
  double eval(GapFn& gap, int iu, int iv, double cutoff) {
    const size_t idx = static_cast<size_t>(index(iu, iv));
    const uint8_t st = state_[idx];
    if (st == kUnvisited || (st == kBound && gap_[idx] <= cutoff)) {
      double g;
      if constexpr (std::is_invocable_v<GapFn&, int, int, double>) {
        g = gap(iu, iv, cutoff);
      } else {
        g = gap(iu, iv);
      }
      gap_[idx] = g;
      // above a finite cutoff the value may be only a bound; +inf (no surface) is final
      const bool bound = (g > cutoff) & std::isfinite(g);
      state_[idx] = bound ? kBound : kOut;
      if (st == kUnvisited) visited_[static_cast<size_t>(num_visited_++)] = static_cast<int>(idx);
      ++num_evaluations_;
    }
    return gap_[idx];
  }

  // Pressures of the compressed candidates at approach delta; fills the solution.
  void finish(ContactSolution& s, double delta, double g_min, int iterations) {
    num_loaded_ = 0;
    double force = 0.0;
    for (int k = 0; k < num_candidates_; ++k) {
      const int idx = candidates_[static_cast<size_t>(k)];
      const double p = c_.winkler_stiffness_Pa_m * (delta - gap_[static_cast<size_t>(idx)]);
      if (p > 0.0) {
        loaded_[static_cast<size_t>(num_loaded_++)] = {idx, p};
        force += p * h_ * h_;
      }
    }
    s.status = ContactSolution::Status::ok;
    s.approach_m = delta;
    s.min_gap_m = g_min;
    s.indentation_m = delta - g_min;
    s.force_N = force;
    s.loaded_cells = num_loaded_;
    s.evaluated_cells = num_evaluations_;
    s.newton_iterations = iterations;
  }

  // Σ max(0, δ − g) over the candidates (m), and how many are compressed.
  double compression_sum(double delta, int* count) const {
    double sum = 0.0;
    int n = 0;
    for (int k = 0; k < num_candidates_; ++k) {
      // branch free: adding +0.0 leaves the sum's bits unchanged (it starts at +0.0)
      const double x = delta - gap_[static_cast<size_t>(candidates_[static_cast<size_t>(k)])];
      const bool compressed = x > 0.0;
      sum += compressed ? x : 0.0;
      n += compressed;
    }
    if (count) *count = n;
    return sum;
  }

  // Cell-averaged K₃ (q×q midpoint rule per cell), truncated at the kernel radius, scaled to
  // Σ K h² = 1.
  void build_kernel() {
    const int span = 2 * kk_ + 1;
    kernel_.assign(static_cast<size_t>(span) * static_cast<size_t>(span), 0.0);
    const double d = c_.skin_depth_m;
    const int q = std::clamp(static_cast<int>(std::ceil(8.0 * h_ / d)), 8, 64);
    double mass = 0.0;
    for (int dv = -kk_; dv <= kk_; ++dv) {
      for (int du = -kk_; du <= kk_; ++du) {
        if (std::hypot(du, dv) * h_ > kernel_radius_ * (1.0 + 1e-12)) continue;
        double sum = 0.0;
        for (int a = 0; a < q; ++a) {
          const double x = (du + (a + 0.5) / q - 0.5) * h_;
          for (int b = 0; b < q; ++b) {
            const double y = (dv + (b + 0.5) / q - 0.5) * h_;
            sum += boussinesq_kernel_1_m2(std::hypot(x, y), d);
          }
        }
        const double value = sum / (q * q);
        kernel_[static_cast<size_t>((dv + kk_) * span + (du + kk_))] = value;
        mass += value * h_ * h_;
      }
    }
    kernel_raw_mass_ = mass;
    for (double& k : kernel_) k /= mass;
  }

  // table_[phase_v][phase_u][dr][dc]: image value of element (m_v + dr, m_u + dc) per newton on a
  // source cell of phases (phase_u, phase_v) in element (m_u, m_v): the box average over the
  // element's sub-cells of the discrete kernel.
  void build_element_table() {
    ke_ = (kk_ + n_ - 1) / n_;  // |n·dc + k_u − s_u| <= kk with k_u, s_u in [0, n)
    const int span = 2 * ke_ + 1;
    row_width_ = span + (span % 2);  // rows padded with a zero to an even width (render)
    // box weights of the element's sub-cells (plus partial overlaps), summing to 1
    const double w = c_.element_fill * c_.pitch_m;
    std::vector<double> box(static_cast<size_t>(n_), 0.0);
    double total = 0.0;
    for (int k = 0; k < n_; ++k) {
      const double lo = -0.5 * c_.pitch_m + k * h_, hi = lo + h_;
      box[static_cast<size_t>(k)] = std::max(0.0, std::min(hi, 0.5 * w) - std::max(lo, -0.5 * w));
      total += box[static_cast<size_t>(k)];
    }
    for (double& b : box) b /= total;
    table_.assign(static_cast<size_t>(n_) * static_cast<size_t>(n_) * static_cast<size_t>(span) *
                      static_cast<size_t>(row_width_),
                  0.0);
    for (int sv = 0; sv < n_; ++sv) {
      for (int su = 0; su < n_; ++su) {
        double* t = &table_[static_cast<size_t>((sv * n_ + su) * span * row_width_)];
        for (int dr = -ke_; dr <= ke_; ++dr) {
          for (int dc = -ke_; dc <= ke_; ++dc) {
            double sum = 0.0;
            for (int kv = 0; kv < n_; ++kv) {
              const double bv = box[static_cast<size_t>(kv)];
              if (bv == 0.0) continue;
              for (int ku = 0; ku < n_; ++ku) {
                const double bu = box[static_cast<size_t>(ku)];
                if (bu == 0.0) continue;
                sum += bu * bv * kernel_1_m2(n_ * dc + ku - su, n_ * dr + kv - sv);
              }
            }
            t[(dr + ke_) * row_width_ + (dc + ke_)] = sum;
          }
        }
      }
    }
  }

  ArrayConfig c_;
  int n_ = 1;             // subsamples
  double h_ = 0.0;        // sub-grid spacing
  double kernel_radius_ = 0.0;
  int kk_ = 0;            // kernel radius in cells
  int ke_ = 0;            // element reach of one source cell, in elements
  int row_width_ = 1;     // table row stride: 2·ke + 1 rounded up to even
  int margin_ = 0;        // sub-grid cells beyond the array on each side
  int pad_ = 0;           // elements of padding around render()'s accumulator
  int gcols_ = 0, grows_ = 0;
  double lsb_ = 0.0;
  double kernel_raw_mass_ = 0.0;
  std::vector<double> kernel_;
  std::vector<double> table_;
  mutable std::vector<double> work_;  // render()'s accumulator (scratch, sized at construction)
  // the last solve's indentation (m; NaN: none) and force (N), for the next solve's first threshold
  double warm_indentation_m_ = kNaN;
  double warm_force_N_ = 0.0;
  mutable std::vector<double> noise_;  // measure()'s draws (scratch, one per element)
  std::vector<double> grid_u_, grid_v_;
  std::vector<int> coarse_u_, phase_u_, coarse_v_, phase_v_;
  std::vector<double> element_u_, element_v_;
  // per-solve scratch, sized at construction
  std::vector<double> gap_;
  std::vector<uint8_t> state_;
  std::vector<int> visited_;
  std::vector<int> queue_;
  std::vector<int> candidates_;
  std::vector<Loaded> loaded_;
  int num_visited_ = 0;
  int num_evaluations_ = 0;
  int num_candidates_ = 0;
  int num_loaded_ = 0;
};

}  // namespace haptex::tactile

#endif  // HAPTEX_TACTILE_MODEL_HPP
