#include "glut/glut_state.hpp"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>

namespace candela::glut {

GlutState& state() {
  static GlutState the_state;
  return the_state;
}

Window* find_window(int id) {
  auto it = state().windows.find(id);
  return it == state().windows.end() ? nullptr : it->second.get();
}

Window& current_window(const char* function) {
  Window* window = find_window(state().current_window);
  if (!window) fatal("ERROR:  Function <%s> called with no current window defined.", function);
  return *window;
}

namespace {
void print_message(const char* format, va_list arguments) {
  std::fprintf(stderr, "freeglut (%s): ", state().program_name.c_str());
  std::vfprintf(stderr, format, arguments);
  std::fputc('\n', stderr);
}
}  // namespace

void fatal(const char* format, ...) {
  va_list arguments;
  va_start(arguments, format);
  print_message(format, arguments);
  va_end(arguments);
  std::exit(1);
}

void warning(const char* format, ...) {
  va_list arguments;
  va_start(arguments, format);
  print_message(format, arguments);
  va_end(arguments);
}

void require_initialized(const char* function) {
  if (state().initialized) return;
  std::fprintf(stderr, "freeglut  ERROR:  Function <%s> called without first calling 'glutInit'.\n",
               function);
  std::exit(1);
}

void make_current(Window& window) {
  const size_t bytes = static_cast<size_t>(window.width) * static_cast<size_t>(window.height) * 4;
  if (window.pixels.size() != bytes) window.pixels.assign(bytes, 0);
  if (!OSMesaMakeCurrent(window.context, window.pixels.data(), GL_UNSIGNED_BYTE, window.width,
                         window.height))
    fatal("ERROR:  could not make the context of window %d current (%dx%d)", window.id,
          window.width, window.height);
}

}  // namespace candela::glut
