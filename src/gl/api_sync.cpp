// glFlush and glFinish (spec §5.5): both wait for the pipeline, because an
// OSMesa program reads its buffer after either.
#include "gl/dispatch.hpp"

namespace {
void finish_pipeline(candela::gl::Context& c) {
  if (candela::gl::reject_inside_begin_end(c)) return;
  c.pipeline.finish();
}
}  // namespace

extern "C" void glFlush(void) {
  candela::gl::with_context(finish_pipeline);
}

extern "C" void glFinish(void) {
  candela::gl::with_context(finish_pipeline);
}
