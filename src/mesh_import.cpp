#include "pixsrp/mesh_import.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <fmt/format.h>
#include <map>
#include <stdexcept>

namespace pixsrp {

ImportedMesh importMesh(const std::string& path) {
  Assimp::Importer importer;
  // No step that drops, merges or re-orients faces: a lost facet changes the answer.
  const unsigned flags = aiProcess_Triangulate | aiProcess_PreTransformVertices;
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
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no area
      std::array<std::uint32_t, 3> tri{};
      for (int k = 0; k < 3; ++k) tri[k] = vertexIndex(mesh->mVertices[face.mIndices[k]]);
      out.mesh.triangles.push_back(tri);
      out.materialOfTriangle.push_back(static_cast<int>(mesh->mMaterialIndex));
    }
  }
  if (out.mesh.triangles.empty()) throw std::runtime_error("the mesh file holds no triangles");
  return out;
}

}  // namespace pixsrp
