// Cube-map texturing of a span (OpenGL 1.5 spec §3.8.6): for each fragment
// the direction (s, t, r) / q picks a face and its 2D coordinates
// (texture_cube.hpp), which that face samples as a 2D texture. The level
// of detail is each fragment's own, as llvmpipe computes a cube map's λ
// (unlike a 2D texture's, one per quad): the direction's differences
// across the fragment's row and column of its 2×2 quad, projected onto the
// fragment's face by the quotient rule. Checked against an OSMesa render
// of a mipmapped reflective sphere: one λ per quad, or the face of the
// quad's first fragment, differs at every face edge and along the rim.
//
// Consumes: the unit's coordinate planes over w (fragment_texture.hpp),
//   the six prepared faces (texture_sample.hpp prepare_cube_face).
// Produces: τ of the fragments of a mask, as the span samplers do.
//
// Chosen per draw and unit (FragmentTexturing::cube_units): a 2D unit's
// span never passes here.
#pragma once

#include <array>
#include <cstdint>

#include "pipeline/setup.hpp"
#include "pipeline/texture.hpp"
#include "pipeline/texture_sample.hpp"

namespace candela::pipeline {

using CubeFaces = std::array<PreparedTexture, kCubeFaces>;

CubeFaces prepare_cube_faces(const TextureImage& image, const TextureSampler& sampler);

// τ at out[4i … 4i + 3] for the fragments of `mask` (pixel x0 + i of row y).
void sample_cube_span(const SetupTriangle& triangle, const std::array<Plane, 4>& planes,
                      const TextureUnit& unit, const CubeFaces& faces, bool needs_lod, int y,
                      int x0, uint64_t mask, float* out);

}  // namespace candela::pipeline
