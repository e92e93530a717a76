// Multisampling's one command (spec 1.5 §4.1.3): glSampleCoverage. The
// enables (GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE, …) are in
// capabilities.cpp, the samples themselves in pipeline/multisample.hpp.
#include "gl/dispatch.hpp"

namespace candela::gl {
namespace {

void sample_coverage(Context& c, GLclampf value, GLboolean invert) {
  if (reject_inside_begin_end(c)) return;
  // Clamped to [0, 1] as every GLclampf (§2.3); NaN as 0, as Mesa.
  c.state.multisample.sample_coverage_value = value >= 1.0f ? 1.0f : (value > 0.0f ? value : 0.0f);
  c.state.multisample.sample_coverage_invert = invert != GL_FALSE;
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

void glSampleCoverage(GLclampf value, GLboolean invert) {
  submit([=](Context& c) { sample_coverage(c, value, invert); });
}
void glSampleCoverageARB(GLclampf value, GLboolean invert) {
  glSampleCoverage(value, invert);
}

}  // extern "C"
