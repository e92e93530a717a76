#include "pipeline/fragment_texture.hpp"

#include <algorithm>
#include <bit>

#include "pipeline/texture_env.hpp"
#include "pipeline/texture_sample.hpp"

namespace candela::pipeline {
namespace {

struct Coordinates {
  float s = 0, t = 0, r = 0;  // r: kThreeD only
};

// (s/q, t/q) of `unit` at the centre of pixel (x, y), and r/q for a 3D
// texture (kThreeD; chosen per unit and span, so 2D units never pay it).
template <bool kThreeD>
Coordinates coordinates_at(const SetupTriangle& triangle, const std::array<Plane, 4>& planes, int x,
                           int y) {
  const float w = 1.0f / triangle.inverse_w.at(x, y);
  const float s = planes[0].at(x, y) * w, t = planes[1].at(x, y) * w, q = planes[3].at(x, y) * w;
  float r = 0.0f;
  if constexpr (kThreeD) r = planes[2].at(x, y) * w;
  if (q == 1.0f) return {s, t, r};
  const float inverse_q = 1.0f / q;
  return {s * inverse_q, t * inverse_q, r * inverse_q};
}

// λ of the 2×2 quad whose lower-left pixel is (qx, qy).
template <bool kThreeD>
float quad_lod(const SetupTriangle& triangle, const std::array<Plane, 4>& planes,
               const TextureUnit& unit, int qx, int qy) {
  const Coordinates c00 = coordinates_at<kThreeD>(triangle, planes, qx, qy);
  const Coordinates c10 = coordinates_at<kThreeD>(triangle, planes, qx + 1, qy);
  const Coordinates c01 = coordinates_at<kThreeD>(triangle, planes, qx, qy + 1);
  return texture_lod(*unit.image, unit.sampler, c10.s - c00.s, c10.t - c00.t, c01.s - c00.s,
                     c01.t - c00.t, c10.r - c00.r, c01.r - c00.r);
}

// Coordinates and λ (when `needs_lod`) of the fragments of `mask`.
template <bool kThreeD>
void span_coordinates(const SetupTriangle& triangle, const std::array<Plane, 4>& planes,
                      const TextureUnit& unit, bool needs_lod, int y, int x0, uint64_t mask,
                      float* s, float* t, float* r, float* lod) {
  const int quad_y = y & ~1;
  int lod_quad_x = x0 - 2;  // no quad yet
  float quad_value = 0.0f;
  for (uint64_t bits = mask; bits != 0; bits &= bits - 1) {
    const int i = std::countr_zero(bits);
    const int x = x0 + i;
    const Coordinates c = coordinates_at<kThreeD>(triangle, planes, x, y);
    s[i] = c.s;
    t[i] = c.t;
    if constexpr (kThreeD) r[i] = c.r;
    if (needs_lod && (x & ~1) != lod_quad_x) {
      lod_quad_x = x & ~1;
      quad_value = quad_lod<kThreeD>(triangle, planes, unit, lod_quad_x, quad_y);
    }
    lod[i] = quad_value;
  }
}

}  // namespace

TextureVertex texture_vertex_of(const ClipSpaceVertex& vertex, bool back) {
  TextureVertex coords;
  for (size_t unit = 0; unit < kMaxTextureUnits; ++unit) {
    const size_t first = static_cast<size_t>(kVaryingTexcoord0) + 4 * unit;
    coords[unit] = {vertex.varyings[first], vertex.varyings[first + 1], vertex.varyings[first + 2],
                    vertex.varyings[first + 3]};
  }
  const auto secondary = static_cast<size_t>(back ? kVaryingBackSecondary : kVaryingSecondary);
  coords[kSecondarySlot] = {vertex.varyings[secondary], vertex.varyings[secondary + 1],
                            vertex.varyings[secondary + 2], 0.0f};
  return coords;
}

void add_secondary_span(const SetupTriangle& triangle, const TexturedTriangle& textured, int y,
                        int x0, uint64_t mask, SpanColors& colors) {
  const std::array<Plane, 4>& planes = textured.over_w[kSecondarySlot];
  for (uint64_t bits = mask; bits != 0; bits &= bits - 1) {
    const int i = std::countr_zero(bits);
    const auto p = static_cast<size_t>(i);
    const float w = 1.0f / triangle.inverse_w.at(x0 + i, y);
    colors.r[p] = std::clamp(colors.r[p] + planes[0].at(x0 + i, y) * w, 0.0f, 1.0f);
    colors.g[p] = std::clamp(colors.g[p] + planes[1].at(x0 + i, y) * w, 0.0f, 1.0f);
    colors.b[p] = std::clamp(colors.b[p] + planes[2].at(x0 + i, y) * w, 0.0f, 1.0f);
  }
}

std::shared_ptr<const FragmentTexturing> make_fragment_texturing(
    const std::array<TextureUnit, kMaxTextureUnits>& units) {
  uint32_t enabled = 0, lod = 0;
  for (int i = 0; i < kMaxTextureUnits; ++i) {
    const TextureUnit& unit = units[static_cast<size_t>(i)];
    if (!unit.enabled()) continue;
    enabled |= 1u << i;
    if (texture_needs_lod(unit.sampler)) lod |= 1u << i;
  }
  if (enabled == 0) return nullptr;
  auto texturing = std::make_shared<FragmentTexturing>();
  texturing->units = units;
  for (uint32_t bits = enabled; bits != 0; bits &= bits - 1) {
    const auto i = static_cast<size_t>(std::countr_zero(bits));
    const TextureImage& image = *texturing->units[i].image;
    if (image.target == TextureTarget::kCubeMap) {
      texturing->cube_units |= 1u << i;
      texturing->cube_faces[i] = prepare_cube_faces(image, units[i].sampler);
    }
    texturing->prepared[i] = prepare_texture(image, units[i].sampler);
  }
  texturing->enabled_units = enabled;
  texturing->lod_units = lod;
  if (std::has_single_bit(enabled)) {
    const TextureUnit& unit = units[static_cast<size_t>(std::countr_zero(enabled))];
    texturing->single_unit_env = choose_classic_env_span(unit.env_mode, unit.image->format);
  }
  return texturing;
}

TexturedTriangle setup_textured_triangle(const std::array<const WindowVertex*, 3>& window,
                                         const std::array<const TextureVertex*, 3>& coords,
                                         uint32_t enabled_units) {
  const std::array<Vec2d, 3> p{Vec2d{window[0]->x, window[0]->y}, Vec2d{window[1]->x, window[1]->y},
                               Vec2d{window[2]->x, window[2]->y}};
  TexturedTriangle t;
  for (uint32_t bits = enabled_units; bits != 0; bits &= bits - 1) {
    const auto unit = static_cast<size_t>(std::countr_zero(bits));
    for (int k = 0; k < 4; ++k) {
      std::array<double, 3> over_w;
      for (size_t v = 0; v < 3; ++v)
        over_w[v] = static_cast<double>((*coords[v])[unit][k]) * window[v]->inverse_w;
      t.over_w[unit][static_cast<size_t>(k)] = to_float_plane(plane_through(p, over_w));
    }
  }
  return t;
}

TexturedTriangle constant_textured_triangle(const TextureVertex& coords, float inverse_w,
                                            uint32_t enabled_units) {
  TexturedTriangle t;
  for (uint32_t bits = enabled_units; bits != 0; bits &= bits - 1) {
    const auto unit = static_cast<size_t>(std::countr_zero(bits));
    for (int k = 0; k < 4; ++k)
      t.over_w[unit][static_cast<size_t>(k)] = constant_plane(coords[unit][k] * inverse_w);
  }
  return t;
}

void texture_span(const SetupTriangle& triangle, const TexturedTriangle& textured,
                  const FragmentTexturing& texturing, int y, int x0, uint64_t mask,
                  SpanColors& colors) {
  // Unit by unit: coordinates and λ of every fragment, then one call of the
  // unit's span sampler; then the texture functions fragment by fragment.
  alignas(16) float s[kMaxSpanPixels], t[kMaxSpanPixels], r[kMaxSpanPixels], lod[kMaxSpanPixels];
  alignas(16) float texels[kMaxTextureUnits][4 * kMaxSpanPixels];
  for (uint32_t units = texturing.enabled_units; units != 0; units &= units - 1) {
    const int unit_index = std::countr_zero(units);
    const auto u = static_cast<size_t>(unit_index);
    const std::array<Plane, 4>& planes = textured.over_w[u];
    const bool needs_lod = (texturing.lod_units >> unit_index) & 1u;
    if ((texturing.cube_units >> unit_index) & 1u) {
      sample_cube_span(triangle, planes, texturing.units[u], texturing.cube_faces[u], needs_lod, y,
                       x0, mask, texels[u]);
      continue;
    }
    const PreparedTexture& prepared = texturing.prepared[u];
    if (prepared.three_d)
      span_coordinates<true>(triangle, planes, texturing.units[u], needs_lod, y, x0, mask, s, t, r,
                             lod);
    else
      span_coordinates<false>(triangle, planes, texturing.units[u], needs_lod, y, x0, mask, s, t, r,
                              lod);
    prepared.sample_span(prepared, s, t, r, lod, mask, texels[u]);
  }
  if (texturing.single_unit_env) {
    const auto u = static_cast<size_t>(std::countr_zero(texturing.enabled_units));
    texturing.single_unit_env(texturing.units[u].env_color, texels[u], mask, colors);
    return;
  }
  std::array<Vec4, kMaxTextureUnits> fragment_texels{};
  for (uint64_t bits = mask; bits != 0; bits &= bits - 1) {
    const int i = std::countr_zero(bits);
    const auto p = static_cast<size_t>(i);
    const Vec4 primary{colors.r[p], colors.g[p], colors.b[p], colors.a[p]};
    Vec4 color = primary;
    for (uint32_t units = texturing.enabled_units; units != 0; units &= units - 1) {
      const auto u = static_cast<size_t>(std::countr_zero(units));
      const float* texel = texels[u] + 4 * i;
      fragment_texels[u] = {texel[0], texel[1], texel[2], texel[3]};
    }
    for (uint32_t units = texturing.enabled_units; units != 0; units &= units - 1) {
      const int unit_index = std::countr_zero(units);
      const TextureUnit& unit = texturing.units[static_cast<size_t>(unit_index)];
      color = apply_texture_env(unit, unit.image->format,
                                {color, primary, fragment_texels, unit_index});
    }
    colors.r[p] = color.x;
    colors.g[p] = color.y;
    colors.b[p] = color.z;
    colors.a[p] = color.w;
  }
}

}  // namespace candela::pipeline
