#include "gi/radiosity/hemicube.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/transform.hpp"

namespace candela::gi::radiosity {
namespace {

constexpr double kPi = 3.14159265358979323846;

float channel(uint32_t value) {
  return static_cast<float>(value & 255u) / 255.0f;
}

// A unit vector perpendicular to n.
Vec3 perpendicular(Vec3 n) {
  const Vec3 axis = std::abs(n.x) < 0.6f ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  return normalize(cross(n, axis));
}

}  // namespace

void add_item_triangle(ItemTriangles& items, Vec3 a, Vec3 b, Vec3 c, uint32_t id) {
  const uint32_t code = id + 1;
  pipeline::VertexInput v;
  v.color = {channel(code), channel(code >> 8), channel(code >> 16), 1.0f};
  for (const Vec3& p : {a, b, c}) {
    v.position = {p, 1.0f};
    items.vertices.push_back(v);
    items.positions.push_back(p);
  }
  items.item_count = std::max(items.item_count, code);
}

Hemicube::Hemicube(int resolution)
    : resolution_(std::clamp(resolution / 2 * 2, 4, 2048)), pipeline_(1) {
  const int n = resolution_;
  const double da = 4.0 / (static_cast<double>(n) * n);
  std::vector<double> top(static_cast<size_t>(n) * n), side(static_cast<size_t>(n) * (n / 2));
  double sum = 0.0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double px = (x + 0.5) * 2.0 / n - 1.0, py = (y + 0.5) * 2.0 / n - 1.0;
      const double d = px * px + py * py + 1.0;
      top[static_cast<size_t>(y) * n + x] = da / (kPi * d * d);
      sum += top[static_cast<size_t>(y) * n + x];
    }
  for (int z = 0; z < n / 2; ++z)
    for (int x = 0; x < n; ++x) {
      const double px = (x + 0.5) * 2.0 / n - 1.0, pz = (z + 0.5) * 2.0 / n;
      const double d = px * px + pz * pz + 1.0;
      side[static_cast<size_t>(z) * n + x] = pz * da / (kPi * d * d);
      sum += 4.0 * side[static_cast<size_t>(z) * n + x];
    }
  for (double t : top) top_deltas_.push_back(static_cast<float>(t / sum));
  for (double s : side) side_deltas_.push_back(static_cast<float>(s / sum));
  pixels_.resize(static_cast<size_t>(n) * n);
}

void Hemicube::render_face(const ItemTriangles& items, Vec3 centre, Vec3 direction, Vec3 up,
                           bool side, float near, float far) {
  const int n = resolution_, height = side ? n / 2 : n;
  pipeline::Framebuffer framebuffer;
  framebuffer.color = {pixels_.data(), n, height, 0, true, pipeline::ColorFormat::kRgba8};
  framebuffer.depth.width = n, framebuffer.depth.height = height, framebuffer.depth.bits = 24;
  framebuffer.depth.values.assign(static_cast<size_t>(n) * height, (1u << 24) - 1u);
  std::fill(pixels_.begin(), pixels_.begin() + static_cast<std::ptrdiff_t>(n) * height, 0u);
  // The face's frustum planes through the centre, as inward normals: left,
  // right, top, and bottom (the side faces' bottom is the base plane).
  const Vec3 right = normalize(cross(direction, up));
  const std::array<Vec3, 4> planes{direction + right, direction - right, direction - up,
                                   side ? up : direction + up};
  face_vertices_.clear();
  for (size_t t = 0; t + 2 < items.positions.size(); t += 3) {
    bool outside = false;
    for (const Vec3& plane : planes) {
      outside = dot(items.positions[t] - centre, plane) < 0.0f &&
                dot(items.positions[t + 1] - centre, plane) < 0.0f &&
                dot(items.positions[t + 2] - centre, plane) < 0.0f;
      if (outside) break;
    }
    if (!outside)
      face_vertices_.insert(face_vertices_.end(),
                            items.vertices.begin() + static_cast<std::ptrdiff_t>(t),
                            items.vertices.begin() + static_cast<std::ptrdiff_t>(t + 3));
  }
  if (face_vertices_.empty()) return;
  pipeline::DrawState state;
  state.modelview = look_at(centre, centre + direction, up);
  // The side faces keep the upper half of the view: y from 0 to 1 at z = −1.
  state.projection = frustum(-near, near, side ? 0.0f : -near, near, near, far);
  state.viewport = {0, 0, n, height, 0.0, 1.0};
  state.shade_model = pipeline::ShadeModel::kFlat;
  state.depth_test_enabled = true;
  pipeline_.draw(state, pipeline::Primitive::kTriangles, face_vertices_, framebuffer);
  pipeline_.finish();
}

void Hemicube::add_form_factors(const ItemTriangles& items, Vec3 centre, Vec3 normal, float near,
                                float far, std::span<float> form_factors) {
  if (items.vertices.empty() || !(near > 0.0f) || !(far > near) || !std::isfinite(far)) return;
  const Vec3 n = normalize(normal);
  if (!(length(n) > 0.5f)) return;
  const Vec3 u = perpendicular(n), v = cross(n, u);
  const auto accumulate = [this, &form_factors](std::span<const float> deltas, size_t count) {
    for (size_t i = 0; i < count; ++i) {
      const uint32_t code = pixels_[i] & 0xffffffu;
      if (code != 0 && code - 1 < form_factors.size()) form_factors[code - 1] += deltas[i];
    }
  };
  const size_t n2 = static_cast<size_t>(resolution_) * resolution_;
  render_face(items, centre, n, v, false, near, far);
  accumulate(top_deltas_, n2);
  for (const Vec3& direction : {u, -u, v, -v}) {
    render_face(items, centre, direction, n, true, near, far);
    accumulate(side_deltas_, n2 / 2);
  }
}

}  // namespace candela::gi::radiosity
