#include "gl/evaluator_vertex.hpp"

#include <cmath>
#include <optional>

#include "gl/begin_end.hpp"
#include "gl/evaluator_eval.hpp"

namespace candela::gl {
namespace {

using T = MapTarget;

bool is_on(uint32_t enabled, MapTarget target) {
  return ((enabled >> static_cast<int>(target)) & 1u) != 0;
}

// "MAPn_VERTEX_4 overrides MAPn_VERTEX_3" (§5.1).
std::optional<MapTarget> vertex_map(uint32_t enabled) {
  if (is_on(enabled, T::kVertex4)) return T::kVertex4;
  if (is_on(enabled, T::kVertex3)) return T::kVertex3;
  return std::nullopt;
}

// Of several texture maps, "only the evaluation of the map that produces
// the larger number of coordinates is carried out" (§5.1).
std::optional<MapTarget> texture_map(uint32_t enabled) {
  for (MapTarget t : {T::kTextureCoord4, T::kTextureCoord3, T::kTextureCoord2, T::kTextureCoord1})
    if (is_on(enabled, t)) return t;
  return std::nullopt;
}

// k evaluated values as the command they stand for takes them: glVertex3 and
// glTexCoord1–3 fill the rest from (0, 0, 0, 1).
Vec4 padded(const float* values, MapTarget target) {
  Vec4 result{0, 0, 0, 1};
  for (int c = 0; c < map_components(target); ++c) result[c] = values[c];
  return result;
}

// The vertex's attributes other than its position: evaluated where a map
// is enabled, current otherwise. `evaluate(target, out)` evaluates a map.
template <class Evaluate>
pipeline::VertexInput evaluated_attributes(const Context& context, uint32_t enabled,
                                           Evaluate&& evaluate) {
  pipeline::VertexInput vertex = current_vertex(context, {});
  float values[4];
  if (is_on(enabled, T::kColor4)) {
    evaluate(T::kColor4, values);
    vertex.color = padded(values, T::kColor4);
  }
  if (is_on(enabled, T::kNormal)) {
    evaluate(T::kNormal, values);
    vertex.normal = {values[0], values[1], values[2]};
  }
  if (const std::optional<MapTarget> texture = texture_map(enabled)) {
    evaluate(*texture, values);
    vertex.texcoords[0] = padded(values, *texture);
  }
  return vertex;
}

// GL_AUTO_NORMAL: the unit normal ∂p/∂u × ∂p/∂v of the surface (§5.1 leaves
// the method free; this is Mesa's: derivatives with respect to the
// normalized parameters, normalized unless zero). For MAP2_VERTEX_4 p is
// (x/w, y/w, z/w), whose derivatives are w²-scaled to ∂x·w − x·∂w: the
// scale does not change the direction.
Vec3 surface_normal(const float* p, const float* du, const float* dv, bool rational) {
  Vec3 a{du[0], du[1], du[2]}, b{dv[0], dv[1], dv[2]};
  if (rational) {
    const float w = p[3];
    a = {du[0] * w - du[3] * p[0], du[1] * w - du[3] * p[1], du[2] * w - du[3] * p[2]};
    b = {dv[0] * w - dv[3] * p[0], dv[1] * w - dv[3] * p[1], dv[2] * w - dv[3] * p[2]};
  }
  Vec3 n = cross(a, b);
  const float length_squared = dot(n, n);
  if (length_squared > 0.0f) n = n * (1.0f / std::sqrt(length_squared));
  return n;
}

}  // namespace

// p'(u) = p((u − u1)/(u2 − u1)) for each map's own domain (§5.1).
void eval_coord1(Context& context, float u) {
  const uint32_t enabled = context.state.eval.map1_enabled;
  const std::optional<MapTarget> vertex_target = vertex_map(enabled);
  if (!vertex_target || !context.begin_end.active) return;
  const EvaluatorMaps& maps = context.evaluator_maps;
  auto evaluate = [&](MapTarget target, float* out) {
    const Map1& map = maps.curve(target);
    evaluate_bezier_curve(map.points, map.order, map_components(target),
                          (u - map.u1) / (map.u2 - map.u1), out);
  };
  pipeline::VertexInput vertex = evaluated_attributes(context, enabled, evaluate);
  float position[4];
  evaluate(*vertex_target, position);
  vertex.position = padded(position, *vertex_target);
  emit_vertex_input(context, vertex);
}

void eval_coord2(Context& context, float u, float v) {
  const EvalState& eval = context.state.eval;
  const uint32_t enabled = eval.map2_enabled;
  const std::optional<MapTarget> vertex_target = vertex_map(enabled);
  if (!vertex_target || !context.begin_end.active) return;
  const EvaluatorMaps& maps = context.evaluator_maps;
  auto parameters = [&](const Map2& map) {
    return std::pair{(u - map.u1) / (map.u2 - map.u1), (v - map.v1) / (map.v2 - map.v1)};
  };
  auto evaluate = [&](MapTarget target, float* out) {
    const Map2& map = maps.surface(target);
    const auto [s, t] = parameters(map);
    evaluate_bezier_surface(map.points, map.uorder, map.vorder, map_components(target), s, t, out);
  };
  pipeline::VertexInput vertex = evaluated_attributes(context, enabled, evaluate);
  const Map2& map = maps.surface(*vertex_target);
  const auto [s, t] = parameters(map);
  float position[4], du[4], dv[4];
  if (eval.auto_normal) {
    evaluate_bezier_surface(map.points, map.uorder, map.vorder, map_components(*vertex_target), s,
                            t, position, du, dv);
    vertex.normal = surface_normal(position, du, dv, *vertex_target == T::kVertex4);
  } else {
    evaluate(*vertex_target, position);
  }
  vertex.position = padded(position, *vertex_target);
  emit_vertex_input(context, vertex);
}

}  // namespace candela::gl
