// Selection (spec 1.5 §5.2): the name stack, the hit flag with the depth
// range of the primitives that hit, and the hit records written to the
// client's buffer (glSelectBuffer).
//
// Consumes: name-stack commands and the window z of every vertex of a
//   primitive that survived clipping and culling (SelectionSink, fed by
//   pipeline/primitive_capture.hpp) or of a valid raster position.
// Produces: hit records in the selection buffer, each: the number of
//   names, the minimum and the maximum window z since the previous record
//   (each scaled to 2^32 − 1, see scale_hit_depth), then the names from the
//   bottom of the stack up; and the hit count glRenderMode returns.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "gl/gl_headers.hpp"
#include "gl/limits.hpp"
#include "pipeline/primitive_capture.hpp"

namespace candela::gl {

struct SelectionState {
  GLuint* buffer = nullptr;
  GLsizei size = 0;
  bool buffer_given = false;  // glSelectBuffer was called (glRenderMode(GL_SELECT) needs it)
  // Values written, counting those past the end (which are dropped):
  // count > size means the buffer overflowed (§5.2: glRenderMode returns -1).
  size_t count = 0;
  GLint hits = 0;
  std::array<GLuint, kMaxNameStackDepth> names{};
  int depth = 0;
  bool hit = false;  // the hit flag
  float min_z = 1.0f, max_z = 0.0f;
};

// A window z in [0, 1] as a hit record holds it. Mesa multiplies by
// 2^32 − 1 in float (which rounds it to 2^32) and truncates: we do the same,
// so records match it to the bit, except at z = 1, where that product
// leaves the unsigned range (Mesa's cast then yields 0 on x86-64) and the
// spec's value 2^32 − 1 is given.
uint32_t scale_hit_depth(float z);

// Sets the hit flag and widens the depth range by `z`.
void record_hit(SelectionState& selection, float z);

// Writes the pending hit record, if the hit flag is set, and clears the flag.
void write_pending_hit(SelectionState& selection);

// The name-stack commands in selection mode (outside it they are ignored,
// §5.2). Each writes the pending hit record before it changes the stack
// and returns the error it sets, or GL_NO_ERROR. A command in error has no
// effect (§2.5), so it writes no record either: Mesa's glPushName and
// glPopName write it before they find the overflow or underflow.
GLenum init_names(SelectionState& selection);
GLenum push_name(SelectionState& selection, GLuint name);
GLenum pop_name(SelectionState& selection);
GLenum load_name(SelectionState& selection, GLuint name);

// Leaving selection mode: the last record, then the hit count (-1 after an
// overflow); the buffer position, hits and name stack start again.
GLint finish_selection(SelectionState& selection);

// Every vertex of every primitive that reaches it is a hit (after clipping,
// culling and polygon mode: the vertices of the clipped polygon, §5.2).
class SelectionSink final : public pipeline::PrimitiveSink {
 public:
  explicit SelectionSink(SelectionState& selection) : selection_(selection) {}
  void point(const pipeline::CapturedVertex& v) override;
  void line(const pipeline::CapturedVertex& a, const pipeline::CapturedVertex& b,
            bool stipple_reset) override;
  void triangle(const pipeline::CapturedVertex& a, const pipeline::CapturedVertex& b,
                const pipeline::CapturedVertex& c) override;

 private:
  SelectionState& selection_;
};

}  // namespace candela::gl
