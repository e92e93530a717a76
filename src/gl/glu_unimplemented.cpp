// The parts of GLU 1.3 Candela does not implement yet: the NURBS renderer
// (§7) and the polygon tessellator (§5). They are defined so that programs
// which only reference them link; a call prints one clear line on stderr
// per function (once) and does nothing: the constructors return NULL,
// which GLU's own functions accept.
#include <cstdio>
#include <mutex>
#include <set>
#include <string>

#include "gl/gl_headers.hpp"
// glu.h after gl_headers.hpp, which sets GL_GLEXT_PROTOTYPES for gl.h.
#include <GL/glu.h>

namespace {

void report_unimplemented(const char* function, const char* part) {
  static std::mutex mutex;
  static std::set<std::string> reported;
  std::lock_guard lock(mutex);
  if (!reported.insert(function).second) return;
  std::fprintf(stderr, "candela: %s: the GLU %s is not implemented; the call does nothing\n",
               function, part);
}

void nurbs(const char* function) {
  report_unimplemented(function, "NURBS renderer");
}
void tess(const char* function) {
  report_unimplemented(function, "tessellator");
}

}  // namespace

extern "C" {

// NURBS (§7).
GLAPI GLUnurbs* GLAPIENTRY gluNewNurbsRenderer(void) {
  nurbs("gluNewNurbsRenderer");
  return nullptr;
}
GLAPI void GLAPIENTRY gluDeleteNurbsRenderer(GLUnurbs*) {
  nurbs("gluDeleteNurbsRenderer");
}
GLAPI void GLAPIENTRY gluBeginCurve(GLUnurbs*) {
  nurbs("gluBeginCurve");
}
GLAPI void GLAPIENTRY gluEndCurve(GLUnurbs*) {
  nurbs("gluEndCurve");
}
GLAPI void GLAPIENTRY gluBeginSurface(GLUnurbs*) {
  nurbs("gluBeginSurface");
}
GLAPI void GLAPIENTRY gluEndSurface(GLUnurbs*) {
  nurbs("gluEndSurface");
}
GLAPI void GLAPIENTRY gluBeginTrim(GLUnurbs*) {
  nurbs("gluBeginTrim");
}
GLAPI void GLAPIENTRY gluEndTrim(GLUnurbs*) {
  nurbs("gluEndTrim");
}
GLAPI void GLAPIENTRY gluGetNurbsProperty(GLUnurbs*, GLenum, GLfloat*) {
  nurbs("gluGetNurbsProperty");
}
GLAPI void GLAPIENTRY gluLoadSamplingMatrices(GLUnurbs*, const GLfloat*, const GLfloat*,
                                              const GLint*) {
  nurbs("gluLoadSamplingMatrices");
}
GLAPI void GLAPIENTRY gluNurbsCallback(GLUnurbs*, GLenum, _GLUfuncptr) {
  nurbs("gluNurbsCallback");
}
GLAPI void GLAPIENTRY gluNurbsCallbackData(GLUnurbs*, GLvoid*) {
  nurbs("gluNurbsCallbackData");
}
GLAPI void GLAPIENTRY gluNurbsCallbackDataEXT(GLUnurbs*, GLvoid*) {
  nurbs("gluNurbsCallbackDataEXT");
}
GLAPI void GLAPIENTRY gluNurbsCurve(GLUnurbs*, GLint, GLfloat*, GLint, GLfloat*, GLint, GLenum) {
  nurbs("gluNurbsCurve");
}
GLAPI void GLAPIENTRY gluNurbsProperty(GLUnurbs*, GLenum, GLfloat) {
  nurbs("gluNurbsProperty");
}
GLAPI void GLAPIENTRY gluNurbsSurface(GLUnurbs*, GLint, GLfloat*, GLint, GLfloat*, GLint, GLint,
                                      GLfloat*, GLint, GLint, GLenum) {
  nurbs("gluNurbsSurface");
}
GLAPI void GLAPIENTRY gluPwlCurve(GLUnurbs*, GLint, GLfloat*, GLint, GLenum) {
  nurbs("gluPwlCurve");
}

// Tessellation (§5), including the GLU 1.1 polygon calls.
GLAPI GLUtesselator* GLAPIENTRY gluNewTess(void) {
  tess("gluNewTess");
  return nullptr;
}
GLAPI void GLAPIENTRY gluDeleteTess(GLUtesselator*) {
  tess("gluDeleteTess");
}
GLAPI void GLAPIENTRY gluTessBeginPolygon(GLUtesselator*, GLvoid*) {
  tess("gluTessBeginPolygon");
}
GLAPI void GLAPIENTRY gluTessEndPolygon(GLUtesselator*) {
  tess("gluTessEndPolygon");
}
GLAPI void GLAPIENTRY gluTessBeginContour(GLUtesselator*) {
  tess("gluTessBeginContour");
}
GLAPI void GLAPIENTRY gluTessEndContour(GLUtesselator*) {
  tess("gluTessEndContour");
}
GLAPI void GLAPIENTRY gluTessVertex(GLUtesselator*, GLdouble*, GLvoid*) {
  tess("gluTessVertex");
}
GLAPI void GLAPIENTRY gluTessCallback(GLUtesselator*, GLenum, _GLUfuncptr) {
  tess("gluTessCallback");
}
GLAPI void GLAPIENTRY gluTessNormal(GLUtesselator*, GLdouble, GLdouble, GLdouble) {
  tess("gluTessNormal");
}
GLAPI void GLAPIENTRY gluTessProperty(GLUtesselator*, GLenum, GLdouble) {
  tess("gluTessProperty");
}
GLAPI void GLAPIENTRY gluGetTessProperty(GLUtesselator*, GLenum, GLdouble* data) {
  tess("gluGetTessProperty");
  if (data) *data = 0.0;
}
GLAPI void GLAPIENTRY gluBeginPolygon(GLUtesselator*) {
  tess("gluBeginPolygon");
}
GLAPI void GLAPIENTRY gluNextContour(GLUtesselator*, GLenum) {
  tess("gluNextContour");
}
GLAPI void GLAPIENTRY gluEndPolygon(GLUtesselator*) {
  tess("gluEndPolygon");
}

}  // extern "C"
