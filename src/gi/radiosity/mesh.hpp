// The radiosity mesh: scene surfaces cut into patches (the shooters and
// gatherers of the solvers) and each patch into elements (the receivers
// whose radiosities are displayed) — the two-level "substructuring" of
// Cohen, Greenberg, Immel & Brock, "An Efficient Radiosity Approach for
// Realistic Image Synthesis" (IEEE CG&A 1986). Elements split further,
// four ways at their edge midpoints, where the solution is steep
// (adaptive subdivision, solver.hpp refine_elements).
//
// Consumes: world-space triangles with per-vertex normals and a material
//   index each (emission as radiance of the front face, reflectivity ρ),
//   and MeshOptions (target patch and element sizes).
// Produces: RadiosityMesh — shared (welded) vertices, patches and the
//   element quadtrees under them; every triangle keeps the input's
//   counter-clockwise winding, its normal is its front.
//
// Patches are one-sided: light reaches a patch on its front (normal) side
// only, as in the classic formulation. Vertices are welded where positions
// coincide and normals agree within about 25°, so a crease (a wall meeting
// the floor) keeps one vertex per side and colours do not bleed across it.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "core/vec.hpp"

namespace candela::gi::radiosity {

inline constexpr uint32_t kNone = 0xffffffffu;

struct SurfaceMaterial {
  Vec3 emission{};      // radiance leaving the front face (the scene's emission)
  Vec3 reflectivity{};  // diffuse reflectance ρ in [0, 1) per channel
};

struct InputTriangle {
  std::array<Vec3, 3> positions;
  std::array<Vec3, 3> normals;  // shading normals; only their welding matters here
  uint32_t material = 0;
};

struct MeshOptions {
  float patch_size = 0.0f;    // longest patch edge; 0: the scene's diagonal / 8
  float element_size = 0.0f;  // longest element edge; 0: patch_size / 2
  int max_patch_split = 64;   // at most 64 × 64 patches per input triangle
  // Sizes that would make more elements grow (× 1.5 at a time) until the
  // mesh fits (RadiosityMesh::patch_size says what was used).
  size_t max_elements = 4'000'000;
};

struct Vertex {
  Vec3 position;
  Vec3 normal;
};

struct Element {
  std::array<uint32_t, 3> vertices{};
  uint32_t patch = kNone;
  Vec3 centre{}, normal{};
  float area = 0.0f;
  Vec3 radiosity{};  // radiance (radiosity / π), total
  Vec3 direct{};     // of which reflected straight from point, spot and directional lights
  int level = 0;     // quadtree depth below the patch's first elements
  std::array<uint32_t, 4> children{kNone, kNone, kNone, kNone};
  bool leaf() const { return children[0] == kNone; }
};

struct Patch {
  std::array<uint32_t, 3> vertices{};
  Vec3 centre{}, normal{};
  float area = 0.0f;
  uint32_t material = 0;
  Vec3 emission{}, reflectivity{};
  Vec3 radiosity{};  // total radiance: emission + gathered / shot light
  Vec3 unshot{};     // progressive refinement: radiance received, not yet shot
  Vec3 direct{};     // reflected from point, spot and directional lights (its leaves' area mean)
  std::vector<uint32_t> elements;  // its top-level elements (quadtree roots)
};

// A position's cell in a grid of `cell`-sized cubes, and its hash: the
// spatial index of the vertex welder and of the display mesh's edge search.
struct GridCell {
  int64_t x, y, z;
  bool operator==(const GridCell&) const = default;
};
struct GridCellHash {
  size_t operator()(const GridCell& k) const {
    return static_cast<size_t>(k.x * 73856093 ^ k.y * 19349663 ^ k.z * 83492791);
  }
};
GridCell grid_cell(Vec3 p, float cell);

// Vertices by position (quantised, neighbouring cells searched) and normal.
class VertexWelder {
 public:
  explicit VertexWelder(float quantum = 1e-4f) : quantum_(quantum) {}
  uint32_t weld(std::vector<Vertex>& vertices, Vec3 position, Vec3 normal);

 private:
  using Key = GridCell;
  using KeyHash = GridCellHash;
  Key key_of(Vec3 p) const { return grid_cell(p, quantum_); }
  float quantum_;
  std::unordered_map<Key, std::vector<uint32_t>, KeyHash> cells_;
};

struct RadiosityMesh {
  std::vector<Vertex> vertices;
  std::vector<Patch> patches;
  std::vector<Element> elements;  // every element, inner quadtree nodes too
  std::vector<SurfaceMaterial> materials;
  VertexWelder welder;
  float scene_size = 1.0f;                       // bounding-box diagonal
  float patch_size = 0.0f, element_size = 0.0f;  // the sizes used (MeshOptions::max_elements)
};

// Input triangles with a non-finite vertex or (near) zero area are skipped;
// materials index into `materials` (out-of-range indices: material 0, or a
// black non-emitter when there is none).
RadiosityMesh build_mesh(std::span<const InputTriangle> triangles,
                         std::span<const SurfaceMaterial> materials, const MeshOptions& options);

// Splits a leaf element into four at its edge midpoints (welded, so
// neighbours that split later share them); the children inherit its
// radiosity. Returns false (nothing done) for an inner element.
bool split_element(RadiosityMesh& mesh, uint32_t element);

// The leaf elements, in index order.
std::vector<uint32_t> leaf_elements(const RadiosityMesh& mesh);

// The leaves under one patch.
void patch_leaves(const RadiosityMesh& mesh, uint32_t patch, std::vector<uint32_t>& out);

// Emitted power Σ E·A over the patches (radiance × area; × π for watts).
Vec3 emitted_power(const RadiosityMesh& mesh);

}  // namespace candela::gi::radiosity
