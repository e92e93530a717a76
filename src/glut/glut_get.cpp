// State queries (GLUT 3 specification §9) and the freeglut extras that only
// answer questions: glutGet, glutDeviceGet, glutGetModifiers, glutLayerGet,
// glutExtensionSupported, glutGetProcAddress; plus the colour-index,
// game-mode and video-resize calls, which a headless RGBA GLUT answers with
// "not possible".
#include <cstring>

#include "glut/glut_state.hpp"

namespace candela::glut {
namespace {

// The GL's own answer for the current window's framebuffer.
int gl_integer(GLenum name) {
  GLint value = 0;
  glGetIntegerv(name, &value);
  return value;
}

int window_query(const Window& w, GLenum query) {
  switch (query) {
    case GLUT_WINDOW_X:
      return w.x;
    case GLUT_WINDOW_Y:
      return w.y;
    case GLUT_WINDOW_WIDTH:
      return w.width;
    case GLUT_WINDOW_HEIGHT:
      return w.height;
    case GLUT_WINDOW_BUFFER_SIZE:
      return 32;
    case GLUT_WINDOW_RED_SIZE:
      return gl_integer(GL_RED_BITS);
    case GLUT_WINDOW_GREEN_SIZE:
      return gl_integer(GL_GREEN_BITS);
    case GLUT_WINDOW_BLUE_SIZE:
      return gl_integer(GL_BLUE_BITS);
    case GLUT_WINDOW_ALPHA_SIZE:
      return gl_integer(GL_ALPHA_BITS);
    case GLUT_WINDOW_DEPTH_SIZE:
      return gl_integer(GL_DEPTH_BITS);
    case GLUT_WINDOW_NUM_SAMPLES:
      return gl_integer(GL_SAMPLES);
    case GLUT_WINDOW_STENCIL_SIZE:
      return gl_integer(GL_STENCIL_BITS);
    case GLUT_WINDOW_ACCUM_RED_SIZE:
    case GLUT_WINDOW_ACCUM_GREEN_SIZE:
    case GLUT_WINDOW_ACCUM_BLUE_SIZE:
    case GLUT_WINDOW_ACCUM_ALPHA_SIZE:
      return gl_integer(query - GLUT_WINDOW_ACCUM_RED_SIZE + GL_ACCUM_RED_BITS);
    case GLUT_WINDOW_DOUBLEBUFFER:
      return (w.display_mode & GLUT_DOUBLE) ? 1 : 0;
    case GLUT_WINDOW_RGBA:
      return 1;
    case GLUT_WINDOW_PARENT:
      return w.parent;
    case GLUT_WINDOW_NUM_CHILDREN: {
      int children = 0;
      for (const auto& [id, other] : state().windows) children += other->parent == w.id;
      return children;
    }
    case GLUT_WINDOW_CURSOR:
      return GLUT_CURSOR_INHERIT;
    case GLUT_FULL_SCREEN:
      return w.width == kScreenWidth && w.height == kScreenHeight;
    default:
      return 0;  // colormap size, samples, stereo, borders, format id
  }
}

}  // namespace
}  // namespace candela::glut

using namespace candela::glut;

extern "C" {

int glutGet(GLenum query) {
  GlutState& s = state();
  switch (query) {
    case GLUT_INIT_STATE:
      return s.initialized;
    case GLUT_ELAPSED_TIME:
      return static_cast<int>(s.clock_ms);
    case GLUT_VERSION:
      return 30200;  // the freeglut API level this GLUT offers
    default:
      break;
  }
  require_initialized("glutGet");
  switch (query) {
    case GLUT_SCREEN_WIDTH:
      return kScreenWidth;
    case GLUT_SCREEN_HEIGHT:
      return kScreenHeight;
    case GLUT_SCREEN_WIDTH_MM:
      return kScreenWidthMm;
    case GLUT_SCREEN_HEIGHT_MM:
      return kScreenHeightMm;
    case GLUT_INIT_WINDOW_X:
      return s.init_x;
    case GLUT_INIT_WINDOW_Y:
      return s.init_y;
    case GLUT_INIT_WINDOW_WIDTH:
      return s.init_width;
    case GLUT_INIT_WINDOW_HEIGHT:
      return s.init_height;
    case GLUT_INIT_DISPLAY_MODE:
      return static_cast<int>(s.init_display_mode);
    case GLUT_MULTISAMPLE:  // freeglut: the samples GLUT_MULTISAMPLE windows get
      return s.multisample_samples;
    case GLUT_DISPLAY_MODE_POSSIBLE:
      // RGBA with any of depth, stencil, accumulation, double buffering.
      return (s.init_display_mode & (GLUT_INDEX | GLUT_STEREO | GLUT_LUMINANCE)) == 0;
    case GLUT_MENU_NUM_ITEMS: {
      auto it = s.menus.find(s.current_menu);
      return it == s.menus.end() ? 0 : static_cast<int>(it->second->items.size());
    }
    case GLUT_ACTION_ON_WINDOW_CLOSE:
      return s.action_on_window_close;
    case GLUT_RENDERING_CONTEXT:
      return GLUT_CREATE_NEW_CONTEXT;
    case GLUT_DIRECT_RENDERING:
      return GLUT_FORCE_DIRECT_CONTEXT;
    default:
      break;
  }
  Window* window = find_window(s.current_window);
  return window ? window_query(*window, query) : 0;
}

// A keyboard and a three-button mouse are what scripted input provides.
int glutDeviceGet(GLenum query) {
  require_initialized("glutDeviceGet");
  switch (query) {
    case GLUT_HAS_KEYBOARD:
    case GLUT_HAS_MOUSE:
      return 1;
    case GLUT_NUM_MOUSE_BUTTONS:
      return 3;
    case GLUT_DEVICE_KEY_REPEAT:
      return GLUT_KEY_REPEAT_DEFAULT;
    default:
      return 0;
  }
}

int glutGetModifiers(void) {
  require_initialized("glutGetModifiers");
  const GlutState& s = state();
  if (!s.in_input_callback) {
    warning("glutGetModifiers() called outside an input callback");
    return 0;
  }
  return s.modifiers;
}

int glutLayerGet(GLenum query) {
  require_initialized("glutLayerGet");
  switch (query) {
    case GLUT_LAYER_IN_USE:
      return GLUT_NORMAL;
    case GLUT_TRANSPARENT_INDEX:
      return -1;
    case GLUT_NORMAL_DAMAGED: {
      Window* window = find_window(state().current_window);
      return window && window->redisplay;
    }
    default:
      return 0;  // GLUT_OVERLAY_POSSIBLE, GLUT_HAS_OVERLAY, GLUT_OVERLAY_DAMAGED
  }
}

int glutExtensionSupported(const char* name) {
  current_window("glutExtensionSupported");
  const char* list = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  if (!name || !*name || std::strchr(name, ' ') || !list) return 0;
  const size_t length = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += length) {
    const bool starts = p == list || p[-1] == ' ';
    const bool ends = p[length] == ' ' || p[length] == '\0';
    if (starts && ends) return 1;
  }
  return 0;
}

GLUTproc glutGetProcAddress(const char* name) {
  return reinterpret_cast<GLUTproc>(OSMesaGetProcAddress(name));
}

void glutReportErrors(void) {
  for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError())
    warning("GL error: 0x%04x", error);
}

// Colour index mode is not possible (GLUT_DISPLAY_MODE_POSSIBLE says so).
void glutSetColor(int, GLfloat, GLfloat, GLfloat) {}
GLfloat glutGetColor(int, int) {
  return -1.0f;
}
void glutCopyColormap(int) {}

// Game mode and video resizing need a display; neither is possible.
void glutGameModeString(const char*) {}
int glutEnterGameMode(void) {
  return 0;
}
void glutLeaveGameMode(void) {}
int glutGameModeGet(GLenum) {
  return 0;
}
int glutVideoResizeGet(GLenum) {
  return 0;
}
void glutSetupVideoResizing(void) {}
void glutStopVideoResizing(void) {}
void glutVideoResize(int, int, int, int) {}
void glutVideoPan(int, int, int, int) {}

}  // extern "C"
