// Callback registration (GLUT 3 specification §7). Window callbacks belong
// to the current window; idle, timer and menu-status callbacks are global.
// Devices a headless machine does not have (joystick, spaceball, tablet,
// dials, button box, multi-touch) accept their callbacks and never call
// them, as GLUT does when the device is absent.
#include "glut/glut_state.hpp"

using namespace candela::glut;

#define CANDELA_WINDOW_CALLBACK(function, member, signature) \
  void function signature {                                  \
    current_window(#function).callbacks.member = callback;   \
  }

extern "C" {

void glutDisplayFunc(void (*callback)(void)) {
  Window& window = current_window("glutDisplayFunc");
  if (!callback)
    fatal(
        "Fatal error in program.  NULL display callback not permitted in GLUT 3.0+ or "
        "freeglut 2.0.1+");
  window.callbacks.display = callback;
}

CANDELA_WINDOW_CALLBACK(glutReshapeFunc, reshape, (void (*callback)(int, int)))
CANDELA_WINDOW_CALLBACK(glutKeyboardFunc, keyboard, (void (*callback)(unsigned char, int, int)))
CANDELA_WINDOW_CALLBACK(glutKeyboardUpFunc, keyboard_up,
                        (void (*callback)(unsigned char, int, int)))
CANDELA_WINDOW_CALLBACK(glutSpecialFunc, special, (void (*callback)(int, int, int)))
CANDELA_WINDOW_CALLBACK(glutSpecialUpFunc, special_up, (void (*callback)(int, int, int)))
CANDELA_WINDOW_CALLBACK(glutMouseFunc, mouse, (void (*callback)(int, int, int, int)))
CANDELA_WINDOW_CALLBACK(glutMouseWheelFunc, mouse_wheel, (void (*callback)(int, int, int, int)))
CANDELA_WINDOW_CALLBACK(glutMotionFunc, motion, (void (*callback)(int, int)))
CANDELA_WINDOW_CALLBACK(glutPassiveMotionFunc, passive_motion, (void (*callback)(int, int)))
CANDELA_WINDOW_CALLBACK(glutVisibilityFunc, visibility, (void (*callback)(int)))
CANDELA_WINDOW_CALLBACK(glutWindowStatusFunc, window_status, (void (*callback)(int)))
CANDELA_WINDOW_CALLBACK(glutEntryFunc, entry, (void (*callback)(int)))
CANDELA_WINDOW_CALLBACK(glutPositionFunc, position, (void (*callback)(int, int)))
CANDELA_WINDOW_CALLBACK(glutCloseFunc, close, (void (*callback)(void)))
CANDELA_WINDOW_CALLBACK(glutWMCloseFunc, close, (void (*callback)(void)))
CANDELA_WINDOW_CALLBACK(glutOverlayDisplayFunc, overlay_display, (void (*callback)(void)))

void glutIdleFunc(void (*callback)(void)) {
  require_initialized("glutIdleFunc");
  state().idle = callback;
}

// Timers run on the simulated clock: due `milliseconds` after now, called
// by the first frame that reaches the deadline (glut_main_loop.cpp).
void glutTimerFunc(unsigned int milliseconds, void (*callback)(int), int value) {
  require_initialized("glutTimerFunc");
  if (!callback) return;
  GlutState& s = state();
  s.timers.emplace(s.clock_ms + milliseconds, Timer{callback, value, s.timer_sequence++});
}

void glutMenuStatusFunc(void (*callback)(int, int, int)) {
  require_initialized("glutMenuStatusFunc");
  state().menu_status = callback;
}

void glutMenuStateFunc(void (*callback)(int)) {
  require_initialized("glutMenuStateFunc");
  state().menu_state = callback;
}

// Absent devices: registered, never called.
void glutJoystickFunc(void (*)(unsigned int, int, int, int), int) {
  current_window("glutJoystickFunc");
}
void glutForceJoystickFunc(void) {
  current_window("glutForceJoystickFunc");
}
void glutSpaceballMotionFunc(void (*)(int, int, int)) {
  current_window("glutSpaceballMotionFunc");
}
void glutSpaceballRotateFunc(void (*)(int, int, int)) {
  current_window("glutSpaceballRotateFunc");
}
void glutSpaceballButtonFunc(void (*)(int, int)) {
  current_window("glutSpaceballButtonFunc");
}
void glutButtonBoxFunc(void (*)(int, int)) {
  current_window("glutButtonBoxFunc");
}
void glutDialsFunc(void (*)(int, int)) {
  current_window("glutDialsFunc");
}
void glutTabletMotionFunc(void (*)(int, int)) {
  current_window("glutTabletMotionFunc");
}
void glutTabletButtonFunc(void (*)(int, int, int, int)) {
  current_window("glutTabletButtonFunc");
}
void glutMultiEntryFunc(void (*)(int, int)) {
  current_window("glutMultiEntryFunc");
}
void glutMultiButtonFunc(void (*)(int, int, int, int, int)) {
  current_window("glutMultiButtonFunc");
}
void glutMultiMotionFunc(void (*)(int, int, int)) {
  current_window("glutMultiMotionFunc");
}
void glutMultiPassiveFunc(void (*)(int, int, int)) {
  current_window("glutMultiPassiveFunc");
}
void glutIgnoreKeyRepeat(int) {}
void glutSetKeyRepeat(int) {}

}  // extern "C"
