// The radiosity renderer on the Cornell box (examples/scenes/cornell-box.json)
// at about 1k, 10k and 50k elements: form-factor time, solve time and shots
// to 1 % unshot energy, for hemicube and ray-cast form factors side by side
// (DESIGN.md "Benchmarks": JSON lines). Patches are split into 16 elements
// by default (--elements-per-patch 4, 16 or 64: patch edge 2, 4 or 8
// element edges), the substructuring that lets fewer shooters light many
// receivers (Cohen et al. 1986).
//
//   radiosity_bench [--elements 1000,10000,50000] [--methods hemicube,raycast]
//                   [--elements-per-patch N] [--max-seconds S]   (per solve; default 600)
//
// A solve stopped by --max-seconds reports "stopped_unshot" (the fraction
// still unshot) and the shots so far instead of "shots_to_1pct".
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "gi/radiosity/mesh.hpp"
#include "gi/radiosity/solver.hpp"
#include "json_lines.hpp"
#include "render/radiosity_renderer.hpp"
#include "scene/scene_reader.hpp"

namespace {

namespace rad = candela::gi::radiosity;

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, ',');) parts.push_back(part);
  return parts;
}

// The element size whose mesh has about `target` leaf elements (the count
// falls as the size grows; bisection on the logarithm).
float element_size_for(const std::vector<rad::InputTriangle>& triangles,
                       const std::vector<rad::SurfaceMaterial>& materials, size_t target,
                       float patch_edges) {
  float low = 1.0f, high = 2000.0f;
  for (int step = 0; step < 24; ++step) {
    const float size = std::sqrt(low * high);
    const rad::RadiosityMesh mesh =
        rad::build_mesh(triangles, materials, {patch_edges * size, size, 256, 4000000});
    if (rad::leaf_elements(mesh).size() > target)
      low = size;
    else
      high = size;
  }
  return std::sqrt(low * high);
}

}  // namespace

int main(int argc, char** argv) {
  std::string elements_list = "1000,10000,50000", methods_list = "hemicube,raycast";
  double max_seconds = 600.0;
  float patch_edges = 4.0f;  // 16 elements per patch
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--elements-per-patch") == 0)
      patch_edges = std::sqrt(static_cast<float>(std::max(1, std::atoi(argv[i + 1]))));
    if (std::strcmp(argv[i], "--elements") == 0) elements_list = argv[i + 1];
    if (std::strcmp(argv[i], "--methods") == 0) methods_list = argv[i + 1];
    if (std::strcmp(argv[i], "--max-seconds") == 0) max_seconds = std::atof(argv[i + 1]);
  }
  auto loaded =
      candela::scene::read_scene_file(std::string(CANDELA_EXAMPLE_SCENES) + "/cornell-box.json");
  if (!loaded) {
    std::fprintf(stderr, "%s\n", loaded.error().c_str());
    return 1;
  }
  std::vector<rad::InputTriangle> triangles;
  std::vector<rad::SurfaceMaterial> materials;
  candela::render::radiosity_input(loaded->scene, triangles, materials);
  candela::gi::AccelInput input;
  candela::gi::TriangleGeometry geometry;
  for (const rad::InputTriangle& t : triangles) {
    const auto base = static_cast<uint32_t>(geometry.positions.size());
    for (const candela::Vec3& p : t.positions) geometry.positions.push_back(p);
    geometry.triangles.push_back({base, base + 1, base + 2});
  }
  input.meshes.push_back(std::move(geometry));
  input.instances.push_back({});
  const candela::gi::Accel accel(input);
  for (const std::string& count : split(elements_list)) {
    const size_t target = std::stoul(count);
    const float size = element_size_for(triangles, materials, target, patch_edges);
    for (const std::string& method : split(methods_list)) {
      rad::RadiosityMesh mesh =
          rad::build_mesh(triangles, materials, {patch_edges * size, size, 256, 4000000});
      rad::SolverOptions options;
      options.form_factors =
          method == "raycast" ? rad::FormFactorMethod::kRayCast : rad::FormFactorMethod::kHemicube;
      options.tolerance = 0.01f;
      options.max_seconds = max_seconds;
      options.max_iterations = 1 << 30;
      const rad::SolveStats stats = rad::solve(mesh, &accel, options);
      const std::string bench = "radiosity/cornell/" + count;
      const size_t leaves = rad::leaf_elements(mesh).size();
      candela::bench::print_json_line(bench, method, "elements", static_cast<double>(leaves),
                                      "count");
      candela::bench::print_json_line(bench, method, "patches",
                                      static_cast<double>(mesh.patches.size()), "count");
      candela::bench::print_json_line(bench, method, "form_factor_time", stats.form_factor_seconds,
                                      "s");
      candela::bench::print_json_line(bench, method, "solve_time", stats.solve_seconds, "s");
      candela::bench::print_json_line(bench, method,
                                      stats.converged ? "shots_to_1pct" : "shots_before_stop",
                                      stats.iterations, "count");
      if (!stats.converged)
        candela::bench::print_json_line(bench, method, "stopped_unshot", stats.unshot_fraction,
                                        "fraction");
      candela::bench::print_json_line(
          bench, method, "time_per_shot",
          stats.iterations > 0
              ? (stats.form_factor_seconds + stats.solve_seconds) / stats.iterations * 1e3
              : 0.0,
          "ms");
    }
  }
  return 0;
}
