// Ground truth beside the stick-slip detector; see slip_truth.h.
#include "runner/slip_truth.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace haptex {

SlipTruth::SlipTruth(const SlipTruthConfig& config, std::vector<double> feature_arc_lengths_m, double perimeter_m)
    : c_(config), features_m_(std::move(feature_arc_lengths_m)), perimeter_m_(perimeter_m) {
  for (Finger& f : fingers_) {
    f.onsets.reserve(kMaxOnsets);
    f.detected_s.reserve(kMaxOnsets);
  }
}

double distance_to_nearest_feature_m(double s, const std::vector<double>& feature_arc_lengths_m, double perimeter_m) {
  if (feature_arc_lengths_m.empty() || !std::isfinite(s)) return std::numeric_limits<double>::quiet_NaN();
  double best = std::numeric_limits<double>::infinity();
  for (const double s_f : feature_arc_lengths_m) {
    double d = std::abs(s - s_f);
    if (perimeter_m > 0) d = std::min(d, perimeter_m - std::fmod(d, perimeter_m));  // closed contour
    best = std::min(best, d);
  }
  return best;
}

double SlipTruth::feature_distance_m(double s) const {
  return distance_to_nearest_feature_m(s, features_m_, perimeter_m_);
}

bool SlipTruth::update(double time_s, int finger, bool tracked, bool slipping, long transitions) {
  if (finger < 0 || finger > 1) return false;
  Finger& f = fingers_[static_cast<size_t>(finger)];
  f.onset_now = false;
  if (!tracked) {  // no contact (or μs = μk): a new contact starts in stick, from rest
    f.watched = false;
    f.stuck_since_s = std::numeric_limits<double>::quiet_NaN();
    return false;
  }
  // The pair starts in stick when it makes contact (or when we start watching it); an onset is a
  // change into slip, also one that went slip → stick → slip within one tick (two transitions).
  const bool was_slipping = f.watched ? f.slipping : false;
  const long changes = f.watched ? transitions - f.transitions : 0;
  const bool breaks_loose = slipping && f.watched && (!was_slipping || changes >= 2);
  // the stick it breaks loose from: none (a slide from rest), one within the tick, or since the
  // slip before ended
  double stick_before_s = std::numeric_limits<double>::quiet_NaN();
  if (breaks_loose && was_slipping) stick_before_s = 0.0;
  else if (breaks_loose && std::isfinite(f.stuck_since_s)) stick_before_s = time_s - f.stuck_since_s;
  const bool bounce = breaks_loose && std::isfinite(stick_before_s) && stick_before_s < c_.min_stick_s;
  const bool onset = breaks_loose && !bounce;
  if (bounce) ++f.bounces;
  if (onset) {
    Onset o;
    o.time_s = time_s;
    o.stick_before_s = stick_before_s;
    o.stick_slip = std::isfinite(o.stick_before_s) && o.stick_before_s < c_.max_stick_s;
    if (f.onsets.size() < kMaxOnsets) f.onsets.push_back(o);
    ++f.onsets_total;
    f.onset_now = true;
  }
  // a slip ended in a stick (if the stick is a bounce, the next stick restarts this clock)
  if (f.watched && was_slipping && !slipping) f.stuck_since_s = time_s;
  f.watched = true;
  f.slipping = slipping;
  f.transitions = transitions;
  return onset;
}

void SlipTruth::locate_onset(int finger, double arc_length_m) {
  if (finger < 0 || finger > 1) return;
  Finger& f = fingers_[static_cast<size_t>(finger)];
  if (!f.onset_now || f.onsets.empty() || f.onsets_total > static_cast<long>(kMaxOnsets)) return;  // none, or not stored
  Onset& o = f.onsets.back();
  o.arc_length_m = arc_length_m;
  o.feature_distance_m = feature_distance_m(arc_length_m);
}

const SlipTruth::Onset* SlipTruth::last_onset(int finger) const {
  if (finger < 0 || finger > 1) return nullptr;
  const Finger& f = fingers_[static_cast<size_t>(finger)];
  if (!f.onset_now || f.onsets.empty() || f.onsets_total > static_cast<long>(kMaxOnsets)) return nullptr;
  return &f.onsets.back();
}

void SlipTruth::unwatch(int finger) {
  if (finger < 0 || finger > 1) return;
  Finger& f = fingers_[static_cast<size_t>(finger)];
  f.watched = false;
  f.onset_now = false;
  f.stuck_since_s = std::numeric_limits<double>::quiet_NaN();
}

void SlipTruth::add_detected(int finger, double time_s) {
  if (finger < 0 || finger > 1) return;
  Finger& f = fingers_[static_cast<size_t>(finger)];
  if (f.detected_s.size() < kMaxOnsets) f.detected_s.push_back(time_s);
  ++f.detected_total;
}

nlohmann::json SlipTruth::summary() const {
  nlohmann::json out;
  const char* names[2] = {"left", "right"};
  long all_stick_slip = 0, all_matched_true = 0, all_detected = 0, all_matched_detected = 0;
  for (size_t k = 0; k < 2; ++k) {
    const Finger& f = fingers_[k];
    long stick_slip = 0, near = 0, elsewhere = 0, from_rest = 0;
    for (const Onset& o : f.onsets) {
      if (!o.stick_slip) {
        ++from_rest;
        continue;
      }
      ++stick_slip;
      if (std::isfinite(o.feature_distance_m) && o.feature_distance_m <= c_.near_feature_m) ++near;
      else ++elsewhere;
    }
    // detected events matched by a true onset (any), true stick-slip onsets matched by an event
    long matched_detected = 0, matched_true = 0;
    for (const double t : f.detected_s) {
      const bool hit = std::any_of(f.onsets.begin(), f.onsets.end(), [&](const Onset& o) {
        return o.time_s >= t - c_.match_before_s && o.time_s <= t + c_.match_after_s;
      });
      matched_detected += hit ? 1 : 0;
    }
    for (const Onset& o : f.onsets) {
      if (!o.stick_slip) continue;
      const bool hit = std::any_of(f.detected_s.begin(), f.detected_s.end(), [&](double t) {
        return o.time_s >= t - c_.match_before_s && o.time_s <= t + c_.match_after_s;
      });
      matched_true += hit ? 1 : 0;
    }
    all_stick_slip += stick_slip;
    all_matched_true += matched_true;
    all_detected += static_cast<long>(f.detected_s.size());
    all_matched_detected += matched_detected;
    out[names[k]] = {{"slip_onsets", f.onsets_total},
                     {"slides_from_rest", from_rest},
                     {"bounces", f.bounces},
                     {"stick_slip_onsets", stick_slip},
                     {"stick_slip_onsets_near_features", near},
                     {"stick_slip_onsets_elsewhere", elsewhere},
                     {"detected_events", f.detected_total},
                     {"detected_matching_a_true_onset", matched_detected},
                     {"stick_slip_onsets_detected", matched_true}};
  }
  const auto ratio = [](long a, long b) { return b > 0 ? nlohmann::json(static_cast<double>(a) / static_cast<double>(b)) : nlohmann::json(nullptr); };
  out["detector_precision"] = ratio(all_matched_detected, all_detected);
  out["detector_recall"] = ratio(all_matched_true, all_stick_slip);
  out["max_stick_s"] = c_.max_stick_s;
  out["min_stick_s"] = c_.min_stick_s;
  out["near_feature_m"] = c_.near_feature_m;
  out["note"] =
      "ground truth from the world's stick/slip state of each fingertip-object pair (only pairs with mu_s != mu_k "
      "can stick and slip), over the same fingers and time windows the detector watches: the sliding finger after "
      "the start-up. A stick-slip onset is a slip that follows a stick shorter than max_stick_s after a slip (a stick shorter than min_stick_s, a bounce, does not end the slide); near "
      "features: within near_feature_m of a true contour feature along the contour. precision: detected events "
      "with a true slip onset of that finger from 50 ms before to 10 ms after; recall: true stick-slip onsets with "
      "such an event";
  return out;
}

}  // namespace haptex
