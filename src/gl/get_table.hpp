// The state glGetBooleanv/Integerv/Floatv/Doublev return (spec 1.5 §6.1,
// tables 6.5–6.36): one table of enum → value kind, count and getter. The
// kind decides the §6.1.2 conversions between the four query types.
#pragma once

#include <span>

#include "gl/context.hpp"

namespace candela::gl {

enum class GetKind : uint8_t {
  kBoolean,     // GL_TRUE / GL_FALSE
  kInteger,     // integers and enums: exact in every query type
  kFloat,       // glGetIntegerv rounds to the nearest integer
  kNormalized,  // colours, normals, depths: glGetIntegerv maps [-1, 1] to the int range
  kUnsigned,    // GLuint masks: glGetIntegerv saturates at INT_MAX, as Mesa's UINT_TO_INT
};

inline constexpr int kMaxGetValues = 16;

struct GetEntry {
  GLenum name;
  GetKind kind;
  int count;
  void (*get)(const Context&, double* values);  // writes `count` values
};

std::span<const GetEntry> get_table();
const GetEntry* find_get_entry(GLenum name);

}  // namespace candela::gl
