// Packing framebuffer pixels into client memory (spec 1.5 §4.3.2, with the
// formats and types of tables 3.5 and 3.8): the work of glReadPixels, kept
// apart from the entry point so glDrawPixels/glTexImage can share the
// layout rules (§3.6.4 unpacking is the mirror image).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "gl/context.hpp"
#include "gl/pixel_transfer_state.hpp"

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
// The request must have passed validate_read. The pixel transfer
// operations of `transfer` apply (§4.3.2; gl/pixel_transfer_ops.hpp):
// the identity state reads as before, through the exact integer paths.
void pack_pixels(const pipeline::Framebuffer& framebuffer, const ReadRequest& request,
                 const PixelStoreModes& modes, void* pixels,
                 const PixelTransferState& transfer = {});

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

// --- Unpacking (spec §3.6.4, gl/pixel_unpack.cpp): glDrawPixels' image.

// A packed type of table 3.8: its size and field widths, most significant
// field first as the name lists them; nullptr for the other types.
struct PackedTypeFields {
  GLenum type;
  int bytes;
  std::array<int, 4> widths;
  int fields;
  bool reversed;  // the _REV types: the first component in the low bits
};
const PackedTypeFields* packed_type_fields(GLenum type);
int scalar_type_size(GLenum type);     // bytes of GL_UNSIGNED_BYTE … GL_FLOAT; 0 otherwise
int format_components(GLenum format);  // components of a format of table 3.6; 0 otherwise

struct UnpackRequest {
  GLsizei width = 0, height = 0;
  GLenum format = GL_RGBA, type = GL_UNSIGNED_BYTE;
};

// GL_NO_ERROR or the error glDrawPixels records for (format, type) and the
// size, as Mesa orders them: a negative size, then an unknown format or
// type (GL_INVALID_ENUM), then a packed type of the wrong format
// (GL_INVALID_OPERATION). The buffer checks belong to the caller.
GLenum validate_unpack(const UnpackRequest& request);

// An image unpacked from client memory: rows bottom (the first in memory)
// to top, each pixel RGBA (§3.6.4's conversion to floats and to RGBA:
// missing components R, G, B = 0 and A = 1, luminance to R = G = B), or
// for GL_DEPTH_COMPONENT a depth in `depths`, or indices. The values are
// those before the pixel transfer (§3.6.5) and its final clamp:
// apply_transfer does both.
struct UnpackedImage {
  int width = 0, height = 0;
  bool depth = false;
  bool stencil = false;      // GL_STENCIL_INDEX: `indices`, as unsigned integers
  bool color_index = false;  // GL_COLOR_INDEX: `indices`, to become colours
  // Every colour or depth is in [0, 1] already (an unsigned type, or
  // after apply_transfer): the identity transfer has nothing to do.
  bool in_unit_range = false;
  std::vector<Vec4> colors;
  std::vector<float> depths;
  std::vector<uint32_t> indices;
};

// Unpacks a request that passed validate_unpack with the unpack modes.
// Stencil and colour indices are the integers as stored (signed types in
// two's complement, floats truncated toward zero, GL_BITMAP bits 0 or 1),
// for the caller to mask to the buffer's bits.
UnpackedImage unpack_pixels(const UnpackRequest& request, const PixelStoreModes& modes,
                            const void* pixels);

// Whether apply_transfer would change `image` (decided once per image).
bool needs_transfer(const PixelTransferState& transfer, const UnpackedImage& image);

// The pixel transfer operations of §3.6.5 and the final clamp to [0, 1]:
// colours and depths transferred in place, stencil indices shifted, offset
// and mapped, colour indices turned into RGBA through the I_TO_* maps
// (`color_index` then false, `colors` filled). `stencil_bits`: as
// transfer_stencil's `bits` (8 for indices read from the stencil buffer).
void apply_transfer(const PixelTransferState& transfer, UnpackedImage& image,
                    int stencil_bits = 32);

}  // namespace candela::gl
