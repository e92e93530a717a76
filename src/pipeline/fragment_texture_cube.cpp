#include "pipeline/fragment_texture_cube.hpp"

#include <bit>

#include "pipeline/framebuffer.hpp"
#include "pipeline/texture_cube.hpp"

namespace candela::pipeline {
namespace {

struct Direction {
  float x = 0, y = 0, z = 0;
};

// (s, t, r) / q at the centre of pixel (x, y), interpolated
// perspective-correctly.
Direction direction_at(const SetupTriangle& triangle, const std::array<Plane, 4>& planes, int x,
                       int y) {
  const float w = 1.0f / triangle.inverse_w.at(x, y);
  const float s = planes[0].at(x, y) * w, t = planes[1].at(x, y) * w, r = planes[2].at(x, y) * w;
  const float q = planes[3].at(x, y) * w;
  if (q == 1.0f) return {s, t, r};
  const float inverse_q = 1.0f / q;
  return {s * inverse_q, t * inverse_q, r * inverse_q};
}

Direction difference(const Direction& a, const Direction& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}

// λ of the fragment at (x, y) whose direction picked `face`: the
// direction's differences across its quad's row (∂/∂x) and its quad's
// column (∂/∂y), as llvmpipe's ddx / ddy take them per row and column,
// projected onto the fragment's own face.
float cube_fragment_lod(const SetupTriangle& triangle, const std::array<Plane, 4>& planes,
                        const TextureUnit& unit, const CubeFaceCoordinates& face, int x, int y) {
  const int qx = x & ~1, qy = y & ~1;
  const Direction along_x =
      difference(direction_at(triangle, planes, qx + 1, y), direction_at(triangle, planes, qx, y));
  const Direction along_y =
      difference(direction_at(triangle, planes, x, qy + 1), direction_at(triangle, planes, x, qy));
  const CubeFaceDerivatives dx = cube_face_derivatives(face, along_x.x, along_x.y, along_x.z);
  const CubeFaceDerivatives dy = cube_face_derivatives(face, along_y.x, along_y.y, along_y.z);
  return texture_lod(*unit.image, unit.sampler, dx.ds, dx.dt, dy.ds, dy.dt);
}

}  // namespace

CubeFaces prepare_cube_faces(const TextureImage& image, const TextureSampler& sampler) {
  CubeFaces faces;
  for (int f = 0; f < kCubeFaces; ++f)
    faces[static_cast<size_t>(f)] = prepare_cube_face(image, sampler, f);
  return faces;
}

void sample_cube_span(const SetupTriangle& triangle, const std::array<Plane, 4>& planes,
                      const TextureUnit& unit, const CubeFaces& faces, bool needs_lod, int y,
                      int x0, uint64_t mask, float* out) {
  alignas(16) float s[kMaxSpanPixels], t[kMaxSpanPixels], lod[kMaxSpanPixels];
  std::array<uint64_t, kCubeFaces> face_masks{};
  for (uint64_t bits = mask; bits != 0; bits &= bits - 1) {
    const int i = std::countr_zero(bits);
    const Direction d = direction_at(triangle, planes, x0 + i, y);
    const CubeFaceCoordinates c = select_cube_face(d.x, d.y, d.z);
    s[i] = c.s;
    t[i] = c.t;
    face_masks[static_cast<size_t>(c.face)] |= uint64_t{1} << i;
    lod[i] = needs_lod ? cube_fragment_lod(triangle, planes, unit, c, x0 + i, y) : 0.0f;
  }
  for (size_t f = 0; f < face_masks.size(); ++f)
    if (face_masks[f] != 0) faces[f].sample_span(faces[f], s, t, nullptr, lod, face_masks[f], out);
}

}  // namespace candela::pipeline
