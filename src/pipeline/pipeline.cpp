#include "pipeline/pipeline.hpp"

#include <array>
#include <cstdlib>
#include <vector>

#include "core/thread_pool.hpp"
#include "pipeline/assemble.hpp"
#include "pipeline/bin.hpp"
#include "pipeline/clip.hpp"
#include "pipeline/cull.hpp"
#include "pipeline/fragment.hpp"
#include "pipeline/raster.hpp"
#include "pipeline/setup.hpp"
#include "pipeline/vertex_stage.hpp"

namespace candela::pipeline {
namespace {

// What a queued scene was built for: if any of it changes, the scene is
// rasterized first (its tiles and clip rectangles refer to this layout).
struct FramebufferLayout {
  const void* pixels = nullptr;
  int width = 0, height = 0, row_length = 0;
  bool y_up = true;
  ColorFormat format = ColorFormat::kRgba8;
  const uint32_t* depth = nullptr;
  int depth_width = 0, depth_height = 0, depth_bits = 0;
  friend bool operator==(const FramebufferLayout&, const FramebufferLayout&) = default;
};

FramebufferLayout layout_of(const Framebuffer& f) {
  return {f.color.pixels, f.color.width,         f.color.height, f.color.row_length, f.color.y_up,
          f.color.format, f.depth.values.data(), f.depth.width,  f.depth.height,     f.depth.bits};
}

// Scenes hold at most this many triangles (about 12 MB) before they are
// rasterized, like llvmpipe's scene size limit.
constexpr size_t kSceneTriangleLimit = size_t{1} << 16;

// Per-draw constants the per-primitive loop needs.
struct DrawContext {
  const DrawState& state;
  WindowTransform window;
  ClipPlanes planes;
  std::array<DepthOffset, 3> offset;  // indexed by PolygonMode
  uint32_t state_index = 0;
  raster::PixelRect clip;
};

}  // namespace

struct Pipeline::Impl {
  explicit Impl(int threads) : pool(threads > 0 ? threads : default_thread_count()) {
    if (const char* batching_env = std::getenv("CANDELA_PIPELINE_BATCH"))
      batching = batching_env[0] != '0';
  }

  void bind(Framebuffer& framebuffer) {
    const FramebufferLayout layout = layout_of(framebuffer);
    if (target == &framebuffer && layout == target_layout) return;
    flush();
    target = &framebuffer;
    target_layout = layout;
    scene.reset(framebuffer.width(), framebuffer.height());
  }

  void flush() {
    if (scene.empty()) return;
    // A framebuffer that changed under a queued scene (which the contract
    // forbids) is not drawn into: its memory may be gone.
    if (target != nullptr && layout_of(*target) == target_layout)
      rasterize_scene(scene, *target, pool);
    scene.clear();
  }

  void draw_triangle(const DrawContext& draw, const AssembledTriangle& triangle);
  void fill_polygon(const DrawContext& draw, std::span<const WindowVertex> polygon,
                    PolygonMode mode);

  ThreadPool pool;
  Scene scene;
  Framebuffer* target = nullptr;
  FramebufferLayout target_layout;
  bool batching = true;
  std::vector<ClipSpaceVertex> vertices;
  std::vector<AssembledTriangle> triangles;
  std::vector<AssembledLine> lines;
};

void Pipeline::Impl::fill_polygon(const DrawContext& draw, std::span<const WindowVertex> polygon,
                                  PolygonMode mode) {
  const DepthOffset& offset = draw.offset[static_cast<size_t>(mode)];
  for (size_t k = 1; k + 1 < polygon.size(); ++k) {
    std::optional<SetupTriangle> setup =
        setup_window_triangle(polygon[0], polygon[k], polygon[k + 1], draw.clip, offset,
                              draw.state.shade_model == ShadeModel::kFlat);
    if (!setup) continue;
    setup->state = draw.state_index;
    scene.add_triangle(*setup);
  }
}

void Pipeline::Impl::draw_triangle(const DrawContext& draw, const AssembledTriangle& triangle) {
  const ClipSpaceVertex& a = vertices[triangle.vertices[0]];
  const ClipSpaceVertex& b = vertices[triangle.vertices[1]];
  const ClipSpaceVertex& c = vertices[triangle.vertices[2]];
  std::array<WindowVertex, ClippedPolygon::kCapacity> window;
  size_t count = 0;
  if (triangle_inside(a, b, c, draw.planes)) {
    window[0] = to_window(draw.window, a);
    window[1] = to_window(draw.window, b);
    window[2] = to_window(draw.window, c);
    count = 3;
  } else {
    ClippedPolygon clipped;
    if (!clip_triangle(a, b, c, draw.planes, clipped)) return;
    for (const ClipSpaceVertex& v : clipped.vertices()) window[count++] = to_window(draw.window, v);
  }
  const std::span<const WindowVertex> polygon(window.data(), count);
  const Facing facing = classify_facing(polygon, draw.state.cull);
  if (facing.culled) return;
  if (draw.state.shade_model == ShadeModel::kFlat) {
    const ClipSpaceVertex& provoking = vertices[triangle.provoking];
    const Vec4 color{provoking.varyings[kVaryingColor], provoking.varyings[kVaryingColor + 1],
                     provoking.varyings[kVaryingColor + 2], provoking.varyings[kVaryingColor + 3]};
    for (size_t i = 0; i < count; ++i) window[i].color = color;
  }
  const PolygonMode mode =
      facing.front ? draw.state.polygon_mode_front : draw.state.polygon_mode_back;
  switch (mode) {
    case PolygonMode::kFill:
      fill_polygon(draw, polygon, mode);
      break;
    case PolygonMode::kLine:
    case PolygonMode::kPoint:
      // Seam: polygon edges / vertices go to the line and point rasterizers
      // (not yet in this version).
      break;
  }
}

Pipeline::Pipeline(int thread_count) : impl_(std::make_unique<Impl>(thread_count)) {}
Pipeline::~Pipeline() = default;

int Pipeline::thread_count() const {
  return impl_->pool.thread_count();
}

void Pipeline::set_batching(bool enabled) {
  if (!enabled) impl_->flush();
  impl_->batching = enabled;
}

void Pipeline::draw(const DrawState& state, Primitive primitive,
                    std::span<const VertexInput> vertices, Framebuffer& framebuffer) {
  Impl& impl = *impl_;
  if (vertices.empty() || framebuffer.color.pixels == nullptr || framebuffer.width() <= 0 ||
      framebuffer.height() <= 0)
    return;
  impl.bind(framebuffer);
  run_vertex_stage(make_vertex_transform(state), vertices, impl.vertices);

  const FragmentState fragment = make_fragment_state(state, framebuffer);
  if (fragment.clip.empty()) return;
  DrawContext draw{
      state, make_window_transform(state.viewport), make_clip_planes(state), {}, 0, fragment.clip};
  for (PolygonMode mode : {PolygonMode::kPoint, PolygonMode::kLine, PolygonMode::kFill})
    draw.offset[static_cast<size_t>(mode)] =
        make_depth_offset(state.polygon_offset, mode, framebuffer.depth.bits);

  if (is_triangle_primitive(primitive)) {
    impl.triangles.clear();
    assemble_triangles(primitive, impl.vertices, impl.triangles);
    if (impl.triangles.empty()) return;
    if (impl.scene.triangle_count() + 2 * impl.triangles.size() > kSceneTriangleLimit) impl.flush();
    draw.state_index = impl.scene.add_state(fragment);
    for (const AssembledTriangle& triangle : impl.triangles) {
      impl.draw_triangle(draw, triangle);
      if (impl.scene.triangle_count() >= kSceneTriangleLimit) {
        impl.flush();
        draw.state_index = impl.scene.add_state(fragment);
      }
    }
  }
  // Seam: GL_POINTS and the line primitives go to the point and line
  // rasterizers (not yet in this version).
  if (!impl.batching) impl.flush();
}

void Pipeline::clear(const ClearRequest& request, Framebuffer& framebuffer) {
  impl_->bind(framebuffer);
  impl_->flush();
  clear_framebuffer(framebuffer, request);
}

void Pipeline::finish() {
  impl_->flush();
}

}  // namespace candela::pipeline
