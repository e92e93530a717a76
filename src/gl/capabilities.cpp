#include "gl/capabilities.hpp"

#include <algorithm>
#include <array>

namespace candela::gl {
namespace {

// `field` is a captureless lambda naming the flag: [](auto& s) -> auto& {…}.
template <auto field>
constexpr Capability server(GLenum name) {
  return {name, CapabilityScope::kServer,
          [](const ServerState& s, const ClientState&, int) -> bool { return field(s); },
          [](ServerState& s, ClientState&, int, bool on) { field(s) = on; }};
}

template <auto field, int bit>
constexpr Capability server_bit(GLenum name) {
  return {
      name, CapabilityScope::kServer,
      [](const ServerState& s, const ClientState&, int) -> bool { return (field(s) >> bit) & 1u; },
      [](ServerState& s, ClientState&, int, bool on) {
        uint32_t& bits = field(s);
        bits = on ? bits | (1u << bit) : bits & ~(1u << bit);
      }};
}

template <auto field>
constexpr Capability texture_unit(GLenum name) {
  return {name, CapabilityScope::kTextureUnit,
          [](const ServerState& s, const ClientState&, int unit) -> bool {
            return field(s.texture.units[static_cast<size_t>(unit)]);
          },
          [](ServerState& s, ClientState&, int unit, bool on) {
            field(s.texture.units[static_cast<size_t>(unit)]) = on;
          }};
}

template <auto field>
constexpr Capability client_array(GLenum name) {
  return {name, CapabilityScope::kClient,
          [](const ServerState&, const ClientState& c, int unit) -> bool {
            return field(c.arrays, static_cast<size_t>(unit)).enabled;
          },
          [](ServerState&, ClientState& c, int unit, bool on) {
            field(c.arrays, static_cast<size_t>(unit)).enabled = on;
          }};
}

// The accessors expand to member accesses, which cannot be parenthesised.
// NOLINTBEGIN(bugprone-macro-parentheses)
#define CANDELA_FIELD(expr) \
  [](auto& s) -> auto& {    \
    return s.expr;          \
  }
#define CANDELA_ARRAY(expr)                            \
  [](auto& s, [[maybe_unused]] size_t unit) -> auto& { \
    return s.expr;                                     \
  }
// NOLINTEND(bugprone-macro-parentheses)

template <int... bits>
constexpr auto clip_planes(std::integer_sequence<int, bits...>) {
  return std::array{server_bit<CANDELA_FIELD(transform.clip_plane_enabled), bits>(
      static_cast<GLenum>(GL_CLIP_PLANE0 + bits))...};
}
template <int... bits>
constexpr auto lights(std::integer_sequence<int, bits...>) {
  return std::array{server_bit<CANDELA_FIELD(lighting.lights_enabled), bits>(
      static_cast<GLenum>(GL_LIGHT0 + bits))...};
}
template <int... bits>
constexpr auto maps(std::integer_sequence<int, bits...>) {
  return std::array{server_bit<CANDELA_FIELD(eval.map1_enabled), bits>(
                        static_cast<GLenum>(GL_MAP1_COLOR_4 + bits))...,
                    server_bit<CANDELA_FIELD(eval.map2_enabled), bits>(
                        static_cast<GLenum>(GL_MAP2_COLOR_4 + bits))...};
}

constexpr std::array kFlags{
    // Issue 3: geometry and rasterization.
    server<CANDELA_FIELD(polygon.cull_face)>(GL_CULL_FACE),
    server<CANDELA_FIELD(depth.test)>(GL_DEPTH_TEST),
    server<CANDELA_FIELD(scissor.test)>(GL_SCISSOR_TEST),
    server<CANDELA_FIELD(polygon.offset.point)>(GL_POLYGON_OFFSET_POINT),
    server<CANDELA_FIELD(polygon.offset.line)>(GL_POLYGON_OFFSET_LINE),
    server<CANDELA_FIELD(polygon.offset.fill)>(GL_POLYGON_OFFSET_FILL),
    server<CANDELA_FIELD(line.stipple)>(GL_LINE_STIPPLE),
    server<CANDELA_FIELD(polygon.stipple)>(GL_POLYGON_STIPPLE),
    server<CANDELA_FIELD(point.smooth)>(GL_POINT_SMOOTH),
    server<CANDELA_FIELD(line.smooth)>(GL_LINE_SMOOTH),
    server<CANDELA_FIELD(polygon.smooth)>(GL_POLYGON_SMOOTH),
    server<CANDELA_FIELD(transform.normalize)>(GL_NORMALIZE),
    server<CANDELA_FIELD(transform.rescale_normal)>(GL_RESCALE_NORMAL),
    server<CANDELA_FIELD(color_buffer.dither)>(GL_DITHER),
    server<CANDELA_FIELD(color_buffer.framebuffer_srgb)>(GL_FRAMEBUFFER_SRGB),
    // Stored for later issues, as Mesa accepts them.
    server<CANDELA_FIELD(lighting.lighting)>(GL_LIGHTING),
    server<CANDELA_FIELD(lighting.color_material)>(GL_COLOR_MATERIAL),
    server<CANDELA_FIELD(fog.enabled)>(GL_FOG),
    server<CANDELA_FIELD(fog.color_sum)>(GL_COLOR_SUM),
    server<CANDELA_FIELD(color_buffer.alpha_test)>(GL_ALPHA_TEST),
    server<CANDELA_FIELD(color_buffer.blend)>(GL_BLEND),
    server<CANDELA_FIELD(color_buffer.color_logic_op)>(GL_COLOR_LOGIC_OP),
    server<CANDELA_FIELD(color_buffer.index_logic_op)>(GL_INDEX_LOGIC_OP),
    server<CANDELA_FIELD(stencil.test)>(GL_STENCIL_TEST),
    server<CANDELA_FIELD(eval.auto_normal)>(GL_AUTO_NORMAL),
    server<CANDELA_FIELD(multisample.multisample)>(GL_MULTISAMPLE),
    server<CANDELA_FIELD(multisample.sample_alpha_to_coverage)>(GL_SAMPLE_ALPHA_TO_COVERAGE),
    server<CANDELA_FIELD(multisample.sample_alpha_to_one)>(GL_SAMPLE_ALPHA_TO_ONE),
    server<CANDELA_FIELD(multisample.sample_coverage)>(GL_SAMPLE_COVERAGE),
    texture_unit<CANDELA_FIELD(texture_1d)>(GL_TEXTURE_1D),
    texture_unit<CANDELA_FIELD(texture_2d)>(GL_TEXTURE_2D),
    texture_unit<CANDELA_FIELD(texture_3d)>(GL_TEXTURE_3D),
    texture_unit<CANDELA_FIELD(texture_cube_map)>(GL_TEXTURE_CUBE_MAP),
    texture_unit<CANDELA_FIELD(gen_s)>(GL_TEXTURE_GEN_S),
    texture_unit<CANDELA_FIELD(gen_t)>(GL_TEXTURE_GEN_T),
    texture_unit<CANDELA_FIELD(gen_r)>(GL_TEXTURE_GEN_R),
    texture_unit<CANDELA_FIELD(gen_q)>(GL_TEXTURE_GEN_Q),
    // Client arrays.
    client_array<CANDELA_ARRAY(vertex)>(GL_VERTEX_ARRAY),
    client_array<CANDELA_ARRAY(normal)>(GL_NORMAL_ARRAY),
    client_array<CANDELA_ARRAY(color)>(GL_COLOR_ARRAY),
    client_array<CANDELA_ARRAY(edge_flag)>(GL_EDGE_FLAG_ARRAY),
    client_array<CANDELA_ARRAY(index)>(GL_INDEX_ARRAY),
    client_array<CANDELA_ARRAY(texcoord[unit])>(GL_TEXTURE_COORD_ARRAY),
    client_array<CANDELA_ARRAY(secondary_color)>(GL_SECONDARY_COLOR_ARRAY),
    client_array<CANDELA_ARRAY(fog_coord)>(GL_FOG_COORD_ARRAY),
};

#undef CANDELA_FIELD
#undef CANDELA_ARRAY

template <class T, size_t... sizes>
constexpr auto concatenate(const std::array<T, sizes>&... arrays) {
  std::array<T, (sizes + ...)> result{};
  size_t i = 0;
  ((std::copy(arrays.begin(), arrays.end(), result.begin() + i), i += sizes), ...);
  return result;
}

constexpr auto kCapabilities = concatenate(
    kFlags, clip_planes(std::make_integer_sequence<int, pipeline::kMaxClipPlanes>{}),
    lights(std::make_integer_sequence<int, 8>{}), maps(std::make_integer_sequence<int, 9>{}));

}  // namespace

std::span<const Capability> capabilities() {
  return kCapabilities;
}

namespace {
int unit_of(const Context& context, const Capability& capability) {
  switch (capability.scope) {
    case CapabilityScope::kTextureUnit:
      return static_cast<int>(context.active_texture - GL_TEXTURE0);
    case CapabilityScope::kClient:
      return static_cast<int>(context.client.arrays.client_active_texture - GL_TEXTURE0);
    default:
      return 0;
  }
}
}  // namespace

bool is_enabled(const Context& context, const Capability& capability) {
  return capability.get(context.state, context.client, unit_of(context, capability));
}

void set_enabled(Context& context, const Capability& capability, bool on) {
  capability.set(context.state, context.client, unit_of(context, capability), on);
}

const Capability* find_capability(GLenum name) {
  for (const Capability& capability : kCapabilities)
    if (capability.name == name) return &capability;
  return nullptr;
}

}  // namespace candela::gl
