// Display lists (spec 2.1 §5.4). glGenLists, glNewList, glEndList,
// glDeleteLists and glIsList are never compiled into a list; glCallList,
// glCallLists and glListBase are, and glCallList(s) are legal between
// glBegin and glEnd. The work is in gl/display_lists.hpp.
#include <new>
#include <vector>

#include "gl/dispatch.hpp"
#include "gl/display_lists.hpp"
#include "gl/gl_headers.hpp"

using namespace candela;

extern "C" {

GLAPI GLuint GLAPIENTRY glGenLists(GLsizei range) {
  GLuint first = 0;
  gl::with_context([&](gl::Context& c) { first = gl::gen_lists(c, range); });
  return first;
}

GLAPI void GLAPIENTRY glNewList(GLuint list, GLenum mode) {
  gl::with_context([=](gl::Context& c) { gl::new_list(c, list, mode); });
}

GLAPI void GLAPIENTRY glEndList(void) {
  gl::with_context([](gl::Context& c) { gl::end_list(c); });
}

GLAPI void GLAPIENTRY glDeleteLists(GLuint list, GLsizei range) {
  gl::with_context([=](gl::Context& c) { gl::delete_lists(c, list, range); });
}

GLAPI GLboolean GLAPIENTRY glIsList(GLuint list) {
  bool result = false;
  gl::with_context([&](gl::Context& c) { result = gl::is_list(c, list); });
  return result ? GL_TRUE : GL_FALSE;
}

GLAPI void GLAPIENTRY glCallList(GLuint list) {
  gl::submit([=](gl::Context& c) { gl::call_list(c, list); });
}

// The names are decoded (and so copied) at the call: a display list that
// records glCallLists keeps them, and adds the list base when it runs. Bad
// arguments are recorded too and reported when the list runs, as Mesa does.
GLAPI void GLAPIENTRY glCallLists(GLsizei n, GLenum type, const GLvoid* lists) {
  if (n < 0 || !gl::call_lists_element_size(type)) {
    // The type is checked first, even for n <= 0 (Mesa).
    const GLenum error = !gl::call_lists_element_size(type) ? GL_INVALID_ENUM : GL_INVALID_VALUE;
    return gl::submit([error](gl::Context& c) { gl::record_error(c, error); });
  }
  if (n == 0 || lists == nullptr) return;
  std::vector<GLuint> offsets;
  try {
    offsets = gl::decode_call_lists(n, type, lists);
  } catch (const std::bad_alloc&) {  // exceptions must not cross the C API
    return gl::submit([](gl::Context& c) { gl::record_error(c, GL_OUT_OF_MEMORY); });
  }
  gl::submit([offsets = std::move(offsets)](gl::Context& c) { gl::call_lists(c, offsets); });
}

GLAPI void GLAPIENTRY glListBase(GLuint base) {
  gl::submit([=](gl::Context& c) { gl::set_list_base(c, base); });
}

}  // extern "C"
