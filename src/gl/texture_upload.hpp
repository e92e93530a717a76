// The texel sources of glTexImage / glTexSubImage / glCopyTexImage (OpenGL
// 1.5 spec §3.8.1–3.8.2): client memory unpacked with the unpack modes
// (§3.6.4, gl/pixel_unpack.cpp) or the framebuffer read as glCopyPixels
// reads it, both as 8-bit RGBA before the internal format picks its
// components (texture_formats.hpp).
//
// Consumes: client pixels with PixelStoreModes, or the framebuffer.
// Produces: TexelRectangle (RGBA8, row 0 the first row, the bottom), and
// the validation glTexImage* shares with its proxies.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "gl/context.hpp"
#include "gl/pixel_transfer.hpp"

namespace candela::gl {

// More texels than this in one image record GL_OUT_OF_MEMORY instead of
// allocating (2^26: an 8192 × 8192 level takes 256 MiB).
inline constexpr int64_t kMaxTextureTexels = int64_t{1} << 26;
// Levels 0 … kMaxTextureLevels − 1 (log2 GL_MAX_TEXTURE_SIZE + 1, Mesa's
// MAX_TEXTURE_LEVELS).
inline constexpr int kMaxTextureLevels = 15;

struct TexelRectangle {
  int width = 0, height = 0;
  std::vector<uint32_t> rgba;  // width × height, R | G << 8 | B << 16 | A << 24
};

// What a texture image command found when it was issued: an error to
// record when it runs (display lists run it later, §5.4), or the texels.
struct TexelUpload {
  GLenum error = GL_NO_ERROR;
  bool null_data = false;  // glTexImage with NULL: the level's texels are zero
  TexelRectangle texels;
  // Compiled into a display list: the image before the pixel transfer,
  // which runs with the state of each execution (transfer_texels), and
  // no `texels`.
  std::shared_ptr<const UnpackedImage> untransferred;
};

// The format / type checks of glTexImage and glTexSubImage (GL_INVALID_ENUM
// for an unknown one, GL_INVALID_OPERATION for a packed type of the wrong
// format or a depth or stencil format for a colour texture). GL_COLOR_INDEX
// images are accepted: the I_TO_* maps make them RGBA (§3.8.1).
GLenum validate_texel_format(GLenum format, GLenum type);

// Unpacks width × height pixels (already validated) band by band, so the
// float image the unpacking makes stays small; GL_OUT_OF_MEMORY when too
// large or the allocation fails. NULL pixels: null_data, no texels.
// `transfer`: the pixel transfer the texels go through (§3.8.1, as
// glDrawPixels' groups; the identity keeps the byte fast paths), or
// nullptr to defer it: then `untransferred` holds the image. `storage`: a
// vector to unpack into (its allocation is reused when it already holds
// width × height texels).
TexelUpload unpack_texels(int width, int height, GLenum format, GLenum type,
                          const PixelStoreModes& modes, const void* pixels,
                          const PixelTransferState* transfer, std::vector<uint32_t> storage = {});

// A deferred image (TexelUpload::untransferred) through `transfer`.
TexelRectangle transfer_texels(const UnpackedImage& image, const PixelTransferState& transfer);

// The framebuffer rectangle at window (x, y) through the pixel transfer
// (§3.8.2: as glCopyPixels reads it) and the final conversion's clamp;
// pixels outside the framebuffer read as 0 (the spec leaves them
// undefined). The caller has finished the pipeline.
TexelRectangle read_framebuffer_texels(const pipeline::Framebuffer& framebuffer, int x, int y,
                                       int width, int height, const PixelTransferState& transfer);

}  // namespace candela::gl
