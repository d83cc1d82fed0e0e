// haptex: the command-line front end.
//   haptex run EXP.yaml [--out DIR] [--seed N] [--set key.path=value]... [--no-report]
//   haptex validate EXP.yaml [--set key.path=value]...
//   haptex plugins
//   haptex import-mesh FILE [--scale S] [--units m|cm|mm] [--name N] [--out objects/N.yaml]
//                      [--collision hull|decomposition|slabs|file:PATH] [--mass KG]
//   haptex sweep plan|run|merge|submit ...   (apps/sweep_commands.h)
//   haptex report DIR [--out FILE] [--metric M] [--x AXIS] [--y AXIS]   (run or sweep directory)
// Exit codes: 0 ok; 1 the run failed; 2 usage error; 3 invalid experiment or config;
// 4 missing or unloadable input (file, mesh, plugin); 130 interrupted.
#include "core/build_info.h"
#include "core/errors.h"
#include "experiment/experiment.h"
#include "geometry/mesh.h"
#include "kinematics/placement.h"
#include "objects/objects.h"
#include "plugin_host/plugin_host.h"
#include "report/report.h"
#include "runner/trial.h"
#include "sweep_commands.h"

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <charconv>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <cctype>
#include <sstream>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace haptex;

std::string default_run_directory(const ExperimentConfig& config) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", &local);
  const std::string base = "runs/" + config.name + "-" + stamp + "-s" + std::to_string(config.seed);
  std::string candidate = base;
  for (int n = 2; std::filesystem::exists(candidate); ++n) candidate = base + "-" + std::to_string(n);
  return candidate;
}

void on_signal(int) { request_interrupt(); }

int cmd_run(const std::string& path, const std::vector<std::string>& sets,
            std::optional<uint64_t> seed, std::string out_dir, bool write_report) {
  ExperimentConfig config = load_experiment(path, sets);
  if (seed) config.seed = *seed;
  const PluginRegistry registry = PluginRegistry::discover(PluginSearchPath::standard());
  if (out_dir.empty()) out_dir = default_run_directory(config);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::fprintf(stderr, "haptex run: %s (seed %llu) -> %s\n", config.name.c_str(),
               static_cast<unsigned long long>(config.seed), out_dir.c_str());
  TrialOptions options;
  options.run_directory = out_dir;
  options.print_progress = isatty(STDERR_FILENO) != 0;
  const TrialSummary summary = run_trial(config, registry, options);
  std::fprintf(stderr, "haptex run: %s after %.3f s simulated in %.2f s wall (%s)\n",
               summary.status.c_str(), summary.sim_time_s, summary.wall_time_s,
               summary.termination_reason.c_str());
  // the run is on disk already: a report that cannot be written is only a warning
  if (write_report) {
    try {
      const report::ReportResult r = report::write_run_report(out_dir);
      for (const std::string& w : r.warnings) std::fprintf(stderr, "haptex run: report: %s\n", w.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "haptex run: warning: report.html not written: %s\n", e.what());
    }
  }
  std::printf("%s\n", out_dir.c_str());
  if (summary.status == "interrupted") return kExitInterrupted;
  return summary.status == "failed" ? kExitRunsFailed : kExitOk;
}

struct ReportOptions {
  std::string dir, out, metric, x_axis, y_axis;
};

// (Re)builds report.html of a run directory or sweep.html of a sweep directory.
int cmd_report(const ReportOptions& o) {
  if (report::detect_directory(o.dir) == report::DirectoryKind::sweep) {
    report::SweepReportOptions options;
    options.out_path = o.out;
    options.metric = o.metric;
    options.x_axis = o.x_axis;
    options.y_axis = o.y_axis;
    const report::ReportResult r = report::write_sweep_report(o.dir, options);
    std::printf("%s\n", r.path.c_str());
    return kExitOk;
  }
  if (!o.metric.empty() || !o.x_axis.empty() || !o.y_axis.empty())
    throw UsageError("report: --metric, --x and --y are for sweep directories; " + o.dir + " is a run directory");
  report::RunReportOptions options;
  options.out_path = o.out;
  const report::ReportResult r = report::write_run_report(o.dir, options);
  for (const std::string& w : r.warnings) std::fprintf(stderr, "haptex report: %s\n", w.c_str());
  std::printf("%s\n", r.path.c_str());
  return kExitOk;
}

int cmd_validate(const std::string& path, const std::vector<std::string>& sets) {
  ExperimentConfig config = load_experiment(path, sets);
  const PluginRegistry registry = PluginRegistry::discover(PluginSearchPath::standard());
  // every plugin (controller, sensors, planner) must exist and take its parameters; the resolved
  // config lists each declared parameter with its value
  add_declared_params(config, [&](const PluginChoice& c, haptex_plugin_kind k) {
    return ResolvedParams::resolve(*registry.require(c, k).descriptor, c).as_text();
  });
  std::cout << resolved_yaml(config, {{"haptex_version", haptex_version()}});
  std::fprintf(stderr, "haptex validate: %s is valid\n", path.c_str());
  return kExitOk;
}

std::string format_bound(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof(text), "%g", v);
  return text;
}

int cmd_plugins() {
  const PluginSearchPath path = PluginSearchPath::standard();
  const PluginRegistry registry = PluginRegistry::discover(path);
  std::printf("search path: %s\n\n", path.str().c_str());
  for (const DiscoveredPlugin& p : registry.plugins()) {
    const haptex_plugin_descriptor& d = *p.descriptor;
    std::printf("%-10s %s %s\n  %s\n  library: %s\n", plugin_kind_name(d.kind), d.name, d.version,
                d.description ? d.description : "", p.library_path.c_str());
    for (uint32_t i = 0; i < d.num_params; ++i) {
      const haptex_param_decl& q = d.params[i];
      std::string def = q.type == HAPTEX_PARAM_STRING ? std::string("\"") + (q.default_string ? q.default_string : "") + "\""
                        : q.type == HAPTEX_PARAM_BOOL ? (q.default_number != 0 ? "true" : "false")
                                                      : format_bound(q.default_number);
      // what it accepts: a range (with the unit) for numbers, not for text and switches
      const std::string accepts =
          q.type == HAPTEX_PARAM_STRING ? std::string("text")
          : q.type == HAPTEX_PARAM_BOOL ? std::string("true or false")
                                        : "range [" + format_bound(q.min_value) + ", " + format_bound(q.max_value) + "]" +
                                              (q.unit && *q.unit ? std::string(" ") + q.unit : std::string());
      std::printf("    %-24s default %-10s %s  %s\n", q.name, def.c_str(), accepts.c_str(),
                  q.description ? q.description : "");
    }
    std::printf("\n");
  }
  for (const PluginLoadProblem& problem : registry.problems())
    std::printf("problem: %s: %s\n", problem.library_path.c_str(), problem.reason.c_str());
  return kExitOk;
}

// ---- import-mesh ----------------------------------------------------------------------------------

struct ImportMeshOptions {
  std::string file;
  double scale = 1.0;
  std::string units = "m";
  std::string name;
  std::string out;
  std::string collision = "hull";
  std::optional<double> mass_kg;
  double friction = 1.0;
  std::vector<std::string> rotate;  // "AXIS:DEG", in order
  std::string origin = "file";
};

// "--rotate z:-70.3" → {z, -70.3}; a UsageError naming the value otherwise.
MeshRotation parse_rotation(const std::string& text) {
  const size_t colon = text.find(':');
  const std::string axis = text.substr(0, colon);
  MeshRotation r;
  double angle = 0.0;
  const char* begin = colon == std::string::npos ? nullptr : text.c_str() + colon + 1;
  const char* end = text.c_str() + text.size();
  const bool number_ok = begin && begin != end && std::from_chars(begin, end, angle).ptr == end && std::isfinite(angle);
  if ((axis != "x" && axis != "y" && axis != "z") || !number_ok || std::abs(angle) > 360.0)
    throw UsageError("--rotate " + text + ": allowed AXIS:DEG with AXIS x, y or z and DEG in [-360, 360], e.g. z:-70");
  r.axis = axis == "x" ? Axis3::x : axis == "y" ? Axis3::y : Axis3::z;
  r.angle_deg = angle;
  return r;
}

std::string yaml_quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

struct PlaceOptions {
  std::string experiment;
  std::vector<std::string> sets;
  double below_deg = 10.0;       // contact normal this far below horizontal (a lifting grasp)
  double window_deg = 30.0;      // contact normals considered around that direction
  double preload_mm = 0.5;       // pad centre this far inside the surface
  double min_margin_deg = 40.0;  // prefer placements with every joint this far inside its limits
  double spacing_mm = 0.2;       // contour sample spacing
};

// Initial joint angles that put both fingertips on the object's true cross-section (IK within
// the joint limits, kinematics/placement.h), printed as the experiment's hand keys. Exit 4 when
// a finger cannot reach the object.
int cmd_place(const PlaceOptions& o) {
  if (!(o.window_deg > 0.0 && o.window_deg <= 180.0)) throw UsageError("--window-deg must be in (0, 180]");
  if (!(o.preload_mm >= 0.0 && o.preload_mm <= 10.0)) throw UsageError("--preload-mm must be in [0, 10]");
  if (!(o.min_margin_deg >= 0.0 && o.min_margin_deg <= 90.0)) throw UsageError("--min-margin-deg must be in [0, 90]");
  if (!(o.spacing_mm > 0.0 && o.spacing_mm <= 5.0)) throw UsageError("--spacing-mm must be in (0, 5]");
  const ExperimentConfig cfg = load_experiment(o.experiment, o.sets);
  const ObjectConfig& obj = cfg.scene.object;
  std::vector<Vec2> points_W, normals_W;
  true_contour_W(obj, 1e-3 * o.spacing_mm, points_W, normals_W);
  std::printf("# haptex place %s: both pads %.2f mm into the object's true contour (its section at z = 0; a mesh's outline over the pads' depth), facing it\n",
              o.experiment.c_str(), o.preload_mm);
  std::printf("hand:\n");
  bool all_found = true;
  for (int side = 0; side < 2; ++side) {
    const FingerConfig& fc = side == 0 ? cfg.scene.hand.left : cfg.scene.hand.right;
    TipPlacementOptions po;
    const double e = deg_to_rad(-o.below_deg);
    po.preferred_normal_W = side == 0 ? Vec2{-std::cos(e), std::sin(e)} : Vec2{std::cos(e), std::sin(e)};
    po.max_normal_deviation_deg = o.window_deg;
    po.preload_m = 1e-3 * o.preload_mm;
    po.min_joint_margin_deg = o.min_margin_deg;
    const TipPlacement r = place_tip_on_contour(finger_state_at_mid_range(fc), points_W, normals_W, po);
    const char* name = side == 0 ? "left" : "right";
    if (!r.found) {
      std::fprintf(stderr,
                   "haptex place: the %s finger reaches no point of the object's section within %g deg of its "
                   "preferred contact normal (%d candidates); move its base (hand.%s.base_W) or the object, or "
                   "widen --window-deg\n",
                   name, o.window_deg, r.candidates, name);
      all_found = false;
      continue;
    }
    std::printf("  %s:\n    initial_joint_deg: [%.17g, %.17g, %.17g]\n", name, rad_to_deg(r.ik.q_rad[0]),
                rad_to_deg(r.ik.q_rad[1]), rad_to_deg(r.ik.q_rad[2]));
    std::printf("    # contact at (%.2f, %.2f) mm, normal %.1f deg from the preferred one, joints >= %.1f deg "
                "inside their limits%s\n",
                1e3 * r.contact_W.x, 1e3 * r.contact_W.y, r.normal_deviation_deg, r.joint_margin_deg,
                r.joint_margin_deg < o.min_margin_deg ? " (less than --min-margin-deg)" : "");
  }
  return all_found ? 0 : kExitMissingInput;
}

// Checks a mesh, prints what it found and writes an object file for it. Exit 4 for unusable input.
int cmd_import_mesh(ImportMeshOptions o) {
  namespace fs = std::filesystem;
  const double unit = o.units == "mm" ? 1e-3 : o.units == "cm" ? 1e-2 : 1.0;
  if (o.units != "m" && o.units != "mm" && o.units != "cm")
    throw UsageError("--units " + o.units + ": allowed m, cm, mm");
  if (!(o.scale > 0.0)) throw UsageError("--scale must be > 0");
  const double scale = o.scale * unit;
  std::vector<MeshRotation> rotations;
  for (const std::string& text : o.rotate) rotations.push_back(parse_rotation(text));
  if (o.origin != "file" && o.origin != "centroid" && o.origin != "bounds_centre")
    throw UsageError("--origin " + o.origin + ": allowed file, centroid, bounds_centre");
  const MeshOrigin origin =
      o.origin == "centroid" ? MeshOrigin::centroid : o.origin == "bounds_centre" ? MeshOrigin::bounds_centre : MeshOrigin::file;
  MeshPlacement X_OM;
  const LoadedMesh mesh = load_placed_mesh(o.file, scale, rotations, origin, &X_OM);
  for (const std::string& w : mesh.warnings) std::fprintf(stderr, "haptex import-mesh: warning: %s\n", w.c_str());
  const MeshReport r = inspect_mesh(mesh.mesh);
  std::printf("mesh: %s (scale %g)\n", o.file.c_str(), scale);
  if (!rotations.empty() || origin != MeshOrigin::file)
    std::printf("  placed in the object frame: %zu rotation(s), the file's origin at (%.2f, %.2f, %.2f) mm\n",
                rotations.size(), 1e3 * X_OM.p_OM_m.x, 1e3 * X_OM.p_OM_m.y, 1e3 * X_OM.p_OM_m.z);
  std::printf("  vertices %zu (welded), triangles %zu, pieces %zu\n", r.vertices, r.triangles, mesh.pieces.size());
  std::printf("  closed: %s (%zu boundary, %zu non-manifold edges)\n", r.closed ? "yes" : "no", r.boundary_edges,
              r.non_manifold_edges);
  std::printf("  orientation: %s (%zu edges used twice the same way)%s\n",
              r.consistent_orientation ? "consistent" : "INCONSISTENT", r.inconsistent_edges,
              r.signed_volume_m3 < 0.0 ? ", faces point inward" : "");
  std::printf("  degenerate triangles: %zu\n", r.degenerate_triangles);
  std::printf("  bounding box [mm]: x %.2f..%.2f  y %.2f..%.2f  z %.2f..%.2f (largest size %.1f mm)\n",
              1e3 * r.min_m.x, 1e3 * r.max_m.x, 1e3 * r.min_m.y, 1e3 * r.max_m.y, 1e3 * r.min_m.z,
              1e3 * r.max_m.z, 1e3 * r.max_size_m());
  std::vector<std::string> unusable;
  const double size = r.max_size_m();
  if (size < 0.005 || size > 0.2)
    unusable.push_back("largest size " + std::to_string(1e3 * size) +
                       " mm is implausible for the hand; allowed 5-200 mm (wrong units? --units mm or --scale)");
  MeshMassProperties mp;
  try {
    mp = mesh_mass_properties(mesh.mesh);
  } catch (const std::invalid_argument& e) {
    unusable.push_back(e.what());
  }
  const MeshSection section = slice_mesh(mesh.mesh, 0.0);
  double area = 0.0, perimeter = 0.0;
  for (const auto& loop : section.loops) {
    if (std::abs(polygon_area(loop)) <= std::abs(area)) continue;
    area = polygon_area(loop);
    perimeter = 0.0;
    for (size_t i = 0; i < loop.size(); ++i)
      perimeter += std::hypot(loop[(i + 1) % loop.size()].x - loop[i].x, loop[(i + 1) % loop.size()].y - loop[i].y);
  }
  if (section.loops.empty())
    unusable.push_back("no closed cross-section with the hand plane z = 0 (the mesh frame's z = 0)");
  if (!r.closed) std::fprintf(stderr, "haptex import-mesh: warning: %s: the mesh is open; volume and inertia are approximate\n", o.file.c_str());
  if (!r.consistent_orientation)
    std::fprintf(stderr, "haptex import-mesh: warning: %s: inconsistent triangle orientation\n", o.file.c_str());
  if (!unusable.empty()) {
    std::string msg = o.file + ": unusable mesh:";
    for (const std::string& u : unusable) msg += "\n  " + u;
    throw InputError(msg);
  }
  const double mass = o.mass_kg ? *o.mass_kg : 1000.0 * mp.volume_m3;
  std::printf("  volume %.3f cm^3, centre of mass [mm] (%.2f, %.2f, %.2f)\n", 1e6 * mp.volume_m3,
              1e3 * mp.com_m.x, 1e3 * mp.com_m.y, 1e3 * mp.com_m.z);
  std::printf("  mass %.4g kg%s, I_zz about the centre of mass %.4g kg m^2\n", mass,
              o.mass_kg ? "" : " (from 1000 kg/m^3; give --mass)", mass * mp.inertia_zz_per_kg_m2);
  std::printf("  section at z = 0: %zu loop(s), outer area %.1f mm^2, perimeter %.1f mm%s\n", section.loops.size(),
              1e6 * std::abs(area), 1e3 * perimeter,
              section.open_chains ? (" (" + std::to_string(section.open_chains) + " open chains)").c_str() : "");
  {
    // which way to turn a scan: its principal axes, and the turns that put the longest one normal
    // to the hand plane (the section the hand then meets is across the object's length)
    const MeshPrincipalAxes pa = mesh_principal_axes(mesh.mesh);
    std::printf("  principal axes, as they are turned to y, x, z [extent mm: direction]:");
    for (int k = 0; k < 3; ++k)
      std::printf("%s %.1f: (%.3f, %.3f, %.3f)", k ? "," : "", 1e3 * pa.extent_m[k], pa.axes_M[k].x, pa.axes_M[k].y,
                  pa.axes_M[k].z);
    std::printf("\n  to turn the longest axis normal to the hand plane and the shortest vertical: ");
    if (pa.rotations.empty()) std::printf("none needed");
    for (size_t k = 0; k < pa.rotations.size(); ++k)
      std::printf("%s--rotate %s:%.2f", k ? " " : "", pa.rotations[k].axis == Axis3::x ? "x" : pa.rotations[k].axis == Axis3::y ? "y" : "z",
                  pa.rotations[k].angle_deg);
    std::printf("%s\n", rotations.empty() ? "" : " (after the rotations given)");
  }
  // where the hand plane cuts the object: the pads span |z| <= 8 mm, so an object whose centre of
  // mass lies far from z = 0 is held off its middle (translate the mesh in z to centre it)
  std::printf("  hand plane z = 0: %.1f mm from the centre of mass (the pads span |z| <= %.0f mm)\n", -1e3 * mp.com_m.z,
              0.5e3 * kFingertipPadDepth_m);
  // the ground truth scoring uses: the outline over the pads' depth (objects.h, true_contour)
  ObjectConfig truth;
  truth.shape = ObjectShape::mesh;
  truth.mesh.file = o.file;
  truth.mesh.scale = scale;
  truth.mesh.rotations = rotations;
  truth.mesh.origin = origin;
  truth.mass_kg = 1.0;
  std::optional<TrueContour> contour;
  {
    try {
      contour = true_contour(truth, 2e-4);
      const TrueContour& c = *contour;
      Vec2 lo = c.points_O.front(), hi = lo;
      for (const Vec2& p : c.points_O) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
      }
      std::printf("  true contour (outline of the pads' slab |z| <= %.0f mm): perimeter %.1f mm, x %.2f..%.2f  "
                  "y %.2f..%.2f mm (%.1f x %.1f mm; resting on the palm at X_WO.y_m = %.4f)\n",
                  0.5e3 * kFingertipPadDepth_m, 1e3 * c.perimeter_m, 1e3 * lo.x, 1e3 * hi.x, 1e3 * lo.y, 1e3 * hi.y,
                  1e3 * (hi.x - lo.x), 1e3 * (hi.y - lo.y), -lo.y + 2e-4);
    } catch (const std::exception& e) {
      std::printf("  true contour: none (%s)\n", e.what());
    }
  }

  std::string collision_file;
  MeshCollision collision_mode = MeshCollision::slabs;
  if (o.collision.rfind("file:", 0) == 0) {
    collision_mode = MeshCollision::file;
    collision_file = o.collision.substr(5);
    LoadedMesh pieces = load_mesh(collision_file, scale);
    place_mesh(pieces, X_OM);
    std::printf("  collision: %zu convex pieces from %s\n", pieces.pieces.size(), collision_file.c_str());
  } else if (o.collision == "decomposition") {
    collision_mode = MeshCollision::decomposition;
    std::printf("  collision: %zu convex pieces (the file's own objects)\n", mesh.pieces.size());
  } else if (o.collision == "hull") {
    collision_mode = MeshCollision::hull;
    std::printf("  collision: one convex hull%s\n", section.loops.size() == 1 ? "" : " (the section has several loops: consider a decomposition)");
  } else if (o.collision != "slabs") {
    throw UsageError("--collision " + o.collision + ": allowed hull, decomposition, slabs, file:<path>");
  }
  if (contour) {
    // What the pads will feel against what the scoring calls the truth: the collision pieces'
    // signed distance at each true-contour point, the smallest over the pads' slab (the outline
    // there). > 0: the collision surface lies inside the truth; < 0: it stands out.
    truth.mesh.collision = collision_mode;
    truth.mesh.collision_file = collision_file;
    try {
      const ObjectGeometry geometry = build_object_geometry(truth);
      const ObjectDistanceField field(geometry);
      if (collision_mode == MeshCollision::slabs) std::printf("  collision: %zu convex slabs along z\n", geometry.parts.size());
      constexpr int kSlabSamples = 17;
      double sum = 0.0, inside_max = 0.0, outside_max = 0.0;
      for (const Vec2& p : contour->points_O) {
        double d = std::numeric_limits<double>::infinity();
        for (int k = 0; k < kSlabSamples; ++k) {
          const double z = (-0.5 + static_cast<double>(k) / (kSlabSamples - 1)) * kFingertipPadDepth_m;
          d = std::min(d, field.signed_distance_m(p.x, p.y, z));
        }
        sum += std::abs(d);
        inside_max = std::max(inside_max, d);
        outside_max = std::max(outside_max, -d);
      }
      std::printf("  collision surface against the true contour over the pads' slab: mean %.2f mm, up to %.2f mm "
                  "inside and %.2f mm outside it\n",
                  1e3 * sum / static_cast<double>(contour->points_O.size()), 1e3 * inside_max, 1e3 * outside_max);
    } catch (const std::exception& e) {
      std::printf("  collision surface: not compared (%s)\n", e.what());
    }
  }

  if (o.name.empty()) o.name = fs::path(o.file).stem().string();
  for (char& c : o.name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '_';
  if (o.out.empty()) o.out = "objects/" + o.name + ".yaml";
  const fs::path out_dir = fs::absolute(fs::path(o.out)).parent_path();
  auto rel = [&](const std::string& p) { return fs::absolute(p).lexically_normal().lexically_relative(out_dir).string(); };
  std::ostringstream y;
  y << "# Imported by haptex import-mesh from " << o.file << "\n";
  y << "name: " << o.name << "\nshape: mesh\nmesh:\n  file: " << yaml_quote(rel(o.file)) << "\n";
  y << "  scale: " << o.scale << "\n  units: " << o.units << "\n";
  y << "  collision: " << yaml_quote(collision_file.empty() ? o.collision : "file:" + rel(collision_file)) << "\n";
  y.precision(6);
  if (!rotations.empty()) {
    y << "  rotations:\n";
    for (const std::string& text : o.rotate)  // as the user wrote it: the same number when read back
      y << "    - {axis: " << text.substr(0, text.find(':')) << ", angle_deg: " << text.substr(text.find(':') + 1)
        << "}\n";
  }
  if (origin != MeshOrigin::file) y << "  origin: " << o.origin << "\n";
  y << "mass_kg: " << mass << "\nfriction_static: " << o.friction << "\nfriction_kinetic: " << o.friction << "\n";
  y << "X_WO: {x_m: 0.0, y_m: 0.06, theta_deg: 0.0}\n";
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  std::ofstream file(o.out);
  file << y.str();
  if (!file) throw InputError("cannot write " + o.out);
  std::printf("wrote %s\n", o.out.c_str());
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"haptex — a simulator for robotic haptic exploration with rolling and sliding"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("haptex ") + haptex::haptex_version());

  std::string experiment_path, out_dir;
  std::vector<std::string> sets;
  std::optional<uint64_t> seed;

  CLI::App* run = app.add_subcommand("run", "run one exploration trial and write a run directory");
  run->add_option("experiment", experiment_path, "experiment file (YAML)")->required();
  run->add_option("--out", out_dir, "run directory (default runs/<name>-<time>-s<seed>)");
  run->add_option("--seed", seed, "override the experiment's seed");
  run->add_option("--set", sets, "override a key: --set key.path=value (repeatable)");
  bool no_report = false;
  run->add_flag("--no-report", no_report, "do not write report.html into the run directory");

  CLI::App* validate = app.add_subcommand("validate", "check an experiment and print the fully resolved config");
  validate->add_option("experiment", experiment_path, "experiment file (YAML)")->required();
  validate->add_option("--set", sets, "override a key: --set key.path=value (repeatable)");

  app.add_subcommand("plugins", "list discovered plugins with their parameters");
  ImportMeshOptions mesh_options;
  CLI::App* import_mesh = app.add_subcommand("import-mesh", "check a mesh and write an object file for it");
  import_mesh->add_option("file", mesh_options.file, "mesh file (stl, obj, ply, off, gltf, glb)")->required();
  import_mesh->add_option("--scale", mesh_options.scale, "multiply the coordinates (after --units)");
  import_mesh->add_option("--units", mesh_options.units, "unit of the file: m, cm or mm (default m)");
  import_mesh->add_option("--name", mesh_options.name, "object name (default the file's stem)");
  import_mesh->add_option("--out", mesh_options.out, "object file to write (default objects/<name>.yaml)");
  import_mesh->add_option("--collision", mesh_options.collision,
                          "hull, decomposition, slabs (one hull per slab along z) or file:<convex pieces OBJ>");
  import_mesh->add_option("--mass", mesh_options.mass_kg, "mass in kg (default volume x 1000 kg/m^3)");
  import_mesh->add_option("--friction", mesh_options.friction, "friction_static and friction_kinetic (default 1)");
  import_mesh->add_option("--rotate", mesh_options.rotate,
                          "turn the file's coordinates: AXIS:DEG (x, y or z; repeatable, applied in order about "
                          "fixed axes), e.g. --rotate z:-70 --rotate y:-90");
  import_mesh->add_option("--origin", mesh_options.origin,
                          "the object frame's origin after the rotations: file, centroid (of the volume) or "
                          "bounds_centre (default file)");
  PlaceOptions place_options;
  CLI::App* place = app.add_subcommand(
      "place", "print initial joint angles that put both fingertips on the experiment's object (IK within the joint limits)");
  place->add_option("experiment", place_options.experiment, "experiment file (YAML)")->required();
  place->add_option("--set", place_options.sets, "override a key: --set key.path=value (repeatable)");
  place->add_option("--below-deg", place_options.below_deg, "contact normal this far below horizontal (default 10)");
  place->add_option("--window-deg", place_options.window_deg, "contact normals considered around it (default 30)");
  place->add_option("--preload-mm", place_options.preload_mm, "pad centre this far inside the surface (default 0.5)");
  place->add_option("--min-margin-deg", place_options.min_margin_deg, "prefer joints this far inside their limits (default 40)");
  place->add_option("--spacing-mm", place_options.spacing_mm, "contour sample spacing (default 0.2)");
  ReportOptions report_options;
  CLI::App* report_cmd = app.add_subcommand("report", "(re)build report.html of a run directory or sweep.html of a sweep directory");
  report_cmd->add_option("dir", report_options.dir, "run directory or sweep directory")->required();
  report_cmd->add_option("--out", report_options.out, "file to write (default DIR/report.html or DIR/sweep.html)");
  report_cmd->add_option("--metric", report_options.metric, "sweeps: the metric the heatmap shows first");
  report_cmd->add_option("--x", report_options.x_axis, "sweeps: the heatmap's x axis (a key or an axis index)");
  report_cmd->add_option("--y", report_options.y_axis, "sweeps: the heatmap's y axis (a key or an axis index)");
  const haptex::SweepCommands sweep(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : haptex::kExitUsage;
  }

  try {
    if (run->parsed()) return cmd_run(experiment_path, sets, seed, out_dir, !no_report);
    if (report_cmd->parsed()) return cmd_report(report_options);
    if (place->parsed()) return cmd_place(place_options);
    if (validate->parsed()) return cmd_validate(experiment_path, sets);
    if (sweep.parsed()) return sweep.run();
    if (import_mesh->parsed()) return cmd_import_mesh(mesh_options);
    return cmd_plugins();
  } catch (const haptex::HaptexError& e) {
    std::fprintf(stderr, "haptex: error:\n%s\n", e.what());
    return e.exit_code();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "haptex: internal error: %s\n", e.what());
    return haptex::kExitRunsFailed;
  }
}
