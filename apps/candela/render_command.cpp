// `candela render [SCENE] [-o OUT] [--renderer R] [--shading S] [--size WxH]
// [--threads N] [--aa N] [--samples N] [--seed N] [--gamma G|srgb] [--display FORMAT] [--dither D]
// [--tonemap clip|reinhard|aces] [--exposure EV] [radiosity: --patch-size S
// --element-size S --tolerance T --form-factors hemicube|raycast --solver
// progressive|gauss-seidel --hemicube-resolution N --ray-samples N --refine N
// --refine-threshold T --final-gather N --radiosity-save FILE --radiosity-load FILE]
// [--strict]`: a scene file through the raster
// renderer (render/raster_renderer.hpp), the ray tracers or the radiosity
// renderer (render/radiosity_renderer.hpp); with no scene, the built-in
// default scene (demo/default_scene.hpp). Everything the user gave is checked before rendering, so
// bad input costs no render time and leaves no file (exit 2): each value where it is parsed
// (option_checks.hpp: numbers finite and within limits, --size, an output that can be written),
// the options that depend on each other and the scene once parsing is done.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>

#include "cli_output.hpp"
#include "commands.hpp"
#include "core/file_io.hpp"
#include "demo/default_scene.hpp"
#include "image_output.hpp"
#include "option_checks.hpp"
#include "render/radiosity_renderer.hpp"
#include "render/raster_renderer.hpp"
#include "render/raytrace_renderer.hpp"
#include "scene/scene_reader.hpp"
#include "scene_input.hpp"

namespace candela::cli {
namespace {

struct RenderOptions {
  std::string scene;
  std::string output = "candela.png";
  std::string renderer = "raster";
  std::string shading = "phong";
  std::string size;
  int threads = 0;
  int aa = 1;
  int samples = 1;
  bool samples_given = false;
  uint32_t seed = 0;
  int max_depth = 0;
  std::string gamma = "1";
  std::string display = "rgba8888";
  std::string dither = "none";
  std::string tonemap = "clip";
  float exposure = 0.0f;
  bool strict = false;
  // Radiosity.
  float patch_size = 0.0f;
  float element_size = 0.0f;
  float tolerance = 0.01f;
  std::string form_factors = "hemicube";
  std::string solver = "progressive";
  int hemicube_resolution = 128;
  int ray_samples = 16;
  int refine = 0;
  float refine_threshold = 0.25f;
  std::string radiosity_save;
  std::string radiosity_load;
  int final_gather = 0;
};

// --gamma, --display and --dither as the display stage's options
// (raster/display.hpp); an Error for a gamma that is neither "srgb" nor a
// number in [0.1, 10].
Result<raster::DisplayOptions> display_options(const RenderOptions& options) {
  raster::DisplayOptions display = linear_display();
  if (options.gamma == "srgb") {
    display.transfer = {raster::TransferCurve::kSrgb, 1.0f};
  } else {
    char* end = nullptr;
    const float gamma = std::strtof(options.gamma.c_str(), &end);
    if (end == options.gamma.c_str() || *end != '\0' || !(gamma >= 0.1f && gamma <= 10.0f))
      return Error{"--gamma " + options.gamma + ": expected srgb or a number from 0.1 to 10"};
    if (gamma != 1.0f) display.transfer = {raster::TransferCurve::kGamma, gamma};
  }
  display.format = options.display == "rgb565"   ? raster::PixelFormat::kRgb565
                   : options.display == "rgb332" ? raster::PixelFormat::kRgb332
                                                 : raster::PixelFormat::kRgba8888;
  display.dither.method = options.dither == "ordered"           ? raster::Dither::kOrdered
                          : options.dither == "floyd-steinberg" ? raster::Dither::kFloydSteinberg
                                                                : raster::Dither::kNone;
  display.tone.curve = options.tonemap == "reinhard" ? raster::ToneCurve::kReinhard
                       : options.tonemap == "aces"   ? raster::ToneCurve::kAces
                                                     : raster::ToneCurve::kClip;
  display.tone.exposure = options.exposure;
  return display;
}

int write_and_summarize(const std::string& path, const ImageRgbaF& image,
                        const raster::DisplayOptions& display, const std::string& what,
                        std::chrono::steady_clock::time_point started) {
  Status status = write_image(path, image, display);
  if (!status) {
    std::fprintf(stderr, "candela: error: %s\n", status.error().c_str());
    return kExitInternalError;
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  std::fprintf(stderr, "candela: wrote %s (%dx%d, %s) in %.1f ms\n", path.c_str(), image.width(),
               image.height(), what.c_str(), ms);
  return kExitSuccess;
}

// 8-bit outputs of the path tracer's linear radiance: the display stage's
// sRGB curve unless the user chose a gamma, values above 1 clipped
// (docs/raytrace.md, "Output").
raster::DisplayOptions path_tracing_display(const RenderOptions& options,
                                            raster::DisplayOptions display) {
  if (options.gamma == "1") display.transfer = {raster::TransferCurve::kSrgb, 1.0f};
  return display;
}

int run_ray_traced(const RenderOptions& options, const scene::Scene& scene, Vec2i size,
                   const raster::DisplayOptions& display,
                   std::chrono::steady_clock::time_point started) {
  render::RayTraceOptions ray;
  ray.tracer =
      options.renderer == "pathtrace" ? render::RayTracer::kPath : render::RayTracer::kWhitted;
  ray.size = size;
  ray.thread_count = options.threads;
  // --aa N adds N x N samples per pixel: the ray tracers sample by jitter only.
  ray.samples = options.samples_given || ray.tracer == render::RayTracer::kWhitted
                    ? options.samples * options.aa * options.aa
                    : 0;
  ray.seed = options.seed;
  ray.max_depth = options.max_depth;
  ray.progress = true;
  render::RayTraceResult result = render::render_ray_traced(scene, ray);
  for (const std::string& warning : result.warnings)
    std::fprintf(stderr, "candela: warning: %s\n", warning.c_str());
  char what[256];
  std::snprintf(
      what, sizeof what,
      "%s, %zu triangles, %zu spheres, %zu instances, BVH %.1f ms %.2f MB, %d samples, "
      "%.2f Mrays/s",
      render::ray_tracer_name(ray.tracer), result.triangles, result.spheres, result.instances,
      result.build_seconds * 1e3, static_cast<double>(result.bvh_bytes) / 1048576.0, result.samples,
      result.trace_seconds > 0.0 ? static_cast<double>(result.rays) / result.trace_seconds * 1e-6
                                 : 0.0);
  return write_and_summarize(
      options.output, result.image,
      ray.tracer == render::RayTracer::kPath ? path_tracing_display(options, display) : display,
      what, started);
}

int run_radiosity(const RenderOptions& options, const scene::Scene& scene, Vec2i size,
                  const raster::DisplayOptions& display,
                  std::chrono::steady_clock::time_point started) {
  render::RadiosityOptions radiosity;
  radiosity.size = size;
  radiosity.thread_count = options.threads;
  radiosity.mesh.patch_size = options.patch_size;
  radiosity.mesh.element_size = options.element_size;
  radiosity.solver.tolerance = options.tolerance;
  radiosity.solver.form_factors = options.form_factors == "raycast"
                                      ? gi::radiosity::FormFactorMethod::kRayCast
                                      : gi::radiosity::FormFactorMethod::kHemicube;
  radiosity.solver.solver = options.solver == "gauss-seidel"
                                ? gi::radiosity::SolverMethod::kGaussSeidel
                                : gi::radiosity::SolverMethod::kProgressive;
  radiosity.solver.hemicube_resolution = options.hemicube_resolution;
  radiosity.solver.ray_samples = options.ray_samples;
  radiosity.solver.refine_levels = options.refine;
  radiosity.solver.refine_threshold = options.refine_threshold;
  radiosity.save_path = options.radiosity_save;
  radiosity.load_path = options.radiosity_load;
  radiosity.final_gather_samples = options.final_gather;
  radiosity.progress = true;
  Result<render::RadiosityResult> result = render::render_radiosity(scene, radiosity);
  if (!result) {
    std::fprintf(stderr, "candela: error: %s\n", result.error().c_str());
    return kExitUsage;
  }
  for (const std::string& warning : result->warnings)
    std::fprintf(stderr, "candela: warning: %s\n", warning.c_str());
  const std::string what = render::radiosity_summary(radiosity, result.value());
  return write_and_summarize(options.output, result->image, path_tracing_display(options, display),
                             what, started);
}

// --aa N renders N x N times the pixels: refused when that is beyond the
// largest image (cli_output.hpp), naming --aa and where the size came from.
Status check_supersampled_size(const RenderOptions& options, Vec2i size) {
  const long long width = static_cast<long long>(size.x) * options.aa;
  const long long height = static_cast<long long>(size.y) * options.aa;
  if (width <= kMaxImageSide && height <= kMaxImageSide && width * height <= kMaxImagePixels)
    return {};
  const std::string size_text = std::to_string(size.x) + "x" + std::to_string(size.y);
  return Error{"--aa " + std::to_string(options.aa) + ": " + size_text +
               (options.size.empty() ? " (the scene's camera size)" : " (--size)") + " at " +
               std::to_string(options.aa) + "x" + std::to_string(options.aa) +
               " samples per pixel is " + std::to_string(width) + "x" + std::to_string(height) +
               ", more than the largest image (each side at most " + std::to_string(kMaxImageSide) +
               ", " + std::to_string(kMaxImagePixels) + " pixels in all)"};
}

int run_render(const RenderOptions& options, const CLI::App& command) {
  const auto started = std::chrono::steady_clock::now();
  if (options.renderer == "raster" && options.samples > 256)
    return usage_error(command, "--samples " + std::to_string(options.samples) +
                                    ": the raster renderer takes 1 to 256 jittered samples");
  // A given -o was checked as it was parsed; the default one is checked here.
  if (command.count("--output") == 0)
    if (Status writable = check_writable(options.output); !writable)
      return usage_error(command, "cannot write the default output: " + writable.error() +
                                      " (choose another with -o)");
  const Result<raster::DisplayOptions> display = display_options(options);
  if (!display) return usage_error(command, display.error());
  Vec2i size{0, 0};
  if (!options.size.empty()) {
    Result<Vec2i> parsed = parse_size(options.size);
    if (!parsed) return usage_error(command, "--size: " + parsed.error());
    size = parsed.value();
  }
  std::optional<scene::Scene> scene = options.scene.empty()
                                          ? demo::default_scene()
                                          : load_scene_reporting(options.scene, options.strict);
  if (!scene) return kExitUsage;
  static const std::map<std::string, render::Shading> kShadings = {
      {"flat", render::Shading::kFlat},
      {"gouraud", render::Shading::kGouraud},
      {"phong", render::Shading::kPhong}};
  if (Status supersampled =
          check_supersampled_size(options, size.x > 0 ? size : scene->camera.size);
      !supersampled)
    return usage_error(command, supersampled.error());
  if (options.renderer == "raytrace" || options.renderer == "pathtrace")
    return run_ray_traced(options, *scene, size, display.value(), started);
  if (options.renderer == "radiosity")
    return run_radiosity(options, *scene, size, display.value(), started);
  render::RasterOptions raster{kShadings.at(options.shading),
                               size,
                               options.threads,
                               options.aa,
                               options.samples,
                               options.seed,
                               true};
  render::RasterResult result = render::render_raster(*scene, raster);
  for (const std::string& warning : result.warnings)
    std::fprintf(stderr, "candela: warning: %s\n", warning.c_str());
  const std::string what =
      std::string("raster ") + render::shading_name(raster.shading) + ", " +
      std::to_string(result.triangles) + " triangles, " + std::to_string(result.lights_used) +
      " lights" +
      (options.aa > 1
           ? ", " + std::to_string(options.aa) + "x" + std::to_string(options.aa) + " samples"
           : "") +
      (options.samples > 1 ? ", " + std::to_string(options.samples) + " jittered samples (seed " +
                                 std::to_string(options.seed) + ")"
                           : "");
  return write_and_summarize(options.output, result.image, display.value(), what, started);
}

}  // namespace

RunCommand add_render_command(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* render =
      app.add_subcommand("render", "render a scene file (none given: the built-in default scene)");
  render->add_option("SCENE", options->scene, "scene file (JSON, docs/scene-format.md)");
  render->add_option("-o,--output", options->output, "output image: " + output_extension_list())
      ->check(writable_output(output_extensions()))
      ->capture_default_str();
  render
      ->add_option("--renderer", options->renderer,
                   "raster, raytrace (Whitted), pathtrace or radiosity (linear HDR radiance)")
      ->check(CLI::IsMember({"raster", "raytrace", "pathtrace", "radiosity"}))
      ->capture_default_str();
  render->add_option("--shading", options->shading, "flat, gouraud or phong (per fragment)")
      ->check(CLI::IsMember({"flat", "gouraud", "phong"}))
      ->capture_default_str();
  render->add_option("--size", options->size, "image size WxH (default: the scene's camera size)")
      ->check(image_size());
  render
      ->add_option("--threads", options->threads,
                   "worker threads (default: CANDELA_THREADS or all cores)")
      ->check(whole_number_in(1, 256));
  render->add_option("--aa", options->aa, "antialiasing: N x N samples per pixel (box filter)")
      ->check(whole_number_in(1, 8));
  render
      ->add_option("--samples", options->samples,
                   "samples per pixel: N jittered (stratified) sub-pixel positions, averaged "
                   "(pathtrace: paths per pixel, default 16)")
      ->check(whole_number_in(1, 65536))
      ->capture_default_str()
      ->each([options](const std::string&) { options->samples_given = true; });
  render
      ->add_option("--max-depth", options->max_depth,
                   "raytrace/pathtrace: the recursion or path length limit (default 6 / 32)")
      ->check(whole_number_in(1, 64));
  render->add_option("--seed", options->seed, "the random stream of the samples' positions")
      ->check(whole_number_in(0, UINT32_MAX))
      ->capture_default_str();
  render
      ->add_option("--gamma", options->gamma,
                   "8-bit outputs: srgb (the sRGB curve) or G (encode with 1/G; 1: as rendered)")
      ->check(number_in(0.1, 10.0, "srgb"))
      ->capture_default_str();
  render
      ->add_option("--display", options->display,
                   "8-bit outputs show what a display of this format holds: rgba8888, rgb565 or "
                   "rgb332")
      ->check(CLI::IsMember({"rgba8888", "rgb565", "rgb332"}))
      ->capture_default_str();
  render
      ->add_option("--dither", options->dither,
                   "when quantising for --display: none, ordered (4x4 Bayer) or floyd-steinberg")
      ->check(CLI::IsMember({"none", "ordered", "floyd-steinberg"}))
      ->capture_default_str();
  render
      ->add_option("--tonemap", options->tonemap,
                   "8-bit outputs of HDR radiance: clip, reinhard (Reinhard et al. 2002, on "
                   "luminance) or aces (Narkowicz's ACES fit); .exr and .pfm stay linear")
      ->check(CLI::IsMember({"clip", "reinhard", "aces"}))
      ->capture_default_str();
  render
      ->add_option("--exposure", options->exposure,
                   "8-bit outputs: scale the radiance by 2^EV before --tonemap")
      ->check(number_in(-20.0, 20.0))
      ->capture_default_str();
  render
      ->add_option("--patch-size", options->patch_size,
                   "radiosity: longest patch edge in scene units (default: scene diagonal / 8)")
      ->check(positive_number(1e18));
  render
      ->add_option("--element-size", options->element_size,
                   "radiosity: longest element edge (default: patch size / 2)")
      ->check(positive_number(1e18));
  render
      ->add_option("--tolerance", options->tolerance,
                   "radiosity: stop when unshot power / emitted power (progressive) or the "
                   "change of a sweep (gauss-seidel) is below this")
      ->check(number_in(1e-7, 1.0))
      ->capture_default_str();
  render
      ->add_option("--form-factors", options->form_factors,
                   "radiosity: hemicube (item buffers through the pipeline) or raycast (BVH)")
      ->check(CLI::IsMember({"hemicube", "raycast"}))
      ->capture_default_str();
  render
      ->add_option("--solver", options->solver,
                   "radiosity: progressive (shooting) or gauss-seidel (gathering)")
      ->check(CLI::IsMember({"progressive", "gauss-seidel"}))
      ->capture_default_str();
  // The radiosity renderer's integer options, one table.
  struct IntegerOption {
    const char* name;
    int RenderOptions::*member;
    int low, high;
    const char* help;
  };
  static constexpr IntegerOption kRadiosityIntegers[] = {
      {"--hemicube-resolution", &RenderOptions::hemicube_resolution, 4, 2048,
       "radiosity: pixels along the hemicube's top face"},
      {"--ray-samples", &RenderOptions::ray_samples, 1, 4096,
       "radiosity raycast: visibility rays per source patch"},
      {"--refine", &RenderOptions::refine, 0, 8,
       "radiosity: adaptive subdivision passes where the solution is steep"},
      {"--final-gather", &RenderOptions::final_gather, 0, 4096,
       "radiosity: per pixel, gather the solution with N rays instead of showing the Gouraud "
       "mesh (0: off)"},
  };
  for (const IntegerOption& option : kRadiosityIntegers)
    render->add_option(option.name, (*options).*option.member, option.help)
        ->check(whole_number_in(option.low, option.high))
        ->capture_default_str();
  render
      ->add_option("--refine-threshold", options->refine_threshold,
                   "radiosity: relative difference between an element and its vertices that "
                   "splits it")
      ->check(number_in(0.001, 10.0))
      ->capture_default_str();
  render
      ->add_option("--radiosity-save", options->radiosity_save,
                   "radiosity: write the solution (JSON, docs/radiosity.md) to this file")
      ->check(writable_output({}));
  render
      ->add_option("--radiosity-load", options->radiosity_load,
                   "radiosity: display this saved solution instead of solving")
      ->check(CLI::ExistingFile);
  render->add_flag("--strict", options->strict,
                   "unknown keys in the scene are errors, not warnings");
  return [options, render] { return run_render(*options, *render); };
}

}  // namespace candela::cli
