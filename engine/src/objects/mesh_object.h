// Internal to engine/src/objects/: objects with mesh geometry (ObjectShape::mesh), through the
// geometry module's public header (no assimp here).
#pragma once

#include "objects/objects.h"

#include <string>
#include <vector>

namespace haptex::objects_internal {

// Problems of the mesh keys, "object.mesh...: what; allowed" (empty when fine).
std::vector<std::string> validate_mesh(const ObjectConfig& object);

// @throws InputError naming the file when a mesh cannot be read or is unusable (no volume, does
// not cross the plane z = 0).
ObjectGeometry build_mesh_geometry(const ObjectConfig& object);
TrueContour mesh_true_contour(const ObjectConfig& object, double spacing_m);

}  // namespace haptex::objects_internal
