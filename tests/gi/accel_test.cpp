#include "gi/raytrace/accel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/transform.hpp"
#include "gi/raytrace/intersect.hpp"
#include "gi/raytrace/wide_bvh8_avx2.hpp"

namespace candela::gi {
namespace {

struct BruteHit {
  float t = kInfinity;
  uint32_t instance = kNoPrimitive, primitive = kNoPrimitive;
};

// The reference: every triangle of every instance, in world space, in double.
BruteHit brute_force(const AccelInput& input, const Ray& ray) {
  BruteHit best;
  for (size_t i = 0; i < input.instances.size(); ++i) {
    const InstanceInput& instance = input.instances[i];
    if (instance.kind == GeometryKind::kTriangles) {
      const TriangleGeometry& mesh = input.meshes[instance.geometry];
      for (size_t p = 0; p < mesh.triangles.size(); ++p) {
        Vec3 v[3];
        for (int k = 0; k < 3; ++k)
          v[k] =
              transform_point(instance.object_to_world, mesh.positions[mesh.triangles[p][k]]).xyz();
        // Möller–Trumbore in double: an independent formulation.
        const Vec3d a(v[0]), e1 = Vec3d(v[1]) - a, e2 = Vec3d(v[2]) - a, d(ray.direction);
        const Vec3d pv = cross(d, e2);
        const double det = dot(e1, pv);
        if (std::abs(det) < 1e-14) continue;
        const Vec3d s = Vec3d(ray.origin) - a;
        const double u = dot(s, pv) / det;
        const Vec3d q = cross(s, e1);
        const double w = dot(d, q) / det;
        const double t = dot(e2, q) / det;
        if (u < 0 || w < 0 || u + w > 1 || t <= ray.t_min || t >= best.t) continue;
        best = {static_cast<float>(t), static_cast<uint32_t>(i), static_cast<uint32_t>(p)};
      }
    } else {
      const SphereGeometry& set = input.sphere_sets[instance.geometry];
      for (size_t p = 0; p < set.spheres.size(); ++p) {
        float t = best.t;
        const Mat4 inverse_matrix = inverse(instance.object_to_world);
        const Vec3 o = transform_point(inverse_matrix, ray.origin).xyz();
        const Vec3 d = transform_vector(inverse_matrix, ray.direction);
        if (intersect_sphere(o, d, ray.t_min, set.spheres[p].xyz(), set.spheres[p].w, t))
          best = {t, static_cast<uint32_t>(i), static_cast<uint32_t>(p)};
      }
    }
  }
  return best;
}

TriangleGeometry random_soup(int count, std::mt19937& random) {
  std::uniform_real_distribution<float> position(-5.0f, 5.0f), offset(-0.8f, 0.8f);
  TriangleGeometry mesh;
  for (int i = 0; i < count; ++i) {
    const Vec3 c{position(random), position(random), position(random)};
    for (int k = 0; k < 3; ++k)
      mesh.positions.push_back(c + Vec3{offset(random), offset(random), offset(random)});
    const uint32_t base = static_cast<uint32_t>(3 * i);
    mesh.triangles.push_back({base, base + 1, base + 2});
  }
  return mesh;
}

Ray random_ray(std::mt19937& random) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  Ray ray;
  ray.origin = {unit(random) * 8, unit(random) * 8, unit(random) * 8};
  // Aim near the geometry so most rays hit something.
  const Vec3 target{unit(random) * 4, unit(random) * 4, unit(random) * 4};
  ray.direction = target - ray.origin;
  return ray;
}

void expect_matches_brute_force(const AccelInput& input, int ray_count, uint32_t seed,
                                AccelSimd simd) {
  const Accel accel(input, {}, simd);
  std::mt19937 random(seed);
  int hits = 0;
  for (int i = 0; i < ray_count; ++i) {
    Ray ray = random_ray(random);
    // Some rays parallel to one or two axes: their slab distances are
    // 0 × ∞ or ∞ − ∞ (NaN) on those axes, which must never cull.
    if (i % 7 == 0) ray.direction.y = 0.0f;
    if (i % 11 == 0) ray.direction.x = ray.direction.z = 0.0f;
    const BruteHit expected = brute_force(input, ray);
    Hit hit;
    const bool found = accel.intersect(ray, hit);
    ASSERT_EQ(found, expected.primitive != kNoPrimitive) << "ray " << i;
    EXPECT_EQ(accel.occluded(ray), found) << "ray " << i;
    if (!found) continue;
    ++hits;
    EXPECT_NEAR(hit.t, expected.t, 1e-4f * std::max(1.0f, expected.t)) << "ray " << i;
    // Two primitives may tie within rounding; otherwise the same one.
    if (std::abs(hit.t - expected.t) > 1e-5f * expected.t) continue;
    if (hit.primitive != expected.primitive || hit.instance != expected.instance) {
      EXPECT_NEAR(hit.t, expected.t, 1e-6f * expected.t) << "ray " << i << ": another primitive";
    }
  }
  EXPECT_GT(hits, ray_count / 4);
  EXPECT_LT(hits, ray_count);
}

// Every test runs on both traversals: the SSE 4-wide tree and, where the
// CPU has it, the AVX2 8-wide tree (the brute-force tests with about half
// the rays each, so that the pair costs what one test did).
class AccelPath : public ::testing::TestWithParam<AccelSimd> {};

INSTANTIATE_TEST_SUITE_P(Simd, AccelPath, ::testing::Values(AccelSimd::kSse, AccelSimd::kAvx2),
                         [](const ::testing::TestParamInfo<AccelSimd>& param) {
                           return param.param == AccelSimd::kSse ? "Sse" : "Avx2";
                         });

TEST_P(AccelPath, UsesTheRequestedNodeWidth) {
  AccelInput input;
  input.meshes.push_back({{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}});
  input.instances.push_back({});
  const bool wide8 = GetParam() == AccelSimd::kAvx2 && cpu_has_avx2_fma();
  EXPECT_EQ(Accel(input, {}, GetParam()).stats().node_width, wide8 ? 8 : 4);
  if (GetParam() == AccelSimd::kAvx2 && !cpu_has_avx2_fma()) GTEST_SKIP() << "no AVX2 here";
}

TEST_P(AccelPath, TriangleSoupMatchesBruteForce) {
  std::mt19937 random(1);
  AccelInput input;
  input.meshes.push_back(random_soup(1500, random));
  input.instances.push_back({});
  expect_matches_brute_force(input, 800, 2, GetParam());
}

// The two traversals run the same triangle test in the same rounding, so
// they find the same distance bit for bit; only a tie between two
// triangles at exactly that distance may name another primitive.
TEST(Accel, SseAndAvx2PathsAgreeBitForBit) {
  if (!cpu_has_avx2_fma()) GTEST_SKIP() << "no AVX2 here";
  std::mt19937 random(11);
  AccelInput input;
  input.meshes.push_back(random_soup(3000, random));
  input.instances.push_back({});
  const Accel sse(input, {}, AccelSimd::kSse), avx2(input, {}, AccelSimd::kAvx2);
  ASSERT_EQ(avx2.stats().node_width, 8);
  int hits = 0, other_primitive = 0;
  for (int i = 0; i < 2000; ++i) {
    const Ray ray = random_ray(random);
    Hit a, b;
    const bool found = sse.intersect(ray, a);
    ASSERT_EQ(avx2.intersect(ray, b), found) << "ray " << i;
    ASSERT_EQ(avx2.occluded(ray), found) << "ray " << i;
    if (!found) continue;
    ++hits;
    EXPECT_EQ(a.t, b.t) << "ray " << i;
    if (a.primitive != b.primitive) {
      ++other_primitive;
      continue;
    }
    EXPECT_EQ(a.b1, b.b1) << "ray " << i;
    EXPECT_EQ(a.b2, b.b2) << "ray " << i;
  }
  EXPECT_GT(hits, 500);
  EXPECT_LE(other_primitive, 2);
}

// The parallel build (subtrees and triangle groups on a pool) gives the
// same structure as one thread: the same hits, bit for bit.
TEST_P(AccelPath, BuildThreadsDoNotChangeTheHits) {
  std::mt19937 random(12);
  AccelInput input;
  input.meshes.push_back(random_soup(9000, random));
  input.instances.push_back({});
  BvhBuildOptions two_threads;
  two_threads.threads = 2;
  const Accel serial(input, {}, GetParam()), parallel(input, two_threads, GetParam());
  EXPECT_EQ(serial.stats().nodes, parallel.stats().nodes);
  EXPECT_EQ(serial.stats().memory_bytes, parallel.stats().memory_bytes);
  int hits = 0;
  for (int i = 0; i < 400; ++i) {
    const Ray ray = random_ray(random);
    Hit a, b;
    ASSERT_EQ(serial.intersect(ray, a), parallel.intersect(ray, b)) << "ray " << i;
    hits += a.found();
    EXPECT_EQ(a.t, b.t) << "ray " << i;
    EXPECT_EQ(a.primitive, b.primitive) << "ray " << i;
    EXPECT_EQ(a.b1, b.b1) << "ray " << i;
  }
  EXPECT_GT(hits, 100);
}

TEST_P(AccelPath, SpheresMatchBruteForce) {
  std::mt19937 random(3);
  std::uniform_real_distribution<float> position(-5.0f, 5.0f), radius(0.05f, 0.6f);
  AccelInput input;
  SphereGeometry set;
  for (int i = 0; i < 300; ++i)
    set.spheres.push_back({position(random), position(random), position(random), radius(random)});
  input.sphere_sets.push_back(set);
  input.instances.push_back({GeometryKind::kSpheres, 0, Mat4::identity()});
  expect_matches_brute_force(input, 600, 4, GetParam());
}

TEST_P(AccelPath, InstancesShareAGeometryUnderTheirTransforms) {
  std::mt19937 random(5);
  AccelInput input;
  input.meshes.push_back(random_soup(200, random));
  input.sphere_sets.push_back({{{0, 0, 0, 1.0f}, {2, 0, 0, 0.5f}}});
  input.instances.push_back({GeometryKind::kTriangles, 0, Mat4::identity()});
  input.instances.push_back({GeometryKind::kTriangles, 0,
                             translate({3, 1, 0}) * rotate(40, {1, 2, 3}) * scale({0.5f, 2, 1})});
  input.instances.push_back(
      {GeometryKind::kTriangles, 0, translate({-4, 0, 2}) * scale({0.3f, 0.3f, 0.3f})});
  input.instances.push_back({GeometryKind::kSpheres, 0, translate({0, -3, 0}) * scale({2, 1, 1})});
  const Accel accel(input, {}, GetParam());
  EXPECT_EQ(accel.stats().instances, 4u);
  EXPECT_EQ(accel.stats().triangles, 200u);  // stored once
  expect_matches_brute_force(input, 800, 6, GetParam());
}

TEST_P(AccelPath, DegenerateTrianglesAreNeverHit) {
  AccelInput input;
  TriangleGeometry mesh;
  const float nan = std::nanf("");
  mesh.positions = {{0, 0, 0},           {1, 0, 0},          {2, 0, 0},       // collinear
                    {0, 0, 0},           {0, 0, 0},          {0, 0, 0},       // a point
                    {nan, 0, 0},         {0, 1, 0},          {1, 1, 0},       // NaN vertex
                    {-1e30f, -1e30f, 0}, {1e30f, -1e30f, 0}, {0, 1e30f, 0}};  // huge, valid
  mesh.triangles = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}, {0, 1, 99}, {9, 10, 11}};
  input.meshes.push_back(mesh);
  input.instances.push_back({});
  const Accel accel(input, {}, GetParam());
  EXPECT_EQ(accel.stats().triangles, 1u);
  Hit hit;
  // Along the collinear triangle, at the point: nothing degenerate is hit,
  // only the huge triangle in the plane z = 0.
  EXPECT_TRUE(accel.intersect({{0.5f, 0.5f, 5}, {0, 0, -1}}, hit));
  EXPECT_EQ(hit.primitive, 4u);
  EXPECT_NEAR(hit.t, 5.0f, 1e-5f);
  EXPECT_FALSE(accel.intersect({{0.5f, 0.5f, 5}, {0, 0, 1}}, hit));
}

TEST_P(AccelPath, NonFiniteAndZeroRaysHitNothing) {
  std::mt19937 random(7);
  AccelInput input;
  input.meshes.push_back(random_soup(100, random));
  input.instances.push_back({});
  input.instances.push_back({GeometryKind::kTriangles, 0, translate({0, 0, 1})});
  const Accel accel(input, {}, GetParam());
  const float nan = std::nanf("");
  const Ray rays[] = {{{nan, 0, 0}, {0, 0, -1}},        {{0, 0, 10}, {nan, 0, -1}},
                      {{0, 0, 10}, {0, 0, 0}},          {{kInfinity, 0, 0}, {-1, 0, 0}},
                      {{0, 0, 10}, {0, -kInfinity, 0}}, {{0, 0, 10}, {0, 0, -1}, nan, kInfinity}};
  for (const Ray& ray : rays) {
    Hit hit;
    EXPECT_FALSE(accel.intersect(ray, hit));
    EXPECT_FALSE(hit.found());
    EXPECT_FALSE(accel.occluded(ray));
  }
  // A singular instance matrix is dropped, not traced.
  input.instances.push_back({GeometryKind::kTriangles, 0, scale({0, 1, 1})});
  EXPECT_EQ(Accel(input, {}, GetParam()).stats().instances, 2u);
}

// A closed surface (a grid of triangles): rays aimed exactly at its
// vertices and edge midpoints never slip through.
TEST_P(AccelPath, WatertightAcrossSharedEdgesAndVertices) {
  constexpr int kGrid = 16;
  TriangleGeometry grid;
  for (int j = 0; j <= kGrid; ++j)
    for (int i = 0; i <= kGrid; ++i)
      grid.positions.push_back({static_cast<float>(i) / kGrid * 2 - 1,
                                static_cast<float>(j) / kGrid * 2 - 1,
                                0.1f * static_cast<float>((i * 7 + j * 3) % 5)});
  for (int j = 0; j < kGrid; ++j)
    for (int i = 0; i < kGrid; ++i) {
      const uint32_t a = static_cast<uint32_t>(j * (kGrid + 1) + i), b = a + 1, c = a + kGrid + 1,
                     d = c + 1;
      grid.triangles.push_back({a, b, d});
      grid.triangles.push_back({a, d, c});
    }
  AccelInput input;
  input.meshes.push_back(grid);
  input.instances.push_back({});
  const Accel accel(input, {}, GetParam());
  std::mt19937 random(8);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  int misses = 0;
  for (int j = 1; j < kGrid; ++j)
    for (int i = 1; i < kGrid; ++i) {
      const Vec3 vertex = grid.positions[static_cast<size_t>(j * (kGrid + 1) + i)];
      const Vec3 edge =
          (vertex + grid.positions[static_cast<size_t>(j * (kGrid + 1) + i + 1)]) * 0.5f;
      for (Vec3 target : {vertex, edge}) {
        const Vec3 origin{unit(random) * 3, unit(random) * 3, 3.0f};
        Hit hit;
        misses += !accel.intersect({origin, target - origin}, hit);
      }
    }
  EXPECT_EQ(misses, 0);
}

}  // namespace
}  // namespace candela::gi
