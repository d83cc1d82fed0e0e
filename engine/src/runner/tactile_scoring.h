// Scoring of the tactile arrays against the exact object (summary.json), and a sharpness measure
// of tactile images (the paper's Fig. 4: over the ridge "the pressure distribution becomes
// significantly sharper").
//
// Localisation error. The truth is where the undeformed pad surface overlaps the exact object
// along the pad's centre line (v = 0, the hand plane): the overlap-depth-weighted centroid, in the
// array frame A's u (what a Winkler skin pressed to the physics' penetration would centre its
// pressure on; the deepest point for a smooth contact, the middle of the overlap for a flat one).
// When the pad only comes near the object (Bullet reports contacts within its margins), the
// truth is the point of smallest gap instead (`penetrating` false). The error of a frame is
// |centroid_u − true u| in mm; TactileLocalisationScore gathers it over the frames in contact.
// Only u is scored: the simulation is planar and v of the contact is 0 for objects symmetric
// about the hand plane.
#pragma once

#include <haptex/plugin_abi.h>
#include <haptex/tactile_model.hpp>

#include "objects/objects.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <limits>
#include <vector>

namespace haptex {

struct PadContactTruth {
  bool in_contact = false;    // the pad overlaps the object, or comes within max_gap_m of it
  bool penetrating = false;   // overlap found (u_m is its centroid); else u_m is the closest point
  double u_m = std::numeric_limits<double>::quiet_NaN();  // array frame A
  double max_penetration_m = std::numeric_limits<double>::quiet_NaN();  // deepest overlap (< 0: gap)
  double overlap_length_m = 0.0;  // extent along u of the overlap
};

// The true contact on finger `finger`'s pad from the exact distance field, scanning the pad's
// centre line every resolution_m (default 25 µm: 800 rays over a 20 mm pad). X_WO is the object
// pose of the same view. Pads are as the tactile plugin models them (plugin_abi.h tip frame T:
// flat pad x_T = 0, round pad the arc of tip_radius_m). max_gap_m: beyond this the pad is not in
// contact.
PadContactTruth true_pad_contact(const ObjectDistanceField& field, const haptex_finger_state& finger,
                                 const haptex_pose2& X_WO, double resolution_m = 2.5e-5,
                                 double max_gap_m = 1e-3);

// true_pad_contact for a sequence of frames of one pad: the same answers bit for bit, but the
// rays (the pad's ~800 points and normals, a cosine and a sine each on a round pad) and the
// scratch are kept from call to call and rebuilt only when the pad's shape or the resolution
// changes, so a call in the tick loop allocates nothing.
class PadContactScorer {
 public:
  PadContactTruth operator()(const ObjectDistanceField& field, const haptex_finger_state& finger,
                             const haptex_pose2& X_WO, double resolution_m = 2.5e-5, double max_gap_m = 1e-3);

 private:
  bool shaped_ = false;  // the members below describe a pad
  bool round_ = false;
  double radius_m_ = 0.0, half_width_m_ = 0.0, resolution_m_ = 0.0;
  double u_max_m_ = 0.0;
  std::vector<double> grid_u_;
  std::vector<double> gaps_;
  tactile::PadRays rays_;
};

// Localisation error statistics over frames.
class TactileLocalisationScore {
 public:
  // One frame: the image's estimate (NaN when the image showed no contact) and the truth. Frames
  // whose truth is not in contact are ignored; in-contact frames without an estimate are counted
  // as `missed`.
  void add(double centroid_u_m, const PadContactTruth& truth);

  struct Summary {
    long frames = 0;   // frames in contact
    long located = 0;  // of those, with an estimate
    long missed = 0;   // without one
    double mean_mm = std::numeric_limits<double>::quiet_NaN();
    double rms_mm = std::numeric_limits<double>::quiet_NaN();
    double p95_mm = std::numeric_limits<double>::quiet_NaN();  // nearest rank
    double max_mm = std::numeric_limits<double>::quiet_NaN();
  };
  Summary summary() const;
  // {"frames", "located", "missed", "mean_mm", "rms_mm", "p95_mm", "max_mm"}; null for NaN.
  nlohmann::json json() const;

 private:
  std::vector<double> errors_mm_;
  long frames_ = 0;
  long missed_ = 0;
};

// Shape of a tactile image (row-major rows × cols, element (r, c) at u = (c − (cols−1)/2)·pitch,
// v = (r − (rows−1)/2)·pitch). Weights are p − T over the elements above T = threshold · peak,
// as the plugin's centroid.
struct ImageSharpness {
  double peak_Pa = std::numeric_limits<double>::quiet_NaN();
  int contact_elements = 0;          // elements above T
  double mean_Pa = std::numeric_limits<double>::quiet_NaN();       // mean of those elements
  double peak_to_mean = std::numeric_limits<double>::quiet_NaN();  // 1 for a flat patch, larger when peaked
  double peak_fraction = std::numeric_limits<double>::quiet_NaN(); // peak / Σ positive elements
  double sigma_u_m = std::numeric_limits<double>::quiet_NaN();     // RMS widths along u and v
  double sigma_v_m = std::numeric_limits<double>::quiet_NaN();
  double sigma_major_m = std::numeric_limits<double>::quiet_NaN(); // along the principal axes of
  double sigma_minor_m = std::numeric_limits<double>::quiet_NaN(); // the weighted second moments
  double elongation = std::numeric_limits<double>::quiet_NaN();    // major / minor (inf for a line)
};
// NaN fields when no element is positive.
ImageSharpness image_sharpness(const double* image_Pa, int rows, int cols, double pitch_m,
                               double threshold_fraction = 0.05);

}  // namespace haptex
