// GLU 1.3 §2 and §3: gluGetString, gluCheckExtension, gluErrorString.
#include <cstdio>
#include <cstring>

#include "gl/gl_headers.hpp"
// glu.h after gl_headers.hpp, which sets GL_GLEXT_PROTOTYPES for gl.h.
#include <GL/glu.h>

namespace {

struct ErrorText {
  GLenum code;
  const char* text;
};

// The strings programs print, worded as in the GLU that programs are
// written against (SGI's, as Mesa ships it), so logs read the same. NURBS
// errors (the
// NURBS renderer is not implemented, so Candela never raises them) get a
// numbered generic text below.
constexpr ErrorText kErrorTexts[] = {
    {GL_NO_ERROR, "no error"},
    {GL_INVALID_ENUM, "invalid enumerant"},
    {GL_INVALID_VALUE, "invalid value"},
    {GL_INVALID_OPERATION, "invalid operation"},
    {GL_STACK_OVERFLOW, "stack overflow"},
    {GL_STACK_UNDERFLOW, "stack underflow"},
    {GL_OUT_OF_MEMORY, "out of memory"},
    {GL_INVALID_FRAMEBUFFER_OPERATION, "invalid framebuffer operation"},
    {GL_TABLE_TOO_LARGE, "table too large"},
    {GLU_INVALID_ENUM, "invalid enumerant"},
    {GLU_INVALID_VALUE, "invalid value"},
    {GLU_OUT_OF_MEMORY, "out of memory"},
    {GLU_INCOMPATIBLE_GL_VERSION, "incompatible gl version"},
    {GLU_INVALID_OPERATION, "invalid operation"},
    {GLU_TESS_ERROR1, "gluTessBeginPolygon() must precede a gluTessEndPolygon()"},
    {GLU_TESS_ERROR2, "gluTessBeginContour() must precede a gluTessEndContour()"},
    {GLU_TESS_ERROR3, "gluTessEndPolygon() must follow a gluTessBeginPolygon()"},
    {GLU_TESS_ERROR4, "gluTessEndContour() must follow a gluTessBeginContour()"},
    {GLU_TESS_ERROR5, "a coordinate is too large"},
    {GLU_TESS_ERROR6, "need combine callback"},
};

// "NURBS error 1" … "NURBS error 37", built once.
const char* nurbs_error_text(GLenum code) {
  constexpr int kCount = GLU_NURBS_ERROR37 - GLU_NURBS_ERROR1 + 1;
  static char texts[kCount][24];
  static const bool kFilled = [] {
    for (int i = 0; i < kCount; ++i)
      std::snprintf(texts[i], sizeof texts[i], "NURBS error %d", i + 1);
    return true;
  }();
  (void)kFilled;
  return texts[code - GLU_NURBS_ERROR1];
}

}  // namespace

extern "C" {

GLAPI const GLubyte* GLAPIENTRY gluErrorString(GLenum error) {
  for (const ErrorText& entry : kErrorTexts)
    if (entry.code == error) return reinterpret_cast<const GLubyte*>(entry.text);
  if (error >= GLU_NURBS_ERROR1 && error <= GLU_NURBS_ERROR37)
    return reinterpret_cast<const GLubyte*>(nurbs_error_text(error));
  return nullptr;  // not an error code: GLU returns NULL
}

GLAPI const GLubyte* GLAPIENTRY gluGetString(GLenum name) {
  switch (name) {
    case GLU_VERSION:
      return reinterpret_cast<const GLubyte*>("1.3");
    case GLU_EXTENSIONS:
      // The NURBS and tessellator objects are not implemented yet, so none
      // of their extensions is claimed.
      return reinterpret_cast<const GLubyte*>("");
    default:
      return nullptr;
  }
}

// True when `name` is one whole space-separated word of `extensions`.
GLAPI GLboolean GLAPIENTRY gluCheckExtension(const GLubyte* name, const GLubyte* extensions) {
  if (!name || !extensions) return GL_FALSE;
  const char* word = reinterpret_cast<const char*>(name);
  const size_t length = std::strlen(word);
  if (length == 0 || std::strchr(word, ' ')) return GL_FALSE;
  for (const char* p = reinterpret_cast<const char*>(extensions); *p;) {
    const size_t run = std::strcspn(p, " ");
    if (run == length && std::strncmp(p, word, length) == 0) return GL_TRUE;
    p += run;
    while (*p == ' ') ++p;
  }
  return GL_FALSE;
}

}  // extern "C"
