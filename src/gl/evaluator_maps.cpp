#include "gl/evaluator_maps.hpp"

#include "gl/dispatch.hpp"
#include "gl/limits.hpp"

namespace candela::gl {
namespace {

bool valid_order(GLint order) {
  return order >= 1 && order <= kMaxEvalOrder;
}

// k of table 5.1 for a GL_MAP1_* (GL_MAP2_*) target, 0 for another enum.
int components_of(std::optional<MapTarget> target) {
  return target ? map_components(*target) : 0;
}

// Appends `k` values of the control point at `point`, as floats.
template <class T>
void append_point(std::vector<float>& out, const T* point, int k) {
  for (int c = 0; c < k; ++c) out.push_back(static_cast<float>(point[c]));
}

}  // namespace

template <class T>
Map1Definition read_map1(GLenum target, T u1, T u2, GLint stride, GLint order, const T* points) {
  Map1Definition d{
      target, static_cast<float>(u1), static_cast<float>(u2), stride, order, points != nullptr, {}};
  const int k = components_of(map1_target(target));
  if (k == 0 || !points || !valid_order(order) || stride < k) return d;
  d.points.reserve(static_cast<size_t>(order * k));
  for (GLint i = 0; i < order; ++i)
    append_point(d.points, points + static_cast<size_t>(i) * static_cast<size_t>(stride), k);
  return d;
}

template <class T>
Map2Definition read_map2(GLenum target, T u1, T u2, GLint ustride, GLint uorder, T v1, T v2,
                         GLint vstride, GLint vorder, const T* points) {
  Map2Definition d{target,
                   static_cast<float>(u1),
                   static_cast<float>(u2),
                   static_cast<float>(v1),
                   static_cast<float>(v2),
                   ustride,
                   uorder,
                   vstride,
                   vorder,
                   points != nullptr,
                   {}};
  const int k = components_of(map2_target(target));
  if (k == 0 || !points || !valid_order(uorder) || !valid_order(vorder) || ustride < k ||
      vstride < k)
    return d;
  d.points.reserve(static_cast<size_t>(uorder * vorder * k));
  for (GLint i = 0; i < uorder; ++i)
    for (GLint j = 0; j < vorder; ++j)
      append_point(d.points,
                   points + static_cast<size_t>(i) * static_cast<size_t>(ustride) +
                       static_cast<size_t>(j) * static_cast<size_t>(vstride),
                   k);
  return d;
}

template Map1Definition read_map1(GLenum, GLfloat, GLfloat, GLint, GLint, const GLfloat*);
template Map1Definition read_map1(GLenum, GLdouble, GLdouble, GLint, GLint, const GLdouble*);
template Map2Definition read_map2(GLenum, GLfloat, GLfloat, GLint, GLint, GLfloat, GLfloat, GLint,
                                  GLint, const GLfloat*);
template Map2Definition read_map2(GLenum, GLdouble, GLdouble, GLint, GLint, GLdouble, GLdouble,
                                  GLint, GLint, const GLdouble*);

void define_map1(Context& context, const Map1Definition& d) {
  if (reject_inside_begin_end(context)) return;
  if (d.u1 == d.u2 || !valid_order(d.order) || !d.points_given)
    return record_error(context, GL_INVALID_VALUE);
  const std::optional<MapTarget> target = map1_target(d.target);
  if (!target) return record_error(context, GL_INVALID_ENUM);
  if (d.stride < map_components(*target)) return record_error(context, GL_INVALID_VALUE);
  if (context.active_texture != GL_TEXTURE0) return record_error(context, GL_INVALID_OPERATION);
  Map1& map = context.evaluator_maps.curve(*target);
  map.order = d.order;
  map.u1 = d.u1;
  map.u2 = d.u2;
  map.points = d.points;
}

void define_map2(Context& context, const Map2Definition& d) {
  if (reject_inside_begin_end(context)) return;
  if (d.u1 == d.u2 || d.v1 == d.v2 || !valid_order(d.uorder) || !valid_order(d.vorder) ||
      !d.points_given)
    return record_error(context, GL_INVALID_VALUE);
  const std::optional<MapTarget> target = map2_target(d.target);
  if (!target) return record_error(context, GL_INVALID_ENUM);
  const int k = map_components(*target);
  if (d.ustride < k || d.vstride < k) return record_error(context, GL_INVALID_VALUE);
  if (context.active_texture != GL_TEXTURE0) return record_error(context, GL_INVALID_OPERATION);
  Map2& map = context.evaluator_maps.surface(*target);
  map.uorder = d.uorder;
  map.vorder = d.vorder;
  map.u1 = d.u1;
  map.u2 = d.u2;
  map.v1 = d.v1;
  map.v2 = d.v2;
  map.points = d.points;
}

namespace {

std::vector<double> as_doubles(std::initializer_list<float> values) {
  return {values.begin(), values.end()};
}

std::vector<double> query_map1(const Map1& map, GLenum query) {
  switch (query) {
    case GL_COEFF:
      return {map.points.begin(), map.points.end()};
    case GL_ORDER:
      return {static_cast<double>(map.order)};
    default:  // GL_DOMAIN
      return as_doubles({map.u1, map.u2});
  }
}

std::vector<double> query_map2(const Map2& map, GLenum query) {
  switch (query) {
    case GL_COEFF:
      return {map.points.begin(), map.points.end()};
    case GL_ORDER:
      return {static_cast<double>(map.uorder), static_cast<double>(map.vorder)};
    default:  // GL_DOMAIN
      return as_doubles({map.u1, map.u2, map.v1, map.v2});
  }
}

}  // namespace

std::vector<double> get_map(Context& context, GLenum target, GLenum query) {
  if (reject_inside_begin_end(context)) return {};
  const std::optional<MapTarget> curve = map1_target(target);
  const std::optional<MapTarget> surface = map2_target(target);
  if (!curve && !surface) {
    record_error(context, GL_INVALID_ENUM);
    return {};
  }
  if (query != GL_COEFF && query != GL_ORDER && query != GL_DOMAIN) {
    record_error(context, GL_INVALID_ENUM);
    return {};
  }
  return curve ? query_map1(context.evaluator_maps.curve(*curve), query)
               : query_map2(context.evaluator_maps.surface(*surface), query);
}

}  // namespace candela::gl
