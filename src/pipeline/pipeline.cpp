#include "pipeline/pipeline.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "core/thread_pool.hpp"
#include "pipeline/assemble.hpp"
#include "pipeline/bin.hpp"
#include "pipeline/clip.hpp"
#include "pipeline/cull.hpp"
#include "pipeline/fragment.hpp"
#include "pipeline/fragment_phong.hpp"
#include "pipeline/fragment_texture.hpp"
#include "pipeline/multisample.hpp"
#include "pipeline/raster.hpp"
#include "pipeline/setup.hpp"
#include "pipeline/setup_line.hpp"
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
  const SampleBuffers* samples = nullptr;
  int sample_count = 0;
  friend bool operator==(const FramebufferLayout&, const FramebufferLayout&) = default;
};

FramebufferLayout layout_of(const Framebuffer& f) {
  return {f.color.pixels,        f.color.width, f.color.height,
          f.color.row_length,    f.color.y_up,  f.color.format,
          f.depth.values.data(), f.depth.width, f.depth.height,
          f.depth.bits,          f.samples,     f.samples ? f.samples->samples() : 0};
}

// Scenes hold at most this many set-up triangles (about 0.5 MB, so a scene
// is still in cache when its tiles are rasterized) before they are
// rasterized, like llvmpipe's scene size limit. Measured with
// bench/pipeline_bench (20000 6-pixel triangles, 512×512, 2 threads): 2048
// gives ~2.7 M triangles/s, 16384 ~1.9 M, 65536 ~1.5 M.
constexpr size_t kSceneTriangleLimit = 2048;

// The space llvmpipe's line set-up sees (setup_line.hpp): GL window
// coordinates (false) or rows from the top (true). Chosen by OSMesa probe.
constexpr bool kLineSpaceYDown = true;

// The line stipple position (§3.4.2): fragments counted along the major
// axis since the last reset. A segment of major-axis length L advances it by
// ceil(L), the steps its pattern loop took (what llvmpipe's strips show).
struct LineStippleCounter {
  float counter = 0;
};

// Per-draw constants the per-primitive loop needs.
struct DrawContext {
  const DrawState& state;
  WindowTransform window;
  ClipPlanes planes;
  std::array<DepthOffset, 3> offset;  // indexed by PolygonMode
  const FragmentState& fragment;
  raster::PixelRect clip;
  LineSetupOptions line;
  bool outlines = false;                 // some polygon mode is LINE or POINT: track edge flags
  bool outline_in_vertex_order = false;  // GL_POLYGON: see outline_polygon
  bool phong = false;                    // filled polygons are lit per fragment
  uint32_t texture_units = 0;            // bit i: texture unit i is enabled
  // The textured triangles' plane slots: the units, and kSecondaryPlanes
  // when the colour sum comes after texturing (fragment_texture.hpp).
  uint32_t plane_slots = 0;
};

Vec4 color_of(const ClipSpaceVertex& v, int first = kVaryingColor) {
  return {v.varyings[static_cast<size_t>(first)], v.varyings[static_cast<size_t>(first + 1)],
          v.varyings[static_cast<size_t>(first + 2)], v.varyings[static_cast<size_t>(first + 3)]};
}

bool two_sided_lighting(const DrawState& state) {
  return state.lighting.enabled && state.lighting.prepared.model.two_sided;
}

WindowVertex lerp_window(const WindowVertex& a, const WindowVertex& b, float t) {
  WindowVertex r;
  r.x = a.x + (b.x - a.x) * t;
  r.y = a.y + (b.y - a.y) * t;
  r.line_y = a.line_y + (b.line_y - a.line_y) * t;
  r.z = a.z + (b.z - a.z) * t;
  r.inverse_w = a.inverse_w + (b.inverse_w - a.inverse_w) * t;
  r.color = lerp(a.color, b.color, t);
  r.fog = a.fog + (b.fog - a.fog) * t;
  return r;
}

// The "on" runs of the stipple pattern along a segment, as window-space
// sub-segments (Mesa's draw module splits stippled lines the same way), in
// order; `emit(a, b)` draws one.
template <class Emit>
void stipple_segment(const LineStipple& stipple, LineStippleCounter& counter, const WindowVertex& a,
                     const WindowVertex& b, Emit&& emit) {
  // In the line set-up's space, as Mesa's draw module (draw_pipe_stipple)
  // splits the line after its y-flipped viewport transformation.
  const float length = std::max(std::abs(b.x - a.x), std::abs(b.line_y - a.line_y));
  if (!(length < 65536.0f)) return;  // NaN or beyond the guard band
  const int factor = std::clamp(stipple.factor, 1, 256);
  auto on = [&](int i) {
    const int bit = (static_cast<int>(counter.counter) + i) / factor & 15;
    return ((stipple.pattern >> bit) & 1u) != 0;
  };
  bool state = false;
  float start = 0;
  for (int i = 0; static_cast<float>(i) < length; ++i) {
    const bool bit = on(i);
    if (bit == state) continue;
    if (state && start != static_cast<float>(i))
      emit(lerp_window(a, b, start / length), lerp_window(a, b, static_cast<float>(i) / length));
    else if (!state)
      start = static_cast<float>(i);
    state = bit;
  }
  if (state && start < length) emit(lerp_window(a, b, start / length), b);
  counter.counter += std::ceil(length);  // one per step taken (matches llvmpipe strips)
}

// The texture coordinate planes of a line from `p` to `q` with
// coordinates `a` and `b`: the line set-up's own planes (setup_line.hpp,
// smooth, as colours are interpolated along a line), one unit at a time
// through the colour channels. A plane along the whole segment also serves
// its stippled pieces (the coordinates are linear along the line).
TexturedTriangle line_texture_planes(const DrawContext& draw, WindowVertex p, WindowVertex q,
                                     const TextureVertex& a, const TextureVertex& b) {
  TexturedTriangle planes;
  LineSetupOptions options = draw.line;
  options.flat = false;
  std::array<SetupTriangle, 2> quad;
  for (uint32_t bits = draw.plane_slots; bits != 0; bits &= bits - 1) {
    const auto unit = static_cast<size_t>(std::countr_zero(bits));
    p.color = a[unit];
    q.color = b[unit];
    if (setup_window_line(p, q, options, draw.clip, {}, quad) > 0)
      planes.over_w[unit] = quad[0].color_over_w;
  }
  return planes;
}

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
    scene.reset(framebuffer.width(), framebuffer.height(),
                framebuffer.samples != nullptr && framebuffer.samples->active());
  }

  void flush() {
    state_in_scene = kNoState;
    phong_lighting_in_scene = kNoState;
    if (scene.empty()) return;
    // A framebuffer that changed under a queued scene (which the contract
    // forbids) is not drawn into: its memory may be gone.
    if (target != nullptr && layout_of(*target) == target_layout)
      rasterize_scene(scene, *target, pool);
    scene.clear();
  }

  void draw_triangle(const DrawContext& draw, const AssembledTriangle& triangle);
  void fill_polygon(const DrawContext& draw, std::span<const WindowVertex> polygon,
                    PolygonMode mode, const PhongVertex* phong, const TextureVertex* textures,
                    bool back_material);
  void outline_polygon(const DrawContext& draw, std::span<const WindowVertex> polygon,
                       std::span<const bool> boundary, PolygonMode mode,
                       const TextureVertex* textures);
  // Queues the quads of a line or point, with texture planes when textured
  // and the region whose coverage trims them when antialiased.
  void add_quads(const DrawContext& draw, std::span<const SetupTriangle> quads,
                 const std::optional<TexturedTriangle>& textured,
                 const SmoothShape* smooth = nullptr) {
    if (!textured && !smooth) return add(draw, quads);
    for (const SetupTriangle& quad : quads)
      add_with_planes(draw, quad, nullptr, textured ? &*textured : nullptr, smooth);
  }
  // One segment of a line (or of a polygon outline) and one point, aliased
  // or, under GL_LINE_SMOOTH / GL_POINT_SMOOTH, as a quad a little larger
  // than the segment's rectangle or the point's disc (smooth_coverage.hpp)
  // that the coverage trims.
  void add_segment(const DrawContext& draw, const WindowVertex& from, const WindowVertex& to,
                   const std::optional<TexturedTriangle>& textured);
  void add_point(const DrawContext& draw, const WindowVertex& p,
                 const std::optional<TexturedTriangle>& textured);
  void draw_line(const DrawContext& draw, const ClipSpaceVertex& a, const ClipSpaceVertex& b,
                 const Vec4* flat_color, float z_offset, LineStippleCounter* stipple_counter);
  void draw_point(const DrawContext& draw, const ClipSpaceVertex& v, float z_offset);

  void draw_triangles(const DrawContext& draw, Primitive primitive);

  // Phong shading: the varyings of a vertex clipping made from `triangle`.
  PhongVertex clipped_phong_vertex(const ClipSpaceVertex& v, const AssembledTriangle& triangle) {
    const std::array<uint32_t, 3>& index = triangle.vertices;
    return phong_varyings_at(
        v.position,
        {vertices[index[0]].position, vertices[index[1]].position, vertices[index[2]].position},
        {&phong_vertices[index[0]], &phong_vertices[index[1]], &phong_vertices[index[2]]});
  }
  void draw_lines(const DrawContext& draw, Primitive primitive);

  // Queues set-up triangles with the draw's fragment state, which enters the
  // scene with the draw's first triangle (draws that produce nothing add
  // nothing); a full scene is rasterized first.
  void add(const DrawContext& draw, std::span<const SetupTriangle> setups) {
    for (SetupTriangle t : setups) {
      if (scene.triangle_count() >= kSceneTriangleLimit) flush();
      if (state_in_scene == kNoState) state_in_scene = scene.add_state(draw.fragment);
      t.state = state_in_scene;
      scene.add_triangle(t);
    }
  }

  // The same for a triangle lit per fragment or textured, with its planes
  // (either may be null); the draw's lighting enters the scene with its
  // first Phong triangle.
  void add_with_planes(const DrawContext& draw, SetupTriangle setup, PhongTriangle* phong,
                       const TexturedTriangle* textured, const SmoothShape* smooth = nullptr) {
    if (scene.triangle_count() >= kSceneTriangleLimit) flush();
    if (state_in_scene == kNoState) state_in_scene = scene.add_state(draw.fragment);
    setup.state = state_in_scene;
    if (phong) {
      if (phong_lighting_in_scene == kNoState)
        phong_lighting_in_scene = scene.add_phong_lighting(phong_lighting);
      phong->lighting = phong_lighting_in_scene;
      setup.phong = scene.add_phong_triangle(*phong);
    }
    if (textured) setup.texture = scene.add_textured_triangle(*textured);
    if (smooth) setup.smooth = scene.add_smooth_shape(*smooth);
    scene.add_triangle(setup);
  }

  static constexpr uint32_t kNoState = ~uint32_t{0};
  ThreadPool pool;
  Scene scene;
  uint32_t state_in_scene = kNoState;           // the current draw's state in the scene
  uint32_t phong_lighting_in_scene = kNoState;  // and its Phong lighting
  PhongLighting phong_lighting;                 // the current draw's, when Phong
  LineStippleCounter stipple;
  Framebuffer* target = nullptr;
  FramebufferLayout target_layout;
  bool batching = true;
  std::vector<ClipSpaceVertex> vertices;
  std::vector<PhongVertex> phong_vertices;  // Phong draws: vertices[i]'s varyings
  std::vector<AssembledTriangle> triangles;
  std::vector<AssembledLine> lines;
};

// `phong` (null unless draw.phong): the Phong varyings of each polygon
// vertex; `textures` (null unless the draw is textured): their texture
// coordinates.
void Pipeline::Impl::fill_polygon(const DrawContext& draw, std::span<const WindowVertex> polygon,
                                  PolygonMode mode, const PhongVertex* phong,
                                  const TextureVertex* textures, bool back_material) {
  const DepthOffset& offset = draw.offset[static_cast<size_t>(mode)];
  const bool smooth = draw.state.polygon_smooth && !draw.fragment.multisample;
  // Coverage away from the pixel centres reaches a pixel beyond their box.
  const int margin = smooth || draw.fragment.multisample ? 1 : 0;
  for (size_t k = 1; k + 1 < polygon.size(); ++k) {
    std::optional<SetupTriangle> setup =
        setup_window_triangle(polygon[0], polygon[k], polygon[k + 1], draw.clip, offset,
                              draw.state.shade_model == ShadeModel::kFlat, margin);
    if (!setup) continue;
    // GL_POLYGON_SMOOTH: the widened triangle, trimmed by its coverage.
    std::optional<SmoothShape> coverage;
    if (smooth) coverage = widen_for_polygon_smooth(setup->edges);
    if (!phong && !textures && !smooth) {
      add(draw, {&*setup, 1});
      continue;
    }
    const std::array<const WindowVertex*, 3> corners{&polygon[0], &polygon[k], &polygon[k + 1]};
    std::optional<PhongTriangle> lit;
    if (phong)
      lit = setup_phong_triangle(corners, {&phong[0], &phong[k], &phong[k + 1]}, back_material);
    std::optional<TexturedTriangle> textured;
    if (textures)
      textured = setup_textured_triangle(corners, {&textures[0], &textures[k], &textures[k + 1]},
                                         draw.plane_slots);
    add_with_planes(draw, *setup, lit ? &*lit : nullptr, textured ? &*textured : nullptr,
                    coverage ? &*coverage : nullptr);
  }
}

void Pipeline::Impl::draw_line(const DrawContext& draw, const ClipSpaceVertex& a,
                               const ClipSpaceVertex& b, const Vec4* flat_color, float z_offset,
                               LineStippleCounter* stipple_counter) {
  const std::optional<std::array<ClipSpaceVertex, 2>> clipped =
      raster::clip_segment_homogeneous(a, b, draw.planes.span());
  if (!clipped) return;
  WindowVertex p = to_window(draw.window, (*clipped)[0]);
  WindowVertex q = to_window(draw.window, (*clipped)[1]);
  p.z += z_offset;
  q.z += z_offset;
  if (flat_color) p.color = q.color = *flat_color;
  std::optional<TexturedTriangle> textured;
  if (draw.texture_units != 0)
    textured = line_texture_planes(draw, p, q, texture_vertex_of((*clipped)[0]),
                                   texture_vertex_of((*clipped)[1]));
  auto emit = [&](const WindowVertex& from, const WindowVertex& to) {
    add_segment(draw, from, to, textured);
  };
  if (draw.state.line_stipple.enabled && stipple_counter)
    stipple_segment(draw.state.line_stipple, *stipple_counter, p, q, emit);
  else
    emit(p, q);
}

void Pipeline::Impl::draw_point(const DrawContext& draw, const ClipSpaceVertex& v, float z_offset) {
  // §2.12: a point is clipped by its position only (wide points are kept
  // whole while their centre is inside).
  if (!raster::clip_point_homogeneous(v.position, draw.planes.span())) return;
  WindowVertex p = to_window(draw.window, v);
  p.z += z_offset;
  std::optional<TexturedTriangle> textured;
  if (draw.texture_units != 0)
    textured = constant_textured_triangle(texture_vertex_of(v), 1.0f, draw.plane_slots);
  add_point(draw, p, textured);
}

void Pipeline::Impl::add_point(const DrawContext& draw, const WindowVertex& p,
                               const std::optional<TexturedTriangle>& textured) {
  std::array<SetupTriangle, 2> quad;
  const float size = draw.state.point_size;
  const bool multisample = draw.fragment.multisample;
  if (!draw.state.point_smooth && !multisample) {
    const int count = setup_window_point(p, size, draw.clip, {}, quad);
    return add_quads(draw, {quad.data(), static_cast<size_t>(count)}, textured);
  }
  // The region's bounding square plus a margin for the square's snapping:
  // the disc, or under multisampling without GL_POINT_SMOOTH the square
  // (§3.3.3), which the samples then test.
  const SmoothShape region{false, !draw.state.point_smooth, {p.x, p.y}, {}, 0.5f * size};
  const int count = setup_window_point(p, size + 3.0f, draw.clip, {}, quad);
  add_quads(draw, {quad.data(), static_cast<size_t>(count)}, textured, &region);
}

void Pipeline::Impl::add_segment(const DrawContext& draw, const WindowVertex& from,
                                 const WindowVertex& to,
                                 const std::optional<TexturedTriangle>& textured) {
  std::array<SetupTriangle, 2> quad;
  if (!draw.state.line_smooth && !draw.fragment.multisample) {
    const int count = setup_window_line(from, to, draw.line, draw.clip, {}, quad);
    return add_quads(draw, {quad.data(), static_cast<size_t>(count)}, textured);
  }
  const float length = std::hypot(to.x - from.x, to.y - from.y);
  if (!(length > 0.0f) || !std::isfinite(length)) return;  // no area: no fragments
  // The line set-up's quad (an x- or y-major parallelogram) around the
  // rectangle: √2 times as wide (its height across the major axis is at
  // most that) plus a margin, and 1.5 pixels longer at each end.
  // The rectangle is the region of smooth and of multisampled lines alike.
  const SmoothShape rectangle{
      true, false, {from.x, from.y}, {to.x, to.y}, 0.5f * draw.state.line_width};
  LineSetupOptions options = draw.line;
  options.width = draw.state.line_width * 1.4143f + 3.0f;
  const float extend = 1.5f / length;
  const int count =
      setup_window_line(lerp_window(from, to, -extend), lerp_window(from, to, 1.0f + extend),
                        options, draw.clip, {}, quad);
  add_quads(draw, {quad.data(), static_cast<size_t>(count)}, textured, &rectangle);
}

// Polygon mode LINE / POINT (§3.5.4): the boundary edges of the clipped
// polygon (edge flags, clip_triangle_with_edges) or their start vertices,
// through the line and point rasterizers, with the polygon's offset (its
// slope) and, when flat, its provoking colour (already in the vertices).
void Pipeline::Impl::outline_polygon(const DrawContext& draw, std::span<const WindowVertex> polygon,
                                     std::span<const bool> boundary, PolygonMode mode,
                                     const TextureVertex* textures) {
  float z_offset = 0;
  const DepthOffset& offset = draw.offset[static_cast<size_t>(mode)];
  if (offset.enabled && polygon.size() >= 3) {
    const PlaneGradient z =
        plane_through({Vec2d{polygon[0].x, polygon[0].y}, Vec2d{polygon[1].x, polygon[1].y},
                       Vec2d{polygon[2].x, polygon[2].y}},
                      {polygon[0].z, polygon[1].z, polygon[2].z});
    z_offset =
        static_cast<float>(std::max(std::abs(z.dx), std::abs(z.dy)) * offset.factor + offset.units);
  }
  // The edge order decides the stipple phase, which continues from edge to
  // edge and from triangle to triangle of one GL primitive (draw_triangle
  // resets it). llvmpipe (OSMesa probe of a stippled outline) goes around a
  // GL_POLYGON in vertex order, 0 → 1, 1 → 2 …; every other primitive's
  // triangles go through draw_unfilled, which takes edge 2 → 0 first.
  const size_t n = polygon.size();
  const size_t first = draw.outline_in_vertex_order ? 0 : n - 1;
  for (size_t k = 0; k < n; ++k) {
    const size_t i = (first + k) % n;
    if (!boundary[i]) continue;
    WindowVertex from = polygon[i];
    from.z += z_offset;
    std::optional<TexturedTriangle> textured;
    if (mode == PolygonMode::kPoint) {
      if (textures) textured = constant_textured_triangle(textures[i], 1.0f, draw.plane_slots);
      add_point(draw, from, textured);
    } else {
      WindowVertex to = polygon[(i + 1) % n];
      to.z += z_offset;
      if (textures)
        textured = line_texture_planes(draw, from, to, textures[i], textures[(i + 1) % n]);
      auto emit = [&](const WindowVertex& p, const WindowVertex& q) {
        add_segment(draw, p, q, textured);
      };
      if (draw.state.line_stipple.enabled)
        stipple_segment(draw.state.line_stipple, stipple, from, to, emit);
      else
        emit(from, to);
    }
  }
}

void Pipeline::Impl::draw_triangle(const DrawContext& draw, const AssembledTriangle& triangle) {
  const ClipSpaceVertex& a = vertices[triangle.vertices[0]];
  const ClipSpaceVertex& b = vertices[triangle.vertices[1]];
  const ClipSpaceVertex& c = vertices[triangle.vertices[2]];
  std::array<WindowVertex, ClippedPolygon::kCapacity> window;
  std::array<bool, ClippedPolygon::kCapacity> boundary{};
  // Two-sided lighting: each vertex's back colour, selected after facing.
  const bool two_sided = two_sided_lighting(draw.state);
  std::array<Vec4, ClippedPolygon::kCapacity> back{};
  // Phong shading: each vertex's per-fragment lighting varyings.
  std::array<PhongVertex, ClippedPolygon::kCapacity> phong;
  // Texturing: each vertex's texture coordinates (clipping interpolated them).
  const bool textured = draw.texture_units != 0;
  std::array<TextureVertex, ClippedPolygon::kCapacity> textures;
  // The colour sum after texturing: each vertex's back secondary colour.
  const bool back_secondary = two_sided && (draw.plane_slots & kSecondaryPlanes) != 0;
  std::array<Vec4, ClippedPolygon::kCapacity> back_secondaries{};
  size_t count = 0;
  if (triangle_inside(a, b, c, draw.planes)) {
    window[0] = to_window(draw.window, a);
    window[1] = to_window(draw.window, b);
    window[2] = to_window(draw.window, c);
    if (two_sided) {
      back[0] = color_of(a, kVaryingBackColor);
      back[1] = color_of(b, kVaryingBackColor);
      back[2] = color_of(c, kVaryingBackColor);
    }
    if (draw.phong) {
      phong[0] = phong_vertices[triangle.vertices[0]];
      phong[1] = phong_vertices[triangle.vertices[1]];
      phong[2] = phong_vertices[triangle.vertices[2]];
    }
    if (textured) {
      textures[0] = texture_vertex_of(a);
      textures[1] = texture_vertex_of(b);
      textures[2] = texture_vertex_of(c);
    }
    if (back_secondary) {
      back_secondaries[0] = texture_vertex_of(a, true)[kSecondarySlot];
      back_secondaries[1] = texture_vertex_of(b, true)[kSecondarySlot];
      back_secondaries[2] = texture_vertex_of(c, true)[kSecondarySlot];
    }
    for (size_t i = 0; i < 3; ++i) boundary[i] = (triangle.boundary_edges >> i) & 1u;
    count = 3;
  } else if (draw.outlines) {
    std::array<ClipSpaceVertex, 3> flagged{a, b, c};
    for (size_t i = 0; i < 3; ++i) flagged[i].edge_flag = (triangle.boundary_edges >> i) & 1u;
    ClippedPolygon clipped;
    if (!clip_triangle_with_edges(flagged, draw.planes, clipped)) return;
    for (const ClipSpaceVertex& v : clipped.vertices()) {
      boundary[count] = v.edge_flag;
      back[count] = color_of(v, kVaryingBackColor);
      if (draw.phong) phong[count] = clipped_phong_vertex(v, triangle);
      if (textured) textures[count] = texture_vertex_of(v);
      if (back_secondary) back_secondaries[count] = texture_vertex_of(v, true)[kSecondarySlot];
      window[count++] = to_window(draw.window, v);
    }
  } else {
    ClippedPolygon clipped;
    if (!clip_triangle(a, b, c, draw.planes, clipped)) return;
    for (const ClipSpaceVertex& v : clipped.vertices()) {
      back[count] = color_of(v, kVaryingBackColor);
      if (draw.phong) phong[count] = clipped_phong_vertex(v, triangle);
      if (textured) textures[count] = texture_vertex_of(v);
      if (back_secondary) back_secondaries[count] = texture_vertex_of(v, true)[kSecondarySlot];
      window[count++] = to_window(draw.window, v);
    }
  }
  const std::span<const WindowVertex> polygon(window.data(), count);
  const Facing facing = classify_facing(polygon, draw.state.cull);
  if (facing.culled) return;
  // §2.14.1: a back-facing polygon takes the back colours under two-sided
  // lighting (flat: the provoking vertex's back colour).
  const bool use_back = two_sided && !facing.front;
  if (use_back)
    for (size_t i = 0; i < count; ++i) window[i].color = back[i];
  if (use_back && back_secondary)
    for (size_t i = 0; i < count; ++i) textures[i][kSecondarySlot] = back_secondaries[i];
  if (draw.state.shade_model == ShadeModel::kFlat) {
    const ClipSpaceVertex& provoking = vertices[triangle.provoking];
    const Vec4 color = color_of(provoking, use_back ? kVaryingBackColor : kVaryingColor);
    for (size_t i = 0; i < count; ++i) window[i].color = color;
    if (textured) {
      const Vec4 secondary = texture_vertex_of(provoking, use_back)[kSecondarySlot];
      for (size_t i = 0; i < count; ++i) textures[i][kSecondarySlot] = secondary;
    }
  }
  const PolygonMode mode =
      facing.front ? draw.state.polygon_mode_front : draw.state.polygon_mode_back;
  if (mode == PolygonMode::kFill) {
    fill_polygon(draw, polygon, mode, draw.phong ? phong.data() : nullptr,
                 textured ? textures.data() : nullptr, use_back);
  } else {
    if (triangle.restart_stipple) stipple = {};
    outline_polygon(draw, polygon, {boundary.data(), count}, mode,
                    textured ? textures.data() : nullptr);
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

// assemble.hpp QuadSplit: which diagonal llvmpipe would split this draw's
// quads along.
static QuadSplit quad_split_for(const DrawContext& draw,
                                std::span<const ClipSpaceVertex> vertices) {
  if (draw.state.from_display_list || draw.outlines || draw.state.polygon_stipple.enabled)
    return QuadSplit::kDiagonal13;
  for (const ClipSpaceVertex& v : vertices)
    if (raster::clip_outcode(v.position, draw.planes.span()) != 0) return QuadSplit::kDiagonal13;
  return QuadSplit::kDiagonal02;
}

void Pipeline::Impl::draw_triangles(const DrawContext& draw, Primitive primitive) {
  triangles.clear();
  QuadSplit split = QuadSplit::kDiagonal02;
  if (primitive == Primitive::kQuads) split = quad_split_for(draw, vertices);
  if (primitive == Primitive::kQuadStrip && draw.state.evaluator_mesh)
    split = QuadSplit::kStripDiagonal;
  // Outlined quad strips: llvmpipe's draw pipeline order (assemble.hpp).
  if (primitive == Primitive::kQuadStrip && draw.outlines) split = QuadSplit::kDiagonal13;
  assemble_triangles(primitive, vertices, triangles, split);
  for (const AssembledTriangle& triangle : triangles) draw_triangle(draw, triangle);
}

void Pipeline::Impl::draw_lines(const DrawContext& draw, Primitive primitive) {
  lines.clear();
  assemble_lines(primitive, static_cast<uint32_t>(vertices.size()), lines);
  const bool flat = draw.state.shade_model == ShadeModel::kFlat;
  for (const AssembledLine& line : lines) {
    if (line.restart_stipple) stipple = {};
    const Vec4 color = color_of(vertices[line.provoking]);
    draw_line(draw, vertices[line.vertices[0]], vertices[line.vertices[1]], flat ? &color : nullptr,
              0.0f, &stipple);
  }
}

void Pipeline::draw(const DrawState& state, Primitive primitive,
                    std::span<const VertexInput> vertices, Framebuffer& framebuffer) {
  Impl& impl = *impl_;
  if (vertices.empty() || framebuffer.color.pixels == nullptr || framebuffer.width() <= 0 ||
      framebuffer.height() <= 0)
    return;
  impl.bind(framebuffer);
  const FragmentState fragment = make_fragment_state(state, framebuffer);
  if (fragment.clip.empty()) return;
  const bool outlines = state.polygon_mode_front != PolygonMode::kFill ||
                        state.polygon_mode_back != PolygonMode::kFill;
  const bool triangles = is_triangle_primitive(primitive);
  const VertexTransform transform = make_vertex_transform(state, triangles && !outlines);
  run_vertex_stage(transform, vertices, impl.vertices);
  if (transform.phong && triangles) {
    run_phong_vertex_stage(transform, vertices, impl.phong_vertices);
    impl.phong_lighting = make_phong_lighting(state.lighting);
  }

  const LineSetupOptions line_options{state.line_width, state.shade_model == ShadeModel::kFlat,
                                      kLineSpaceYDown, framebuffer.height()};
  WindowTransform window = make_window_transform(state.viewport);
  if (kLineSpaceYDown) {
    window.line_scale_y = -window.scale_y;
    window.line_offset_y = static_cast<float>(framebuffer.height()) - window.offset_y;
  }
  DrawContext draw{state,
                   window,
                   make_clip_planes(state),
                   {},
                   fragment,
                   fragment.clip,
                   line_options,
                   outlines,
                   primitive == Primitive::kPolygon,
                   transform.phong && triangles,
                   fragment.texturing ? fragment.texturing->enabled_units : 0u};
  draw.plane_slots =
      draw.texture_units | (fragment.colour_sum_after_texturing ? kSecondaryPlanes : 0u);
  for (PolygonMode mode : {PolygonMode::kPoint, PolygonMode::kLine, PolygonMode::kFill})
    draw.offset[static_cast<size_t>(mode)] =
        make_depth_offset(state.polygon_offset, mode, framebuffer.depth.bits);

  impl.state_in_scene = Impl::kNoState;  // the state enters with the first triangle
  impl.phong_lighting_in_scene = Impl::kNoState;
  if (triangles) {
    impl.draw_triangles(draw, primitive);
  } else if (primitive == Primitive::kPoints) {
    for (const ClipSpaceVertex& v : impl.vertices) impl.draw_point(draw, v, 0.0f);
  } else {
    impl.draw_lines(draw, primitive);
  }
  if (!impl.batching) impl.flush();
}

void Pipeline::draw_image(const DrawState& state, std::shared_ptr<const PixelImage> image,
                          Framebuffer& framebuffer) {
  Impl& impl = *impl_;
  if (!image || image->colors == nullptr || image->columns.empty() || image->rows.empty() ||
      framebuffer.color.pixels == nullptr || framebuffer.width() <= 0 || framebuffer.height() <= 0)
    return;
  impl.bind(framebuffer);
  const FragmentState fragment = make_fragment_state(state, framebuffer, /*general=*/true);
  if (fragment.clip.empty()) return;
  SetupTriangle shared;
  shared.z_origin = image->depth;
  shared.inverse_w = constant_plane(1.0f);
  shared.fog_over_w = constant_plane(image->fog);
  const auto x0 = static_cast<float>(image->x0), x1 = static_cast<float>(image->x1());
  const auto y0 = static_cast<float>(image->y0), y1 = static_cast<float>(image->y1());
  // Corners on pixel boundaries: no centre lies on an edge.
  std::array<SetupTriangle, 2> setups;
  int count = 0;
  for (const auto& t : {std::array<Vec2, 3>{Vec2{x0, y0}, Vec2{x1, y0}, Vec2{x1, y1}},
                        std::array<Vec2, 3>{Vec2{x0, y0}, Vec2{x1, y1}, Vec2{x0, y1}}}) {
    std::optional<raster::TriangleSetup> edges =
        raster::setup_triangle(t[0], t[1], t[2], fragment.clip);
    if (!edges) continue;
    setups[static_cast<size_t>(count)] = shared;
    setups[static_cast<size_t>(count++)].edges = *edges;
  }
  if (count == 0) return;
  if (impl.scene.triangle_count() + 2 >= kSceneTriangleLimit) impl.flush();
  const uint32_t state_index = impl.scene.add_state(fragment);
  const uint32_t image_index = impl.scene.add_image(std::move(image));
  impl.state_in_scene = Impl::kNoState;  // the next draw brings its own
  for (int i = 0; i < count; ++i) {
    SetupTriangle& t = setups[static_cast<size_t>(i)];
    t.state = state_index;
    t.image = image_index;
    impl.scene.add_triangle(t);
  }
  if (!impl.batching) impl.flush();
}

void Pipeline::clear(const ClearRequest& request, Framebuffer& framebuffer) {
  impl_->bind(framebuffer);
  impl_->flush();
  if (framebuffer.samples != nullptr)
    clear_samples(*framebuffer.samples, framebuffer, request);
  else
    clear_framebuffer(framebuffer, request);
}

void Pipeline::finish() {
  impl_->flush();
}

}  // namespace candela::pipeline
