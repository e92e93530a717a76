// The client-side vertex array state (spec 2.1 §2.8): the glXxxPointer
// commands with their validation, glEnableClientState, glClientActiveTexture,
// glInterleavedArrays (table 2.5) and glPushClientAttrib / glPopClientAttrib
// (§6.1.14).
//
// Consumes: the arguments of those commands. Produces: the context's
// ClientState (gl/client_state.hpp) and client attribute stack. None of these
// commands is compiled into a display list; all are errors between glBegin
// and glEnd. Where several arguments are wrong, the error is the one Mesa
// reports (stride, then type, then size — probed).
#pragma once

#include "gl/context.hpp"
#include "gl/gl_headers.hpp"

namespace candela::gl {

// Which array a pointer command sets; each has its own valid sizes and types.
enum class ArrayKind {
  kVertex,
  kNormal,
  kColor,
  kTexcoord,
  kEdgeFlag,
  kSecondaryColor,
  kFogCoord,
  kIndex
};

// Validates and stores one array pointer (glVertexPointer and friends); the
// texture coordinate array is the client active unit's.
void set_array_pointer(Context& context, ArrayKind kind, GLint size, GLenum type, GLsizei stride,
                       const void* pointer);

// glEnableClientState / glDisableClientState.
void set_client_state(Context& context, GLenum array, bool enabled);
void set_client_active_texture(Context& context, GLenum texture);

// glInterleavedArrays: sets and enables the arrays of `format` (table 2.5).
void set_interleaved_arrays(Context& context, GLenum format, GLsizei stride, const void* pointer);

void push_client_attrib(Context& context, GLbitfield mask);
void pop_client_attrib(Context& context);

// The bytes of one component of `type` (GL_BYTE … GL_DOUBLE), 0 for another.
int component_size(GLenum type);

}  // namespace candela::gl
