// The ARB- and EXT-suffixed names of core functions, for programs written
// against the extensions before they became core (GL 1.2-1.4): each is the
// core entry point under its extension name, with the same behaviour, as the
// extension specifications define them. Exported and listed in
// entry_points.cpp; gl/gl_version.cpp advertises an extension only when all
// of its functions are here.
#include "gl/gl_headers.hpp"

extern "C" {

// GL_ARB_transpose_matrix
GLAPI void GLAPIENTRY glLoadTransposeMatrixfARB(const GLfloat* m) {
  glLoadTransposeMatrixf(m);
}
GLAPI void GLAPIENTRY glLoadTransposeMatrixdARB(const GLdouble* m) {
  glLoadTransposeMatrixd(m);
}
GLAPI void GLAPIENTRY glMultTransposeMatrixfARB(const GLfloat* m) {
  glMultTransposeMatrixf(m);
}
GLAPI void GLAPIENTRY glMultTransposeMatrixdARB(const GLdouble* m) {
  glMultTransposeMatrixd(m);
}

// GL_ARB_window_pos
GLAPI void GLAPIENTRY glWindowPos2dARB(GLdouble x, GLdouble y) {
  glWindowPos2d(x, y);
}
GLAPI void GLAPIENTRY glWindowPos2dvARB(const GLdouble* v) {
  glWindowPos2dv(v);
}
GLAPI void GLAPIENTRY glWindowPos2fARB(GLfloat x, GLfloat y) {
  glWindowPos2f(x, y);
}
GLAPI void GLAPIENTRY glWindowPos2fvARB(const GLfloat* v) {
  glWindowPos2fv(v);
}
GLAPI void GLAPIENTRY glWindowPos2iARB(GLint x, GLint y) {
  glWindowPos2i(x, y);
}
GLAPI void GLAPIENTRY glWindowPos2ivARB(const GLint* v) {
  glWindowPos2iv(v);
}
GLAPI void GLAPIENTRY glWindowPos2sARB(GLshort x, GLshort y) {
  glWindowPos2s(x, y);
}
GLAPI void GLAPIENTRY glWindowPos2svARB(const GLshort* v) {
  glWindowPos2sv(v);
}
GLAPI void GLAPIENTRY glWindowPos3dARB(GLdouble x, GLdouble y, GLdouble z) {
  glWindowPos3d(x, y, z);
}
GLAPI void GLAPIENTRY glWindowPos3dvARB(const GLdouble* v) {
  glWindowPos3dv(v);
}
GLAPI void GLAPIENTRY glWindowPos3fARB(GLfloat x, GLfloat y, GLfloat z) {
  glWindowPos3f(x, y, z);
}
GLAPI void GLAPIENTRY glWindowPos3fvARB(const GLfloat* v) {
  glWindowPos3fv(v);
}
GLAPI void GLAPIENTRY glWindowPos3iARB(GLint x, GLint y, GLint z) {
  glWindowPos3i(x, y, z);
}
GLAPI void GLAPIENTRY glWindowPos3ivARB(const GLint* v) {
  glWindowPos3iv(v);
}
GLAPI void GLAPIENTRY glWindowPos3sARB(GLshort x, GLshort y, GLshort z) {
  glWindowPos3s(x, y, z);
}
GLAPI void GLAPIENTRY glWindowPos3svARB(const GLshort* v) {
  glWindowPos3sv(v);
}

// GL_EXT_blend_color, EXT_blend_minmax / EXT_blend_subtract, EXT_blend_func_separate,
// EXT_blend_equation_separate
GLAPI void GLAPIENTRY glBlendColorEXT(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  glBlendColor(red, green, blue, alpha);
}
GLAPI void GLAPIENTRY glBlendEquationEXT(GLenum mode) {
  glBlendEquation(mode);
}
GLAPI void GLAPIENTRY glBlendFuncSeparateEXT(GLenum sfactor_rgb, GLenum dfactor_rgb,
                                             GLenum sfactor_alpha, GLenum dfactor_alpha) {
  glBlendFuncSeparate(sfactor_rgb, dfactor_rgb, sfactor_alpha, dfactor_alpha);
}
GLAPI void GLAPIENTRY glBlendEquationSeparateEXT(GLenum mode_rgb, GLenum mode_alpha) {
  glBlendEquationSeparate(mode_rgb, mode_alpha);
}

// GL_EXT_draw_range_elements
GLAPI void GLAPIENTRY glDrawRangeElementsEXT(GLenum mode, GLuint start, GLuint end, GLsizei count,
                                             GLenum type, const void* indices) {
  glDrawRangeElements(mode, start, end, count, type, indices);
}

// GL_EXT_subtexture
GLAPI void GLAPIENTRY glTexSubImage1DEXT(GLenum target, GLint level, GLint xoffset, GLsizei width,
                                         GLenum format, GLenum type, const void* pixels) {
  glTexSubImage1D(target, level, xoffset, width, format, type, pixels);
}
GLAPI void GLAPIENTRY glTexSubImage2DEXT(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                         GLsizei width, GLsizei height, GLenum format, GLenum type,
                                         const void* pixels) {
  glTexSubImage2D(target, level, xoffset, yoffset, width, height, format, type, pixels);
}

// GL_EXT_texture_object
GLAPI GLboolean GLAPIENTRY glAreTexturesResidentEXT(GLsizei n, const GLuint* textures,
                                                    GLboolean* residences) {
  return glAreTexturesResident(n, textures, residences);
}
GLAPI void GLAPIENTRY glBindTextureEXT(GLenum target, GLuint texture) {
  glBindTexture(target, texture);
}
GLAPI void GLAPIENTRY glDeleteTexturesEXT(GLsizei n, const GLuint* textures) {
  glDeleteTextures(n, textures);
}
GLAPI void GLAPIENTRY glGenTexturesEXT(GLsizei n, GLuint* textures) {
  glGenTextures(n, textures);
}
GLAPI GLboolean GLAPIENTRY glIsTextureEXT(GLuint texture) {
  return glIsTexture(texture);
}
GLAPI void GLAPIENTRY glPrioritizeTexturesEXT(GLsizei n, const GLuint* textures,
                                              const GLclampf* priorities) {
  glPrioritizeTextures(n, textures, priorities);
}

// GL_EXT_fog_coord (glFogCoordPointerEXT is with glFogCoordPointer in api_fog.cpp)
GLAPI void GLAPIENTRY glFogCoordfEXT(GLfloat coord) {
  glFogCoordf(coord);
}
GLAPI void GLAPIENTRY glFogCoordfvEXT(const GLfloat* coord) {
  glFogCoordfv(coord);
}
GLAPI void GLAPIENTRY glFogCoorddEXT(GLdouble coord) {
  glFogCoordd(coord);
}
GLAPI void GLAPIENTRY glFogCoorddvEXT(const GLdouble* coord) {
  glFogCoorddv(coord);
}

}  // extern "C"
