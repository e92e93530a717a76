// Window management (GLUT 3 specification §4): creating, selecting,
// resizing and destroying windows. A window is an OSMesa context on an RGBA8
// buffer of its size; "showing" a frame copies that buffer to the window's
// front image, which the main loop writes out (glut_main_loop.cpp).
#include <algorithm>
#include <vector>

#include "glut/glut_state.hpp"

namespace candela::glut {
namespace {

// The window's context. GLUT_MULTISAMPLE asks Candela's OSMesa for samples
// (OSMESA_SAMPLES_CANDELA); an OSMesa without the attribute (Mesa's, under
// the tests' GLUT over Mesa) refuses it, and the window is single-sampled,
// as GLUT falls back when no multisample visual exists.
OSMesaContext create_context(unsigned mode) {
  const int depth = (mode & GLUT_DEPTH) ? 24 : 0, stencil = (mode & GLUT_STENCIL) ? 8 : 0;
  const int accum = (mode & GLUT_ACCUM) ? 16 : 0;
  if ((mode & GLUT_MULTISAMPLE) && state().multisample_samples > 1) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              depth,
                              OSMESA_STENCIL_BITS,
                              stencil,
                              OSMESA_ACCUM_BITS,
                              accum,
                              OSMESA_SAMPLES_CANDELA,
                              state().multisample_samples,
                              0};
    if (OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr)) return context;
  }
  return OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, accum, nullptr);
}

int create_window(const char* function, const char* title, int parent, int x, int y, int width,
                  int height) {
  require_initialized(function);
  GlutState& s = state();
  auto window = std::make_unique<Window>();
  window->id = s.next_window_id++;
  window->parent = parent;
  window->title = title ? title : "";
  window->x = x;
  window->y = y;
  window->width = std::max(width, 1);
  window->height = std::max(height, 1);
  window->display_mode = s.init_display_mode;
  window->context = create_context(window->display_mode);
  if (!window->context) fatal("ERROR:  could not create a GL context for window %d", window->id);
  Window& created = *window;
  s.windows[created.id] = std::move(window);
  s.current_window = created.id;
  make_current(created);
  return created.id;
}

}  // namespace

void apply_requested_size(Window& window) {
  if (window.requested_width <= 0) return;
  window.width = window.requested_width;
  window.height = window.requested_height;
  window.requested_width = window.requested_height = 0;
  window.front.clear();
  window.shown_once = false;
  window.reshape_due = true;
  window.redisplay = true;
  make_current(window);
}

void destroy_window_tree(int id) {
  GlutState& s = state();
  std::vector<int> children;
  for (const auto& [child_id, child] : s.windows)
    if (child->parent == id) children.push_back(child_id);
  for (int child : children) destroy_window_tree(child);
  Window* window = find_window(id);
  if (!window) return;
  if (window->callbacks.close) {
    const int previous = s.current_window;
    s.current_window = id;
    window->callbacks.close();
    s.current_window = find_window(previous) ? previous : 0;
  }
  OSMesaDestroyContext(window->context);
  s.windows.erase(id);
  if (s.current_window == id) s.current_window = 0;
}

}  // namespace candela::glut

using namespace candela::glut;

extern "C" {

int glutCreateWindow(const char* title) {
  const GlutState& s = state();
  return create_window("glutCreateWindow", title, 0, s.init_x, s.init_y, s.init_width,
                       s.init_height);
}

int glutCreateSubWindow(int parent, int x, int y, int width, int height) {
  require_initialized("glutCreateSubWindow");
  if (!find_window(parent)) fatal("ERROR:  glutCreateSubWindow(): window %d not found", parent);
  return create_window("glutCreateSubWindow", "", parent, x, y, width, height);
}

void glutDestroyWindow(int id) {
  require_initialized("glutDestroyWindow");
  if (!find_window(id)) return warning("glutDestroyWindow(): window ID %d not found!", id);
  destroy_window_tree(id);
  if (state().windows.empty() && state().action_on_window_close == GLUT_ACTION_EXIT)
    state().leave_main_loop = true;
}

void glutSetWindow(int id) {
  require_initialized("glutSetWindow");
  Window* window = find_window(id);
  if (!window) return warning("glutSetWindow(): window ID %d not found!", id);
  state().current_window = id;
  make_current(*window);
}

int glutGetWindow(void) {
  require_initialized("glutGetWindow");
  return find_window(state().current_window) ? state().current_window : 0;
}

void glutSetWindowTitle(const char* title) {
  current_window("glutSetWindowTitle").title = title ? title : "";
}

void glutSetIconTitle(const char*) {
  current_window("glutSetIconTitle");
}

void glutReshapeWindow(int width, int height) {
  Window& window = current_window("glutReshapeWindow");
  window.requested_width = std::max(width, 1);
  window.requested_height = std::max(height, 1);
}

void glutPositionWindow(int x, int y) {
  Window& window = current_window("glutPositionWindow");
  window.x = x;
  window.y = y;
  if (window.callbacks.position) window.callbacks.position(x, y);
}

void glutFullScreen(void) {
  Window& window = current_window("glutFullScreen");
  window.x = window.y = 0;
  window.requested_width = kScreenWidth;
  window.requested_height = kScreenHeight;
}

void glutLeaveFullScreen(void) {
  current_window("glutLeaveFullScreen");
}
void glutFullScreenToggle(void) {
  glutFullScreen();
}

void glutShowWindow(void) {
  current_window("glutShowWindow").visible = true;
}
void glutHideWindow(void) {
  current_window("glutHideWindow").visible = false;
}
void glutIconifyWindow(void) {
  current_window("glutIconifyWindow").visible = false;
}
void glutPushWindow(void) {
  current_window("glutPushWindow");
}
void glutPopWindow(void) {
  current_window("glutPopWindow");
}

void glutPostRedisplay(void) {
  current_window("glutPostRedisplay").redisplay = true;
}

void glutPostWindowRedisplay(int id) {
  require_initialized("glutPostWindowRedisplay");
  Window* window = find_window(id);
  if (!window) fatal("ERROR:  glutPostWindowRedisplay(): window %d not found", id);
  window->redisplay = true;
}

// The frame becomes what the window shows; the back buffer keeps its
// contents (GL leaves them undefined after a swap, so programs may not
// rely on either).
void glutSwapBuffers(void) {
  Window& window = current_window("glutSwapBuffers");
  glFinish();
  window.front = window.pixels;
  window.shown_once = true;
}

void glutWarpPointer(int, int) {
  current_window("glutWarpPointer");
}
void glutSetCursor(int) {
  current_window("glutSetCursor");
}

// Overlays are not possible (glutLayerGet(GLUT_OVERLAY_POSSIBLE) is 0).
void glutEstablishOverlay(void) {}
void glutRemoveOverlay(void) {}
void glutUseLayer(GLenum) {}
void glutPostOverlayRedisplay(void) {}
void glutPostWindowOverlayRedisplay(int) {}
void glutShowOverlay(void) {}
void glutHideOverlay(void) {}

void* glutGetWindowData(void) {
  return current_window("glutGetWindowData").user_data;
}
void glutSetWindowData(void* data) {
  current_window("glutSetWindowData").user_data = data;
}

}  // extern "C"
