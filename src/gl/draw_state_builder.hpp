// Translates the GL context's state into the pipeline's DrawState snapshot
// (gl/ holds GL state, pipeline/ consumes plain values: DESIGN.md).
#pragma once

#include "gl/context.hpp"
#include "pipeline/draw_state.hpp"

namespace candela::gl {

pipeline::DrawState make_draw_state(const Context& context);

// The state of a draw whose vertices are window coordinates (x, y in
// pixels, z the window depth in [0, 1]): the fragments of glBitmap (spec
// §3.7) meet the same per-fragment operations as primitives (§4.1), with
// no transformation, lighting, user clip planes, culling, offset or
// stipple, and flat shading.
pipeline::DrawState make_window_space_draw_state(const Context& context);

}  // namespace candela::gl
