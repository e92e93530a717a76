#include "gl/texture_draw_state.hpp"

#include <algorithm>

#include "gl/limits.hpp"
#include "gl/texture_objects.hpp"

namespace candela::gl {
namespace {

using pipeline::TextureFilter;
using pipeline::TextureWrap;

TextureFilter to_filter(GLenum filter) {
  switch (filter) {
    case GL_NEAREST:
      return TextureFilter::kNearest;
    case GL_NEAREST_MIPMAP_NEAREST:
      return TextureFilter::kNearestMipmapNearest;
    case GL_LINEAR_MIPMAP_NEAREST:
      return TextureFilter::kLinearMipmapNearest;
    case GL_NEAREST_MIPMAP_LINEAR:
      return TextureFilter::kNearestMipmapLinear;
    case GL_LINEAR_MIPMAP_LINEAR:
      return TextureFilter::kLinearMipmapLinear;
    default:
      return TextureFilter::kLinear;
  }
}

TextureWrap to_wrap(GLenum wrap) {
  switch (wrap) {
    case GL_CLAMP:
      return TextureWrap::kClamp;
    case GL_CLAMP_TO_EDGE:
      return TextureWrap::kClampToEdge;
    case GL_CLAMP_TO_BORDER:
      return TextureWrap::kClampToBorder;
    case GL_MIRRORED_REPEAT:
      return TextureWrap::kMirroredRepeat;
    default:
      return TextureWrap::kRepeat;
  }
}

pipeline::TextureEnvMode to_env_mode(GLenum mode) {
  using M = pipeline::TextureEnvMode;
  switch (mode) {
    case GL_DECAL:
      return M::kDecal;
    case GL_REPLACE:
      return M::kReplace;
    case GL_BLEND:
      return M::kBlend;
    case GL_ADD:
      return M::kAdd;
    case GL_COMBINE:
      return M::kCombine;
    default:
      return M::kModulate;
  }
}

pipeline::CombineFunction to_combine_function(GLenum f) {
  using F = pipeline::CombineFunction;
  switch (f) {
    case GL_REPLACE:
      return F::kReplace;
    case GL_ADD:
      return F::kAdd;
    case GL_ADD_SIGNED:
      return F::kAddSigned;
    case GL_INTERPOLATE:
      return F::kInterpolate;
    case GL_SUBTRACT:
      return F::kSubtract;
    case GL_DOT3_RGB:
      return F::kDot3Rgb;
    case GL_DOT3_RGBA:
      return F::kDot3Rgba;
    default:
      return F::kModulate;
  }
}

pipeline::CombineArgument to_argument(GLenum source, GLenum operand) {
  using S = pipeline::CombineSource;
  using O = pipeline::CombineOperand;
  pipeline::CombineArgument a;
  switch (source) {
    case GL_CONSTANT:
      a.source = S::kConstant;
      break;
    case GL_PRIMARY_COLOR:
      a.source = S::kPrimaryColor;
      break;
    case GL_PREVIOUS:
      a.source = S::kPrevious;
      break;
    case GL_TEXTURE:
      a.source = S::kTexture;
      break;
    default:  // GL_TEXTUREn (validated by glTexEnv)
      a.source = S::kTextureUnit;
      a.unit = static_cast<uint8_t>(source - GL_TEXTURE0);
  }
  a.operand = operand == GL_ONE_MINUS_SRC_COLOR   ? O::kOneMinusSrcColor
              : operand == GL_SRC_ALPHA           ? O::kSrcAlpha
              : operand == GL_ONE_MINUS_SRC_ALPHA ? O::kOneMinusSrcAlpha
                                                  : O::kSrcColor;
  return a;
}

pipeline::TextureCombine to_combine(const TextureEnvState& env) {
  pipeline::TextureCombine c;
  c.rgb = to_combine_function(env.combine_rgb);
  c.alpha = to_combine_function(env.combine_alpha);
  for (size_t i = 0; i < 3; ++i) {
    c.rgb_arguments[i] = to_argument(env.source_rgb[i], env.operand_rgb[i]);
    c.alpha_arguments[i] = to_argument(env.source_alpha[i], env.operand_alpha[i]);
  }
  c.rgb_scale = env.rgb_scale;
  c.alpha_scale = env.alpha_scale;
  return c;
}

pipeline::TexGenMode to_texgen_mode(GLenum mode) {
  using M = pipeline::TexGenMode;
  switch (mode) {
    case GL_OBJECT_LINEAR:
      return M::kObjectLinear;
    case GL_SPHERE_MAP:
      return M::kSphereMap;
    case GL_NORMAL_MAP:
      return M::kNormalMap;
    case GL_REFLECTION_MAP:
      return M::kReflectionMap;
    default:
      return M::kEyeLinear;
  }
}

pipeline::TextureSampler make_sampler(const TextureParameters& p, int max_level, float unit_bias) {
  pipeline::TextureSampler s;
  s.min_filter = to_filter(p.min_filter);
  s.mag_filter = to_filter(p.mag_filter);
  s.wrap_s = to_wrap(p.wrap_s);
  s.wrap_t = to_wrap(p.wrap_t);
  s.wrap_r = to_wrap(p.wrap_r);
  s.border_color = p.border_color;
  s.min_lod = p.min_lod;
  s.max_lod = p.max_lod;
  s.base_level = p.base_level;
  s.max_level = max_level;
  const float bias = p.lod_bias + unit_bias;  // NaN: no bias
  s.lod_bias = bias == bias ? std::clamp(bias, -kMaxTextureLodBias, kMaxTextureLodBias) : 0.0f;
  return s;
}

// The enabled target the unit textures from (§3.8.15), or nothing.
std::optional<TextureBindingTarget> enabled_target(const TextureUnitEnables& e) {
  if (e.texture_cube_map) return TextureBindingTarget::kCubeMap;
  if (e.texture_3d) return TextureBindingTarget::k3d;
  if (e.texture_2d) return TextureBindingTarget::k2d;
  if (e.texture_1d) return TextureBindingTarget::k1d;
  return std::nullopt;
}

}  // namespace

pipeline::TextureUnit make_texture_unit(const Context& context, int unit) {
  pipeline::TextureUnit u;
  const auto index = static_cast<size_t>(unit);
  const TextureUnitEnables& enables = context.state.texture.units[index];
  const TextureUnitState& state = context.state.texture.unit_state[index];
  const std::optional<TextureBindingTarget> target = enabled_target(enables);
  if (!target) return u;
  const TextureObject& object = bound_texture(context, unit, *target);
  const std::optional<int> max_level = complete_max_level(object);
  if (!max_level) return u;
  u.image = object.image;
  u.sampler = make_sampler(object.parameters, *max_level, state.env.lod_bias);
  u.env_mode = to_env_mode(state.env.mode);
  u.env_color = state.env.color;
  u.combine = to_combine(state.env);
  const std::array<bool, 4> gen_enabled{enables.gen_s, enables.gen_t, enables.gen_r, enables.gen_q};
  for (size_t k = 0; k < 4; ++k)
    u.texgen[k] = {gen_enabled[k], to_texgen_mode(state.texgen[k].mode),
                   state.texgen[k].object_plane, state.texgen[k].eye_plane};
  u.matrix = context.texture_matrices[index].top();
  u.matrix_is_identity = u.matrix.elements == Mat4::identity().elements;
  return u;
}

}  // namespace candela::gl
