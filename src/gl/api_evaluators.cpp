// The evaluator entry points (spec 1.5 §5.1): glMap1/glMap2, glMapGrid,
// glEvalCoord, glEvalPoint, glEvalMesh and glGetMap (§6.1.8). Double forms
// are converted to float, as Mesa keeps maps and grids in float.
// glEvalCoord and glEvalPoint are legal between glBegin and glEnd; the
// others record GL_INVALID_OPERATION there. Everything but glGetMap is
// compiled into display lists (§5.4), glMap with its control points
// copied at compile time (gl/evaluator_maps.hpp). Null pointers are
// ignored rather than read.
#include <cmath>
#include <cstdint>

#include "gl/dispatch.hpp"
#include "gl/evaluator_grid.hpp"
#include "gl/evaluator_maps.hpp"
#include "gl/evaluator_vertex.hpp"
#include "gl/gl_headers.hpp"

using namespace candela;

namespace {

template <class T>
void map1(GLenum target, T u1, T u2, GLint stride, GLint order, const T* points) {
  gl::submit([definition = gl::read_map1(target, u1, u2, stride, order, points)](gl::Context& c) {
    gl::define_map1(c, definition);
  });
}

template <class T>
void map2(GLenum target, T u1, T u2, GLint ustride, GLint uorder, T v1, T v2, GLint vstride,
          GLint vorder, const T* points) {
  gl::submit(
      [definition = gl::read_map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder,
                                  points)](gl::Context& c) { gl::define_map2(c, definition); });
}

void eval_coord1(float u) {
  gl::submit([u](gl::Context& c) { gl::eval_coord1(c, u); });
}
void eval_coord2(float u, float v) {
  gl::submit([u, v](gl::Context& c) { gl::eval_coord2(c, u, v); });
}

// glGetMapiv: floats rounded to the nearest integer (§6.1.2), saturated.
GLint rounded(double value) {
  if (std::isnan(value)) return 0;
  if (value >= 2147483647.0) return INT32_MAX;
  if (value <= -2147483648.0) return INT32_MIN;
  return static_cast<GLint>(std::lround(value));
}

template <class T, class Convert>
void get_map(GLenum target, GLenum query, T* values, Convert convert) {
  gl::with_context([&](gl::Context& c) {
    const std::vector<double> result = gl::get_map(c, target, query);
    if (!values) return;
    for (size_t i = 0; i < result.size(); ++i) values[i] = convert(result[i]);
  });
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order,
                              const GLfloat* points) {
  map1<GLfloat>(target, u1, u2, stride, order, points);
}
GLAPI void GLAPIENTRY glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order,
                              const GLdouble* points) {
  map1<GLdouble>(target, u1, u2, stride, order, points);
}
GLAPI void GLAPIENTRY glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder,
                              GLfloat v1, GLfloat v2, GLint vstride, GLint vorder,
                              const GLfloat* points) {
  map2<GLfloat>(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}
GLAPI void GLAPIENTRY glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder,
                              GLdouble v1, GLdouble v2, GLint vstride, GLint vorder,
                              const GLdouble* points) {
  map2<GLdouble>(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}

GLAPI void GLAPIENTRY glMapGrid1f(GLint un, GLfloat u1, GLfloat u2) {
  gl::submit([=](gl::Context& c) { gl::map_grid1(c, un, u1, u2); });
}
GLAPI void GLAPIENTRY glMapGrid1d(GLint un, GLdouble u1, GLdouble u2) {
  glMapGrid1f(un, static_cast<float>(u1), static_cast<float>(u2));
}
GLAPI void GLAPIENTRY glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1,
                                  GLfloat v2) {
  gl::submit([=](gl::Context& c) { gl::map_grid2(c, un, u1, u2, vn, v1, v2); });
}
GLAPI void GLAPIENTRY glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1,
                                  GLdouble v2) {
  glMapGrid2f(un, static_cast<float>(u1), static_cast<float>(u2), vn, static_cast<float>(v1),
              static_cast<float>(v2));
}

GLAPI void GLAPIENTRY glEvalCoord1f(GLfloat u) {
  eval_coord1(u);
}
GLAPI void GLAPIENTRY glEvalCoord1d(GLdouble u) {
  eval_coord1(static_cast<float>(u));
}
GLAPI void GLAPIENTRY glEvalCoord1fv(const GLfloat* u) {
  if (u) eval_coord1(u[0]);
}
GLAPI void GLAPIENTRY glEvalCoord1dv(const GLdouble* u) {
  if (u) eval_coord1(static_cast<float>(u[0]));
}
GLAPI void GLAPIENTRY glEvalCoord2f(GLfloat u, GLfloat v) {
  eval_coord2(u, v);
}
GLAPI void GLAPIENTRY glEvalCoord2d(GLdouble u, GLdouble v) {
  eval_coord2(static_cast<float>(u), static_cast<float>(v));
}
GLAPI void GLAPIENTRY glEvalCoord2fv(const GLfloat* u) {
  if (u) eval_coord2(u[0], u[1]);
}
GLAPI void GLAPIENTRY glEvalCoord2dv(const GLdouble* u) {
  if (u) eval_coord2(static_cast<float>(u[0]), static_cast<float>(u[1]));
}

GLAPI void GLAPIENTRY glEvalPoint1(GLint i) {
  gl::submit([i](gl::Context& c) { gl::eval_point1(c, i); });
}
GLAPI void GLAPIENTRY glEvalPoint2(GLint i, GLint j) {
  gl::submit([i, j](gl::Context& c) { gl::eval_point2(c, i, j); });
}
GLAPI void GLAPIENTRY glEvalMesh1(GLenum mode, GLint i1, GLint i2) {
  gl::submit([=](gl::Context& c) { gl::eval_mesh1(c, mode, i1, i2); });
}
GLAPI void GLAPIENTRY glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  gl::submit([=](gl::Context& c) { gl::eval_mesh2(c, mode, i1, i2, j1, j2); });
}

GLAPI void GLAPIENTRY glGetMapdv(GLenum target, GLenum query, GLdouble* v) {
  get_map(target, query, v, [](double x) { return x; });
}
GLAPI void GLAPIENTRY glGetMapfv(GLenum target, GLenum query, GLfloat* v) {
  get_map(target, query, v, [](double x) { return static_cast<float>(x); });
}
GLAPI void GLAPIENTRY glGetMapiv(GLenum target, GLenum query, GLint* v) {
  get_map(target, query, v, rounded);
}

}  // extern "C"
