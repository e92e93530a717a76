// glPushAttrib / glPopAttrib (spec §6.1.14, the "attribute" column of
// tables 6.5–6.36). A push saves the whole server state; a pop restores the
// groups named by the mask of its push. GL_ENABLE_BIT restores the flags
// of gl/capabilities.hpp (for every texture unit), wherever they live;
// GL_TEXTURE_BIT also the parameters of the texture objects bound then.
#include "gl/capabilities.hpp"
#include "gl/dispatch.hpp"
#include "gl/lighting_state.hpp"
#include "gl/texture_objects.hpp"

namespace candela::gl {
namespace {

// GL_TEXTURE_BIT saves the parameters of every bound object, each unit
// and target (§6.1.14: "texture objects bound to the texture units").
std::vector<SavedTextureParameters> save_bound_parameters(Context& c) {
  std::vector<SavedTextureParameters> saved;
  for (int unit = 0; unit < pipeline::kMaxTextureUnits; ++unit)
    for (int t = 0; t < kTextureBindingTargets; ++t) {
      const GLuint name =
          c.state.texture.unit_state[static_cast<size_t>(unit)].bindings[static_cast<size_t>(t)];
      const auto found = c.textures.named.find(name);
      const std::shared_ptr<TextureObject>& object =
          found != c.textures.named.end() ? found->second
                                          : c.textures.defaults[static_cast<size_t>(t)];
      saved.push_back({object, object->parameters});
    }
  return saved;
}

// The bindings come back with TextureState; a name deleted since the push
// reverts to the default texture. Objects still alive get their
// parameters back.
void restore_textures(Context& c, const AttribStackEntry& entry) {
  for (TextureUnitState& unit : c.state.texture.unit_state)
    for (GLuint& name : unit.bindings)
      if (name != 0 && !c.textures.named.contains(name)) name = 0;
  for (const SavedTextureParameters& saved : entry.texture_parameters)
    if (std::shared_ptr<TextureObject> object = saved.object.lock()) {
      object->parameters = saved.parameters;
      sync_image_format(*object);
    }
}

void push_attrib(Context& c, GLbitfield mask) {
  if (reject_inside_begin_end(c)) return;
  if (static_cast<int>(c.attrib_stack.size()) >= kMaxAttribStackDepth)
    return record_error(c, GL_STACK_OVERFLOW);
  // While GL_COLOR_MATERIAL is on, the tracked material terms are the
  // current colour (read lazily): write them in, so the saved material is
  // what the spec's (and Mesa's) material holds at the push.
  latch_color_material(c);
  AttribStackEntry entry{mask, c.state, c.lists.list_base, c.active_texture, {}};
  if (mask & GL_TEXTURE_BIT) entry.texture_parameters = save_bound_parameters(c);
  c.attrib_stack.push_back(std::move(entry));
}

void restore_enables(Context& c, const ServerState& saved) {
  for (const Capability& capability : capabilities()) {
    switch (capability.scope) {
      case CapabilityScope::kServer:
        capability.set(c.state, c.client, 0, capability.get(saved, c.client, 0));
        break;
      case CapabilityScope::kTextureUnit:
        for (int unit = 0; unit < pipeline::kMaxTextureUnits; ++unit)
          capability.set(c.state, c.client, unit, capability.get(saved, c.client, unit));
        break;
      case CapabilityScope::kClient:
        break;
    }
  }
}

template <class Group>
void restore(GLbitfield mask, GLbitfield bit, Group& current, const Group& saved) {
  if (mask & bit) current = saved;
}

// GL_PIXEL_MODE_BIT holds the read buffer, the zoom and glPixelTransfer's
// state, but not the pixel maps: spec 1.5 table 6.20 gives PIXEL_MAP_x no
// attribute group (Mesa keeps them outside its pixel attributes too).
void restore_pixel_mode(GLbitfield mask, PixelState& current, const PixelState& saved) {
  if (!(mask & GL_PIXEL_MODE_BIT)) return;
  const std::array<PixelMap, kPixelMapCount> maps = current.transfer.maps;
  current = saved;
  current.transfer.maps = maps;
}

void pop_attrib(Context& c) {
  if (reject_inside_begin_end(c)) return;
  if (c.attrib_stack.empty()) return record_error(c, GL_STACK_UNDERFLOW);
  const AttribStackEntry entry = std::move(c.attrib_stack.back());
  c.attrib_stack.pop_back();
  const ServerState& saved = entry.saved;
  ServerState& s = c.state;
  // A pop that ends colour-material tracking (GL_ENABLE_BIT or
  // GL_LIGHTING_BIT turning it off or changing its mode) leaves the last
  // tracked colour in the material, as glDisable does (§2.14.3). Groups the
  // pop restores overwrite it.
  latch_color_material(c);
  GLbitfield m = entry.mask;
  restore(m, GL_CURRENT_BIT, s.current, saved.current);
  restore(m, GL_POINT_BIT, s.point, saved.point);
  restore(m, GL_LINE_BIT, s.line, saved.line);
  restore(m, GL_POLYGON_BIT, s.polygon, saved.polygon);
  restore(m, GL_POLYGON_STIPPLE_BIT, s.polygon_stipple_pattern, saved.polygon_stipple_pattern);
  restore_pixel_mode(m, s.pixel, saved.pixel);
  restore(m, GL_LIGHTING_BIT, s.lighting, saved.lighting);
  restore(m, GL_FOG_BIT, s.fog, saved.fog);
  restore(m, GL_DEPTH_BUFFER_BIT, s.depth, saved.depth);
  restore(m, GL_ACCUM_BUFFER_BIT, s.accum, saved.accum);
  restore(m, GL_STENCIL_BUFFER_BIT, s.stencil, saved.stencil);
  restore(m, GL_VIEWPORT_BIT, s.viewport, saved.viewport);
  restore(m, GL_TRANSFORM_BIT, s.transform, saved.transform);
  restore(m, GL_COLOR_BUFFER_BIT, s.color_buffer, saved.color_buffer);
  restore(m, GL_HINT_BIT, s.hints, saved.hints);
  restore(m, GL_EVAL_BIT, s.eval, saved.eval);
  restore(m, GL_TEXTURE_BIT, s.texture, saved.texture);
  restore(m, GL_TEXTURE_BIT, c.active_texture, entry.active_texture);
  if (m & GL_TEXTURE_BIT) restore_textures(c, entry);
  restore(m, GL_SCISSOR_BIT, s.scissor, saved.scissor);
  restore(m, GL_MULTISAMPLE_BIT, s.multisample, saved.multisample);
  restore(m, GL_LIST_BIT, c.lists.list_base, entry.list_base);
  if (m & GL_ENABLE_BIT) restore_enables(c, saved);
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

void glPushAttrib(GLbitfield mask) {
  submit([=](Context& c) { push_attrib(c, mask); });
}

void glPopAttrib(void) {
  submit(pop_attrib);
}

}  // extern "C"
