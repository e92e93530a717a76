// glDrawPixels, glCopyPixels and glPixelZoom (spec 1.5 §3.6.4–3.6.5,
// §4.3.3): pixel rectangles drawn at the current raster position.
//
// The fragments go through the one rasterizer: image pixel (i, j) covers
// the window rectangle with corners (x + zx·i, y + zy·j) and
// (x + zx·(i+1), y + zy·(j+1)). A colour image is one set-up rectangle
// whose fragments fetch their image pixel (pipeline::PixelImage, with the
// window-to-image maps computed here); a depth image becomes one
// window-space quad per run of equal depths, flat coloured with the raster
// colour; both are drawn with make_window_space_draw_state. So every per-fragment
// operation (scissor, depth, masks, and those still landing) applies, and a
// fragment's centre belongs to exactly one image pixel (adjacent quads share
// their edges). Colour images give fragments the pixel's colour and the
// raster position's depth; depth images the pixel's depth and the raster
// colour. (x, y) is the raster position rounded to the nearest integer,
// halves away from zero: Mesa's IROUND in _mesa_DrawPixels and
// _mesa_CopyPixels (OSMesa probe: positions 2.3 and 2.5 start at pixels 2
// and 3).
//
// Stencil images (glDrawPixels GL_STENCIL_INDEX, glCopyPixels GL_STENCIL)
// write the stencil buffer directly, through the scissor and the stencil
// write mask only. The pixel transfer operations (§3.6.5,
// gl/pixel_transfer_ops.hpp) apply to every image: colour-index images
// become RGBA through the I_TO_* maps; stencil images are shifted, offset
// and mapped. They run with the state of the moment the image is drawn:
// executed at once, on the freshly unpacked image; from a display list,
// on a copy of the list's image (only when the state is not the identity
// or the values need their clamp). A NULL image draws nothing (Mesa
// records GL_OUT_OF_MEMORY).
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "gl/dispatch.hpp"
#include "gl/draw_state_builder.hpp"
#include "gl/pixel_transfer.hpp"
#include "gl/render_mode.hpp"

namespace candela::gl {
namespace {

// Larger images record GL_OUT_OF_MEMORY (16 Mi pixels, 4096 × 4096; the
// unpacked image holds 16 bytes per pixel).
constexpr int64_t kMaxImagePixels = int64_t{1} << 24;

// Quads are handed to the pipeline in batches of this many vertices.
constexpr size_t kBatchVertices = 4 * 4096;

// One axis of the pixel rectangle: where image column (or row) n starts.
struct ZoomAxis {
  double origin = 0;
  double zoom = 1;
  int limit = 0;  // framebuffer width (or height)
  // The window coordinate of edge n, clamped just outside the framebuffer
  // (the pixel centres it separates stay the same; no coordinate is huge).
  float edge(int n) const {
    const double e = origin + zoom * n;
    return static_cast<float>(std::clamp(e, -1.0, limit + 1.0));
  }
  // The image columns [begin, end) whose rectangles can reach the framebuffer.
  void visible(int count, int& begin, int& end) const {
    const double a = (0.0 - origin) / zoom, b = (limit - origin) / zoom;
    const double lo = std::clamp(std::floor(std::min(a, b)) - 1.0, 0.0, double(count));
    const double hi = std::clamp(std::ceil(std::max(a, b)) + 1.0, 0.0, double(count));
    begin = static_cast<int>(lo);
    end = static_cast<int>(hi);
  }
};

// Mesa's IROUND: nearest, halves away from zero.
double round_position(float v) {
  return std::round(static_cast<double>(v));
}

class QuadBatch {
 public:
  explicit QuadBatch(Context& c) : context_(c), state_(make_window_space_draw_state(c)) {
    vertices_.reserve(kBatchVertices);
  }
  void add(float x0, float x1, float y0, float y1, float z, const Vec4& color,
           const pipeline::VertexInput& prototype) {
    if (x0 == x1 || y0 == y1) return;
    pipeline::VertexInput v = prototype;
    v.color = color;
    v.position = {x0, y0, z, 1};
    vertices_.push_back(v);
    v.position = {x1, y0, z, 1};
    vertices_.push_back(v);
    v.position = {x1, y1, z, 1};
    vertices_.push_back(v);
    v.position = {x0, y1, z, 1};
    vertices_.push_back(v);
    if (vertices_.size() >= kBatchVertices) flush();
  }
  void flush() {
    if (!vertices_.empty())
      context_.pipeline.draw(state_, pipeline::Primitive::kQuads, vertices_, context_.framebuffer);
    vertices_.clear();
  }

 private:
  Context& context_;
  pipeline::DrawState state_;
  std::vector<pipeline::VertexInput> vertices_;
};

// The pixels [begin, end) whose centres lie between edges n and n + 1.
void covered_pixels(const ZoomAxis& axis, int n, int& begin, int& end) {
  const float a = axis.edge(n), b = axis.edge(n + 1);
  begin = static_cast<int>(std::ceil(std::min(a, b) - 0.5f));
  end = static_cast<int>(std::ceil(std::max(a, b) - 0.5f));
}

// Stencil indices go straight to the stencil buffer: of the per-fragment
// operations only the scissor test and the stencil write mask apply (spec
// §4.3.1, "Stencil indices … are written to the stencil buffer"; Mesa's
// draw_stencil_pixels likewise), the index masked to the buffer's 8 bits.
void write_stencil_rectangle(Context& c, pipeline::StencilTarget& stencil,
                             const UnpackedImage& image, const ZoomAxis& horizontal,
                             const ZoomAxis& vertical);

void draw_stencil_rectangle(Context& c, const UnpackedImage& image, const ZoomAxis& horizontal,
                            const ZoomAxis& vertical) {
  c.pipeline.finish();
  // Every sample of a multisampled framebuffer takes the index (§4.3.1).
  for (int s = 0; s < std::max(c.sample_buffers.samples(), 1); ++s)
    write_stencil_rectangle(c, s == 0 ? c.framebuffer.stencil : c.sample_buffers.extra(s).stencil,
                            image, horizontal, vertical);
}

void write_stencil_rectangle(Context& c, pipeline::StencilTarget& stencil,
                             const UnpackedImage& image, const ZoomAxis& horizontal,
                             const ZoomAxis& vertical) {
  raster::PixelRect rect = c.framebuffer.bounds();
  if (c.state.scissor.test) rect = raster::intersect(rect, make_draw_state(c).scissor);
  const uint32_t mask = c.state.stencil.write_mask & 0xFFu;
  int i_begin, i_end, j_begin, j_end;
  horizontal.visible(image.width, i_begin, i_end);
  vertical.visible(image.height, j_begin, j_end);
  for (int j = j_begin; j < j_end; ++j) {
    int y0, y1;
    covered_pixels(vertical, j, y0, y1);
    for (int i = i_begin; i < i_end; ++i) {
      int x0, x1;
      covered_pixels(horizontal, i, x0, x1);
      const uint32_t index =
          image.indices[static_cast<size_t>(j) * static_cast<size_t>(image.width) +
                        static_cast<size_t>(i)];
      for (int py = std::max(y0, rect.y_begin); py < std::min(y1, rect.y_end); ++py)
        for (int px = std::max(x0, rect.x_begin); px < std::min(x1, rect.x_end); ++px) {
          uint8_t& s = stencil.values[static_cast<size_t>(py) * static_cast<size_t>(stencil.width) +
                                      static_cast<size_t>(px)];
          s = static_cast<uint8_t>((s & ~mask) | (index & mask));
        }
    }
  }
}

// Which image column (or row) covers each window column (row) of the
// framebuffer that any does: the same pixels covered_pixels gives each
// quad of the per-run path. Returns the first window index; `map` holds
// the columns from there (−1 where none covers).
int window_to_image(const ZoomAxis& axis, int count, std::vector<int32_t>& map) {
  int begin, end;
  axis.visible(count, begin, end);
  std::vector<int32_t> all(static_cast<size_t>(axis.limit), -1);
  int first = axis.limit, last = 0;
  for (int n = begin; n < end; ++n) {
    int p0, p1;
    covered_pixels(axis, n, p0, p1);
    for (int p = std::max(p0, 0); p < std::min(p1, axis.limit); ++p) {
      all[static_cast<size_t>(p)] = n;
      first = std::min(first, p);
      last = std::max(last, p + 1);
    }
  }
  map.clear();
  if (first >= last) return 0;
  map.assign(all.begin() + first, all.begin() + last);
  return first;
}

// A colour image in one piece (pipeline/pixel_image.hpp): two set-up
// triangles for the whole rectangle instead of two per run of pixels.
void draw_color_image(Context& c, const UnpackedImage& image,
                      const std::shared_ptr<const void>& owner, const ZoomAxis& horizontal,
                      const ZoomAxis& vertical) {
  auto pixels = std::make_shared<pipeline::PixelImage>();
  pixels->x0 = window_to_image(horizontal, image.width, pixels->columns);
  pixels->y0 = window_to_image(vertical, image.height, pixels->rows);
  if (pixels->columns.empty() || pixels->rows.empty()) return;
  pixels->width = image.width;
  pixels->height = image.height;
  pixels->colors = image.colors.data();
  pixels->owner = owner;
  const CurrentState& current = c.state.current;
  pixels->depth = current.raster_position.z;
  pixels->fog = current.raster_distance;  // fogged as a bitmap (spec §3.10)
  c.pipeline.draw_image(make_window_space_draw_state(c), std::move(pixels), c.framebuffer);
}

// The fragments of `image` whose pixel (0, 0) has its corner at (x, y).
// `owner` keeps `image` alive until the pipeline has drawn it.
void draw_pixel_rectangle(Context& c, const UnpackedImage& image,
                          const std::shared_ptr<const void>& owner, double x, double y) {
  const PixelState& pixel = c.state.pixel;
  if (!std::isfinite(pixel.zoom_x) || !std::isfinite(pixel.zoom_y) || pixel.zoom_x == 0 ||
      pixel.zoom_y == 0 || !std::isfinite(x) || !std::isfinite(y))
    return;
  const ZoomAxis horizontal{x, pixel.zoom_x, c.framebuffer.width()};
  const ZoomAxis vertical{y, pixel.zoom_y, c.framebuffer.height()};
  if (image.stencil) return draw_stencil_rectangle(c, image, horizontal, vertical);
  if (!image.depth) return draw_color_image(c, image, owner, horizontal, vertical);
  // Depth images: a quad per run of equal depths.
  int i_begin, i_end, j_begin, j_end;
  horizontal.visible(image.width, i_begin, i_end);
  vertical.visible(image.height, j_begin, j_end);
  const CurrentState& current = c.state.current;
  pipeline::VertexInput prototype;
  prototype.texcoords = current.raster_texcoords;
  prototype.fog_coord = current.raster_distance;  // fogged as a bitmap (spec §3.10)
  QuadBatch batch(c);
  for (int j = j_begin; j < j_end; ++j) {
    const size_t row = static_cast<size_t>(j) * static_cast<size_t>(image.width);
    auto color_at = [&](int i) {
      return image.depth ? current.raster_color : image.colors[row + static_cast<size_t>(i)];
    };
    auto depth_at = [&](int i) {
      return image.depth ? image.depths[row + static_cast<size_t>(i)] : current.raster_position.z;
    };
    for (int i = i_begin; i < i_end;) {
      const Vec4 color = color_at(i);
      const float z = depth_at(i);
      int end = i + 1;
      while (end < i_end && color_at(end) == color && depth_at(end) == z) ++end;
      batch.add(horizontal.edge(i), horizontal.edge(end), vertical.edge(j), vertical.edge(j + 1), z,
                color, prototype);
      i = end;
    }
  }
  batch.flush();
}

struct DrawCommand {
  UnpackRequest request;
  GLenum error = GL_NO_ERROR;
  bool too_large = false;
  bool transferred = false;  // `image` has been through the pixel transfer
  UnpackedImage image;
};

void draw_pixels(Context& c, const std::shared_ptr<const DrawCommand>& command_owner) {
  const DrawCommand& command = *command_owner;
  if (reject_inside_begin_end(c)) return;
  if (command.error) return record_error(c, command.error);
  if (command.request.format == GL_DEPTH_COMPONENT && c.framebuffer.depth.bits == 0)
    return record_error(c, GL_INVALID_OPERATION);
  if (command.request.format == GL_STENCIL_INDEX && c.framebuffer.stencil.bits == 0)
    return record_error(c, GL_INVALID_OPERATION);
  if (command.too_large) return record_error(c, GL_OUT_OF_MEMORY);
  const CurrentState& current = c.state.current;
  if (!current.raster_position_valid) return;
  if (capture_pixel_command(c, GL_DRAW_PIXEL_TOKEN) || command.image.width == 0) return;
  std::shared_ptr<const void> owner = command_owner;
  const UnpackedImage* image = &command.image;
  if (!command.transferred && needs_transfer(c.state.pixel.transfer, command.image)) {
    auto transferred = std::make_shared<UnpackedImage>(command.image);
    apply_transfer(c.state.pixel.transfer, *transferred);
    image = transferred.get();
    owner = std::move(transferred);
  }
  draw_pixel_rectangle(c, *image, owner, round_position(current.raster_position.x),
                       round_position(current.raster_position.y));
}

// Unpacked when the command is issued, with that moment's unpack modes, so
// a display list holds the pixels (spec §5.4). `transfer`: the pixel
// transfer state when the command executes at once (then applied here, in
// place), nullptr when it is compiled (applied when the list runs).
std::shared_ptr<const DrawCommand> make_draw_command(const UnpackRequest& request,
                                                     const PixelStoreModes& modes,
                                                     const void* pixels,
                                                     const PixelTransferState* transfer) {
  auto command = std::make_shared<DrawCommand>();
  command->request = request;
  command->error = validate_unpack(request);
  if (command->error) return command;
  if (int64_t{request.width} * request.height > kMaxImagePixels) {
    command->too_large = true;
    return command;
  }
  command->image = unpack_pixels(request, modes, pixels);
  if (transfer) {
    apply_transfer(*transfer, command->image);
    command->transferred = true;
  }
  return command;
}

// The source rectangle cut to the framebuffer, read, through the pixel
// transfer once (§4.3.3; stencil indices as the buffer's 8 bits, as Mesa's
// copy) and its final clamp, then drawn as glDrawPixels would: source
// pixels outside the framebuffer give no fragment.
void copy_pixels(Context& c, GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
  if (reject_inside_begin_end(c)) return;
  if (width < 0 || height < 0) return record_error(c, GL_INVALID_VALUE);
  if (type != GL_COLOR && type != GL_DEPTH && type != GL_STENCIL)
    return record_error(c, GL_INVALID_ENUM);
  if (type == GL_DEPTH && c.framebuffer.depth.bits == 0)
    return record_error(c, GL_INVALID_OPERATION);
  if (type == GL_STENCIL && c.framebuffer.stencil.bits == 0)
    return record_error(c, GL_INVALID_OPERATION);
  if (type == GL_COLOR && c.state.pixel.read_buffer == GL_NONE)
    return record_error(c, GL_INVALID_OPERATION);
  const CurrentState& current = c.state.current;
  if (!current.raster_position_valid || capture_pixel_command(c, GL_COPY_PIXEL_TOKEN)) return;
  const raster::PixelRect bounds = c.framebuffer.bounds();
  const auto x0 = static_cast<int>(std::clamp<int64_t>(x, 0, bounds.x_end));
  const auto y0 = static_cast<int>(std::clamp<int64_t>(y, 0, bounds.y_end));
  const auto x1 = static_cast<int>(std::clamp<int64_t>(int64_t{x} + width, 0, bounds.x_end));
  const auto y1 = static_cast<int>(std::clamp<int64_t>(int64_t{y} + height, 0, bounds.y_end));
  if (x0 >= x1 || y0 >= y1) return;
  c.pipeline.finish();
  auto owned = std::make_shared<UnpackedImage>();
  UnpackedImage& image = *owned;
  image.width = x1 - x0;
  image.height = y1 - y0;
  image.depth = type == GL_DEPTH;
  image.stencil = type == GL_STENCIL;
  image.in_unit_range = image.depth;  // depth buffers hold [0, 1]; float colour buffers need not
  const pipeline::StencilTarget& stencil = c.framebuffer.stencil;
  for (int sy = y0; sy < y1; ++sy)
    for (int sx = x0; sx < x1; ++sx) {
      if (image.stencil) {
        image.indices.push_back(
            stencil.values[static_cast<size_t>(sy) * static_cast<size_t>(stencil.width) +
                           static_cast<size_t>(sx)]);
        continue;
      }
      if (image.depth) {
        image.depths.push_back(pipeline::read_depth(c.framebuffer.depth, sx, sy));
        continue;
      }
      image.colors.push_back(pipeline::read_color(c.framebuffer.color, sx, sy));
    }
  const PixelState& pixel = c.state.pixel;
  apply_transfer(pixel.transfer, image, 8);
  draw_pixel_rectangle(c, image, owned,
                       round_position(current.raster_position.x) + double{pixel.zoom_x} * (x0 - x),
                       round_position(current.raster_position.y) + double{pixel.zoom_y} * (y0 - y));
}

void pixel_zoom(Context& c, float x, float y) {
  if (reject_inside_begin_end(c)) return;
  c.state.pixel.zoom_x = x;
  c.state.pixel.zoom_y = y;
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

void glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const GLvoid* pixels) {
  Context* context = entry_context();
  if (!context) return;
  const bool compiling = context->lists.is_compiling();
  std::shared_ptr<const DrawCommand> command =
      make_draw_command({width, height, format, type}, context->client.pixel_store.unpack, pixels,
                        compiling ? nullptr : &context->state.pixel.transfer);
  submit([=](Context& c) { draw_pixels(c, command); });
}

void glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
  submit([=](Context& c) { copy_pixels(c, x, y, width, height, type); });
}

void glPixelZoom(GLfloat xfactor, GLfloat yfactor) {
  submit([=](Context& c) { pixel_zoom(c, xfactor, yfactor); });
}

}  // extern "C"
