// Tessellation: every shape gives a valid mesh with unit normals, front
// faces where the scene format says, and the surface area of the exact shape.
#include "scene/tessellate.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/transform.hpp"
#include "geom/normals.hpp"

namespace candela::scene {
namespace {

Vec3 face_normal(const geom::Mesh& mesh, const geom::Triangle& t) {
  return geom::triangle_normal_counter_clockwise(mesh.positions[t[0]], mesh.positions[t[1]],
                                                 mesh.positions[t[2]]);
}

Vec3 centroid(const geom::Mesh& mesh, const geom::Triangle& t) {
  return (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0f;
}

void expect_well_formed(const geom::Mesh& mesh) {
  ASSERT_TRUE(geom::is_valid(mesh));
  ASSERT_FALSE(mesh.triangles.empty());
  for (Vec3 n : mesh.normals) EXPECT_NEAR(length(n), 1.0f, 1e-5f);
}

// A closed solid around `center`: every face points away from it (the
// solids here are convex), and every vertex normal agrees with its faces.
void expect_outward(const geom::Mesh& mesh, Vec3 center) {
  for (const geom::Triangle& t : mesh.triangles) {
    const Vec3 n = face_normal(mesh, t);
    EXPECT_GT(dot(n, centroid(mesh, t) - center), 0.0f);
    for (uint32_t i : t) EXPECT_GT(dot(n, mesh.normals[i]), 0.0f);
  }
}

TEST(Tessellate, SphereIsOutwardWithTheSphereArea) {
  const Sphere sphere{{1, 2, 3}, 2.0f, 4};
  const geom::Mesh mesh = tessellate(sphere);
  expect_well_formed(mesh);
  expect_outward(mesh, sphere.center);
  EXPECT_EQ(mesh.triangles.size(), 20u * 256u);
  for (Vec3 p : mesh.positions) EXPECT_NEAR(length(p - sphere.center), 2.0f, 1e-5f);
  EXPECT_NEAR(geom::surface_area(mesh), 4.0 * M_PI * 4.0, 0.01 * 4.0 * M_PI * 4.0);
}

TEST(Tessellate, BoxIsOutwardWithTheBoxArea) {
  const Box box{{-1, 0, 2}, {1, 3, 2.5f}, 3};
  const geom::Mesh mesh = tessellate(box);
  expect_well_formed(mesh);
  expect_outward(mesh, (box.min + box.max) * 0.5f);
  EXPECT_EQ(mesh.triangles.size(), 6u * 9u * 2u);
  EXPECT_NEAR(geom::surface_area(mesh), 2.0 * (2 * 3 + 2 * 0.5 + 3 * 0.5), 1e-4);
}

TEST(Tessellate, QuadFacesEdgeUCrossEdgeV) {
  const Quad quad{{0, 0, 0}, {2, 0, 0}, {0, 0, -1}, 4};  // a floor facing +y
  const geom::Mesh mesh = tessellate(quad);
  expect_well_formed(mesh);
  for (const geom::Triangle& t : mesh.triangles)
    EXPECT_NEAR(dot(face_normal(mesh, t), Vec3{0, 1, 0}), 1.0f, 1e-5f);
  EXPECT_NEAR(geom::surface_area(mesh), 2.0, 1e-5);
}

TEST(Tessellate, PlaneAndDiskFaceTheirNormal) {
  const Vec3 normal = geom::normalize_or_zero({1, 1, 0});
  const geom::Mesh plane = tessellate(Plane{{0, 1, 0}, {1, 1, 0}, 10.0f, 5});
  const geom::Mesh disk = tessellate(Disk{{0, 1, 0}, {1, 1, 0}, 2.0f, 64});
  for (const geom::Mesh* mesh : {&plane, &disk}) {
    expect_well_formed(*mesh);
    for (const geom::Triangle& t : mesh->triangles) {
      EXPECT_NEAR(dot(face_normal(*mesh, t), normal), 1.0f, 1e-4f);
      EXPECT_NEAR(dot(centroid(*mesh, t) - Vec3{0, 1, 0}, normal), 0.0f, 1e-4f);
    }
  }
  EXPECT_NEAR(geom::surface_area(plane), 100.0, 1e-3);
  EXPECT_NEAR(geom::surface_area(disk), M_PI * 4.0, 0.01 * M_PI * 4.0);
}

TEST(Tessellate, CappedCylinderIsOutwardWithTheCylinderArea) {
  const Cylinder cylinder{{0, 0, 0}, {0, 0, 3}, 1.0f, true, 128};
  const geom::Mesh mesh = tessellate(cylinder);
  expect_well_formed(mesh);
  expect_outward(mesh, {0, 0, 1.5f});
  const double exact = 2.0 * M_PI * 3.0 + 2.0 * M_PI;
  EXPECT_NEAR(geom::surface_area(mesh), exact, 0.01 * exact);
  Cylinder open = cylinder;
  open.capped = false;
  EXPECT_EQ(tessellate(open).triangles.size(), 2u * 128u);
}

TEST(Tessellate, BoundsFollowTheTransform) {
  const geom::Mesh mesh = tessellate(Box{});
  const Bounds bounds = transformed_bounds(mesh, translate({10, 0, 0}) * scale({2, 2, 2}));
  EXPECT_EQ(bounds.min, (Vec3{9, -1, -1}));
  EXPECT_EQ(bounds.max, (Vec3{11, 1, 1}));
}

}  // namespace
}  // namespace candela::scene
