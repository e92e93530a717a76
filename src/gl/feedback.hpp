// Feedback (spec 1.5 §5.3): instead of rasterizing, the GL writes what it
// would rasterize into the client's float buffer (glFeedbackBuffer).
//
// Consumes: the primitives after clipping, culling and polygon mode
//   (FeedbackSink, fed by pipeline/primitive_capture.hpp), the raster
//   position of glBitmap / glDrawPixels / glCopyPixels, glPassThrough values.
// Produces: tokens, each followed by its vertices (table 5.1):
//   GL_POINT_TOKEN v, GL_LINE_TOKEN or GL_LINE_RESET_TOKEN v v,
//   GL_POLYGON_TOKEN n v…, GL_BITMAP_TOKEN v, GL_DRAW_PIXEL_TOKEN v,
//   GL_COPY_PIXEL_TOKEN v, GL_PASS_THROUGH_TOKEN value; a vertex is
//   x y (GL_2D), x y z (GL_3D), x y z r g b a (GL_3D_COLOR), and those plus
//   s t r q (GL_3D_COLOR_TEXTURE), or x y z w r g b a s t r q
//   (GL_4D_COLOR_TEXTURE), in window coordinates with w the clip w.
//   Tokens are written as floats, as every value is.
#pragma once

#include <cstddef>

#include "core/vec.hpp"
#include "gl/gl_headers.hpp"
#include "pipeline/primitive_capture.hpp"

namespace candela::gl {

struct FeedbackState {
  GLfloat* buffer = nullptr;
  GLsizei size = 0;
  GLenum type = GL_2D;
  bool buffer_given = false;  // glFeedbackBuffer was called
  // Values written, counting those past the end (which are dropped):
  // count > size means the buffer overflowed (glRenderMode returns -1).
  size_t count = 0;
};

// GL_2D … GL_4D_COLOR_TEXTURE; false for another enum.
bool is_feedback_type(GLenum type);

void write_feedback_value(FeedbackState& feedback, float value);
void write_feedback_vertex(FeedbackState& feedback, const pipeline::CapturedVertex& vertex);

// Leaving feedback mode: the number of values written, or -1 after an
// overflow; the buffer position starts again.
GLint finish_feedback(FeedbackState& feedback);

// Points, lines and (after clipping, triangles of) polygons, as tokens.
class FeedbackSink final : public pipeline::PrimitiveSink {
 public:
  explicit FeedbackSink(FeedbackState& feedback) : feedback_(feedback) {}
  void point(const pipeline::CapturedVertex& v) override;
  void line(const pipeline::CapturedVertex& a, const pipeline::CapturedVertex& b,
            bool stipple_reset) override;
  void triangle(const pipeline::CapturedVertex& a, const pipeline::CapturedVertex& b,
                const pipeline::CapturedVertex& c) override;

 private:
  FeedbackState& feedback_;
};

}  // namespace candela::gl
