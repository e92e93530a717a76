// The renderer every triangle in Candela goes through (DESIGN.md: vertex ►
// assemble ► clip ► cull ► setup ► bin ► raster ► fragment ► framebuffer).
// The stages, one file each, in order: vertex_stage.hpp, assemble.hpp,
// clip.hpp, cull.hpp, setup.hpp (with setup_line.hpp: lines and points as
// triangles), bin.hpp, raster.hpp, fragment.hpp (with fragment_depth.hpp
// and fragment_phong.hpp: per-fragment Phong shading), framebuffer.hpp;
// pipeline.cpp runs them. Points, lines and polygons in polygon mode
// POINT / LINE all end as set-up triangles, so there is one rasterizer.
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
#include "pipeline/pixel_image.hpp"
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

  // A pixel rectangle (pixel_image.hpp: glDrawPixels, glCopyPixels) with
  // the state's per-fragment operations; the image is kept until drawn.
  void draw_image(const DrawState& state, std::shared_ptr<const PixelImage> image,
                  Framebuffer& framebuffer);

  // glClear through the same queue as draws, so it lands in order.
  void clear(const ClearRequest& request, Framebuffer& framebuffer);

  // Work queued by draw() is complete and in the framebuffer after this
  // (glFinish, glReadPixels, OSMesa buffer access). Until then the
  // framebuffer passed to draw() must stay valid and keep its layout; a
  // different framebuffer (or layout) passed to draw() or clear() first
  // rasterizes what was queued for the old one.
  void finish();

  int thread_count() const;

  // Batching (the default): draws are set up and binned at once but
  // rasterized together at finish(), clear(), a framebuffer change or when
  // the scene is full, as llvmpipe's scenes. Off: every draw is rasterized
  // before draw() returns. CANDELA_PIPELINE_BATCH=0 turns it off too.
  void set_batching(bool enabled);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace candela::pipeline
