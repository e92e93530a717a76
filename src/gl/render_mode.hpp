// The render mode (spec 1.5 §5.2, §5.3, glRenderMode): GL_RENDER draws;
// GL_SELECT and GL_FEEDBACK draw nothing into the framebuffer and instead
// record hits (gl/selection.hpp) or feed primitives back (gl/feedback.hpp).
//
// Consumes: the draws of the context (begin_end.cpp's draw_vertices, which
//   picks the route once per draw), the raster position of the pixel
//   commands and glRasterPos.
// Produces: selection hits and feedback tokens, and the value glRenderMode
//   returns when a mode is left.
#pragma once

#include <span>

#include "gl/feedback.hpp"
#include "gl/gl_headers.hpp"
#include "gl/selection.hpp"
#include "pipeline/draw_state.hpp"
#include "pipeline/vertex.hpp"

namespace candela::gl {

struct Context;

struct RenderModeState {
  GLenum mode = GL_RENDER;
  SelectionState selection;
  FeedbackState feedback;
};

// glRenderMode's work once the mode is known to be valid and allowed:
// leaves the current mode (its result: hits, values or -1; 0 from
// GL_RENDER) and enters `mode`.
GLint change_render_mode(RenderModeState& render_mode, GLenum mode);

// A draw in GL_SELECT or GL_FEEDBACK mode: its primitives after clipping,
// culling and polygon mode go to the mode's sink instead of the pipeline.
void capture_draw(Context& context, const pipeline::DrawState& state, pipeline::Primitive primitive,
                  std::span<const pipeline::VertexInput> vertices);

// glBitmap, glDrawPixels, glCopyPixels with a valid raster position: true
// when the context is not in GL_RENDER mode, so the command draws nothing;
// in feedback mode `token` and the raster position are written (§5.3).
// Selection records no hit for them (Mesa, following the 1.1 spec's
// appendix: only primitives and raster positions hit).
bool capture_pixel_command(Context& context, GLenum token);

// glRasterPos with a valid result (and glWindowPos, as in Mesa) in selection
// mode is a hit at its z (§5.2).
void raster_position_hit(Context& context);

}  // namespace candela::gl
