// glRenderMode, selection (glSelectBuffer and the name stack, spec 1.5
// §5.2) and feedback (glFeedbackBuffer, glPassThrough, §5.3). The name-stack
// commands and glPassThrough are compiled into display lists; glRenderMode,
// glSelectBuffer and glFeedbackBuffer are not (§5.4): they run at once.
#include "gl/dispatch.hpp"
#include "gl/render_mode.hpp"

namespace candela::gl {
namespace {

GLint render_mode(Context& c, GLenum mode) {
  if (reject_inside_begin_end(c)) return 0;
  if (mode != GL_RENDER && mode != GL_SELECT && mode != GL_FEEDBACK) {
    record_error(c, GL_INVALID_ENUM);
    return 0;
  }
  // §5.2, §5.3: the mode needs its buffer. The command is then ignored
  // (§2.5); Mesa enters the mode anyway.
  const RenderModeState& state = c.render_mode;
  if ((mode == GL_SELECT && !state.selection.buffer_given) ||
      (mode == GL_FEEDBACK && !state.feedback.buffer_given)) {
    record_error(c, GL_INVALID_OPERATION);
    return 0;
  }
  return change_render_mode(c.render_mode, mode);
}

void select_buffer(Context& c, GLsizei size, GLuint* buffer) {
  if (reject_inside_begin_end(c)) return;
  if (size < 0) return record_error(c, GL_INVALID_VALUE);
  if (c.render_mode.mode == GL_SELECT) return record_error(c, GL_INVALID_OPERATION);
  SelectionState& selection = c.render_mode.selection;
  selection.buffer = buffer;
  selection.size = size;
  selection.buffer_given = true;
  selection.count = 0;
  selection.hit = false;
  selection.min_z = 1.0f;
  selection.max_z = 0.0f;
}

// Mesa's order of checks; a null buffer of some size is refused as Mesa
// refuses it (the spec says nothing of it).
void feedback_buffer(Context& c, GLsizei size, GLenum type, GLfloat* buffer) {
  if (reject_inside_begin_end(c)) return;
  if (c.render_mode.mode == GL_FEEDBACK) return record_error(c, GL_INVALID_OPERATION);
  if (size < 0 || (buffer == nullptr && size > 0)) return record_error(c, GL_INVALID_VALUE);
  if (!is_feedback_type(type)) return record_error(c, GL_INVALID_ENUM);
  FeedbackState& feedback = c.render_mode.feedback;
  feedback.buffer = buffer;
  feedback.size = size;
  feedback.type = type;
  feedback.buffer_given = true;
  feedback.count = 0;
}

// The name-stack commands: an error inside glBegin/glEnd, ignored outside
// selection mode (§5.2).
template <class Operation>
void name_stack_command(Context& c, Operation&& operation) {
  if (reject_inside_begin_end(c)) return;
  if (c.render_mode.mode != GL_SELECT) return;
  const GLenum error = operation(c.render_mode.selection);
  if (error != GL_NO_ERROR) record_error(c, error);
}

void pass_through(Context& c, GLfloat value) {
  if (reject_inside_begin_end(c)) return;
  if (c.render_mode.mode != GL_FEEDBACK) return;
  write_feedback_value(c.render_mode.feedback, static_cast<float>(GL_PASS_THROUGH_TOKEN));
  write_feedback_value(c.render_mode.feedback, value);
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

GLint glRenderMode(GLenum mode) {
  GLint result = 0;
  with_context([&](Context& c) { result = render_mode(c, mode); });
  return result;
}

void glSelectBuffer(GLsizei size, GLuint* buffer) {
  with_context([=](Context& c) { select_buffer(c, size, buffer); });
}

void glFeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
  with_context([=](Context& c) { feedback_buffer(c, size, type, buffer); });
}

void glInitNames(void) {
  submit([](Context& c) { name_stack_command(c, init_names); });
}

void glPushName(GLuint name) {
  submit([=](Context& c) {
    name_stack_command(c, [=](SelectionState& s) { return push_name(s, name); });
  });
}

void glPopName(void) {
  submit([](Context& c) { name_stack_command(c, pop_name); });
}

void glLoadName(GLuint name) {
  submit([=](Context& c) {
    name_stack_command(c, [=](SelectionState& s) { return load_name(s, name); });
  });
}

void glPassThrough(GLfloat token) {
  submit([=](Context& c) { pass_through(c, token); });
}

}  // extern "C"
