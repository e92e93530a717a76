#include "gl/selection.hpp"

namespace candela::gl {
namespace {

void write_value(SelectionState& selection, GLuint value) {
  if (selection.count < static_cast<size_t>(selection.size) && selection.buffer != nullptr)
    selection.buffer[selection.count] = value;
  ++selection.count;
}

}  // namespace

uint32_t scale_hit_depth(float z) {
  const float scaled = 4294967295.0f * z;  // the float product: 2^32 − 1 rounds to 2^32
  if (!(scaled > 0.0f)) return 0;          // also NaN
  if (scaled >= 4294967296.0f) return UINT32_MAX;
  return static_cast<uint32_t>(scaled);
}

void record_hit(SelectionState& selection, float z) {
  selection.hit = true;
  if (z < selection.min_z) selection.min_z = z;
  if (z > selection.max_z) selection.max_z = z;
}

void write_pending_hit(SelectionState& selection) {
  if (!selection.hit) return;
  write_value(selection, static_cast<GLuint>(selection.depth));
  write_value(selection, scale_hit_depth(selection.min_z));
  write_value(selection, scale_hit_depth(selection.max_z));
  for (int i = 0; i < selection.depth; ++i)
    write_value(selection, selection.names[static_cast<size_t>(i)]);
  ++selection.hits;
  selection.hit = false;
  selection.min_z = 1.0f;
  selection.max_z = 0.0f;
}

GLenum init_names(SelectionState& selection) {
  write_pending_hit(selection);
  selection.depth = 0;
  return GL_NO_ERROR;
}

GLenum push_name(SelectionState& selection, GLuint name) {
  if (selection.depth >= kMaxNameStackDepth) return GL_STACK_OVERFLOW;
  write_pending_hit(selection);
  selection.names[static_cast<size_t>(selection.depth++)] = name;
  return GL_NO_ERROR;
}

GLenum pop_name(SelectionState& selection) {
  if (selection.depth == 0) return GL_STACK_UNDERFLOW;
  write_pending_hit(selection);
  --selection.depth;
  return GL_NO_ERROR;
}

GLenum load_name(SelectionState& selection, GLuint name) {
  if (selection.depth == 0) return GL_INVALID_OPERATION;
  write_pending_hit(selection);
  selection.names[static_cast<size_t>(selection.depth - 1)] = name;
  return GL_NO_ERROR;
}

GLint finish_selection(SelectionState& selection) {
  write_pending_hit(selection);
  const GLint result = selection.count > static_cast<size_t>(selection.size) ? -1 : selection.hits;
  selection.count = 0;
  selection.hits = 0;
  selection.depth = 0;
  return result;
}

void SelectionSink::point(const pipeline::CapturedVertex& v) {
  record_hit(selection_, v.window.z);
}

void SelectionSink::line(const pipeline::CapturedVertex& a, const pipeline::CapturedVertex& b,
                         bool /*stipple_reset*/) {
  record_hit(selection_, a.window.z);
  record_hit(selection_, b.window.z);
}

void SelectionSink::triangle(const pipeline::CapturedVertex& a, const pipeline::CapturedVertex& b,
                             const pipeline::CapturedVertex& c) {
  record_hit(selection_, a.window.z);
  record_hit(selection_, b.window.z);
  record_hit(selection_, c.window.z);
}

}  // namespace candela::gl
