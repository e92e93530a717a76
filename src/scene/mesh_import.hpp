// Triangle meshes from files: Wavefront OBJ with its MTL materials, read by
// tinyobjloader (polygons triangulated as fans), and glTF 2.0 (.gltf, .glb)
// read by tinygltf (gltf_import.cpp: the default scene's nodes and their
// transforms baked into the vertices, base colour and metallic-roughness
// approximated as Phong, KHR_lights_punctual lights).
//
// Consumes: the path of an .obj file (its mtllib files are looked up beside it).
// Produces: one part per material the file uses: an unwelded geom::Mesh in
//   the file's coordinates (per-vertex normals from the file, or the face
//   normal where a face gives none) and the material, MTL mapped onto
//   OpenGL's terms: Ka → ambient, Kd → diffuse, Ks → specular, Ke →
//   emission, Ns → shininess, Ni → ior, d → opacity (diffuse alpha) and
//   transmittance 1 − d. Faces without a material get default_material().
// Errors (with the file and line): a missing or unreadable file, files over
//   kMaxMeshFileBytes, face indices that are zero or out of range, vertex
//   coordinates that are not finite numbers, and tinyobjloader's own errors.
//   Unknown statements and missing MTL files are warnings.
#pragma once

#include <string>
#include <vector>

#include "core/result.hpp"
#include "geom/mesh.hpp"
#include "scene/scene.hpp"

namespace candela::scene {

inline constexpr size_t kMaxMeshFileBytes = 256u << 20;

struct ImportedPart {
  std::string name;  // the material's name
  geom::Mesh mesh;
  Material material;
};

struct ImportedMesh {
  std::vector<ImportedPart> parts;
  std::vector<Light> lights;  // glTF KHR_lights_punctual, in the file's coordinates
  std::vector<std::string> warnings;
};

// By extension: .obj, .gltf or .glb.
Result<ImportedMesh> import_mesh_file(const std::string& path);

Result<ImportedMesh> import_obj(const std::string& path);
Result<ImportedMesh> import_gltf(const std::string& path);

// Checks the OBJ text line by line for what tinyobjloader would accept
// silently or misread: indices 0 or beyond the vertices defined so far, and
// non-finite coordinates. An Error names `source` and the line.
Status validate_obj_text(const std::string& text, const std::string& source);

}  // namespace candela::scene
