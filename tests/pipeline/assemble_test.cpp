#include "pipeline/assemble.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace candela::pipeline {
namespace {

std::vector<ClipSpaceVertex> vertices(int count, std::vector<bool> edge_flags = {}) {
  std::vector<ClipSpaceVertex> v(static_cast<size_t>(count));
  for (size_t i = 0; i < edge_flags.size() && i < v.size(); ++i) v[i].edge_flag = edge_flags[i];
  return v;
}

std::vector<AssembledTriangle> triangles(Primitive primitive, int count,
                                         std::vector<bool> edge_flags = {}) {
  std::vector<AssembledTriangle> out;
  const std::vector<ClipSpaceVertex> v = vertices(count, edge_flags);
  assemble_triangles(primitive, v, out);
  return out;
}

using Indices = std::array<uint32_t, 3>;

TEST(AssembleTest, IndependentTrianglesDropIncompleteAndUseLastVertex) {
  const auto t = triangles(Primitive::kTriangles, 8);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].vertices, (Indices{0, 1, 2}));
  EXPECT_EQ(t[1].vertices, (Indices{3, 4, 5}));
  EXPECT_EQ(t[0].provoking, 2u);
  EXPECT_EQ(t[1].provoking, 5u);
  EXPECT_TRUE(triangles(Primitive::kTriangles, 2).empty());
}

TEST(AssembleTest, StripKeepsWindingAndProvokesWithThirdVertex) {
  const auto t = triangles(Primitive::kTriangleStrip, 5);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].vertices, (Indices{0, 1, 2}));
  EXPECT_EQ(t[1].vertices, (Indices{2, 1, 3}));
  EXPECT_EQ(t[2].vertices, (Indices{2, 3, 4}));
  for (size_t i = 0; i < t.size(); ++i) EXPECT_EQ(t[i].provoking, i + 2);
  for (const auto& tri : t) EXPECT_EQ(tri.boundary_edges, 0b111);
}

TEST(AssembleTest, FanSharesVertexZero) {
  const auto t = triangles(Primitive::kTriangleFan, 5);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[2].vertices, (Indices{0, 3, 4}));
  EXPECT_EQ(t[2].provoking, 4u);
}

TEST(AssembleTest, QuadsSplitAlongFirstToThirdDiagonal) {
  const auto t = triangles(Primitive::kQuads, 9);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0].vertices, (Indices{0, 1, 2}));
  EXPECT_EQ(t[1].vertices, (Indices{0, 2, 3}));
  EXPECT_EQ(t[2].vertices, (Indices{4, 5, 6}));
  EXPECT_EQ(t[3].vertices, (Indices{4, 6, 7}));
  EXPECT_EQ(t[0].provoking, 3u);
  EXPECT_EQ(t[1].provoking, 3u);
  EXPECT_EQ(t[3].provoking, 7u);
  // The diagonal 0–2 is no boundary edge: bit 2 of the first, bit 0 of the second.
  EXPECT_EQ(t[0].boundary_edges, 0b011);
  EXPECT_EQ(t[1].boundary_edges, 0b110);
}

TEST(AssembleTest, QuadsSplitAlongSecondToFourthDiagonalWhenAsked) {
  std::vector<AssembledTriangle> t;
  const std::vector<ClipSpaceVertex> v =
      vertices(9, {true, false, true, true, true, true, true, false});
  assemble_triangles(Primitive::kQuads, v, t, QuadSplit::kDiagonal13);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0].vertices, (Indices{0, 1, 3}));
  EXPECT_EQ(t[1].vertices, (Indices{1, 2, 3}));
  EXPECT_EQ(t[2].vertices, (Indices{4, 5, 7}));
  EXPECT_EQ(t[3].vertices, (Indices{5, 6, 7}));
  for (const auto& tri : t) EXPECT_EQ(tri.provoking, tri.vertices[2]);
  // Edges 0→1 (flag of 0) and 3→0 (flag of 3); 1→2 (flag of 1, off) and 2→3.
  EXPECT_EQ(t[0].boundary_edges, 0b101);
  EXPECT_EQ(t[1].boundary_edges, 0b010);
  // Second quad: vertex 7's flag is off, so its edge 7→4 is no boundary.
  EXPECT_EQ(t[2].boundary_edges, 0b001);
  EXPECT_EQ(t[3].boundary_edges, 0b011);
}

TEST(AssembleTest, StippleRestartsOncePerQuadAndPolygon) {
  const auto quads = triangles(Primitive::kQuads, 8);
  ASSERT_EQ(quads.size(), 4u);
  EXPECT_TRUE(quads[0].restart_stipple);
  EXPECT_FALSE(quads[1].restart_stipple);
  EXPECT_TRUE(quads[2].restart_stipple);
  EXPECT_FALSE(quads[3].restart_stipple);
  const auto polygon = triangles(Primitive::kPolygon, 5);
  ASSERT_EQ(polygon.size(), 3u);
  EXPECT_TRUE(polygon[0].restart_stipple);
  EXPECT_FALSE(polygon[1].restart_stipple);
  EXPECT_FALSE(polygon[2].restart_stipple);
  for (const auto& t : triangles(Primitive::kTriangles, 6)) EXPECT_TRUE(t.restart_stipple);
}

TEST(AssembleTest, QuadStripQuadsAndProvokingVertex) {
  const auto t = triangles(Primitive::kQuadStrip, 7);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0].vertices, (Indices{0, 1, 3}));
  EXPECT_EQ(t[1].vertices, (Indices{0, 3, 2}));
  EXPECT_EQ(t[2].vertices, (Indices{2, 3, 5}));
  EXPECT_EQ(t[3].vertices, (Indices{2, 5, 4}));
  EXPECT_EQ(t[0].provoking, 3u);
  EXPECT_EQ(t[3].provoking, 5u);
  EXPECT_TRUE(triangles(Primitive::kQuadStrip, 3).empty());
}

// kDiagonal13 for a quad strip: llvmpipe's draw-pipeline order, the quad
// (2, 0, 1, 3) split (2, 0, 3) + (0, 1, 3): the same diagonal and provoking
// vertex, outline edges 3 → 2, 2 → 0 (bits 2 and 0), then 0 → 1, 1 → 3, and
// one stipple restart per quad.
TEST(AssembleTest, QuadStripInDrawPipelineOrder) {
  std::vector<AssembledTriangle> t;
  assemble_triangles(Primitive::kQuadStrip, vertices(6, {}), t, QuadSplit::kDiagonal13);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0].vertices, (Indices{2, 0, 3}));
  EXPECT_EQ(t[1].vertices, (Indices{0, 1, 3}));
  EXPECT_EQ(t[2].vertices, (Indices{4, 2, 5}));
  EXPECT_EQ(t[3].vertices, (Indices{2, 3, 5}));
  EXPECT_EQ(t[0].boundary_edges, 0b101);
  EXPECT_EQ(t[1].boundary_edges, 0b011);
  EXPECT_EQ(t[0].provoking, 3u);
  EXPECT_EQ(t[1].provoking, 3u);
  EXPECT_EQ(t[3].provoking, 5u);
  EXPECT_TRUE(t[0].restart_stipple);
  EXPECT_FALSE(t[1].restart_stipple);
}

// kStripDiagonal: the quad (0, 1, 3, 2) split along 1–2, the diagonal of
// a triangle strip over the same vertices, (0, 1, 2) + (1, 3, 2): the
// winding, the provoking vertex (3) and the four outline edges stay the
// quad strip's; both triangles cover the same quad as the default split.
TEST(AssembleTest, QuadStripAlongTheTriangleStripDiagonal) {
  std::vector<AssembledTriangle> t;
  assemble_triangles(Primitive::kQuadStrip, vertices(6, {}), t, QuadSplit::kStripDiagonal);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0].vertices, (Indices{0, 1, 2}));
  EXPECT_EQ(t[1].vertices, (Indices{1, 3, 2}));
  EXPECT_EQ(t[2].vertices, (Indices{2, 3, 4}));
  EXPECT_EQ(t[3].vertices, (Indices{3, 5, 4}));
  EXPECT_EQ(t[0].boundary_edges, 0b101);  // 0 → 1 and 2 → 0
  EXPECT_EQ(t[1].boundary_edges, 0b011);  // 1 → 3 and 3 → 2
  for (const AssembledTriangle& triangle : t)
    EXPECT_EQ(triangle.provoking, triangle.vertices[0] < 2 ? 3u : 5u);
  EXPECT_TRUE(t[0].restart_stipple);
  EXPECT_FALSE(t[1].restart_stipple);
}

TEST(AssembleTest, PolygonIsAFanProvokedByTheFirstVertex) {
  const auto t = triangles(Primitive::kPolygon, 5);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].vertices, (Indices{0, 1, 2}));
  EXPECT_EQ(t[2].vertices, (Indices{0, 3, 4}));
  for (const auto& tri : t) EXPECT_EQ(tri.provoking, 0u);
  EXPECT_EQ(t[0].boundary_edges, 0b011);  // 0→1, 1→2
  EXPECT_EQ(t[1].boundary_edges, 0b010);  // 2→3 only
  EXPECT_EQ(t[2].boundary_edges, 0b110);  // 3→4, 4→0
  EXPECT_TRUE(triangles(Primitive::kPolygon, 2).empty());
}

TEST(AssembleTest, EdgeFlagsMarkBoundaryEdges) {
  // Vertex 1 starts a non-boundary edge (1→2).
  const auto t = triangles(Primitive::kTriangles, 3, {true, false, true});
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].boundary_edges, 0b101);
  const auto q = triangles(Primitive::kQuads, 4, {true, true, false, true});
  EXPECT_EQ(q[0].boundary_edges, 0b011);
  EXPECT_EQ(q[1].boundary_edges, 0b100);  // 2→3 flagged off, 3→0 on
  // Strips ignore edge flags.
  const auto s = triangles(Primitive::kTriangleStrip, 3, {false, false, false});
  EXPECT_EQ(s[0].boundary_edges, 0b111);
}

TEST(AssembleTest, NonTrianglePrimitivesGiveNoTriangles) {
  for (Primitive p :
       {Primitive::kPoints, Primitive::kLines, Primitive::kLineLoop, Primitive::kLineStrip})
    EXPECT_TRUE(triangles(p, 6).empty());
}

TEST(AssembleTest, Lines) {
  std::vector<AssembledLine> out;
  assemble_lines(Primitive::kLines, 5, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1].vertices, (std::array<uint32_t, 2>{2, 3}));
  EXPECT_EQ(out[1].provoking, 3u);
  EXPECT_TRUE(out[1].restart_stipple);
  out.clear();
  assemble_lines(Primitive::kLineStrip, 4, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[2].provoking, 3u);
  EXPECT_TRUE(out[0].restart_stipple);
  EXPECT_FALSE(out[1].restart_stipple);
  out.clear();
  assemble_lines(Primitive::kLineLoop, 3, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[2].vertices, (std::array<uint32_t, 2>{2, 0}));
  EXPECT_EQ(out[2].provoking, 0u);
  out.clear();
  assemble_lines(Primitive::kLineLoop, 1, out);
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace candela::pipeline
