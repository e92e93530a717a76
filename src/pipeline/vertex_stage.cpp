#include "pipeline/vertex_stage.hpp"

#include <algorithm>

namespace candela::pipeline {

VertexTransform make_vertex_transform(const DrawState& state) {
  return {state.modelview, state.projection * state.modelview};
}

ClipSpaceVertex transform_vertex(const VertexTransform& transform, const VertexInput& input) {
  ClipSpaceVertex out;
  out.position = transform.modelview_projection * input.position;
  out.eye = transform.modelview * input.position;
  // Colours are clamped to [0, 1] before rasterization (§2.14.7, GL's
  // CLAMP_VERTEX_COLOR default); NaN becomes 0.
  for (int c = 0; c < 4; ++c) {
    const float value = input.color[c];
    out.varyings[static_cast<size_t>(kVaryingColor + c)] =
        value > 0.0f ? std::min(value, 1.0f) : 0.0f;
  }
  for (int unit = 0; unit < kMaxTextureUnits; ++unit) {
    const Vec4 t = input.texcoords[static_cast<size_t>(unit)];
    for (int c = 0; c < 4; ++c)
      out.varyings[static_cast<size_t>(kVaryingTexcoord0 + 4 * unit + c)] = t[c];
  }
  out.edge_flag = input.edge_flag;
  return out;
}

void run_vertex_stage(const VertexTransform& transform, std::span<const VertexInput> vertices,
                      std::vector<ClipSpaceVertex>& output) {
  output.resize(vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i) output[i] = transform_vertex(transform, vertices[i]);
}

}  // namespace candela::pipeline
