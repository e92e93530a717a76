// Small value-type vectors: Vec2, Vec3, Vec4 (float by default, as OpenGL's
// pipeline computes in single precision), with integer and double variants.
// Trivially copyable, constexpr where the operation allows.
#pragma once

#include <cmath>
#include <cstdint>
#include <type_traits>

namespace candela {

template <class T>
struct Vec2T {
  T x{}, y{};

  constexpr Vec2T() = default;
  constexpr Vec2T(T x_value, T y_value) : x(x_value), y(y_value) {}
  template <class U>
  constexpr explicit Vec2T(Vec2T<U> other)
      : x(static_cast<T>(other.x)), y(static_cast<T>(other.y)) {}

  constexpr T& operator[](int i) { return i == 0 ? x : y; }
  constexpr T operator[](int i) const { return i == 0 ? x : y; }
  friend constexpr bool operator==(Vec2T, Vec2T) = default;
};

template <class T>
struct Vec3T {
  T x{}, y{}, z{};

  constexpr Vec3T() = default;
  constexpr Vec3T(T x_value, T y_value, T z_value) : x(x_value), y(y_value), z(z_value) {}
  template <class U>
  constexpr explicit Vec3T(Vec3T<U> other)
      : x(static_cast<T>(other.x)), y(static_cast<T>(other.y)), z(static_cast<T>(other.z)) {}

  constexpr T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr T operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr Vec2T<T> xy() const { return {x, y}; }
  friend constexpr bool operator==(Vec3T, Vec3T) = default;
};

template <class T>
struct Vec4T {
  T x{}, y{}, z{}, w{};

  constexpr Vec4T() = default;
  constexpr Vec4T(T x_value, T y_value, T z_value, T w_value)
      : x(x_value), y(y_value), z(z_value), w(w_value) {}
  constexpr Vec4T(Vec3T<T> v, T w_value) : x(v.x), y(v.y), z(v.z), w(w_value) {}
  template <class U>
  constexpr explicit Vec4T(Vec4T<U> other)
      : x(static_cast<T>(other.x)),
        y(static_cast<T>(other.y)),
        z(static_cast<T>(other.z)),
        w(static_cast<T>(other.w)) {}

  constexpr T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w)); }
  constexpr T operator[](int i) const { return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w)); }
  constexpr Vec3T<T> xyz() const { return {x, y, z}; }
  constexpr Vec2T<T> xy() const { return {x, y}; }
  friend constexpr bool operator==(Vec4T, Vec4T) = default;
};

using Vec2 = Vec2T<float>;
using Vec3 = Vec3T<float>;
using Vec4 = Vec4T<float>;
using Vec2d = Vec2T<double>;
using Vec3d = Vec3T<double>;
using Vec4d = Vec4T<double>;
using Vec2i = Vec2T<int32_t>;
using Vec3i = Vec3T<int32_t>;

template <class V>
inline constexpr int kDimension = 0;
template <class T>
inline constexpr int kDimension<Vec2T<T>> = 2;
template <class T>
inline constexpr int kDimension<Vec3T<T>> = 3;
template <class T>
inline constexpr int kDimension<Vec4T<T>> = 4;

// Any of the vector types above; the component-wise operations below are
// written once for all of them.
template <class V>
concept Vector = kDimension<V> >
0;

template <Vector V>
using ScalarOf = std::remove_cvref_t<decltype(V{}.x)>;

template <Vector V, class Op>
constexpr V componentwise(V a, V b, Op op) {
  V r;
  for (int i = 0; i < kDimension<V>; ++i) r[i] = op(a[i], b[i]);
  return r;
}

template <Vector V>
constexpr V operator+(V a, V b) {
  return componentwise(a, b, [](auto p, auto q) { return p + q; });
}
template <Vector V>
constexpr V operator-(V a, V b) {
  return componentwise(a, b, [](auto p, auto q) { return p - q; });
}
template <Vector V>
constexpr V operator*(V a, V b) {
  return componentwise(a, b, [](auto p, auto q) { return p * q; });
}
template <Vector V>
constexpr V operator*(V a, ScalarOf<V> s) {
  return componentwise(a, a, [s](auto p, auto) { return p * s; });
}
template <Vector V>
constexpr V operator*(ScalarOf<V> s, V a) {
  return a * s;
}
template <Vector V>
constexpr V operator/(V a, ScalarOf<V> s) {
  return componentwise(a, a, [s](auto p, auto) { return p / s; });
}
template <Vector V>
constexpr V operator-(V a) {
  return componentwise(a, a, [](auto p, auto) { return -p; });
}
template <Vector V>
constexpr V& operator+=(V& a, V b) {
  return a = a + b;
}
template <Vector V>
constexpr V& operator-=(V& a, V b) {
  return a = a - b;
}
template <Vector V>
constexpr V& operator*=(V& a, ScalarOf<V> s) {
  return a = a * s;
}
template <Vector V>
constexpr ScalarOf<V> dot(V a, V b) {
  ScalarOf<V> sum{};
  for (int i = 0; i < kDimension<V>; ++i) sum += a[i] * b[i];
  return sum;
}
template <Vector V>
constexpr V min(V a, V b) {
  return componentwise(a, b, [](auto p, auto q) { return q < p ? q : p; });
}
template <Vector V>
constexpr V max(V a, V b) {
  return componentwise(a, b, [](auto p, auto q) { return p < q ? q : p; });
}

template <class T>
constexpr Vec3T<T> cross(Vec3T<T> a, Vec3T<T> b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// The z component of the 3-D cross product: twice the signed area of the
// triangle (0, a, b), positive when b is counter-clockwise from a.
template <class T>
constexpr T cross(Vec2T<T> a, Vec2T<T> b) {
  return a.x * b.y - a.y * b.x;
}

template <Vector V>
auto length(V v) {
  return std::sqrt(dot(v, v));
}

// Unit vector in the direction of v; the zero vector stays zero rather than
// becoming NaN, as OpenGL's normalisation of a zero normal does in practice.
template <Vector V>
V normalize(V v) {
  auto len = length(v);
  using T = decltype(len);
  return len > T(0) ? v / len : v;
}

template <Vector V>
constexpr V lerp(V a, V b, ScalarOf<V> t) {
  return a + (b - a) * t;
}

// The point of a homogeneous coordinate: (x/w, y/w, z/w).
template <class T>
constexpr Vec3T<T> perspective_divide(Vec4T<T> p) {
  return {p.x / p.w, p.y / p.w, p.z / p.w};
}

}  // namespace candela
