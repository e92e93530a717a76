#include "core/png_io.hpp"

#include <png.h>

#include <vector>

#include "core/file_io.hpp"

namespace candela {

Result<ImageRgba8> read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    return Error{path + ": cannot read PNG: " + png.message};
  png.format = PNG_FORMAT_RGBA;
  if (png.width == 0 || png.height == 0 || png.width > 1u << 15 || png.height > 1u << 15) {
    png_image_free(&png);
    return Error{path + ": unsupported PNG size " + std::to_string(png.width) + "x" +
                 std::to_string(png.height)};
  }
  ImageRgba8 image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (!png_image_finish_read(&png, nullptr, image.data(), 0, nullptr))
    return Error{path + ": cannot decode PNG: " + png.message};
  return image;
}

Status write_png(const std::string& path, const ImageRgba8& image) {
  if (image.empty()) return Error{path + ": refusing to write an empty image"};
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width());
  png.height = static_cast<png_uint_32>(image.height());
  png.format = PNG_FORMAT_RGBA;

  // Encode to memory first (a size query, then the encode), so the file
  // system only ever sees a complete file.
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, image.data(), 0, nullptr))
    return Error{path + ": cannot encode PNG: " + png.message};
  std::vector<unsigned char> bytes(size);
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.data(), 0, nullptr))
    return Error{path + ": cannot encode PNG: " + png.message};
  bytes.resize(size);
  return write_file_atomically(path, bytes);
}

}  // namespace candela
