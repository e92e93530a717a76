// The subdivided sphere: counts per level, vertices on the sphere, outward
// counter-clockwise faces, a closed consistently oriented surface, welded
// vertices, and the area converging to 4π.
#include "geom/sphere.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <tuple>
#include <utility>

#include "geom/normals.hpp"

namespace candela::geom {
namespace {

constexpr SphereBase kBases[] = {SphereBase::kTetrahedron, SphereBase::kOctahedron,
                                 SphereBase::kIcosahedron};

size_t base_faces(SphereBase base) {
  return base == SphereBase::kTetrahedron ? 4 : (base == SphereBase::kOctahedron ? 8 : 20);
}

Mesh sphere(SphereBase base, int level, SphereNormals normals) {
  Result<Mesh> mesh = subdivide_sphere(base, level, normals);
  EXPECT_TRUE(mesh.ok()) << mesh.error();
  return mesh.ok() ? mesh.value() : Mesh{};
}

TEST(SubdivideSphere, CountsGrowByFourPerLevel) {
  for (SphereBase base : kBases) {
    for (int level = 0; level <= 5; ++level) {
      const size_t faces = base_faces(base) << (2 * level);  // F0 · 4^k
      const Mesh smooth = sphere(base, level, SphereNormals::kSmooth);
      EXPECT_EQ(smooth.triangles.size(), faces);
      EXPECT_EQ(smooth.positions.size(), 2 + faces / 2);  // Euler: V − E + F = 2, E = 3F/2
      const Mesh flat = sphere(base, level, SphereNormals::kFlat);
      EXPECT_EQ(flat.triangles.size(), faces);
      EXPECT_EQ(flat.positions.size(), 3 * faces);
      EXPECT_TRUE(is_valid(smooth));
      EXPECT_TRUE(is_valid(flat));
    }
  }
}

TEST(SubdivideSphere, EveryVertexIsOnTheUnitSphereWithTheExactNormal) {
  for (SphereBase base : kBases) {
    const Mesh mesh = sphere(base, 4, SphereNormals::kSmooth);
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
      EXPECT_NEAR(length(mesh.positions[i]), 1.0f, 1e-6f);
      EXPECT_EQ(mesh.normals[i], mesh.positions[i]);
    }
  }
}

TEST(SubdivideSphere, FacesAreCounterClockwiseSeenFromOutside) {
  for (SphereBase base : kBases) {
    for (int level : {0, 1, 3}) {
      const Mesh mesh = sphere(base, level, SphereNormals::kSmooth);
      for (const Triangle& t : mesh.triangles) {
        const Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
        // Seen from outside (the centroid direction), (b − a) × (c − a) faces the viewer.
        EXPECT_GT(dot(cross(b - a, c - a), a + b + c), 0.0f);
      }
    }
  }
}

TEST(SubdivideSphere, FlatNormalsAreTheOutwardFaceNormals) {
  for (SphereBase base : kBases) {
    const Mesh mesh = sphere(base, 2, SphereNormals::kFlat);
    for (const Triangle& t : mesh.triangles) {
      const Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
      const Vec3 expected = normalize(cross(b - a, c - a));
      for (uint32_t index : t) {
        EXPECT_NEAR(length(mesh.normals[index] - expected), 0.0f, 1e-6f);
        EXPECT_NEAR(length(mesh.normals[index]), 1.0f, 1e-6f);
      }
      EXPECT_GT(dot(expected, a + b + c), 0.0f);  // outward
    }
  }
}

TEST(SubdivideSphere, ClosedSurfaceWithConsistentOrientation) {
  // Every directed edge once and its reverse once: closed, no T-junctions
  // (so midpoints are shared), and neighbours agree on the orientation.
  for (SphereBase base : kBases) {
    const Mesh mesh = sphere(base, 3, SphereNormals::kSmooth);
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (const Triangle& t : mesh.triangles) {
      for (int i = 0; i < 3; ++i) ++directed[{t[i], t[(i + 1) % 3]}];
    }
    for (const auto& [edge, count] : directed) {
      EXPECT_EQ(count, 1);
      EXPECT_EQ(directed.count({edge.second, edge.first}), 1u);
    }
  }
}

TEST(SubdivideSphere, WeldedVerticesAreNotDuplicated) {
  for (SphereBase base : kBases) {
    const Mesh mesh = sphere(base, 4, SphereNormals::kSmooth);
    std::set<std::tuple<float, float, float>> distinct;
    for (Vec3 p : mesh.positions) distinct.insert({p.x, p.y, p.z});
    EXPECT_EQ(distinct.size(), mesh.positions.size());
  }
}

TEST(SubdivideSphere, AreaConvergesToFourPiQuadratically) {
  const double four_pi = 4.0 * std::numbers::pi;
  for (SphereBase base : kBases) {
    double previous_error = four_pi;
    for (int level = 0; level <= 6; ++level) {
      const double error = four_pi - surface_area(sphere(base, level, SphereNormals::kSmooth));
      EXPECT_GT(error, 0.0);  // an inscribed polyhedron has less area
      EXPECT_LT(error, previous_error);
      // Halving the edges quarters the error: the ratio tends to 4.
      if (level >= 4) {  // the tetrahedron's uneven triangles settle last
        EXPECT_NEAR(previous_error / error, 4.0, 0.3) << "level " << level;
      }
      previous_error = error;
    }
    EXPECT_LT(previous_error / four_pi, 2e-3);
  }
}

TEST(SubdivideSphere, LevelZeroIsTheBaseSolid) {
  const Mesh tetra = sphere(SphereBase::kTetrahedron, 0, SphereNormals::kSmooth);
  EXPECT_EQ(tetra.positions.size(), 4u);
  // The regular tetrahedron's vertices: pairwise dot product −1/3.
  EXPECT_NEAR(dot(tetra.positions[0], tetra.positions[1]), -1.0f / 3.0f, 1e-6f);
  const Mesh octa = sphere(SphereBase::kOctahedron, 0, SphereNormals::kSmooth);
  EXPECT_NEAR(surface_area(octa), 4.0 * std::sqrt(3.0), 1e-5);  // 8 · (√3/4)·(√2)²
}

TEST(SubdivideSphere, AbsurdLevelsAreErrors) {
  EXPECT_FALSE(subdivide_sphere(SphereBase::kIcosahedron, -1, SphereNormals::kSmooth).ok());
  EXPECT_FALSE(subdivide_sphere(SphereBase::kIcosahedron, kMaxSphereSubdivisionLevel + 1,
                                SphereNormals::kFlat)
                   .ok());
  EXPECT_FALSE(subdivide_sphere(SphereBase::kTetrahedron, 1 << 30, SphereNormals::kFlat).ok());
}

}  // namespace
}  // namespace candela::geom
