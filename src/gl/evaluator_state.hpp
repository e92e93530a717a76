// The evaluator maps (spec 1.5 §5.1, table 6.27): for each of the nine map
// targets of table 5.1, one curve map (GL_MAP1_*) and one surface map
// (GL_MAP2_*), each with its order, domain and control points. The maps are
// not in an attribute group (table 6.27 gives them none), so they live in
// the Context, not in ServerState; the enables and the grids are GL_EVAL_BIT
// (gl/server_state.hpp, EvalState).
//
// Initially every map has order 1, the domain [0, 1] (× [0, 1]) and one
// control point holding the target's default (table 6.27): white, index 1,
// normal (0, 0, 1), texture coordinates (0, 0, 0, 1), vertex (0, 0, 0, 1).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "gl/gl_headers.hpp"

namespace candela::gl {

// The targets in GL enum order (GL_MAP1_COLOR_4 + index, GL_MAP2_COLOR_4 +
// index), as EvalState's enable bits number them.
enum class MapTarget : int {
  kColor4,
  kIndex,
  kNormal,
  kTextureCoord1,
  kTextureCoord2,
  kTextureCoord3,
  kTextureCoord4,
  kVertex3,
  kVertex4,
};
inline constexpr int kMapTargets = 9;

// k of table 5.1: the values each control point holds.
int map_components(MapTarget target);

// GL_MAP1_* / GL_MAP2_* as a target, or nothing for another enum.
std::optional<MapTarget> map1_target(GLenum name);
std::optional<MapTarget> map2_target(GLenum name);

struct Map1 {
  int order = 1;
  float u1 = 0, u2 = 1;
  std::vector<float> points;  // order · k values
};

struct Map2 {
  int uorder = 1, vorder = 1;
  float u1 = 0, u2 = 1, v1 = 0, v2 = 1;
  std::vector<float> points;  // uorder · vorder · k values, v varying fastest
};

struct EvaluatorMaps {
  EvaluatorMaps();
  std::array<Map1, kMapTargets> map1;
  std::array<Map2, kMapTargets> map2;

  Map1& curve(MapTarget target) { return map1[static_cast<size_t>(target)]; }
  const Map1& curve(MapTarget target) const { return map1[static_cast<size_t>(target)]; }
  Map2& surface(MapTarget target) { return map2[static_cast<size_t>(target)]; }
  const Map2& surface(MapTarget target) const { return map2[static_cast<size_t>(target)]; }
};

}  // namespace candela::gl
