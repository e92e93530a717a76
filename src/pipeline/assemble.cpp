#include "pipeline/assemble.hpp"

namespace candela::pipeline {
namespace {

uint8_t flag_bit(const ClipSpaceVertex& v, int bit) {
  return v.edge_flag ? static_cast<uint8_t>(1u << bit) : uint8_t{0};
}

void assemble_quads(std::span<const ClipSpaceVertex> v, QuadSplit split,
                    std::vector<AssembledTriangle>& out) {
  for (uint32_t i = 0; i + 3 < v.size(); i += 4) {
    const uint32_t last = i + 3;
    if (split == QuadSplit::kDiagonal02) {
      out.push_back({{i, i + 1, i + 2},
                     last,
                     static_cast<uint8_t>(flag_bit(v[i], 0) | flag_bit(v[i + 1], 1))});
      out.push_back({{i, i + 2, i + 3},
                     last,
                     static_cast<uint8_t>(flag_bit(v[i + 2], 1) | flag_bit(v[i + 3], 2)),
                     false});
    } else {
      out.push_back({{i, i + 1, i + 3},
                     last,
                     static_cast<uint8_t>(flag_bit(v[i], 0) | flag_bit(v[i + 3], 2))});
      out.push_back({{i + 1, i + 2, i + 3},
                     last,
                     static_cast<uint8_t>(flag_bit(v[i + 1], 0) | flag_bit(v[i + 2], 1)),
                     false});
    }
  }
}

void assemble_polygon(std::span<const ClipSpaceVertex> v, std::vector<AssembledTriangle>& out) {
  const auto n = static_cast<uint32_t>(v.size());
  if (n < 3) return;
  for (uint32_t i = 0; i + 2 < n; ++i) {
    uint8_t edges = flag_bit(v[i + 1], 1);
    if (i == 0) edges |= flag_bit(v[0], 0);
    if (i + 3 == n) edges |= flag_bit(v[n - 1], 2);
    out.push_back({{0, i + 1, i + 2}, 0, edges, i == 0});
  }
}

}  // namespace

bool is_triangle_primitive(Primitive primitive) {
  return static_cast<int>(primitive) >= static_cast<int>(Primitive::kTriangles);
}

bool is_line_primitive(Primitive primitive) {
  return primitive == Primitive::kLines || primitive == Primitive::kLineLoop ||
         primitive == Primitive::kLineStrip;
}

void assemble_triangles(Primitive primitive, std::span<const ClipSpaceVertex> v,
                        std::vector<AssembledTriangle>& out, QuadSplit quad_split) {
  const auto n = static_cast<uint32_t>(v.size());
  switch (primitive) {
    case Primitive::kTriangles:
      for (uint32_t i = 0; i + 2 < n; i += 3)
        out.push_back({{i, i + 1, i + 2},
                       i + 2,
                       static_cast<uint8_t>(flag_bit(v[i], 0) | flag_bit(v[i + 1], 1) |
                                            flag_bit(v[i + 2], 2))});
      break;
    case Primitive::kTriangleStrip:
      for (uint32_t i = 0; i + 2 < n; ++i) {
        if (i % 2 == 0)
          out.push_back({{i, i + 1, i + 2}, i + 2, 0b111});
        else
          out.push_back({{i + 1, i, i + 2}, i + 2, 0b111});
      }
      break;
    case Primitive::kTriangleFan:
      for (uint32_t i = 0; i + 2 < n; ++i) out.push_back({{0, i + 1, i + 2}, i + 2, 0b111});
      break;
    case Primitive::kQuads:
      assemble_quads(v, quad_split, out);
      break;
    case Primitive::kQuadStrip:
      for (uint32_t i = 0; i + 3 < n; i += 2) {
        const uint32_t a = i, b = i + 1, c = i + 3, d = i + 2;
        if (quad_split == QuadSplit::kDiagonal13) {
          // Mesa's draw pipeline (assemble.hpp): the quad (d, a, b, c), split
          // (d, a, c) + (a, b, c): the same diagonal, but its outline edges
          // come d → a after c → d, then a → b, b → c, and the stipple
          // restarts once per quad.
          out.push_back({{d, a, c}, c, 0b101});
          out.push_back({{a, b, c}, c, 0b011, false});
        } else if (quad_split == QuadSplit::kStripDiagonal) {
          out.push_back({{a, b, d}, c, 0b101});
          out.push_back({{b, c, d}, c, 0b011, false});
        } else {
          out.push_back({{a, b, c}, c, 0b011});
          out.push_back({{a, c, d}, c, 0b110});
        }
      }
      break;
    case Primitive::kPolygon:
      assemble_polygon(v, out);
      break;
    default:
      break;
  }
}

void assemble_lines(Primitive primitive, uint32_t n, std::vector<AssembledLine>& out) {
  switch (primitive) {
    case Primitive::kLines:
      for (uint32_t i = 0; i + 1 < n; i += 2) out.push_back({{i, i + 1}, i + 1, true});
      break;
    case Primitive::kLineStrip:
    case Primitive::kLineLoop:
      for (uint32_t i = 0; i + 1 < n; ++i) out.push_back({{i, i + 1}, i + 1, i == 0});
      if (primitive == Primitive::kLineLoop && n >= 2) out.push_back({{n - 1, 0}, 0, false});
      break;
    default:
      break;
  }
}

}  // namespace candela::pipeline
