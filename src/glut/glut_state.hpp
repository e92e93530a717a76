// The state of the headless GLUT (DESIGN.md, "Headless GLUT"): windows,
// their callbacks and offscreen buffers, menus, timers on a simulated clock.
//
// GLUT here is written against the public OSMesa, GL and GLU APIs only —
// no Candela internals — so the same sources also build over Mesa's
// OSMesa, which is how the tests get a reference GLUT for the differential
// comparison (tests/glut/). Every window is an OSMesa context rendering
// into an RGBA8 buffer of the window's size.
//
// GLUT is single-threaded by definition (one main loop, callbacks on that
// thread), so the state is one process-wide object.
#pragma once

// The library builds with hidden visibility; the GLUT API alone is exported
// (freeglut's header marks nothing, so its declarations are made default
// here, and the definitions inherit that).
#pragma GCC visibility push(default)
#include <GL/freeglut.h>
#include <GL/osmesa.h>
#include <GL/osmesa_candela.h>
#pragma GCC visibility pop

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace candela::glut {

struct WindowCallbacks {
  void (*display)() = nullptr;
  void (*reshape)(int, int) = nullptr;
  void (*keyboard)(unsigned char, int, int) = nullptr;
  void (*keyboard_up)(unsigned char, int, int) = nullptr;
  void (*special)(int, int, int) = nullptr;
  void (*special_up)(int, int, int) = nullptr;
  void (*mouse)(int, int, int, int) = nullptr;
  void (*mouse_wheel)(int, int, int, int) = nullptr;
  void (*motion)(int, int) = nullptr;
  void (*passive_motion)(int, int) = nullptr;
  void (*visibility)(int) = nullptr;
  void (*window_status)(int) = nullptr;
  void (*entry)(int) = nullptr;
  void (*position)(int, int) = nullptr;
  void (*close)() = nullptr;
  void (*overlay_display)() = nullptr;
};

struct Window {
  int id = 0;
  int parent = 0;  // 0 for a top-level window
  std::string title;
  int x = 0, y = 0, width = 0, height = 0;
  int requested_width = 0, requested_height = 0;  // glutReshapeWindow, applied between frames
  unsigned display_mode = 0;
  OSMesaContext context = nullptr;
  std::vector<uint8_t> pixels;  // what GL draws into (RGBA8, bottom row first)
  std::vector<uint8_t> front;   // the last frame shown: swapped or flushed
  bool shown_once = false;      // `front` holds a frame
  bool redisplay = true;        // a display is due (GLUT posts one for a new window)
  bool reshape_due = true;      // the reshape callback has not seen the size yet
  bool visible = true;
  bool visibility_reported = false;
  WindowCallbacks callbacks;
  void* user_data = nullptr;
  int attached_menu[3] = {0, 0, 0};  // per mouse button
};

struct MenuItem {
  std::string label;
  int value = 0;  // the callback value, or the submenu id
  bool submenu = false;
};

struct Menu {
  int id = 0;
  void (*callback)(int) = nullptr;
  std::vector<MenuItem> items;
  void* user_data = nullptr;
};

struct Timer {
  void (*callback)(int) = nullptr;
  int value = 0;
  uint64_t sequence = 0;  // registration order breaks ties between equal deadlines
};

// The screen GLUT reports (glutGet(GLUT_SCREEN_*)) and glutFullScreen fills.
inline constexpr int kScreenWidth = 1920, kScreenHeight = 1080;
inline constexpr int kScreenWidthMm = 508, kScreenHeightMm = 286;  // a 23" 16:9 monitor

struct GlutState {
  bool initialized = false;
  std::string program_name = "glut";
  int init_x = -1, init_y = -1, init_width = 300, init_height = 300;
  unsigned init_display_mode = GLUT_RGBA | GLUT_SINGLE | GLUT_DEPTH;
  std::map<int, std::unique_ptr<Window>> windows;
  int next_window_id = 1;
  int current_window = 0;
  std::map<int, std::unique_ptr<Menu>> menus;
  int next_menu_id = 1;
  int current_menu = 0;
  // Deadline (simulated ms) → timers; multimap keeps registration order.
  std::multimap<uint64_t, Timer> timers;
  uint64_t timer_sequence = 0;
  uint64_t clock_ms = 0;  // GLUT_ELAPSED_TIME: simulated, advanced per frame
  void (*idle)() = nullptr;
  void (*menu_status)(int, int, int) = nullptr;
  void (*menu_state)(int) = nullptr;
  int modifiers = 0;  // glutGetModifiers, valid inside input callbacks
  bool in_input_callback = false;
  bool leave_main_loop = false;
  int action_on_window_close = GLUT_ACTION_EXIT;
  // Samples per pixel of GLUT_MULTISAMPLE windows (freeglut's
  // glutSetOption(GLUT_MULTISAMPLE, n), default 4).
  int multisample_samples = 4;
};

GlutState& state();

// The window `id` if it exists, else nullptr.
Window* find_window(int id);
// The current window; GLUT's own fatal error when there is none, naming
// `function` as freeglut does.
Window& current_window(const char* function);

// freeglut's messages: "freeglut (PROGRAM): MESSAGE" on stderr; fatal
// errors exit with status 1, as freeglut's do.
[[noreturn]] void fatal(const char* format, ...) __attribute__((format(printf, 1, 2)));
void warning(const char* format, ...) __attribute__((format(printf, 1, 2)));
// The check every GLUT function but glutInit* makes first.
void require_initialized(const char* function);

// Makes `window`'s context current on its buffer (after a resize too).
void make_current(Window& window);

// Applies a pending glutReshapeWindow: a new buffer, and the reshape
// callback due.
void apply_requested_size(Window& window);

// The window and its sub-windows, children first (glutDestroyWindow).
void destroy_window_tree(int id);

}  // namespace candela::glut
