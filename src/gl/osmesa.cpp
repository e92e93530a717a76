// The OSMesa API (GL/osmesa.h): contexts that render straight into the
// caller's memory. Validation and defaults follow Mesa 22's Gallium OSMesa
// (probed: depth bits round down to 16 or 24, stencil to 8 with a 24-bit
// depth buffer, accum to 16; the first MakeCurrent of a context sets the
// viewport and scissor box to the buffer), except that Candela refuses what
// it cannot give: colour-index contexts, core profiles, versions above 1.5,
// and buffers larger than OSMESA_MAX_WIDTH × OSMESA_MAX_HEIGHT.
#include <algorithm>
#include <cstring>
#include <optional>

#include "gl/dispatch.hpp"
#include "gl/entry_points.hpp"
#include "gl/gl_version.hpp"
#include "gl/limits.hpp"

// The handle OSMesa hands out is the context itself.
struct osmesa_context : candela::gl::Context {
  using Context::Context;
};

namespace candela::gl {
namespace {

std::optional<int> mesa_depth_bits(int requested_depth, int requested_stencil) {
  if (requested_depth < 0 || requested_stencil < 0) return std::nullopt;
  if (requested_stencil > 0) return requested_depth > 0 ? 24 : 0;  // Z24_S8
  if (requested_depth >= 24) return 24;
  if (requested_depth >= 16) return 16;
  return 0;
}

bool is_rgb_format(GLenum format) {
  switch (format) {
    case OSMESA_RGBA:
    case OSMESA_BGRA:
    case OSMESA_ARGB:
    case OSMESA_RGB:
    case OSMESA_BGR:
    case OSMESA_RGB_565:
      return true;
    default:
      return false;
  }
}

// OSMESA_SAMPLES_CANDELA: the smallest supported count that is at least the
// one asked for, as glRenderbufferStorageMultisample rounds.
std::optional<int> supported_samples(int samples) {
  if (samples == 0 || samples == 1) return 0;
  if (samples >= 2 && samples <= pipeline::kMaxSamples) return samples <= 4 ? 4 : 8;
  return std::nullopt;
}

// What OSMesaCreateContextAttribs adds to OSMesaCreateContextExt's four.
struct CandelaAttributes {
  int samples = 0;
  bool srgb = false, dither = false;
};

OSMesaContext create_context(GLenum format, int depth_bits, int stencil_bits, int accum_bits,
                             CandelaAttributes extra = {}) {
  const int samples = extra.samples;
  if (!is_rgb_format(format) || accum_bits < 0) return nullptr;
  const std::optional<int> sample_count = supported_samples(samples);
  if (!sample_count) return nullptr;
  std::optional<int> depth = mesa_depth_bits(depth_bits, stencil_bits);
  if (!depth) return nullptr;
  ContextConfig config;
  config.format = format;
  config.depth_bits = *depth;
  config.stencil_bits = stencil_bits > 0 ? 8 : 0;
  config.accum_bits = accum_bits > 0 ? 16 : 0;
  config.samples = *sample_count;
  config.srgb = extra.srgb;
  config.dither = extra.dither;
  return new osmesa_context(config);
}

// The pipeline layout of (OSMesa format, GL type), or nothing if
// unsupported: exactly the pairs Mesa 22.3's Gallium OSMesa accepts
// (osmesa_choose_format, and an OSMesa probe of the 7 formats × 16 types),
// except OSMESA_BGR with GL_UNSIGNED_BYTE, which Mesa refuses only for want
// of a Gallium format and Candela keeps (osmesa.h documents it). As in
// Mesa, 16-bit and float buffers store R, G, B, A in that order whatever
// the format (BGRA and ARGB with GL_UNSIGNED_SHORT or GL_FLOAT are RGBA).
std::optional<pipeline::ColorFormat> color_format(GLenum format, GLenum type) {
  using pipeline::ColorFormat;
  const bool four_channels =
      format == OSMESA_RGBA || format == OSMESA_BGRA || format == OSMESA_ARGB;
  if (type == GL_UNSIGNED_BYTE) {
    switch (format) {
      case OSMESA_RGBA:
        return ColorFormat::kRgba8;
      case OSMESA_BGRA:
        return ColorFormat::kBgra8;
      case OSMESA_ARGB:
        return ColorFormat::kArgb8;
      case OSMESA_RGB:
        return ColorFormat::kRgb8;
      case OSMESA_BGR:
        return ColorFormat::kBgr8;
      default:
        return std::nullopt;
    }
  }
  if (type == GL_UNSIGNED_SHORT_5_6_5 && format == OSMESA_RGB_565) return ColorFormat::kRgb565;
  if (type == GL_UNSIGNED_SHORT) {
    if (four_channels) return ColorFormat::kRgba16;
    if (format == OSMESA_RGB) return ColorFormat::kRgb16;
  }
  if (type == GL_FLOAT) {
    if (four_channels) return ColorFormat::kRgbaFloat;
    if (format == OSMESA_RGB) return ColorFormat::kRgbFloat;
  }
  return std::nullopt;
}

// The type OSMESA_TYPE reports: the one the buffer was bound with.
GLenum gl_type_of(pipeline::ColorFormat format) {
  switch (format) {
    case pipeline::ColorFormat::kRgb565:
      return GL_UNSIGNED_SHORT_5_6_5;
    case pipeline::ColorFormat::kRgbaFloat:
    case pipeline::ColorFormat::kRgbFloat:
      return GL_FLOAT;
    case pipeline::ColorFormat::kRgba16:
    case pipeline::ColorFormat::kRgb16:
      return GL_UNSIGNED_SHORT;
    default:
      return GL_UNSIGNED_BYTE;
  }
}

void bind_buffer(Context& context, void* buffer, pipeline::ColorFormat format, int width,
                 int height) {
  context.pipeline.finish();
  pipeline::Framebuffer& fb = context.framebuffer;
  fb.color.pixels = buffer;
  fb.color.width = width;
  fb.color.height = height;
  fb.color.format = format;
  fb.color.srgb = context.config.srgb;
  fb.color.dither = context.config.dither;
  pipeline::DepthTarget& depth = fb.depth;
  if (depth.bits > 0 && (depth.width != width || depth.height != height)) {
    depth.width = width;
    depth.height = height;
    uint32_t far_value = depth.bits >= 32 ? 0xFFFFFFFFu : (1u << depth.bits) - 1u;
    depth.values.assign(static_cast<size_t>(width) * static_cast<size_t>(height), far_value);
  }
  pipeline::StencilTarget& stencil = fb.stencil;
  if (stencil.bits > 0 && (stencil.width != width || stencil.height != height)) {
    stencil.width = width;
    stencil.height = height;
    stencil.values.assign(static_cast<size_t>(width) * static_cast<size_t>(height), 0);
  }
  // Multisampled: the samples start as the buffer's contents, and sample 0
  // shares the depth and stencil buffers above.
  if (context.config.samples > 1) {
    context.sample_buffers.resize(fb, context.config.samples);
    fb.samples = &context.sample_buffers;
  }
  if (!context.made_current_before) {
    // Mesa: the first binding sizes the viewport (clamped to its maximum)
    // and the scissor box to the buffer (spec §2.11.1 "when a GL context is
    // first attached to a window").
    context.made_current_before = true;
    context.state.viewport.width = std::min(width, kMaxViewportSize);
    context.state.viewport.height = std::min(height, kMaxViewportSize);
    context.state.scissor.width = width;
    context.state.scissor.height = height;
  }
}

}  // namespace
}  // namespace candela::gl

using candela::gl::Context;

extern "C" {

OSMesaContext OSMesaCreateContext(GLenum format, OSMesaContext) {
  // Mesa's Gallium OSMesa: 24 depth bits, 8 stencil bits, no accum.
  return candela::gl::create_context(format, 24, 8, 0);
}

OSMesaContext OSMesaCreateContextExt(GLenum format, GLint depth_bits, GLint stencil_bits,
                                     GLint accum_bits, OSMesaContext) {
  return candela::gl::create_context(format, depth_bits, stencil_bits, accum_bits);
}

OSMesaContext OSMesaCreateContextAttribs(const int* attrib_list, OSMesaContext) {
  GLenum format = OSMESA_RGBA;
  int depth_bits = 0, stencil_bits = 0, accum_bits = 0, major = 1, minor = 0;
  candela::gl::CandelaAttributes extra;
  for (const int* a = attrib_list; a && a[0] != 0; a += 2) {
    int value = a[1];
    switch (a[0]) {
      case OSMESA_FORMAT:
        format = static_cast<GLenum>(value);
        break;
      case OSMESA_DEPTH_BITS:
        depth_bits = value;
        break;
      case OSMESA_STENCIL_BITS:
        stencil_bits = value;
        break;
      case OSMESA_ACCUM_BITS:
        accum_bits = value;
        break;
      case OSMESA_SAMPLES_CANDELA:
        extra.samples = value;
        break;
      case OSMESA_SRGB_CANDELA:
        extra.srgb = value != 0;
        break;
      case OSMESA_DITHER_CANDELA:
        extra.dither = value != 0;
        break;
      case OSMESA_PROFILE:
        if (value != OSMESA_COMPAT_PROFILE) return nullptr;  // no core profile in GL 1.x
        break;
      case OSMESA_CONTEXT_MAJOR_VERSION:
        major = value;
        break;
      case OSMESA_CONTEXT_MINOR_VERSION:
        minor = value;
        break;
      default:
        return nullptr;  // Mesa: "Bad attribute in OSMesaCreateContextAttribs()"
    }
  }
  // A context of a version above the one advertised is refused, as Mesa
  // refuses a version it cannot give (gl/gl_version.hpp).
  if (major != candela::gl::kAdvertisedMajorVersion || minor < 0 ||
      minor > candela::gl::kAdvertisedMinorVersion)
    return nullptr;
  return candela::gl::create_context(format, depth_bits, stencil_bits, accum_bits, extra);
}

void OSMesaDestroyContext(OSMesaContext ctx) {
  if (!ctx) return;
  if (candela::gl::current_context() == ctx) candela::gl::set_current_context(nullptr);
  ctx->pipeline.finish();
  delete ctx;
}

GLboolean OSMesaMakeCurrent(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width,
                            GLsizei height) {
  using namespace candela::gl;
  if (!ctx && !buffer) {  // Mesa: releases the current context
    if (Context* current = current_context()) current->pipeline.finish();
    set_current_context(nullptr);
    return GL_TRUE;
  }
  if (!ctx || !buffer || width < 1 || height < 1 || width > kMaxBufferSize ||
      height > kMaxBufferSize)
    return GL_FALSE;
  std::optional<candela::pipeline::ColorFormat> format = color_format(ctx->config.format, type);
  if (!format) return GL_FALSE;
  Context* previous = current_context();
  if (previous && previous != ctx) previous->pipeline.finish();
  bind_buffer(*ctx, buffer, *format, width, height);
  set_current_context(ctx);
  return GL_TRUE;
}

OSMesaContext OSMesaGetCurrentContext(void) {
  return static_cast<OSMesaContext>(candela::gl::current_context());
}

void OSMesaPixelStore(GLint pname, GLint value) {
  Context* context = candela::gl::current_context();
  if (!context) return;
  candela::pipeline::ColorTarget& color = context->framebuffer.color;
  switch (pname) {
    case OSMESA_ROW_LENGTH:
      if (value < 0) return;  // Mesa ignores it without a GL error
      context->pipeline.finish();
      color.row_length = value;
      break;
    case OSMESA_Y_UP:
      context->pipeline.finish();
      color.y_up = value != 0;
      break;
    default:
      break;  // Mesa: "Invalid pname", no GL error
  }
}

void OSMesaGetIntegerv(GLint pname, GLint* value) {
  using namespace candela::gl;
  const Context* context = current_context();
  const candela::pipeline::ColorTarget* color = context ? &context->framebuffer.color : nullptr;
  switch (pname) {
    case OSMESA_WIDTH:
      *value = color ? color->width : 0;
      break;
    case OSMESA_HEIGHT:
      *value = color ? color->height : 0;
      break;
    case OSMESA_FORMAT:
      *value = context ? static_cast<GLint>(context->config.format) : 0;
      break;
    case OSMESA_TYPE:
      *value = color && color->pixels ? static_cast<GLint>(gl_type_of(color->format)) : 0;
      break;
    case OSMESA_ROW_LENGTH:
      *value = color ? color->row_length : 0;
      break;
    case OSMESA_Y_UP:
      *value = color ? color->y_up : 0;
      break;
    case OSMESA_MAX_WIDTH:
    case OSMESA_MAX_HEIGHT:
      *value = kMaxBufferSize;
      break;
    default:
      break;  // Mesa: "Invalid pname", *value untouched
  }
}

GLboolean OSMesaGetDepthBuffer(OSMesaContext c, GLint* width, GLint* height, GLint* bytes_per_value,
                               void** buffer) {
  if (!c || c->framebuffer.depth.bits == 0 || c->framebuffer.depth.values.empty()) {
    *width = *height = *bytes_per_value = 0;
    *buffer = nullptr;
    return GL_FALSE;
  }
  c->pipeline.finish();
  candela::pipeline::DepthTarget& depth = c->framebuffer.depth;
  *width = depth.width;
  *height = depth.height;
  *bytes_per_value = 4;  // Candela keeps every depth as a uint32_t of `bits` bits, row 0 bottom
  *buffer = depth.values.data();
  return GL_TRUE;
}

GLboolean OSMesaGetColorBuffer(OSMesaContext c, GLint* width, GLint* height, GLint* format,
                               void** buffer) {
  if (!c || !c->framebuffer.color.pixels) {
    *width = *height = *format = 0;
    *buffer = nullptr;
    return GL_FALSE;
  }
  c->pipeline.finish();
  *width = c->framebuffer.color.width;
  *height = c->framebuffer.color.height;
  *format = static_cast<GLint>(c->config.format);
  *buffer = c->framebuffer.color.pixels;
  return GL_TRUE;
}

OSMESAproc OSMesaGetProcAddress(const char* func_name) {
  return func_name ? candela::gl::find_entry_point(func_name) : nullptr;
}

// Colour clamping of float buffers: fragments are clamped to [0, 1] as in
// GL 1.5 (Candela has no unclamped colour path yet), so this is accepted
// and has no effect.
void OSMesaColorClamp(GLboolean) {}

// Mesa's Gallium post-processing filters; Candela has none.
void OSMesaPostprocess(OSMesaContext, const char*, unsigned) {}

}  // extern "C"
