// `haptex import-mesh` end to end through the real executable: a shared YCB scan becomes an object
// file that loads and whose report matches the geometry module's own answers; an unusable file is
// exit 4 naming it, and nothing is written.
#include "support/csv.h"

#include "objects/objects.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>
#include <unistd.h>

namespace haptex::test {
namespace {

const std::string kHaptex = std::string(HAPTEX_BINARY_DIR) + "/bin/haptex";
const std::string kSource = HAPTEX_SOURCE_DIR;
const std::string kYcb = kSource + "/../shared/testdata/meshes/ycb";

// The number printed after `label` on the report line that contains it (NaN when absent).
double number_after(const std::string& text, const std::string& label) {
  const size_t at = text.find(label);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(text.c_str() + at + label.size(), nullptr);
}

TEST(ImportMeshCommand, WritesAnObjectFileWhoseTruthItReports) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("haptex_import_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const std::string out = (dir / "banana.yaml").string();
  const std::string mesh = kYcb + "/YcbBanana/textured_simple_reoriented.obj";
  const CommandResult r = run_command(kHaptex + " import-mesh " + mesh + " --mass 0.066 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // a scanned OBJ without its .mtl: a warning, not a failure
  EXPECT_NE(r.output.find("material library"), std::string::npos) << r.output;

  // the written file loads as an object; its true contour is the one the report printed
  ObjectConfig o;
  o.shape = ObjectShape::mesh;
  o.mesh.file = mesh;
  o.mass_kg = 0.066;
  const TrueContour c = true_contour(o, 2e-4);
  EXPECT_NEAR(number_after(r.output, "|z| <= 8 mm): perimeter "), 1e3 * c.perimeter_m, 0.05) << r.output;
  // the banana is no prism: the outline over the pads' depth is longer than the section at z = 0
  // (316.4 mm against 414.6 mm)
  const double section_perimeter_mm = number_after(r.output, "mm^2, perimeter ");
  ASSERT_TRUE(std::isfinite(section_perimeter_mm)) << r.output;
  EXPECT_GT(1e3 * c.perimeter_m, section_perimeter_mm + 50.0) << r.output;
  // and the hand plane lies 14.9 mm below its centre of mass (the scan's own frame)
  EXPECT_NEAR(number_after(r.output, "hand plane z = 0: "), -14.9, 0.05) << r.output;
  // its principal axes are the file's x (196 mm long), y and z (38 mm): the suggested turn takes
  // x to -z (z by -90° sends x to -y, then x by 90° sends -y to -z), z to -y and y to x
  EXPECT_NE(r.output.find("principal axes, as they are turned to y, x, z [extent mm: direction]: 37.5:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the shortest vertical: --rotate z:-90.00 --rotate x:90.00\n"), std::string::npos) << r.output;
  const std::string text = read_file(out);
  EXPECT_NE(text.find("shape: mesh"), std::string::npos) << text;
  EXPECT_NE(text.find("mass_kg: 0.066"), std::string::npos) << text;
  std::filesystem::remove_all(dir);
}

// --rotate and --origin: the foam brick turned end-on (its long axis along z) has the square
// section of objects/ycb/foam_brick_end_on.yaml; the written file holds the rotations and origin,
// loads, and gives the contour the report printed. A malformed --rotate is a usage error (exit 2).
TEST(ImportMeshCommand, RotationsAndOriginAreAppliedReportedAndWritten) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("haptex_import_rot_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const std::string out = (dir / "brick.yaml").string();
  const std::string mesh = kYcb + "/YcbFoamBrick/textured_simple_reoriented.obj";
  const CommandResult r = run_command(kHaptex + " import-mesh " + mesh +
                                      " --rotate z:-70.3 --rotate y:-90 --origin centroid --mass 0.028 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // the hand plane goes through the centre of mass, and the section is the brick's 53 x 53 mm end
  EXPECT_NEAR(number_after(r.output, "hand plane z = 0: "), 0.0, 0.05) << r.output;
  const std::string text = read_file(out);
  EXPECT_NE(text.find("- {axis: z, angle_deg: -70.3}\n    - {axis: y, angle_deg: -90}"), std::string::npos) << text;
  EXPECT_NE(text.find("origin: centroid"), std::string::npos) << text;
  ObjectConfig o;
  o.shape = ObjectShape::mesh;
  o.mesh.file = mesh;
  o.mesh.rotations = {{Axis3::z, -70.3}, {Axis3::y, -90.0}};
  o.mesh.origin = MeshOrigin::centroid;
  o.mass_kg = 0.028;
  const TrueContour c = true_contour(o, 2e-4);
  EXPECT_NEAR(number_after(r.output, "|z| <= 8 mm): perimeter "), 1e3 * c.perimeter_m, 0.05) << r.output;
  double x_lo = 1.0, x_hi = -1.0, y_lo = 1.0, y_hi = -1.0;
  for (const Vec2& p : c.points_O) {
    x_lo = std::min(x_lo, p.x), x_hi = std::max(x_hi, p.x), y_lo = std::min(y_lo, p.y), y_hi = std::max(y_hi, p.y);
  }
  EXPECT_NEAR(x_hi - x_lo, 0.053, 0.002);  // the brick is 50 x 75 x 50 mm nominal, its scan 53 x 78 x 54
  EXPECT_NEAR(y_hi - y_lo, 0.053, 0.002);
  for (const std::string bad : {"w:10", "z", "z:", "z:abc", "z:400", "z:10deg"}) {
    const CommandResult b = run_command(kHaptex + " import-mesh " + mesh + " --rotate " + bad + " --out " + out + "_bad");
    EXPECT_EQ(b.exit_code, 2) << bad << ": " << b.output;
    EXPECT_NE(b.output.find("--rotate " + bad + ": allowed AXIS:DEG"), std::string::npos) << b.output;
  }
  const CommandResult b = run_command(kHaptex + " import-mesh " + mesh + " --origin middle --out " + out + "_bad");
  EXPECT_EQ(b.exit_code, 2) << b.output;
  EXPECT_NE(b.output.find("--origin middle: allowed file, centroid, bounds_centre"), std::string::npos) << b.output;
  EXPECT_FALSE(std::filesystem::exists(out + "_bad"));
  std::filesystem::remove_all(dir);
}

// The report compares the collision surface with the true contour over the pads' slab. The
// mustard bottle tapers along its length: its shipped V-HACD pieces (4, of 13-16 vertices) stand
// out of and sink into the scan by more than 2 mm where the pads touch, one hull stands 4 mm out;
// --collision slabs (one hull per slab along z) follows it within 0.2 mm, and is written.
TEST(ImportMeshCommand, ReportsHowFarTheCollisionSurfaceIsFromTheTruth) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("haptex_import_slabs_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const std::string out = (dir / "bottle.yaml").string();
  const std::string folder = kYcb + "/YcbMustardBottle";
  const std::string label = "collision surface against the true contour over the pads' slab: mean ";
  auto report = [&](const std::string& collision) {
    const CommandResult r = run_command(kHaptex + " import-mesh " + folder + "/textured_simple_reoriented.obj --collision " +
                                        collision + " --mass 0.603 --out " + out);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const size_t at = r.output.find(label);
    EXPECT_NE(at, std::string::npos) << r.output;
    const std::string line = at == std::string::npos ? "" : r.output.substr(at, r.output.find('\n', at) - at);
    return std::make_tuple(number_after(line, "up to "), number_after(line, "mm inside and "), line, r.output);
  };
  const auto [vhacd_inside, vhacd_outside, vhacd_line, vhacd_out] = report("file:" + folder + "/collision_vhacd.obj");
  EXPECT_GT(vhacd_inside, 2.0) << vhacd_line;
  EXPECT_GT(vhacd_outside, 2.0) << vhacd_line;
  const auto [hull_inside, hull_outside, hull_line, hull_out] = report("hull");
  EXPECT_GT(hull_outside, 3.0) << hull_line;
  const auto [slab_inside, slab_outside, slab_line, slab_out] = report("slabs");
  EXPECT_LT(slab_inside, 0.2) << slab_line;
  EXPECT_LT(slab_outside, 0.2) << slab_line;
  EXPECT_NE(slab_out.find("convex slabs along z"), std::string::npos) << slab_out;
  EXPECT_NE(read_file(out).find("collision: \"slabs\""), std::string::npos) << read_file(out);
  std::filesystem::remove_all(dir);
}

TEST(ImportMeshCommand, AnUnusableFileIsExitFourNamingItAndWritesNothing) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("haptex_import_bad_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string bad = (dir / "garbage.stl").string();
  {
    std::ofstream f(bad, std::ios::binary);
    f << "solid x\n  facet normal nan nan nan\n  this is not an STL\n";
  }
  const std::string out = (dir / "garbage.yaml").string();
  const CommandResult r = run_command(kHaptex + " import-mesh " + bad + " --out " + out);
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find(bad), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace haptex::test
