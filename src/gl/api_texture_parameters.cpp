// The entry points of glTexParameter, glTexEnv, glTexGen and their queries
// (OpenGL 1.5 spec §3.8.4, §3.8.13, §2.11.4, §6.1.3): every form reads its
// values at the call (a display list holds copies) and hands them to
// texture_parameters.cpp. The scalar forms pass (value, 0, 0, 0), so a
// vector-only pname given one value is accepted, as Mesa accepts it. The
// integer forms normalise colours (table 2.9); the integer queries map
// colours as glGetIntegerv does (Mesa's FLOAT_TO_INT) and round the rest.
#include <cmath>
#include <cstdint>

#include "gl/component_conversion.hpp"
#include "gl/dispatch.hpp"
#include "gl/texture_parameters.hpp"

namespace candela::gl {
namespace {

using Setter = void (*)(Context&, GLenum, GLenum, const ParameterValues&);
using Getter = std::optional<ParameterQuery> (*)(Context&, GLenum, GLenum);

bool is_color(GLenum pname) {
  return pname == GL_TEXTURE_BORDER_COLOR || pname == GL_TEXTURE_ENV_COLOR;
}

void submit_values(Setter set, GLenum target, GLenum pname, ParameterValues values) {
  submit([=](Context& c) { set(c, target, pname, values); });
}

template <class T>
void submit_vector(Setter set, GLenum target, GLenum pname, const T* params) {
  if (!params) return;
  ParameterValues values{};
  const int count = parameter_count(pname);
  for (int i = 0; i < count; ++i) {
    const T v = params[i];
    if constexpr (std::is_same_v<T, GLint>)
      values[static_cast<size_t>(i)] = is_color(pname) ? normalized_to_float(v) : double(v);
    else
      values[static_cast<size_t>(i)] = static_cast<double>(v);
  }
  submit_values(set, target, pname, values);
}

GLint query_to_int(double v, bool normalized) {
  if (normalized) {
    const double scaled = v * 2147483647.0;
    if (!(scaled > -2147483649.0 && scaled < 2147483648.0)) return INT32_MIN;
    return static_cast<GLint>(scaled);
  }
  if (std::isnan(v)) return 0;
  if (v >= 2147483647.0) return INT32_MAX;
  if (v <= -2147483648.0) return INT32_MIN;
  return static_cast<GLint>(std::lround(v));
}

template <class T>
void get_values(Getter get, GLenum target, GLenum pname, T* params) {
  with_context([=](Context& c) {
    const std::optional<ParameterQuery> q = get(c, target, pname);
    if (!q || !params) return;
    for (int i = 0; i < q->count; ++i) {
      const double v = q->values[static_cast<size_t>(i)];
      if constexpr (std::is_same_v<T, GLint>)
        params[i] = query_to_int(v, q->normalized);
      else
        params[i] = static_cast<T>(v);
    }
  });
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

void glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
  submit_values(tex_parameter, target, pname, {param, 0, 0, 0});
}
void glTexParameteri(GLenum target, GLenum pname, GLint param) {
  submit_values(tex_parameter, target, pname, {double(param), 0, 0, 0});
}
void glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  submit_vector(tex_parameter, target, pname, params);
}
void glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
  submit_vector(tex_parameter, target, pname, params);
}
void glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  get_values(get_tex_parameter, target, pname, params);
}
void glGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
  get_values(get_tex_parameter, target, pname, params);
}

void glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
  submit_values(tex_env, target, pname, {param, 0, 0, 0});
}
void glTexEnvi(GLenum target, GLenum pname, GLint param) {
  submit_values(tex_env, target, pname, {double(param), 0, 0, 0});
}
void glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  submit_vector(tex_env, target, pname, params);
}
void glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
  submit_vector(tex_env, target, pname, params);
}
void glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
  get_values(get_tex_env, target, pname, params);
}
void glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
  get_values(get_tex_env, target, pname, params);
}

void glTexGeni(GLenum coord, GLenum pname, GLint param) {
  submit_values(tex_gen, coord, pname, {double(param), 0, 0, 0});
}
void glTexGenf(GLenum coord, GLenum pname, GLfloat param) {
  submit_values(tex_gen, coord, pname, {param, 0, 0, 0});
}
void glTexGend(GLenum coord, GLenum pname, GLdouble param) {
  submit_values(tex_gen, coord, pname, {param, 0, 0, 0});
}
void glTexGeniv(GLenum coord, GLenum pname, const GLint* params) {
  submit_vector(tex_gen, coord, pname, params);
}
void glTexGenfv(GLenum coord, GLenum pname, const GLfloat* params) {
  submit_vector(tex_gen, coord, pname, params);
}
void glTexGendv(GLenum coord, GLenum pname, const GLdouble* params) {
  submit_vector(tex_gen, coord, pname, params);
}
void glGetTexGeniv(GLenum coord, GLenum pname, GLint* params) {
  get_values(get_tex_gen, coord, pname, params);
}
void glGetTexGenfv(GLenum coord, GLenum pname, GLfloat* params) {
  get_values(get_tex_gen, coord, pname, params);
}
void glGetTexGendv(GLenum coord, GLenum pname, GLdouble* params) {
  get_values(get_tex_gen, coord, pname, params);
}

}  // extern "C"
