// load_mesh(): untrusted mesh files through assimp, behind two walls (see mesh.h).
#include "geometry/mesh.h"

#include "core/errors.h"
#include "geometry/assimp_includes.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace haptex {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const std::string& file, const std::string& what) {
  throw InputError(file + ": " + what);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The canonical form of `p` (symlinks resolved as far as the path exists).
fs::path canonical_of(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  if (ec) return fs::absolute(p).lexically_normal();
  return c;
}

bool inside(const fs::path& folder, const fs::path& p) {
  const fs::path c = canonical_of(p);
  auto f = folder.begin();
  auto q = c.begin();
  for (; f != folder.end(); ++f, ++q) {
    if (f->empty()) continue;  // a trailing separator
    if (q == c.end() || *f != *q) return false;
  }
  return true;
}

// A reference found in a mesh file: refused unless it stays inside the mesh's folder.
void check_reference(const std::string& file, const fs::path& folder, const std::string& kind,
                     const std::string& ref) {
  if (ref.empty()) return;
  const fs::path r(ref);
  if (r.is_absolute() || !inside(folder, folder / r))
    refuse(file, kind + " '" + ref + "' points outside the mesh's folder " + folder.string() +
                     "; allowed: files in that folder or below it (refused before reading)");
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// OBJ: `mtllib` references; a missing library (or its textures) is only a warning.
void scan_obj(const std::string& file, const fs::path& folder, const std::string& text,
              const MeshLimits& limits, std::vector<std::string>& warnings) {
  std::istringstream lines(text);
  std::string line;
  size_t faces = 0;
  while (std::getline(lines, line)) {
    size_t i = 0;
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (line.compare(i, 2, "f ") == 0 || line.compare(i, 2, "f\t") == 0) {
      ++faces;
      continue;
    }
    if (line.compare(i, 6, "mtllib") != 0) continue;
    std::istringstream names(line.substr(i + 6));
    std::string name;
    while (names >> name) {
      if (!name.empty() && name.back() == '\r') name.pop_back();
      check_reference(file, folder, "material library (mtllib)", name);
      std::error_code ec;
      const fs::path lib = folder / name;
      if (!fs::is_regular_file(lib, ec)) {
        warnings.push_back(file + ": material library " + name + " not found; materials and textures ignored");
        continue;
      }
      // textures named by the library must stay inside too (assimp's OBJ loader opens the
      // library; textures are not read by this import, but say when they are missing)
      std::istringstream mtl(read_all(lib));
      std::string ml;
      while (std::getline(mtl, ml)) {
        std::istringstream words(ml);
        std::string key;
        words >> key;
        if (key.rfind("map_", 0) != 0 && key != "bump" && key != "disp" && key != "decal" && key != "refl")
          continue;
        std::string tex, w;
        while (words >> w) tex = w;  // the last word is the file (options come first)
        if (!tex.empty() && tex.back() == '\r') tex.pop_back();
        check_reference(file, folder, "texture in " + name, tex);
        if (!tex.empty() && !fs::exists(folder / tex, ec))
          warnings.push_back(file + ": texture " + tex + " (in " + name + ") not found; ignored");
      }
    }
  }
  // a face line may hold a polygon: triangles >= faces
  if (faces > limits.max_triangles)
    refuse(file, std::to_string(faces) + " faces; allowed at most " + std::to_string(limits.max_triangles));
}

// glTF JSON (or the JSON chunk of a .glb): every "uri" must be a data: URI or inside the folder.
void scan_gltf(const std::string& file, const fs::path& folder, const std::string& text) {
  size_t pos = 0;
  while ((pos = text.find("\"uri\"", pos)) != std::string::npos) {
    pos += 5;
    size_t i = pos;
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i >= text.size() || text[i] != ':') continue;
    ++i;
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i >= text.size() || text[i] != '"') continue;
    const size_t end = text.find('"', i + 1);
    if (end == std::string::npos) refuse(file, "unterminated \"uri\" string");
    const std::string uri = text.substr(i + 1, end - i - 1);
    if (uri.rfind("data:", 0) == 0) continue;
    if (uri.find("://") != std::string::npos || uri.find('%') != std::string::npos ||
        uri.find('\\') != std::string::npos)
      refuse(file, "glTF uri '" + uri.substr(0, 200) +
                       "' is not a plain relative file name; allowed: data: URIs or files in the mesh's folder");
    check_reference(file, folder, "glTF uri", uri);
  }
}

void scan_stl(const std::string& file, const std::string& text, const MeshLimits& limits) {
  const bool ascii = text.size() >= 5 && text.compare(0, 5, "solid") == 0 &&
                     text.find("facet", 0) != std::string::npos;
  if (ascii) {
    size_t facets = 0;
    for (size_t p = 0; (p = text.find("facet normal", p)) != std::string::npos; p += 12) ++facets;
    if (facets > limits.max_triangles)
      refuse(file, std::to_string(facets) + " triangles; allowed at most " + std::to_string(limits.max_triangles));
    size_t ends = 0;
    for (size_t p = 0; (p = text.find("endfacet", p)) != std::string::npos; p += 8) ++ends;
    const size_t last = text.find_last_not_of(" \t\r\n");
    const size_t endsolid = text.rfind("endsolid");
    const bool terminated = endsolid != std::string::npos && text.find('\n', endsolid) >= last;
    if (ends != facets || !terminated)
      refuse(file, "ASCII STL is truncated: " + std::to_string(facets) + " facets begun, " + std::to_string(ends) +
                       " ended" + (terminated ? "" : ", no final endsolid line"));
    return;
  }
  if (text.size() < 84) refuse(file, "not an ASCII STL and too short for a binary STL header (truncated?)");
  uint32_t n = 0;
  std::memcpy(&n, text.data() + 80, 4);
  if (n > limits.max_triangles)
    refuse(file, "binary STL header says " + std::to_string(n) + " triangles; allowed at most " +
                     std::to_string(limits.max_triangles));
  const uint64_t need = 84ull + 50ull * n;
  if (text.size() < need)
    refuse(file, "binary STL is truncated: the header says " + std::to_string(n) + " triangles (" +
                     std::to_string(need) + " bytes), the file has " + std::to_string(text.size()) + " bytes");
}

void scan_ply(const std::string& file, const std::string& text, const MeshLimits& limits) {
  const size_t end = text.find("end_header");
  const std::string header = text.substr(0, end == std::string::npos ? std::min<size_t>(text.size(), 4096) : end);
  std::istringstream lines(header);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream w(line);
    std::string a, b;
    double count = 0;
    if (w >> a >> b >> count && a == "element" && (b == "face" || b == "vertex") &&
        count > static_cast<double>(3 * limits.max_triangles))
      refuse(file, "PLY header declares " + std::to_string(static_cast<uint64_t>(count)) + " " + b +
                       " elements; allowed at most " + std::to_string(limits.max_triangles) + " triangles");
  }
}

// The second wall: assimp may open only files inside the mesh's folder.
class FolderIOSystem : public Assimp::DefaultIOSystem {
 public:
  explicit FolderIOSystem(fs::path folder) : folder_(std::move(folder)) {}
  bool Exists(const char* file) const override {
    if (!allowed(file)) return false;
    return Assimp::DefaultIOSystem::Exists(file);
  }
  Assimp::IOStream* Open(const char* file, const char* mode = "rb") override {
    if (!allowed(file)) {
      refused_.push_back(file);
      return nullptr;
    }
    if (std::strchr(mode, 'w') || std::strchr(mode, 'a') || std::strchr(mode, '+')) return nullptr;
    return Assimp::DefaultIOSystem::Open(file, mode);
  }
  const std::vector<std::string>& refused() const { return refused_; }

 private:
  bool allowed(const char* file) const { return file && *file && inside(folder_, fs::path(file)); }
  fs::path folder_;
  mutable std::vector<std::string> refused_;
};

void append_node(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, double scale,
                 std::vector<TriangleMesh>& pieces) {
  const aiMatrix4x4 m = parent * node.mTransformation;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh* mesh = scene.mMeshes[node.mMeshes[k]];
    if (!mesh || !mesh->HasFaces() || !mesh->HasPositions()) continue;
    TriangleMesh piece;
    piece.vertices.reserve(mesh->mNumVertices);
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiVector3D p = m * mesh->mVertices[i];
      piece.vertices.push_back({scale * static_cast<double>(p.x), scale * static_cast<double>(p.y),
                                scale * static_cast<double>(p.z)});
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines (after triangulation)
      bool ok = true;
      for (unsigned j = 0; j < 3; ++j) ok = ok && face.mIndices[j] < mesh->mNumVertices;
      if (!ok) continue;
      piece.triangles.push_back({face.mIndices[0], face.mIndices[1], face.mIndices[2]});
    }
    if (!piece.triangles.empty()) pieces.push_back(std::move(piece));
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    if (node.mChildren[c]) append_node(scene, *node.mChildren[c], m, scale, pieces);
}

}  // namespace

LoadedMesh load_mesh(const std::string& path, double scale, const MeshLimits& limits) {
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw std::invalid_argument("load_mesh: scale must be > 0 (got " + std::to_string(scale) + ")");
  const std::string& file = path;
  std::error_code ec;
  if (!fs::exists(path, ec)) refuse(file, "mesh file not found");
  if (!fs::is_regular_file(path, ec)) refuse(file, "not a regular file");
  const uint64_t size = fs::file_size(path, ec);
  if (ec) refuse(file, "cannot read its size (" + ec.message() + ")");
  if (size == 0) refuse(file, "the mesh file is empty");
  if (size > limits.max_file_bytes)
    refuse(file, std::to_string(size) + " bytes; allowed at most " + std::to_string(limits.max_file_bytes) +
                     " bytes (" + std::to_string(limits.max_file_bytes >> 20) + " MiB)");
  const std::string ext = lower(fs::path(path).extension().string());
  static const char* const kAllowed[] = {".stl", ".obj", ".ply", ".off", ".gltf", ".glb"};
  if (std::find_if(std::begin(kAllowed), std::end(kAllowed), [&](const char* e) { return ext == e; }) ==
      std::end(kAllowed))
    refuse(file, "unsupported mesh format '" + ext + "'; allowed: .stl .obj .ply .off .gltf .glb");

  const fs::path folder = canonical_of(fs::path(path).parent_path().empty() ? fs::path(".")
                                                                              : fs::path(path).parent_path());
  LoadedMesh out;
  out.path = path;

  // ---- wall 1: read the references before assimp does
  {
    const std::string text = read_all(path);
    if (text.size() != size) refuse(file, "cannot read the file");
    if (ext == ".obj") scan_obj(file, folder, text, limits, out.warnings);
    else if (ext == ".gltf" || ext == ".glb") scan_gltf(file, folder, text);
    else if (ext == ".stl") scan_stl(file, text, limits);
    else if (ext == ".ply") scan_ply(file, text, limits);
  }

  // ---- wall 2: assimp reads through an IOSystem confined to the folder
  Assimp::Importer importer;
  auto* io = new FolderIOSystem(folder);
  importer.SetIOHandler(io);  // the importer owns it
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_ValidateDataStructure | aiProcess_FindInvalidData;
  const aiScene* scene = importer.ReadFile(path, flags);
  for (const std::string& r : io->refused())
    if (canonical_of(r) != canonical_of(path))
      out.warnings.push_back(file + ": refused to open " + r + " (outside the mesh's folder)");
  if (!scene) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "unknown error";
    refuse(file, "cannot read the mesh: " + why);
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || scene->mNumMeshes == 0 || !scene->mRootNode)
    refuse(file, "the file holds no triangle mesh");

  std::vector<TriangleMesh> pieces;
  append_node(*scene, *scene->mRootNode, aiMatrix4x4(), scale, pieces);
  size_t triangles = 0;
  for (const TriangleMesh& p : pieces) triangles += p.triangles.size();
  if (triangles == 0) refuse(file, "the file holds no triangles");
  if (triangles > limits.max_triangles)
    refuse(file, std::to_string(triangles) + " triangles; allowed at most " + std::to_string(limits.max_triangles));
  for (const TriangleMesh& p : pieces) {
    for (const Vec3& v : p.vertices) {
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        refuse(file, "a vertex coordinate is not finite (NaN or inf)");
      const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
      if (m > limits.max_abs_coordinate_m) {
        std::ostringstream s;
        s << "a vertex coordinate of " << m << " m (after scale " << scale << ") is absurd; allowed |x|, |y|, |z| <= "
          << limits.max_abs_coordinate_m << " m (wrong units? try scale 0.001 for mm)";
        refuse(file, s.str());
      }
    }
  }
  TriangleMesh all;
  for (TriangleMesh& p : pieces) {
    const uint32_t base = static_cast<uint32_t>(all.vertices.size());
    all.vertices.insert(all.vertices.end(), p.vertices.begin(), p.vertices.end());
    for (const auto& t : p.triangles) all.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    p = weld_vertices(p);
  }
  out.mesh = weld_vertices(all);
  out.pieces = std::move(pieces);
  return out;
}

LoadedMesh load_placed_mesh(const std::string& path, double scale, const std::vector<MeshRotation>& rotations,
                            MeshOrigin origin, MeshPlacement* X_OM) {
  LoadedMesh mesh = load_mesh(path, scale);
  MeshPlacement X;
  try {
    X = mesh_placement(mesh.mesh, rotations, origin);
  } catch (const std::invalid_argument& e) {
    throw InputError(path + ": the centroid origin: " + e.what() + "; allowed: origin file or bounds_centre");
  }
  place_mesh(mesh, X);
  if (X_OM) *X_OM = X;
  return mesh;
}

}  // namespace haptex
