// glEnable, glDisable, glIsEnabled over the table of gl/capabilities.hpp.
#include "gl/capabilities.hpp"
#include "gl/dispatch.hpp"
#include "gl/lighting_state.hpp"

namespace candela::gl {
namespace {

void set_capability(Context& c, GLenum cap, bool on) {
  if (reject_inside_begin_end(c)) return;
  const Capability* capability = find_capability(cap);
  if (!capability) return record_error(c, GL_INVALID_ENUM);
  if (cap == GL_COLOR_MATERIAL && !on) latch_color_material(c);
  set_enabled(c, *capability, on);
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" void glEnable(GLenum cap) {
  submit([=](Context& c) { set_capability(c, cap, true); });
}

extern "C" void glDisable(GLenum cap) {
  submit([=](Context& c) { set_capability(c, cap, false); });
}

extern "C" GLboolean glIsEnabled(GLenum cap) {
  GLboolean result = GL_FALSE;
  with_context([&](Context& c) {
    if (reject_inside_begin_end(c)) return;
    const Capability* capability = find_capability(cap);
    if (!capability) return record_error(c, GL_INVALID_ENUM);
    result = is_enabled(c, *capability) ? GL_TRUE : GL_FALSE;
  });
  return result;
}
