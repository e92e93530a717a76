// The headless main loop (DESIGN.md, "Headless GLUT"). glutMainLoop first
// calls every window's reshape callback with its size, then renders
// CANDELA_GLUT_FRAMES frames (default 1). Each frame, in order:
//   1. pending glutReshapeWindow sizes are applied and reshape callbacks run;
//   2. the frame's scripted key (CANDELA_GLUT_KEYS, one per frame) goes to
//      the first window, key down then key up;
//   3. timers whose deadline the simulated clock has reached run, earliest
//      first (the clock reads floor(frame · 1000 / 60) ms: 60 frames a
//      simulated second, whatever the real time);
//   4. the idle callback runs once;
//   5. every window's display callback runs. A double-buffered window shows
//      what glutSwapBuffers last swapped; a single-buffered one shows its
//      buffer when the display callback returns (where a program calls
//      glFlush: the same image).
// Frames are written to CANDELA_GLUT_OUTPUT (default "<window title>.png"):
// every frame when the path holds "%d", otherwise the last. Sub-windows are
// composited into their parent's image. After the last frame the program
// exits with status 0; glutLeaveMainLoop makes glutMainLoop return instead.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/image.hpp"
#include "core/png_io.hpp"
#include "glut/glut_script.hpp"
#include "glut/glut_state.hpp"

namespace candela::glut {
namespace {

constexpr int kFramesPerSecond = 60;

struct LoopSettings {
  int frames = 1;
  std::string output;  // empty: each window's default path
  std::vector<ScriptedKey> keys;
};

// Bad settings are the user's input: say which and why, exit 2.
[[noreturn]] void bad_setting(const std::string& message) {
  std::fprintf(stderr, "candela glut: %s\n", message.c_str());
  std::exit(2);
}

LoopSettings read_settings() {
  LoopSettings settings;
  if (const char* frames = std::getenv("CANDELA_GLUT_FRAMES")) {
    std::optional<int> count = parse_frame_count(frames);
    if (!count)
      bad_setting(std::string("CANDELA_GLUT_FRAMES must be a positive integer, not '") + frames +
                  "'");
    settings.frames = *count;
  }
  if (const char* output = std::getenv("CANDELA_GLUT_OUTPUT")) settings.output = output;
  if (const char* keys = std::getenv("CANDELA_GLUT_KEYS")) {
    std::string error;
    settings.keys = parse_key_script(keys, error);
    if (!error.empty()) bad_setting("CANDELA_GLUT_KEYS: not a key: " + error);
  }
  return settings;
}

void select(Window& window) {
  state().current_window = window.id;
  make_current(window);
}

std::vector<Window*> windows_in_order() {
  std::vector<Window*> list;
  for (auto& [id, window] : state().windows) list.push_back(window.get());
  return list;
}

void deliver_reshapes() {
  for (Window* window : windows_in_order()) {
    apply_requested_size(*window);
    if (!window->visibility_reported) {
      window->visibility_reported = true;
      select(*window);
      if (window->callbacks.window_status) window->callbacks.window_status(GLUT_FULLY_RETAINED);
      if (window->callbacks.visibility) window->callbacks.visibility(GLUT_VISIBLE);
    }
    if (!window->reshape_due) continue;
    window->reshape_due = false;
    select(*window);
    if (window->callbacks.reshape)
      window->callbacks.reshape(window->width, window->height);
    else
      glViewport(0, 0, window->width, window->height);  // GLUT's default reshape
  }
}

// The key goes to the first top-level window, pointer at its centre.
void deliver_key(const ScriptedKey& key) {
  std::vector<Window*> list = windows_in_order();
  if (list.empty()) return;
  Window& window = *list.front();
  select(window);
  GlutState& s = state();
  const int x = window.width / 2, y = window.height / 2;
  s.modifiers = key.modifiers;
  s.in_input_callback = true;
  const WindowCallbacks& c = window.callbacks;
  if (key.special) {
    if (c.special) c.special(key.code, x, y);
    if (find_window(window.id) && c.special_up) c.special_up(key.code, x, y);
  } else {
    const auto character = static_cast<unsigned char>(key.code);
    if (c.keyboard) c.keyboard(character, x, y);
    if (find_window(window.id) && c.keyboard_up) c.keyboard_up(character, x, y);
  }
  s.in_input_callback = false;
  s.modifiers = 0;
}

// Timers due by now, earliest first; ones registered while these run wait
// for a later frame even when due at once, so a zero-delay timer that
// re-registers itself cannot stall the loop.
void run_due_timers() {
  GlutState& s = state();
  std::vector<Timer> due;
  while (!s.timers.empty() && s.timers.begin()->first <= s.clock_ms) {
    due.push_back(s.timers.begin()->second);
    s.timers.erase(s.timers.begin());
  }
  for (const Timer& timer : due) timer.callback(timer.value);
}

void display_windows() {
  for (Window* window : windows_in_order()) {
    if (!find_window(window->id) || !window->visible) continue;
    select(*window);
    window->redisplay = false;
    if (window->callbacks.display) window->callbacks.display();
    Window* still_there = find_window(window->id);
    if (still_there && !(still_there->display_mode & GLUT_DOUBLE)) {
      glFinish();
      still_there->front = still_there->pixels;
      still_there->shown_once = true;
    }
  }
}

// The window's image, top row first, with its sub-windows drawn over it at
// their positions (GLUT places sub-windows from the parent's top-left). A
// window on a screen is opaque whatever its alpha channel holds, so the
// image is too.
ImageRgba8 window_image(const Window& window) {
  ImageRgba8 image(window.width, window.height);
  const std::vector<uint8_t>& source = window.shown_once ? window.front : window.pixels;
  for (int y = 0; y < window.height; ++y)
    for (int x = 0; x < window.width; ++x) {
      const size_t at = (static_cast<size_t>(window.height - 1 - y) * window.width + x) * 4;
      image.at(x, y) = Rgba8{source[at], source[at + 1], source[at + 2], 255};
    }
  for (const auto& [id, child] : state().windows) {
    if (child->parent != window.id || !child->visible) continue;
    const ImageRgba8 inner = window_image(*child);
    for (int y = 0; y < inner.height(); ++y)
      for (int x = 0; x < inner.width(); ++x) {
        const int px = child->x + x, py = child->y + y;
        if (px >= 0 && py >= 0 && px < image.width() && py < image.height())
          image.at(px, py) = inner.at(x, y);
      }
  }
  return image;
}

void write_frames(const LoopSettings& settings, int frame) {
  int index = 0;
  for (Window* window : windows_in_order()) {
    if (window->parent != 0) continue;
    if (!window->shown_once && (window->display_mode & GLUT_DOUBLE))
      warning("window %d never called glutSwapBuffers; writing its back buffer", window->id);
    const std::string pattern =
        settings.output.empty() ? default_output_path(window->title) : settings.output;
    const std::string path =
        window_output_path(frame_output_path(pattern, frame), index++, window->id);
    const Status written = write_png(path, window_image(*window));
    if (!written) bad_setting("cannot write the frame: " + written.error());
  }
}

// One frame of the loop (steps 1–5 above); the clock reads this frame's time.
void run_frame(const LoopSettings& settings, int frame) {
  GlutState& s = state();
  s.clock_ms = static_cast<uint64_t>(frame) * 1000 / kFramesPerSecond;
  deliver_reshapes();
  if (frame < static_cast<int>(settings.keys.size())) deliver_key(settings.keys[frame]);
  run_due_timers();
  if (s.idle) s.idle();
  display_windows();
}

void check_display_callbacks() {
  for (Window* window : windows_in_order())
    if (!window->callbacks.display)
      fatal("ERROR:  No display callback registered for window %d", window->id);
}

}  // namespace
}  // namespace candela::glut

using namespace candela::glut;

extern "C" {

void glutMainLoop(void) {
  require_initialized("glutMainLoop");
  GlutState& s = state();
  if (s.windows.empty()) fatal("ERROR:  glutMainLoop called with no windows existing");
  check_display_callbacks();
  const LoopSettings settings = read_settings();
  const bool every_frame = has_frame_number(settings.output);
  s.leave_main_loop = false;
  for (int frame = 0; frame < settings.frames; ++frame) {
    run_frame(settings, frame);
    const bool last = frame + 1 == settings.frames || s.leave_main_loop || s.windows.empty();
    if (!s.windows.empty() && (every_frame || last)) write_frames(settings, frame);
    if (s.leave_main_loop) return;
    if (s.windows.empty()) break;
  }
  std::exit(0);
}

void glutMainLoopEvent(void) {
  require_initialized("glutMainLoopEvent");
  static int frame = 0;
  run_frame(read_settings(), frame++);
}

void glutLeaveMainLoop(void) {
  state().leave_main_loop = true;
}

void glutExit(void) {
  std::vector<int> ids;
  for (const auto& [id, window] : state().windows)
    if (window->parent == 0) ids.push_back(id);
  for (int id : ids) destroy_window_tree(id);
  state() = GlutState{};
}

}  // extern "C"
