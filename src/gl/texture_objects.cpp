#include "gl/texture_objects.hpp"

#include <algorithm>
#include <bit>

#include "gl/dispatch.hpp"

namespace candela::gl {

std::optional<TextureBindingTarget> binding_target(GLenum target) {
  switch (target) {
    case GL_TEXTURE_1D:
      return TextureBindingTarget::k1d;
    case GL_TEXTURE_2D:
      return TextureBindingTarget::k2d;
    case GL_TEXTURE_3D:
      return TextureBindingTarget::k3d;
    case GL_TEXTURE_CUBE_MAP:
      return TextureBindingTarget::kCubeMap;
    default:
      return std::nullopt;
  }
}

GLenum binding_target_enum(TextureBindingTarget target) {
  constexpr std::array<GLenum, kTextureBindingTargets> kEnums{GL_TEXTURE_1D, GL_TEXTURE_2D,
                                                              GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP};
  return kEnums[static_cast<size_t>(target)];
}

int active_unit(const Context& context) {
  return static_cast<int>(context.active_texture - GL_TEXTURE0);
}

namespace {

template <class C>
auto& bound_in(C& context, int unit, TextureBindingTarget target) {
  const GLuint name = context.state.texture.unit_state[static_cast<size_t>(unit)]
                          .bindings[static_cast<size_t>(target)];
  if (name != 0) {
    const auto found = context.textures.named.find(name);
    if (found != context.textures.named.end()) return *found->second;
  }
  return *context.textures.defaults[static_cast<size_t>(target)];
}

}  // namespace

TextureObject& bound_texture(Context& context, int unit, TextureBindingTarget target) {
  return bound_in(context, unit, target);
}
const TextureObject& bound_texture(const Context& context, int unit, TextureBindingTarget target) {
  return bound_in(context, unit, target);
}

void gen_textures(Context& c, GLsizei n, GLuint* names) {
  if (reject_inside_begin_end(c)) return;
  if (n < 0) return record_error(c, GL_INVALID_VALUE);
  if (!names) return;
  TextureObjects& objects = c.textures;
  // Upward from the highest name used so far, as Mesa's
  // _mesa_HashFindFreeKeyBlock: names come out 1, 2, 3, …
  for (GLsizei i = 0; i < n; ++i) {
    while (objects.next_name == 0 || objects.named.contains(objects.next_name)) ++objects.next_name;
    names[i] = objects.next_name++;
    objects.named.emplace(names[i], std::make_shared<TextureObject>());
  }
}

void bind_texture(Context& c, GLenum target, GLuint name) {
  if (reject_inside_begin_end(c)) return;
  const std::optional<TextureBindingTarget> which = binding_target(target);
  if (!which) return record_error(c, GL_INVALID_ENUM);
  if (name != 0) {
    std::shared_ptr<TextureObject>& object = c.textures.named[name];
    if (!object) object = std::make_shared<TextureObject>();
    if (object->target != 0 && object->target != target)
      return record_error(c, GL_INVALID_OPERATION);
    object->target = target;  // the first binding gives the object its target
    c.textures.next_name = std::max(c.textures.next_name, name + 1);
    if (c.textures.next_name == 0) c.textures.next_name = 1;  // name was UINT_MAX
  }
  c.state.texture.unit_state[static_cast<size_t>(active_unit(c))]
      .bindings[static_cast<size_t>(*which)] = name;
}

void delete_textures(Context& c, GLsizei n, const GLuint* names) {
  if (reject_inside_begin_end(c)) return;
  if (n < 0) return record_error(c, GL_INVALID_VALUE);
  if (!names) return;
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = names[i];
    if (name == 0 || !c.textures.named.erase(name)) continue;
    // A deleted texture is unbound from every unit, which reverts to the
    // default texture (§3.8.12).
    for (TextureUnitState& unit : c.state.texture.unit_state)
      for (GLuint& binding : unit.bindings)
        if (binding == name) binding = 0;
  }
}

bool is_texture(const Context& c, GLuint name) {
  if (name == 0) return false;
  const auto found = c.textures.named.find(name);
  return found != c.textures.named.end() && found->second->target != 0;
}

pipeline::TextureImage& mutable_image(TextureObject& object) {
  if (object.image.use_count() > 1)
    object.image = std::make_shared<pipeline::TextureImage>(*object.image);
  return *object.image;
}

void release_image_from_draws(Context& context, const TextureObject& object) {
  if (object.image.use_count() > 1) context.pipeline.finish();
}

void store_level(TextureObject& object, int level, pipeline::TextureLevel&& texels,
                 TextureLevelFormat format, int face) {
  pipeline::TextureImage& image = mutable_image(object);
  std::vector<pipeline::TextureLevel>& levels = image.face_levels(face);
  std::vector<TextureLevelFormat>& formats = object.face_formats(face);
  const auto index = static_cast<size_t>(level);
  if (levels.size() <= index) levels.resize(index + 1);
  if (formats.size() <= index) formats.resize(index + 1);
  levels[index] = std::move(texels);
  formats[index] = format;
  using pipeline::TextureTarget;
  image.target = object.target == GL_TEXTURE_1D         ? TextureTarget::k1d
                 : object.target == GL_TEXTURE_3D       ? TextureTarget::k3d
                 : object.target == GL_TEXTURE_CUBE_MAP ? TextureTarget::kCubeMap
                                                        : TextureTarget::k2d;
  sync_image_format(object);
}

void sync_image_format(TextureObject& object) {
  const auto base = static_cast<size_t>(object.parameters.base_level);
  if (base >= object.level_formats.size() || object.level_formats[base].internal_format == 0)
    return;
  if (object.image->format == object.level_formats[base].base) return;
  mutable_image(object).format = object.level_formats[base].base;
}

bool min_filter_uses_mipmaps(GLenum min_filter) {
  return min_filter != GL_NEAREST && min_filter != GL_LINEAR;
}

namespace {

// The last level of one face's (or a 1D / 2D texture's) complete chain.
std::optional<int> complete_face_max_level(const TextureObject& object, int face) {
  const TextureParameters& p = object.parameters;
  const std::vector<pipeline::TextureLevel>& levels = object.image->face_levels(face);
  const std::vector<TextureLevelFormat>& formats = object.face_formats(face);
  const auto base = static_cast<size_t>(p.base_level);
  if (p.base_level > p.max_level || base >= levels.size()) return std::nullopt;
  const pipeline::TextureLevel& first = levels[base];
  if (first.width <= 0 || first.height <= 0) return std::nullopt;
  if (!min_filter_uses_mipmaps(p.min_filter)) return p.base_level;
  // The chain halves each dimension (floor, at least 1) down to 1 × 1
  // (× 1), up to max_level; every level the same border and internal format.
  const int largest = std::max({first.width, first.height, first.depth});
  const int chain = std::bit_width(static_cast<unsigned>(largest)) - 1;
  const int last = std::min(p.base_level + chain, p.max_level);
  const GLint internal_format = formats[base].internal_format;
  for (int level = p.base_level + 1; level <= last; ++level) {
    const auto index = static_cast<size_t>(level);
    if (index >= levels.size()) return std::nullopt;
    const pipeline::TextureLevel& l = levels[index];
    const int shift = level - p.base_level;
    if (l.width != std::max(1, first.width >> shift) ||
        l.height != std::max(1, first.height >> shift) ||
        l.depth != std::max(1, first.depth >> shift) || l.border != first.border ||
        formats[index].internal_format != internal_format)
      return std::nullopt;
  }
  return last;
}

// §3.8.10's cube completeness on top of each face's own completeness.
std::optional<int> complete_cube_max_level(const TextureObject& object) {
  const std::optional<int> last = complete_face_max_level(object, 0);
  if (!last) return std::nullopt;
  const auto base = static_cast<size_t>(object.parameters.base_level);
  const pipeline::TextureLevel& first = object.image->levels[base];
  if (first.width != first.height) return std::nullopt;
  for (int face = 1; face < pipeline::kCubeFaces; ++face) {
    if (complete_face_max_level(object, face) != last) return std::nullopt;
    const pipeline::TextureLevel& l = object.image->face_levels(face)[base];
    if (l.width != first.width || l.height != first.height || l.border != first.border ||
        object.face_formats(face)[base].internal_format !=
            object.level_formats[base].internal_format)
      return std::nullopt;
  }
  return last;
}

}  // namespace

std::optional<int> complete_max_level(const TextureObject& object) {
  if (object.target == GL_TEXTURE_CUBE_MAP) return complete_cube_max_level(object);
  return complete_face_max_level(object, 0);
}

}  // namespace candela::gl
