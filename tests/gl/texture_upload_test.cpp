// texture_upload.cpp: the direct path for GL_UNSIGNED_BYTE images against
// the general unpacking (gl/pixel_unpack.cpp, floats rounded back to
// bytes) over random formats, sizes and unpack modes (fixed seed); and the
// framebuffer read of glCopyTexImage outside the window.
#include "gl/texture_upload.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "gl/pixel_transfer.hpp"

namespace candela::gl {
namespace {

uint32_t reference_texel(Vec4 c) {
  auto byte = [](float v) { return static_cast<uint32_t>(std::lround(v * 255.0f)); };
  return byte(c.x) | byte(c.y) << 8 | byte(c.z) << 16 | byte(c.w) << 24;
}

TEST(TextureUploadTest, BytePathMatchesTheGeneralUnpacking) {
  std::mt19937 random(91);
  const GLenum formats[] = {GL_RGBA, GL_BGRA, GL_RGB, GL_BGR, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                            GL_ALPHA};
  const GLint alignments[] = {1, 2, 4, 8};
  std::vector<unsigned char> client(64 * 64 * 4 + 256);
  for (int round = 0; round < 300; ++round) {
    const GLenum format = formats[random() % 7];
    const int width = 1 + static_cast<int>(random() % 13);
    const int height = 1 + static_cast<int>(random() % 9);
    PixelStoreModes modes;
    modes.alignment = alignments[random() % 4];
    modes.row_length = random() % 2 ? 0 : width + static_cast<int>(random() % 5);
    modes.skip_rows = static_cast<int>(random() % 3);
    modes.skip_pixels = static_cast<int>(random() % 3);
    for (unsigned char& b : client) b = static_cast<unsigned char>(random());
    const TexelUpload fast = unpack_texels(width, height, format, GL_UNSIGNED_BYTE, modes,
                                           client.data(), &kIdentityPixelTransfer);
    const UnpackedImage reference =
        unpack_pixels({width, height, format, GL_UNSIGNED_BYTE}, modes, client.data());
    ASSERT_EQ(fast.texels.rgba.size(), reference.colors.size());
    for (size_t i = 0; i < reference.colors.size(); ++i)
      ASSERT_EQ(fast.texels.rgba[i], reference_texel(reference.colors[i]))
          << "format 0x" << std::hex << format << std::dec << " texel " << i;
  }
}

TEST(TextureUploadTest, NullPixelsAndHugeImages) {
  EXPECT_TRUE(unpack_texels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, {}, nullptr, &kIdentityPixelTransfer)
                  .null_data);
  const unsigned char pixel[4] = {};
  EXPECT_EQ(
      unpack_texels(1 << 14, 1 << 14, GL_RGBA, GL_UNSIGNED_BYTE, {}, pixel, &kIdentityPixelTransfer)
          .error,
      GLenum{GL_OUT_OF_MEMORY});
}

TEST(TextureUploadTest, FramebufferTexelsOutsideTheWindowAreZero) {
  std::vector<uint8_t> pixels(2 * 2 * 4, 200);
  pipeline::Framebuffer framebuffer;
  framebuffer.color = {pixels.data(), 2, 2, 0, true, pipeline::ColorFormat::kRgba8};
  const TexelRectangle texels =
      read_framebuffer_texels(framebuffer, -1, 1, 3, 2, kIdentityPixelTransfer);
  ASSERT_EQ(texels.rgba.size(), 6u);
  EXPECT_EQ(texels.rgba[0], 0u);           // x = -1
  EXPECT_EQ(texels.rgba[1], 0xC8C8C8C8u);  // (0, 1)
  EXPECT_EQ(texels.rgba[3], 0u);           // y = 2
  EXPECT_EQ(
      read_framebuffer_texels(framebuffer, INT32_MAX - 1, INT32_MIN, 2, 1, kIdentityPixelTransfer)
          .rgba,
      std::vector<uint32_t>(2, 0u));  // no overflow at the int range's ends
}

}  // namespace
}  // namespace candela::gl
