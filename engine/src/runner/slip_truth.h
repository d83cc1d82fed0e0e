// Ground truth beside the stick-slip detector (SCIENCE.md §5): when the world's friction model
// (world/stick_slip_friction.h, a stick state per contact pair) lets a fingertip's pair with the
// object break loose, where on the object that happened, and whether the detected stick_slip
// events (runner/stick_slip_monitor.h, from the measured tangential force only) match.
//
// Terms, per finger:
//  - slip onset: the pad–object pair goes from stick to slip (μs → μk);
//  - stick-slip onset: an onset after a stick shorter than max_stick_s that followed a slip — the
//    repeated sticking and slipping of a stick-slip oscillation (§5.1 predicts sticks of tens of
//    ms for the exploration's drives), as opposed to a slide that starts from rest (the first
//    onset of a contact, or one after a long stick);
//  - a stick shorter than min_stick_s (a tick or two) does not end a slide: the relative velocity
//    crossed zero within a step while sliding on; it is counted as a bounce, not as an onset;
//  - near a feature: the onset's contact point lies within near_feature_m of one of the true
//    contour's features (corners, the roots and tops of a ridge), measured along the contour;
//  - a detected event is matched when a true slip onset of the same finger lies in
//    [t − match_before_s, t + match_after_s] around the event's detection time.
// The runner watches the same finger and time windows as the detector (the moving finger once the
// start-up is over), so the comparison is like for like. Only pairs with μs ≠ μk can stick and
// slip; with μs = μk everywhere every onset count is zero and every detected event is unmatched.
// Allocation free per tick (storage reserved at construction; beyond kMaxOnsets only counted).
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <limits>
#include <vector>

namespace haptex {

// Distance (m) along a closed contour of length perimeter_m from arc length s to the nearest of
// the features at feature_arc_lengths_m; NaN when there are none or s is not finite.
double distance_to_nearest_feature_m(double s, const std::vector<double>& feature_arc_lengths_m, double perimeter_m);

struct SlipTruthConfig {
  double max_stick_s = 0.2;       // a shorter stick between two slips makes a stick-slip onset
  double min_stick_s = 0.002;     // a shorter one does not end the slip (the discrete model's
                                  // relative velocity crossing zero for a tick while sliding)
  double near_feature_m = 0.005;  // along the contour, from the nearest true feature
  double match_before_s = 0.05;   // a true onset this long before a detected drop matches it
  double match_after_s = 0.01;    // (the drop is detected after the slip began)
};

class SlipTruth {
 public:
  static constexpr size_t kMaxOnsets = 1 << 14;
  struct Onset {  // one slip onset
    double time_s = 0.0;
    double stick_before_s = std::numeric_limits<double>::quiet_NaN();  // NaN: from rest
    double arc_length_m = std::numeric_limits<double>::quiet_NaN();
    double feature_distance_m = std::numeric_limits<double>::quiet_NaN();  // NaN: no features
    bool stick_slip = false;
  };

  // feature_arc_lengths_m: the true features' positions along the closed contour of length
  // perimeter_m (empty: no features; then nothing is "near a feature").
  SlipTruth(const SlipTruthConfig& config, std::vector<double> feature_arc_lengths_m, double perimeter_m);

  // Once per tick for a watched finger: whether its pad–object pair is tracked by the friction
  // model (in contact, μs ≠ μk), the pair's stick/slip state and its transition count. Returns true when the pair broke loose this tick (a slip onset); then locate_onset() says where.
  bool update(double time_s, int finger, bool tracked, bool slipping, long transitions);
  // Where the onset update() just reported happened: its contact's position along the true
  // contour (NaN when not known). Only called at onsets (the lookup costs a contour scan).
  void locate_onset(int finger, double arc_length_m);
  // The finger is not watched this tick (not the sliding finger, or in a start-up): its state is
  // forgotten, so a slide that starts later counts as one from rest.
  void unwatch(int finger);
  // A detected stick_slip event of `finger` at time_s (the detector's sample).
  void add_detected(int finger, double time_s);

  // The onset update() just reported (valid until the next update of that finger), or nullptr.
  const Onset* last_onset(int finger) const;

  // summary.json "stick_slip_truth": per finger the onsets, stick-slip onsets near features and
  // elsewhere, and the detector's matched / unmatched events with precision and recall.
  nlohmann::json summary() const;

 private:
  struct Finger {
    bool watched = false;
    bool slipping = false;
    long transitions = 0;
    double stuck_since_s = std::numeric_limits<double>::quiet_NaN();  // NaN: no slip before
    bool onset_now = false;
    std::vector<Onset> onsets;
    long onsets_total = 0;
    long bounces = 0;
    std::vector<double> detected_s;
    long detected_total = 0;
  };
  double feature_distance_m(double arc_length_m) const;

  SlipTruthConfig c_;
  std::vector<double> features_m_;
  double perimeter_m_ = 0.0;
  std::array<Finger, 2> fingers_;
};

}  // namespace haptex
