// glMapGrid, glEvalPoint and glEvalMesh (spec 1.5 §5.1): evaluation over
// an evenly spaced grid of the domain. With Δu = (u2' − u1')/n from the last
// glMapGrid1(n, u1', u2'), grid point i is u = i·Δu + u1', except that
// i = n gives exactly u2' (and the same in v for MAP2).
//
//   glEvalPoint1(i)       = glEvalCoord1(u_i)
//   glEvalMesh1(mode, p1, p2): glBegin(POINTS | LINE_STRIP), u_p1 … u_p2, glEnd
//   glEvalMesh2(GL_FILL)  = per row j of [q1, q2): one QUAD_STRIP over
//                           (u_i, v_j), (u_i, v_j+1) for i in [p1, p2]
//   glEvalMesh2(GL_LINE)  = a LINE_STRIP along u per row, then one along v
//                           per column
//   glEvalMesh2(GL_POINT) = one POINTS primitive over the grid, rows of u
//
// Mesa draws GL_FILL rows as triangle strips; the spec's QUAD_STRIP differs
// from them in the flat-shading provoking vertex and the polygon-mode
// outline, and Candela follows the spec. How a quad is split is the
// implementation's choice: these quads are split on the triangle strip's
// diagonal, as Mesa's (pipeline::DrawState::evaluator_mesh).
//
// Consumes: EvalState's grids; Produces: primitives through
// gl/begin_end.hpp and gl/evaluator_vertex.hpp. Meshes of more than
// kMaxMeshVertices vertices record GL_OUT_OF_MEMORY and draw nothing (a
// mesh over [0, 2^31) would otherwise exhaust memory and time), as does a
// mesh whose vertices cannot be allocated.
#pragma once

#include <cstdint>

#include "gl/context.hpp"
#include "gl/gl_headers.hpp"

namespace candela::gl {

inline constexpr int64_t kMaxMeshVertices = int64_t{1} << 22;

// GL_INVALID_VALUE for n < 1 (un, vn < 1); GL_INVALID_OPERATION inside
// glBegin/glEnd.
void map_grid1(Context& context, GLint n, float u1, float u2);
void map_grid2(Context& context, GLint un, float u1, float u2, GLint vn, float v1, float v2);

void eval_point1(Context& context, GLint i);
void eval_point2(Context& context, GLint i, GLint j);

// GL_INVALID_ENUM for another mode (GL_FILL is EvalMesh2's only), then
// GL_INVALID_OPERATION inside glBegin/glEnd. Empty ranges draw nothing.
void eval_mesh1(Context& context, GLenum mode, GLint i1, GLint i2);
void eval_mesh2(Context& context, GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2);

}  // namespace candela::gl
