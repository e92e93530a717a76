// glutInit and the glutInit* settings that apply to windows created later
// (GLUT 3 specification §2), plus freeglut's glutSetOption / glutExit.
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "glut/glut_state.hpp"

namespace candela::glut {
namespace {

// X11 geometry "WxH+X+Y" (any part may be missing), as -geometry takes it.
void parse_geometry(const char* text) {
  int width = 0, height = 0, x = 0, y = 0;
  char sign_x = '+', sign_y = '+';
  GlutState& s = state();
  if (std::sscanf(text, "%dx%d%c%d%c%d", &width, &height, &sign_x, &x, &sign_y, &y) >= 2 &&
      width > 0 && height > 0) {
    s.init_width = width;
    s.init_height = height;
  }
  const char* offset = std::strpbrk(text, "+-");
  if (offset && std::sscanf(offset, "%c%d%c%d", &sign_x, &x, &sign_y, &y) == 4) {
    s.init_x = sign_x == '-' ? -x : x;
    s.init_y = sign_y == '-' ? -y : y;
  }
}

// Removes argv[index] (and `count` - 1 following) and shifts the rest down.
void drop_arguments(int* argc, char** argv, int index, int count) {
  for (int i = index; i + count <= *argc; ++i) argv[i] = argv[i + count];
  *argc -= count;
}

// GLUT's own flags: recognised, applied where they mean something headless
// (-geometry), and removed so the program sees only its own arguments.
void parse_glut_flags(int* argc, char** argv) {
  for (int i = 1; i < *argc;) {
    const std::string flag = argv[i];
    const bool takes_value = flag == "-display" || flag == "-geometry";
    if (takes_value) {
      if (i + 1 >= *argc) fatal("-%s option requires an argument", flag.c_str() + 1);
      if (flag == "-geometry") parse_geometry(argv[i + 1]);
      drop_arguments(argc, argv, i, 2);
    } else if (flag == "-direct" || flag == "-indirect" || flag == "-iconic" ||
               flag == "-gldebug" || flag == "-sync") {
      drop_arguments(argc, argv, i, 1);
    } else {
      ++i;
    }
  }
}

unsigned parse_display_string(const char* text) {
  // "rgb" / "rgba" need no flag: RGBA is the only colour model.
  unsigned mode = 0;
  bool single = true;
  std::string words = text ? text : "";
  for (size_t start = 0; start < words.size();) {
    size_t end = words.find_first_of(" \t", start);
    if (end == std::string::npos) end = words.size();
    std::string word = words.substr(start, end - start);
    const size_t comparator = word.find_first_of("=<>!~");
    // "samples=8" (or >=, <=, …) also says how many: the window gets that
    // many or the next count the GL supports.
    const size_t number =
        comparator != std::string::npos ? word.find_first_not_of("=<>!~", comparator) : comparator;
    const std::string bound = number != std::string::npos ? word.substr(number) : "";
    if (comparator != std::string::npos) word.resize(comparator);
    if (word == "samples" && !bound.empty() && std::isdigit(static_cast<unsigned char>(bound[0])))
      state().multisample_samples = std::atoi(bound.c_str());
    if (word == "alpha") mode |= GLUT_ALPHA;
    if (word == "double") single = false;
    if (word == "depth") mode |= GLUT_DEPTH;
    if (word == "stencil") mode |= GLUT_STENCIL;
    if (word == "acc" || word == "acca") mode |= GLUT_ACCUM;
    if (word == "samples") mode |= GLUT_MULTISAMPLE;
    start = end + 1;
  }
  return mode | (single ? GLUT_SINGLE : GLUT_DOUBLE) | GLUT_RGBA;
}

// GL calls with no window (before glutCreateWindow, or with none left)
// have no context to go to; a real libGL drops them silently, and Mesa
// names them only under MESA_DEBUG. Said once, here, and the program goes
// on as it would with freeglut. Over a GL without Candela's no-context
// callback (the tests' GLUT over Mesa) there is no message.
void report_gl_without_window() {
  static bool reported = false;
  if (reported) return;
  reported = true;
  warning("a GL function was called with no current window (before glutCreateWindow?): ignored");
}

void watch_for_gl_without_window() {
  using SetCallback = void (*)(void (*)());
  if (auto set =
          reinterpret_cast<SetCallback>(OSMesaGetProcAddress("OSMesaSetNoContextCallbackCANDELA")))
    set(report_gl_without_window);
}

}  // namespace
}  // namespace candela::glut

using namespace candela::glut;

extern "C" {

void glutInit(int* argc, char** argv) {
  GlutState& s = state();
  if (s.initialized) fatal("illegal glutInit() reinitialization attempt");
  if (argc && argv && *argc > 0 && argv[0]) s.program_name = argv[0];
  if (argc && argv) parse_glut_flags(argc, argv);
  watch_for_gl_without_window();
  s.initialized = true;
}

void glutInitWindowSize(int width, int height) {
  if (width > 0 && height > 0) {
    state().init_width = width;
    state().init_height = height;
  }
}

void glutInitWindowPosition(int x, int y) {
  state().init_x = x;
  state().init_y = y;
}

void glutInitDisplayMode(unsigned int mode) {
  state().init_display_mode = mode;
}

void glutInitDisplayString(const char* text) {
  state().init_display_mode = parse_display_string(text);
}

// A compatibility-profile GL 1.x context is what every window gets; the
// requests are accepted so programs that make them run.
void glutInitContextVersion(int, int) {}
void glutInitContextFlags(int) {}
void glutInitContextProfile(int) {}

void glutSetOption(GLenum option, int value) {
  if (option == GLUT_ACTION_ON_WINDOW_CLOSE) state().action_on_window_close = value;
  if (option == GLUT_INIT_WINDOW_WIDTH && value > 0) state().init_width = value;
  if (option == GLUT_INIT_WINDOW_HEIGHT && value > 0) state().init_height = value;
  if (option == GLUT_INIT_WINDOW_X) state().init_x = value;
  if (option == GLUT_INIT_WINDOW_Y) state().init_y = value;
  if (option == GLUT_INIT_DISPLAY_MODE) state().init_display_mode = static_cast<unsigned>(value);
  if (option == GLUT_MULTISAMPLE && value >= 0) state().multisample_samples = value;
}

}  // extern "C"
