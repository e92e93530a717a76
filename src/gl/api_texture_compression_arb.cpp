// GL_ARB_texture_compression's names of the GL 1.3 compressed texture
// functions (api_texture_compression.cpp): each the core entry point under
// its extension name, with the same behaviour.
#include "gl/gl_headers.hpp"

extern "C" {

GLAPI void GLAPIENTRY glCompressedTexImage1DARB(GLenum target, GLint level, GLenum internalformat,
                                                GLsizei width, GLint border, GLsizei imageSize,
                                                const GLvoid* data) {
  glCompressedTexImage1D(target, level, internalformat, width, border, imageSize, data);
}
GLAPI void GLAPIENTRY glCompressedTexImage2DARB(GLenum target, GLint level, GLenum internalformat,
                                                GLsizei width, GLsizei height, GLint border,
                                                GLsizei imageSize, const GLvoid* data) {
  glCompressedTexImage2D(target, level, internalformat, width, height, border, imageSize, data);
}
GLAPI void GLAPIENTRY glCompressedTexImage3DARB(GLenum target, GLint level, GLenum internalformat,
                                                GLsizei width, GLsizei height, GLsizei depth,
                                                GLint border, GLsizei imageSize,
                                                const GLvoid* data) {
  glCompressedTexImage3D(target, level, internalformat, width, height, depth, border, imageSize,
                         data);
}
GLAPI void GLAPIENTRY glCompressedTexSubImage1DARB(GLenum target, GLint level, GLint xoffset,
                                                   GLsizei width, GLenum format, GLsizei imageSize,
                                                   const GLvoid* data) {
  glCompressedTexSubImage1D(target, level, xoffset, width, format, imageSize, data);
}
GLAPI void GLAPIENTRY glCompressedTexSubImage2DARB(GLenum target, GLint level, GLint xoffset,
                                                   GLint yoffset, GLsizei width, GLsizei height,
                                                   GLenum format, GLsizei imageSize,
                                                   const GLvoid* data) {
  glCompressedTexSubImage2D(target, level, xoffset, yoffset, width, height, format, imageSize,
                            data);
}
GLAPI void GLAPIENTRY glCompressedTexSubImage3DARB(GLenum target, GLint level, GLint xoffset,
                                                   GLint yoffset, GLint zoffset, GLsizei width,
                                                   GLsizei height, GLsizei depth, GLenum format,
                                                   GLsizei imageSize, const GLvoid* data) {
  glCompressedTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth, format,
                            imageSize, data);
}
GLAPI void GLAPIENTRY glGetCompressedTexImageARB(GLenum target, GLint level, GLvoid* img) {
  glGetCompressedTexImage(target, level, img);
}

}  // extern "C"
