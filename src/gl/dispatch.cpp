#include "gl/dispatch.hpp"

#include <atomic>

namespace candela::gl {
namespace {
thread_local Context* current = nullptr;
// Process-wide, as the window system's error handlers are.
std::atomic<void (*)()> no_context_callback{nullptr};
}  // namespace

Context* entry_context() {
  if (current) return current;
  if (void (*callback)() = no_context_callback.load(std::memory_order_relaxed)) callback();
  return nullptr;
}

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

extern "C" void OSMesaSetNoContextCallbackCANDELA(void (*callback)(void)) {
  candela::gl::no_context_callback.store(callback, std::memory_order_relaxed);
}
