// Helpers shared by the pipeline tests: an RGBA8 (or any format) colour
// target the test owns, a depth buffer, and vertices in window-like units.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "pipeline/draw_state.hpp"
#include "pipeline/framebuffer.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/vertex.hpp"

namespace candela::pipeline::testing {

struct TestTarget {
  std::vector<unsigned char> memory;
  Framebuffer framebuffer;

  TestTarget(int width, int height, int depth_bits = 0, ColorFormat format = ColorFormat::kRgba8,
             int row_length = 0, bool y_up = true) {
    const int stride = row_length > 0 ? row_length : width;
    memory.assign(static_cast<size_t>(stride) * static_cast<size_t>(height) *
                      static_cast<size_t>(bytes_per_pixel(format)),
                  0);
    framebuffer.color = {memory.data(), width, height, row_length, y_up, format};
    framebuffer.depth.width = width;
    framebuffer.depth.height = height;
    framebuffer.depth.bits = depth_bits;
    if (depth_bits > 0)
      framebuffer.depth.values.assign(static_cast<size_t>(width) * static_cast<size_t>(height),
                                      depth_bits >= 32 ? 0xFFFFFFFFu : (1u << depth_bits) - 1u);
  }
  Vec4 color(int x, int y) const { return read_color(framebuffer.color, x, y); }
  uint32_t depth(int x, int y) const {
    return framebuffer.depth.values[static_cast<size_t>(y * framebuffer.depth.width + x)];
  }
  // Red channel as 0..255 of pixel (x, y).
  int red(int x, int y) const { return static_cast<int>(color(x, y).x * 255.0f + 0.5f); }
  bool lit(int x, int y) const { return color(x, y) != Vec4{0, 0, 0, 0}; }
};

// A DrawState whose projection maps window coordinates (0..width, 0..height)
// straight to the viewport: glOrtho(0, w, 0, h, -1, 1).
inline DrawState window_state(int width, int height) {
  DrawState state;
  state.viewport = {0, 0, width, height, 0.0, 1.0};
  Mat4 p = Mat4::identity();
  p(0, 0) = 2.0f / static_cast<float>(width);
  p(1, 1) = 2.0f / static_cast<float>(height);
  p(0, 3) = -1.0f;
  p(1, 3) = -1.0f;
  state.projection = p;
  return state;
}

inline VertexInput vertex(float x, float y, float z = 0.0f, Vec4 color = {1, 1, 1, 1}) {
  VertexInput v;
  v.position = {x, y, z, 1.0f};
  v.color = color;
  return v;
}

inline void draw(Pipeline& pipeline, const DrawState& state, Primitive primitive,
                 const std::vector<VertexInput>& vertices, TestTarget& target) {
  pipeline.draw(state, primitive, vertices, target.framebuffer);
  pipeline.finish();
}

}  // namespace candela::pipeline::testing
