// glMultiDrawArrays and glMultiDrawElements (GL 1.4 §2.8,
// EXT_multi_draw_arrays): primcount draws of the arrays, each exactly the
// glDrawArrays / glDrawElements it stands for — also when compiled into a
// display list, which records those draws (§5.4: the arrays are read at
// the call).
//
// Errors, reported when the command executes (compiled into a list, at
// playback), in Mesa's order (probed): a negative primcount is
// GL_INVALID_VALUE, then a bad mode GL_INVALID_ENUM (also with primcount 0),
// then (elements) a bad index type GL_INVALID_ENUM, then a negative count
// GL_INVALID_VALUE; nothing is drawn when any check fails. Between glBegin
// and glEnd every form is GL_INVALID_OPERATION.
#include "gl/begin_end.hpp"
#include "gl/dispatch.hpp"
#include "gl/gl_headers.hpp"

using namespace candela;

namespace {

// Records `error` (or GL_INVALID_OPERATION inside glBegin/glEnd) when the
// command executes; GL_NO_ERROR checks only glBegin/glEnd.
void submit_multi_draw_error(GLenum error) {
  gl::submit([error](gl::Context& c) {
    if (!gl::reject_inside_begin_end(c) && error != GL_NO_ERROR) gl::record_error(c, error);
  });
}

bool any_negative(const GLsizei* count, GLsizei primcount) {
  for (GLsizei i = 0; i < primcount; ++i)
    if (count[i] < 0) return true;
  return false;
}

bool valid_index_type(GLenum type) {
  return type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_UNSIGNED_INT;
}

}  // namespace

extern "C" {

// Null arrays with primcount > 0 have nothing to read: nothing is drawn.
GLAPI void GLAPIENTRY glMultiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count,
                                        GLsizei primcount) {
  if (!gl::entry_context()) return;
  if (primcount < 0) return submit_multi_draw_error(GL_INVALID_VALUE);
  if (!gl::primitive_from_gl(mode)) return submit_multi_draw_error(GL_INVALID_ENUM);
  if (primcount == 0 || !first || !count) return submit_multi_draw_error(GL_NO_ERROR);
  if (any_negative(count, primcount)) return submit_multi_draw_error(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < primcount; ++i) glDrawArrays(mode, first[i], count[i]);
}

GLAPI void GLAPIENTRY glMultiDrawElements(GLenum mode, const GLsizei* count, GLenum type,
                                          const void* const* indices, GLsizei primcount) {
  if (!gl::entry_context()) return;
  if (primcount < 0) return submit_multi_draw_error(GL_INVALID_VALUE);
  if (!gl::primitive_from_gl(mode)) return submit_multi_draw_error(GL_INVALID_ENUM);
  if (!valid_index_type(type)) return submit_multi_draw_error(GL_INVALID_ENUM);
  if (primcount == 0 || !count || !indices) return submit_multi_draw_error(GL_NO_ERROR);
  if (any_negative(count, primcount)) return submit_multi_draw_error(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < primcount; ++i) glDrawElements(mode, count[i], type, indices[i]);
}

// GL_EXT_multi_draw_arrays
GLAPI void GLAPIENTRY glMultiDrawArraysEXT(GLenum mode, const GLint* first, const GLsizei* count,
                                           GLsizei primcount) {
  glMultiDrawArrays(mode, first, count, primcount);
}
GLAPI void GLAPIENTRY glMultiDrawElementsEXT(GLenum mode, const GLsizei* count, GLenum type,
                                             const void* const* indices, GLsizei primcount) {
  glMultiDrawElements(mode, count, type, indices, primcount);
}

}  // extern "C"
