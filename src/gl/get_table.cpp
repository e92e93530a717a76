#include "gl/get_table.hpp"

#include <algorithm>
#include <array>

#include "gl/limits.hpp"

namespace candela::gl {
namespace {

using K = GetKind;

// The colour, depth, stencil and accumulation bits of the context's buffers.
int color_bits(const Context& c, int channel) {
  return pipeline::color_channel_bits(c.framebuffer.color.format)[static_cast<size_t>(channel)];
}

Vec4 clamp_unit(Vec4 v) {
  auto clamp = [](float x) { return std::clamp(x, 0.0f, 1.0f); };
  return {clamp(v.x), clamp(v.y), clamp(v.z), clamp(v.w)};
}

size_t active_unit(const Context& c) {
  return static_cast<size_t>(c.active_texture - GL_TEXTURE0);
}
const ArrayPointer& client_texcoord(const Context& c) {
  return c.client.arrays
      .texcoord[static_cast<size_t>(c.client.arrays.client_active_texture - GL_TEXTURE0)];
}

void put(double* v, Vec4 a, int n = 4) {
  for (int i = 0; i < n; ++i) v[i] = static_cast<double>(a[i]);
}
void put_matrix(double* v, const Mat4& m) {
  for (size_t i = 0; i < 16; ++i) v[i] = static_cast<double>(m.elements[i]);
}
void put_modes(double* v, const PixelStoreModes& m, GLenum name, GLenum base) {
  switch (name - base) {
    case GL_PACK_SWAP_BYTES - GL_PACK_SWAP_BYTES:
      *v = m.swap_bytes;
      break;
    case GL_PACK_LSB_FIRST - GL_PACK_SWAP_BYTES:
      *v = m.lsb_first;
      break;
    case GL_PACK_ROW_LENGTH - GL_PACK_SWAP_BYTES:
      *v = m.row_length;
      break;
    case GL_PACK_SKIP_ROWS - GL_PACK_SWAP_BYTES:
      *v = m.skip_rows;
      break;
    case GL_PACK_SKIP_PIXELS - GL_PACK_SWAP_BYTES:
      *v = m.skip_pixels;
      break;
    default:
      *v = m.alignment;
      break;
  }
}

#define CANDELA_GET(name, kind, count, ...)                             \
  GetEntry {                                                            \
    name, kind, count, [](const Context& c, double* v) { __VA_ARGS__; } \
  }
#define CANDELA_CONSTANT(name, kind, value) \
  CANDELA_GET(name, kind, 1, static_cast<void>(c); v[0] = (value))
#define CANDELA_PACK(name, base, modes) \
  CANDELA_GET(name, K::kInteger, 1, put_modes(v, c.client.pixel_store.modes, name, base))
#define CANDELA_TRANSFER(name, field) \
  CANDELA_GET(name, K::kFloat, 1, v[0] = c.state.pixel.transfer.field)
// GL_PIXEL_MAP_I_TO_I_SIZE + i is the size of map i (gl/pixel_transfer_state.hpp).
#define CANDELA_MAP_SIZE(name)      \
  CANDELA_GET(name, K::kInteger, 1, \
              v[0] = c.state.pixel.transfer.maps[(name)-GL_PIXEL_MAP_I_TO_I_SIZE].size)

constexpr std::array kGetTable {
  // Current values (table 6.5).
  CANDELA_GET(GL_CURRENT_COLOR, K::kNormalized, 4, put(v, c.state.current.color)),
      CANDELA_GET(GL_CURRENT_INDEX, K::kFloat, 1, v[0] = c.state.current.index),
      CANDELA_GET(GL_CURRENT_TEXTURE_COORDS, K::kFloat, 4,
                  put(v, c.state.current.texcoords[active_unit(c)])),
      CANDELA_GET(GL_CURRENT_NORMAL, K::kNormalized, 3, put(v, Vec4(c.state.current.normal, 0), 3)),
      CANDELA_GET(GL_CURRENT_RASTER_POSITION, K::kFloat, 4,
                  put(v, c.state.current.raster_position)),
      CANDELA_GET(GL_CURRENT_RASTER_DISTANCE, K::kFloat, 1, v[0] = c.state.current.raster_distance),
      CANDELA_GET(GL_CURRENT_RASTER_COLOR, K::kNormalized, 4, put(v, c.state.current.raster_color)),
      CANDELA_CONSTANT(GL_CURRENT_RASTER_INDEX, K::kFloat, 1.0),
      CANDELA_GET(GL_CURRENT_RASTER_TEXTURE_COORDS, K::kFloat, 4,
                  put(v, c.state.current.raster_texcoords[active_unit(c)])),
      CANDELA_GET(GL_CURRENT_RASTER_POSITION_VALID, K::kBoolean, 1,
                  v[0] = c.state.current.raster_position_valid),
      CANDELA_GET(GL_EDGE_FLAG, K::kBoolean, 1, v[0] = c.state.current.edge_flag),
      CANDELA_GET(GL_CURRENT_SECONDARY_COLOR, K::kNormalized, 4,
                  put(v, c.state.current.secondary_color)),

      // Vertex arrays (tables 6.6, 6.7).
      CANDELA_GET(GL_VERTEX_ARRAY_SIZE, K::kInteger, 1, v[0] = c.client.arrays.vertex.size),
      CANDELA_GET(GL_VERTEX_ARRAY_TYPE, K::kInteger, 1, v[0] = c.client.arrays.vertex.type),
      CANDELA_GET(GL_VERTEX_ARRAY_STRIDE, K::kInteger, 1, v[0] = c.client.arrays.vertex.stride),
      CANDELA_GET(GL_NORMAL_ARRAY_TYPE, K::kInteger, 1, v[0] = c.client.arrays.normal.type),
      CANDELA_GET(GL_NORMAL_ARRAY_STRIDE, K::kInteger, 1, v[0] = c.client.arrays.normal.stride),
      CANDELA_GET(GL_COLOR_ARRAY_SIZE, K::kInteger, 1, v[0] = c.client.arrays.color.size),
      CANDELA_GET(GL_COLOR_ARRAY_TYPE, K::kInteger, 1, v[0] = c.client.arrays.color.type),
      CANDELA_GET(GL_COLOR_ARRAY_STRIDE, K::kInteger, 1, v[0] = c.client.arrays.color.stride),
      CANDELA_GET(GL_TEXTURE_COORD_ARRAY_SIZE, K::kInteger, 1, v[0] = client_texcoord(c).size),
      CANDELA_GET(GL_TEXTURE_COORD_ARRAY_TYPE, K::kInteger, 1, v[0] = client_texcoord(c).type),
      CANDELA_GET(GL_TEXTURE_COORD_ARRAY_STRIDE, K::kInteger, 1, v[0] = client_texcoord(c).stride),
      CANDELA_GET(GL_EDGE_FLAG_ARRAY_STRIDE, K::kInteger, 1,
                  v[0] = c.client.arrays.edge_flag.stride),
      CANDELA_GET(GL_SECONDARY_COLOR_ARRAY_SIZE, K::kInteger, 1,
                  v[0] = c.client.arrays.secondary_color.size),
      CANDELA_GET(GL_SECONDARY_COLOR_ARRAY_TYPE, K::kInteger, 1,
                  v[0] = c.client.arrays.secondary_color.type),
      CANDELA_GET(GL_SECONDARY_COLOR_ARRAY_STRIDE, K::kInteger, 1,
                  v[0] = c.client.arrays.secondary_color.stride),
      CANDELA_GET(GL_FOG_COORD_ARRAY_TYPE, K::kInteger, 1, v[0] = c.client.arrays.fog_coord.type),
      CANDELA_GET(GL_FOG_COORD_ARRAY_STRIDE, K::kInteger, 1,
                  v[0] = c.client.arrays.fog_coord.stride),
      CANDELA_GET(GL_INDEX_ARRAY_TYPE, K::kInteger, 1, v[0] = c.client.arrays.index.type),
      CANDELA_GET(GL_INDEX_ARRAY_STRIDE, K::kInteger, 1, v[0] = c.client.arrays.index.stride),
      CANDELA_GET(GL_CLIENT_ACTIVE_TEXTURE, K::kInteger, 1,
                  v[0] = c.client.arrays.client_active_texture),

      // Transformation (table 6.8). Matrices are kFloat: glGetIntegerv rounds
      // them as §6.1.2 says; Mesa maps them like colours (identity → INT_MAX),
      // a departure from the spec that Candela does not follow.
      CANDELA_GET(GL_MODELVIEW_MATRIX, K::kFloat, 16, put_matrix(v, c.modelview.top())),
      CANDELA_GET(GL_PROJECTION_MATRIX, K::kFloat, 16, put_matrix(v, c.projection.top())),
      CANDELA_GET(GL_TEXTURE_MATRIX, K::kFloat, 16,
                  put_matrix(v, c.texture_matrices[active_unit(c)].top())),
      CANDELA_GET(GL_TRANSPOSE_MODELVIEW_MATRIX, K::kFloat, 16,
                  put_matrix(v, transpose(c.modelview.top()))),
      CANDELA_GET(GL_TRANSPOSE_PROJECTION_MATRIX, K::kFloat, 16,
                  put_matrix(v, transpose(c.projection.top()))),
      CANDELA_GET(GL_TRANSPOSE_TEXTURE_MATRIX, K::kFloat, 16,
                  put_matrix(v, transpose(c.texture_matrices[active_unit(c)].top()))),
      CANDELA_GET(GL_MODELVIEW_STACK_DEPTH, K::kInteger, 1,
                  v[0] = static_cast<double>(c.modelview.matrices.size())),
      CANDELA_GET(GL_PROJECTION_STACK_DEPTH, K::kInteger, 1,
                  v[0] = static_cast<double>(c.projection.matrices.size())),
      CANDELA_GET(GL_TEXTURE_STACK_DEPTH, K::kInteger, 1,
                  v[0] = static_cast<double>(c.texture_matrices[active_unit(c)].matrices.size())),
      CANDELA_GET(GL_MATRIX_MODE, K::kInteger, 1, v[0] = c.state.transform.matrix_mode),
      CANDELA_GET(GL_VIEWPORT, K::kInteger, 4, const ViewportState& s = c.state.viewport;
                  v[0] = s.x; v[1] = s.y; v[2] = s.width; v[3] = s.height),
      // Mesa keeps the depth range in floats: report what it reports.
      CANDELA_GET(GL_DEPTH_RANGE, K::kNormalized, 2,
                  v[0] = static_cast<float>(c.state.viewport.depth_near);
                  v[1] = static_cast<float>(c.state.viewport.depth_far)),

      // Colouring and rasterization (tables 6.9–6.11).
      CANDELA_GET(GL_SHADE_MODEL, K::kInteger, 1, v[0] = c.state.lighting.shade_model),
      // Lighting (tables 6.12–6.13).
      CANDELA_GET(GL_LIGHT_MODEL_AMBIENT, K::kNormalized, 4,
                  put(v, c.state.lighting.parameters.model.ambient)),
      CANDELA_GET(GL_LIGHT_MODEL_LOCAL_VIEWER, K::kBoolean, 1,
                  v[0] = c.state.lighting.parameters.model.local_viewer),
      CANDELA_GET(GL_LIGHT_MODEL_TWO_SIDE, K::kBoolean, 1,
                  v[0] = c.state.lighting.parameters.model.two_sided),
      CANDELA_GET(GL_LIGHT_MODEL_COLOR_CONTROL, K::kInteger, 1,
                  v[0] = c.state.lighting.parameters.model.separate_specular
                             ? GL_SEPARATE_SPECULAR_COLOR
                             : GL_SINGLE_COLOR),
      CANDELA_GET(GL_COLOR_MATERIAL_FACE, K::kInteger, 1,
                  v[0] = c.state.lighting.color_material_face),
      CANDELA_GET(GL_COLOR_MATERIAL_PARAMETER, K::kInteger, 1,
                  v[0] = c.state.lighting.color_material_parameter),
      CANDELA_GET(GL_POINT_SIZE, K::kFloat, 1, v[0] = c.state.point.size),
      CANDELA_GET(GL_POINT_SIZE_MIN, K::kFloat, 1, v[0] = c.state.point.size_min),
      CANDELA_GET(GL_POINT_SIZE_MAX, K::kFloat, 1, v[0] = c.state.point.size_max),
      CANDELA_GET(GL_POINT_FADE_THRESHOLD_SIZE, K::kFloat, 1, v[0] = c.state.point.fade_threshold),
      CANDELA_GET(GL_POINT_DISTANCE_ATTENUATION, K::kFloat, 3,
                  put(v, Vec4(c.state.point.distance_attenuation, 0), 3)),
      CANDELA_GET(GL_LINE_WIDTH, K::kFloat, 1, v[0] = c.state.line.width),
      CANDELA_GET(GL_LINE_STIPPLE_PATTERN, K::kInteger, 1, v[0] = c.state.line.stipple_pattern),
      CANDELA_GET(GL_LINE_STIPPLE_REPEAT, K::kInteger, 1, v[0] = c.state.line.stipple_factor),
      CANDELA_GET(GL_CULL_FACE_MODE, K::kInteger, 1, v[0] = c.state.polygon.cull_face_mode),
      CANDELA_GET(GL_FRONT_FACE, K::kInteger, 1, v[0] = c.state.polygon.front_face),
      CANDELA_GET(GL_POLYGON_MODE, K::kInteger, 2, v[0] = c.state.polygon.mode_front;
                  v[1] = c.state.polygon.mode_back),
      CANDELA_GET(GL_POLYGON_OFFSET_FACTOR, K::kFloat, 1, v[0] = c.state.polygon.offset.factor),
      CANDELA_GET(GL_POLYGON_OFFSET_UNITS, K::kFloat, 1, v[0] = c.state.polygon.offset.units),

      // Pixel operations and framebuffer control (tables 6.17, 6.18).
      CANDELA_GET(GL_SCISSOR_BOX, K::kInteger, 4, const ScissorState& s = c.state.scissor;
                  v[0] = s.x; v[1] = s.y; v[2] = s.width; v[3] = s.height),
      CANDELA_GET(GL_DEPTH_FUNC, K::kInteger, 1, v[0] = c.state.depth.func),
      CANDELA_GET(GL_DRAW_BUFFER, K::kInteger, 1, v[0] = c.state.color_buffer.draw_buffer),
      CANDELA_GET(GL_COLOR_WRITEMASK, K::kBoolean, 4,
                  for (size_t i = 0; i < 4; ++i) v[i] = c.state.color_buffer.mask[i]),
      CANDELA_GET(GL_DEPTH_WRITEMASK, K::kBoolean, 1, v[0] = c.state.depth.mask),
      CANDELA_GET(GL_COLOR_CLEAR_VALUE, K::kNormalized, 4,
                  put(v, clamp_unit(c.state.color_buffer.clear_value))),
      CANDELA_GET(GL_INDEX_CLEAR_VALUE, K::kInteger, 1,
                  v[0] = c.state.color_buffer.index_clear_value),
      CANDELA_GET(GL_INDEX_WRITEMASK, K::kInteger, 1,
                  v[0] = static_cast<GLint>(c.state.color_buffer.index_mask)),
      CANDELA_GET(GL_DEPTH_CLEAR_VALUE, K::kNormalized, 1, v[0] = c.state.depth.clear_value),
      CANDELA_GET(GL_STENCIL_CLEAR_VALUE, K::kInteger, 1, v[0] = c.state.stencil.clear_value),
      CANDELA_GET(GL_STENCIL_FUNC, K::kInteger, 1, v[0] = c.state.stencil.func),
      CANDELA_GET(GL_STENCIL_REF, K::kInteger, 1, v[0] = c.state.stencil.reference),
      CANDELA_GET(GL_STENCIL_VALUE_MASK, K::kUnsigned, 1, v[0] = c.state.stencil.value_mask),
      CANDELA_GET(GL_STENCIL_WRITEMASK, K::kUnsigned, 1, v[0] = c.state.stencil.write_mask),
      CANDELA_GET(GL_STENCIL_FAIL, K::kInteger, 1, v[0] = c.state.stencil.fail),
      CANDELA_GET(GL_STENCIL_PASS_DEPTH_FAIL, K::kInteger, 1, v[0] = c.state.stencil.depth_fail),
      CANDELA_GET(GL_STENCIL_PASS_DEPTH_PASS, K::kInteger, 1, v[0] = c.state.stencil.depth_pass),
      CANDELA_GET(GL_ALPHA_TEST_FUNC, K::kInteger, 1, v[0] = c.state.color_buffer.alpha_func),
      CANDELA_GET(GL_ALPHA_TEST_REF, K::kNormalized, 1,
                  v[0] = c.state.color_buffer.alpha_reference),
      CANDELA_GET(GL_BLEND_SRC, K::kInteger, 1, v[0] = c.state.color_buffer.blend_src_rgb),
      CANDELA_GET(GL_BLEND_DST, K::kInteger, 1, v[0] = c.state.color_buffer.blend_dst_rgb),
      CANDELA_GET(GL_BLEND_SRC_RGB, K::kInteger, 1, v[0] = c.state.color_buffer.blend_src_rgb),
      CANDELA_GET(GL_BLEND_DST_RGB, K::kInteger, 1, v[0] = c.state.color_buffer.blend_dst_rgb),
      CANDELA_GET(GL_BLEND_SRC_ALPHA, K::kInteger, 1, v[0] = c.state.color_buffer.blend_src_alpha),
      CANDELA_GET(GL_BLEND_DST_ALPHA, K::kInteger, 1, v[0] = c.state.color_buffer.blend_dst_alpha),
      CANDELA_GET(GL_BLEND_EQUATION_RGB, K::kInteger, 1,
                  v[0] = c.state.color_buffer.blend_equation_rgb),
      CANDELA_GET(GL_BLEND_EQUATION_ALPHA, K::kInteger, 1,
                  v[0] = c.state.color_buffer.blend_equation_alpha),
      CANDELA_GET(GL_BLEND_COLOR, K::kNormalized, 4, put(v, c.state.color_buffer.blend_color)),
      CANDELA_GET(GL_LOGIC_OP_MODE, K::kInteger, 1, v[0] = c.state.color_buffer.logic_op),
      CANDELA_GET(GL_ACCUM_CLEAR_VALUE, K::kNormalized, 4, put(v, c.state.accum.clear_value)),
      CANDELA_GET(GL_READ_BUFFER, K::kInteger, 1, v[0] = c.state.pixel.read_buffer),
      CANDELA_GET(GL_ZOOM_X, K::kFloat, 1, v[0] = c.state.pixel.zoom_x),
      CANDELA_GET(GL_ZOOM_Y, K::kFloat, 1, v[0] = c.state.pixel.zoom_y),

      // Pixel transfer and pixel maps (tables 6.17, 6.18; gl/pixel_transfer_state.hpp).
      CANDELA_GET(GL_MAP_COLOR, K::kBoolean, 1, v[0] = c.state.pixel.transfer.map_color),
      CANDELA_GET(GL_MAP_STENCIL, K::kBoolean, 1, v[0] = c.state.pixel.transfer.map_stencil),
      CANDELA_GET(GL_INDEX_SHIFT, K::kInteger, 1, v[0] = c.state.pixel.transfer.index_shift),
      CANDELA_GET(GL_INDEX_OFFSET, K::kInteger, 1, v[0] = c.state.pixel.transfer.index_offset),
      CANDELA_TRANSFER(GL_RED_SCALE, scale[0]), CANDELA_TRANSFER(GL_GREEN_SCALE, scale[1]),
      CANDELA_TRANSFER(GL_BLUE_SCALE, scale[2]), CANDELA_TRANSFER(GL_ALPHA_SCALE, scale[3]),
      CANDELA_TRANSFER(GL_RED_BIAS, bias[0]), CANDELA_TRANSFER(GL_GREEN_BIAS, bias[1]),
      CANDELA_TRANSFER(GL_BLUE_BIAS, bias[2]), CANDELA_TRANSFER(GL_ALPHA_BIAS, bias[3]),
      CANDELA_TRANSFER(GL_DEPTH_SCALE, depth_scale), CANDELA_TRANSFER(GL_DEPTH_BIAS, depth_bias),
      CANDELA_MAP_SIZE(GL_PIXEL_MAP_I_TO_I_SIZE), CANDELA_MAP_SIZE(GL_PIXEL_MAP_S_TO_S_SIZE),
      CANDELA_MAP_SIZE(GL_PIXEL_MAP_I_TO_R_SIZE), CANDELA_MAP_SIZE(GL_PIXEL_MAP_I_TO_G_SIZE),
      CANDELA_MAP_SIZE(GL_PIXEL_MAP_I_TO_B_SIZE), CANDELA_MAP_SIZE(GL_PIXEL_MAP_I_TO_A_SIZE),
      CANDELA_MAP_SIZE(GL_PIXEL_MAP_R_TO_R_SIZE), CANDELA_MAP_SIZE(GL_PIXEL_MAP_G_TO_G_SIZE),
      CANDELA_MAP_SIZE(GL_PIXEL_MAP_B_TO_B_SIZE), CANDELA_MAP_SIZE(GL_PIXEL_MAP_A_TO_A_SIZE),

      // Pixel store (table 6.20).
      CANDELA_GET(GL_UNPACK_SWAP_BYTES, K::kBoolean, 1,
                  v[0] = c.client.pixel_store.unpack.swap_bytes),
      CANDELA_GET(GL_UNPACK_LSB_FIRST, K::kBoolean, 1,
                  v[0] = c.client.pixel_store.unpack.lsb_first),
      CANDELA_PACK(GL_UNPACK_ROW_LENGTH, GL_UNPACK_SWAP_BYTES, unpack),
      CANDELA_PACK(GL_UNPACK_SKIP_ROWS, GL_UNPACK_SWAP_BYTES, unpack),
      CANDELA_PACK(GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SWAP_BYTES, unpack),
      CANDELA_PACK(GL_UNPACK_ALIGNMENT, GL_UNPACK_SWAP_BYTES, unpack),
      CANDELA_GET(GL_UNPACK_IMAGE_HEIGHT, K::kInteger, 1,
                  v[0] = c.client.pixel_store.unpack.image_height),
      CANDELA_GET(GL_UNPACK_SKIP_IMAGES, K::kInteger, 1,
                  v[0] = c.client.pixel_store.unpack.skip_images),
      CANDELA_GET(GL_PACK_SWAP_BYTES, K::kBoolean, 1, v[0] = c.client.pixel_store.pack.swap_bytes),
      CANDELA_GET(GL_PACK_LSB_FIRST, K::kBoolean, 1, v[0] = c.client.pixel_store.pack.lsb_first),
      CANDELA_PACK(GL_PACK_ROW_LENGTH, GL_PACK_SWAP_BYTES, pack),
      CANDELA_PACK(GL_PACK_SKIP_ROWS, GL_PACK_SWAP_BYTES, pack),
      CANDELA_PACK(GL_PACK_SKIP_PIXELS, GL_PACK_SWAP_BYTES, pack),
      CANDELA_PACK(GL_PACK_ALIGNMENT, GL_PACK_SWAP_BYTES, pack),
      CANDELA_GET(GL_PACK_IMAGE_HEIGHT, K::kInteger, 1,
                  v[0] = c.client.pixel_store.pack.image_height),
      CANDELA_GET(GL_PACK_SKIP_IMAGES, K::kInteger, 1,
                  v[0] = c.client.pixel_store.pack.skip_images),

      // Hints (table 6.30).
      CANDELA_GET(GL_PERSPECTIVE_CORRECTION_HINT, K::kInteger, 1,
                  v[0] = c.state.hints.perspective_correction),
      CANDELA_GET(GL_POINT_SMOOTH_HINT, K::kInteger, 1, v[0] = c.state.hints.point_smooth),
      CANDELA_GET(GL_LINE_SMOOTH_HINT, K::kInteger, 1, v[0] = c.state.hints.line_smooth),
      CANDELA_GET(GL_POLYGON_SMOOTH_HINT, K::kInteger, 1, v[0] = c.state.hints.polygon_smooth),
      CANDELA_GET(GL_FOG_HINT, K::kInteger, 1, v[0] = c.state.hints.fog),
      CANDELA_GET(GL_FOG_MODE, K::kInteger, 1, v[0] = c.state.fog.mode),
      CANDELA_GET(GL_FOG_DENSITY, K::kFloat, 1, v[0] = c.state.fog.density),
      CANDELA_GET(GL_FOG_START, K::kFloat, 1, v[0] = c.state.fog.start),
      CANDELA_GET(GL_FOG_END, K::kFloat, 1, v[0] = c.state.fog.end),
      CANDELA_GET(GL_FOG_INDEX, K::kFloat, 1, v[0] = c.state.fog.index),
      CANDELA_GET(GL_FOG_COLOR, K::kNormalized, 4, put(v, c.state.fog.color)),
      CANDELA_GET(GL_FOG_COORD_SRC, K::kInteger, 1, v[0] = c.state.fog.coordinate_source),
      CANDELA_GET(GL_CURRENT_FOG_COORD, K::kFloat, 1, v[0] = c.state.current.fog_coord),
      CANDELA_GET(GL_GENERATE_MIPMAP_HINT, K::kInteger, 1, v[0] = c.state.hints.generate_mipmap),
      CANDELA_GET(GL_TEXTURE_COMPRESSION_HINT, K::kInteger, 1,
                  v[0] = c.state.hints.texture_compression),
      CANDELA_GET(GL_PHONG_HINT_WIN, K::kInteger, 1, v[0] = c.state.hints.phong),

      // Evaluator grids (table 6.27; the maps are read with glGetMap).
      CANDELA_GET(GL_MAP1_GRID_DOMAIN, K::kFloat, 2, v[0] = c.state.eval.map1_grid_u1;
                  v[1] = c.state.eval.map1_grid_u2),
      CANDELA_GET(GL_MAP1_GRID_SEGMENTS, K::kInteger, 1, v[0] = c.state.eval.map1_grid_segments),
      CANDELA_GET(GL_MAP2_GRID_DOMAIN, K::kFloat, 4, const EvalState& e = c.state.eval;
                  v[0] = e.map2_grid_u1; v[1] = e.map2_grid_u2; v[2] = e.map2_grid_v1;
                  v[3] = e.map2_grid_v2),
      CANDELA_GET(GL_MAP2_GRID_SEGMENTS, K::kInteger, 2, v[0] = c.state.eval.map2_grid_u_segments;
                  v[1] = c.state.eval.map2_grid_v_segments),

      // Implementation limits (tables 6.31–6.34).
      CANDELA_CONSTANT(GL_MAX_LIGHTS, K::kInteger, kMaxLights),
      CANDELA_CONSTANT(GL_MAX_CLIP_PLANES, K::kInteger, pipeline::kMaxClipPlanes),
      CANDELA_CONSTANT(GL_MAX_MODELVIEW_STACK_DEPTH, K::kInteger, kMaxModelviewStackDepth),
      CANDELA_CONSTANT(GL_MAX_PROJECTION_STACK_DEPTH, K::kInteger, kMaxProjectionStackDepth),
      CANDELA_CONSTANT(GL_MAX_TEXTURE_STACK_DEPTH, K::kInteger, kMaxTextureStackDepth),
      CANDELA_CONSTANT(GL_SUBPIXEL_BITS, K::kInteger, kSubpixelBits),
      CANDELA_CONSTANT(GL_MAX_TEXTURE_SIZE, K::kInteger, kMaxTextureSize),
      CANDELA_CONSTANT(GL_MAX_3D_TEXTURE_SIZE, K::kInteger, kMax3dTextureSize),
      CANDELA_CONSTANT(GL_MAX_CUBE_MAP_TEXTURE_SIZE, K::kInteger, kMaxCubeMapTextureSize),
      // texture_compression.hpp: no specific compressed format (§3.8.1).
      CANDELA_CONSTANT(GL_NUM_COMPRESSED_TEXTURE_FORMATS, K::kInteger, 0),
      CANDELA_GET(GL_COMPRESSED_TEXTURE_FORMATS, K::kInteger, 0, static_cast<void>(c);
                  static_cast<void>(v)),
      CANDELA_CONSTANT(GL_MAX_PIXEL_MAP_TABLE, K::kInteger, kMaxPixelMapTable),
      CANDELA_CONSTANT(GL_MAX_NAME_STACK_DEPTH, K::kInteger, kMaxNameStackDepth),
      CANDELA_CONSTANT(GL_MAX_LIST_NESTING, K::kInteger, kMaxListNesting),
      CANDELA_CONSTANT(GL_MAX_EVAL_ORDER, K::kInteger, kMaxEvalOrder),
      CANDELA_GET(GL_MAX_VIEWPORT_DIMS, K::kInteger, 2, static_cast<void>(c);
                  v[0] = v[1] = kMaxViewportSize),
      CANDELA_CONSTANT(GL_MAX_ATTRIB_STACK_DEPTH, K::kInteger, kMaxAttribStackDepth),
      CANDELA_CONSTANT(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, K::kInteger, kMaxClientAttribStackDepth),
      CANDELA_CONSTANT(GL_AUX_BUFFERS, K::kInteger, 0),
      CANDELA_CONSTANT(GL_RGBA_MODE, K::kBoolean, 1),
      CANDELA_CONSTANT(GL_INDEX_MODE, K::kBoolean, 0),
      CANDELA_CONSTANT(GL_DOUBLEBUFFER, K::kBoolean, 0),
      CANDELA_CONSTANT(GL_STEREO, K::kBoolean, 0),
      CANDELA_GET(GL_ALIASED_POINT_SIZE_RANGE, K::kFloat, 2, static_cast<void>(c);
                  v[0] = kMinPointSize; v[1] = kMaxPointSize),
      CANDELA_GET(GL_SMOOTH_POINT_SIZE_RANGE, K::kFloat, 2, static_cast<void>(c);
                  v[0] = kMinPointSize; v[1] = kMaxPointSize),
      CANDELA_CONSTANT(GL_SMOOTH_POINT_SIZE_GRANULARITY, K::kFloat, kPointSizeGranularity),
      CANDELA_GET(GL_ALIASED_LINE_WIDTH_RANGE, K::kFloat, 2, static_cast<void>(c);
                  v[0] = kMinLineWidth; v[1] = kMaxLineWidth),
      CANDELA_GET(GL_SMOOTH_LINE_WIDTH_RANGE, K::kFloat, 2, static_cast<void>(c);
                  v[0] = kMinLineWidth; v[1] = kMaxLineWidth),
      CANDELA_CONSTANT(GL_SMOOTH_LINE_WIDTH_GRANULARITY, K::kFloat, kLineWidthGranularity),
      CANDELA_CONSTANT(GL_MAX_ELEMENTS_INDICES, K::kInteger, kMaxElementsIndices),
      CANDELA_CONSTANT(GL_MAX_ELEMENTS_VERTICES, K::kInteger, kMaxElementsVertices),
      CANDELA_CONSTANT(GL_MAX_TEXTURE_UNITS, K::kInteger, pipeline::kMaxTextureUnits),
      CANDELA_CONSTANT(GL_MAX_TEXTURE_LOD_BIAS, K::kFloat, kMaxTextureLodBias),
      CANDELA_GET(GL_FRAMEBUFFER_SRGB_CAPABLE_EXT, K::kBoolean, 1, v[0] = c.config.srgb),
      CANDELA_GET(GL_SAMPLE_BUFFERS, K::kInteger, 1, v[0] = c.config.samples > 1 ? 1 : 0),
      CANDELA_GET(GL_SAMPLES, K::kInteger, 1, v[0] = c.config.samples > 1 ? c.config.samples : 0),
      CANDELA_GET(GL_SAMPLE_COVERAGE_VALUE, K::kFloat, 1,
                  v[0] = c.state.multisample.sample_coverage_value),
      CANDELA_GET(GL_SAMPLE_COVERAGE_INVERT, K::kBoolean, 1,
                  v[0] = c.state.multisample.sample_coverage_invert),

      // Framebuffer dependent values (table 6.35).
      CANDELA_GET(GL_RED_BITS, K::kInteger, 1, v[0] = color_bits(c, 0)),
      CANDELA_GET(GL_GREEN_BITS, K::kInteger, 1, v[0] = color_bits(c, 1)),
      CANDELA_GET(GL_BLUE_BITS, K::kInteger, 1, v[0] = color_bits(c, 2)),
      CANDELA_GET(GL_ALPHA_BITS, K::kInteger, 1, v[0] = color_bits(c, 3)),
      CANDELA_CONSTANT(GL_INDEX_BITS, K::kInteger, 0),
      CANDELA_GET(GL_DEPTH_BITS, K::kInteger, 1, v[0] = c.framebuffer.depth.bits),
      CANDELA_GET(GL_STENCIL_BITS, K::kInteger, 1, v[0] = c.config.stencil_bits),
      CANDELA_GET(GL_ACCUM_RED_BITS, K::kInteger, 1, v[0] = c.config.accum_bits),
      CANDELA_GET(GL_ACCUM_GREEN_BITS, K::kInteger, 1, v[0] = c.config.accum_bits),
      CANDELA_GET(GL_ACCUM_BLUE_BITS, K::kInteger, 1, v[0] = c.config.accum_bits),
      CANDELA_GET(GL_ACCUM_ALPHA_BITS, K::kInteger, 1, v[0] = c.config.accum_bits),

      // Miscellaneous (table 6.36) and texture-unit selectors.
      CANDELA_GET(GL_LIST_BASE, K::kInteger, 1, v[0] = c.lists.list_base),
      CANDELA_GET(GL_LIST_INDEX, K::kInteger, 1, v[0] = c.lists.compiling_name),
      CANDELA_GET(GL_LIST_MODE, K::kInteger, 1,
                  v[0] = c.lists.is_compiling() ? c.lists.compile_mode : 0),
      CANDELA_GET(GL_ATTRIB_STACK_DEPTH, K::kInteger, 1,
                  v[0] = static_cast<double>(c.attrib_stack.size())),
      CANDELA_GET(GL_CLIENT_ATTRIB_STACK_DEPTH, K::kInteger, 1,
                  v[0] = static_cast<double>(c.client_attrib_stack.size())),
      // Selection and feedback (table 6.31, gl/render_mode.hpp).
      CANDELA_GET(GL_NAME_STACK_DEPTH, K::kInteger, 1, v[0] = c.render_mode.selection.depth),
      CANDELA_GET(GL_RENDER_MODE, K::kInteger, 1, v[0] = c.render_mode.mode),
      CANDELA_GET(GL_SELECTION_BUFFER_SIZE, K::kInteger, 1, v[0] = c.render_mode.selection.size),
      CANDELA_GET(GL_FEEDBACK_BUFFER_SIZE, K::kInteger, 1, v[0] = c.render_mode.feedback.size),
      CANDELA_GET(GL_FEEDBACK_BUFFER_TYPE, K::kInteger, 1, v[0] = c.render_mode.feedback.type),
      CANDELA_GET(GL_ACTIVE_TEXTURE, K::kInteger, 1, v[0] = c.active_texture),

      // Texture bindings of the active unit (table 6.19).
      CANDELA_GET(GL_TEXTURE_BINDING_1D, K::kInteger, 1,
                  v[0] = c.state.texture.unit_state[active_unit(c)].bindings[0]),
      CANDELA_GET(GL_TEXTURE_BINDING_2D, K::kInteger, 1,
                  v[0] = c.state.texture.unit_state[active_unit(c)].bindings[1]),
      CANDELA_GET(GL_TEXTURE_BINDING_3D, K::kInteger, 1,
                  v[0] = c.state.texture.unit_state[active_unit(c)].bindings[2]),
      CANDELA_GET(GL_TEXTURE_BINDING_CUBE_MAP, K::kInteger, 1,
                  v[0] = c.state.texture.unit_state[active_unit(c)].bindings[3]),
};

#undef CANDELA_GET
#undef CANDELA_CONSTANT
#undef CANDELA_PACK
#undef CANDELA_TRANSFER
#undef CANDELA_MAP_SIZE

}  // namespace

std::span<const GetEntry> get_table() {
  return kGetTable;
}

const GetEntry* find_get_entry(GLenum name) {
  for (const GetEntry& entry : kGetTable)
    if (entry.name == name) return &entry;
  return nullptr;
}

}  // namespace candela::gl
