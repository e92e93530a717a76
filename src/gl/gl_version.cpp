#include "gl/gl_version.hpp"

#include <array>
#include <string>

#ifndef CANDELA_VERSION_STRING
#define CANDELA_VERSION_STRING "0"
#endif

namespace candela::gl {
namespace {

// Why GL 1.3 and not 1.5: GL 1.4 still misses depth textures and their
// compare modes (every function of 1.4 exists, but these are texture
// formats and parameters), and GL 1.5 buffer objects and occlusion queries.
// docs/gl-api.md lists what is there.
constexpr std::array kFeaturesMissingFromNextVersion{
    "depth textures (ARB_depth_texture, GL 1.4 §3.8.1)",
    "texture comparison modes (ARB_shadow, GL 1.4 §3.8.13)",
};

// Extensions whose every function and token is implemented, in
// alphabetical order. Those without functions of their own name behaviour
// the core 1.2-1.4 paths already have (BGRA, rescale normal, separate
// specular colour, edge clamp, the texture environments).
constexpr std::array kExtensions{
    "GL_ARB_multisample",
    "GL_ARB_multitexture",
    "GL_ARB_point_parameters",
    "GL_ARB_texture_border_clamp",
    "GL_ARB_texture_compression",
    "GL_ARB_texture_cube_map",
    "GL_ARB_texture_env_add",
    "GL_ARB_texture_env_combine",
    "GL_ARB_texture_env_crossbar",
    "GL_ARB_texture_env_dot3",
    "GL_ARB_texture_mirrored_repeat",
    "GL_ARB_transpose_matrix",
    "GL_ARB_window_pos",
    "GL_EXT_bgra",
    "GL_EXT_blend_color",
    "GL_EXT_blend_equation_separate",
    "GL_EXT_blend_func_separate",
    "GL_EXT_blend_minmax",
    "GL_EXT_blend_subtract",
    "GL_EXT_copy_texture",
    "GL_EXT_draw_range_elements",
    "GL_EXT_fog_coord",
    "GL_EXT_framebuffer_sRGB",
    "GL_EXT_multi_draw_arrays",
    "GL_EXT_point_parameters",
    "GL_EXT_rescale_normal",
    "GL_EXT_secondary_color",
    "GL_EXT_separate_specular_color",
    "GL_EXT_stencil_wrap",
    "GL_EXT_subtexture",
    "GL_EXT_texture3D",
    "GL_EXT_texture_env_add",
    "GL_EXT_texture_lod_bias",
    "GL_EXT_texture_object",
    "GL_SGIS_generate_mipmap",
    "GL_SGIS_texture_edge_clamp",
    "GL_SGIS_texture_lod",
    "GL_WIN_phong_shading",
};

std::string join_extensions() {
  std::string joined;
  for (const char* name : kExtensions) {
    if (!joined.empty()) joined += ' ';
    joined += name;
  }
  return joined;
}

}  // namespace

const char* advertised_version_string() {
  static const std::string version = std::to_string(kAdvertisedMajorVersion) + "." +
                                     std::to_string(kAdvertisedMinorVersion) +
                                     " Candela " CANDELA_VERSION_STRING;
  return version.c_str();
}

std::span<const char* const> advertised_extensions() {
  return kExtensions;
}

std::span<const char* const> features_missing_from_next_version() {
  return kFeaturesMissingFromNextVersion;
}

const char* advertised_extensions_string() {
  static const std::string extensions = join_extensions();
  return extensions.c_str();
}

}  // namespace candela::gl
