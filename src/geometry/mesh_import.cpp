#include "pixsrp/geometry/mesh_import.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <fmt/format.h>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "pixsrp/geometry/polygon.h"

namespace pixsrp {

ImportedMesh importMesh(const std::string& path) {
  Assimp::Importer importer;
  // No step that drops, merges or re-orients faces: a lost facet changes the answer. Polygons are
  // split into triangles here, not by assimp, so that a non-planar one is refused, not guessed at.
  const unsigned flags = aiProcess_PreTransformVertices;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode) {
    const std::string reason = importer.GetErrorString();
    // A file that parses but has no faces makes assimp report no meshes: say so plainly.
    if (reason.find("No output meshes") != std::string::npos || reason.find("no meshes") != std::string::npos)
      throw std::runtime_error("the mesh file holds no triangles (assimp: " + reason + ")");
    throw std::runtime_error(fmt::format("assimp cannot read it: {}", reason));
  }

  ImportedMesh out;
  for (unsigned m = 0; m < scene->mNumMaterials; ++m) out.materialNames.emplace_back(scene->mMaterials[m]->GetName().C_Str());

  // Weld vertices with identical positions so that edges are shared (STL repeats every corner).
  std::map<std::array<double, 3>, std::uint32_t> welded;
  auto vertexIndex = [&](const aiVector3D& v) {
    const std::array<double, 3> key{v.x, v.y, v.z};
    auto [it, inserted] = welded.try_emplace(key, static_cast<std::uint32_t>(out.mesh.vertices_m.size()));
    if (inserted) out.mesh.vertices_m.emplace_back(key[0], key[1], key[2]);
    return it->second;
  };
  std::size_t nonPlanar = 0, faceNumber = 0;
  std::string firstNonPlanar;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f, ++faceNumber) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices < 3) continue;  // points and lines carry no area
      std::vector<std::uint32_t> ids;
      for (unsigned k = 0; k < face.mNumIndices; ++k) ids.push_back(vertexIndex(mesh->mVertices[face.mIndices[k]]));
      std::vector<std::array<std::uint32_t, 3>> tris;
      if (ids.size() == 3) {
        tris.push_back({ids[0], ids[1], ids[2]});
      } else {
        std::vector<Vec3> corners;
        for (std::uint32_t id : ids) corners.push_back(out.mesh.vertices_m[id]);
        try {
          for (const auto& t : triangulatePolygon(corners)) tris.push_back({ids[t[0]], ids[t[1]], ids[t[2]]});
        } catch (const std::invalid_argument& e) {
          const std::string why = e.what();
          if (why.find("non-planar") != std::string::npos) {
            if (nonPlanar++ == 0) firstNonPlanar = fmt::format("face {}: {}", faceNumber + 1, why);
            continue;
          }
          // Repeated corners or no area: a fan, whose degenerate triangles pixsrp check reports.
          for (std::size_t k = 1; k + 1 < ids.size(); ++k) tris.push_back({ids[0], ids[k], ids[k + 1]});
        }
      }
      for (const auto& t : tris) {
        out.mesh.triangles.push_back(t);
        out.materialOfTriangle.push_back(static_cast<int>(mesh->mMaterialIndex));
      }
    }
  }
  if (nonPlanar)
    throw std::runtime_error(fmt::format("{} non-planar polygon face{} (split it into triangles, or flatten it); the first, {}", nonPlanar,
                                         nonPlanar > 1 ? "s" : "", firstNonPlanar));
  if (out.mesh.triangles.empty()) throw std::runtime_error("the mesh file holds no triangles");
  return out;
}

}  // namespace pixsrp
