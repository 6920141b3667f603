#pragma once
// Geometry checks of triangle meshes on CGAL's Polygon_mesh_processing (internal, behind
// model_check): per mesh, degenerate and duplicated faces, closedness, the orientation of a closed
// mesh and self-intersections; between meshes, faces that cross.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pixsrp/geometry/shapes/triangle_mesh.h"
#include "pixsrp/vec.h"

namespace pixsrp::detail {

struct MeshFindings {
  std::size_t degenerateFaces = 0;  // collinear corners or a repeated vertex
  std::size_t duplicatedFaces = 0;  // the same three vertices (in any order) as an earlier face
  std::size_t boundaryEdges = 0;    // used by one face (an open mesh)
  std::size_t nonManifoldEdges = 0; // used by more than two faces
  std::size_t misWoundEdges = 0;    // whose two faces run the same way along them
  bool polygonMesh = false;         // a manifold, consistently oriented surface (CGAL's test)
  bool closed = false;
  bool inward = false;              // closed and oriented with its fronts inside
  std::size_t selfIntersections = -1;  // face pairs; -1 when not computed
};

/// `thorough` adds self-intersections (an AABB-tree pass, O(n log n)).
MeshFindings checkMesh(const TriangleMesh& mesh, bool thorough);

/// Face pairs of meshes a and b (in B) that cross: each has corners strictly on both sides of the
/// other's plane and the two triangles intersect (exact predicates). Faces that only touch, such as
/// a panel resting on a bus face, do not count.
std::size_t crossingFacePairs(const std::vector<Vec3>& aVertices, const std::vector<std::array<std::uint32_t, 3>>& aTriangles,
                              const std::vector<Vec3>& bVertices, const std::vector<std::array<std::uint32_t, 3>>& bTriangles);

}  // namespace pixsrp::detail
