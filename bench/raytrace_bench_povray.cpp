// The Cornell box at 512 × 512: Candela's path tracer against POV-Ray 3.7
// (Debian povray) with radiosity, both on the same threads; times and their
// ratio as JSON lines. Part of raytrace_bench (raytrace_bench.cpp).
//
// Matched quality, as far as two different algorithms can be: Candela
// traces 64 paths per pixel (NEE + MIS, noise ≈ a few % per pixel on the
// walls); POV-Ray computes its radiosity cache (count 400, error bound
// 0.5, recursion limit 3, the settings of POV-Ray's "radiosity quality"
// examples) and antialiases adaptively (+A0.1), lit by the emitting quad
// alone as its scene is by the area light. The images go to the system's
// temporary directory for a look.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/transform.hpp"
#include "image_output.hpp"
#include "json_lines.hpp"
#include "render/raytrace_renderer.hpp"
#include "scene/scene_reader.hpp"
#include "scene/tessellate.hpp"

namespace candela::bench {
namespace {

std::string pov_vector(Vec3 v) {
  char text[128];
  std::snprintf(text, sizeof text, "<%.6g, %.6g, %.6g>", v.x, v.y, v.z);
  return text;
}

// The scene in POV-Ray's language: right-handed coordinates through a
// mirrored camera `right` vector, each object a mesh of its triangles.
bool write_pov_scene(const scene::Scene& s, const std::string& path) {
  std::ofstream out(path);
  const float aspect = 1.0f;
  const float angle =
      2.0f * std::atan(std::tan(radians(s.camera.fov_y) * 0.5f) * aspect) * 180.0f / kPi;
  out << "global_settings { assumed_gamma 1.0 max_trace_level 5\n"
      << "  radiosity { count 400 error_bound 0.5 recursion_limit 3 nearest_count 10\n"
      << "              pretrace_start 0.08 pretrace_end 0.01 brightness 1 } }\n"
      << "camera { location " << pov_vector(s.camera.eye) << " look_at "
      << pov_vector(s.camera.target) << " right <-1, 0, 0> up <0, 1, 0> angle " << angle << " }\n";
  for (const scene::Object& object : s.objects) {
    const geom::Mesh mesh = scene::tessellate(object.shape);
    const scene::Material& m = s.materials[object.material];
    out << "mesh {\n";
    for (const geom::Triangle& t : mesh.triangles) {
      out << "  triangle { ";
      for (int k = 0; k < 3; ++k)
        out << (k ? ", " : "")
            << pov_vector(
                   transform_point(object.transform, mesh.positions[t[static_cast<size_t>(k)]])
                       .xyz());
      out << " }\n";
    }
    // POV-Ray multiplies emission by the pigment: an emitter's pigment is
    // its radiance, with emission 1 and no diffuse reflection.
    const Vec3 kd = m.phong.diffuse.xyz(), e = m.phong.emission.xyz();
    const bool emits = e.x > 0 || e.y > 0 || e.z > 0;
    out << "  texture { pigment { rgb " << pov_vector(emits ? e : kd) << " } finish { ambient 0 "
        << (emits ? "diffuse 0 emission 1" : "diffuse 1 emission 0") << " } }\n}\n";
  }
  return static_cast<bool>(out);
}

}  // namespace

int run_cornell_vs_povray(const char* scene_path, int threads) {
  Result<scene::LoadedScene> loaded = scene::read_scene_file(scene_path);
  if (!loaded) {
    std::fprintf(stderr, "raytrace_bench: %s\n", loaded.error().c_str());
    return 2;
  }
  const scene::Scene& s = loaded->scene;
  const std::filesystem::path temp = std::filesystem::temp_directory_path();
  render::RayTraceOptions options;
  options.tracer = render::RayTracer::kPath;
  options.size = {512, 512};
  options.samples = 64;
  options.thread_count = threads;
  const auto start = std::chrono::steady_clock::now();
  const render::RayTraceResult result = render::render_ray_traced(s, options);
  const double candela =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  (void)cli::write_image(
      (temp / "candela-cornell-512.png").string(), result.image,
      {{raster::TransferCurve::kSrgb, 1.0f}, raster::PixelFormat::kRgba8888, {}, {}});
  print_json_line("cornell_512", "candela", "seconds", candela, "s");
  print_json_line("cornell_512", "candela", "samples_per_pixel", options.samples, "spp");
  if (std::system("command -v povray > /dev/null 2>&1") != 0) {
    std::fprintf(stderr, "raytrace_bench: povray not found; skipping the POV-Ray side\n");
    return 0;
  }
  const std::string pov = (temp / "candela-cornell.pov").string();
  if (!write_pov_scene(s, pov)) return 1;
  const std::string command = "povray -D -V +W512 +H512 +A0.1 +WT" + std::to_string(threads) +
                              " +I" + pov + " +O" + (temp / "povray-cornell-512.png").string() +
                              " > /dev/null 2>&1";
  const auto pov_start = std::chrono::steady_clock::now();
  const int status = std::system(command.c_str());
  const double povray =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - pov_start).count();
  if (status != 0) {
    std::fprintf(stderr, "raytrace_bench: povray failed (%d): %s\n", status, command.c_str());
    return 1;
  }
  print_json_line("cornell_512", "povray", "seconds", povray, "s");
  print_json_line("cornell_512", "candela/povray", "time_ratio", candela / povray, "x");
  return 0;
}

}  // namespace candela::bench
