// The raster renderer of a scene: every object tessellated (scene/
// tessellate.hpp) and drawn through the one pipeline the GL API drives
// (pipeline::Pipeline), lit by shade/'s OpenGL lighting equation.
//
// Consumes: a scene::Scene and the render options (shading, size, threads).
// Produces: the image as float RGBA, row 0 at the top, colours as the
//   OpenGL pipeline computes them (display values in [0, 1], not linear
//   radiance), and what was drawn.
//
// How the scene maps onto OpenGL state:
// - camera: gluLookAt(eye, target, up) and gluPerspective(fov_y, w / h,
//   near, far) or glOrtho(box, near, far); near/far from the scene's bounds
//   when the scene leaves them 0; glViewport(0, 0, w, h);
// - lights: the first shade::kMaxLights (GL_MAX_LIGHTS = 8) lights, in eye
//   space as glLight would store them; a directional light's position is
//   (−direction, 0); an area light is a point light at its centre;
// - light model: the scene's ambient, local viewer and two-sided lighting
//   (open quads and disks are lit on the side the camera sees);
// - per object: glMaterial (front = back), modelview = view × transform,
//   GL_NORMALIZE, depth test GL_LESS on a 24-bit depth buffer, no culling;
// - shading: flat (glShadeModel(GL_FLAT) over face normals), Gouraud
//   (GL_SMOOTH) or per-fragment Phong (GL_WIN_phong_shading);
// - antialiasing: supersampling with a box filter, and jittered sampling —
//   the scene drawn once per sample with the projection shifted by a
//   sub-pixel offset and the images averaged, the accumulation-buffer
//   antialiasing of the Red Book (chapter 10, "Scene Antialiasing"), with
//   stratified offsets from a seeded generator (RasterOptions).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/image.hpp"
#include "core/mat.hpp"
#include "scene/scene.hpp"
#include "scene/tessellate.hpp"

namespace candela::render {

enum class Shading { kFlat, kGouraud, kPhong };

struct RasterOptions {
  Shading shading = Shading::kGouraud;
  Vec2i size{0, 0};      // 0: the camera's size
  int thread_count = 0;  // 0: CANDELA_THREADS or all cores
  // Antialiasing by supersampling: the scene is rendered at supersampling ×
  // the size and each output pixel is the mean of its supersampling²
  // samples (a box filter). The caller keeps size × supersampling within
  // scene::kMaxImageSide.
  int supersampling = 1;
  // Jittered sampling: `samples` renders, each shifted by an offset in
  // [−½, ½)² of a pixel — one per cell of a ⌈√samples⌉² grid, at a random
  // place in it, cells taken in a shuffled order — averaged. 1: one render
  // through the pixel centres. The offsets depend on `seed` only, so an
  // image is reproducible (and independent of the thread count).
  int samples = 1;
  uint32_t seed = 0;
  // A progress bar on stderr (core/progress.hpp: only on a terminal, only
  // after a second), advanced by the triangles submitted.
  bool progress = false;
};

struct RasterResult {
  ImageRgbaF image;
  size_t triangles = 0;
  int lights_used = 0;
  std::vector<std::string> warnings;
};

RasterResult render_raster(const scene::Scene& scene, const RasterOptions& options);

// The sub-pixel offsets of jittered sampling (RasterOptions::samples, seed).
std::vector<Vec2> jitter_offsets(int samples, uint32_t seed);

// The matrices render_raster uses (exposed for tests and `candela info`).
Mat4 view_matrix(const scene::Camera& camera);
Mat4 projection_matrix(const scene::Camera& camera, Vec2i size, float near, float far);
// The camera's near and far planes, or where the scene gives none, planes
// enclosing `bounds` seen through `view` (for every renderer that rasterizes).
void clip_distances(const scene::Scene& scene, const scene::Bounds& bounds, const Mat4& view,
                    float& near, float& far);

const char* shading_name(Shading shading);

}  // namespace candela::render
