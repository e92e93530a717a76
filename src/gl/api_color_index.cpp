// The colour-index state commands in an RGBA context (spec 1.5 §2.7,
// §2.8, §4.2.2, §4.2.3): glClearIndex (GL_INDEX_CLEAR_VALUE) and
// glIndexMask (GL_INDEX_WRITEMASK), both GL_COLOR_BUFFER_BIT state and
// compiled into display lists, and glIndexPointer (GL_INDEX_ARRAY, client
// state, never compiled). Every Candela context is RGBA: the state is kept
// and reported, and nothing renders differently for it (§4.2.2: the index
// mask applies in colour-index mode only; §4.2.3: glClear clears colour
// buffers with the RGBA clear value). glIndex (the current index) lives
// with the other current attributes in api_vertex.cpp.
#include <algorithm>
#include <cmath>

#include "gl/dispatch.hpp"
#include "gl/vertex_array_state.hpp"

using namespace candela::gl;

extern "C" {

void glClearIndex(GLfloat c) {
  submit([=](Context& context) {
    if (reject_inside_begin_end(context)) return;
    // An index without fraction bits (§4.2.3 leaves their number open):
    // truncated toward zero, as Mesa stores it.
    context.state.color_buffer.index_clear_value =
        std::isnan(c) ? 0 : static_cast<int>(std::clamp(double{c}, -2147483648.0, 2147483647.0));
  });
}

void glIndexMask(GLuint mask) {
  submit([=](Context& context) {
    if (reject_inside_begin_end(context)) return;
    context.state.color_buffer.index_mask = mask;
  });
}

void glIndexPointer(GLenum type, GLsizei stride, const GLvoid* pointer) {
  with_context([=](Context& context) {
    set_array_pointer(context, ArrayKind::kIndex, 1, type, stride, pointer);
  });
}

}  // extern "C"
