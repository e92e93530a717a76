#include "gl/texture_parameters.hpp"

#include <algorithm>
#include <cfloat>
#include <climits>
#include <cmath>

#include "core/mat.hpp"
#include "gl/dispatch.hpp"
#include "gl/texture_objects.hpp"

namespace candela::gl {

GLenum parameter_enum(double value) {
  if (!(value >= 0.0 && value < 4294967296.0)) return 0;
  return static_cast<GLenum>(value);
}

int parameter_int(double value) {
  if (std::isnan(value)) return INT_MIN;
  return static_cast<int>(std::clamp(value, double{INT_MIN}, double{INT_MAX}));
}

int parameter_count(GLenum pname) {
  switch (pname) {
    case GL_TEXTURE_BORDER_COLOR:
    case GL_TEXTURE_ENV_COLOR:
    case GL_OBJECT_PLANE:
    case GL_EYE_PLANE:
      return 4;
    default:
      return 1;
  }
}

namespace {

float unit_clamp(double v) {
  return v >= 1.0 ? 1.0f : (v > 0.0 ? static_cast<float>(v) : 0.0f);  // NaN → 0
}
Vec4 unit_clamp(const ParameterValues& v) {
  return {unit_clamp(v[0]), unit_clamp(v[1]), unit_clamp(v[2]), unit_clamp(v[3])};
}
float to_float(double v) {
  return static_cast<float>(std::clamp(v, -double{FLT_MAX}, double{FLT_MAX}));  // NaN stays
}

bool is_wrap(GLenum mode) {
  return mode == GL_REPEAT || mode == GL_CLAMP || mode == GL_CLAMP_TO_EDGE ||
         mode == GL_CLAMP_TO_BORDER || mode == GL_MIRRORED_REPEAT;
}
bool is_min_filter(GLenum f) {
  return f == GL_NEAREST || f == GL_LINEAR || f == GL_NEAREST_MIPMAP_NEAREST ||
         f == GL_LINEAR_MIPMAP_NEAREST || f == GL_NEAREST_MIPMAP_LINEAR ||
         f == GL_LINEAR_MIPMAP_LINEAR;
}

// Sets one enum parameter when `valid`, else records GL_INVALID_ENUM.
void set_enum(Context& c, GLenum& field, GLenum value, bool valid) {
  if (!valid) return record_error(c, GL_INVALID_ENUM);
  field = value;
}

}  // namespace

void tex_parameter(Context& c, GLenum target, GLenum pname, const ParameterValues& v) {
  if (reject_inside_begin_end(c)) return;
  const std::optional<TextureBindingTarget> which = binding_target(target);
  if (!which) return record_error(c, GL_INVALID_ENUM);
  TextureObject& object = bound_texture(c, active_unit(c), *which);
  TextureParameters& p = object.parameters;
  const GLenum e = parameter_enum(v[0]);
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      return set_enum(c, p.min_filter, e, is_min_filter(e));
    case GL_TEXTURE_MAG_FILTER:
      return set_enum(c, p.mag_filter, e, e == GL_NEAREST || e == GL_LINEAR);
    case GL_TEXTURE_WRAP_S:
      return set_enum(c, p.wrap_s, e, is_wrap(e));
    case GL_TEXTURE_WRAP_T:
      return set_enum(c, p.wrap_t, e, is_wrap(e));
    case GL_TEXTURE_WRAP_R:
      return set_enum(c, p.wrap_r, e, is_wrap(e));
    case GL_TEXTURE_BORDER_COLOR:
      p.border_color = unit_clamp(v);
      return;
    case GL_TEXTURE_MIN_LOD:
      p.min_lod = to_float(v[0]);
      return;
    case GL_TEXTURE_MAX_LOD:
      p.max_lod = to_float(v[0]);
      return;
    case GL_TEXTURE_LOD_BIAS:
      p.lod_bias = to_float(v[0]);
      return;
    case GL_TEXTURE_BASE_LEVEL:
    case GL_TEXTURE_MAX_LEVEL: {
      const int level = parameter_int(v[0]);
      if (level < 0) return record_error(c, GL_INVALID_VALUE);
      (pname == GL_TEXTURE_BASE_LEVEL ? p.base_level : p.max_level) = level;
      sync_image_format(object);
      return;
    }
    case GL_TEXTURE_PRIORITY:
      p.priority = unit_clamp(v[0]);
      return;
    case GL_GENERATE_MIPMAP:
      p.generate_mipmap = v[0] != 0.0;
      return;
    default:
      record_error(c, GL_INVALID_ENUM);
  }
}

std::optional<ParameterQuery> get_tex_parameter(Context& c, GLenum target, GLenum pname) {
  if (reject_inside_begin_end(c)) return std::nullopt;
  const std::optional<TextureBindingTarget> which = binding_target(target);
  if (!which) return record_error(c, GL_INVALID_ENUM), std::nullopt;
  const TextureParameters& p = bound_texture(c, active_unit(c), *which).parameters;
  ParameterQuery q;
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      q.values[0] = p.min_filter;
      break;
    case GL_TEXTURE_MAG_FILTER:
      q.values[0] = p.mag_filter;
      break;
    case GL_TEXTURE_WRAP_S:
      q.values[0] = p.wrap_s;
      break;
    case GL_TEXTURE_WRAP_T:
      q.values[0] = p.wrap_t;
      break;
    case GL_TEXTURE_WRAP_R:
      q.values[0] = p.wrap_r;
      break;
    case GL_TEXTURE_BORDER_COLOR:
      q = {{p.border_color.x, p.border_color.y, p.border_color.z, p.border_color.w}, 4, true};
      break;
    case GL_TEXTURE_MIN_LOD:
      q.values[0] = p.min_lod;
      break;
    case GL_TEXTURE_MAX_LOD:
      q.values[0] = p.max_lod;
      break;
    case GL_TEXTURE_LOD_BIAS:
      q.values[0] = p.lod_bias;
      break;
    case GL_TEXTURE_BASE_LEVEL:
      q.values[0] = p.base_level;
      break;
    case GL_TEXTURE_MAX_LEVEL:
      q.values[0] = p.max_level;
      break;
    case GL_TEXTURE_PRIORITY:
      q.values[0] = p.priority;
      break;
    case GL_TEXTURE_RESIDENT:
      q.values[0] = 1;  // every texture lives in memory
      break;
    case GL_GENERATE_MIPMAP:
      q.values[0] = p.generate_mipmap;
      break;
    default:
      return record_error(c, GL_INVALID_ENUM), std::nullopt;
  }
  return q;
}

namespace {

TextureUnitState& active_unit_state(Context& c) {
  return c.state.texture.unit_state[static_cast<size_t>(active_unit(c))];
}

bool is_env_mode(GLenum m) {
  return m == GL_MODULATE || m == GL_DECAL || m == GL_REPLACE || m == GL_BLEND || m == GL_ADD ||
         m == GL_COMBINE;
}
bool is_combine(GLenum f, bool rgb) {
  switch (f) {
    case GL_REPLACE:
    case GL_MODULATE:
    case GL_ADD:
    case GL_ADD_SIGNED:
    case GL_INTERPOLATE:
    case GL_SUBTRACT:
      return true;
    case GL_DOT3_RGB:
    case GL_DOT3_RGBA:
      return rgb;
    default:
      return false;
  }
}
bool is_source(GLenum s) {
  return s == GL_TEXTURE || s == GL_CONSTANT || s == GL_PRIMARY_COLOR || s == GL_PREVIOUS ||
         (s >= GL_TEXTURE0 && s < GL_TEXTURE0 + pipeline::kMaxTextureUnits);
}
bool is_operand(GLenum o, bool rgb) {
  return o == GL_SRC_ALPHA || o == GL_ONE_MINUS_SRC_ALPHA ||
         (rgb && (o == GL_SRC_COLOR || o == GL_ONE_MINUS_SRC_COLOR));
}

void set_scale(Context& c, float& field, double value) {
  if (value != 1.0 && value != 2.0 && value != 4.0) return record_error(c, GL_INVALID_VALUE);
  field = static_cast<float>(value);
}

// GL_TEXTURE_ENV's combiner names (GL 1.3 §3.8.13).
void tex_env_combine(Context& c, TextureEnvState& env, GLenum pname, double value) {
  const GLenum e = parameter_enum(value);
  if (pname >= GL_SOURCE0_RGB && pname <= GL_SOURCE2_RGB)
    return set_enum(c, env.source_rgb[pname - GL_SOURCE0_RGB], e, is_source(e));
  if (pname >= GL_SOURCE0_ALPHA && pname <= GL_SOURCE2_ALPHA)
    return set_enum(c, env.source_alpha[pname - GL_SOURCE0_ALPHA], e, is_source(e));
  if (pname >= GL_OPERAND0_RGB && pname <= GL_OPERAND2_RGB)
    return set_enum(c, env.operand_rgb[pname - GL_OPERAND0_RGB], e, is_operand(e, true));
  if (pname >= GL_OPERAND0_ALPHA && pname <= GL_OPERAND2_ALPHA)
    return set_enum(c, env.operand_alpha[pname - GL_OPERAND0_ALPHA], e, is_operand(e, false));
  switch (pname) {
    case GL_COMBINE_RGB:
      return set_enum(c, env.combine_rgb, e, is_combine(e, true));
    case GL_COMBINE_ALPHA:
      return set_enum(c, env.combine_alpha, e, is_combine(e, false));
    case GL_RGB_SCALE:
      return set_scale(c, env.rgb_scale, value);
    case GL_ALPHA_SCALE:
      return set_scale(c, env.alpha_scale, value);
    default:
      record_error(c, GL_INVALID_ENUM);
  }
}

}  // namespace

void tex_env(Context& c, GLenum target, GLenum pname, const ParameterValues& v) {
  if (reject_inside_begin_end(c)) return;
  TextureEnvState& env = active_unit_state(c).env;
  if (target == GL_TEXTURE_FILTER_CONTROL) {
    if (pname != GL_TEXTURE_LOD_BIAS) return record_error(c, GL_INVALID_ENUM);
    env.lod_bias = to_float(v[0]);
    return;
  }
  if (target != GL_TEXTURE_ENV) return record_error(c, GL_INVALID_ENUM);
  if (pname == GL_TEXTURE_ENV_MODE) {
    const GLenum mode = parameter_enum(v[0]);
    return set_enum(c, env.mode, mode, is_env_mode(mode));
  }
  if (pname == GL_TEXTURE_ENV_COLOR) {
    env.color = unit_clamp(v);
    return;
  }
  tex_env_combine(c, env, pname, v[0]);
}

std::optional<ParameterQuery> get_tex_env(Context& c, GLenum target, GLenum pname) {
  if (reject_inside_begin_end(c)) return std::nullopt;
  const TextureEnvState& env = active_unit_state(c).env;
  ParameterQuery q;
  if (target == GL_TEXTURE_FILTER_CONTROL && pname == GL_TEXTURE_LOD_BIAS) {
    q.values[0] = env.lod_bias;
    return q;
  }
  if (target != GL_TEXTURE_ENV) return record_error(c, GL_INVALID_ENUM), std::nullopt;
  if (pname >= GL_SOURCE0_RGB && pname <= GL_SOURCE2_RGB)
    q.values[0] = env.source_rgb[pname - GL_SOURCE0_RGB];
  else if (pname >= GL_SOURCE0_ALPHA && pname <= GL_SOURCE2_ALPHA)
    q.values[0] = env.source_alpha[pname - GL_SOURCE0_ALPHA];
  else if (pname >= GL_OPERAND0_RGB && pname <= GL_OPERAND2_RGB)
    q.values[0] = env.operand_rgb[pname - GL_OPERAND0_RGB];
  else if (pname >= GL_OPERAND0_ALPHA && pname <= GL_OPERAND2_ALPHA)
    q.values[0] = env.operand_alpha[pname - GL_OPERAND0_ALPHA];
  else if (pname == GL_TEXTURE_ENV_MODE)
    q.values[0] = env.mode;
  else if (pname == GL_TEXTURE_ENV_COLOR)
    q = {{env.color.x, env.color.y, env.color.z, env.color.w}, 4, true};
  else if (pname == GL_COMBINE_RGB)
    q.values[0] = env.combine_rgb;
  else if (pname == GL_COMBINE_ALPHA)
    q.values[0] = env.combine_alpha;
  else if (pname == GL_RGB_SCALE)
    q.values[0] = env.rgb_scale;
  else if (pname == GL_ALPHA_SCALE)
    q.values[0] = env.alpha_scale;
  else
    return record_error(c, GL_INVALID_ENUM), std::nullopt;
  return q;
}

namespace {

std::optional<size_t> texgen_coordinate(GLenum coord) {
  if (coord < GL_S || coord > GL_Q) return std::nullopt;
  return static_cast<size_t>(coord - GL_S);
}

bool is_texgen_mode(GLenum mode, size_t coordinate) {
  switch (mode) {
    case GL_OBJECT_LINEAR:
    case GL_EYE_LINEAR:
      return true;
    case GL_SPHERE_MAP:
      return coordinate <= 1;  // s and t only (§2.11.4)
    case GL_NORMAL_MAP:
    case GL_REFLECTION_MAP:
      return coordinate <= 2;
    default:
      return false;
  }
}

Vec4 plane_of(const ParameterValues& v) {
  return {to_float(v[0]), to_float(v[1]), to_float(v[2]), to_float(v[3])};
}

}  // namespace

void tex_gen(Context& c, GLenum coord, GLenum pname, const ParameterValues& v) {
  if (reject_inside_begin_end(c)) return;
  const std::optional<size_t> k = texgen_coordinate(coord);
  if (!k) return record_error(c, GL_INVALID_ENUM);
  TexGenState& gen = active_unit_state(c).texgen[*k];
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
      const GLenum mode = parameter_enum(v[0]);
      return set_enum(c, gen.mode, mode, is_texgen_mode(mode, *k));
    }
    case GL_OBJECT_PLANE:
      gen.object_plane = plane_of(v);
      return;
    case GL_EYE_PLANE:
      // p_eye = M p_object, so (p1 p2 p3 p4) M⁻¹ keeps the plane's value
      // at a point whatever the modelview later becomes (§2.11.4).
      gen.eye_plane = transpose(inverse(c.modelview.top())) * plane_of(v);
      return;
    default:
      record_error(c, GL_INVALID_ENUM);
  }
}

std::optional<ParameterQuery> get_tex_gen(Context& c, GLenum coord, GLenum pname) {
  if (reject_inside_begin_end(c)) return std::nullopt;
  const std::optional<size_t> k = texgen_coordinate(coord);
  if (!k) return record_error(c, GL_INVALID_ENUM), std::nullopt;
  const TexGenState& gen = active_unit_state(c).texgen[*k];
  ParameterQuery q;
  auto plane = [&](Vec4 p) { q = {{p.x, p.y, p.z, p.w}, 4, false}; };
  switch (pname) {
    case GL_TEXTURE_GEN_MODE:
      q.values[0] = gen.mode;
      break;
    case GL_OBJECT_PLANE:
      plane(gen.object_plane);
      break;
    case GL_EYE_PLANE:
      plane(gen.eye_plane);
      break;
    default:
      return record_error(c, GL_INVALID_ENUM), std::nullopt;
  }
  return q;
}

}  // namespace candela::gl
