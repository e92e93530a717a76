// The GL side of texturing (OpenGL 1.5 spec §3.8, §2.11.4; state tables
// 6.19–6.22): texture objects with their images and parameters, and the
// per-unit environment, coordinate generation and bindings.
//
// Consumes: nothing (plain data, held by gl::Context and gl::ServerState).
// Produces: what the texture entry points (api_texture_*.cpp) change and
// what texture_draw_state.cpp turns into pipeline::TextureUnit.
//
// The per-unit state (TextureUnitState) lives in ServerState::texture, so
// glPushAttrib(GL_TEXTURE_BIT) saves it with the enables; the objects live
// in the Context (TextureObjects), and the push saves the bound objects'
// parameters separately (api_attrib.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "core/vec.hpp"
#include "gl/gl_headers.hpp"
#include "pipeline/texture.hpp"

namespace candela::gl {

// The binding targets of glBindTexture, in the order of the
// TextureUnitState::bindings array (and of the draw's priority, reversed).
enum class TextureBindingTarget : uint8_t { k1d, k2d, k3d, kCubeMap };
inline constexpr int kTextureBindingTargets = 4;

// A texture object's parameters (table 6.19, glTexParameter), as given
// (enums, clamped where the spec clamps at the call).
struct TextureParameters {
  GLenum min_filter = GL_NEAREST_MIPMAP_LINEAR;
  GLenum mag_filter = GL_LINEAR;
  GLenum wrap_s = GL_REPEAT, wrap_t = GL_REPEAT, wrap_r = GL_REPEAT;
  Vec4 border_color{0, 0, 0, 0};  // clamped to [0, 1]
  float min_lod = -1000.0f, max_lod = 1000.0f;
  int base_level = 0, max_level = 1000;
  float lod_bias = 0.0f;
  float priority = 1.0f;  // clamped to [0, 1]
  bool generate_mipmap = false;
};

// What glTexImage recorded of one level besides its texels: the internal
// format as requested (GL_TEXTURE_INTERNAL_FORMAT reports it) and its base.
struct TextureLevelFormat {
  GLint internal_format = 0;  // 0: the level was never specified
  pipeline::TextureBaseFormat base = pipeline::TextureBaseFormat::kRgba;
};

struct TextureObject {
  GLenum target = 0;  // 0 until first bound (glGenTextures reserves only)
  TextureParameters parameters;
  // The images, shared with the draws that sample them: never changed
  // while shared (copy on write, texture_objects.hpp mutable_image).
  // image->format is the base level's base format.
  std::shared_ptr<pipeline::TextureImage> image = std::make_shared<pipeline::TextureImage>();
  std::vector<TextureLevelFormat> level_formats;  // parallel to image->levels
  // A cube map's faces 1 … 5 (−X … −Z), parallel to image->cube_faces;
  // face 0 (+X) is level_formats.
  std::array<std::vector<TextureLevelFormat>, pipeline::kCubeFaces - 1> cube_face_formats;

  const std::vector<TextureLevelFormat>& face_formats(int face) const {
    return face == 0 ? level_formats : cube_face_formats[static_cast<size_t>(face - 1)];
  }
  std::vector<TextureLevelFormat>& face_formats(int face) {
    return face == 0 ? level_formats : cube_face_formats[static_cast<size_t>(face - 1)];
  }
};

// The proxy targets' state (§3.8.1): only the level sizes and formats.
struct ProxyTextureLevel {
  int width = 0, height = 0, depth = 0, border = 0;
  TextureLevelFormat format;
};
struct ProxyTexture {
  std::vector<ProxyTextureLevel> levels;
};

// The default texture of `target`: bound from the start, so it has its
// target (its images are 1D, 2D, 3D or a cube map's from the first).
inline std::shared_ptr<TextureObject> default_texture(GLenum target) {
  auto object = std::make_shared<TextureObject>();
  object->target = target;
  return object;
}

// The context's objects. Name 0 is the default texture of each target,
// shared by every unit (spec §3.8.12: "the texture object name space,
// including the initial texture objects, is shared among all texture
// units"; Mesa's ctx->Shared->DefaultTex).
struct TextureObjects {
  std::unordered_map<GLuint, std::shared_ptr<TextureObject>> named;
  std::array<std::shared_ptr<TextureObject>, kTextureBindingTargets> defaults{
      default_texture(GL_TEXTURE_1D), default_texture(GL_TEXTURE_2D),
      default_texture(GL_TEXTURE_3D), default_texture(GL_TEXTURE_CUBE_MAP)};
  GLuint next_name = 1;  // glGenTextures searches upward from here
  ProxyTexture proxy_1d, proxy_2d, proxy_3d, proxy_cube_map;
};

// glTexEnv (table 6.21) for GL_TEXTURE_ENV and GL_TEXTURE_FILTER_CONTROL.
struct TextureEnvState {
  GLenum mode = GL_MODULATE;
  Vec4 color{0, 0, 0, 0};  // clamped to [0, 1]
  GLenum combine_rgb = GL_MODULATE, combine_alpha = GL_MODULATE;
  std::array<GLenum, 3> source_rgb{GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  std::array<GLenum, 3> source_alpha{GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  std::array<GLenum, 3> operand_rgb{GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA};
  std::array<GLenum, 3> operand_alpha{GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA};
  float rgb_scale = 1.0f, alpha_scale = 1.0f;
  float lod_bias = 0.0f;  // GL_TEXTURE_FILTER_CONTROL
};

// glTexGen for one coordinate (table 6.22); the enable is in
// TextureUnitEnables. The eye plane is stored times the inverse modelview.
struct TexGenState {
  GLenum mode = GL_EYE_LINEAR;
  Vec4 object_plane{0, 0, 0, 0};
  Vec4 eye_plane{0, 0, 0, 0};
};

inline constexpr std::array<TexGenState, 4> kInitialTexGen{{
    {GL_EYE_LINEAR, {1, 0, 0, 0}, {1, 0, 0, 0}},
    {GL_EYE_LINEAR, {0, 1, 0, 0}, {0, 1, 0, 0}},
    {GL_EYE_LINEAR, {0, 0, 0, 0}, {0, 0, 0, 0}},
    {GL_EYE_LINEAR, {0, 0, 0, 0}, {0, 0, 0, 0}},
}};

struct TextureUnitState {
  std::array<GLuint, kTextureBindingTargets> bindings{};  // 0: the default texture
  TextureEnvState env;
  std::array<TexGenState, 4> texgen = kInitialTexGen;  // s, t, r, q
};

}  // namespace candela::gl
