// glGetBooleanv / glGetIntegerv / glGetFloatv / glGetDoublev over the table
// of gl/get_table.hpp (enables come from gl/capabilities.hpp), with the
// conversions of spec §6.1.2; glGetPointerv and glGetString.
#include <cmath>
#include <cstdint>

#include "gl/capabilities.hpp"
#include "gl/dispatch.hpp"
#include "gl/get_table.hpp"
#include "gl/gl_version.hpp"

namespace candela::gl {
namespace {

// A normalized value (colour, depth) as an integer: Mesa's FLOAT_TO_INT,
// (2^31 − 1)·v truncated; out-of-range values give INT_MIN as on x86.
GLint normalized_to_int(double v) {
  double scaled = v * 2147483647.0;
  if (!(scaled > -2147483649.0 && scaled < 2147483648.0)) return INT32_MIN;
  return static_cast<GLint>(scaled);
}

// A float as an integer: rounded to nearest (half away from zero), saturated.
GLint float_to_int(double v) {
  if (std::isnan(v)) return 0;
  if (v >= 2147483647.0) return INT32_MAX;
  if (v <= -2147483648.0) return INT32_MIN;
  return static_cast<GLint>(std::lround(v));
}

// Looks `pname` up and fills `values`; records the error and returns 0
// when it cannot.
int query(Context& c, GLenum pname, double* values, GetKind& kind) {
  if (reject_inside_begin_end(c)) return 0;
  if (const GetEntry* entry = find_get_entry(pname)) {
    entry->get(c, values);
    kind = entry->kind;
    return entry->count;
  }
  if (const Capability* capability = find_capability(pname)) {
    values[0] = is_enabled(c, *capability);
    kind = GetKind::kBoolean;
    return 1;
  }
  record_error(c, GL_INVALID_ENUM);
  return 0;
}

template <class T, class Convert>
void get(GLenum pname, T* params, Convert convert) {
  with_context([&](Context& c) {
    double values[kMaxGetValues];
    GetKind kind = GetKind::kInteger;
    int count = query(c, pname, values, kind);
    if (!params) return;
    for (int i = 0; i < count; ++i) params[i] = convert(values[i], kind);
  });
}

const GLubyte* as_gl_string(const char* s) {
  return reinterpret_cast<const GLubyte*>(s);
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

void glGetBooleanv(GLenum pname, GLboolean* params) {
  get(pname, params, [](double v, GetKind) -> GLboolean { return v != 0.0 ? GL_TRUE : GL_FALSE; });
}

void glGetIntegerv(GLenum pname, GLint* params) {
  get(pname, params, [](double v, GetKind kind) -> GLint {
    switch (kind) {
      case GetKind::kNormalized:
        return normalized_to_int(v);
      case GetKind::kFloat:
        return float_to_int(v);
      case GetKind::kUnsigned:
        return v >= 2147483647.0 ? INT32_MAX : static_cast<GLint>(v);
      default:
        return static_cast<GLint>(static_cast<int64_t>(v));  // enums above INT_MAX stay bits
    }
  });
}

void glGetFloatv(GLenum pname, GLfloat* params) {
  get(pname, params, [](double v, GetKind) { return static_cast<GLfloat>(v); });
}

void glGetDoublev(GLenum pname, GLdouble* params) {
  get(pname, params, [](double v, GetKind) { return v; });
}

void glGetPointerv(GLenum pname, GLvoid** params) {
  with_context([=](Context& c) {
    const VertexArrayState& a = c.client.arrays;
    const void* pointer = nullptr;
    switch (pname) {
      case GL_VERTEX_ARRAY_POINTER:
        pointer = a.vertex.pointer;
        break;
      case GL_NORMAL_ARRAY_POINTER:
        pointer = a.normal.pointer;
        break;
      case GL_COLOR_ARRAY_POINTER:
        pointer = a.color.pointer;
        break;
      case GL_TEXTURE_COORD_ARRAY_POINTER:
        pointer = a.texcoord[a.client_active_texture - GL_TEXTURE0].pointer;
        break;
      case GL_EDGE_FLAG_ARRAY_POINTER:
        pointer = a.edge_flag.pointer;
        break;
      case GL_SECONDARY_COLOR_ARRAY_POINTER:
        pointer = a.secondary_color.pointer;
        break;
      case GL_FOG_COORD_ARRAY_POINTER:
        pointer = a.fog_coord.pointer;
        break;
      case GL_INDEX_ARRAY_POINTER:
        pointer = a.index.pointer;
        break;
      case GL_FEEDBACK_BUFFER_POINTER:
        pointer = c.render_mode.feedback.buffer;
        break;
      case GL_SELECTION_BUFFER_POINTER:
        pointer = c.render_mode.selection.buffer;
        break;
      default:
        return record_error(c, GL_INVALID_ENUM);
    }
    if (params) *params = const_cast<void*>(pointer);
  });
}

const GLubyte* glGetString(GLenum name) {
  const GLubyte* result = nullptr;
  with_context([&](Context& c) {
    if (reject_inside_begin_end(c)) return;
    switch (name) {
      case GL_VENDOR:
        result = as_gl_string("Candela");
        break;
      case GL_RENDERER:
        result = as_gl_string("Candela software rasterizer");
        break;
      case GL_VERSION:
        result = as_gl_string(advertised_version_string());
        break;
      case GL_EXTENSIONS:
        // Only what is complete (gl/gl_version.cpp, docs/extensions.md).
        result = as_gl_string(advertised_extensions_string());
        break;
      default:
        record_error(c, GL_INVALID_ENUM);
    }
  });
  return result;
}

}  // extern "C"
