// glTexParameter, glTexEnv and glTexGen with their queries (OpenGL 1.5 spec
// §3.8.4, §3.8.13, §2.11.4; state tables 6.19–6.22), as functions over the
// context: the entry points (api_texture_parameters.cpp) read the caller's
// values at the call, so display lists hold copies.
//
// Consumes: pname and up to four values (integer forms already converted:
// colours normalised, the rest as given).
// Produces: the bound object's parameters, the active unit's environment
// and coordinate generation; errors as Mesa records them (an unknown
// target, pname or enum value GL_INVALID_ENUM; a negative level, a scale
// other than 1, 2, 4 GL_INVALID_VALUE; inside glBegin GL_INVALID_OPERATION).
#pragma once

#include <array>
#include <optional>

#include "gl/context.hpp"

namespace candela::gl {

using ParameterValues = std::array<double, 4>;

// How many values the vector forms read for `pname` (4 for colours and
// planes, else 1).
int parameter_count(GLenum pname);

void tex_parameter(Context& context, GLenum target, GLenum pname, const ParameterValues& values);
void tex_env(Context& context, GLenum target, GLenum pname, const ParameterValues& values);
void tex_gen(Context& context, GLenum coord, GLenum pname, const ParameterValues& values);

// The queries: the values and whether they are colours (glGet*iv maps
// those to the integer range, §6.1.2), or nothing after recording an error.
struct ParameterQuery {
  ParameterValues values{};
  int count = 1;
  bool normalized = false;
};
std::optional<ParameterQuery> get_tex_parameter(Context& context, GLenum target, GLenum pname);
std::optional<ParameterQuery> get_tex_env(Context& context, GLenum target, GLenum pname);
std::optional<ParameterQuery> get_tex_gen(Context& context, GLenum coord, GLenum pname);

// A float parameter as an enum or integer, without undefined behaviour for
// NaN or huge values (those become an invalid value: 0 or INT_MIN).
GLenum parameter_enum(double value);
int parameter_int(double value);

}  // namespace candela::gl
