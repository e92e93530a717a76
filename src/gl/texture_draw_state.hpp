// The texture units of a draw (OpenGL 1.5 spec §3.8.15–3.8.16): for each
// unit, the enabled target of highest priority (cube map > 3D > 2D > 1D),
// its bound object if complete (§3.8.10), the sampler, environment,
// coordinate generation and texture matrix, as pipeline::TextureUnit.
//
// Consumes: the context's texture objects, per-unit state and matrices.
// Produces: DrawState::textures. A unit whose chosen target Candela does
// not sample (3D) or whose texture is incomplete (a cube map: not cube
// complete, §3.8.10) is off (its image null), as the spec says of an
// incomplete texture.
#pragma once

#include "gl/context.hpp"
#include "pipeline/texture.hpp"

namespace candela::gl {

pipeline::TextureUnit make_texture_unit(const Context& context, int unit);

}  // namespace candela::gl
