// Texturing state a draw consumes (OpenGL 1.5 spec §3.8, with §2.11.4
// texture coordinate generation and the texture matrix of §2.11.2): the
// contract between the GL front end, which owns texture objects and their
// parameters (gl/api_texture*.cpp), and the pipeline, which generates and
// transforms coordinates per vertex (vertex_stage.cpp) and samples and
// combines per fragment (texture_sample.hpp, texture_env.hpp).
//
// Consumes: nothing (plain data).
// Produces: TextureUnit, one per texture unit in DrawState::textures.
//
// Ownership: a draw holds its textures' images by shared_ptr to const, and
// the pipeline draws later (batching, pipeline.hpp), so the GL side never
// changes an image a draw may still hold: glTexImage / glTexSubImage /
// glCopyTexImage replace the object's TextureImage with a new one (copy on
// write: a copy only when some draw still shares it).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/mat.hpp"
#include "core/vec.hpp"

namespace candela::pipeline {

// The base internal format (§3.8.1, table 3.15): which of R, G, B, A a
// texel has. It decides the texture functions of table 3.22 / 3.23.
enum class TextureBaseFormat : uint8_t {
  kAlpha,
  kLuminance,
  kLuminanceAlpha,
  kIntensity,
  kRgb,
  kRgba,
};

// One mipmap level (or the only image). Texels are stored as 8-bit RGBA,
// already expanded from the base format as table 3.23 reads them: a
// luminance texel L is (L, L, L, 1), intensity I is (I, I, I, I), alpha A
// is (0, 0, 0, A), RGB is (R, G, B, 1). So sampling never looks at the
// format; the texture function does.
struct TextureLevel {
  int width = 0, height = 0;  // without the border (1D: height 1)
  int border = 0;             // 0 or 1 (glTexImage's border argument)
  // (width + 2·border) × rows texels, row-major, row 0 at t = 0 (the
  // bottom, as glTexImage's first row), the border included; rows is
  // height + 2·border for 2D and 1 for 1D. A 3D level stacks depth +
  // 2·border such images, image 0 at r = 0 (§3.8.1: glTexImage3D's first).
  // Byte order R, G, B, A: texel = R | G << 8 | B << 16 | A << 24.
  std::vector<uint32_t> texels;
  int depth = 1;  // without the border; 1 for 1D and 2D

  int stored_width() const { return width + 2 * border; }
};

// k3d (GL 1.2, §3.8.1): levels of depth images; kCubeMap (GL 1.3,
// §3.8.6): six square 2D faces, each with its own levels.
enum class TextureTarget : uint8_t { k1d, k2d, k3d, kCubeMap };

// The faces of a cube map in the order of their targets,
// GL_TEXTURE_CUBE_MAP_POSITIVE_X + face: +X, −X, +Y, −Y, +Z, −Z.
inline constexpr int kCubeFaces = 6;

struct TextureImage {
  TextureTarget target = TextureTarget::k2d;
  TextureBaseFormat format = TextureBaseFormat::kRgba;
  // levels[i] is mipmap level i as specified; a level never specified has
  // width 0. The sampler's base_level … max_level are present and
  // consistent (the GL side checks completeness, §3.8.10). A cube map's
  // `levels` are those of face 0 (+X), cube_faces[f − 1] those of face f.
  std::vector<TextureLevel> levels;
  std::array<std::vector<TextureLevel>, kCubeFaces - 1> cube_faces;

  const std::vector<TextureLevel>& face_levels(int face) const {
    return face == 0 ? levels : cube_faces[static_cast<size_t>(face - 1)];
  }
  std::vector<TextureLevel>& face_levels(int face) {
    return face == 0 ? levels : cube_faces[static_cast<size_t>(face - 1)];
  }
};

// glTexParameter GL_TEXTURE_MIN_FILTER / GL_TEXTURE_MAG_FILTER (§3.8.8–9).
// Magnification takes kNearest or kLinear only.
enum class TextureFilter : uint8_t {
  kNearest,
  kLinear,
  kNearestMipmapNearest,
  kLinearMipmapNearest,
  kNearestMipmapLinear,
  kLinearMipmapLinear,
};

// GL_TEXTURE_WRAP_S / _T / _R (§3.8.7): GL_CLAMP clamps the coordinate to
// [0, 1] (linear filtering then reaches the border), CLAMP_TO_EDGE (1.2)
// to the edge texel centres, CLAMP_TO_BORDER (1.3) to half a texel past
// the edge (border only), MIRRORED_REPEAT (1.4) mirrors every other repeat.
enum class TextureWrap : uint8_t {
  kRepeat,
  kClamp,
  kClampToEdge,
  kClampToBorder,
  kMirroredRepeat,
};

// A texture object's sampling parameters (table 3.19), plus the unit's LOD
// bias (GL_TEXTURE_FILTER_CONTROL) already added to the object's.
struct TextureSampler {
  TextureFilter min_filter = TextureFilter::kNearestMipmapLinear;
  TextureFilter mag_filter = TextureFilter::kLinear;
  TextureWrap wrap_s = TextureWrap::kRepeat;
  TextureWrap wrap_t = TextureWrap::kRepeat;
  TextureWrap wrap_r = TextureWrap::kRepeat;  // 3D textures only
  Vec4 border_color{0, 0, 0, 0};              // clamped to [0, 1]
  float min_lod = -1000.0f, max_lod = 1000.0f;
  // The levels sampling may use: base_level … max_level, both present
  // (the GL side clamps max_level to the last level of a complete chain).
  int base_level = 0, max_level = 0;
  float lod_bias = 0.0f;  // object + unit, clamped to ±GL_MAX_TEXTURE_LOD_BIAS
};

// glTexEnv GL_TEXTURE_ENV_MODE (§3.8.13).
enum class TextureEnvMode : uint8_t { kModulate, kDecal, kReplace, kBlend, kAdd, kCombine };

// GL_COMBINE (GL 1.3 §3.8.13, table 3.24–3.26; GL 1.4's texture crossbar).
enum class CombineFunction : uint8_t {
  kReplace,
  kModulate,
  kAdd,
  kAddSigned,
  kInterpolate,
  kSubtract,
  kDot3Rgb,
  kDot3Rgba,
};
enum class CombineSource : uint8_t {
  kTexture,       // this unit's texture
  kTextureUnit,   // GL_TEXTUREn (crossbar): CombineArgument::unit's texture
  kConstant,      // GL_CONSTANT: the unit's environment colour
  kPrimaryColor,  // the fragment's colour before texturing
  kPrevious,      // the previous unit's result (unit 0: the primary colour)
};
enum class CombineOperand : uint8_t { kSrcColor, kOneMinusSrcColor, kSrcAlpha, kOneMinusSrcAlpha };

struct CombineArgument {
  CombineSource source = CombineSource::kTexture;
  CombineOperand operand = CombineOperand::kSrcColor;
  uint8_t unit = 0;  // kTextureUnit only
};

struct TextureCombine {
  CombineFunction rgb = CombineFunction::kModulate;
  CombineFunction alpha = CombineFunction::kModulate;
  // GL's defaults (table 3.26 / state table 6.20): sources TEXTURE,
  // PREVIOUS, CONSTANT; RGB operands SRC_COLOR, SRC_COLOR, SRC_ALPHA.
  std::array<CombineArgument, 3> rgb_arguments{
      CombineArgument{CombineSource::kTexture, CombineOperand::kSrcColor},
      CombineArgument{CombineSource::kPrevious, CombineOperand::kSrcColor},
      CombineArgument{CombineSource::kConstant, CombineOperand::kSrcAlpha}};
  std::array<CombineArgument, 3> alpha_arguments{
      CombineArgument{CombineSource::kTexture, CombineOperand::kSrcAlpha},
      CombineArgument{CombineSource::kPrevious, CombineOperand::kSrcAlpha},
      CombineArgument{CombineSource::kConstant, CombineOperand::kSrcAlpha}};
  float rgb_scale = 1.0f, alpha_scale = 1.0f;  // 1, 2 or 4
};

// glTexGen (§2.11.4) for one of s, t, r, q.
enum class TexGenMode : uint8_t {
  kObjectLinear,
  kEyeLinear,
  kSphereMap,
  kNormalMap,      // GL 1.3 (cube maps)
  kReflectionMap,  // GL 1.3
};
struct TexGenCoordinate {
  bool enabled = false;  // GL_TEXTURE_GEN_S … _Q
  TexGenMode mode = TexGenMode::kEyeLinear;
  Vec4 object_plane{0, 0, 0, 0};
  // Already multiplied by the inverse of the modelview matrix current when
  // glTexGen set it, as the spec stores it: g = eye_plane · p_eye.
  Vec4 eye_plane{0, 0, 0, 0};
};

// One texture unit of a draw. `image` null: the unit is off (no target
// enabled, or the enabled target's texture incomplete, §3.8.10 — then the
// unit passes the colour through), and nothing else here is read.
struct TextureUnit {
  std::shared_ptr<const TextureImage> image;
  TextureSampler sampler;
  TextureEnvMode env_mode = TextureEnvMode::kModulate;
  Vec4 env_color{0, 0, 0, 0};  // GL_TEXTURE_ENV_COLOR, clamped to [0, 1]
  TextureCombine combine;
  std::array<TexGenCoordinate, 4> texgen{};  // s, t, r, q
  Mat4 matrix = Mat4::identity();            // the unit's GL_TEXTURE matrix
  bool matrix_is_identity = true;

  bool enabled() const { return image != nullptr; }
};

}  // namespace candela::pipeline
