// Point parameters (GL 1.4 §3.3, ARB_point_parameters, EXT_point_parameters):
// glPointParameter{f,i}{,v} set the clamp range, the fade threshold and the
// distance attenuation of the derived point size, which the pipeline
// computes per point (pipeline/point_size.hpp). GL_POINT_BIT state,
// compiled into display lists, GL_INVALID_OPERATION between glBegin and glEnd.
//
// Errors: a negative GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX or
// GL_POINT_FADE_THRESHOLD_SIZE is GL_INVALID_VALUE; another name is
// GL_INVALID_ENUM. The spec names no error for a minimum above the maximum,
// nor for negative attenuation coefficients (Mesa stores both). It defines
// GL_POINT_DISTANCE_ATTENUATION for the vector forms only; the scalar forms
// set (param, 0, 0), as Mesa's do (probed).
#include <array>

#include "gl/dispatch.hpp"
#include "gl/gl_headers.hpp"

using namespace candela;

namespace {

using PointValues = std::array<GLfloat, 3>;

void set_point_parameter(gl::Context& c, GLenum pname, const PointValues& values) {
  if (gl::reject_inside_begin_end(c)) return;
  gl::PointState& point = c.state.point;
  switch (pname) {
    case GL_POINT_SIZE_MIN:
    case GL_POINT_SIZE_MAX:
    case GL_POINT_FADE_THRESHOLD_SIZE:
      if (values[0] < 0.0f) return gl::record_error(c, GL_INVALID_VALUE);
      (pname == GL_POINT_SIZE_MIN   ? point.size_min
       : pname == GL_POINT_SIZE_MAX ? point.size_max
                                    : point.fade_threshold) = values[0];
      return;
    case GL_POINT_DISTANCE_ATTENUATION:
      point.distance_attenuation = {values[0], values[1], values[2]};
      return;
    default:
      return gl::record_error(c, GL_INVALID_ENUM);
  }
}

void submit_point_parameter(GLenum pname, const PointValues& values) {
  gl::submit([pname, values](gl::Context& c) { set_point_parameter(c, pname, values); });
}

// The vector forms read three values for the attenuation and one otherwise.
template <class T>
void point_parameter_v(GLenum pname, const T* params) {
  if (!params) return;
  PointValues values{static_cast<GLfloat>(params[0]), 0, 0};
  if (pname == GL_POINT_DISTANCE_ATTENUATION) {
    values[1] = static_cast<GLfloat>(params[1]);
    values[2] = static_cast<GLfloat>(params[2]);
  }
  submit_point_parameter(pname, values);
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glPointParameterf(GLenum pname, GLfloat param) {
  submit_point_parameter(pname, {param, 0, 0});
}
GLAPI void GLAPIENTRY glPointParameterfv(GLenum pname, const GLfloat* params) {
  point_parameter_v(pname, params);
}
GLAPI void GLAPIENTRY glPointParameteri(GLenum pname, GLint param) {
  submit_point_parameter(pname, {static_cast<GLfloat>(param), 0, 0});
}
GLAPI void GLAPIENTRY glPointParameteriv(GLenum pname, const GLint* params) {
  point_parameter_v(pname, params);
}

// GL_ARB_point_parameters, GL_EXT_point_parameters
GLAPI void GLAPIENTRY glPointParameterfARB(GLenum pname, GLfloat param) {
  glPointParameterf(pname, param);
}
GLAPI void GLAPIENTRY glPointParameterfvARB(GLenum pname, const GLfloat* params) {
  glPointParameterfv(pname, params);
}
GLAPI void GLAPIENTRY glPointParameterfEXT(GLenum pname, GLfloat param) {
  glPointParameterf(pname, param);
}
GLAPI void GLAPIENTRY glPointParameterfvEXT(GLenum pname, const GLfloat* params) {
  glPointParameterfv(pname, params);
}

}  // extern "C"
