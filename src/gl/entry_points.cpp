#include "gl/entry_points.hpp"

#include <array>
#include <cstring>

namespace candela::gl {
namespace {

#define CANDELA_ENTRY(function)                          \
  EntryPoint {                                           \
#function, reinterpret_cast < OSMESAproc>(&function) \
  }

// Grouped by the api_*.cpp file that defines them; add a line with every
// new entry point (tests/gl/entry_points_test.cpp checks the list against
// the library's exported symbols).
const std::array kEntryPoints{
    // osmesa.cpp
    CANDELA_ENTRY(OSMesaCreateContext),
    CANDELA_ENTRY(OSMesaCreateContextExt),
    CANDELA_ENTRY(OSMesaCreateContextAttribs),
    CANDELA_ENTRY(OSMesaDestroyContext),
    CANDELA_ENTRY(OSMesaMakeCurrent),
    CANDELA_ENTRY(OSMesaGetCurrentContext),
    CANDELA_ENTRY(OSMesaPixelStore),
    CANDELA_ENTRY(OSMesaGetIntegerv),
    CANDELA_ENTRY(OSMesaGetDepthBuffer),
    CANDELA_ENTRY(OSMesaGetColorBuffer),
    CANDELA_ENTRY(OSMesaGetProcAddress),
    CANDELA_ENTRY(OSMesaColorClamp),
    CANDELA_ENTRY(OSMesaPostprocess),
    // api_errors.cpp, api_sync.cpp
    CANDELA_ENTRY(glGetError),
    CANDELA_ENTRY(glFlush),
    CANDELA_ENTRY(glFinish),
    // api_state.cpp
    CANDELA_ENTRY(glEnable),
    CANDELA_ENTRY(glDisable),
    CANDELA_ENTRY(glIsEnabled),
    // api_get.cpp
    CANDELA_ENTRY(glGetBooleanv),
    CANDELA_ENTRY(glGetIntegerv),
    CANDELA_ENTRY(glGetFloatv),
    CANDELA_ENTRY(glGetDoublev),
    CANDELA_ENTRY(glGetPointerv),
    CANDELA_ENTRY(glGetString),
    // api_matrix.cpp
    CANDELA_ENTRY(glMatrixMode),
    CANDELA_ENTRY(glLoadIdentity),
    CANDELA_ENTRY(glLoadMatrixf),
    CANDELA_ENTRY(glLoadMatrixd),
    CANDELA_ENTRY(glMultMatrixf),
    CANDELA_ENTRY(glMultMatrixd),
    CANDELA_ENTRY(glLoadTransposeMatrixf),
    CANDELA_ENTRY(glLoadTransposeMatrixd),
    CANDELA_ENTRY(glMultTransposeMatrixf),
    CANDELA_ENTRY(glMultTransposeMatrixd),
    CANDELA_ENTRY(glTranslatef),
    CANDELA_ENTRY(glTranslated),
    CANDELA_ENTRY(glRotatef),
    CANDELA_ENTRY(glRotated),
    CANDELA_ENTRY(glScalef),
    CANDELA_ENTRY(glScaled),
    CANDELA_ENTRY(glFrustum),
    CANDELA_ENTRY(glOrtho),
    CANDELA_ENTRY(glPushMatrix),
    CANDELA_ENTRY(glPopMatrix),
    // api_viewport.cpp
    CANDELA_ENTRY(glViewport),
    CANDELA_ENTRY(glDepthRange),
    CANDELA_ENTRY(glClipPlane),
    CANDELA_ENTRY(glGetClipPlane),
    // api_raster_state.cpp
    CANDELA_ENTRY(glShadeModel),
    CANDELA_ENTRY(glPolygonMode),
    CANDELA_ENTRY(glCullFace),
    CANDELA_ENTRY(glFrontFace),
    CANDELA_ENTRY(glPointSize),
    CANDELA_ENTRY(glLineWidth),
    CANDELA_ENTRY(glLineStipple),
    CANDELA_ENTRY(glPolygonStipple),
    CANDELA_ENTRY(glGetPolygonStipple),
    CANDELA_ENTRY(glPolygonOffset),
    CANDELA_ENTRY(glHint),
    // api_fragment.cpp
    CANDELA_ENTRY(glDepthFunc),
    CANDELA_ENTRY(glDepthMask),
    CANDELA_ENTRY(glColorMask),
    CANDELA_ENTRY(glScissor),
    CANDELA_ENTRY(glClearColor),
    CANDELA_ENTRY(glClearDepth),
    CANDELA_ENTRY(glClear),
    CANDELA_ENTRY(glDrawBuffer),
    CANDELA_ENTRY(glReadBuffer),
    // api_pixels.cpp
    CANDELA_ENTRY(glPixelStorei),
    CANDELA_ENTRY(glPixelStoref),
    CANDELA_ENTRY(glReadPixels),
    // api_attrib.cpp
    CANDELA_ENTRY(glPushAttrib),
    CANDELA_ENTRY(glPopAttrib),
};

#undef CANDELA_ENTRY

}  // namespace

std::span<const EntryPoint> entry_points() {
  return kEntryPoints;
}

OSMESAproc find_entry_point(const char* name) {
  for (const EntryPoint& entry : kEntryPoints)
    if (std::strcmp(entry.name, name) == 0) return entry.address;
  return nullptr;
}

}  // namespace candela::gl
