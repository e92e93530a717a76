// glMap1 / glMap2 and glGetMap (spec 1.5 §5.1, §6.1.8): defining a map
// from the caller's control points, and reading a map back.
//
// Consumes: the caller's arguments. A definition is read in two steps so a
// display list can hold it (§5.4: the control points are copied when the
// command is compiled): read_map1/read_map2 copy the points, packed as
// EvaluatorMaps keeps them, from the caller's memory at the call; the
// define_* commands then validate and store, at execution.
// Produces: the context's EvaluatorMaps (gl/evaluator_state.hpp), errors.
#pragma once

#include <vector>

#include "gl/context.hpp"
#include "gl/gl_headers.hpp"

namespace candela::gl {

// glMap1's arguments with its control points copied out. `points` is
// empty when the arguments are invalid (nothing is read then: an invalid
// call must not touch the caller's memory).
struct Map1Definition {
  GLenum target = 0;
  float u1 = 0, u2 = 0;
  GLint stride = 0, order = 0;
  bool points_given = false;  // points != nullptr
  std::vector<float> points;
};
struct Map2Definition {
  GLenum target = 0;
  float u1 = 0, u2 = 0, v1 = 0, v2 = 0;
  GLint ustride = 0, uorder = 0, vstride = 0, vorder = 0;
  bool points_given = false;
  std::vector<float> points;  // v varying fastest, as Map2 keeps them
};

template <class T>
Map1Definition read_map1(GLenum target, T u1, T u2, GLint stride, GLint order, const T* points);
template <class T>
Map2Definition read_map2(GLenum target, T u1, T u2, GLint ustride, GLint uorder, T v1, T v2,
                         GLint vstride, GLint vorder, const T* points);

// The errors, in Mesa's order: GL_INVALID_OPERATION inside glBegin/glEnd;
// GL_INVALID_VALUE for u1 == u2 (v1 == v2), an order outside
// [1, GL_MAX_EVAL_ORDER] or no points; GL_INVALID_ENUM for another target;
// GL_INVALID_VALUE for a stride below k (table 5.1); GL_INVALID_OPERATION
// while the active texture unit is not GL_TEXTURE0 (spec 1.5 §2.7: the
// evaluators feed unit 0 only; Mesa checks it too).
void define_map1(Context& context, const Map1Definition& definition);
void define_map2(Context& context, const Map2Definition& definition);

// glGetMap: the values of `query` (GL_COEFF, GL_ORDER, GL_DOMAIN) for
// `target`, or nothing with GL_INVALID_ENUM (a bad target or query) or
// GL_INVALID_OPERATION (inside glBegin/glEnd).
std::vector<double> get_map(Context& context, GLenum target, GLenum query);

}  // namespace candela::gl
