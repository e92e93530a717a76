// The display-list commands (spec 2.1 §5.4): naming (glGenLists,
// glDeleteLists, glIsList), compiling (glNewList / glEndList) and executing
// (glCallList, glCallLists with glListBase).
//
// Consumes: the context's DisplayListState (gl/display_list.hpp); recording
// itself happens in gl::submit (gl/dispatch.hpp).
// Produces: stored lists, and their commands run against the context.
// Where the spec leaves room, Mesa's behaviour is followed: names reserved by
// glGenLists are lists for glIsList; calls nested deeper than
// GL_MAX_LIST_NESTING are ignored without an error; a list deleted (or
// replaced) while it is compiled is stored by glEndList all the same.
#pragma once

#include <optional>
#include <vector>

#include "gl/context.hpp"
#include "gl/gl_headers.hpp"

namespace candela::gl {

GLuint gen_lists(Context& context, GLsizei range);
void new_list(Context& context, GLuint name, GLenum mode);
void end_list(Context& context);
void delete_lists(Context& context, GLuint first, GLsizei range);
bool is_list(Context& context, GLuint name);

// Runs list `name` (nothing if it does not exist or nesting is too deep).
void call_list(Context& context, GLuint name);
// glCallLists after decoding: runs list_base + offset for each offset.
void call_lists(Context& context, const std::vector<GLuint>& offsets);
void set_list_base(Context& context, GLuint base);

// The bytes of one glCallLists name of `type` (GL_BYTE … GL_4_BYTES), or
// nothing for another enum.
std::optional<int> call_lists_element_size(GLenum type);
// Decodes `count` names of `type` (table 5.1 of the spec) into offsets from
// the list base, wrapping modulo 2^32 as Mesa does; `type` must be valid.
std::vector<GLuint> decode_call_lists(GLsizei count, GLenum type, const void* names);

}  // namespace candela::gl
