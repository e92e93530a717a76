// The radiosity renderer of a scene, `--renderer radiosity`
// (gi/radiosity/, docs/radiosity.md): every object tessellated (scene/
// tessellate.hpp) into world-space patches and elements, emitters = the
// materials' emission (an area light's quad), ρ = the materials'
// reflectivity; solved by progressive refinement or Gauss–Seidel with
// hemicube or ray-cast form factors; displayed from the scene camera by
// Gouraud interpolation of the vertex radiances through the pipeline
// (lighting off, depth test on, float colour target).
//
// Consumes: a scene::Scene and RadiosityOptions (or a saved solution).
// Produces: linear radiance (HDR) as float RGBA, row 0 at the top, as the
//   path tracer does; the solve's statistics; optionally the solution file.
//
// Point, spot and directional lights shoot first, straight to the elements
// with shadow rays (gi/radiosity/delta_lights.hpp); an area light is its
// emitting quad.
#pragma once

#include <string>
#include <vector>

#include "core/image.hpp"
#include "core/result.hpp"
#include "gi/radiosity/display_mesh.hpp"
#include "gi/radiosity/mesh.hpp"
#include "gi/radiosity/solver.hpp"
#include "scene/scene.hpp"

namespace candela::render {

struct RadiosityOptions {
  Vec2i size{0, 0};      // 0: the camera's size
  int thread_count = 0;  // 0: CANDELA_THREADS or all cores
  gi::radiosity::MeshOptions mesh;
  gi::radiosity::SolverOptions solver;
  std::string save_path;  // non-empty: write the solution there
  std::string load_path;  // non-empty: display this solution instead of solving
  bool progress = false;  // a bar on stderr (terminal only, after a second)
  // > 0: a final gather per pixel with this many rays (a square grid)
  // instead of showing the Gouraud-interpolated mesh.
  int final_gather_samples = 0;
};

struct RadiosityResult {
  ImageRgbaF image;
  bool loaded = false;  // displayed a saved solution
  size_t patches = 0, elements = 0, display_triangles = 0;
  gi::radiosity::SolveStats stats;
  double display_seconds = 0.0;
  std::vector<std::string> warnings;
};

// The scene's surfaces as the radiosity mesher's input (world space).
void radiosity_input(const scene::Scene& scene,
                     std::vector<gi::radiosity::InputTriangle>& triangles,
                     std::vector<gi::radiosity::SurfaceMaterial>& materials);

// Solves (or loads) and displays. Errors: a solution file that cannot be
// read or written, a Gauss–Seidel solve beyond its patch limit.
Result<RadiosityResult> render_radiosity(const scene::Scene& scene,
                                         const RadiosityOptions& options);

// Solves the scene and returns the display mesh (no image).
Result<gi::radiosity::DisplayMesh> solve_radiosity(const scene::Scene& scene,
                                                   const RadiosityOptions& options,
                                                   RadiosityResult& result);

// The summary line's description of a render ("radiosity progressive
// hemicube, 674 patches, …").
std::string radiosity_summary(const RadiosityOptions& options, const RadiosityResult& result);

// The final gather (Cohen & Wallace 1993, §9.2 "the final gather"): per
// pixel, the surface the camera ray meets lit by `samples` stratified
// cosine-distributed rays that look up the display mesh's (Gouraud)
// radiance where they land — E + ρ × their mean. Smooths the mesh's
// interpolation artefacts at the price of noise; needs the per-triangle
// materials a solve fills (a loaded solution has none: then the plain
// display). Misses see nothing (radiosity has no environment).
ImageRgbaF final_gather(const gi::radiosity::DisplayMesh& mesh, const scene::Scene& scene,
                        Vec2i size, int samples, int thread_count);

// The display mesh drawn from the scene's camera at `size`.
ImageRgbaF display_radiosity(const gi::radiosity::DisplayMesh& mesh, const scene::Scene& scene,
                             Vec2i size, int thread_count);

}  // namespace candela::render
