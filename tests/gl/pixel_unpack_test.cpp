// unpack_pixels (gl/pixel_unpack.cpp) against a brute-force reference: every
// packed type of table 3.8 with random words, both byte orders, decoded
// field by field from the bit layout the spec draws (the first component
// in the most significant bits, or in the least for _REV), and the
// layout rules of the unpack modes (row length, skips, alignment).
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <random>
#include <vector>

#include "gl/pixel_transfer.hpp"

namespace candela::gl {
namespace {

struct PackedCase {
  GLenum type, format;
  int bytes;
  std::vector<int> widths;  // most significant first
  bool reversed;
};

const PackedCase kCases[] = {
    {GL_UNSIGNED_BYTE_3_3_2, GL_RGB, 1, {3, 3, 2}, false},
    {GL_UNSIGNED_BYTE_2_3_3_REV, GL_RGB, 1, {2, 3, 3}, true},
    {GL_UNSIGNED_SHORT_5_6_5, GL_RGB, 2, {5, 6, 5}, false},
    {GL_UNSIGNED_SHORT_5_6_5_REV, GL_RGB, 2, {5, 6, 5}, true},
    {GL_UNSIGNED_SHORT_4_4_4_4, GL_RGBA, 2, {4, 4, 4, 4}, false},
    {GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_RGBA, 2, {4, 4, 4, 4}, true},
    {GL_UNSIGNED_SHORT_5_5_5_1, GL_RGBA, 2, {5, 5, 5, 1}, false},
    {GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_RGBA, 2, {1, 5, 5, 5}, true},
    {GL_UNSIGNED_INT_8_8_8_8, GL_RGBA, 4, {8, 8, 8, 8}, false},
    {GL_UNSIGNED_INT_8_8_8_8_REV, GL_RGBA, 4, {8, 8, 8, 8}, true},
    {GL_UNSIGNED_INT_10_10_10_2, GL_RGBA, 4, {10, 10, 10, 2}, false},
    {GL_UNSIGNED_INT_2_10_10_10_REV, GL_RGBA, 4, {2, 10, 10, 10}, true},
};

// Component k (R, G, B, A order) of `word`: for the normal types field k
// counted from the most significant end; for _REV, component k sits in
// the k-th field from the least significant end.
float reference_component(uint32_t word, const PackedCase& c, int k) {
  const int fields = static_cast<int>(c.widths.size());
  int shift = 0, width = 0;
  if (!c.reversed) {
    for (int f = fields - 1; f > k; --f) shift += c.widths[static_cast<size_t>(f)];
    width = c.widths[static_cast<size_t>(k)];
  } else {
    for (int f = 0; f < k; ++f) shift += c.widths[static_cast<size_t>(fields - 1 - f)];
    width = c.widths[static_cast<size_t>(fields - 1 - k)];
  }
  const uint32_t max = (1u << width) - 1u;
  return static_cast<float>((word >> shift) & max) / static_cast<float>(max);
}

TEST(PixelUnpackTest, PackedTypesMatchTheirBitLayouts) {
  std::mt19937 rng(4321);
  for (const PackedCase& c : kCases)
    for (bool swap : {false, true}) {
      constexpr int kPixels = 64;
      std::vector<uint32_t> words(kPixels);
      std::vector<unsigned char> memory(static_cast<size_t>(kPixels * c.bytes));
      for (int i = 0; i < kPixels; ++i) {
        words[static_cast<size_t>(i)] = static_cast<uint32_t>(rng()) >> (32 - 8 * c.bytes);
        unsigned char bytes[4];
        std::memcpy(bytes, &words[static_cast<size_t>(i)], 4);  // little-endian host
        if (swap) std::reverse(bytes, bytes + c.bytes);
        std::memcpy(&memory[static_cast<size_t>(i * c.bytes)], bytes, static_cast<size_t>(c.bytes));
      }
      PixelStoreModes modes;
      modes.alignment = 1;
      modes.swap_bytes = swap;
      const UnpackRequest request{kPixels, 1, c.format, c.type};
      ASSERT_EQ(validate_unpack(request), GLenum{GL_NO_ERROR});
      const UnpackedImage image = unpack_pixels(request, modes, memory.data());
      ASSERT_EQ(image.colors.size(), size_t{kPixels});
      for (int i = 0; i < kPixels; ++i) {
        const Vec4 got = image.colors[static_cast<size_t>(i)];
        const uint32_t w = words[static_cast<size_t>(i)];
        for (int k = 0; k < static_cast<int>(c.widths.size()); ++k)
          ASSERT_FLOAT_EQ(got[k], reference_component(w, c, k))
              << "type 0x" << std::hex << c.type << " pixel " << std::dec << i << " component " << k
              << (swap ? " swapped" : "");
        if (c.widths.size() == 3) {
          ASSERT_EQ(got.w, 1.0f);
        }
      }
    }
}

TEST(PixelUnpackTest, RowsFollowRowLengthSkipsAndAlignment) {
  std::vector<unsigned char> memory(256);
  for (size_t i = 0; i < memory.size(); ++i) memory[i] = static_cast<unsigned char>(i);
  for (int alignment : {1, 2, 4, 8})
    for (int row_length : {0, 11}) {
      PixelStoreModes modes;
      modes.alignment = alignment;
      modes.row_length = row_length;
      modes.skip_rows = 2;
      modes.skip_pixels = 1;
      const UnpackRequest request{3, 4, GL_RGB, GL_UNSIGNED_BYTE};
      const UnpackedImage image = unpack_pixels(request, modes, memory.data());
      const size_t row_bytes = 3 * static_cast<size_t>(row_length > 0 ? row_length : 3);
      const size_t stride = (row_bytes + static_cast<size_t>(alignment) - 1) /
                            static_cast<size_t>(alignment) * static_cast<size_t>(alignment);
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 3; ++i) {
          const size_t first =
              (2 + static_cast<size_t>(j)) * stride + 3 * (1 + static_cast<size_t>(i));
          const Vec4 got = image.colors[static_cast<size_t>(j * 3 + i)];
          ASSERT_FLOAT_EQ(got.x, static_cast<float>(memory[first]) / 255.0f)
              << "alignment " << alignment << " row length " << row_length;
          ASSERT_FLOAT_EQ(got.z, static_cast<float>(memory[first + 2]) / 255.0f);
        }
    }
}

TEST(PixelUnpackTest, NullAndEmptyImagesUnpackToNothing) {
  PixelStoreModes modes;
  EXPECT_TRUE(unpack_pixels({4, 4, GL_RGBA, GL_UNSIGNED_BYTE}, modes, nullptr).colors.empty());
  const unsigned char data[4] = {};
  EXPECT_EQ(unpack_pixels({0, 4, GL_RGBA, GL_UNSIGNED_BYTE}, modes, data).width, 0);
  EXPECT_EQ(validate_unpack({1, 1, GL_RGBA, GL_UNSIGNED_INT_24_8}), GLenum{GL_INVALID_ENUM});
}

}  // namespace
}  // namespace candela::gl
