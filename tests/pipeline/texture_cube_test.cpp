// Cube-map face selection against the OpenGL 1.5 spec's table 3.19
// (§3.8.6) and the tie rules llvmpipe uses (texture_cube.hpp), and the
// derivatives of the face coordinates against finite differences.
#include "pipeline/texture_cube.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "pipeline/texture_sample.hpp"

namespace candela::pipeline {
namespace {

struct TableRow {
  float rx, ry, rz;
  int face;
  float sc, tc, ma;
};

// One direction per face, with distinct |components| so each row of the
// table is exercised with its own signs: sc, tc and ma as table 3.19
// writes them.
constexpr std::array<TableRow, 6> kTable{{
    {3, 1, 2, 0, -2, -1, 3},    // +rx: sc = −rz, tc = −ry, ma = rx
    {-3, 1, 2, 1, 2, -1, -3},   // −rx: sc = +rz, tc = −ry
    {1, 3, 2, 2, 1, 2, 3},      // +ry: sc = +rx, tc = +rz
    {1, -3, 2, 3, 1, -2, -3},   // −ry: sc = +rx, tc = −rz
    {1, 2, 3, 4, 1, -2, 3},     // +rz: sc = +rx, tc = −ry
    {1, 2, -3, 5, -1, -2, -3},  // −rz: sc = −rx, tc = −ry
}};

TEST(CubeFaceSelection, FollowsTable319) {
  for (const TableRow& row : kTable) {
    const CubeFaceCoordinates c = select_cube_face(row.rx, row.ry, row.rz);
    EXPECT_EQ(c.face, row.face);
    EXPECT_FLOAT_EQ(c.sc, row.sc) << "face " << row.face;
    EXPECT_FLOAT_EQ(c.tc, row.tc) << "face " << row.face;
    EXPECT_FLOAT_EQ(c.ma, row.ma) << "face " << row.face;
    // s = ½(sc/|ma| + 1), t = ½(tc/|ma| + 1).
    EXPECT_FLOAT_EQ(c.s, 0.5f * (row.sc / std::fabs(row.ma) + 1));
    EXPECT_FLOAT_EQ(c.t, 0.5f * (row.tc / std::fabs(row.ma) + 1));
  }
}

TEST(CubeFaceSelection, FaceCentresAndCorners) {
  const CubeFaceCoordinates centre = select_cube_face(0, 0, -5);
  EXPECT_EQ(centre.face, 5);
  EXPECT_FLOAT_EQ(centre.s, 0.5f);
  EXPECT_FLOAT_EQ(centre.t, 0.5f);
  // +X seen from inside: s grows towards −z, t towards −y.
  const CubeFaceCoordinates corner = select_cube_face(1, -0.999f, -0.999f);
  EXPECT_EQ(corner.face, 0);
  EXPECT_NEAR(corner.s, 0.9995f, 1e-6f);
  EXPECT_NEAR(corner.t, 0.9995f, 1e-6f);
}

TEST(CubeFaceSelection, TiesAsLlvmpipe) {
  EXPECT_EQ(select_cube_face(1, 1, 1).face, 4);  // z wins every tie
  EXPECT_EQ(select_cube_face(-1, 1, -1).face, 5);
  EXPECT_EQ(select_cube_face(1, 0, 1).face, 4);
  EXPECT_EQ(select_cube_face(0, -1, 1).face, 4);
  EXPECT_EQ(select_cube_face(1, 1, 0).face, 2);  // y wins over x
  EXPECT_EQ(select_cube_face(-1, -1, 0).face, 3);
  EXPECT_EQ(select_cube_face(1, 0.5f, 0).face, 0);  // no tie
  EXPECT_EQ(select_cube_face(-0.0f, -1, 0).face, 3);
  EXPECT_EQ(select_cube_face(0, 0, -0.0f).face, 4);  // −0 is not negative
}

TEST(CubeFaceSelection, DegenerateDirectionsDoNotCrash) {
  const CubeFaceCoordinates zero = select_cube_face(0, 0, 0);
  EXPECT_EQ(zero.face, 4);
  const CubeFaceCoordinates nan = select_cube_face(NAN, 1, 0);
  EXPECT_GE(nan.face, 0);
  EXPECT_LT(nan.face, 6);
  const CubeFaceCoordinates inf = select_cube_face(INFINITY, 1, 0);
  EXPECT_EQ(inf.face, 0);
}

TEST(CubeFaceDerivatives, MatchCentralDifferences) {
  const float rx = 0.4f, ry = -0.3f, rz = -1.2f;  // face −Z
  const float drx = 0.01f, dry = 0.004f, drz = -0.002f;
  const CubeFaceCoordinates a = select_cube_face(rx, ry, rz);
  const float h = 0.01f;
  const CubeFaceCoordinates after = select_cube_face(rx + h * drx, ry + h * dry, rz + h * drz);
  const CubeFaceCoordinates before = select_cube_face(rx - h * drx, ry - h * dry, rz - h * drz);
  ASSERT_EQ(after.face, a.face);
  ASSERT_EQ(before.face, a.face);
  const CubeFaceDerivatives d = cube_face_derivatives(a, drx, dry, drz);
  // Analytically: ds = ½(−drx·|rz| − (−rx)·(−drz)) / rz² = −0.0038889.
  EXPECT_NEAR(d.ds, -0.0038889f, 1e-6f);
  EXPECT_NEAR(d.ds, (after.s - before.s) / (2 * h), 2e-5f);
  EXPECT_NEAR(d.dt, (after.t - before.t) / (2 * h), 2e-5f);
}

// A face samples as a 2D texture whose wrap modes are CLAMP_TO_EDGE
// whatever the object's (as llvmpipe), with §3.8.9's c = 0.5 for LINEAR
// magnification and a NEAREST_MIPMAP_* minification (llvmpipe uses 0 for
// cube maps; the spec decides).
TEST(CubeFace, SamplesAsAClampedTwoDimensionalTexture) {
  TextureImage image;
  image.target = TextureTarget::kCubeMap;
  for (int face = 0; face < kCubeFaces; ++face) {
    TextureLevel level;
    level.width = level.height = 2;
    const auto texel = static_cast<uint32_t>(face * 40) | 0xFF000000u;
    level.texels.assign(4, texel);
    image.face_levels(face).push_back(level);
  }
  TextureSampler sampler;
  sampler.wrap_s = sampler.wrap_t = TextureWrap::kRepeat;
  sampler.min_filter = TextureFilter::kNearestMipmapNearest;
  sampler.mag_filter = TextureFilter::kLinear;
  for (int face = 0; face < kCubeFaces; ++face) {
    const PreparedTexture p = prepare_cube_face(image, sampler, face);
    EXPECT_EQ(p.sampler.wrap_s, TextureWrap::kClampToEdge);
    EXPECT_EQ(p.sampler.wrap_t, TextureWrap::kClampToEdge);
    EXPECT_FLOAT_EQ(p.mag_threshold, 0.5f);
    const float s = 1.0f, t = 0.0f, lod = 0.0f;
    float out[4];
    p.sample_span(p, &s, &t, nullptr, &lod, 1, out);
    EXPECT_FLOAT_EQ(out[0], static_cast<float>(face * 40) / 255.0f) << "face " << face;
  }
}

}  // namespace
}  // namespace candela::pipeline
