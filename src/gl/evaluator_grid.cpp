#include "gl/evaluator_grid.hpp"

#include <algorithm>
#include <new>

#include "gl/begin_end.hpp"
#include "gl/dispatch.hpp"
#include "gl/evaluator_vertex.hpp"

namespace candela::gl {
namespace {

// Grid point i of n segments over [a, b] (§5.1: i·Δu + a, and b at i = n).
float grid_value(GLint i, GLint n, float a, float b) {
  if (i == n) return b;
  return static_cast<float>(i) * ((b - a) / static_cast<float>(n)) + a;
}

float grid_u1(const EvalState& e, GLint i) {
  return grid_value(i, e.map1_grid_segments, e.map1_grid_u1, e.map1_grid_u2);
}
float grid_u2(const EvalState& e, GLint i) {
  return grid_value(i, e.map2_grid_u_segments, e.map2_grid_u1, e.map2_grid_u2);
}
float grid_v2(const EvalState& e, GLint j) {
  return grid_value(j, e.map2_grid_v_segments, e.map2_grid_v1, e.map2_grid_v2);
}

// The number of integers in [first, last] (0 when empty), without overflow.
int64_t span_length(GLint first, GLint last) {
  return last < first ? 0 : int64_t{last} - int64_t{first} + 1;
}

// Past kMaxMeshVertices: GL_OUT_OF_MEMORY and true.
bool reject_huge_mesh(Context& context, int64_t vertices) {
  if (vertices <= kMaxMeshVertices) return false;
  record_error(context, GL_OUT_OF_MEMORY);
  return true;
}

// Runs `draw` (the mesh's glBegin … glEnd); if memory runs out, drops the
// open primitive and records GL_OUT_OF_MEMORY (exceptions must not cross
// the C API).
template <class Draw>
void draw_mesh(Context& context, Draw&& draw) {
  try {
    draw();
  } catch (const std::bad_alloc&) {
    BeginEndState& begin_end = context.begin_end;
    begin_end.active = false;
    begin_end.evaluator_mesh = false;
    begin_end.vertices = {};
    begin_end.materials = {};
    record_error(context, GL_OUT_OF_MEMORY);
  }
}

void mesh2_fill(Context& context, GLint i1, GLint i2, GLint j1, GLint j2) {
  const EvalState& e = context.state.eval;
  for (int64_t j = j1; j < j2; ++j) {
    const float v = grid_v2(e, static_cast<GLint>(j)),
                v_next = grid_v2(e, static_cast<GLint>(j + 1));
    begin_primitive(context, GL_QUAD_STRIP);
    context.begin_end.evaluator_mesh = true;
    for (int64_t i = i1; i <= i2; ++i) {
      const float u = grid_u2(e, static_cast<GLint>(i));
      eval_coord2(context, u, v);
      eval_coord2(context, u, v_next);
    }
    end_primitive(context);
  }
}

void mesh2_lines(Context& context, GLint i1, GLint i2, GLint j1, GLint j2) {
  const EvalState& e = context.state.eval;
  for (int64_t j = j1; j <= j2; ++j) {
    begin_primitive(context, GL_LINE_STRIP);
    for (int64_t i = i1; i <= i2; ++i)
      eval_coord2(context, grid_u2(e, static_cast<GLint>(i)), grid_v2(e, static_cast<GLint>(j)));
    end_primitive(context);
  }
  for (int64_t i = i1; i <= i2; ++i) {
    begin_primitive(context, GL_LINE_STRIP);
    for (int64_t j = j1; j <= j2; ++j)
      eval_coord2(context, grid_u2(e, static_cast<GLint>(i)), grid_v2(e, static_cast<GLint>(j)));
    end_primitive(context);
  }
}

void mesh2_points(Context& context, GLint i1, GLint i2, GLint j1, GLint j2) {
  const EvalState& e = context.state.eval;
  begin_primitive(context, GL_POINTS);
  for (int64_t j = j1; j <= j2; ++j)
    for (int64_t i = i1; i <= i2; ++i)
      eval_coord2(context, grid_u2(e, static_cast<GLint>(i)), grid_v2(e, static_cast<GLint>(j)));
  end_primitive(context);
}

}  // namespace

void map_grid1(Context& context, GLint n, float u1, float u2) {
  if (reject_inside_begin_end(context)) return;
  if (n < 1) return record_error(context, GL_INVALID_VALUE);
  EvalState& e = context.state.eval;
  e.map1_grid_segments = n;
  e.map1_grid_u1 = u1;
  e.map1_grid_u2 = u2;
}

void map_grid2(Context& context, GLint un, float u1, float u2, GLint vn, float v1, float v2) {
  if (reject_inside_begin_end(context)) return;
  if (un < 1 || vn < 1) return record_error(context, GL_INVALID_VALUE);
  EvalState& e = context.state.eval;
  e.map2_grid_u_segments = un;
  e.map2_grid_u1 = u1;
  e.map2_grid_u2 = u2;
  e.map2_grid_v_segments = vn;
  e.map2_grid_v1 = v1;
  e.map2_grid_v2 = v2;
}

void eval_point1(Context& context, GLint i) {
  eval_coord1(context, grid_u1(context.state.eval, i));
}

void eval_point2(Context& context, GLint i, GLint j) {
  eval_coord2(context, grid_u2(context.state.eval, i), grid_v2(context.state.eval, j));
}

void eval_mesh1(Context& context, GLenum mode, GLint i1, GLint i2) {
  if (reject_inside_begin_end(context)) return;
  if (mode != GL_POINT && mode != GL_LINE) return record_error(context, GL_INVALID_ENUM);
  if (reject_huge_mesh(context, span_length(i1, i2))) return;
  draw_mesh(context, [&] {
    begin_primitive(context, mode == GL_POINT ? GL_POINTS : GL_LINE_STRIP);
    for (int64_t i = i1; i <= i2; ++i)
      eval_coord1(context, grid_u1(context.state.eval, static_cast<GLint>(i)));
    end_primitive(context);
  });
}

void eval_mesh2(Context& context, GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  if (reject_inside_begin_end(context)) return;
  if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL)
    return record_error(context, GL_INVALID_ENUM);
  const int64_t columns = span_length(i1, i2), rows = span_length(j1, j2);
  if (reject_huge_mesh(context, std::max(columns, rows))) return;  // the product fits then
  if (reject_huge_mesh(context, (mode == GL_POINT ? 1 : 2) * columns * rows)) return;
  draw_mesh(context, [&] {
    switch (mode) {
      case GL_FILL:
        return mesh2_fill(context, i1, i2, j1, j2);
      case GL_LINE:
        return mesh2_lines(context, i1, i2, j1, j2);
      default:
        return mesh2_points(context, i1, i2, j1, j2);
    }
  });
}

}  // namespace candela::gl
