/* The state and errors of selection and feedback (spec 1.5 §5.2, §5.3,
 * table 6.31): GL_RENDER_MODE, GL_NAME_STACK_DEPTH, GL_MAX_NAME_STACK_DEPTH,
 * GL_SELECTION_BUFFER_SIZE, GL_FEEDBACK_BUFFER_SIZE / TYPE and the buffer
 * pointers; name commands ignored outside selection mode; glRenderMode's
 * return value across mode changes; GL_INVALID_ENUM, GL_INVALID_VALUE,
 * GL_INVALID_OPERATION, GL_STACK_OVERFLOW / UNDERFLOW where the spec asks;
 * calls inside glBegin/glEnd; display lists (§5.4): glRenderMode,
 * glSelectBuffer and glFeedbackBuffer run at once during compilation, the
 * name commands are compiled.
 *
 * Left out, where Mesa departs from the spec (tests/gl/api_select_feedback_
 * test.cpp checks the spec): the mode after glRenderMode(GL_SELECT) before
 * any glSelectBuffer (Mesa reports the error and enters the mode anyway;
 * the spec ignores the command), so only the error is printed and the mode
 * reset; a buffer of size 0 (Mesa refuses to enter the mode with it, the
 * spec only asks that glSelectBuffer / glFeedbackBuffer was called). A text
 * program. */
// conformance-class: text
// conformance-case: 32x32
#include "error_report.h"
#include "harness.h"

static GLuint selection[64];
static GLfloat feedback[64];

static void print_state(const char* label) {
  GLint mode, depth, max_depth, select_size, feedback_size, feedback_type;
  glGetIntegerv(GL_RENDER_MODE, &mode);
  glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
  glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, &max_depth);
  glGetIntegerv(GL_SELECTION_BUFFER_SIZE, &select_size);
  glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &feedback_size);
  glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &feedback_type);
  GLvoid* select_pointer = (GLvoid*)1;
  GLvoid* feedback_pointer = (GLvoid*)1;
  glGetPointerv(GL_SELECTION_BUFFER_POINTER, &select_pointer);
  glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &feedback_pointer);
  GLboolean as_boolean;
  glGetBooleanv(GL_NAME_STACK_DEPTH, &as_boolean);
  GLfloat as_float;
  glGetFloatv(GL_RENDER_MODE, &as_float);
  fprintf(out,
          "%-34s mode 0x%x (%.0f) depth %d (%d) max %d select size %d feedback size %d type 0x%x "
          "pointers %s %s\n",
          label, mode, as_float, depth, as_boolean, max_depth >= 64 ? 64 : max_depth, select_size,
          feedback_size, feedback_type,
          select_pointer == selection ? "selection"
          : select_pointer            ? "other"
                                      : "null",
          feedback_pointer == feedback ? "feedback"
          : feedback_pointer           ? "other"
                                       : "null");
  report(label);
}

#define MODE(mode)                                          \
  do {                                                      \
    GLint result = glRenderMode(mode);                      \
    fprintf(out, "glRenderMode(" #mode ") = %d\n", result); \
    report("  after glRenderMode(" #mode ")");              \
  } while (0)

static void triangle(void) {
  glBegin(GL_TRIANGLES);
  glVertex2f(-0.5f, -0.5f);
  glVertex2f(0.5f, -0.5f);
  glVertex2f(0.0f, 0.5f);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  out = harness_open_text(&h);
  print_state("initial");

  /* Outside selection mode the name commands do nothing, not even errors. */
  CHECK(glPushName(1));
  CHECK(glPopName());
  CHECK(glPopName());
  CHECK(glLoadName(3));
  CHECK(glInitNames());
  print_state("after name commands in GL_RENDER");

  /* glRenderMode's argument and buffers. */
  MODE(0x1234);
  MODE(GL_POINT);
  glRenderMode(GL_SELECT); /* no buffer yet: the error only (see above) */
  report("glRenderMode(GL_SELECT) without a buffer");
  glRenderMode(GL_RENDER);
  report("  back to GL_RENDER");
  glRenderMode(GL_FEEDBACK);
  report("glRenderMode(GL_FEEDBACK) without a buffer");
  glRenderMode(GL_RENDER);
  report("  back to GL_RENDER");
  CHECK(glSelectBuffer(-1, selection));
  CHECK(glFeedbackBuffer(-1, GL_3D, feedback));
  CHECK(glFeedbackBuffer(8, 0x1234, feedback));
  CHECK(glFeedbackBuffer(8, GL_RGB, feedback));
  CHECK(glFeedbackBuffer(8, GL_3D, NULL));
  print_state("after bad buffers");
  CHECK(glSelectBuffer(64, selection));
  CHECK(glFeedbackBuffer(64, GL_3D_COLOR, feedback));
  print_state("after glSelectBuffer, glFeedbackBuffer");
  CHECK(glBegin(GL_POINTS); glSelectBuffer(64, selection); glEnd());
  CHECK(glBegin(GL_POINTS); glFeedbackBuffer(64, GL_2D, feedback); glEnd());

  /* Selection mode. */
  MODE(GL_SELECT);
  print_state("in GL_SELECT");
  CHECK(glSelectBuffer(64, selection));
  CHECK(glFeedbackBuffer(64, GL_4D_COLOR_TEXTURE, feedback));
  CHECK(glLoadName(5));
  CHECK(glPopName());
  CHECK(glPushName(1));
  CHECK(glLoadName(2));
  print_state("one name");
  for (int i = 1; i < 64; ++i) glPushName((GLuint)i);
  print_state("64 names");
  CHECK(glPushName(99));
  print_state("after the overflow");
  CHECK(glBegin(GL_POINTS); glPushName(5); glEnd());
  CHECK(glBegin(GL_POINTS); glPopName(); glEnd());
  CHECK(glBegin(GL_POINTS); glLoadName(5); glEnd());
  CHECK(glBegin(GL_POINTS); glInitNames(); glEnd());
  glBegin(GL_POINTS);
  GLint inside = glRenderMode(GL_RENDER);
  glEnd();
  fprintf(out, "glRenderMode inside glBegin = %d\n", inside);
  report("  after it");
  print_state("still selecting");
  CHECK(glInitNames());
  print_state("after glInitNames");
  glPushName(7);
  triangle();
  glPushName(8);
  triangle();
  MODE(GL_SELECT); /* two hits, and selection starts again */
  print_state("selecting again");
  triangle();
  MODE(GL_FEEDBACK); /* one hit, no names */
  print_state("in GL_FEEDBACK");
  CHECK(glFeedbackBuffer(64, GL_2D, feedback));
  CHECK(glSelectBuffer(32, selection));
  CHECK(glPushName(3));
  CHECK(glPassThrough(1.0f));
  CHECK(glBegin(GL_POINTS); glPassThrough(2.0f); glEnd());
  triangle();
  MODE(GL_FEEDBACK); /* 2 + 2 + 3 × 12 values (GL_4D_COLOR_TEXTURE, set while selecting) */
  MODE(GL_RENDER);
  MODE(GL_RENDER);
  print_state("back in GL_RENDER");
  CHECK(glPassThrough(1.0f));

  /* Display lists. */
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glSelectBuffer(16, selection);                 /* runs now */
  GLint compiled_mode = glRenderMode(GL_SELECT); /* runs now */
  glPushName(11);                                /* compiled */
  glPushName(12);
  glFeedbackBuffer(16, GL_3D, feedback); /* runs now: not in feedback mode */
  glEndList();
  fprintf(out, "glRenderMode while compiling = %d\n", compiled_mode);
  print_state("after compiling");
  glCallList(list);
  print_state("after glCallList");
  triangle();
  glRenderMode(GL_RENDER);
  fprintf(out, "hit from the list's names: %u %u %u\n", selection[0], selection[3], selection[4]);
  print_state("after the list");
  glDeleteLists(list, 1);

  fclose(out);
  harness_end(&h);
  return 0;
}
