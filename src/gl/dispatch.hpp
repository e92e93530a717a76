// How an entry point reaches the context (STYLE.md habit 4: the current
// context is the only global, thread-local, read only by entry points).
//
//   extern "C" void glShadeModel(GLenum mode) {
//     gl::submit([=](gl::Context& c) { gl::set_shade_model(c, mode); });
//   }
//
// submit() executes the command, or records it into the display list being
// compiled (and executes it too under GL_COMPILE_AND_EXECUTE). Commands that
// are never compiled into lists (spec §5.4: glGenLists, glReadPixels, glGet*,
// client state, …) use with_context() instead. With no current context both
// do nothing.
#pragma once

#include <utility>

#include "gl/context.hpp"

namespace candela::gl {

Context* current_context();
void set_current_context(Context* context);

// The context a GL entry point works on: the current one, or nullptr after
// reporting the call to the no-context callback, if one is set. The
// callback is Candela's OSMesaSetNoContextCallbackCANDELA
// (docs/extensions.md): the headless GLUT uses it to name GL calls made
// before a window exists, which would otherwise vanish silently.
Context* entry_context();

// Records `error` unless an earlier one is still pending (glGetError
// returns the first and clears it; spec §2.5).
void record_error(Context& context, GLenum error);

// The check most commands start with: GL_INVALID_OPERATION between
// glBegin and glEnd. Returns true (and records the error) when inside.
bool reject_inside_begin_end(Context& context);

template <class Command>
void with_context(Command&& command) {
  if (Context* context = entry_context()) std::forward<Command>(command)(*context);
}

template <class Command>
void submit(Command&& command) {
  Context* context = entry_context();
  if (!context) return;
  DisplayListState& lists = context->lists;
  if (lists.is_compiling()) {
    lists.compiling.commands.emplace_back(command);
    if (lists.compile_mode != GL_COMPILE_AND_EXECUTE) return;
  }
  std::forward<Command>(command)(*context);
}

}  // namespace candela::gl
