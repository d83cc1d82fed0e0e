// The HTML reports: report.html for a run directory and sweep.html for a sweep directory.
//
// Each is one self-contained file: inline CSS, inline JavaScript (our own small SVG plotting; no
// network access, no external files), and the data embedded as JSON in
// <script type="application/json" id="haptex-data">. Opening `report.html#selftest` makes the page
// exercise itself (move the slider, check the drawing changed) and write the outcome into
// <div id="selftest">; the browser test in tests/report/ reads it.
//
// report.html shows: the status and every metric of summary.json; one Fig. 3-style snapshot per
// phase (palm, object outline at its pose, finger outlines at the start (dotted) and end (solid) of
// the phase, contact points); Fig. 4-style plots against time with the phases shaded (tip normal
// and tangential force per finger, object rotation, grasp and workspace margins); tactile images
// with a frame picker when tactile.npy or tactile.csv exists; the curvature profile against the truth with the
// features when object_model.json exists; and an animation of the run with a slider.
//
// object_model.json (written by the estimators; every key optional):
//   {"contour_O": [[x_m, y_m], ...],                     reconstructed contour in the object frame O
//    "curvature": [{"s_m": .., "kappa_1_m": .., "sigma_1_m": ..}, ...],
//                                     curvature estimates at arc length s (same origin and
//                                     direction as the true contour: objects.h, TrueContour)
//    "features": [{"type": "ridge", "s_m": .., "p_O": [x, y], "height_m": .., "width_m": ..}, ...],
//    "friction": {"mu_k": .., "mu_s": ..}}
// Missing keys are shown as "not estimated"; an absent file as "not estimated in this run".
//
// sweep.html shows: the summary table (sortable, with links to the points' reports), a heatmap of
// a chosen metric over two chosen axes (default: the first two numeric axes and the first metric),
// and a side-by-side comparison of the metric per choice when an axis chooses a plugin.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace haptex::report {

struct RunReportOptions {
  std::string out_path;             // default RUN_DIR/report.html
  size_t plot_buckets = 1000;       // min/max buckets per plotted series (≤ 2 points each)
  size_t animation_frames = 1500;   // at most this many frames in the animation
  size_t tactile_frames = 120;      // at most this many tactile frames per fingertip array
};

struct SweepReportOptions {
  std::string out_path;  // default SWEEP_DIR/sweep.html
  std::string metric;    // heatmap metric shown first (a summary.csv column); default the first
  std::string x_axis;    // heatmap axes shown first: an axis key (any key of a zipped axis) or
  std::string y_axis;    // its index; default the first two numeric axes
};

struct ReportResult {
  std::string path;                   // the file written
  size_t bytes = 0;
  std::vector<std::string> warnings;  // parts left out and why (also shown in the page)
};

enum class DirectoryKind { run, sweep };

// A sweep directory has plan.json; a run directory has summary.json or timeseries.csv.
// @throws InputError (exit 4) when `dir` is missing or is neither.
DirectoryKind detect_directory(const std::string& dir);

// @throws InputError (exit 4) naming the file when timeseries.csv or summary.json is missing or
// unreadable; optional inputs (config, events, tactile, object model) only produce warnings.
ReportResult write_run_report(const std::string& run_dir, const RunReportOptions& options = {});

// @throws InputError (exit 4) when plan.json or summary.csv is missing or unreadable, and
// UsageError (exit 2) when options name an axis or metric the sweep does not have.
ReportResult write_sweep_report(const std::string& sweep_dir, const SweepReportOptions& options = {});

// The page's HTML around the embedded data, shared by both reports (exposed for tests).
// `body_html` is trusted HTML; `data_json` is any JSON text (escaped here for the script element).
std::string html_page(const std::string& title, const std::string& body_html, const std::string& data_json,
                      const std::string& script);

// The page scripts (assets.cc).
const std::string& run_report_script();
const std::string& sweep_report_script();

}  // namespace haptex::report
