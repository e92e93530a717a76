// Stages 1–4 without rasterization, for GL selection and feedback (spec 1.5
// §5.2, §5.3): the primitives a draw would rasterize, after clipping
// (view volume and user planes), culling and polygon mode, in window
// coordinates, handed to a sink instead of being set up and rasterized.
// Pipeline::draw never comes here: the GL front end chooses this route or
// that one once per draw, so the render path pays nothing for it.
//
// Consumes: a DrawState snapshot, a primitive with its vertices (as
//   Pipeline::draw) and the height of the framebuffer.
// Produces: points, line segments and triangles of CapturedVertex, in the
//   order Mesa's draw module hands them to its feedback and selection stages
//   (the spec leaves decomposition and vertex order to the implementation;
//   OSMesa probes, Mesa 22.3):
//   - quads split along 1–3 ((0,1,3), (1,2,3)), the draw pipeline's split;
//     strips and fans as assemble.hpp; a GL_POLYGON's fan triangle
//     (0, i+1, i+2) is given as (i+1, i+2, 0), its provoking vertex last;
//   - a clipped triangle becomes the fan (p[i-1], p[i], p[0]) of its clipped
//     polygon p, clipped plane by plane in Mesa's order (x ≤ w, x ≥ −w,
//     y ≤ w, y ≥ −w, z ≤ w, z ≥ −w, then the user planes) by Sutherland–
//     Hodgman walks that start at p[0]; unclipped triangles pass whole;
//   - polygon mode LINE gives a triangle's boundary edges in the order
//     2→0, 0→1, 1→2 and POINT its boundary vertices 0, 1, 2 (edge flags,
//     §2.6.2; edges clipping creates on user planes are boundary edges,
//     those on the view volume are not, as clip.hpp).
//   Colours are the vertex colours (lit, and the back colours for
//   back-facing polygons under two-sided lighting), interpolated in clip
//   space where clipping made a vertex; flat shading does not replace them
//   (Mesa feeds back each vertex's own colour). Texture coordinates are
//   unit 0's as the vertex stage computed them. Window z is the vertex's:
//   polygon offset acts on fragments (§3.5.5) and is not applied.
#pragma once

#include <span>

#include "core/vec.hpp"
#include "pipeline/draw_state.hpp"
#include "pipeline/vertex.hpp"

namespace candela::pipeline {

struct CapturedVertex {
  Vec4 window;    // x, y, z in window coordinates (§2.11.1); w: the clip w
  Vec4 color;     // RGBA as rasterization would see it
  Vec4 texcoord;  // unit 0's (s, t, r, q)
};

// What selection and feedback do with the primitives (gl/selection.hpp,
// gl/feedback.hpp). One virtual call per primitive: this is not the
// render path.
class PrimitiveSink {
 public:
  virtual ~PrimitiveSink() = default;
  virtual void point(const CapturedVertex& vertex) = 0;
  // `stipple_reset`: the line stipple counter restarts at this segment
  // (§3.4.2: at glBegin, before each GL_LINES segment and at each polygon
  // outline), which feedback reports as GL_LINE_RESET_TOKEN.
  virtual void line(const CapturedVertex& from, const CapturedVertex& to, bool stipple_reset) = 0;
  virtual void triangle(const CapturedVertex& a, const CapturedVertex& b,
                        const CapturedVertex& c) = 0;
};

// Runs the vertex stage, primitive assembly, clipping, culling and polygon
// mode over `vertices` drawn as `primitive`, and gives `sink` what is left.
void capture_primitives(const DrawState& state, Primitive primitive,
                        std::span<const VertexInput> vertices, int framebuffer_height,
                        PrimitiveSink& sink);

}  // namespace candela::pipeline
