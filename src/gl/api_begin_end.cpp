// glBegin / glEnd (spec 2.1 §2.6). The work is in gl/begin_end.hpp.
#include "gl/begin_end.hpp"
#include "gl/dispatch.hpp"
#include "gl/gl_headers.hpp"

using namespace candela;

extern "C" {

GLAPI void GLAPIENTRY glBegin(GLenum mode) {
  gl::submit([=](gl::Context& c) { gl::begin_primitive(c, mode); });
}

GLAPI void GLAPIENTRY glEnd(void) {
  gl::submit([](gl::Context& c) { gl::end_primitive(c); });
}

}  // extern "C"
