#include "robot/mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <string>
#include <system_error>

namespace nesy::robot {
namespace {

// Appends the triangles of `node` and its children, each mesh moved by the node transforms
// above it (OBJ has none; COLLADA files from CAD tools often do).
void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, Mesh& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  aiMatrix3x3 rotation(transform);
  rotation.Inverse().Transpose();  // normals move with the inverse transpose
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    if (!mesh.HasNormals()) continue;  // lines and points: GenNormals leaves them without
    const auto first = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      aiVector3D n = rotation * mesh.mNormals[v];
      n.Normalize();
      out.vertices.emplace_back(p.x, p.y, p.z);
      out.normals.emplace_back(n.x, n.y, n.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // after Triangulate only points and lines remain
      out.triangles.push_back({first + face.mIndices[0], first + face.mIndices[1], first + face.mIndices[2]});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], transform, out);
}

}  // namespace

namespace detail {

Mesh read_mesh(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw RobotModelError("file not found");
  if (!std::filesystem::is_regular_file(file, ec)) throw RobotModelError("not a regular file");
  Assimp::Importer importer;
  // Points and lines are split off (SortByPType) and dropped: only triangles are a surface.
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_GenNormals |
                                                              aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    const std::string why = importer.GetErrorString();
    throw RobotModelError("cannot read mesh" + (why.empty() ? std::string() : ": " + why));
  }
  Mesh mesh;
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), mesh);
  if (mesh.triangles.empty()) throw RobotModelError("mesh has no triangles");
  return mesh;
}

}  // namespace detail

Mesh load_mesh(const std::filesystem::path& file) {
  try {
    return detail::read_mesh(file);
  } catch (const RobotModelError& e) {
    throw RobotModelError(file.string() + ": " + e.what());
  }
}

}  // namespace nesy::robot
