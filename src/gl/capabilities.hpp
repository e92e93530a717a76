// The capabilities of glEnable / glDisable / glIsEnabled (spec 1.5 §2.x–4.x,
// table 6.x "enable" attributes): one table of GL enum → the flag in the
// context it switches. glPopAttrib(GL_ENABLE_BIT) restores through it too.
#pragma once

#include <span>

#include "gl/context.hpp"

namespace candela::gl {

enum class CapabilityScope : uint8_t {
  kServer,       // one flag in ServerState (saved by GL_ENABLE_BIT)
  kTextureUnit,  // one flag per texture unit, of the active unit (§3.8.15)
  // Client arrays: glIsEnabled reports them and Mesa's glEnable accepts
  // them (legacy behaviour), but they are client state, not GL_ENABLE_BIT.
  kClient,
};

// `unit` is the texture unit for kTextureUnit and the texture-coordinate
// array for GL_TEXTURE_COORD_ARRAY; other rows ignore it.
struct Capability {
  GLenum name;
  CapabilityScope scope;
  bool (*get)(const ServerState&, const ClientState&, int unit);
  void (*set)(ServerState&, ClientState&, int unit, bool on);
};

std::span<const Capability> capabilities();

// The flag for the context's current active texture unit and client
// active texture.
bool is_enabled(const Context& context, const Capability& capability);
void set_enabled(Context& context, const Capability& capability, bool on);

// The table row of `name`, or nullptr for an enum glEnable does not accept.
const Capability* find_capability(GLenum name);

}  // namespace candela::gl
