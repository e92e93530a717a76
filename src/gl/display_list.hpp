// Display lists (spec §5.4): the commands a list records, and the state of
// list compilation. Owned by the display-list code (api_lists.cpp); read by
// gl/dispatch.hpp to decide between executing and recording a command.
#pragma once

#include <functional>
#include <unordered_map>
#include <vector>

#include "gl/gl_headers.hpp"

namespace candela::gl {

struct Context;

// A recorded command: the entry point's work with its arguments captured by
// value at compile time (pointers are dereferenced then, as the spec says).
using ListCommand = std::function<void(Context&)>;

struct DisplayList {
  std::vector<ListCommand> commands;
};

struct DisplayListState {
  std::unordered_map<GLuint, DisplayList> lists;
  GLuint compiling_name = 0;  // 0 when not compiling (glNewList … glEndList)
  GLenum compile_mode = 0;    // GL_COMPILE or GL_COMPILE_AND_EXECUTE
  DisplayList compiling;
  GLuint list_base = 0;  // glListBase
  int call_depth = 0;    // nesting of glCallList, limited to GL_MAX_LIST_NESTING

  bool is_compiling() const { return compiling_name != 0; }
};

}  // namespace candela::gl
