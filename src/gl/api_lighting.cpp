// Lighting state (spec 2.1 §2.14.1–§2.14.3, §6.1.3): glLight*, glLightModel*,
// glMaterial*, glColorMaterial and their queries glGetLight*, glGetMaterial*.
// The state lives in LightingState (gl/server_state.hpp) as shade::Light /
// shade::LightModel / shade::Material; the lighting equation itself is
// shade/lighting.hpp, run by the vertex stage.
//
// Where the spec leaves room, Mesa's behaviour is matched (main/light.c,
// vbo Materialfv): the scalar forms (glLightf, glLightModelf, glMaterialf)
// pass (param, 0, 0, 0) to the vector form, so a vector pname is accepted;
// glMaterial of a term that glColorMaterial tracks is ignored while
// GL_COLOR_MATERIAL is enabled. Range checks are Mesa's "x < low || x > high",
// so NaN is accepted and stored (the lighting equation maps the NaN colours
// it produces to 0).
#include <array>
#include <cmath>
#include <cstdint>

#include "gl/begin_end.hpp"
#include "gl/dispatch.hpp"
#include "gl/lighting_state.hpp"

namespace candela::gl {
namespace {

using Params = std::array<float, 4>;

constexpr float kMaxSpotExponent = 128.0f;  // Mesa's MaxSpotExponent
constexpr float kMaxShininess = 128.0f;     // Mesa's MaxShininess

shade::Light* find_light(Context& c, GLenum light) {
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + shade::kMaxLights) return nullptr;
  return &c.state.lighting.parameters.lights[light - GL_LIGHT0];
}

// Components read by the vector forms; 0 for an unknown pname.
int light_param_count(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_POSITION:
      return 4;
    case GL_SPOT_DIRECTION:
      return 3;
    case GL_SPOT_EXPONENT:
    case GL_SPOT_CUTOFF:
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      return 1;
    default:
      return 0;
  }
}

bool in_range(float v, float low, float high) {
  return !(v < low || v > high);  // Mesa's test: NaN passes
}

// §2.14.2: the position is transformed by the modelview matrix, the spot
// direction by its upper-left 3×3, both at the time of the call.
void light(Context& c, GLenum light_name, GLenum pname, Params p) {
  if (reject_inside_begin_end(c)) return;
  shade::Light* l = find_light(c, light_name);
  if (!l || light_param_count(pname) == 0) return record_error(c, GL_INVALID_ENUM);
  const Vec4 v{p[0], p[1], p[2], p[3]};
  switch (pname) {
    case GL_AMBIENT:
      l->ambient = v;
      return;
    case GL_DIFFUSE:
      l->diffuse = v;
      return;
    case GL_SPECULAR:
      l->specular = v;
      return;
    case GL_POSITION:
      l->position = c.modelview.top() * v;
      return;
    case GL_SPOT_DIRECTION:
      l->spot_direction = upper_left(c.modelview.top()) * Vec3{p[0], p[1], p[2]};
      return;
    case GL_SPOT_EXPONENT:
      if (!in_range(p[0], 0.0f, kMaxSpotExponent)) return record_error(c, GL_INVALID_VALUE);
      l->spot_exponent = p[0];
      return;
    case GL_SPOT_CUTOFF:
      if (!in_range(p[0], 0.0f, 90.0f) && p[0] != shade::kNoSpotCutoff)
        return record_error(c, GL_INVALID_VALUE);
      l->spot_cutoff = p[0];
      return;
    default:  // the three attenuations
      if (p[0] < 0.0f) return record_error(c, GL_INVALID_VALUE);
      (pname == GL_CONSTANT_ATTENUATION ? l->constant_attenuation
       : pname == GL_LINEAR_ATTENUATION ? l->linear_attenuation
                                        : l->quadratic_attenuation) = p[0];
      return;
  }
}

int light_model_param_count(GLenum pname) {
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      return 4;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
    case GL_LIGHT_MODEL_TWO_SIDE:
    case GL_LIGHT_MODEL_COLOR_CONTROL:
      return 1;
    default:
      return 0;
  }
}

void light_model(Context& c, GLenum pname, Params p) {
  if (reject_inside_begin_end(c)) return;
  shade::LightModel& m = c.state.lighting.parameters.model;
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      m.ambient = {p[0], p[1], p[2], p[3]};
      return;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
      m.local_viewer = p[0] != 0.0f;
      return;
    case GL_LIGHT_MODEL_TWO_SIDE:
      m.two_sided = p[0] != 0.0f;
      return;
    case GL_LIGHT_MODEL_COLOR_CONTROL: {
      const auto mode = static_cast<GLenum>(static_cast<int64_t>(p[0]));
      if (mode != GL_SINGLE_COLOR && mode != GL_SEPARATE_SPECULAR_COLOR)
        return record_error(c, GL_INVALID_ENUM);
      m.separate_specular = mode == GL_SEPARATE_SPECULAR_COLOR;
      return;
    }
    default:
      return record_error(c, GL_INVALID_ENUM);
  }
}

bool is_face(GLenum face) {
  return face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK;
}

int material_param_count(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE:
      return 4;
    case GL_COLOR_INDEXES:
      return 3;
    case GL_SHININESS:
      return 1;
    default:
      return 0;
  }
}

// The material terms `parameter` (a glColorMaterial mode or glMaterial pname) names.
struct MaterialTerms {
  bool ambient = false, diffuse = false, specular = false, emission = false;
};
MaterialTerms terms_of(GLenum parameter) {
  return {parameter == GL_AMBIENT || parameter == GL_AMBIENT_AND_DIFFUSE,
          parameter == GL_DIFFUSE || parameter == GL_AMBIENT_AND_DIFFUSE, parameter == GL_SPECULAR,
          parameter == GL_EMISSION};
}

void set_material_terms(shade::Material& m, MaterialTerms terms, Vec4 v) {
  if (terms.ambient) m.ambient = v;
  if (terms.diffuse) m.diffuse = v;
  if (terms.specular) m.specular = v;
  if (terms.emission) m.emission = v;
}

void set_material(Context& c, GLenum face, GLenum pname, Params p);

// glMaterial is legal between glBegin and glEnd (§2.6.3); there it changes
// the material of the vertices that follow (begin_end.hpp records it per
// vertex, as Mesa's vbo module does).
void material(Context& c, GLenum face, GLenum pname, Params p) {
  if (!is_face(face) || material_param_count(pname) == 0) return record_error(c, GL_INVALID_ENUM);
  if (pname == GL_SHININESS && !in_range(p[0], 0.0f, kMaxShininess))
    return record_error(c, GL_INVALID_VALUE);
  const bool inside = c.begin_end.active;
  if (inside) vertex_material_before_change(c);
  set_material(c, face, pname, p);
  if (inside) vertex_material_after_change(c);
}

void set_material(Context& c, GLenum face, GLenum pname, Params p) {
  LightingState& s = c.state.lighting;
  const bool front = face != GL_BACK, back = face != GL_FRONT;
  if (pname == GL_COLOR_INDEXES) {  // colour-index mode only: stored, no RGBA effect
    if (front) s.color_indexes[0] = {p[0], p[1], p[2]};
    if (back) s.color_indexes[1] = {p[0], p[1], p[2]};
    return;
  }
  for (int side = 0; side < 2; ++side) {
    if (!(side == 0 ? front : back)) continue;
    shade::Material& m = side == 0 ? s.parameters.front : s.parameters.back;
    if (pname == GL_SHININESS) {
      m.shininess = p[0];
      continue;
    }
    MaterialTerms terms = terms_of(pname);
    const GLenum tracked_face = s.color_material_face;
    if (s.color_material &&
        (tracked_face == GL_FRONT_AND_BACK || tracked_face == (side == 0 ? GL_FRONT : GL_BACK))) {
      const MaterialTerms tracked = terms_of(s.color_material_parameter);
      terms.ambient &= !tracked.ambient;
      terms.diffuse &= !tracked.diffuse;
      terms.specular &= !tracked.specular;
      terms.emission &= !tracked.emission;
    }
    set_material_terms(m, terms, {p[0], p[1], p[2], p[3]});
  }
}

void color_material(Context& c, GLenum face, GLenum mode) {
  if (reject_inside_begin_end(c)) return;
  if (!is_face(face) || material_param_count(mode) != 4) return record_error(c, GL_INVALID_ENUM);
  latch_color_material(c);
  c.state.lighting.color_material_face = face;
  c.state.lighting.color_material_parameter = mode;
}

// The integer forms: colours map [-1, 1] to the integer range (§2.1.2
// table 2.9), everything else converts directly.
bool is_color_pname(GLenum pname) {
  return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR ||
         pname == GL_EMISSION || pname == GL_AMBIENT_AND_DIFFUSE || pname == GL_LIGHT_MODEL_AMBIENT;
}
float int_to_normalized(GLint v) {
  return static_cast<float>((2.0 * v + 1.0) / 4294967295.0);
}
Params from_ints(GLenum pname, const GLint* v, int count) {
  Params p{};
  for (int i = 0; i < count; ++i)
    p[static_cast<size_t>(i)] =
        is_color_pname(pname) ? int_to_normalized(v[i]) : static_cast<float>(v[i]);
  return p;
}
Params from_floats(const GLfloat* v, int count) {
  Params p{};
  for (int i = 0; i < count; ++i) p[static_cast<size_t>(i)] = v[i];
  return p;
}

// Mesa's FLOAT_TO_INT for colours; a plain conversion (truncation) otherwise.
GLint normalized_to_int(float v) {
  const double scaled = static_cast<double>(v) * 2147483647.0;
  if (!(scaled > -2147483649.0 && scaled < 2147483648.0)) return INT32_MIN;
  return static_cast<GLint>(scaled);
}
GLint float_to_int_truncated(float v) {
  if (!(std::abs(v) < 2147483648.0f)) return std::isnan(v) ? 0 : (v > 0 ? INT32_MAX : INT32_MIN);
  return static_cast<GLint>(v);
}

// The values glGetLight returns; count 0 with an error recorded if invalid.
int get_light(Context& c, GLenum light_name, GLenum pname, float* out) {
  if (reject_inside_begin_end(c)) return 0;
  const shade::Light* l = find_light(c, light_name);
  const int count = light_param_count(pname);
  if (!l || count == 0) {
    record_error(c, GL_INVALID_ENUM);
    return 0;
  }
  auto put = [&](Vec4 v) {
    for (int i = 0; i < 4; ++i) out[i] = v[i];
  };
  switch (pname) {
    case GL_AMBIENT:
      put(l->ambient);
      break;
    case GL_DIFFUSE:
      put(l->diffuse);
      break;
    case GL_SPECULAR:
      put(l->specular);
      break;
    case GL_POSITION:
      put(l->position);
      break;
    case GL_SPOT_DIRECTION:
      put({l->spot_direction.x, l->spot_direction.y, l->spot_direction.z, 0.0f});
      break;
    case GL_SPOT_EXPONENT:
      out[0] = l->spot_exponent;
      break;
    case GL_SPOT_CUTOFF:
      out[0] = l->spot_cutoff;
      break;
    case GL_CONSTANT_ATTENUATION:
      out[0] = l->constant_attenuation;
      break;
    case GL_LINEAR_ATTENUATION:
      out[0] = l->linear_attenuation;
      break;
    default:
      out[0] = l->quadratic_attenuation;
      break;
  }
  return count;
}

// glGetMaterial: FRONT or BACK only. While GL_COLOR_MATERIAL tracks a term
// of the face, the term reads as the current colour (as Mesa's state after
// the colour has been latched).
int get_material(Context& c, GLenum face, GLenum pname, float* out) {
  if (reject_inside_begin_end(c)) return 0;
  const int count = material_param_count(pname);
  if ((face != GL_FRONT && face != GL_BACK) || count == 0 || pname == GL_AMBIENT_AND_DIFFUSE) {
    record_error(c, GL_INVALID_ENUM);
    return 0;
  }
  const LightingState& s = c.state.lighting;
  shade::Material m = face == GL_FRONT ? s.parameters.front : s.parameters.back;
  if (s.color_material &&
      (s.color_material_face == GL_FRONT_AND_BACK || s.color_material_face == face))
    set_material_terms(m, terms_of(s.color_material_parameter), c.state.current.color);
  const Vec3 indexes = s.color_indexes[face == GL_FRONT ? 0 : 1];
  const Vec4 v = pname == GL_AMBIENT    ? m.ambient
                 : pname == GL_DIFFUSE  ? m.diffuse
                 : pname == GL_SPECULAR ? m.specular
                 : pname == GL_EMISSION ? m.emission
                                        : Vec4{indexes.x, indexes.y, indexes.z, 0.0f};
  if (pname == GL_SHININESS) {
    out[0] = m.shininess;
  } else {
    for (int i = 0; i < count; ++i) out[i] = v[i];
  }
  return count;
}

void ints_from_floats(GLenum pname, const float* values, int count, GLint* out) {
  for (int i = 0; i < count; ++i) {
    if (is_color_pname(pname))
      out[i] = normalized_to_int(values[i]);
    else if (pname == GL_SHININESS || pname == GL_COLOR_INDEXES)
      out[i] = static_cast<GLint>(std::lround(values[i]));  // Mesa: IROUND
    else
      out[i] = float_to_int_truncated(values[i]);
  }
}

}  // namespace

void latch_color_material(Context& c) {
  LightingState& s = c.state.lighting;
  if (!s.color_material) return;
  const MaterialTerms terms = terms_of(s.color_material_parameter);
  if (s.color_material_face != GL_BACK)
    set_material_terms(s.parameters.front, terms, c.state.current.color);
  if (s.color_material_face != GL_FRONT)
    set_material_terms(s.parameters.back, terms, c.state.current.color);
}

}  // namespace candela::gl

using namespace candela::gl;  // NOLINT(google-build-using-namespace): the C API bodies

extern "C" {

void glLightf(GLenum light_name, GLenum pname, GLfloat param) {
  submit([=](Context& c) { light(c, light_name, pname, {param, 0, 0, 0}); });
}
void glLighti(GLenum light_name, GLenum pname, GLint param) {
  submit([=](Context& c) { light(c, light_name, pname, {static_cast<float>(param), 0, 0, 0}); });
}
void glLightfv(GLenum light_name, GLenum pname, const GLfloat* params) {
  if (!params) return;
  const Params p = from_floats(params, light_param_count(pname));
  submit([=](Context& c) { light(c, light_name, pname, p); });
}
void glLightiv(GLenum light_name, GLenum pname, const GLint* params) {
  if (!params) return;
  const Params p = from_ints(pname, params, light_param_count(pname));
  submit([=](Context& c) { light(c, light_name, pname, p); });
}

void glLightModelf(GLenum pname, GLfloat param) {
  submit([=](Context& c) { light_model(c, pname, {param, 0, 0, 0}); });
}
void glLightModeli(GLenum pname, GLint param) {
  submit([=](Context& c) { light_model(c, pname, {static_cast<float>(param), 0, 0, 0}); });
}
void glLightModelfv(GLenum pname, const GLfloat* params) {
  if (!params) return;
  const Params p = from_floats(params, light_model_param_count(pname));
  submit([=](Context& c) { light_model(c, pname, p); });
}
void glLightModeliv(GLenum pname, const GLint* params) {
  if (!params) return;
  const Params p = from_ints(pname, params, light_model_param_count(pname));
  submit([=](Context& c) { light_model(c, pname, p); });
}

void glMaterialf(GLenum face, GLenum pname, GLfloat param) {
  submit([=](Context& c) { material(c, face, pname, {param, 0, 0, 0}); });
}
void glMateriali(GLenum face, GLenum pname, GLint param) {
  submit([=](Context& c) { material(c, face, pname, {static_cast<float>(param), 0, 0, 0}); });
}
void glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
  if (!params) return;
  const Params p = from_floats(params, material_param_count(pname));
  submit([=](Context& c) { material(c, face, pname, p); });
}
void glMaterialiv(GLenum face, GLenum pname, const GLint* params) {
  if (!params) return;
  const Params p = from_ints(pname, params, material_param_count(pname));
  submit([=](Context& c) { material(c, face, pname, p); });
}

void glColorMaterial(GLenum face, GLenum mode) {
  submit([=](Context& c) { color_material(c, face, mode); });
}

void glGetLightfv(GLenum light_name, GLenum pname, GLfloat* params) {
  with_context([=](Context& c) {
    float values[4];
    const int n = get_light(c, light_name, pname, values);
    for (int i = 0; params && i < n; ++i) params[i] = values[i];
  });
}
void glGetLightiv(GLenum light_name, GLenum pname, GLint* params) {
  with_context([=](Context& c) {
    float values[4];
    const int n = get_light(c, light_name, pname, values);
    if (params) ints_from_floats(pname, values, n, params);
  });
}
void glGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
  with_context([=](Context& c) {
    float values[4];
    const int n = get_material(c, face, pname, values);
    for (int i = 0; params && i < n; ++i) params[i] = values[i];
  });
}
void glGetMaterialiv(GLenum face, GLenum pname, GLint* params) {
  with_context([=](Context& c) {
    float values[4];
    const int n = get_material(c, face, pname, values);
    if (params) ints_from_floats(pname, values, n, params);
  });
}

}  // extern "C"
