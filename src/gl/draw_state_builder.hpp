// Translates the GL context's state into the pipeline's DrawState snapshot
// (gl/ holds GL state, pipeline/ consumes plain values: DESIGN.md).
#pragma once

#include "gl/context.hpp"
#include "pipeline/draw_state.hpp"

namespace candela::gl {

pipeline::DrawState make_draw_state(const Context& context);

}  // namespace candela::gl
