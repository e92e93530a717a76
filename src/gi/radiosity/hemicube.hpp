// The hemicube of Cohen & Greenberg, "The Hemi-Cube: A Radiosity Solution
// for Complex Environments" (SIGGRAPH 1985): the form factors from a point
// to every surface it sees, by rendering the scene onto the five faces of
// a half cube over the point (the full top face, four half side faces) as
// an item buffer — each pixel holds the id of the nearest surface, found by
// Candela's own pipeline (clipping, z-buffer) — and summing each pixel's
// precomputed delta form factor into its surface's total:
//   top face (x, y, 1):   ΔF = ΔA / (π (x² + y² + 1)²)
//   side face (1, y, z):  ΔF = z ΔA / (π (1 + y² + z²)²)
// with ΔA = (2 / resolution)². The deltas are normalised to sum to one, so a
// closed environment keeps its energy exactly.
//
// Consumes: ItemTriangles (world-space triangles, each with the id of the
//   item it belongs to), a point with its unit normal, clip distances.
// Produces: per item id, F(dA → item) added into a caller's array.
//
// Each face draws only the triangles not wholly outside one of its frustum's
// side planes (culled on the CPU: most of a scene lies behind or beside a
// face, and the pipeline would transform it all five times otherwise).
//
// Pipeline state: lighting off, flat shading, no culling (back faces still
// occlude), depth test GL_LESS on a 24-bit buffer, RGBA8 target; the item id
// + 1 is the colour (R = bits 0-7, G = 8-15, B = 16-23), 0 = nothing seen.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/vec.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/vertex.hpp"

namespace candela::gi::radiosity {

inline constexpr uint32_t kMaxItems = (1u << 24) - 1u;

struct ItemTriangles {
  std::vector<pipeline::VertexInput> vertices;  // three per triangle, the id in the colour
  std::vector<Vec3> positions;                  // the same, for culling against the faces
  uint32_t item_count = 0;                      // ids are < item_count
};

// Appends a triangle of item `id` (id < kMaxItems).
void add_item_triangle(ItemTriangles& items, Vec3 a, Vec3 b, Vec3 c, uint32_t id);

class Hemicube {
 public:
  // resolution: pixels along the top face's side (even, clamped to [4, 2048]).
  explicit Hemicube(int resolution);

  int resolution() const { return resolution_; }

  // Adds F(dA → item) for every item seen from `centre` facing `normal` into
  // `form_factors[id]` (size >= items.item_count). near / far bound what is
  // seen; near must be > 0.
  void add_form_factors(const ItemTriangles& items, Vec3 centre, Vec3 normal, float near, float far,
                        std::span<float> form_factors);

  // The normalised delta form factors: the top face, row-major from the
  // bottom row (resolution²), and a side face's lower-to-upper rows
  // (resolution × resolution / 2).
  std::span<const float> top_deltas() const { return top_deltas_; }
  std::span<const float> side_deltas() const { return side_deltas_; }

 private:
  void render_face(const ItemTriangles& items, Vec3 centre, Vec3 direction, Vec3 up, bool side,
                   float near, float far);
  int resolution_;
  std::vector<float> top_deltas_, side_deltas_;
  std::vector<uint32_t> pixels_;
  std::vector<pipeline::VertexInput> face_vertices_;
  pipeline::Pipeline pipeline_;
};

}  // namespace candela::gi::radiosity
