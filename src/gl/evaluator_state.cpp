#include "gl/evaluator_state.hpp"

namespace candela::gl {
namespace {

// Table 5.1's k and table 6.27's initial control point, per target.
struct TargetInfo {
  int components;
  std::array<float, 4> initial;
};
constexpr std::array<TargetInfo, kMapTargets> kTargets{{
    {4, {1, 1, 1, 1}},  // COLOR_4
    {1, {1, 0, 0, 0}},  // INDEX
    {3, {0, 0, 1, 0}},  // NORMAL
    {1, {0, 0, 0, 0}},  // TEXTURE_COORD_1
    {2, {0, 0, 0, 0}},  // TEXTURE_COORD_2
    {3, {0, 0, 0, 0}},  // TEXTURE_COORD_3
    {4, {0, 0, 0, 1}},  // TEXTURE_COORD_4
    {3, {0, 0, 0, 0}},  // VERTEX_3
    {4, {0, 0, 0, 1}},  // VERTEX_4
}};

std::optional<MapTarget> target_from(GLenum name, GLenum first) {
  if (name < first || name >= first + kMapTargets) return std::nullopt;
  return static_cast<MapTarget>(name - first);
}

}  // namespace

int map_components(MapTarget target) {
  return kTargets[static_cast<size_t>(target)].components;
}

std::optional<MapTarget> map1_target(GLenum name) {
  return target_from(name, GL_MAP1_COLOR_4);
}

std::optional<MapTarget> map2_target(GLenum name) {
  return target_from(name, GL_MAP2_COLOR_4);
}

EvaluatorMaps::EvaluatorMaps() {
  for (size_t t = 0; t < kMapTargets; ++t) {
    const TargetInfo& info = kTargets[t];
    const auto k = static_cast<size_t>(info.components);
    map1[t].points.assign(info.initial.begin(), info.initial.begin() + k);
    map2[t].points.assign(info.initial.begin(), info.initial.begin() + k);
  }
}

}  // namespace candela::gl
