#include "gl/begin_end.hpp"

#include "gl/dispatch.hpp"
#include "gl/draw_state_builder.hpp"

namespace candela::gl {

std::optional<pipeline::Primitive> primitive_from_gl(GLenum mode) {
  if (mode > GL_POLYGON) return std::nullopt;  // GL_POINTS = 0 … GL_POLYGON = 9
  return static_cast<pipeline::Primitive>(mode);
}

void begin_primitive(Context& context, GLenum mode) {
  if (reject_inside_begin_end(context)) return;  // before the mode, as Mesa
  std::optional<pipeline::Primitive> primitive = primitive_from_gl(mode);
  if (!primitive) return record_error(context, GL_INVALID_ENUM);
  BeginEndState& begin_end = context.begin_end;
  begin_end.active = true;
  begin_end.primitive = *primitive;
  begin_end.vertices.clear();  // keeps its capacity: no allocation per primitive
}

void end_primitive(Context& context) {
  BeginEndState& begin_end = context.begin_end;
  if (!begin_end.active) return record_error(context, GL_INVALID_OPERATION);
  begin_end.active = false;
  if (!begin_end.vertices.empty()) draw_vertices(context, begin_end.primitive, begin_end.vertices);
  begin_end.vertices.clear();
}

void draw_vertices(Context& context, pipeline::Primitive primitive,
                   std::span<const pipeline::VertexInput> vertices) {
  if (context.draw_observer) context.draw_observer(primitive, vertices);
  context.pipeline.draw(make_draw_state(context), primitive, vertices, context.framebuffer);
}

}  // namespace candela::gl
