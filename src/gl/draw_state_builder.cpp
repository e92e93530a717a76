#include "gl/draw_state_builder.hpp"

#include <algorithm>
#include <cstdint>

#include "core/transform.hpp"
#include "gl/texture_draw_state.hpp"

namespace candela::gl {
namespace {

pipeline::PolygonMode to_polygon_mode(GLenum mode) {
  switch (mode) {
    case GL_POINT:
      return pipeline::PolygonMode::kPoint;
    case GL_LINE:
      return pipeline::PolygonMode::kLine;
    default:
      return pipeline::PolygonMode::kFill;
  }
}

// x + width in 64 bits, saturated to int (glScissor accepts any x and width ≥ 0).
raster::PixelRect scissor_rect(const ScissorState& s) {
  auto saturate = [](int64_t v) {
    return static_cast<int32_t>(std::clamp<int64_t>(v, INT32_MIN, INT32_MAX));
  };
  return {s.x, s.y, saturate(int64_t{s.x} + s.width), saturate(int64_t{s.y} + s.height)};
}

pipeline::StencilOp to_stencil_op(GLenum op) {
  switch (op) {
    case GL_ZERO:
      return pipeline::StencilOp::kZero;
    case GL_REPLACE:
      return pipeline::StencilOp::kReplace;
    case GL_INCR:
      return pipeline::StencilOp::kIncr;
    case GL_DECR:
      return pipeline::StencilOp::kDecr;
    case GL_INVERT:
      return pipeline::StencilOp::kInvert;
    case GL_INCR_WRAP:
      return pipeline::StencilOp::kIncrWrap;
    case GL_DECR_WRAP:
      return pipeline::StencilOp::kDecrWrap;
    default:
      return pipeline::StencilOp::kKeep;
  }
}

pipeline::BlendFactor to_blend_factor(GLenum factor) {
  using F = pipeline::BlendFactor;
  switch (factor) {
    case GL_ZERO:
      return F::kZero;
    case GL_SRC_COLOR:
      return F::kSrcColor;
    case GL_ONE_MINUS_SRC_COLOR:
      return F::kOneMinusSrcColor;
    case GL_DST_COLOR:
      return F::kDstColor;
    case GL_ONE_MINUS_DST_COLOR:
      return F::kOneMinusDstColor;
    case GL_SRC_ALPHA:
      return F::kSrcAlpha;
    case GL_ONE_MINUS_SRC_ALPHA:
      return F::kOneMinusSrcAlpha;
    case GL_DST_ALPHA:
      return F::kDstAlpha;
    case GL_ONE_MINUS_DST_ALPHA:
      return F::kOneMinusDstAlpha;
    case GL_CONSTANT_COLOR:
      return F::kConstantColor;
    case GL_ONE_MINUS_CONSTANT_COLOR:
      return F::kOneMinusConstantColor;
    case GL_CONSTANT_ALPHA:
      return F::kConstantAlpha;
    case GL_ONE_MINUS_CONSTANT_ALPHA:
      return F::kOneMinusConstantAlpha;
    case GL_SRC_ALPHA_SATURATE:
      return F::kSrcAlphaSaturate;
    default:
      return F::kOne;
  }
}

pipeline::BlendEquation to_blend_equation(GLenum mode) {
  switch (mode) {
    case GL_FUNC_SUBTRACT:
      return pipeline::BlendEquation::kSubtract;
    case GL_FUNC_REVERSE_SUBTRACT:
      return pipeline::BlendEquation::kReverseSubtract;
    case GL_MIN:
      return pipeline::BlendEquation::kMin;
    case GL_MAX:
      return pipeline::BlendEquation::kMax;
    default:
      return pipeline::BlendEquation::kAdd;
  }
}

raster::DepthFunc to_compare_func(GLenum func) {
  return raster::depth_func_from_gl(func).value_or(raster::DepthFunc::kAlways);
}

// The per-fragment operations after the depth test's state (§4.1.4–10).
void set_fragment_operations(const ServerState& s, pipeline::DrawState& d) {
  const ColorBufferState& cb = s.color_buffer;
  d.alpha_test = {cb.alpha_test, to_compare_func(cb.alpha_func), cb.alpha_reference};
  const StencilState& st = s.stencil;
  d.stencil = {st.test,
               to_compare_func(st.func),
               st.reference,
               st.value_mask,
               st.write_mask,
               to_stencil_op(st.fail),
               to_stencil_op(st.depth_fail),
               to_stencil_op(st.depth_pass)};
  d.blend = {cb.blend,
             to_blend_factor(cb.blend_src_rgb),
             to_blend_factor(cb.blend_dst_rgb),
             to_blend_factor(cb.blend_src_alpha),
             to_blend_factor(cb.blend_dst_alpha),
             to_blend_equation(cb.blend_equation_rgb),
             to_blend_equation(cb.blend_equation_alpha),
             cb.blend_color};
  d.logic_op = {cb.color_logic_op, static_cast<uint8_t>(cb.logic_op - GL_CLEAR)};
}

// GL_LIGHTING's state for the vertex stage: the enabled lights prepared
// once per draw, the normal flags and the colour-material terms.
pipeline::VertexLighting vertex_lighting(const ServerState& s) {
  pipeline::VertexLighting l;
  l.enabled = s.lighting.lighting;
  if (!l.enabled) return l;
  shade::LightingParameters parameters = s.lighting.parameters;
  for (int i = 0; i < shade::kMaxLights; ++i)
    parameters.lights[static_cast<size_t>(i)].enabled = (s.lighting.lights_enabled >> i) & 1u;
  l.prepared = shade::prepare_lighting(parameters);
  l.normalize = s.transform.normalize;
  l.rescale_normal = s.transform.rescale_normal;
  if (s.lighting.color_material) {
    const GLenum p = s.lighting.color_material_parameter;
    const GLenum face = s.lighting.color_material_face;
    l.color_material = {p == GL_AMBIENT || p == GL_AMBIENT_AND_DIFFUSE,
                        p == GL_DIFFUSE || p == GL_AMBIENT_AND_DIFFUSE,
                        p == GL_SPECULAR,
                        p == GL_EMISSION,
                        face != GL_BACK,
                        face != GL_FRONT};
  }
  return l;
}

}  // namespace

pipeline::DrawState make_draw_state(const Context& context) {
  const ServerState& s = context.state;
  pipeline::DrawState d;
  d.modelview = context.modelview.top();
  d.projection = context.projection.top();
  d.clip_planes = s.transform.clip_planes;
  d.clip_plane_enabled = s.transform.clip_plane_enabled;
  d.lighting = vertex_lighting(s);

  d.viewport = {s.viewport.x,      s.viewport.y,          s.viewport.width,
                s.viewport.height, s.viewport.depth_near, s.viewport.depth_far};
  d.shade_model = s.lighting.shade_model == GL_FLAT        ? pipeline::ShadeModel::kFlat
                  : s.lighting.shade_model == GL_PHONG_WIN ? pipeline::ShadeModel::kPhong
                                                           : pipeline::ShadeModel::kSmooth;
  d.polygon_mode_front = to_polygon_mode(s.polygon.mode_front);
  d.polygon_mode_back = to_polygon_mode(s.polygon.mode_back);
  d.cull.enabled = s.polygon.cull_face;
  d.cull.mode = static_cast<raster::CullFace>(s.polygon.cull_face_mode);
  d.cull.front_face = static_cast<raster::FrontFace>(s.polygon.front_face);
  d.polygon_offset = s.polygon.offset;
  d.from_display_list = context.lists.call_depth > 0;
  d.point_size = s.point.size;
  d.point = {s.point.distance_attenuation, s.point.size_min, s.point.size_max};
  d.line_width = s.line.width;
  d.point_smooth = s.point.smooth;
  d.line_smooth = s.line.smooth;
  d.polygon_smooth = s.polygon.smooth;
  d.dither = s.color_buffer.dither;
  d.framebuffer_srgb = s.color_buffer.framebuffer_srgb;
  d.multisample = {s.multisample.multisample,           s.multisample.sample_alpha_to_coverage,
                   s.multisample.sample_alpha_to_one,   s.multisample.sample_coverage,
                   s.multisample.sample_coverage_value, s.multisample.sample_coverage_invert};
  d.line_stipple = {s.line.stipple, s.line.stipple_factor, s.line.stipple_pattern};
  d.polygon_stipple = {s.polygon.stipple, s.polygon_stipple_pattern};

  d.scissor_enabled = s.scissor.test;
  d.scissor = scissor_rect(s.scissor);
  d.depth_test_enabled = s.depth.test && context.framebuffer.depth.bits > 0;
  d.depth_func = raster::depth_func_from_gl(s.depth.func).value_or(raster::DepthFunc::kLess);
  d.depth_mask = s.depth.mask;
  d.fog = {s.fog.enabled,
           s.fog.mode == GL_LINEAR ? pipeline::FogMode::kLinear
           : s.fog.mode == GL_EXP2 ? pipeline::FogMode::kExp2
                                   : pipeline::FogMode::kExp,
           s.fog.density,
           s.fog.start,
           s.fog.end,
           s.fog.color,
           s.fog.coordinate_source == GL_FOG_COORD};
  d.color_sum = s.fog.color_sum;
  set_fragment_operations(s, d);
  d.color_mask = s.color_buffer.mask;
  // glDrawBuffer(GL_NONE): fragments reach no colour buffer (spec §4.2.1).
  if (s.color_buffer.draw_buffer == GL_NONE) d.color_mask = {false, false, false, false};
  for (int unit = 0; unit < pipeline::kMaxTextureUnits; ++unit)
    d.textures[static_cast<size_t>(unit)] = make_texture_unit(context, unit);
  return d;
}

pipeline::DrawState make_window_space_draw_state(const Context& context) {
  pipeline::DrawState d = make_draw_state(context);
  const int width = context.framebuffer.width(), height = context.framebuffer.height();
  d.modelview = Mat4::identity();
  // glOrtho(0, W, 0, H, 0, −1): window x, y to NDC, and z to 2z − 1.
  d.projection = ortho(0, static_cast<float>(width), 0, static_cast<float>(height), 0, -1);
  d.clip_plane_enabled = 0;
  d.lighting = {};
  d.viewport = {0, 0, width, height, 0.0, 1.0};
  d.shade_model = pipeline::ShadeModel::kFlat;
  d.polygon_mode_front = d.polygon_mode_back = pipeline::PolygonMode::kFill;
  d.cull.enabled = false;
  d.polygon_offset = {};
  d.polygon_stipple.enabled = false;
  d.from_display_list = false;
  d.fog.from_fog_coord = true;  // the vertices carry the raster distance (§3.10)
  // The vertices carry the raster position's texture coordinates, already
  // generated and transformed when the raster position was set (§2.13).
  for (pipeline::TextureUnit& unit : d.textures) {
    for (pipeline::TexGenCoordinate& gen : unit.texgen) gen.enabled = false;
    unit.matrix = Mat4::identity();
    unit.matrix_is_identity = true;
  }
  return d;
}

}  // namespace candela::gl
