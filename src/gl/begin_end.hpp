// glBegin / glEnd and the vertices between them (spec 2.1 §2.6): begin()
// opens a primitive, emit_vertex() captures a vertex with the current
// attributes (§2.7), end() hands the vertex list to the pipeline.
//
// Consumes: the context's current state (colour, normal, texture
// coordinates, edge flag) and its begin/end state.
// Produces: pipeline::VertexInput lists, drawn by Pipeline::draw at glEnd.
// emit_vertex is inline: it is the hottest path of an immediate-mode program.
#pragma once

#include <optional>

#include "gl/context.hpp"
#include "gl/gl_headers.hpp"

namespace candela::gl {

// GL_POINTS … GL_POLYGON, or nothing for another enum.
std::optional<pipeline::Primitive> primitive_from_gl(GLenum mode);

// glBegin: GL_INVALID_ENUM for a bad mode, GL_INVALID_OPERATION inside.
void begin_primitive(Context& context, GLenum mode);
// glEnd: draws the vertices; GL_INVALID_OPERATION outside glBegin.
void end_primitive(Context& context);

// Draws `vertices` as `primitive` with the context's current state (glEnd,
// glDrawArrays, glDrawElements all end here).
// `materials`: the per-vertex materials of a glBegin/glEnd primitive (empty
// otherwise).
void draw_vertices(Context& context, pipeline::Primitive primitive,
                   std::span<const pipeline::VertexInput> vertices,
                   std::span<const pipeline::VertexMaterial> materials = {});

// glVertex: a vertex at `position` (object coordinates) with the current
// attributes. Outside glBegin/glEnd it does nothing (the spec leaves it
// undefined; Mesa ignores it).
inline void emit_vertex(Context& context, const Vec4& position) {
  BeginEndState& begin_end = context.begin_end;
  if (!begin_end.active) return;
  const CurrentState& current = context.state.current;
  begin_end.vertices.push_back(pipeline::VertexInput{position, current.color, current.normal,
                                                     current.texcoords, current.edge_flag,
                                                     begin_end.material, current.fog_coord});
}

// The vertex glVertex(position) would emit, for a caller that replaces some
// of its attributes before emit_vertex_input (the evaluators, §5.1: their
// values are used instead of the current ones, which stay as they are).
inline pipeline::VertexInput current_vertex(const Context& context, const Vec4& position) {
  const CurrentState& current = context.state.current;
  return pipeline::VertexInput{position,          current.color,     current.normal,
                               current.texcoords, current.edge_flag, context.begin_end.material,
                               current.fog_coord};
}
inline void emit_vertex_input(Context& context, const pipeline::VertexInput& vertex) {
  if (context.begin_end.active) context.begin_end.vertices.push_back(vertex);
}

// glMaterial between glBegin and glEnd changes the material of the vertices
// that follow only (§2.14.2). Called around the change of the context's
// material: `before` snapshots the material the earlier vertices use (once
// per primitive), `after` gives the following vertices the new one.
// Consecutive changes with no vertex between them share one entry; past
// 65536 entries in one primitive the last entry is updated in place.
void vertex_material_before_change(Context& context);
void vertex_material_after_change(Context& context);

}  // namespace candela::gl
