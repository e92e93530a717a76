// The renderer every triangle in Candela goes through (DESIGN.md: vertex ►
// assemble ► clip ► cull ► setup ► bin ► raster ► fragment ► framebuffer).
//
// Consumes: a DrawState snapshot, a primitive type with its vertices
// (VertexInput, object space), and the framebuffer to draw into.
// Produces: fragments written into the framebuffer, in primitive order per
// pixel, identical whatever the number of threads.
#pragma once

#include <memory>
#include <span>

#include "pipeline/draw_state.hpp"
#include "pipeline/framebuffer.hpp"
#include "pipeline/vertex.hpp"

namespace candela::pipeline {

class Pipeline {
 public:
  // `thread_count` workers rasterize tiles (default: CANDELA_THREADS / all cores).
  explicit Pipeline(int thread_count = 0);
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  // Draws `vertices` as `primitive` (glBegin/glEnd semantics: incomplete
  // primitives are dropped, e.g. a trailing vertex of GL_LINES).
  void draw(const DrawState& state, Primitive primitive, std::span<const VertexInput> vertices,
            Framebuffer& framebuffer);

  // glClear through the same queue as draws, so it lands in order.
  void clear(const ClearRequest& request, Framebuffer& framebuffer);

  // Work queued by draw() is complete and in the framebuffer after this
  // (glFinish, glReadPixels, OSMesa buffer access).
  void finish();

  int thread_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace candela::pipeline
