// Lighting state operations other GL areas call (the entry points are in
// gl/api_lighting.cpp).
//
// Consumes / produces: the context's LightingState (gl/server_state.hpp).
#pragma once

#include "gl/context.hpp"

namespace candela::gl {

// While GL_COLOR_MATERIAL is enabled the tracked material terms follow the
// current colour (spec §2.14.3); Candela reads them lazily. This writes the
// current colour into them for good: called when tracking stops (glDisable,
// or glColorMaterial changing the tracked terms), as Mesa's material keeps
// the last tracked colour.
void latch_color_material(Context& context);

}  // namespace candela::gl
