// glGetBooleanv / glGetIntegerv / glGetFloatv / glGetDoublev over the table
// of gl/get_table.hpp (enables come from gl/capabilities.hpp), with the
// conversions of spec §6.1.2; glGetPointerv and glGetString.
#include <cmath>
#include <cstdint>

#include "gl/capabilities.hpp"
#include "gl/dispatch.hpp"
#include "gl/get_table.hpp"

#ifndef CANDELA_VERSION_STRING
#define CANDELA_VERSION_STRING "0"
#endif

namespace candela::gl {
namespace {

// GL_EXTENSIONS (see glGetString below).
constexpr const char* kExtensions =
    "GL_ARB_multisample GL_ARB_multitexture GL_ARB_texture_border_clamp GL_ARB_texture_env_add "
    "GL_ARB_texture_env_combine GL_ARB_texture_env_crossbar GL_ARB_texture_env_dot3 "
    "GL_ARB_texture_mirrored_repeat GL_EXT_framebuffer_sRGB GL_EXT_stencil_wrap "
    "GL_EXT_texture_env_add "
    "GL_EXT_texture_lod_bias GL_SGIS_generate_mipmap GL_SGIS_texture_edge_clamp "
    "GL_SGIS_texture_lod GL_WIN_phong_shading";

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
      case GL_INDEX_ARRAY_POINTER:
        pointer = a.index.pointer;
        break;
      case GL_FEEDBACK_BUFFER_POINTER:
      case GL_SELECTION_BUFFER_POINTER:
        break;  // no feedback or selection buffers yet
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
        result = as_gl_string("1.5 Candela " CANDELA_VERSION_STRING);
        break;
      case GL_EXTENSIONS:
        // Only what is implemented (docs/extensions.md): Candela's own, and
        // the extensions behind the GL 1.3–1.4 texturing it has, which old
        // programs test for before they use it (all entry points included:
        // the ARB names of multitexture are exported).
        result = as_gl_string(kExtensions);
        break;
      default:
        record_error(c, GL_INVALID_ENUM);
    }
  });
  return result;
}

}  // extern "C"
