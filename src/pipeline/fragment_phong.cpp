#include "pipeline/fragment_phong.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "pipeline/fragment_ops.hpp"
#include "pipeline/fragment_texture.hpp"

namespace candela::pipeline {
namespace {

float clamp_to(float value, float high) {
  return value > 0.0f ? std::min(value, high) : 0.0f;  // NaN to 0
}

// Step 4 of process_span for Phong shading: the lit colour of every covered
// fragment. kTrack: colour material applies to this triangle's face, so the
// colour varyings are interpolated too.
template <bool kTrack>
void light_span(const SetupTriangle& triangle, const PhongTriangle& phong,
                const PhongLighting& lighting, int y, int x0, uint64_t mask, SpanColors& out,
                SpanColors* secondary) {
  const float w0 = triangle.inverse_w.at(x0, y), w_dx = triangle.inverse_w.dx;
  constexpr size_t kCount = kTrack ? kPhongVaryingCount : kPhongColor;  // position, normal
  std::array<float, kPhongVaryingCount> start{}, step{};
  for (size_t k = 0; k < kCount; ++k) {
    start[k] = phong.over_w[k].at(x0, y);
    step[k] = phong.over_w[k].dx;
  }
  for (uint64_t bits = mask; bits != 0; bits &= bits - 1) {
    const int i = std::countr_zero(bits);
    const auto fi = static_cast<float>(i);
    const float w = 1.0f / (w0 + w_dx * fi);
    std::array<float, kPhongVaryingCount> v{};
    for (size_t k = 0; k < kCount; ++k) v[k] = (start[k] + step[k] * fi) * w;
    const float* p = &v[kPhongEyePosition];
    const float* n = &v[kPhongEyeNormal];
    const float* c = &v[kPhongColor];
    const Vec4 color = kTrack ? Vec4{c[0], c[1], c[2], c[3]} : Vec4{};
    Vec4 apart{};
    const Vec4 lit = shade_phong_fragment(lighting, phong.back_material, {p[0], p[1], p[2]},
                                          {n[0], n[1], n[2]}, color, secondary ? &apart : nullptr);
    const auto k = static_cast<size_t>(i);
    if (secondary) {
      secondary->r[k] = apart.x;
      secondary->g[k] = apart.y;
      secondary->b[k] = apart.z;
    }
    out.r[k] = lit.x;
    out.g[k] = lit.y;
    out.b[k] = lit.z;
    out.a[k] = lit.w;
  }
}

// The lit colours of the fragments in `mask`, with or without colour
// material tracking. `secondary`: the secondary colours go there instead of
// into `colors` (the colour sum after texturing).
void phong_colors(const SetupTriangle& triangle, const PhongTriangle& phong,
                  const PhongLighting& lighting, int y, int x0, uint64_t mask, SpanColors& colors,
                  SpanColors* secondary = nullptr) {
  const ColorMaterial& cm = lighting.color_material;
  const bool track = lighting.color_material_enabled && (phong.back_material ? cm.back : cm.front);
  if (track)
    light_span<true>(triangle, phong, lighting, y, x0, mask, colors, secondary);
  else
    light_span<false>(triangle, phong, lighting, y, x0, mask, colors, secondary);
}

// process_span (fragment.cpp) with per-fragment lighting in place of the
// colour interpolation; the other steps are the same.
template <DepthKey kKey>
void process_phong_span(const SetupTriangle& triangle, const PhongTriangle& phong,
                        const PhongLighting& lighting, const SpanExtras& /*extras*/,
                        const FragmentState& state, Framebuffer& framebuffer, int y, int x0,
                        int x1) {
  const int count = x1 - x0;
  const uint64_t mask = surviving_fragments<kKey>(triangle, state, framebuffer.depth, y, x0, count);
  if (mask == 0) return;
  SpanColors colors{};  // the writer reads every lane, covered or not
  phong_colors(triangle, phong, lighting, y, x0, mask, colors);
  state.write_color(framebuffer.color, y, x0, count, mask, colors, state.color_mask);
}

// The general route (fragment_ops.hpp) with per-fragment lighting.
void process_phong_span_general(const SetupTriangle& triangle, const PhongTriangle& phong,
                                const PhongLighting& lighting, const SpanExtras& extras,
                                const FragmentState& state, Framebuffer& framebuffer, int y, int x0,
                                int x1) {
  const int count = x1 - x0;
  const uint64_t mask =
      surviving_fragments<DepthKey::kNoDepthTest>(triangle, state, framebuffer.depth, y, x0, count);
  if (mask == 0) return;
  SpanColors colors{};
  const bool textured = extras.textured && state.texturing;
  // §3.9: with separate specular, the secondary colour waits for texturing.
  SpanColors secondary{};
  const bool apart = textured && state.colour_sum_after_texturing;
  phong_colors(triangle, phong, lighting, y, x0, mask, colors, apart ? &secondary : nullptr);
  if (textured) texture_span(triangle, *extras.textured, *state.texturing, y, x0, mask, colors);
  if (apart) {
    for (uint64_t bits = mask; bits != 0; bits &= bits - 1) {
      const auto k = static_cast<size_t>(std::countr_zero(bits));
      colors.r[k] = std::min(colors.r[k] + secondary.r[k], 1.0f);
      colors.g[k] = std::min(colors.g[k] + secondary.g[k], 1.0f);
      colors.b[k] = std::min(colors.b[k] + secondary.b[k], 1.0f);
    }
  }
  complete_span(triangle, state, framebuffer, y, x0, count, mask, colors, extras.smooth);
}

}  // namespace

PhongVertex phong_varyings_at(Vec4 position, const std::array<Vec4, 3>& triangle,
                              const std::array<const PhongVertex*, 3>& varyings) {
  auto to_double = [](Vec4 v) { return Vec4d{v.x, v.y, v.z, v.w}; };
  const Vec4d p0 = to_double(triangle[0]);
  const Vec4d e1 = to_double(triangle[1]) - p0, e2 = to_double(triangle[2]) - p0;
  const Vec4d d = to_double(position) - p0;
  // Normal equations of min |d − λ1·e1 − λ2·e2|.
  const double g11 = dot(e1, e1), g12 = dot(e1, e2), g22 = dot(e2, e2);
  const double determinant = g11 * g22 - g12 * g12;
  double l1 = 0, l2 = 0;
  if (determinant > 1e-12 * g11 * g22 && std::isfinite(determinant)) {
    const double r1 = dot(e1, d), r2 = dot(e2, d);
    l1 = (r1 * g22 - r2 * g12) / determinant;
    l2 = (r2 * g11 - r1 * g12) / determinant;
  }
  PhongVertex v;
  for (size_t k = 0; k < kPhongVaryingCount; ++k) {
    const double a = (*varyings[0])[k], b = (*varyings[1])[k], c = (*varyings[2])[k];
    v[k] = static_cast<float>(a + l1 * (b - a) + l2 * (c - a));
  }
  return v;
}

PhongLighting make_phong_lighting(const VertexLighting& lighting) {
  PhongLighting p;
  p.prepared = lighting.prepared;
  p.color_material = lighting.color_material;
  const ColorMaterial& cm = lighting.color_material;
  p.color_material_enabled =
      (cm.front || cm.back) && (cm.ambient || cm.diffuse || cm.specular || cm.emission);
  return p;
}

PhongTriangle setup_phong_triangle(const std::array<const WindowVertex*, 3>& window,
                                   const std::array<const PhongVertex*, 3>& varyings,
                                   bool back_material) {
  const WindowVertex &a = *window[0], &b = *window[1], &c = *window[2];
  const std::array<Vec2d, 3> p{Vec2d{a.x, a.y}, Vec2d{b.x, b.y}, Vec2d{c.x, c.y}};
  PhongTriangle t;
  t.back_material = back_material;
  for (size_t k = 0; k < kPhongVaryingCount; ++k) {
    t.over_w[k] =
        to_float_plane(plane_through(p, {static_cast<double>((*varyings[0])[k]) * a.inverse_w,
                                         static_cast<double>((*varyings[1])[k]) * b.inverse_w,
                                         static_cast<double>((*varyings[2])[k]) * c.inverse_w}));
  }
  return t;
}

PhongSpanFunction choose_phong_span(DepthKey key, bool general) {
  if (general) return process_phong_span_general;
  return with_depth_key(
      key, []<DepthKey kKey>() -> PhongSpanFunction { return process_phong_span<kKey>; });
}

Vec4 shade_phong_fragment(const PhongLighting& lighting, bool back_material, Vec3 eye_position,
                          Vec3 eye_normal, Vec4 color, Vec4* secondary) {
  const shade::PreparedLighting& prepared = lighting.prepared;
  Vec3 n = eye_normal;
  const float len = length(n);
  if (len > 0.0f) n = n * (1.0f / len);
  if (back_material) n = Vec3{-n.x, -n.y, -n.z};
  const shade::Material& base = back_material ? prepared.back : prepared.front;
  const ColorMaterial& cm = lighting.color_material;
  const bool track = lighting.color_material_enabled && (back_material ? cm.back : cm.front);
  const shade::LitColor lit = shade::evaluate_lighting(
      prepared, track ? with_color_material(cm, base, color) : base, eye_position, n);
  if (secondary && prepared.model.separate_specular)
    *secondary = {clamp_to(lit.secondary.x, 1.0f), clamp_to(lit.secondary.y, 1.0f),
                  clamp_to(lit.secondary.z, 1.0f), 0.0f};
  if (!prepared.model.separate_specular || secondary)
    return {clamp_to(lit.primary.x, 1.0f), clamp_to(lit.primary.y, 1.0f),
            clamp_to(lit.primary.z, 1.0f), clamp_to(lit.primary.w, 1.0f)};
  // The colour sum of §3.9, as the vertex stage forms it (store_lit).
  return {clamp_to(lit.primary.x + lit.secondary.x, 2.0f),
          clamp_to(lit.primary.y + lit.secondary.y, 2.0f),
          clamp_to(lit.primary.z + lit.secondary.z, 2.0f), clamp_to(lit.primary.w, 2.0f)};
}

}  // namespace candela::pipeline
