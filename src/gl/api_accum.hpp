// The accumulation buffer's GL side (spec 1.5 §4.2.4): glAccum lives in
// api_accum.cpp; glClear (api_fragment.cpp) calls clear_accum for
// GL_ACCUM_BUFFER_BIT.
#pragma once

#include "gl/context.hpp"

namespace candela::gl {

// glClear(GL_ACCUM_BUFFER_BIT): the scissor box (or the whole buffer) set
// to glClearAccum's value; the colour mask does not apply. Nothing without
// an accumulation buffer (Mesa records no error either).
void clear_accum(Context& context);

}  // namespace candela::gl
