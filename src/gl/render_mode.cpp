#include "gl/render_mode.hpp"

#include "gl/context.hpp"
#include "pipeline/primitive_capture.hpp"

namespace candela::gl {

GLint change_render_mode(RenderModeState& render_mode, GLenum mode) {
  GLint result = 0;
  if (render_mode.mode == GL_SELECT) result = finish_selection(render_mode.selection);
  if (render_mode.mode == GL_FEEDBACK) result = finish_feedback(render_mode.feedback);
  render_mode.mode = mode;
  return result;
}

void capture_draw(Context& context, const pipeline::DrawState& state, pipeline::Primitive primitive,
                  std::span<const pipeline::VertexInput> vertices) {
  RenderModeState& render_mode = context.render_mode;
  const int height = context.framebuffer.height();
  if (render_mode.mode == GL_SELECT) {
    SelectionSink sink(render_mode.selection);
    pipeline::capture_primitives(state, primitive, vertices, height, sink);
  } else if (render_mode.mode == GL_FEEDBACK) {
    FeedbackSink sink(render_mode.feedback);
    pipeline::capture_primitives(state, primitive, vertices, height, sink);
  }
}

bool capture_pixel_command(Context& context, GLenum token) {
  RenderModeState& render_mode = context.render_mode;
  if (render_mode.mode == GL_RENDER) return false;
  if (render_mode.mode == GL_FEEDBACK) {
    const CurrentState& current = context.state.current;
    write_feedback_value(render_mode.feedback, static_cast<float>(token));
    write_feedback_vertex(render_mode.feedback, {current.raster_position, current.raster_color,
                                                 current.raster_texcoords[0]});
  }
  return true;
}

void raster_position_hit(Context& context) {
  RenderModeState& render_mode = context.render_mode;
  if (render_mode.mode == GL_SELECT && context.state.current.raster_position_valid)
    record_hit(render_mode.selection, context.state.current.raster_position.z);
}

}  // namespace candela::gl
