// Packing framebuffer pixels into client memory (spec 1.5 §4.3.2, with the
// formats and types of tables 3.5 and 3.8): the work of glReadPixels, kept
// apart from the entry point so glDrawPixels/glTexImage can share the
// layout rules (§3.6.4 unpacking is the mirror image).
#pragma once

#include <cstddef>

#include "gl/context.hpp"

namespace candela::gl {

struct ReadRequest {
  GLint x = 0, y = 0;
  GLsizei width = 0, height = 0;
  GLenum format = GL_RGBA, type = GL_UNSIGNED_BYTE;
};

// GL_NO_ERROR or the error glReadPixels records for this request.
GLenum validate_read(const Context& context, const ReadRequest& request);

// Writes the pixels of the request that lie inside the framebuffer;
// destination pixels of window positions outside it are left untouched.
// The request must have passed validate_read.
void pack_pixels(const pipeline::Framebuffer& framebuffer, const ReadRequest& request,
                 const PixelStoreModes& modes, void* pixels);

// Layout of a packed image in client memory (spec §3.6.4 / §4.3.2).
struct PixelLayout {
  size_t bytes_per_element = 1;  // of the type (the whole pixel for packed types)
  int elements_per_pixel = 4;    // components, or 1 for packed types
  size_t row_stride = 0;         // bytes from one row to the next, aligned
  size_t first_pixel = 0;        // bytes from the pointer to pixel (0, 0): the skips
};
PixelLayout pixel_layout(GLenum format, GLenum type, GLsizei width, const PixelStoreModes& modes);

// The byte and bit of pixel `column` of row `row` of a bitmap `width`
// pixels wide in client memory laid out by `modes` (spec §3.6.4, type
// GL_BITMAP: rows of bits, MSB first unless GL_UNPACK_LSB_FIRST, each row
// padded to the alignment): glBitmap and glPolygonStipple.
struct BitAddress {
  size_t byte;
  int bit;  // 0 = least significant
};
BitAddress bitmap_address(const PixelStoreModes& modes, int width, int row, int column);

}  // namespace candela::gl
