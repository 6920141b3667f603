#pragma once
#include <string>
#include <vector>

#include "pixsrp/geometry/shapes/triangle_mesh.h"

namespace pixsrp {

/// Triangles read through assimp, with the name of each triangle's material in the file.
struct ImportedMesh {
  TriangleMesh mesh;                    // vertices in the file's own coordinates, welded by position
  std::vector<std::string> materialNames;
  std::vector<int> materialOfTriangle;  // index into materialNames
};

/// Reads any format assimp reads (OBJ, STL, PLY, glTF, ...); node transforms are applied,
/// polygons triangulated, nothing repaired or dropped. Throws std::runtime_error with assimp's
/// reason when the file cannot be read, or when it holds no triangles.
ImportedMesh importMesh(const std::string& path);

}  // namespace pixsrp
