// `candela render`: with no scene, the built-in demo (demo/demo.hpp). Scene
// files arrive with the scene/ reader in a later issue.
#include <cstdio>
#include <memory>
#include <string>

#include "cli_output.hpp"
#include "commands.hpp"
#include "demo/demo.hpp"

namespace candela::cli {
namespace {

struct RenderOptions {
  std::string scene;
  std::string output = "candela.png";
  std::string size;
};

int run_render(const RenderOptions& options) {
  auto started = std::chrono::steady_clock::now();
  if (!options.scene.empty()) {
    std::fprintf(stderr, "candela: error: %s: scene files are not supported yet\n",
                 options.scene.c_str());
    return kExitUsage;
  }
  ImageRgba8 image = demo::render_demo();
  if (!options.size.empty()) {
    Result<Vec2i> size = parse_size(options.size);
    if (!size) {
      std::fprintf(stderr, "candela: error: %s\n", size.error().c_str());
      return kExitUsage;
    }
    image = fit_image(image, size->x, size->y, demo::kDemoBackground);
  }
  return write_result(options.output, image, "built-in demo", started);
}

}  // namespace

RunCommand add_render_command(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* render = app.add_subcommand(
      "render", "render a scene (none given: the built-in demo of the raster algorithms)");
  render->add_option("SCENE", options->scene, "scene file (not supported yet)");
  render->add_option("-o,--output", options->output, "output PNG")->capture_default_str();
  render->add_option("--size", options->size, "image size WxH (the demo is scaled to fit)");
  return [options] { return run_render(*options); };
}

}  // namespace candela::cli
