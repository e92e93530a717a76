// The hidden-surface test scene shared by `explain zbuffer-vs-painter` and
// the demo: three bars overlapping in a cycle (each in front of the next)
// and two triangles that pierce each other, in window space (y up, larger z
// farther), with the painter's (Newell) and z-buffer images of it.
#pragma once

#include <vector>

#include "core/image.hpp"
#include "raster/painter.hpp"

namespace candela::explain {

inline constexpr int kSceneWidth = 160, kSceneHeight = 100;

std::vector<raster::DepthPolygon> hidden_surface_scene();

struct HiddenSurfaceImages {
  raster::NewellSortResult sort;  // with the trace of steps
  ImageRgba8 painter, zbuffer;    // window rows (row r = y = r), not flipped
  DepthBuffer depth;
};

HiddenSurfaceImages render_hidden_surface_scene(Rgba8 background);

// Depth as grey (near dark, far light; cleared pixels white), flipped for display.
ImageRgba8 depth_as_grey(const DepthBuffer& depth);

}  // namespace candela::explain
