// glGetError (spec §2.5): returns the pending error and clears it.
#include "gl/dispatch.hpp"

extern "C" GLenum glGetError(void) {
  GLenum result = GL_NO_ERROR;
  candela::gl::with_context([&](candela::gl::Context& c) {
    if (candela::gl::reject_inside_begin_end(c)) {
      // The spec makes glGetError between glBegin and glEnd an error
      // itself; it is recorded and reported by the next glGetError.
      return;
    }
    result = c.error;
    c.error = GL_NO_ERROR;
  });
  return result;
}
