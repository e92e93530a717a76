#include "gl/feedback.hpp"

namespace candela::gl {
namespace {

struct VertexLayout {
  bool z = false, w = false, color = false, texture = false;
};

// Table 5.1: what each type writes per vertex.
VertexLayout layout_of(GLenum type) {
  switch (type) {
    case GL_3D:
      return {true, false, false, false};
    case GL_3D_COLOR:
      return {true, false, true, false};
    case GL_3D_COLOR_TEXTURE:
      return {true, false, true, true};
    case GL_4D_COLOR_TEXTURE:
      return {true, true, true, true};
    default:  // GL_2D
      return {};
  }
}

void write_vec4(FeedbackState& feedback, const Vec4& v) {
  for (int i = 0; i < 4; ++i) write_feedback_value(feedback, v[i]);
}

}  // namespace

bool is_feedback_type(GLenum type) {
  return type == GL_2D || type == GL_3D || type == GL_3D_COLOR || type == GL_3D_COLOR_TEXTURE ||
         type == GL_4D_COLOR_TEXTURE;
}

void write_feedback_value(FeedbackState& feedback, float value) {
  if (feedback.count < static_cast<size_t>(feedback.size) && feedback.buffer != nullptr)
    feedback.buffer[feedback.count] = value;
  ++feedback.count;
}

void write_feedback_vertex(FeedbackState& feedback, const pipeline::CapturedVertex& vertex) {
  const VertexLayout layout = layout_of(feedback.type);
  write_feedback_value(feedback, vertex.window.x);
  write_feedback_value(feedback, vertex.window.y);
  if (layout.z) write_feedback_value(feedback, vertex.window.z);
  if (layout.w) write_feedback_value(feedback, vertex.window.w);
  if (layout.color) write_vec4(feedback, vertex.color);
  if (layout.texture) write_vec4(feedback, vertex.texcoord);
}

GLint finish_feedback(FeedbackState& feedback) {
  const GLint result =
      feedback.count > static_cast<size_t>(feedback.size) ? -1 : static_cast<GLint>(feedback.count);
  feedback.count = 0;
  return result;
}

void FeedbackSink::point(const pipeline::CapturedVertex& v) {
  write_feedback_value(feedback_, GL_POINT_TOKEN);
  write_feedback_vertex(feedback_, v);
}

void FeedbackSink::line(const pipeline::CapturedVertex& a, const pipeline::CapturedVertex& b,
                        bool stipple_reset) {
  write_feedback_value(feedback_, stipple_reset ? GL_LINE_RESET_TOKEN : GL_LINE_TOKEN);
  write_feedback_vertex(feedback_, a);
  write_feedback_vertex(feedback_, b);
}

// The clipped polygon arrives as triangles (primitive_capture.hpp), each
// its own GL_POLYGON_TOKEN 3, as Mesa writes it.
void FeedbackSink::triangle(const pipeline::CapturedVertex& a, const pipeline::CapturedVertex& b,
                            const pipeline::CapturedVertex& c) {
  write_feedback_value(feedback_, GL_POLYGON_TOKEN);
  write_feedback_value(feedback_, 3.0f);
  write_feedback_vertex(feedback_, a);
  write_feedback_vertex(feedback_, b);
  write_feedback_vertex(feedback_, c);
}

}  // namespace candela::gl
