#include "raster/clip3d.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "raster/clip_polygon.hpp"

namespace candela::raster {
namespace {

using Vertex = AttributeVertex<2>;

// An attribute that is a linear function of the homogeneous position: linear
// interpolation in clip space must reproduce it at every new vertex.
float linear_attribute(Vec4 p) {
  return 2 * p.x - 3 * p.y + 0.5f * p.z + 1.5f * p.w + 0.25f;
}

Vertex make_vertex(Vec4 p) {
  return {p, {linear_attribute(p), p.w}};
}

std::vector<Vec2> project(std::span<const Vertex> polygon) {
  std::vector<Vec2> ndc;
  for (const Vertex& v : polygon)
    ndc.push_back({v.position.x / v.position.w, v.position.y / v.position.w});
  return ndc;
}

// Checks that hold for every clipped result: finite, w > 0, inside every plane
// (up to rounding), attributes on their linear function.
void expect_well_formed(std::span<const Vertex> polygon, std::span<const Vec4> extra) {
  for (const Vertex& v : polygon) {
    const Vec4 p = v.position;
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) &&
                std::isfinite(p.w));
    ASSERT_GE(p.w, kMinClipW);
    const float scale = 1 + std::abs(p.w);
    for (int plane = 0; plane < kViewVolumePlanes + static_cast<int>(extra.size()); ++plane) {
      ASSERT_GE(clip_plane_value(plane, p, extra), -1e-5 * scale) << "plane " << plane;
    }
    ASSERT_LE(std::abs(p.x / p.w), 1 + 1e-5f);
    ASSERT_LE(std::abs(p.y / p.w), 1 + 1e-5f);
    ASSERT_LE(std::abs(p.z / p.w), 1 + 1e-5f);
    ASSERT_NEAR(v.attributes[0], linear_attribute(p), 2e-4 * (1 + std::abs(v.attributes[0])));
  }
}

TEST(Clip3d, OutcodesAndPoints) {
  EXPECT_EQ(clip_outcode({0, 0, 0, 1}), 0u);
  EXPECT_EQ(clip_outcode({1, -1, 1, 1}), 0u);  // on the boundary: inside
  EXPECT_EQ(clip_outcode({-2, 0, 0, 1}), 1u << 1);
  EXPECT_EQ(clip_outcode({0, 2, -3, 1}), (1u << 4) | (1u << 5));
  EXPECT_EQ(clip_outcode({0, 0, 0, -1}) & 1u, 1u);  // behind the eye
  EXPECT_EQ(clip_outcode({0, 0, 0, 0}), 1u);        // the degenerate tip
  EXPECT_EQ(clip_outcode({std::nanf(""), 0, 0, 1}), kOutcodeNonFinite);
  const Vec4 plane[] = {{1, 0, 0, -0.5f}};  // x ≥ 0.5 w
  EXPECT_EQ(clip_outcode({0, 0, 0, 1}, plane), 1u << 7);
  EXPECT_TRUE(clip_point_homogeneous({0.4f, 0, 0, 0.5f}, plane));
  EXPECT_FALSE(clip_point_homogeneous({0.4f, 0, 0, 1}, plane));
  EXPECT_FALSE(clip_point_homogeneous({0.5f, 0.5f, 0.5f, -1}));  // x/w inside, but w < 0
}

TEST(Clip3d, TrivialAcceptAndReject) {
  const Vertex inside[] = {make_vertex({0, 0, 0, 1}), make_vertex({0.5f, 0, 0, 1}),
                           make_vertex({0, 0.5f, 0, 1})};
  ClippedTriangle<Vertex> out;
  EXPECT_EQ(clip_polygon_homogeneous<Vertex>(inside, {}, out), ClipStatus::kInside);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[1].position, inside[1].position);
  const Vertex beyond[] = {make_vertex({2, 0, 0, 1}), make_vertex({3, 5, 0, 1}),
                           make_vertex({4, -5, 0, 2})};
  EXPECT_EQ(clip_polygon_homogeneous<Vertex>(beyond, {}, out), ClipStatus::kOutside);
  EXPECT_TRUE(out.empty());
  // Entirely behind the eye, yet x/w, y/w, z/w would all look inside after a
  // naive divide: must be rejected.
  const Vertex behind[] = {make_vertex({0.5f, 0.5f, 0.5f, -1}), make_vertex({-0.5f, 0.5f, 0, -1}),
                           make_vertex({0, -0.5f, 0, -2})};
  EXPECT_EQ(clip_polygon_homogeneous<Vertex>(behind, {}, out), ClipStatus::kOutside);
}

TEST(Clip3d, InvalidInputIsRejected) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Vertex with_nan[] = {make_vertex({0, 0, 0, 1}), make_vertex({nan, 0, 0, 1}),
                             make_vertex({0, 1, 0, 1})};
  ClippedTriangle<Vertex> out;
  EXPECT_EQ(clip_polygon_homogeneous<Vertex>(with_nan, {}, out), ClipStatus::kInvalid);
  const Vertex two[] = {make_vertex({0, 0, 0, 1}), make_vertex({1, 0, 0, 1})};
  EXPECT_EQ(clip_polygon_homogeneous<Vertex>(two, {}, out), ClipStatus::kInvalid);
  std::vector<Vec4> too_many(kMaxExtraClipPlanes + 1, Vec4{0, 0, 0, 1});
  const Vertex tri[] = {make_vertex({0, 0, 0, 1}), make_vertex({1, 0, 0, 1}),
                        make_vertex({0, 1, 0, 1})};
  ClipPolygonBuffer<Vertex, 64> big;
  EXPECT_EQ(clip_polygon_homogeneous<Vertex>(tri, too_many, big), ClipStatus::kInvalid);
  EXPECT_FALSE(clip_segment_homogeneous(tri[0], with_nan[1]));
  // Huge but finite: clipped without NaN or Inf.
  const Vertex huge[] = {make_vertex({-1e30f, -1e30f, 0, 1}), make_vertex({1e30f, -1e30f, 0, 1}),
                         make_vertex({0, 1e30f, 0, 1})};
  ASSERT_EQ(clip_polygon_homogeneous<Vertex>(huge, {}, out), ClipStatus::kClipped);
  for (const Vertex& v : out.vertices()) {
    EXPECT_TRUE(std::isfinite(v.position.x) && std::isfinite(v.position.y));
    EXPECT_LE(std::abs(v.position.x), 1.0f);
  }
  EXPECT_NEAR(polygon_signed_area(project(out.vertices())), 4.0, 1e-5);
  // Overflow is reported, never written past the buffer.
  ClipPolygonBuffer<Vertex, 3> tiny;
  const Vertex cover[] = {make_vertex({-10, -10, 0, 1}), make_vertex({10, -10, 0, 1}),
                          make_vertex({0, 10, 0, 1})};
  EXPECT_EQ(clip_polygon_homogeneous<Vertex>(cover, {}, tiny), ClipStatus::kOverflow);
  EXPECT_TRUE(tiny.empty());
}

TEST(Clip3d, AnalyticAreas) {
  ClippedTriangle<Vertex> out;
  // Covers the whole square: area 4.
  const Vertex cover[] = {make_vertex({-10, -10, 0, 1}), make_vertex({10, -10, 0, 1}),
                          make_vertex({0, 10, 0, 1})};
  ASSERT_EQ(clip_polygon_homogeneous<Vertex>(cover, {}, out), ClipStatus::kClipped);
  expect_well_formed(out.vertices(), {});
  EXPECT_NEAR(polygon_signed_area(project(out.vertices())), 4.0, 1e-5);
  // With a user plane x + y ≥ 0: half the square.
  const Vec4 diagonal[] = {{1, 1, 0, 0}};
  ASSERT_EQ(clip_polygon_homogeneous<Vertex>(cover, diagonal, out), ClipStatus::kClipped);
  expect_well_formed(out.vertices(), diagonal);
  EXPECT_NEAR(polygon_signed_area(project(out.vertices())), 2.0, 1e-5);
  // The same covering triangle with each vertex scaled by its own positive w
  // is the same projective triangle: same area.
  Vertex scaled[3];
  const float scales[] = {0.5f, 3, 7};
  for (int i = 0; i < 3; ++i) scaled[i] = make_vertex(cover[i].position * scales[i]);
  ASSERT_EQ(clip_polygon_homogeneous<Vertex>(scaled, {}, out), ClipStatus::kClipped);
  expect_well_formed(out.vertices(), {});
  EXPECT_NEAR(polygon_signed_area(project(out.vertices())), 4.0, 1e-5);
}

// A floor y_eye = −1 seen through a 90° frustum (near 1, far 10); the floor
// triangle extends far behind the eye (w < 0 there). Visible NDC region: x in
// [−1, 1], y = −1/(−z_eye) in [−1, −0.1]: area 2 × 0.9 = 1.8.
Vec4 frustum(Vec3 eye) {
  const float n = 1, f = 10;
  return {eye.x, eye.y, -(f + n) / (f - n) * eye.z - 2 * f * n / (f - n), -eye.z};
}

TEST(Clip3d, TriangleSpanningWZeroDoesNotWrapAround) {
  const Vertex floor[] = {make_vertex(frustum({-100, -1, 50})), make_vertex(frustum({100, -1, 50})),
                          make_vertex(frustum({0, -1, -100}))};
  ASSERT_LT(floor[0].position.w, 0);
  ClippedTriangle<Vertex> out;
  ASSERT_EQ(clip_polygon_homogeneous<Vertex>(floor, {}, out), ClipStatus::kClipped);
  expect_well_formed(out.vertices(), {});
  auto ndc = project(out.vertices());
  for (Vec2 p : ndc) EXPECT_LE(p.y, -0.1f + 1e-5f);  // below the horizon: no wrap-around
  EXPECT_NEAR(std::abs(polygon_signed_area(ndc)), 1.8, 1e-4);
  // A segment from behind the eye to the far floor.
  auto segment = clip_segment_homogeneous(make_vertex(frustum({0, -1, 5})),
                                          make_vertex(frustum({0, -1, -20})));
  ASSERT_TRUE(segment);
  expect_well_formed(*segment, {});
  EXPECT_NEAR((*segment)[0].position.y / (*segment)[0].position.w, -1, 1e-5);
  EXPECT_NEAR((*segment)[1].position.y / (*segment)[1].position.w, -0.1, 1e-5);
  // Behind the eye entirely: nothing.
  EXPECT_FALSE(
      clip_segment_homogeneous(make_vertex(frustum({0, -1, 5})), make_vertex(frustum({1, -1, 2}))));
}

TEST(Clip3dProperty, RandomTrianglesMatchTwoDimensionalClipping) {
  // Triangles in the z = 0 plane of NDC with random positive per-vertex w: the
  // clipped NDC polygon must equal the 2-D Sutherland–Hodgman result of the
  // projected triangle against [−1, 1]². Plus random extra planes and random
  // w of either sign for the invariants alone.
  std::mt19937 rng(1978);
  std::uniform_real_distribution<float> coordinate(-3, 3), positive_w(0.05f, 5), any_w(-2, 4);
  const std::vector<Vec2> square{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  int clipped = 0;
  for (int i = 0; i < 20000; ++i) {
    Vertex tri[3];
    std::vector<Vec2> ndc;
    for (auto& v : tri) {
      Vec2 p{coordinate(rng), coordinate(rng)};
      ndc.push_back(p);
      v = make_vertex(Vec4{p.x, p.y, 0, 1} * positive_w(rng));
    }
    ClippedTriangle<Vertex> out;
    ClipStatus status = clip_polygon_homogeneous<Vertex>(tri, {}, out);
    ASSERT_NE(status, ClipStatus::kOverflow);
    clipped += status == ClipStatus::kClipped;
    expect_well_formed(out.vertices(), {});
    const double expected =
        std::abs(polygon_signed_area(clip_polygon_sutherland_hodgman(ndc, square)));
    ASSERT_NEAR(std::abs(polygon_signed_area(project(out.vertices()))), expected, 1e-4) << i;

    // Arbitrary clip-space triangles (w of any sign) and up to 6 user planes.
    Vec4 extra[6];
    const size_t extra_count = static_cast<size_t>(i % 7);
    for (size_t k = 0; k < extra_count; ++k) {
      extra[k] = {coordinate(rng), coordinate(rng), coordinate(rng), coordinate(rng) + 2};
    }
    for (auto& v : tri)
      v = make_vertex({coordinate(rng), coordinate(rng), coordinate(rng), any_w(rng)});
    status = clip_polygon_homogeneous<Vertex>(tri, std::span(extra, extra_count), out);
    ASSERT_NE(status, ClipStatus::kOverflow) << i;
    ASSERT_NE(status, ClipStatus::kInvalid) << i;
    expect_well_formed(out.vertices(), std::span(extra, extra_count));
    auto segment = clip_segment_homogeneous(tri[0], tri[1], std::span(extra, extra_count));
    if (segment) expect_well_formed(*segment, std::span(extra, extra_count));
  }
  EXPECT_GT(clipped, 5000);
}

TEST(Clip3d, SharedEdgeGivesIdenticalVertices) {
  // Two triangles sharing the edge (a, b), listed in opposite directions.
  const Vertex a = make_vertex({-3, 0.2f, 0, 1}), b = make_vertex({0.3f, 0.1f, 0, 1.5f});
  const Vertex c = make_vertex({0, 3, 0, 1}), d = make_vertex({0, -3, 0, 1});
  const Vertex first[] = {a, b, c}, second[] = {b, a, d};
  ClippedTriangle<Vertex> one, two;
  clip_polygon_homogeneous<Vertex>(first, {}, one);
  clip_polygon_homogeneous<Vertex>(second, {}, two);
  int shared = 0;
  for (const Vertex& u : one.vertices()) {
    if (u.position.x != -u.position.w) continue;  // on the left plane, from edge (a, b) or (a, c)
    for (const Vertex& v : two.vertices()) shared += u.position == v.position;
  }
  EXPECT_EQ(shared, 1);
}

}  // namespace
}  // namespace candela::raster
