// The state one draw consumes: a plain snapshot the GL front end builds
// from its context (gl/ knows GL; pipeline/ knows only this struct). Every
// field is a value the spec defines; the comments name the GL call that sets it.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "core/mat.hpp"
#include "core/vec.hpp"
#include "pipeline/texture.hpp"
#include "pipeline/vertex.hpp"
#include "raster/cull.hpp"
#include "raster/depth.hpp"
#include "raster/pixel_rect.hpp"
#include "shade/lighting.hpp"

namespace candela::pipeline {

// GL_MAX_CLIP_PLANES: the spec asks for at least 6; Mesa offers 8, and so
// do we, so programs written against Mesa find the planes they use.
inline constexpr int kMaxClipPlanes = 8;

// glShadeModel. kPhong is Candela's GL_WIN_phong_shading (docs/extensions.md):
// with lighting on, the normal and eye position are interpolated and lit per
// fragment (fragment_phong.hpp); with lighting off it is kSmooth.
enum class ShadeModel : uint8_t { kFlat, kSmooth, kPhong };
enum class PolygonMode : uint8_t { kPoint, kLine, kFill };  // glPolygonMode

// The ten glBegin modes, with GL's enum values (GL_POINTS = 0 … GL_POLYGON = 9).
enum class Primitive : uint8_t {
  kPoints = 0,
  kLines = 1,
  kLineLoop = 2,
  kLineStrip = 3,
  kTriangles = 4,
  kTriangleStrip = 5,
  kTriangleFan = 6,
  kQuads = 7,
  kQuadStrip = 8,
  kPolygon = 9,
};

struct Viewport {  // glViewport, glDepthRange
  int x = 0, y = 0, width = 0, height = 0;
  double depth_near = 0.0, depth_far = 1.0;
};

struct PolygonOffset {  // glPolygonOffset and the three GL_POLYGON_OFFSET_* enables
  float factor = 0.0f, units = 0.0f;
  bool point = false, line = false, fill = false;
};

struct LineStipple {  // glLineStipple, GL_LINE_STIPPLE
  bool enabled = false;
  int factor = 1;
  uint16_t pattern = 0xFFFF;
};

struct PolygonStipple {  // glPolygonStipple, GL_POLYGON_STIPPLE
  bool enabled = false;
  std::array<uint32_t, 32> rows{};  // row r bit c (MSB first, as unpacked) = pixel (c, r) mod 32
};

// Which material terms the current colour replaces (glColorMaterial with
// GL_COLOR_MATERIAL enabled, spec §2.14.3).
struct ColorMaterial {
  bool ambient = false, diffuse = false, specular = false, emission = false;
  bool front = false, back = false;  // the faces it applies to
};

// The material with the terms colour material tracks replaced by `color`.
inline shade::Material with_color_material(const ColorMaterial& cm, shade::Material m, Vec4 color) {
  if (cm.ambient) m.ambient = color;
  if (cm.diffuse) m.diffuse = color;
  if (cm.specular) m.specular = color;
  if (cm.emission) m.emission = color;
  return m;
}

// The front and back materials one vertex is lit with.
struct VertexMaterial {
  shade::Material front;
  shade::Material back;
};

// GL_LIGHTING on: the vertex stage lights every vertex (spec §2.14) with the
// prepared lights (eye space) and replaces its colour; with two-sided
// lighting it also computes the back colour, chosen after facing (§2.14.1).
struct VertexLighting {
  bool enabled = false;
  shade::PreparedLighting prepared;
  bool normalize = false;       // GL_NORMALIZE
  bool rescale_normal = false;  // GL_RESCALE_NORMAL
  ColorMaterial color_material;
  // glMaterial between glBegin and glEnd (spec §2.6.3, §2.14.2) makes the
  // material a per-vertex attribute. Design: rather than split the draw at
  // each change (impossible inside a strip or fan without duplicating
  // vertices) or carry a whole Material in every VertexInput (a 4× larger
  // vertex for every draw), each VertexInput carries a 16-bit index into
  // this list of the materials the primitive used. Empty on the common path:
  // every vertex then uses prepared.front / prepared.back and the vertex
  // stage tests one size per vertex. Colour material still applies on top.
  // The list is owned by the GL front end and valid for the duration of
  // Pipeline::draw (the vertex stage runs inside it).
  std::span<const VertexMaterial> vertex_materials;
};

// glAlphaFunc with GL_ALPHA_TEST (spec §4.1.4): the fragment's alpha
// compared with the reference (clamped to [0, 1] by glAlphaFunc).
struct AlphaTest {
  bool enabled = false;
  raster::DepthFunc func = raster::DepthFunc::kAlways;
  float reference = 0.0f;
};

// glStencilOp's actions (§4.1.5), with GL 1.4's wrapping increments.
enum class StencilOp : uint8_t {
  kKeep,
  kZero,
  kReplace,
  kIncr,
  kDecr,
  kInvert,
  kIncrWrap,
  kDecrWrap
};

// glStencilFunc, glStencilOp, glStencilMask with GL_STENCIL_TEST (§4.1.5).
struct StencilTest {
  bool enabled = false;
  raster::DepthFunc func = raster::DepthFunc::kAlways;
  int reference = 0;  // clamped to [0, 2^bits − 1] when tested
  uint32_t value_mask = ~0u;
  uint32_t write_mask = ~0u;
  StencilOp fail = StencilOp::kKeep, depth_fail = StencilOp::kKeep, depth_pass = StencilOp::kKeep;
};

// glBlendFunc(Separate) factors (§4.1.8, table 4.2), glBlendEquation(Separate).
enum class BlendFactor : uint8_t {
  kZero,
  kOne,
  kSrcColor,
  kOneMinusSrcColor,
  kDstColor,
  kOneMinusDstColor,
  kSrcAlpha,
  kOneMinusSrcAlpha,
  kDstAlpha,
  kOneMinusDstAlpha,
  kConstantColor,
  kOneMinusConstantColor,
  kConstantAlpha,
  kOneMinusConstantAlpha,
  kSrcAlphaSaturate,
};
enum class BlendEquation : uint8_t { kAdd, kSubtract, kReverseSubtract, kMin, kMax };

struct Blend {
  bool enabled = false;  // GL_BLEND
  BlendFactor src_rgb = BlendFactor::kOne, dst_rgb = BlendFactor::kZero;
  BlendFactor src_alpha = BlendFactor::kOne, dst_alpha = BlendFactor::kZero;
  BlendEquation equation_rgb = BlendEquation::kAdd, equation_alpha = BlendEquation::kAdd;
  Vec4 color{0, 0, 0, 0};  // glBlendColor, clamped to [0, 1]
};

// glLogicOp with GL_COLOR_LOGIC_OP (§4.1.10). `op` is the GL enum minus
// GL_CLEAR (0 … 15), which is the operation's truth table: bit 0 gives the
// result where source and destination bits are 1 and 1, bit 1 where 1 and
// 0, bit 2 where 0 and 1, bit 3 where 0 and 0 (GL_COPY = 3 = 0b0011).
struct LogicOp {
  bool enabled = false;
  uint8_t op = 3;  // GL_COPY
};

// glFog with GL_FOG (spec §3.10): the fog factor f of the fragment's fog
// coordinate c — LINEAR (end − c) / (end − start), EXP e^(−density·c),
// EXP2 e^(−(density·c)²), clamped to [0, 1] — blends the colour towards
// the fog colour: C' = f·C + (1 − f)·C_fog (alpha unchanged).
enum class FogMode : uint8_t { kLinear, kExp, kExp2 };
struct Fog {
  bool enabled = false;
  FogMode mode = FogMode::kExp;
  float density = 1.0f, start = 0.0f, end = 1.0f;
  Vec4 color{0, 0, 0, 0};
  bool from_fog_coord = false;  // GL_FOG_COORD_SRC = GL_FOG_COORD; else |z_eye|
};

// Multisampling state (§3.2.1, §4.1.3): GL_MULTISAMPLE (rasterize at the
// sample positions; off, every sample takes the pixel centre's coverage),
// GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, and
// GL_SAMPLE_COVERAGE with glSampleCoverage's value and invert flag.
struct Multisample {
  bool enabled = true;
  bool alpha_to_coverage = false;
  bool alpha_to_one = false;
  bool sample_coverage = false;
  float coverage_value = 1.0f;
  bool coverage_invert = false;
};

struct DrawState {
  // Vertex stage.
  Mat4 modelview = Mat4::identity();
  Mat4 projection = Mat4::identity();
  std::array<Vec4, kMaxClipPlanes> clip_planes{};  // eye-space planes (glClipPlane)
  uint32_t clip_plane_enabled = 0;                 // bit i: GL_CLIP_PLANEi
  VertexLighting lighting;                         // GL_LIGHTING and its state

  // Primitive assembly and rasterization.
  Viewport viewport;
  ShadeModel shade_model = ShadeModel::kSmooth;
  PolygonMode polygon_mode_front = PolygonMode::kFill;
  PolygonMode polygon_mode_back = PolygonMode::kFill;
  raster::CullState cull;  // GL_CULL_FACE, glCullFace, glFrontFace
  PolygonOffset polygon_offset;
  float point_size = 1.0f;      // glPointSize
  float line_width = 1.0f;      // glLineWidth
  bool point_smooth = false;    // GL_POINT_SMOOTH: antialiased points (smooth_coverage.hpp)
  bool line_smooth = false;     // GL_LINE_SMOOTH: antialiased lines
  bool polygon_smooth = false;  // GL_POLYGON_SMOOTH: antialiased filled polygons
  Multisample multisample;      // used when the framebuffer has samples (multisample.hpp)
  LineStipple line_stipple;
  PolygonStipple polygon_stipple;
  bool from_display_list = false;  // the draw replays a display list (assemble.hpp QuadSplit)
  // A glEvalMesh2(GL_FILL) row: its quad strip is filled split along the
  // triangle-strip diagonal (assemble.hpp QuadSplit::kStripDiagonal).
  bool evaluator_mesh = false;

  // Texturing (§3.8): the units in order, each applied to the previous
  // one's result (§3.8.15); coordinate generation and the texture matrix
  // run in the vertex stage. All off for window-space draws (bitmaps, pixel
  // rectangles).
  std::array<TextureUnit, kMaxTextureUnits> textures{};

  Fog fog;  // §3.10, applied to the fragment's colour before §4.1

  // Per-fragment operations (spec §4.1), in order.
  bool scissor_enabled = false;
  raster::PixelRect scissor;  // window coordinates
  bool depth_test_enabled = false;
  raster::DepthFunc depth_func = raster::DepthFunc::kLess;
  bool depth_mask = true;
  AlphaTest alpha_test;  // applied before the stencil and depth tests
  StencilTest stencil;
  Blend blend;
  LogicOp logic_op;  // replaces blending when enabled (§4.1.10)
  std::array<bool, 4> color_mask{true, true, true, true};
  bool dither = true;             // GL_DITHER (§4.1.9), for buffers that honour it
  bool framebuffer_srgb = false;  // GL_FRAMEBUFFER_SRGB, for sRGB-capable buffers
};

// §3.9: with separate specular lighting and texturing, the secondary colour
// is added to the textured colour (the colour sum), so it travels apart
// from the colour (vertex.hpp kVaryingSecondary).
inline bool colour_sum_after_texturing(const DrawState& state) {
  if (!state.lighting.enabled || !state.lighting.prepared.model.separate_specular) return false;
  for (const TextureUnit& unit : state.textures)
    if (unit.enabled()) return true;
  return false;
}

}  // namespace candela::pipeline
