// Property test of the texture units a draw gets (texture_draw_state.cpp):
// random sequences of texture commands with random, often invalid or
// extreme arguments (negative, huge, NaN), fixed seed. Whatever the
// sequence, no call crashes and every enabled unit of the draw state holds
// what the pipeline relies on (texture.hpp): levels base … max present,
// each halving the one before, texel counts matching their sizes, a
// magnification filter of NEAREST or LINEAR, scales 1, 2 or 4.
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

#include "gl/draw_state_builder.hpp"
#include "gl_fixture.hpp"

namespace candela::gl {
namespace {

using TextureDrawStateTest = testing::GlTest;

class RandomCalls {
 public:
  explicit RandomCalls(uint32_t seed) : random_(seed) {}

  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(random_); }
  template <class T, size_t N>
  T pick(const T (&values)[N]) {
    return values[pick(static_cast<int>(N))];
  }
  float value() {
    const float specials[] = {0,    1,     2,     4,
                              -1,   0.5f,  1e30f, -1e30f,
                              1000, 16384, 3,     std::numeric_limits<float>::quiet_NaN()};
    return pick(specials);
  }
  int size() {
    const int sizes[] = {0, 1, 2, 3, 4, 8, 16, -1, 5};
    return pick(sizes);
  }
  GLenum target() {
    const GLenum targets[] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_PROXY_TEXTURE_2D,
                              0x1234};
    return pick(targets);
  }

  void call(std::vector<uint8_t>& texels) {
    const GLenum pnames[] = {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S,
                             GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL,  GL_TEXTURE_MIN_LOD,
                             GL_TEXTURE_LOD_BIAS,   GL_GENERATE_MIPMAP};
    const GLenum filters[] = {GL_NEAREST,
                              GL_LINEAR,
                              GL_NEAREST_MIPMAP_NEAREST,
                              GL_LINEAR_MIPMAP_LINEAR,
                              GL_NEAREST_MIPMAP_LINEAR,
                              GL_REPEAT};
    const GLint formats[] = {GL_RGBA, GL_LUMINANCE, GL_ALPHA, GL_RGB, 3, GL_INTENSITY, 0x1234};
    switch (pick(9)) {
      case 0:
        glTexImage2D(target(), pick(4), pick(formats), size(), size(), pick(3) == 0 ? 1 : 0,
                     GL_RGBA, GL_UNSIGNED_BYTE, pick(4) == 0 ? nullptr : texels.data());
        break;
      case 1:
        glTexImage1D(pick(2) ? GL_TEXTURE_1D : GL_PROXY_TEXTURE_1D, pick(4), pick(formats), size(),
                     0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
        break;
      case 2:
        glTexParameteri(target(), pick(pnames), static_cast<GLint>(pick(filters)));
        break;
      case 3:
        glTexParameterf(target(), pick(pnames), value());
        break;
      case 4:
        glTexSubImage2D(GL_TEXTURE_2D, pick(3), size() - 2, size() - 2, size(), size(), GL_RGBA,
                        GL_UNSIGNED_BYTE, texels.data());
        break;
      case 5: {
        GLuint name = static_cast<GLuint>(pick(5));
        if (pick(3) == 0)
          glDeleteTextures(1, &name);
        else
          glBindTexture(target(), name);
        break;
      }
      case 6:
        glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(pick(5)));
        break;
      case 7:
        (pick(2) ? glEnable : glDisable)(pick(2) ? GL_TEXTURE_2D : GL_TEXTURE_1D);
        break;
      default:
        glTexEnvf(GL_TEXTURE_ENV, pick(2) ? GL_RGB_SCALE : GL_TEXTURE_ENV_MODE, value());
        break;
    }
  }

 private:
  std::mt19937 random_;
};

void expect_consistent(const pipeline::TextureUnit& unit) {
  if (!unit.enabled()) return;
  const pipeline::TextureImage& image = *unit.image;
  const pipeline::TextureSampler& s = unit.sampler;
  ASSERT_GE(s.base_level, 0);
  ASSERT_LE(s.base_level, s.max_level);
  ASSERT_LT(static_cast<size_t>(s.max_level), image.levels.size());
  const pipeline::TextureLevel& base = image.levels[static_cast<size_t>(s.base_level)];
  for (int level = s.base_level; level <= s.max_level; ++level) {
    const pipeline::TextureLevel& l = image.levels[static_cast<size_t>(level)];
    const int shift = level - s.base_level;
    EXPECT_EQ(l.width, std::max(1, base.width >> shift));
    EXPECT_EQ(l.height, std::max(1, base.height >> shift));
    const size_t rows = image.target == pipeline::TextureTarget::k1d
                            ? 1
                            : static_cast<size_t>(l.height + 2 * l.border);
    EXPECT_EQ(l.texels.size(), static_cast<size_t>(l.stored_width()) * rows);
  }
  EXPECT_TRUE(s.mag_filter == pipeline::TextureFilter::kNearest ||
              s.mag_filter == pipeline::TextureFilter::kLinear);
  for (float scale : {unit.combine.rgb_scale, unit.combine.alpha_scale})
    EXPECT_TRUE(scale == 1.0f || scale == 2.0f || scale == 4.0f);
  EXPECT_TRUE(s.lod_bias >= -16.0f && s.lod_bias <= 16.0f);
}

TEST_F(TextureDrawStateTest, RandomCommandSequencesKeepEveryUnitConsistent) {
  RandomCalls calls(20261213);
  std::vector<uint8_t> texels(18 * 18 * 4, 77);
  int enabled_units = 0;
  for (int sequence = 0; sequence < 300; ++sequence) {
    for (int i = 0; i < 40; ++i) {
      calls.call(texels);
      const pipeline::DrawState d = make_draw_state(context);
      for (const pipeline::TextureUnit& unit : d.textures) {
        expect_consistent(unit);
        enabled_units += unit.enabled() ? 1 : 0;
      }
    }
    glGetError();
  }
  EXPECT_GT(enabled_units, 40);  // the sequences do reach complete textures
}

}  // namespace
}  // namespace candela::gl
