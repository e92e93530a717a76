// The secondary colour (GL 1.4 §2.7, EXT_secondary_color): glSecondaryColor3*
// sets the current secondary colour (legal between glBegin and glEnd,
// compiled into display lists), glSecondaryColorPointer its array (client
// state, gl/vertex_array_state.cpp). Integer components are normalised as
// glColor's are (table 2.9, gl/component_conversion.hpp); alpha is always 1.
// With lighting off and GL_COLOR_SUM on, the colour sum (§3.9) adds it to
// the textured colour (pipeline/vertex_stage.cpp store_color_sum). The EXT
// names of EXT_secondary_color are the same functions.
#include "gl/component_conversion.hpp"
#include "gl/dispatch.hpp"
#include "gl/gl_headers.hpp"
#include "gl/vertex_array_state.hpp"

using namespace candela;

namespace {

template <class T>
void secondary_color(T r, T g, T b) {
  const Vec4 value{gl::normalized_to_float(r), gl::normalized_to_float(g),
                   gl::normalized_to_float(b), 1.0f};
  gl::submit([value](gl::Context& c) { c.state.current.secondary_color = value; });
}

template <class T>
void secondary_color_v(const T* v) {
  if (v) secondary_color(v[0], v[1], v[2]);
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glSecondaryColor3b(GLbyte red, GLbyte green, GLbyte blue) {
  secondary_color(red, green, blue);
}
GLAPI void GLAPIENTRY glSecondaryColor3bv(const GLbyte* v) {
  secondary_color_v(v);
}
GLAPI void GLAPIENTRY glSecondaryColor3s(GLshort red, GLshort green, GLshort blue) {
  secondary_color(red, green, blue);
}
GLAPI void GLAPIENTRY glSecondaryColor3sv(const GLshort* v) {
  secondary_color_v(v);
}
GLAPI void GLAPIENTRY glSecondaryColor3i(GLint red, GLint green, GLint blue) {
  secondary_color(red, green, blue);
}
GLAPI void GLAPIENTRY glSecondaryColor3iv(const GLint* v) {
  secondary_color_v(v);
}
GLAPI void GLAPIENTRY glSecondaryColor3f(GLfloat red, GLfloat green, GLfloat blue) {
  secondary_color(red, green, blue);
}
GLAPI void GLAPIENTRY glSecondaryColor3fv(const GLfloat* v) {
  secondary_color_v(v);
}
GLAPI void GLAPIENTRY glSecondaryColor3d(GLdouble red, GLdouble green, GLdouble blue) {
  secondary_color(red, green, blue);
}
GLAPI void GLAPIENTRY glSecondaryColor3dv(const GLdouble* v) {
  secondary_color_v(v);
}
GLAPI void GLAPIENTRY glSecondaryColor3ub(GLubyte red, GLubyte green, GLubyte blue) {
  secondary_color(red, green, blue);
}
GLAPI void GLAPIENTRY glSecondaryColor3ubv(const GLubyte* v) {
  secondary_color_v(v);
}
GLAPI void GLAPIENTRY glSecondaryColor3us(GLushort red, GLushort green, GLushort blue) {
  secondary_color(red, green, blue);
}
GLAPI void GLAPIENTRY glSecondaryColor3usv(const GLushort* v) {
  secondary_color_v(v);
}
GLAPI void GLAPIENTRY glSecondaryColor3ui(GLuint red, GLuint green, GLuint blue) {
  secondary_color(red, green, blue);
}
GLAPI void GLAPIENTRY glSecondaryColor3uiv(const GLuint* v) {
  secondary_color_v(v);
}

GLAPI void GLAPIENTRY glSecondaryColorPointer(GLint size, GLenum type, GLsizei stride,
                                              const void* pointer) {
  gl::with_context([=](gl::Context& c) {
    gl::set_array_pointer(c, gl::ArrayKind::kSecondaryColor, size, type, stride, pointer);
  });
}

// GL_EXT_secondary_color
GLAPI void GLAPIENTRY glSecondaryColor3bEXT(GLbyte red, GLbyte green, GLbyte blue) {
  secondary_color(red, green, blue);
}
GLAPI void GLAPIENTRY glSecondaryColor3bvEXT(const GLbyte* v) {
  secondary_color_v(v);
}
GLAPI void GLAPIENTRY glSecondaryColor3sEXT(GLshort red, GLshort green, GLshort blue) {
  secondary_color(red, green, blue);
}
GLAPI void GLAPIENTRY glSecondaryColor3svEXT(const GLshort* v) {
  secondary_color_v(v);
}
GLAPI void GLAPIENTRY glSecondaryColor3iEXT(GLint red, GLint green, GLint blue) {
  secondary_color(red, green, blue);
}
GLAPI void GLAPIENTRY glSecondaryColor3ivEXT(const GLint* v) {
  secondary_color_v(v);
}
GLAPI void GLAPIENTRY glSecondaryColor3fEXT(GLfloat red, GLfloat green, GLfloat blue) {
  secondary_color(red, green, blue);
}
GLAPI void GLAPIENTRY glSecondaryColor3fvEXT(const GLfloat* v) {
  secondary_color_v(v);
}
GLAPI void GLAPIENTRY glSecondaryColor3dEXT(GLdouble red, GLdouble green, GLdouble blue) {
  secondary_color(red, green, blue);
}
GLAPI void GLAPIENTRY glSecondaryColor3dvEXT(const GLdouble* v) {
  secondary_color_v(v);
}
GLAPI void GLAPIENTRY glSecondaryColor3ubEXT(GLubyte red, GLubyte green, GLubyte blue) {
  secondary_color(red, green, blue);
}
GLAPI void GLAPIENTRY glSecondaryColor3ubvEXT(const GLubyte* v) {
  secondary_color_v(v);
}
GLAPI void GLAPIENTRY glSecondaryColor3usEXT(GLushort red, GLushort green, GLushort blue) {
  secondary_color(red, green, blue);
}
GLAPI void GLAPIENTRY glSecondaryColor3usvEXT(const GLushort* v) {
  secondary_color_v(v);
}
GLAPI void GLAPIENTRY glSecondaryColor3uiEXT(GLuint red, GLuint green, GLuint blue) {
  secondary_color(red, green, blue);
}
GLAPI void GLAPIENTRY glSecondaryColor3uivEXT(const GLuint* v) {
  secondary_color_v(v);
}
GLAPI void GLAPIENTRY glSecondaryColorPointerEXT(GLint size, GLenum type, GLsizei stride,
                                                 const void* pointer) {
  glSecondaryColorPointer(size, type, stride, pointer);
}

}  // extern "C"
