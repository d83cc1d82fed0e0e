// Importing mesh files: good files, the YCB scans, and untrusted input (each refusal names the file).
#include "geometry/mesh.h"

#include "core/errors.h"
#include "engine/geometry/mesh_test_util.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

namespace haptex {
namespace {

using test::ScratchDir;
using test::translated;
using ::testing::HasSubstr;
using ::testing::StartsWith;

// The InputError message of load_mesh(path), or "" if it loaded.
std::string refusal(const std::string& path, double scale = 1.0, const MeshLimits& limits = {}) {
  try {
    (void)load_mesh(path, scale, limits);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshImport, ObjCubeWeldsAndScales) {
  ScratchDir dir("obj");
  const std::string path = dir.write("cube.obj", to_obj({make_box_mesh(10, 10, 10)}));
  const LoadedMesh m = load_mesh(path, 0.001);  // a file in mm
  EXPECT_EQ(m.mesh.vertices.size(), 8u);
  EXPECT_EQ(m.mesh.triangles.size(), 12u);
  EXPECT_NEAR(mesh_mass_properties(m.mesh).volume_m3, 8e-6, 1e-18);
  EXPECT_TRUE(inspect_mesh(m.mesh).closed);
  EXPECT_TRUE(m.warnings.empty());
}

TEST(MeshImport, ObjObjectsArePieces) {
  ScratchDir dir("pieces");
  const std::string path =
      dir.write("two.obj", to_obj({make_box_mesh(0.01, 0.01, 0.01), translated(make_box_mesh(0.01, 0.01, 0.01), 0.03, 0, 0)}));
  const LoadedMesh m = load_mesh(path, 1.0);
  ASSERT_EQ(m.pieces.size(), 2u);
  EXPECT_EQ(m.pieces[0].vertices.size(), 8u);
  EXPECT_NEAR(mesh_mass_properties(m.pieces[1]).com_m.x, 0.03, 1e-8);  // assimp reads floats
}

TEST(MeshImport, AsciiAndBinaryStl) {
  ScratchDir dir("stl");
  const TriangleMesh box = make_box_mesh(0.01, 0.02, 0.03);
  std::string ascii = "solid box\n";
  std::string binary(80, ' ');
  const uint32_t n = static_cast<uint32_t>(box.triangles.size());
  binary.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : box.triangles) {
    ascii += " facet normal 0 0 0\n  outer loop\n";
    float rec[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = box.vertices[t[static_cast<size_t>(k)]];
      ascii += "   vertex " + std::to_string(v.x) + " " + std::to_string(v.y) + " " + std::to_string(v.z) + "\n";
      rec[3 + 3 * k] = static_cast<float>(v.x);
      rec[4 + 3 * k] = static_cast<float>(v.y);
      rec[5 + 3 * k] = static_cast<float>(v.z);
    }
    ascii += "  endloop\n endfacet\n";
    binary.append(reinterpret_cast<const char*>(rec), sizeof rec);
    binary.append(2, '\0');
  }
  ascii += "endsolid box\n";
  for (const std::string& path : {dir.write("a.stl", ascii), dir.write("b.stl", binary)}) {
    const LoadedMesh m = load_mesh(path, 1.0);
    EXPECT_EQ(m.mesh.vertices.size(), 8u) << path;
    EXPECT_TRUE(inspect_mesh(m.mesh).closed) << path;
    EXPECT_NEAR(mesh_mass_properties(m.mesh).volume_m3, 0.02 * 0.04 * 0.06, 1e-9) << path;
  }
  // truncated: binary cut in the middle of a triangle, ASCII cut in the middle of a number
  const std::string bin_cut = dir.write("bin_cut.stl", binary.substr(0, binary.size() - 30));
  EXPECT_THAT(refusal(bin_cut), StartsWith(bin_cut + ": binary STL is truncated"));
  const std::string ascii_cut = dir.write("ascii_cut.stl", ascii.substr(0, ascii.size() / 2 - 3));
  const std::string why = refusal(ascii_cut);
  EXPECT_THAT(why, StartsWith(ascii_cut + ": ")) << why;
}

TEST(MeshImportRefuses, EmptyFile) {
  ScratchDir dir("empty");
  const std::string p = dir.write("empty.obj", "");
  EXPECT_EQ(refusal(p), p + ": the mesh file is empty");
}

TEST(MeshImportRefuses, MissingFileAndUnknownFormat) {
  ScratchDir dir("missing");
  EXPECT_EQ(refusal(dir.str() + "/nope.stl"), dir.str() + "/nope.stl: mesh file not found");
  const std::string p = dir.write("x.blend", "BLENDER");
  EXPECT_THAT(refusal(p), StartsWith(p + ": unsupported mesh format '.blend'"));
}

TEST(MeshImportRefuses, GarbageBytes) {
  ScratchDir dir("garbage");
  std::mt19937 rng(7);
  std::string bytes(4096, '\0');
  for (char& c : bytes) c = static_cast<char>(rng() & 0xff);
  for (const char* name : {"g.stl", "g.obj", "g.ply", "g.off", "g.glb", "g.gltf"}) {
    const std::string p = dir.write(name, bytes);
    const std::string why = refusal(p);
    EXPECT_THAT(why, StartsWith(p + ": ")) << name;
  }
}

TEST(MeshImportRefuses, ObjIndexOutOfRange) {
  ScratchDir dir("index");
  const std::string p = dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  EXPECT_THAT(refusal(p), StartsWith(p + ": cannot read the mesh: OBJ: vertex index out of range"));
}

TEST(MeshImportRefuses, NonFiniteVertices) {
  ScratchDir dir("nan");
  std::string obj = to_obj({make_box_mesh(0.01, 0.01, 0.01)});
  const std::string nan_obj = "v nan 0 0\n" + obj + "f 1 2 3\n";
  const std::string p = dir.write("nan.obj", nan_obj);
  const std::string why = refusal(p);
  EXPECT_THAT(why, StartsWith(p + ": ")) << why;
  const std::string q = dir.write("inf.obj", "v 1e999 0 0\n" + obj + "f 1 2 3\n");
  EXPECT_THAT(refusal(q), StartsWith(q + ": ")) << refusal(q);
}

TEST(MeshImportRefuses, AbsurdCoordinates) {
  ScratchDir dir("huge");
  const std::string p = dir.write("huge.obj", to_obj({make_box_mesh(20, 20, 20)}));  // 20 m
  EXPECT_THAT(refusal(p), AllOf(StartsWith(p + ": a vertex coordinate of 20 m"), HasSubstr("scale 0.001")));
  EXPECT_EQ(refusal(p, 0.001), "");  // the same file read as mm
}

TEST(MeshImportRefuses, TooManyTrianglesOrBytes) {
  ScratchDir dir("limits");
  const std::string p = dir.write("sphere.obj", to_obj({make_icosphere(0.02, 3)}));
  MeshLimits small;
  small.max_triangles = 1000;
  EXPECT_THAT(refusal(p, 1.0, small), StartsWith(p + ": 1280 faces; allowed at most 1000"));
  small = {};
  small.max_file_bytes = 1000;
  EXPECT_THAT(refusal(p, 1.0, small), AllOf(StartsWith(p + ": "), HasSubstr("bytes; allowed at most 1000 bytes")));
  // a binary STL whose header claims 100 M triangles is refused before assimp allocates anything
  std::string stl(80, ' ');
  const uint32_t n = 100'000'000;
  stl.append(reinterpret_cast<const char*>(&n), 4);
  stl.append(100, '\0');
  const std::string q = dir.write("liar.stl", stl);
  EXPECT_THAT(refusal(q), StartsWith(q + ": binary STL header says 100000000 triangles; allowed at most 2000000"));
}

TEST(MeshImportRefuses, ReferencesOutsideTheFolder) {
  ScratchDir dir("refs");
  dir.write("secret.mtl", "newmtl x\n");
  const std::string body = to_obj({make_box_mesh(0.01, 0.01, 0.01)});
  const std::string a = dir.write("sub/up.obj", "mtllib ../secret.mtl\n" + body);
  EXPECT_THAT(refusal(a), AllOf(StartsWith(a + ": material library (mtllib) '../secret.mtl' points outside"),
                                HasSubstr("refused before reading")));
  const std::string b = dir.write("sub/abs.obj", "mtllib /etc/passwd\n" + body);
  EXPECT_THAT(refusal(b), StartsWith(b + ": material library (mtllib) '/etc/passwd' points outside"));
  // a symlink inside the folder that leads out of it
  std::filesystem::create_symlink(dir.str() + "/secret.mtl", dir.str() + "/sub/link.mtl");
  const std::string c = dir.write("sub/link.obj", "mtllib link.mtl\n" + body);
  EXPECT_THAT(refusal(c), StartsWith(c + ": material library (mtllib) 'link.mtl' points outside"));
  // a texture named by a library inside the folder, pointing out
  dir.write("sub/tex.mtl", "newmtl m\nmap_Kd ../../etc/x.png\n");
  const std::string d = dir.write("sub/tex.obj", "mtllib tex.mtl\n" + body);
  EXPECT_THAT(refusal(d), StartsWith(d + ": texture in tex.mtl '../../etc/x.png' points outside"));
  // glTF buffers
  const std::string e = dir.write("sub/m.gltf", R"({"asset": {"version": "2.0"}, "buffers": [{"uri" : "../secret.bin", "byteLength": 4}]})");
  EXPECT_THAT(refusal(e), StartsWith(e + ": glTF uri '../secret.bin' points outside"));
  const std::string f = dir.write("sub/n.gltf", R"({"buffers": [{"uri": "file:///etc/passwd"}]})");
  EXPECT_THAT(refusal(f), StartsWith(f + ": glTF uri 'file:///etc/passwd' is not a plain relative file name"));
}

TEST(MeshImport, MissingMaterialLibraryIsAWarning) {
  ScratchDir dir("mtl");
  const std::string p = dir.write("m.obj", "mtllib gone.mtl\n" + to_obj({make_box_mesh(0.01, 0.01, 0.01)}));
  const LoadedMesh m = load_mesh(p, 1.0);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_EQ(m.warnings[0], p + ": material library gone.mtl not found; materials and textures ignored");
}

// ---- the YCB scans -------------------------------------------------------------------------------

std::string ycb(const std::string& object) {
  return std::string(HAPTEX_SOURCE_DIR) + "/../shared/testdata/meshes/ycb/" + object + "/";
}

double ycb_mass(const std::string& object) {
  std::ifstream in(ycb(object) + "mass.txt");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t q = text.find('"');
  return std::stod(text.substr(q + 1));
}

class YcbMesh : public ::testing::TestWithParam<const char*> {};

TEST_P(YcbMesh, ImportsWithPlausibleMassProperties) {
  const std::string name = GetParam();
  const std::string dir = ycb(name);
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no shared test data at " << dir;
  const LoadedMesh visual = load_mesh(dir + "textured_simple_reoriented.obj", 1.0);
  EXPECT_EQ(visual.warnings.size(), 1u);  // the .mtl is not shipped
  const MeshReport r = inspect_mesh(visual.mesh);
  const MeshMassProperties mp = mesh_mass_properties(visual.mesh);
  const double mass = ycb_mass(name);
  const double density = mass / mp.volume_m3;
  const LoadedMesh hull = load_mesh(dir + "collision_vhacd.obj", 1.0);
  double pieces_volume = 0.0;
  for (const TriangleMesh& p : hull.pieces) pieces_volume += mesh_mass_properties(p).volume_m3;
  const MeshSection s = slice_mesh(visual.mesh);
  RecordProperty("triangles", std::to_string(r.triangles));
  RecordProperty("closed", r.closed ? "yes" : "no");
  RecordProperty("boundary_edges", std::to_string(r.boundary_edges));
  RecordProperty("size_mm", std::to_string(1e3 * r.max_size_m()));
  RecordProperty("volume_cm3", std::to_string(1e6 * mp.volume_m3));
  RecordProperty("vhacd_pieces", std::to_string(hull.pieces.size()));
  RecordProperty("vhacd_volume_cm3", std::to_string(1e6 * pieces_volume));
  RecordProperty("density_kg_m3", std::to_string(density));
  RecordProperty("com_mm", std::to_string(1e3 * mp.com_m.x) + " " + std::to_string(1e3 * mp.com_m.y) + " " +
                               std::to_string(1e3 * mp.com_m.z));
  RecordProperty("izz_kg_m2", std::to_string(mass * mp.inertia_zz_per_kg_m2));
  RecordProperty("section_loops", std::to_string(s.loops.size()));
  EXPECT_GT(r.max_size_m(), 0.005);
  EXPECT_LT(r.max_size_m(), 0.3);
  EXPECT_GT(density, 20.0);     // foam brick
  EXPECT_LT(density, 3000.0);
  // the convex pieces cover about the same solid (they overlap a little, and V-HACD inflates)
  EXPECT_GT(pieces_volume, 0.8 * mp.volume_m3);
  EXPECT_LT(pieces_volume, 1.6 * mp.volume_m3);
  // I_zz between a thin ring and a point at the centre of mass, bounded by the extent
  const double half = 0.5 * std::max(r.max_m.x - r.min_m.x, r.max_m.y - r.min_m.y);
  EXPECT_GT(mp.inertia_zz_per_kg_m2, 0.0);
  EXPECT_LT(mp.inertia_zz_per_kg_m2, 2.0 * half * half);
  ASSERT_GE(s.loops.size(), 1u);
}

INSTANTIATE_TEST_SUITE_P(Ycb, YcbMesh,
                         ::testing::Values("YcbBanana", "YcbFoamBrick", "YcbMustardBottle", "YcbTomatoSoupCan"));

TEST(YcbSoupCan, SectionIsThe66mmCircle) {
  const std::string dir = ycb("YcbTomatoSoupCan");
  if (!std::filesystem::exists(dir)) GTEST_SKIP();
  const LoadedMesh visual = load_mesh(dir + "textured_simple_reoriented.obj", 1.0);
  const MeshSection s = slice_mesh(visual.mesh);
  const std::vector<Vec2>* outer = &s.loops.at(0);
  for (const auto& l : s.loops)
    if (std::abs(polygon_area(l)) > std::abs(polygon_area(*outer))) outer = &l;
  const SampledLoop c = resample_loop(*outer, 1e-4);
  const double r_area = std::sqrt(std::abs(polygon_area(*outer)) / kPi);
  double mean_k = 0.0;
  for (double k : c.curvature_1_m) mean_k += k / static_cast<double>(c.curvature_1_m.size());
  RecordProperty("radius_from_area_mm", std::to_string(1e3 * r_area));
  RecordProperty("radius_from_perimeter_mm", std::to_string(1e3 * c.perimeter_m / (2 * kPi)));
  RecordProperty("mean_curvature_radius_mm", std::to_string(1e3 / mean_k));
  EXPECT_NEAR(2 * r_area, 0.066, 0.003);
  EXPECT_NEAR(1.0 / mean_k, r_area, 0.1 * r_area);
}

}  // namespace
}  // namespace haptex
