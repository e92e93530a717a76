#include "gl/dispatch.hpp"

namespace candela::gl {
namespace {
thread_local Context* current = nullptr;
}  // namespace

Context* current_context() {
  return current;
}
void set_current_context(Context* context) {
  current = context;
}

void record_error(Context& context, GLenum error) {
  if (context.error == GL_NO_ERROR) context.error = error;
}

bool reject_inside_begin_end(Context& context) {
  if (!context.begin_end.active) return false;
  record_error(context, GL_INVALID_OPERATION);
  return true;
}

}  // namespace candela::gl
