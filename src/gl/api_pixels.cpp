// glPixelStore (spec §3.6.1, §4.3.2) and glReadPixels (§4.3.2): reading the
// framebuffer into client memory with the pack modes, every format of
// GL 1.2's table 3.6 that an RGBA framebuffer with depth can give and
// every type of table 3.5 (bitmaps excepted).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "gl/dispatch.hpp"
#include "gl/pixel_transfer.hpp"

namespace candela::gl {
namespace {

// Mesa's glPixelStoref rounds to the nearest integer, then behaves as
// glPixelStorei (so 0.3 turns a boolean mode off).
GLint round_parameter(GLfloat value) {
  if (!(std::fabs(value) < 2.0e9f)) return std::isnan(value) ? 0 : (value > 0 ? INT32_MAX : -1);
  return static_cast<GLint>(std::lround(value));
}

void pixel_store(Context& c, GLenum pname, GLint value) {
  if (reject_inside_begin_end(c)) return;
  PixelStoreState& store = c.client.pixel_store;
  bool pack = true;
  GLenum name = pname;
  switch (pname) {
    case GL_UNPACK_SWAP_BYTES:
    case GL_UNPACK_LSB_FIRST:
    case GL_UNPACK_ROW_LENGTH:
    case GL_UNPACK_SKIP_ROWS:
    case GL_UNPACK_SKIP_PIXELS:
    case GL_UNPACK_ALIGNMENT:
    case GL_UNPACK_IMAGE_HEIGHT:
    case GL_UNPACK_SKIP_IMAGES:
      pack = false;
      break;
    default:
      break;
  }
  PixelStoreModes& modes = pack ? store.pack : store.unpack;
  // The GL 1.1 unpack enums sit 0x10 below their pack twins; GL 1.2's
  // image height and skip images 2 above (0x806D/E against 0x806B/C).
  if (!pack)
    name = pname == GL_UNPACK_IMAGE_HEIGHT  ? GLenum{GL_PACK_IMAGE_HEIGHT}
           : pname == GL_UNPACK_SKIP_IMAGES ? GLenum{GL_PACK_SKIP_IMAGES}
                                            : pname + (GL_PACK_SWAP_BYTES - GL_UNPACK_SWAP_BYTES);
  auto set_count = [&](GLint& field) {
    if (value < 0) return record_error(c, GL_INVALID_VALUE);
    field = value;
  };
  switch (name) {
    case GL_PACK_SWAP_BYTES:
      modes.swap_bytes = value != 0;
      break;
    case GL_PACK_LSB_FIRST:
      modes.lsb_first = value != 0;
      break;
    case GL_PACK_ROW_LENGTH:
      return set_count(modes.row_length);
    case GL_PACK_SKIP_ROWS:
      return set_count(modes.skip_rows);
    case GL_PACK_SKIP_PIXELS:
      return set_count(modes.skip_pixels);
    case GL_PACK_IMAGE_HEIGHT:
      return set_count(modes.image_height);
    case GL_PACK_SKIP_IMAGES:
      return set_count(modes.skip_images);
    case GL_PACK_ALIGNMENT:
      if (value != 1 && value != 2 && value != 4 && value != 8)
        return record_error(c, GL_INVALID_VALUE);
      modes.alignment = value;
      break;
    default:
      record_error(c, GL_INVALID_ENUM);
  }
}

void read_pixels(Context& c, const ReadRequest& request, void* pixels) {
  if (reject_inside_begin_end(c)) return;
  if (GLenum error = validate_read(c, request)) return record_error(c, error);
  if (!pixels || request.width == 0 || request.height == 0) return;
  c.pipeline.finish();
  pack_pixels(c.framebuffer, request, c.client.pixel_store.pack, pixels, c.state.pixel.transfer);
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

void glPixelStorei(GLenum pname, GLint param) {
  with_context([=](Context& c) { pixel_store(c, pname, param); });
}

void glPixelStoref(GLenum pname, GLfloat param) {
  with_context([=](Context& c) { pixel_store(c, pname, round_parameter(param)); });
}

void glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                  GLvoid* pixels) {
  with_context([=](Context& c) { read_pixels(c, {x, y, width, height, format, type}, pixels); });
}

}  // extern "C"
