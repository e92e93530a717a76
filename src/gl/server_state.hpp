// The GL server state, grouped as glPushAttrib groups it (spec §6.1.14,
// table 6.x "attribute" column), so glPushAttrib / glPopAttrib copy whole
// structs. Initial values are the spec's (tables 6.5–6.32).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/mat.hpp"
#include "core/vec.hpp"
#include "gl/gl_headers.hpp"
#include "gl/pixel_transfer_state.hpp"
#include "gl/texture_state.hpp"
#include "pipeline/draw_state.hpp"
#include "pipeline/vertex.hpp"
#include "shade/material.hpp"

namespace candela::gl {

inline constexpr int kMaxModelviewStackDepth = 32;   // Mesa's MAX_MODELVIEW_STACK_DEPTH
inline constexpr int kMaxProjectionStackDepth = 32;  // Mesa's MAX_PROJECTION_STACK_DEPTH
inline constexpr int kMaxTextureStackDepth = 10;     // Mesa's MAX_TEXTURE_STACK_DEPTH
inline constexpr int kMaxAttribStackDepth = 16;      // Mesa's MAX_ATTRIB_STACK_DEPTH
inline constexpr int kMaxClientAttribStackDepth = 16;
inline constexpr int kMaxListNesting = 64;      // Mesa's MAX_LIST_NESTING
inline constexpr int kMaxViewportSize = 16384;  // Mesa's MAX_VIEWPORT_WIDTH/HEIGHT

inline constexpr std::array<uint32_t, 32> kSolidStipple = [] {
  std::array<uint32_t, 32> rows{};
  rows.fill(0xFFFFFFFFu);
  return rows;
}();

// GL_CURRENT_BIT: the current vertex attributes (spec §2.7).
struct CurrentState {
  Vec4 color{1, 1, 1, 1};
  Vec3 normal{0, 0, 1};
  std::array<Vec4, pipeline::kMaxTextureUnits> texcoords{
      {{0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}}};
  bool edge_flag = true;
  float fog_coord = 0;  // glFogCoord (GL 1.4)
  // glSecondaryColor (GL 1.4 §2.7): R G B as given, A always 1 (table 6.5).
  Vec4 secondary_color{0, 0, 0, 1};
  float index = 1;  // glIndex (§2.7): kept in an RGBA context, used by nothing
  // Raster position (spec §2.13), for glRasterPos / glBitmap / glDrawPixels:
  // window x, y, z and clip w; the colour and texture coordinates its
  // fragments get; the eye distance fog uses.
  Vec4 raster_position{0, 0, 0, 1};
  bool raster_position_valid = true;
  Vec4 raster_color{1, 1, 1, 1};
  std::array<Vec4, pipeline::kMaxTextureUnits> raster_texcoords{
      {{0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}}};
  float raster_distance = 0;
};

struct MatrixStack {
  std::vector<Mat4> matrices{Mat4::identity()};  // back() is the top; never empty
  int max_depth = kMaxModelviewStackDepth;
  Mat4& top() { return matrices.back(); }
  const Mat4& top() const { return matrices.back(); }
};

// GL_TRANSFORM_BIT (matrix mode, clip planes, normalize) — the stacks
// themselves are not pushed by glPushAttrib.
struct TransformState {
  GLenum matrix_mode = GL_MODELVIEW;
  std::array<Vec4, pipeline::kMaxClipPlanes> clip_planes{};  // eye space
  uint32_t clip_plane_enabled = 0;
  bool normalize = false;
  bool rescale_normal = false;
};

// GL_VIEWPORT_BIT.
struct ViewportState {
  int x = 0, y = 0, width = 0, height = 0;
  double depth_near = 0.0, depth_far = 1.0;
};

// GL_POLYGON_BIT.
struct PolygonState {
  GLenum cull_face_mode = GL_BACK;
  GLenum front_face = GL_CCW;
  bool cull_face = false;
  GLenum mode_front = GL_FILL, mode_back = GL_FILL;
  bool smooth = false;  // GL_POLYGON_SMOOTH
  bool stipple = false;
  pipeline::PolygonOffset offset;
};

// GL_LINE_BIT and GL_POINT_BIT.
struct LineState {
  float width = 1.0f;
  bool smooth = false;
  bool stipple = false;
  int stipple_factor = 1;
  uint16_t stipple_pattern = 0xFFFF;
};
struct PointState {
  float size = 1.0f;
  bool smooth = false;
  // glPointParameter (GL 1.4 §3.3, table 6.12), stored as given. The
  // initial maximum is the largest supported size (Mesa's too: 255).
  float size_min = 0.0f;
  float size_max = 255.0f;
  float fade_threshold = 1.0f;
  Vec3 distance_attenuation{1, 0, 0};
};

// GL_LIGHTING_BIT: shade model, the lighting enables, lights, light model,
// materials and colour material (spec §2.14, table 6.x). `parameters` holds
// light positions and spot directions in eye space (glLight transforms them
// when called); its Light::enabled flags are unused: `lights_enabled` is the
// GL_LIGHTi state (gl/draw_state_builder.cpp copies it in).
struct LightingState {
  GLenum shade_model = GL_SMOOTH;
  bool lighting = false;
  uint32_t lights_enabled = 0;  // bit i: GL_LIGHTi
  bool color_material = false;
  shade::LightingParameters parameters;
  GLenum color_material_face = GL_FRONT_AND_BACK;  // glColorMaterial
  GLenum color_material_parameter = GL_AMBIENT_AND_DIFFUSE;
  std::array<Vec3, 2> color_indexes{{{0, 1, 1}, {0, 1, 1}}};  // GL_COLOR_INDEXES front, back
};

// GL_FOG_BIT (spec §3.10, table 6.15).
struct FogState {
  bool enabled = false;
  bool color_sum = false;  // GL_COLOR_SUM (spec 1.4 §3.9: a GL_FOG_BIT attribute)
  GLenum mode = GL_EXP;
  float density = 1.0f, start = 0.0f, end = 1.0f, index = 0.0f;
  Vec4 color{0, 0, 0, 0};                        // clamped to [0, 1]
  GLenum coordinate_source = GL_FRAGMENT_DEPTH;  // GL_FOG_COORD_SRC
};

// GL_STENCIL_BUFFER_BIT (spec §4.1.5, table 6.20).
struct StencilState {
  bool test = false;
  int clear_value = 0;
  GLenum func = GL_ALWAYS;
  GLint reference = 0;
  // Stored as given; initially the 8 bits of Mesa's stencil buffer (what
  // Mesa reports before any glStencilFunc / glStencilMask).
  GLuint value_mask = 0xFF;
  GLuint write_mask = 0xFF;
  GLenum fail = GL_KEEP, depth_fail = GL_KEEP, depth_pass = GL_KEEP;
};

// GL_ACCUM_BUFFER_BIT.
struct AccumState {
  Vec4 clear_value{0, 0, 0, 0};
};

// GL_TEXTURE_BIT enables per texture unit.
struct TextureUnitEnables {
  bool texture_1d = false, texture_2d = false, texture_3d = false, texture_cube_map = false;
  bool gen_s = false, gen_t = false, gen_r = false, gen_q = false;  // GL_TEXTURE_GEN_*
};
// GL_TEXTURE_BIT: the enables, and each unit's bindings, environment and
// coordinate generation (gl/texture_state.hpp).
struct TextureState {
  std::array<TextureUnitEnables, pipeline::kMaxTextureUnits> units{};
  std::array<TextureUnitState, pipeline::kMaxTextureUnits> unit_state{};
};

// GL_EVAL_BIT (spec §5.1, table 6.27): the map enables, GL_AUTO_NORMAL and
// the glMapGrid grids. The maps themselves are in no attribute group
// (gl/evaluator_state.hpp).
struct EvalState {
  bool auto_normal = false;
  uint32_t map1_enabled = 0;                               // bit i: GL_MAP1_COLOR_4 + i
  uint32_t map2_enabled = 0;                               // bit i: GL_MAP2_COLOR_4 + i
  int map1_grid_segments = 1;                              // GL_MAP1_GRID_SEGMENTS
  float map1_grid_u1 = 0, map1_grid_u2 = 1;                // GL_MAP1_GRID_DOMAIN
  int map2_grid_u_segments = 1, map2_grid_v_segments = 1;  // GL_MAP2_GRID_SEGMENTS
  float map2_grid_u1 = 0, map2_grid_u2 = 1, map2_grid_v1 = 0, map2_grid_v2 = 1;
};

// GL_MULTISAMPLE_BIT (§3.2.1, §4.1.3): applied when the context has
// samples (OSMESA_SAMPLES_CANDELA, pipeline/multisample.hpp).
struct MultisampleState {
  bool multisample = true;
  bool sample_alpha_to_coverage = false, sample_alpha_to_one = false, sample_coverage = false;
  float sample_coverage_value = 1.0f;  // glSampleCoverage, clamped to [0, 1]
  bool sample_coverage_invert = false;
};

// GL_DEPTH_BUFFER_BIT.
struct DepthState {
  bool test = false;
  GLenum func = GL_LESS;
  bool mask = true;
  double clear_value = 1.0;
};

// GL_COLOR_BUFFER_BIT (blending, alpha test, logic op join with the
// per-fragment issue).
struct ColorBufferState {
  std::array<bool, 4> mask{true, true, true, true};
  Vec4 clear_value{0, 0, 0, 0};
  // glClearIndex and glIndexMask (§4.2.2, §4.2.3): colour-index state,
  // kept and reported in an RGBA context, where it affects nothing.
  int index_clear_value = 0;  // truncated toward zero, as Mesa stores it
  GLuint index_mask = 0xFFFFFFFFu;
  GLenum draw_buffer = GL_FRONT;
  bool dither = true;
  bool framebuffer_srgb = false;  // GL_FRAMEBUFFER_SRGB (EXT_framebuffer_sRGB)
  bool alpha_test = false, blend = false, color_logic_op = false, index_logic_op = false;
  GLenum alpha_func = GL_ALWAYS;  // glAlphaFunc (§4.1.4)
  float alpha_reference = 0.0f;   // clamped to [0, 1]
  // glBlendFunc(Separate), glBlendEquation(Separate), glBlendColor (§4.1.8).
  GLenum blend_src_rgb = GL_ONE, blend_dst_rgb = GL_ZERO;
  GLenum blend_src_alpha = GL_ONE, blend_dst_alpha = GL_ZERO;
  GLenum blend_equation_rgb = GL_FUNC_ADD, blend_equation_alpha = GL_FUNC_ADD;
  Vec4 blend_color{0, 0, 0, 0};
  GLenum logic_op = GL_COPY;  // glLogicOp (§4.1.10)
};

// GL_SCISSOR_BIT.
struct ScissorState {
  bool test = false;
  int x = 0, y = 0, width = 0, height = 0;
};

// GL_HINT_BIT.
struct HintState {
  GLenum perspective_correction = GL_DONT_CARE;
  GLenum point_smooth = GL_DONT_CARE;
  GLenum line_smooth = GL_DONT_CARE;
  GLenum polygon_smooth = GL_DONT_CARE;
  GLenum fog = GL_DONT_CARE;
  GLenum generate_mipmap = GL_DONT_CARE;
  GLenum texture_compression = GL_DONT_CARE;
  GLenum phong = GL_DONT_CARE;  // GL_PHONG_HINT_WIN (GL_WIN_phong_shading)
};

// GL_PIXEL_MODE_BIT: the read buffer, the zoom and the pixel transfer state.
struct PixelState {
  GLenum read_buffer = GL_FRONT;
  float zoom_x = 1.0f, zoom_y = 1.0f;  // glPixelZoom (spec §3.6.5), as given (even NaN, as Mesa)
  PixelTransferState transfer;         // glPixelTransfer, glPixelMap (§3.6.3)
};

// Everything glPushAttrib can save, in one value.
struct ServerState {
  CurrentState current;
  TransformState transform;
  ViewportState viewport;
  PolygonState polygon;
  // GL_POLYGON_STIPPLE_BIT: row r holds pixel x in bit 31 - x; initially all ones.
  std::array<uint32_t, 32> polygon_stipple_pattern = kSolidStipple;
  LineState line;
  PointState point;
  LightingState lighting;
  DepthState depth;
  ColorBufferState color_buffer;
  ScissorState scissor;
  HintState hints;
  PixelState pixel;
  FogState fog;
  StencilState stencil;
  AccumState accum;
  TextureState texture;
  EvalState eval;
  MultisampleState multisample;
};

}  // namespace candela::gl
