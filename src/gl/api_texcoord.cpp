// Texture coordinates (spec 2.1 §2.7): glTexCoord sets unit 0 — the spec
// says the client-independent GL_TEXTURE0, not the active unit — and
// glMultiTexCoord (and its ARB alias) the unit it names. Coordinates are not
// normalised; missing ones are t = r = 0, q = 1. A unit beyond the ones
// Candela has is ignored without an error, as Mesa does.
#include "gl/dispatch.hpp"
#include "gl/gl_headers.hpp"

using namespace candela;

namespace {

template <class T>
void texcoord(GLenum unit_enum, T s, T t, T r, T q) {
  const GLenum unit = unit_enum - GL_TEXTURE0;
  if (unit >= static_cast<GLenum>(pipeline::kMaxTextureUnits)) return;
  const Vec4 value{static_cast<float>(s), static_cast<float>(t), static_cast<float>(r),
                   static_cast<float>(q)};
  gl::submit([unit, value](gl::Context& c) { c.state.current.texcoords[unit] = value; });
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glTexCoord1s(GLshort s) {
  texcoord<GLshort>(GL_TEXTURE0, s, 0, 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord1sv(const GLshort* v) {
  texcoord<GLshort>(GL_TEXTURE0, v[0], 0, 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord1i(GLint s) {
  texcoord<GLint>(GL_TEXTURE0, s, 0, 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord1iv(const GLint* v) {
  texcoord<GLint>(GL_TEXTURE0, v[0], 0, 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord1f(GLfloat s) {
  texcoord<GLfloat>(GL_TEXTURE0, s, 0, 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord1fv(const GLfloat* v) {
  texcoord<GLfloat>(GL_TEXTURE0, v[0], 0, 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord1d(GLdouble s) {
  texcoord<GLdouble>(GL_TEXTURE0, s, 0, 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord1dv(const GLdouble* v) {
  texcoord<GLdouble>(GL_TEXTURE0, v[0], 0, 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord2s(GLshort s, GLshort t) {
  texcoord<GLshort>(GL_TEXTURE0, s, t, 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord2sv(const GLshort* v) {
  texcoord<GLshort>(GL_TEXTURE0, v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord2i(GLint s, GLint t) {
  texcoord<GLint>(GL_TEXTURE0, s, t, 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord2iv(const GLint* v) {
  texcoord<GLint>(GL_TEXTURE0, v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord2f(GLfloat s, GLfloat t) {
  texcoord<GLfloat>(GL_TEXTURE0, s, t, 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord2fv(const GLfloat* v) {
  texcoord<GLfloat>(GL_TEXTURE0, v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord2d(GLdouble s, GLdouble t) {
  texcoord<GLdouble>(GL_TEXTURE0, s, t, 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord2dv(const GLdouble* v) {
  texcoord<GLdouble>(GL_TEXTURE0, v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glTexCoord3s(GLshort s, GLshort t, GLshort r) {
  texcoord<GLshort>(GL_TEXTURE0, s, t, r, 1);
}
GLAPI void GLAPIENTRY glTexCoord3sv(const GLshort* v) {
  texcoord<GLshort>(GL_TEXTURE0, v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glTexCoord3i(GLint s, GLint t, GLint r) {
  texcoord<GLint>(GL_TEXTURE0, s, t, r, 1);
}
GLAPI void GLAPIENTRY glTexCoord3iv(const GLint* v) {
  texcoord<GLint>(GL_TEXTURE0, v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glTexCoord3f(GLfloat s, GLfloat t, GLfloat r) {
  texcoord<GLfloat>(GL_TEXTURE0, s, t, r, 1);
}
GLAPI void GLAPIENTRY glTexCoord3fv(const GLfloat* v) {
  texcoord<GLfloat>(GL_TEXTURE0, v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glTexCoord3d(GLdouble s, GLdouble t, GLdouble r) {
  texcoord<GLdouble>(GL_TEXTURE0, s, t, r, 1);
}
GLAPI void GLAPIENTRY glTexCoord3dv(const GLdouble* v) {
  texcoord<GLdouble>(GL_TEXTURE0, v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glTexCoord4s(GLshort s, GLshort t, GLshort r, GLshort q) {
  texcoord<GLshort>(GL_TEXTURE0, s, t, r, q);
}
GLAPI void GLAPIENTRY glTexCoord4sv(const GLshort* v) {
  texcoord<GLshort>(GL_TEXTURE0, v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glTexCoord4i(GLint s, GLint t, GLint r, GLint q) {
  texcoord<GLint>(GL_TEXTURE0, s, t, r, q);
}
GLAPI void GLAPIENTRY glTexCoord4iv(const GLint* v) {
  texcoord<GLint>(GL_TEXTURE0, v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glTexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  texcoord<GLfloat>(GL_TEXTURE0, s, t, r, q);
}
GLAPI void GLAPIENTRY glTexCoord4fv(const GLfloat* v) {
  texcoord<GLfloat>(GL_TEXTURE0, v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glTexCoord4d(GLdouble s, GLdouble t, GLdouble r, GLdouble q) {
  texcoord<GLdouble>(GL_TEXTURE0, s, t, r, q);
}
GLAPI void GLAPIENTRY glTexCoord4dv(const GLdouble* v) {
  texcoord<GLdouble>(GL_TEXTURE0, v[0], v[1], v[2], v[3]);
}

GLAPI void GLAPIENTRY glMultiTexCoord1s(GLenum target, GLshort s) {
  texcoord<GLshort>(target, s, 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord1sv(GLenum target, const GLshort* v) {
  texcoord<GLshort>(target, v[0], 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord1i(GLenum target, GLint s) {
  texcoord<GLint>(target, s, 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord1iv(GLenum target, const GLint* v) {
  texcoord<GLint>(target, v[0], 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord1f(GLenum target, GLfloat s) {
  texcoord<GLfloat>(target, s, 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord1fv(GLenum target, const GLfloat* v) {
  texcoord<GLfloat>(target, v[0], 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord1d(GLenum target, GLdouble s) {
  texcoord<GLdouble>(target, s, 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord1dv(GLenum target, const GLdouble* v) {
  texcoord<GLdouble>(target, v[0], 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2s(GLenum target, GLshort s, GLshort t) {
  texcoord<GLshort>(target, s, t, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2sv(GLenum target, const GLshort* v) {
  texcoord<GLshort>(target, v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2i(GLenum target, GLint s, GLint t) {
  texcoord<GLint>(target, s, t, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2iv(GLenum target, const GLint* v) {
  texcoord<GLint>(target, v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2f(GLenum target, GLfloat s, GLfloat t) {
  texcoord<GLfloat>(target, s, t, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2fv(GLenum target, const GLfloat* v) {
  texcoord<GLfloat>(target, v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2d(GLenum target, GLdouble s, GLdouble t) {
  texcoord<GLdouble>(target, s, t, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2dv(GLenum target, const GLdouble* v) {
  texcoord<GLdouble>(target, v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3s(GLenum target, GLshort s, GLshort t, GLshort r) {
  texcoord<GLshort>(target, s, t, r, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3sv(GLenum target, const GLshort* v) {
  texcoord<GLshort>(target, v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3i(GLenum target, GLint s, GLint t, GLint r) {
  texcoord<GLint>(target, s, t, r, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3iv(GLenum target, const GLint* v) {
  texcoord<GLint>(target, v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3f(GLenum target, GLfloat s, GLfloat t, GLfloat r) {
  texcoord<GLfloat>(target, s, t, r, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3fv(GLenum target, const GLfloat* v) {
  texcoord<GLfloat>(target, v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3d(GLenum target, GLdouble s, GLdouble t, GLdouble r) {
  texcoord<GLdouble>(target, s, t, r, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3dv(GLenum target, const GLdouble* v) {
  texcoord<GLdouble>(target, v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord4s(GLenum target, GLshort s, GLshort t, GLshort r, GLshort q) {
  texcoord<GLshort>(target, s, t, r, q);
}
GLAPI void GLAPIENTRY glMultiTexCoord4sv(GLenum target, const GLshort* v) {
  texcoord<GLshort>(target, v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glMultiTexCoord4i(GLenum target, GLint s, GLint t, GLint r, GLint q) {
  texcoord<GLint>(target, s, t, r, q);
}
GLAPI void GLAPIENTRY glMultiTexCoord4iv(GLenum target, const GLint* v) {
  texcoord<GLint>(target, v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glMultiTexCoord4f(GLenum target, GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  texcoord<GLfloat>(target, s, t, r, q);
}
GLAPI void GLAPIENTRY glMultiTexCoord4fv(GLenum target, const GLfloat* v) {
  texcoord<GLfloat>(target, v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glMultiTexCoord4d(GLenum target, GLdouble s, GLdouble t, GLdouble r,
                                        GLdouble q) {
  texcoord<GLdouble>(target, s, t, r, q);
}
GLAPI void GLAPIENTRY glMultiTexCoord4dv(GLenum target, const GLdouble* v) {
  texcoord<GLdouble>(target, v[0], v[1], v[2], v[3]);
}

GLAPI void GLAPIENTRY glMultiTexCoord1sARB(GLenum target, GLshort s) {
  texcoord<GLshort>(target, s, 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord1svARB(GLenum target, const GLshort* v) {
  texcoord<GLshort>(target, v[0], 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord1iARB(GLenum target, GLint s) {
  texcoord<GLint>(target, s, 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord1ivARB(GLenum target, const GLint* v) {
  texcoord<GLint>(target, v[0], 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord1fARB(GLenum target, GLfloat s) {
  texcoord<GLfloat>(target, s, 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord1fvARB(GLenum target, const GLfloat* v) {
  texcoord<GLfloat>(target, v[0], 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord1dARB(GLenum target, GLdouble s) {
  texcoord<GLdouble>(target, s, 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord1dvARB(GLenum target, const GLdouble* v) {
  texcoord<GLdouble>(target, v[0], 0, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2sARB(GLenum target, GLshort s, GLshort t) {
  texcoord<GLshort>(target, s, t, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2svARB(GLenum target, const GLshort* v) {
  texcoord<GLshort>(target, v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2iARB(GLenum target, GLint s, GLint t) {
  texcoord<GLint>(target, s, t, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2ivARB(GLenum target, const GLint* v) {
  texcoord<GLint>(target, v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2fARB(GLenum target, GLfloat s, GLfloat t) {
  texcoord<GLfloat>(target, s, t, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2fvARB(GLenum target, const GLfloat* v) {
  texcoord<GLfloat>(target, v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2dARB(GLenum target, GLdouble s, GLdouble t) {
  texcoord<GLdouble>(target, s, t, 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord2dvARB(GLenum target, const GLdouble* v) {
  texcoord<GLdouble>(target, v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3sARB(GLenum target, GLshort s, GLshort t, GLshort r) {
  texcoord<GLshort>(target, s, t, r, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3svARB(GLenum target, const GLshort* v) {
  texcoord<GLshort>(target, v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3iARB(GLenum target, GLint s, GLint t, GLint r) {
  texcoord<GLint>(target, s, t, r, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3ivARB(GLenum target, const GLint* v) {
  texcoord<GLint>(target, v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3fARB(GLenum target, GLfloat s, GLfloat t, GLfloat r) {
  texcoord<GLfloat>(target, s, t, r, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3fvARB(GLenum target, const GLfloat* v) {
  texcoord<GLfloat>(target, v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3dARB(GLenum target, GLdouble s, GLdouble t, GLdouble r) {
  texcoord<GLdouble>(target, s, t, r, 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord3dvARB(GLenum target, const GLdouble* v) {
  texcoord<GLdouble>(target, v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glMultiTexCoord4sARB(GLenum target, GLshort s, GLshort t, GLshort r,
                                           GLshort q) {
  texcoord<GLshort>(target, s, t, r, q);
}
GLAPI void GLAPIENTRY glMultiTexCoord4svARB(GLenum target, const GLshort* v) {
  texcoord<GLshort>(target, v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glMultiTexCoord4iARB(GLenum target, GLint s, GLint t, GLint r, GLint q) {
  texcoord<GLint>(target, s, t, r, q);
}
GLAPI void GLAPIENTRY glMultiTexCoord4ivARB(GLenum target, const GLint* v) {
  texcoord<GLint>(target, v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glMultiTexCoord4fARB(GLenum target, GLfloat s, GLfloat t, GLfloat r,
                                           GLfloat q) {
  texcoord<GLfloat>(target, s, t, r, q);
}
GLAPI void GLAPIENTRY glMultiTexCoord4fvARB(GLenum target, const GLfloat* v) {
  texcoord<GLfloat>(target, v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glMultiTexCoord4dARB(GLenum target, GLdouble s, GLdouble t, GLdouble r,
                                           GLdouble q) {
  texcoord<GLdouble>(target, s, t, r, q);
}
GLAPI void GLAPIENTRY glMultiTexCoord4dvARB(GLenum target, const GLdouble* v) {
  texcoord<GLdouble>(target, v[0], v[1], v[2], v[3]);
}

}  // extern "C"
