#include "gl/context.hpp"

namespace candela::gl {

Context::Context(const ContextConfig& context_config) : config(context_config) {
  framebuffer.depth.bits = config.depth_bits;
  framebuffer.stencil.bits = config.stencil_bits;
}

}  // namespace candela::gl
