// Vertex arrays (spec 2.1 §2.8): the pointer and enable commands (client
// state, never compiled into display lists), glArrayElement (legal between
// glBegin and glEnd) and the draws. The draws read the arrays at the call,
// so a display list records the vertices, not the pointers (§5.4). Errors
// of the draws are reported when the command executes, in Mesa's order:
// inside glBegin/glEnd, then count, then mode, then index type.
#include <new>
#include <stdexcept>

#include "gl/begin_end.hpp"
#include "gl/dispatch.hpp"
#include "gl/gl_headers.hpp"
#include "gl/vertex_array_fetch.hpp"
#include "gl/vertex_array_state.hpp"

using namespace candela;

namespace {

void set_pointer(gl::ArrayKind kind, GLint size, GLenum type, GLsizei stride,
                 const GLvoid* pointer) {
  gl::with_context(
      [=](gl::Context& c) { gl::set_array_pointer(c, kind, size, type, stride, pointer); });
}

// Records (or reports) `error` as the effect of a draw command.
void submit_draw_error(GLenum error) {
  gl::submit([error](gl::Context& c) {
    if (!gl::reject_inside_begin_end(c)) gl::record_error(c, error);
  });
}

// The draw itself, now or at display-list playback.
void execute_draw(gl::Context& c, pipeline::Primitive primitive, gl::GatheredVertices& gathered) {
  if (gl::reject_inside_begin_end(c)) return;
  gl::refresh_current_attributes(c.state.current, gathered);
  if (!gathered.vertices.empty()) gl::draw_vertices(c, primitive, gathered.vertices);
}

// Gathers with `gather(out)` and draws. Executed at once, the vertices go
// into the context's scratch buffer (no allocation per draw once warm);
// compiled into a list, into a copy the list keeps. A count too large to
// hold is GL_OUT_OF_MEMORY (exceptions must not cross the C API).
template <class Gather>
void gather_and_submit_draw(gl::Context& context, pipeline::Primitive primitive, Gather gather) {
  try {
    if (!context.lists.is_compiling()) {
      gather(context.array_scratch);
      return execute_draw(context, primitive, context.array_scratch);
    }
    gl::GatheredVertices gathered;
    gather(gathered);
    gl::submit([primitive, gathered = std::move(gathered)](gl::Context& c) mutable {
      execute_draw(c, primitive, gathered);
    });
  } catch (const std::bad_alloc&) {
    return submit_draw_error(GL_OUT_OF_MEMORY);
  } catch (const std::length_error&) {
    return submit_draw_error(GL_OUT_OF_MEMORY);
  }
}

bool valid_index_type(GLenum type) {
  return type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_UNSIGNED_INT;
}

void draw_elements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
  gl::Context* context = gl::entry_context();
  if (!context) return;
  if (count < 0) return submit_draw_error(GL_INVALID_VALUE);
  const auto primitive = gl::primitive_from_gl(mode);
  if (!primitive) return submit_draw_error(GL_INVALID_ENUM);
  if (!valid_index_type(type)) return submit_draw_error(GL_INVALID_ENUM);
  if (indices == nullptr) count = 0;  // no element buffers: nothing to read
  gather_and_submit_draw(*context, *primitive, [&](gl::GatheredVertices& out) {
    gl::gather_indexed_vertices(*context, count, type, indices, out);
  });
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  set_pointer(gl::ArrayKind::kVertex, size, type, stride, ptr);
}
GLAPI void GLAPIENTRY glNormalPointer(GLenum type, GLsizei stride, const GLvoid* ptr) {
  set_pointer(gl::ArrayKind::kNormal, 3, type, stride, ptr);
}
GLAPI void GLAPIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  set_pointer(gl::ArrayKind::kColor, size, type, stride, ptr);
}
GLAPI void GLAPIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride,
                                        const GLvoid* ptr) {
  set_pointer(gl::ArrayKind::kTexcoord, size, type, stride, ptr);
}
GLAPI void GLAPIENTRY glEdgeFlagPointer(GLsizei stride, const GLvoid* ptr) {
  set_pointer(gl::ArrayKind::kEdgeFlag, 1, GL_UNSIGNED_BYTE, stride, ptr);
}

GLAPI void GLAPIENTRY glEnableClientState(GLenum cap) {
  gl::with_context([=](gl::Context& c) { gl::set_client_state(c, cap, true); });
}
GLAPI void GLAPIENTRY glDisableClientState(GLenum cap) {
  gl::with_context([=](gl::Context& c) { gl::set_client_state(c, cap, false); });
}
GLAPI void GLAPIENTRY glClientActiveTexture(GLenum texture) {
  gl::with_context([=](gl::Context& c) { gl::set_client_active_texture(c, texture); });
}
GLAPI void GLAPIENTRY glClientActiveTextureARB(GLenum texture) {
  glClientActiveTexture(texture);
}

GLAPI void GLAPIENTRY glInterleavedArrays(GLenum format, GLsizei stride, const GLvoid* pointer) {
  gl::with_context([=](gl::Context& c) { gl::set_interleaved_arrays(c, format, stride, pointer); });
}

GLAPI void GLAPIENTRY glPushClientAttrib(GLbitfield mask) {
  gl::with_context([=](gl::Context& c) { gl::push_client_attrib(c, mask); });
}
GLAPI void GLAPIENTRY glPopClientAttrib(void) {
  gl::with_context([](gl::Context& c) { gl::pop_client_attrib(c); });
}

// A negative index reads before the array (Mesa crashes): ignored here.
GLAPI void GLAPIENTRY glArrayElement(GLint i) {
  gl::Context* context = gl::entry_context();
  if (!context || i < 0) return;
  gl::submit([element = gl::fetch_array_element(*context, i)](gl::Context& c) {
    gl::apply_array_element(c, element);
  });
}

// A negative `first` is no error in Mesa (GL 2.1 names none); it draws nothing.
GLAPI void GLAPIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  gl::Context* context = gl::entry_context();
  if (!context) return;
  if (count < 0) return submit_draw_error(GL_INVALID_VALUE);
  const auto primitive = gl::primitive_from_gl(mode);
  if (!primitive) return submit_draw_error(GL_INVALID_ENUM);
  if (first < 0) count = 0;
  gather_and_submit_draw(*context, *primitive, [&](gl::GatheredVertices& out) {
    gl::gather_vertex_range(*context, first, count, out);
  });
}

GLAPI void GLAPIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type,
                                     const GLvoid* indices) {
  draw_elements(mode, count, type, indices);
}

// Indices outside [start, end] are drawn all the same (the spec leaves the
// result undefined; Mesa draws them).
GLAPI void GLAPIENTRY glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count,
                                          GLenum type, const GLvoid* indices) {
  if (end < start) {
    if (gl::entry_context()) submit_draw_error(GL_INVALID_VALUE);
    return;
  }
  draw_elements(mode, count, type, indices);
}

}  // extern "C"
