#include "raster/clip3d.hpp"

#include <algorithm>
#include <cmath>

namespace candela::raster {

namespace {

// The view-volume planes in bit order, as (plane vector, offset): inside when
// dot(plane, v) ≥ offset. Only plane 0 (w ≥ kMinClipW) has an offset.
struct ViewVolumePlane {
  double x, y, z, w, offset;
};
constexpr ViewVolumePlane kViewVolume[kViewVolumePlanes] = {
    {0, 0, 0, 1, kMinClipW}, {1, 0, 0, 1, 0}, {-1, 0, 0, 1, 0}, {0, 1, 0, 1, 0},
    {0, -1, 0, 1, 0},        {0, 0, 1, 1, 0}, {0, 0, -1, 1, 0},
};

}  // namespace

double clip_plane_value(int plane, Vec4 v, std::span<const Vec4> extra_planes) {
  const double x = v.x, y = v.y, z = v.z, w = v.w;
  if (plane < kViewVolumePlanes) {
    const ViewVolumePlane& p = kViewVolume[plane];
    return p.x * x + p.y * y + p.z * z + p.w * w - p.offset;
  }
  const Vec4 p = extra_planes[static_cast<size_t>(plane - kViewVolumePlanes)];
  return p.x * x + p.y * y + p.z * z + p.w * w;
}

void snap_to_plane(int plane, Vec4& v) {
  if (plane == 0) {
    v.w = kMinClipW;
  } else if (plane < kViewVolumePlanes) {
    // Planes 1, 3, 5 are "coordinate ≥ −w", planes 2, 4, 6 "coordinate ≤ w".
    v[(plane - 1) / 2] = (plane % 2 == 1) ? -v.w : v.w;
  }
}

uint32_t clip_outcode(Vec4 v, std::span<const Vec4> extra_planes) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z) || !std::isfinite(v.w)) {
    return kOutcodeNonFinite;
  }
  const size_t extra = std::min<size_t>(extra_planes.size(), kMaxExtraClipPlanes);
  const int plane_count = kViewVolumePlanes + static_cast<int>(extra);
  uint32_t code = 0;
  for (int plane = 0; plane < plane_count; ++plane) {
    if (clip_plane_value(plane, v, extra_planes) < 0) code |= 1u << plane;
  }
  return code;
}

}  // namespace candela::raster
