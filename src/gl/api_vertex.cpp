// The per-vertex commands, all legal between glBegin and glEnd (spec 2.1
// §2.7): glVertex, glColor, glNormal, glEdgeFlag, glIndex, and glRect
// (§2.10). Integer colours and normals are normalised as table 2.9 says
// (gl/component_conversion.hpp). Pointer forms read their arguments at the
// call, so a display list records copies.
#include "gl/begin_end.hpp"
#include "gl/component_conversion.hpp"
#include "gl/dispatch.hpp"
#include "gl/gl_headers.hpp"

using namespace candela;

namespace {

template <class T>
void vertex(T x, T y, T z, T w) {
  const Vec4 position{gl::component_to_float(x), gl::component_to_float(y),
                      gl::component_to_float(z), gl::component_to_float(w)};
  gl::submit([position](gl::Context& c) { gl::emit_vertex(c, position); });
}

template <class T>
void color(T r, T g, T b, T a) {
  const Vec4 value{gl::normalized_to_float(r), gl::normalized_to_float(g),
                   gl::normalized_to_float(b), gl::normalized_to_float(a)};
  gl::submit([value](gl::Context& c) { c.state.current.color = value; });
}

template <class T>
void color(T r, T g, T b) {
  const Vec4 value{gl::normalized_to_float(r), gl::normalized_to_float(g),
                   gl::normalized_to_float(b), 1.0f};
  gl::submit([value](gl::Context& c) { c.state.current.color = value; });
}

template <class T>
void normal(T x, T y, T z) {
  const Vec3 value{gl::normalized_to_float(x), gl::normalized_to_float(y),
                   gl::normalized_to_float(z)};
  gl::submit([value](gl::Context& c) { c.state.current.normal = value; });
}

void current_index(float index) {
  gl::submit([index](gl::Context& c) { c.state.current.index = index; });
}

void edge_flag(bool flag) {
  gl::submit([flag](gl::Context& c) { c.state.current.edge_flag = flag; });
}

// glRect is the four corners counter-clockwise from (x1, y1) between
// glBegin and glEnd (§2.10); inside glBegin/glEnd it is an error. The spec
// says GL_POLYGON; Mesa begins GL_QUADS (vbo_exec_Rectf), which differs in
// the diagonal and in the outline's stipple phase (OSMesa probe), and the
// colours are the same either way (every corner has the current colour).
template <class T>
void rect(T x1, T y1, T x2, T y2) {
  const float left = gl::component_to_float(x1), bottom = gl::component_to_float(y1);
  const float right = gl::component_to_float(x2), top = gl::component_to_float(y2);
  gl::submit([=](gl::Context& c) {
    if (gl::reject_inside_begin_end(c)) return;
    gl::begin_primitive(c, GL_QUADS);
    gl::emit_vertex(c, {left, bottom, 0, 1});
    gl::emit_vertex(c, {right, bottom, 0, 1});
    gl::emit_vertex(c, {right, top, 0, 1});
    gl::emit_vertex(c, {left, top, 0, 1});
    gl::end_primitive(c);
  });
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glVertex2s(GLshort x, GLshort y) {
  vertex<GLshort>(x, y, 0, 1);
}
GLAPI void GLAPIENTRY glVertex2sv(const GLshort* v) {
  vertex<GLshort>(v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glVertex2i(GLint x, GLint y) {
  vertex<GLint>(x, y, 0, 1);
}
GLAPI void GLAPIENTRY glVertex2iv(const GLint* v) {
  vertex<GLint>(v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glVertex2f(GLfloat x, GLfloat y) {
  vertex<GLfloat>(x, y, 0, 1);
}
GLAPI void GLAPIENTRY glVertex2fv(const GLfloat* v) {
  vertex<GLfloat>(v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glVertex2d(GLdouble x, GLdouble y) {
  vertex<GLdouble>(x, y, 0, 1);
}
GLAPI void GLAPIENTRY glVertex2dv(const GLdouble* v) {
  vertex<GLdouble>(v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glVertex3s(GLshort x, GLshort y, GLshort z) {
  vertex<GLshort>(x, y, z, 1);
}
GLAPI void GLAPIENTRY glVertex3sv(const GLshort* v) {
  vertex<GLshort>(v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glVertex3i(GLint x, GLint y, GLint z) {
  vertex<GLint>(x, y, z, 1);
}
GLAPI void GLAPIENTRY glVertex3iv(const GLint* v) {
  vertex<GLint>(v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glVertex3f(GLfloat x, GLfloat y, GLfloat z) {
  vertex<GLfloat>(x, y, z, 1);
}
GLAPI void GLAPIENTRY glVertex3fv(const GLfloat* v) {
  vertex<GLfloat>(v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glVertex3d(GLdouble x, GLdouble y, GLdouble z) {
  vertex<GLdouble>(x, y, z, 1);
}
GLAPI void GLAPIENTRY glVertex3dv(const GLdouble* v) {
  vertex<GLdouble>(v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glVertex4s(GLshort x, GLshort y, GLshort z, GLshort w) {
  vertex<GLshort>(x, y, z, w);
}
GLAPI void GLAPIENTRY glVertex4sv(const GLshort* v) {
  vertex<GLshort>(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glVertex4i(GLint x, GLint y, GLint z, GLint w) {
  vertex<GLint>(x, y, z, w);
}
GLAPI void GLAPIENTRY glVertex4iv(const GLint* v) {
  vertex<GLint>(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  vertex<GLfloat>(x, y, z, w);
}
GLAPI void GLAPIENTRY glVertex4fv(const GLfloat* v) {
  vertex<GLfloat>(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glVertex4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) {
  vertex<GLdouble>(x, y, z, w);
}
GLAPI void GLAPIENTRY glVertex4dv(const GLdouble* v) {
  vertex<GLdouble>(v[0], v[1], v[2], v[3]);
}

GLAPI void GLAPIENTRY glColor3b(GLbyte red, GLbyte green, GLbyte blue) {
  color<GLbyte>(red, green, blue);
}
GLAPI void GLAPIENTRY glColor3bv(const GLbyte* v) {
  color<GLbyte>(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glColor3s(GLshort red, GLshort green, GLshort blue) {
  color<GLshort>(red, green, blue);
}
GLAPI void GLAPIENTRY glColor3sv(const GLshort* v) {
  color<GLshort>(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glColor3i(GLint red, GLint green, GLint blue) {
  color<GLint>(red, green, blue);
}
GLAPI void GLAPIENTRY glColor3iv(const GLint* v) {
  color<GLint>(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glColor3f(GLfloat red, GLfloat green, GLfloat blue) {
  color<GLfloat>(red, green, blue);
}
GLAPI void GLAPIENTRY glColor3fv(const GLfloat* v) {
  color<GLfloat>(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glColor3d(GLdouble red, GLdouble green, GLdouble blue) {
  color<GLdouble>(red, green, blue);
}
GLAPI void GLAPIENTRY glColor3dv(const GLdouble* v) {
  color<GLdouble>(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glColor3ub(GLubyte red, GLubyte green, GLubyte blue) {
  color<GLubyte>(red, green, blue);
}
GLAPI void GLAPIENTRY glColor3ubv(const GLubyte* v) {
  color<GLubyte>(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glColor3us(GLushort red, GLushort green, GLushort blue) {
  color<GLushort>(red, green, blue);
}
GLAPI void GLAPIENTRY glColor3usv(const GLushort* v) {
  color<GLushort>(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glColor3ui(GLuint red, GLuint green, GLuint blue) {
  color<GLuint>(red, green, blue);
}
GLAPI void GLAPIENTRY glColor3uiv(const GLuint* v) {
  color<GLuint>(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glColor4b(GLbyte red, GLbyte green, GLbyte blue, GLbyte alpha) {
  color<GLbyte>(red, green, blue, alpha);
}
GLAPI void GLAPIENTRY glColor4bv(const GLbyte* v) {
  color<GLbyte>(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glColor4s(GLshort red, GLshort green, GLshort blue, GLshort alpha) {
  color<GLshort>(red, green, blue, alpha);
}
GLAPI void GLAPIENTRY glColor4sv(const GLshort* v) {
  color<GLshort>(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glColor4i(GLint red, GLint green, GLint blue, GLint alpha) {
  color<GLint>(red, green, blue, alpha);
}
GLAPI void GLAPIENTRY glColor4iv(const GLint* v) {
  color<GLint>(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glColor4f(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  color<GLfloat>(red, green, blue, alpha);
}
GLAPI void GLAPIENTRY glColor4fv(const GLfloat* v) {
  color<GLfloat>(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glColor4d(GLdouble red, GLdouble green, GLdouble blue, GLdouble alpha) {
  color<GLdouble>(red, green, blue, alpha);
}
GLAPI void GLAPIENTRY glColor4dv(const GLdouble* v) {
  color<GLdouble>(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glColor4ub(GLubyte red, GLubyte green, GLubyte blue, GLubyte alpha) {
  color<GLubyte>(red, green, blue, alpha);
}
GLAPI void GLAPIENTRY glColor4ubv(const GLubyte* v) {
  color<GLubyte>(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glColor4us(GLushort red, GLushort green, GLushort blue, GLushort alpha) {
  color<GLushort>(red, green, blue, alpha);
}
GLAPI void GLAPIENTRY glColor4usv(const GLushort* v) {
  color<GLushort>(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glColor4ui(GLuint red, GLuint green, GLuint blue, GLuint alpha) {
  color<GLuint>(red, green, blue, alpha);
}
GLAPI void GLAPIENTRY glColor4uiv(const GLuint* v) {
  color<GLuint>(v[0], v[1], v[2], v[3]);
}

GLAPI void GLAPIENTRY glNormal3b(GLbyte nx, GLbyte ny, GLbyte nz) {
  normal<GLbyte>(nx, ny, nz);
}
GLAPI void GLAPIENTRY glNormal3bv(const GLbyte* v) {
  normal<GLbyte>(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glNormal3s(GLshort nx, GLshort ny, GLshort nz) {
  normal<GLshort>(nx, ny, nz);
}
GLAPI void GLAPIENTRY glNormal3sv(const GLshort* v) {
  normal<GLshort>(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glNormal3i(GLint nx, GLint ny, GLint nz) {
  normal<GLint>(nx, ny, nz);
}
GLAPI void GLAPIENTRY glNormal3iv(const GLint* v) {
  normal<GLint>(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glNormal3f(GLfloat nx, GLfloat ny, GLfloat nz) {
  normal<GLfloat>(nx, ny, nz);
}
GLAPI void GLAPIENTRY glNormal3fv(const GLfloat* v) {
  normal<GLfloat>(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glNormal3d(GLdouble nx, GLdouble ny, GLdouble nz) {
  normal<GLdouble>(nx, ny, nz);
}
GLAPI void GLAPIENTRY glNormal3dv(const GLdouble* v) {
  normal<GLdouble>(v[0], v[1], v[2]);
}

GLAPI void GLAPIENTRY glEdgeFlag(GLboolean flag) {
  edge_flag(flag != GL_FALSE);
}
GLAPI void GLAPIENTRY glEdgeFlagv(const GLboolean* flag) {
  edge_flag(*flag != GL_FALSE);
}

GLAPI void GLAPIENTRY glRects(GLshort x1, GLshort y1, GLshort x2, GLshort y2) {
  rect<GLshort>(x1, y1, x2, y2);
}
GLAPI void GLAPIENTRY glRectsv(const GLshort* v1, const GLshort* v2) {
  rect<GLshort>(v1[0], v1[1], v2[0], v2[1]);
}
GLAPI void GLAPIENTRY glRecti(GLint x1, GLint y1, GLint x2, GLint y2) {
  rect<GLint>(x1, y1, x2, y2);
}
GLAPI void GLAPIENTRY glRectiv(const GLint* v1, const GLint* v2) {
  rect<GLint>(v1[0], v1[1], v2[0], v2[1]);
}
GLAPI void GLAPIENTRY glRectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) {
  rect<GLfloat>(x1, y1, x2, y2);
}
GLAPI void GLAPIENTRY glRectfv(const GLfloat* v1, const GLfloat* v2) {
  rect<GLfloat>(v1[0], v1[1], v2[0], v2[1]);
}
GLAPI void GLAPIENTRY glRectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2) {
  rect<GLdouble>(x1, y1, x2, y2);
}
GLAPI void GLAPIENTRY glRectdv(const GLdouble* v1, const GLdouble* v2) {
  rect<GLdouble>(v1[0], v1[1], v2[0], v2[1]);
}

// glIndex sets the current colour index (§2.7), kept in an RGBA context
// (GL_CURRENT_INDEX, GL_CURRENT_BIT) and read by nothing there. Integer
// forms convert with a C cast, as Mesa's; a NULL vector is ignored.
GLAPI void GLAPIENTRY glIndexs(GLshort c) {
  current_index(static_cast<float>(c));
}
GLAPI void GLAPIENTRY glIndexsv(const GLshort* c) {
  if (c) current_index(static_cast<float>(*c));
}
GLAPI void GLAPIENTRY glIndexi(GLint c) {
  current_index(static_cast<float>(c));
}
GLAPI void GLAPIENTRY glIndexiv(const GLint* c) {
  if (c) current_index(static_cast<float>(*c));
}
GLAPI void GLAPIENTRY glIndexf(GLfloat c) {
  current_index(c);
}
GLAPI void GLAPIENTRY glIndexfv(const GLfloat* c) {
  if (c) current_index(*c);
}
GLAPI void GLAPIENTRY glIndexd(GLdouble c) {
  current_index(static_cast<float>(c));
}
GLAPI void GLAPIENTRY glIndexdv(const GLdouble* c) {
  if (c) current_index(static_cast<float>(*c));
}
GLAPI void GLAPIENTRY glIndexub(GLubyte c) {
  current_index(static_cast<float>(c));
}
GLAPI void GLAPIENTRY glIndexubv(const GLubyte* c) {
  if (c) current_index(static_cast<float>(*c));
}

}  // extern "C"
