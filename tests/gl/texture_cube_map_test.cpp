// Cube-map images and compressed-texture state through the C API, checked
// in the context (white-box): each face its own levels and formats, cube
// completeness (§3.8.10), GL_GENERATE_MIPMAP per face, the unit a draw
// gets for an enabled cube map, and the compression answers Mesa cannot
// be compared on (it compresses): generic formats reported as their base
// format, no image compressed, no compressed format listed.
#include <gtest/gtest.h>

#include <vector>

#include "gl/texture_draw_state.hpp"
#include "gl/texture_objects.hpp"
#include "gl_fixture.hpp"

namespace candela::gl {
namespace {

using TextureCubeMapTest = testing::GlTest;

const TextureObject& bound_cube(const Context& c) {
  return bound_texture(c, 0, TextureBindingTarget::kCubeMap);
}

void load_face(int face, int size, GLint level = 0, GLint internal_format = GL_RGBA) {
  std::vector<uint8_t> texels(static_cast<size_t>(size * size * 4),
                              static_cast<uint8_t>(40 * face + level));
  glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + static_cast<GLenum>(face), level, internal_format,
               size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
}

TEST_F(TextureCubeMapTest, EachFaceKeepsItsOwnLevels) {
  glBindTexture(GL_TEXTURE_CUBE_MAP, 1);
  for (int face = 0; face < 6; ++face) load_face(face, 4);
  load_face(3, 2, 1);
  EXPECT_EQ(take_error(), GLenum{GL_NO_ERROR});
  const pipeline::TextureImage& image = *bound_cube(context).image;
  EXPECT_EQ(image.target, pipeline::TextureTarget::kCubeMap);
  for (int face = 0; face < 6; ++face) {
    ASSERT_FALSE(image.face_levels(face).empty());
    EXPECT_EQ(image.face_levels(face)[0].width, 4);
    EXPECT_EQ(image.face_levels(face)[0].texels[0] & 0xFFu, 40u * static_cast<unsigned>(face));
  }
  EXPECT_EQ(image.face_levels(3).size(), 2u);
  EXPECT_EQ(image.face_levels(2).size(), 1u);
}

TEST_F(TextureCubeMapTest, CubeCompleteness) {
  glBindTexture(GL_TEXTURE_CUBE_MAP, 1);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  for (int face = 0; face < 5; ++face) load_face(face, 4);
  EXPECT_FALSE(complete_max_level(bound_cube(context)));  // a face missing
  load_face(5, 8);
  EXPECT_FALSE(complete_max_level(bound_cube(context)));  // faces of two sizes
  load_face(5, 4, 0, GL_RGB);
  EXPECT_FALSE(complete_max_level(bound_cube(context)));  // two internal formats
  load_face(5, 4);
  EXPECT_EQ(complete_max_level(bound_cube(context)), 0);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  EXPECT_FALSE(complete_max_level(bound_cube(context)));  // no chains
  for (int face = 0; face < 6; ++face) load_face(face, 2, 1), load_face(face, 1, 2);
  EXPECT_EQ(complete_max_level(bound_cube(context)), 2);
  glEnable(GL_TEXTURE_CUBE_MAP);
  glEnable(GL_TEXTURE_2D);  // the cube map takes precedence (§3.8.15)
  const pipeline::TextureUnit unit = make_texture_unit(context, 0);
  ASSERT_TRUE(unit.enabled());
  EXPECT_EQ(unit.image->target, pipeline::TextureTarget::kCubeMap);
  EXPECT_EQ(unit.sampler.max_level, 2);
  EXPECT_EQ(take_error(), GLenum{GL_NO_ERROR});
}

TEST_F(TextureCubeMapTest, GenerateMipmapBuildsTheChangedFaceOnly) {
  glBindTexture(GL_TEXTURE_CUBE_MAP, 1);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_GENERATE_MIPMAP, GL_TRUE);
  load_face(4, 8);
  const pipeline::TextureImage& image = *bound_cube(context).image;
  EXPECT_EQ(image.face_levels(4).size(), 4u);  // 8, 4, 2, 1
  EXPECT_EQ(image.face_levels(4)[3].width, 1);
  EXPECT_TRUE(image.face_levels(0).empty());
  EXPECT_EQ(bound_cube(context).face_formats(4).size(), 4u);
}

TEST_F(TextureCubeMapTest, NonSquareAndWrongTargetsAreErrors) {
  glBindTexture(GL_TEXTURE_CUBE_MAP, 1);
  std::vector<uint8_t> texels(8 * 4 * 4);
  glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_X, 0, GL_RGBA, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               texels.data());
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_VALUE});
  glTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_ENUM});
  EXPECT_TRUE(bound_cube(context).image->face_levels(1).empty());
}

TEST_F(TextureCubeMapTest, GenericCompressedFormatsAreStoredUncompressed) {
  GLint value = -1;
  glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &value);
  EXPECT_EQ(value, 0);
  GLint formats[4] = {-1, -1, -1, -1};
  glGetIntegerv(GL_COMPRESSED_TEXTURE_FORMATS, formats);
  EXPECT_EQ(formats[0], -1);  // nothing written
  std::vector<uint8_t> texels(4 * 4 * 4, 200);
  const GLenum generic[][2] = {{GL_COMPRESSED_ALPHA, GL_ALPHA},
                               {GL_COMPRESSED_LUMINANCE, GL_LUMINANCE},
                               {GL_COMPRESSED_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA},
                               {GL_COMPRESSED_INTENSITY, GL_INTENSITY},
                               {GL_COMPRESSED_RGB, GL_RGB},
                               {GL_COMPRESSED_RGBA, GL_RGBA}};
  for (const auto& [format, base] : generic) {
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(format), 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 texels.data());
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &value);
    EXPECT_EQ(value, static_cast<GLint>(base));
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED, &value);
    EXPECT_EQ(value, 0);
    EXPECT_EQ(take_error(), GLenum{GL_NO_ERROR});
    value = -5;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &value);
    EXPECT_EQ(take_error(), GLenum{GL_INVALID_OPERATION});
    EXPECT_EQ(value, -5);
  }
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &value);
  EXPECT_EQ(value, GL_RGB8);  // a sized format stays as requested
}

TEST_F(TextureCubeMapTest, CompressedCommandsFailWithoutChangingTheImage) {
  std::vector<uint8_t> texels(4 * 4 * 4, 7);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 8, 8, 0, 64, texels.data());
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_ENUM});
  glCompressedTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, 16, texels.data());
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_ENUM});
  glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, 16, texels.data());
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_OPERATION});  // the image is not compressed
  glCompressedTexSubImage2D(GL_TEXTURE_2D, -1, 0, 0, 4, 4, GL_RGBA, 16, texels.data());
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_OPERATION});  // before the level, as Mesa
  glCompressedTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 2, 2, 2, GL_RGBA, 16, texels.data());
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_ENUM});
  glGetCompressedTexImage(GL_TEXTURE_2D, 0, texels.data());
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_OPERATION});
  glGetCompressedTexImage(GL_TEXTURE_2D, 1, texels.data());  // never specified
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_VALUE});
  GLint width = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
  EXPECT_EQ(width, 4);
  EXPECT_EQ(texels[0], 7);
}

}  // namespace
}  // namespace candela::gl
