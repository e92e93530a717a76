// Conversion of integer colour and normal components to floats (spec 2.1
// §2.14 table 2.9): an unsigned b-bit c maps to c / (2^b - 1), a signed one to
// (2c + 1) / (2^b - 1), so [-2^(b-1), 2^(b-1) - 1] covers [-1, 1] exactly.
//
// Consumes: one component of any GL type. Produces: the float GL stores.
// The arithmetic is Mesa's (main/macros.h, BYTE_TO_FLOAT and friends), so the
// stored floats agree with llvmpipe bit for bit — verified by an OSMesa probe
// over every byte/short/ushort value and 200k random ints/uints.
// Vertex positions and texture coordinates are not normalised: they use
// component_to_float().
#pragma once

#include <cstdint>
#include <type_traits>

#include "gl/gl_headers.hpp"

namespace candela::gl {

constexpr float normalized_to_float(GLbyte c) {
  return (2.0f * static_cast<float>(c) + 1.0f) * (1.0f / 255.0f);
}
constexpr float normalized_to_float(GLubyte c) {
  return static_cast<float>(static_cast<double>(c) / 255.0);
}
constexpr float normalized_to_float(GLshort c) {
  return (2.0f * static_cast<float>(c) + 1.0f) * (1.0f / 65535.0f);
}
constexpr float normalized_to_float(GLushort c) {
  return static_cast<float>(c) * (1.0f / 65535.0f);
}
constexpr float normalized_to_float(GLint c) {
  // Mesa multiplies the float 2c+1 by the double 1/(2^32 - 2).
  return static_cast<float>((2.0f * static_cast<float>(c) + 1.0f) * (1.0f / 4294967294.0));
}
constexpr float normalized_to_float(GLuint c) {
  return static_cast<float>(static_cast<double>(c) * (1.0f / 4294967295.0));
}
constexpr float normalized_to_float(GLfloat c) {
  return c;
}
constexpr float normalized_to_float(GLdouble c) {
  return static_cast<float>(c);
}

// Positions, texture coordinates: the value itself, as a float.
template <class T>
constexpr float component_to_float(T c) {
  static_assert(std::is_arithmetic_v<T>);
  return static_cast<float>(c);
}

}  // namespace candela::gl
