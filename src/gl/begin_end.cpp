#include "gl/begin_end.hpp"

#include "gl/dispatch.hpp"
#include "gl/draw_state_builder.hpp"
#include "gl/render_mode.hpp"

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
  begin_end.materials.clear();
  begin_end.material = 0;
  begin_end.vertices_at_material = 0;
  begin_end.evaluator_mesh = false;
}

void end_primitive(Context& context) {
  BeginEndState& begin_end = context.begin_end;
  if (!begin_end.active) return record_error(context, GL_INVALID_OPERATION);
  begin_end.active = false;
  if (!begin_end.vertices.empty())
    draw_vertices(context, begin_end.primitive, begin_end.vertices, begin_end.materials);
  begin_end.vertices.clear();
  begin_end.materials.clear();
  begin_end.material = 0;
  begin_end.evaluator_mesh = false;
}

void draw_vertices(Context& context, pipeline::Primitive primitive,
                   std::span<const pipeline::VertexInput> vertices,
                   std::span<const pipeline::VertexMaterial> materials) {
  pipeline::DrawState state = make_draw_state(context);
  state.lighting.vertex_materials = materials;
  state.evaluator_mesh = context.begin_end.evaluator_mesh;  // false after glEnd
  // Selection and feedback draw nothing (§5.2, §5.3): chosen once per draw.
  if (context.render_mode.mode != GL_RENDER)
    return capture_draw(context, state, primitive, vertices);
  if (context.draw_observer) context.draw_observer(primitive, vertices);
  context.pipeline.draw(state, primitive, vertices, context.framebuffer);
}

namespace {
pipeline::VertexMaterial current_materials(const Context& context) {
  const shade::LightingParameters& p = context.state.lighting.parameters;
  return {p.front, p.back};
}
constexpr size_t kMaxVertexMaterials = size_t{UINT16_MAX} + 1;
}  // namespace

void vertex_material_before_change(Context& context) {
  BeginEndState& begin_end = context.begin_end;
  if (!begin_end.materials.empty()) return;
  begin_end.materials.push_back(current_materials(context));  // index 0: the earlier vertices
  begin_end.material = 0;
  begin_end.vertices_at_material = 0;
}

void vertex_material_after_change(Context& context) {
  BeginEndState& begin_end = context.begin_end;
  if (begin_end.vertices.size() == begin_end.vertices_at_material ||
      begin_end.materials.size() >= kMaxVertexMaterials) {
    // No vertex uses the current entry yet (or the list is full): update it.
    begin_end.materials[begin_end.material] = current_materials(context);
    return;
  }
  begin_end.materials.push_back(current_materials(context));
  begin_end.material = static_cast<uint16_t>(begin_end.materials.size() - 1);
  begin_end.vertices_at_material = begin_end.vertices.size();
}

}  // namespace candela::gl
