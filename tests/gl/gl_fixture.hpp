// A GL context made current for one test, with every draw that reaches the
// pipeline recorded (white-box: Context::draw_observer).
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "gl/context.hpp"
#include "gl/dispatch.hpp"
#include "gl/gl_headers.hpp"

namespace candela::gl::testing {

struct RecordedDraw {
  pipeline::Primitive primitive;
  std::vector<pipeline::VertexInput> vertices;
};

class GlTest : public ::testing::Test {
 public:  // helper functions of the tests use the fixture too
  GlTest() {
    set_current_context(&context);
    context.draw_observer = [this](pipeline::Primitive primitive,
                                   std::span<const pipeline::VertexInput> vertices) {
      draws.push_back({primitive, {vertices.begin(), vertices.end()}});
    };
  }
  ~GlTest() override { set_current_context(nullptr); }

  // glGetError without depending on the state helper's glGetError.
  GLenum take_error() {
    const GLenum error = context.error;
    context.error = GL_NO_ERROR;
    return error;
  }

  Context context{ContextConfig{}};
  std::vector<RecordedDraw> draws;
};

}  // namespace candela::gl::testing
