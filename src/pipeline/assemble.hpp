// Stage 2: primitive assembly.
//
// Consumes: a glBegin mode and the number of vertices the draw has (plus each
//   vertex's edge flag, for the modes the flags apply to).
// Produces: index lists in submission order: triangles (with the provoking
//   vertex for flat shading and which of their edges are polygon boundary
//   edges, for glPolygonMode LINE / POINT), lines (with the provoking vertex
//   and where the line stipple restarts) and points. Incomplete primitives
//   are dropped (spec §2.6.1).
//
// Decomposition (OpenGL 2.1 §2.6.1; the diagonals as Mesa llvmpipe draws
// them, checked with an OSMesa probe of smoothly shaded quads):
//   triangles  (3i, 3i+1, 3i+2)
//   strip      (i, i+1, i+2), odd i as (i+1, i, i+2) to keep one winding
//   fan        (0, i+1, i+2)
//   quads      (4i, 4i+1, 4i+2) and (4i, 4i+2, 4i+3): diagonal 4i–4i+2, or
//              (4i, 4i+1, 4i+3) and (4i+1, 4i+2, 4i+3): diagonal 4i+1–4i+3
//              (QuadSplit below says when llvmpipe uses which)
//   quad strip a=2i, b=2i+1, c=2i+3, d=2i+2 as (a, b, c), (a, c, d), or
//              (a, b, d), (b, c, d) (QuadSplit::kStripDiagonal)
//   polygon    the fan (0, i+1, i+2)
// Interior diagonals are never boundary edges; edge flags (glEdgeFlag) mark
// the others for independent triangles, quads and polygons; strips and fans
// have every outer edge flagged (§2.6.2).
//
// Provoking vertex (spec 2.1 tables 2.11 and 2.12, 1-based there, 0-based here;
// the same in llvmpipe, checked by probe):
//   lines 2i+1, line strip i+1, line loop i+1 and 0 for the closing segment,
//   independent triangles 3i+2, strip and fan i+2, quads 4i+3,
//   quad strip 2i+3, polygon 0.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "pipeline/draw_state.hpp"
#include "pipeline/vertex.hpp"

namespace candela::pipeline {

struct AssembledTriangle {
  std::array<uint32_t, 3> vertices{};
  uint32_t provoking = 0;
  // Bit i: the edge from vertices[i] to vertices[(i + 1) % 3] is a boundary
  // edge of the GL primitive (drawn in polygon mode LINE); in polygon mode
  // POINT, vertex i is drawn when bit i is set.
  uint8_t boundary_edges = 0b111;
  // The line stipple restarts at this triangle's outline (polygon mode LINE):
  // false only for the later triangles of one quad or polygon, as Mesa's
  // draw_pt_decompose sets DRAW_PIPE_RESET_STIPPLE.
  bool restart_stipple = true;
};

struct AssembledLine {
  std::array<uint32_t, 2> vertices{};
  uint32_t provoking = 0;
  bool restart_stipple = false;  // first segment of a glBegin/glEnd or of GL_LINES pair
};

bool is_triangle_primitive(Primitive primitive);  // triangles, strips, fans, quads, polygons
bool is_line_primitive(Primitive primitive);      // lines, strips, loops

// The diagonal GL_QUADS are split along. llvmpipe (OSMesa probe, smoothly
// shaded quads) draws a quad along 0–2 when the draw goes straight to its
// rasterizer, and along 1–3 when the draw goes through Mesa's draw pipeline
// (draw_pt_decompose: (0,1,3), (1,2,3)): when any vertex of the draw needs
// clipping (every quad of that draw, inside or not), a polygon mode is not
// FILL, or polygon stipple is on; and always for quads replayed from a
// display list (Mesa compiles them into triangles split the same way).
// Quad strips (diagonal 2i–2i+3) and polygons (fan) fill the same in all
// paths; for quad strips kDiagonal13 selects the draw pipeline's vertex order
// (quad (2i+2, 2i, 2i+1, 2i+3)), which decides the order of outline edges,
// and so which edge wins where the edges of an edge-on quad overlap.
// kStripDiagonal (quad strips only) splits along 2i+1–2i+2 instead, the
// diagonal a triangle strip over the same vertices has: Mesa draws the rows
// of glEvalMesh2(GL_FILL) as triangle strips, Candela as the spec's quad
// strips (provoking vertex and outline as a quad strip's), split the same.
enum class QuadSplit { kDiagonal02, kDiagonal13, kStripDiagonal };

// Appends the triangles of `primitive` over vertices [0, vertices.size()).
void assemble_triangles(Primitive primitive, std::span<const ClipSpaceVertex> vertices,
                        std::vector<AssembledTriangle>& output,
                        QuadSplit quad_split = QuadSplit::kDiagonal02);

void assemble_lines(Primitive primitive, uint32_t vertex_count, std::vector<AssembledLine>& output);

}  // namespace candela::pipeline
