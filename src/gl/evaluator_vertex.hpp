// glEvalCoord (spec 1.5 §5.1): evaluates the enabled maps of one dimension
// and issues the vertex they make, through the same immediate-mode path as
// glVertex (gl/begin_end.hpp), so lighting, texturing and clipping apply.
//
// Consumes: EvalState's enables and GL_AUTO_NORMAL, the context's
// EvaluatorMaps, the current attributes.
// Produces: one vertex between glBegin and glEnd, when a vertex map is
// enabled (MAPn_VERTEX_4 overrides MAPn_VERTEX_3); nothing otherwise.
// Its colour, normal and texture coordinates of unit 0 are the enabled
// maps' values (the texture map of most coordinates wins), the current
// values for the others; the current values themselves do not change.
// With GL_AUTO_NORMAL a MAP2 vertex gets the surface normal instead of
// MAP2_NORMAL's. Index maps are evaluated into nothing: every context is
// RGBA, so the colour index is unused.
#pragma once

#include "gl/context.hpp"

namespace candela::gl {

void eval_coord1(Context& context, float u);
void eval_coord2(Context& context, float u, float v);

}  // namespace candela::gl
