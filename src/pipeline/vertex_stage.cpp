#include "pipeline/vertex_stage.hpp"

#include <algorithm>
#include <cmath>

namespace candela::pipeline {

namespace {

// Colour values are clamped to [0, 1] before rasterization (§2.14.7, GL's
// CLAMP_VERTEX_COLOR default); NaN becomes 0.
void store_color(ClipSpaceVertex& out, int first, Vec4 color) {
  for (int c = 0; c < 4; ++c) {
    const float value = color[c];
    out.varyings[static_cast<size_t>(first + c)] = value > 0.0f ? std::min(value, 1.0f) : 0.0f;
  }
}

Vec3 eye_normal(const VertexTransform& transform, Vec3 normal) {
  Vec3 n = transform.normal_matrix * normal;
  if (transform.rescale_normal) n = n * transform.rescale;
  if (transform.normalize) {
    const float len = length(n);
    if (len > 0.0f) n = n * (1.0f / len);
  }
  return n;
}

// The lit colour into the colour varyings. With separate specular in a
// textured draw (`secondary_apart`) the secondary colour goes to its own
// varyings at `secondary_first`, for the colour sum after texturing (§3.9,
// fragment_texture.hpp add_secondary_span). Untextured, it is added back
// here (the same sum, no texture function between) and NOT clamped: Mesa
// interpolates the two colours separately and clamps their sum per
// fragment, and interpolating the sum of the clamped colours is the same
// thing; the framebuffer's unorm conversion does the final clamp (a float
// colour buffer sees sums up to 2 in highlights: see the lighting report).
void store_lit(ClipSpaceVertex& out, int first, const shade::LitColor& lit, bool separate_specular,
               bool secondary_apart, int secondary_first) {
  if (!separate_specular) return store_color(out, first, lit.primary);
  if (secondary_apart) {
    store_color(out, first, lit.primary);
    for (int c = 0; c < 3; ++c)
      out.varyings[static_cast<size_t>(secondary_first + c)] = lit.secondary[c];
    return;
  }
  const Vec4 sum{lit.primary.x + lit.secondary.x, lit.primary.y + lit.secondary.y,
                 lit.primary.z + lit.secondary.z, lit.primary.w};
  for (int c = 0; c < 4; ++c) {
    const float value = sum[c];
    out.varyings[static_cast<size_t>(first + c)] = value > 0.0f ? std::min(value, 2.0f) : 0.0f;
  }
}

// GL_COLOR_SUM with lighting off (GL 1.4 §3.9): the colour and the
// secondary colour, each clamped to [0, 1] (§2.14.7), summed here, or the
// secondary colour kept apart for the sum after texturing. Out of line: the
// common path stays as small as it was.
[[gnu::noinline]] void store_color_sum(ClipSpaceVertex& out, const VertexInput& input,
                                       bool secondary_apart) {
  store_color(out, kVaryingColor, input.color);
  for (int c = 0; c < 3; ++c) {
    const float value = input.secondary_color[c];
    const float secondary = value > 0.0f ? std::min(value, 1.0f) : 0.0f;
    if (secondary_apart)
      out.varyings[static_cast<size_t>(kVaryingSecondary + c)] = secondary;
    else
      out.varyings[static_cast<size_t>(kVaryingColor + c)] += secondary;
  }
}

// Front colour (and back colour under two-sided lighting) of one vertex,
// through the one lighting equation of shade/lighting.hpp. Kept out of line:
// inlined into transform_vertex, its register needs make the unlit path
// save and spill registers on every vertex (+25 % instructions there).
[[gnu::noinline]] void light_vertex(const VertexTransform& transform, const VertexInput& input,
                                    ClipSpaceVertex& out) {
  if (!transform.vertex_colors) return;  // Phong shading lights the fragments instead
  const VertexLighting& l = *transform.lighting;
  const shade::PreparedLighting& p = l.prepared;
  const float w = out.eye.w;
  const float inverse_w = w != 0.0f && w != 1.0f ? 1.0f / w : 1.0f;
  const Vec3 position{out.eye.x * inverse_w, out.eye.y * inverse_w, out.eye.z * inverse_w};
  const Vec3 n = eye_normal(transform, input.normal);
  const ColorMaterial& cm = l.color_material;
  const bool separate = p.model.separate_specular;
  // Per-vertex materials (glMaterial inside glBegin/glEnd), else the draw's.
  const bool own = input.material < l.vertex_materials.size();
  const shade::Material& base_front = own ? l.vertex_materials[input.material].front : p.front;
  const shade::Material& base_back = own ? l.vertex_materials[input.material].back : p.back;
  const shade::Material front =
      cm.front ? with_color_material(cm, base_front, input.color) : base_front;
  store_lit(out, kVaryingColor, shade::evaluate_lighting(p, front, position, n), separate,
            transform.secondary_apart, kVaryingSecondary);
  if (!p.model.two_sided) return;
  const shade::Material back =
      cm.back ? with_color_material(cm, base_back, input.color) : base_back;
  store_lit(out, kVaryingBackColor,
            shade::evaluate_lighting(p, back, position, Vec3{-n.x, -n.y, -n.z}), separate,
            transform.secondary_apart, kVaryingBackSecondary);
}

// §2.11.4 and the texture matrices, for the units that need them.
[[gnu::noinline]] void generate_texture_coordinates(const VertexTransform& transform,
                                                    const VertexInput& input,
                                                    ClipSpaceVertex& out) {
  const TextureCoordinateStage& stage = transform.textures;
  const Vec3 n = stage.needs_normal ? eye_normal(transform, input.normal) : Vec3{};
  for (int unit = 0; unit < kMaxTextureUnits; ++unit) {
    if (!((stage.active_units >> unit) & 1u)) continue;
    const auto u = static_cast<size_t>(unit);
    const Vec4 t =
        texture_coordinates((*stage.units)[u], input.texcoords[u], input.position, out.eye, n);
    for (int c = 0; c < 4; ++c)
      out.varyings[static_cast<size_t>(kVaryingTexcoord0 + 4 * unit + c)] = t[c];
  }
}

}  // namespace

VertexTransform make_vertex_transform(const DrawState& state, bool phong_fills_only) {
  VertexTransform t;
  t.modelview = state.modelview;
  t.modelview_projection = state.projection * state.modelview;
  t.fog_from_coord = state.fog.from_fog_coord;
  t.normalize = state.lighting.normalize;
  t.rescale_normal = state.lighting.rescale_normal;
  t.textures = make_texture_coordinate_stage(state.textures);
  if (state.lighting.enabled || t.textures.needs_normal) {
    t.normal_matrix = inverse_transpose(state.modelview);
    // §2.11.3: f = 1 / sqrt(m31² + m32² + m33²), the third row of M⁻¹, which
    // is the third column of its transpose.
    const Vec3 row3 = t.normal_matrix.column(2);
    const float len = length(row3);
    t.rescale = len > 0.0f ? 1.0f / len : 1.0f;
  }
  t.secondary_apart = colour_sum_after_texturing(state);
  if (state.lighting.enabled) {
    t.lighting = &state.lighting;
    t.phong = state.shade_model == ShadeModel::kPhong;
    t.vertex_colors = !(t.phong && phong_fills_only);
  } else {
    t.color_sum = state.color_sum;
  }
  return t;
}

ClipSpaceVertex transform_vertex(const VertexTransform& transform, const VertexInput& input) {
  ClipSpaceVertex out;
  out.position = transform.modelview_projection * input.position;
  out.eye = transform.modelview * input.position;
  if (transform.lighting)
    light_vertex(transform, input, out);
  else if (transform.color_sum) [[unlikely]]
    store_color_sum(out, input, transform.secondary_apart);
  else
    store_color(out, kVaryingColor, input.color);
  for (int unit = 0; unit < kMaxTextureUnits; ++unit) {
    const Vec4 t = input.texcoords[static_cast<size_t>(unit)];
    for (int c = 0; c < 4; ++c)
      out.varyings[static_cast<size_t>(kVaryingTexcoord0 + 4 * unit + c)] = t[c];
  }
  if (transform.textures.active_units != 0) [[unlikely]]
    generate_texture_coordinates(transform, input, out);
  // The fog coordinate: glFogCoord's, or the eye-space depth |z_e| (the
  // spec's allowed approximation of the distance, which Mesa uses).
  out.varyings[kVaryingFog] = transform.fog_from_coord ? input.fog_coord : std::abs(out.eye.z);
  out.edge_flag = input.edge_flag;
  return out;
}

void run_vertex_stage(const VertexTransform& transform, std::span<const VertexInput> vertices,
                      std::vector<ClipSpaceVertex>& output) {
  output.resize(vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i) output[i] = transform_vertex(transform, vertices[i]);
}

// What the fragment stage lights (fragment_phong.hpp). The colour is the
// current one, unclamped, as colour material reads it.
PhongVertex phong_vertex(const VertexTransform& transform, const VertexInput& input) {
  const Vec4 eye = transform.modelview * input.position;
  const float inverse_w = eye.w != 0.0f && eye.w != 1.0f ? 1.0f / eye.w : 1.0f;
  const Vec3 n = eye_normal(transform, input.normal);
  PhongVertex v;
  v[kPhongEyePosition] = eye.x * inverse_w;
  v[kPhongEyePosition + 1] = eye.y * inverse_w;
  v[kPhongEyePosition + 2] = eye.z * inverse_w;
  v[kPhongEyeNormal] = n.x;
  v[kPhongEyeNormal + 1] = n.y;
  v[kPhongEyeNormal + 2] = n.z;
  for (int c = 0; c < 4; ++c) v[static_cast<size_t>(kPhongColor + c)] = input.color[c];
  return v;
}

void run_phong_vertex_stage(const VertexTransform& transform, std::span<const VertexInput> vertices,
                            std::vector<PhongVertex>& output) {
  output.resize(vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i) output[i] = phong_vertex(transform, vertices[i]);
}

}  // namespace candela::pipeline
