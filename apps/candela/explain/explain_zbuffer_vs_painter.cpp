// `candela explain zbuffer-vs-painter`: one scene with cyclic overlap and
// interpenetration drawn by the painter's algorithm (Newell-Newell-Sancha
// order, raster::trace_depth_sort_newell) and by the z-buffer
// (raster::draw_polygons_depth_buffered), the depth buffer as grey levels,
// and the pixels where the painter's picture is wrong.
#include <string>

#include "explain/canvas.hpp"
#include "explain/hidden_surface_scene.hpp"
#include "explain/layout.hpp"
#include "explain/registry.hpp"

namespace candela::explain {
namespace {

constexpr int kZoom = 3;
constexpr const char* kNames[] = {"red", "green", "blue", "orange", "purple"};

std::string order_text(const raster::NewellSortResult& sort) {
  std::string text = "painter's order (far to near):";
  for (int index : sort.order) text.append(" ").append(kNames[index % 5]);
  return text;
}

std::string conflicts_text(const raster::NewellSortResult& sort) {
  std::string text;
  for (const raster::OrderingConflict& conflict : sort.conflicts) {
    text.append(conflict.problem == raster::OrderingProblem::kCycle ? "cycle:" : "straddle:");
    for (int index : conflict.polygons) text.append(" ").append(kNames[index % 5]);
    text.append("\n");
  }
  return text.empty() ? "no conflicts reported"
                      : "Newell's tests report " + std::to_string(sort.conflicts.size()) +
                            " conflict(s):\n" + text;
}

ImageRgba8 wrong_pixels(const ImageRgba8& painter, const ImageRgba8& zbuffer, int& count) {
  ImageRgba8 out(painter.width(), painter.height());
  count = 0;
  for (int y = 0; y < painter.height(); ++y)
    for (int x = 0; x < painter.width(); ++x) {
      bool wrong = !(painter.at(x, y) == zbuffer.at(x, y));
      count += wrong;
      out.at(x, y) = wrong ? colors::kRed : mix(zbuffer.at(x, y), colors::kWhite, 0.8f);
    }
  return out;
}

void panel(Canvas& canvas, int x, int y, const std::string& caption, const ImageRgba8& image) {
  int content =
      draw_panel(canvas, x, y, kSceneWidth * kZoom + 16, kSceneHeight * kZoom + 32, caption);
  canvas.blit(image, x + 8, content, kZoom);
}

Result<ImageRgba8> draw_zbuffer_vs_painter() {
  HiddenSurfaceImages images = render_hidden_surface_scene(colors::kWhite);
  int wrong_count = 0;
  ImageRgba8 wrong = wrong_pixels(images.painter, images.zbuffer, wrong_count);
  int panel_w = kSceneWidth * kZoom + 16, panel_h = kSceneHeight * kZoom + 32;
  Canvas canvas(kPageMargin * 2 + 2 * panel_w + 16, 100 + 2 * (panel_h + 16) + 110, colors::kWhite);
  draw_title(canvas, "Hidden surfaces: z-buffer vs painter's algorithm",
             "Left: three bars, each in front of the next (a cycle). Right: two triangles that "
             "pierce each other. Larger z is farther.\nThe painter sorts whole polygons far to "
             "near; the z-buffer keeps the nearest depth per pixel.");
  int top = 100;
  panel(canvas, kPageMargin, top, "painter's algorithm (Newell-Newell-Sancha order)",
        flipped_vertically(images.painter));
  panel(canvas, kPageMargin + panel_w + 16, top, "z-buffer (GL_LESS)",
        flipped_vertically(images.zbuffer));
  panel(canvas, kPageMargin, top + panel_h + 16, "depth buffer: near dark, far light",
        depth_as_grey(images.depth));
  panel(canvas, kPageMargin + panel_w + 16, top + panel_h + 16,
        "where the painter is wrong: " + std::to_string(wrong_count) + " pixels (red)",
        flipped_vertically(wrong));
  int text_y = top + 2 * (panel_h + 16) + 4;
  canvas.text(kPageMargin, text_y, order_text(images.sort), colors::kInk, 1);
  canvas.text(kPageMargin, text_y + 16, conflicts_text(images.sort), colors::kRed, 1);
  canvas.text(kPageMargin + panel_w + 16, text_y,
              "No order of whole polygons can be right here:\nthe fix is to split polygons "
              "(or use a z-buffer).",
              colors::kMuted, 1);
  return canvas.take_image();
}

}  // namespace

DrawPage declare_zbuffer_vs_painter(CLI::App&) {
  return [] { return draw_zbuffer_vs_painter(); };
}

}  // namespace candela::explain
