// Private to engine/src/geometry/: the one place that includes assimp's headers (marked as a
// system header so the project's warning set does not apply to them).
#pragma once
#pragma GCC system_header

#include <assimp/DefaultIOSystem.h>
#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
