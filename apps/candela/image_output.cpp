#include "image_output.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <vector>

#include "core/file_io.hpp"
#include "core/png_io.hpp"
#include "exr_output.hpp"

namespace candela::cli {
namespace {

std::string lower_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

void append_text(std::vector<unsigned char>& bytes, const std::string& text) {
  bytes.insert(bytes.end(), text.begin(), text.end());
}

std::vector<unsigned char> encode_ppm(const ImageRgba8& image) {
  std::vector<unsigned char> bytes;
  append_text(bytes, "P6\n" + std::to_string(image.width()) + " " + std::to_string(image.height()) +
                         "\n255\n");
  for (size_t i = 0; i < image.size(); ++i) {
    const Rgba8 p = image.data()[i];
    bytes.insert(bytes.end(), {p.r, p.g, p.b});
  }
  return bytes;
}

// "PF", width height, and a negative scale for little-endian; rows from
// the bottom of the image up.
std::vector<unsigned char> encode_pfm(const ImageRgbaF& image) {
  static_assert(std::endian::native == std::endian::little, "PFM writer assumes little-endian");
  std::vector<unsigned char> bytes;
  append_text(bytes, "PF\n" + std::to_string(image.width()) + " " + std::to_string(image.height()) +
                         "\n-1.0\n");
  for (int y = image.height() - 1; y >= 0; --y)
    for (int x = 0; x < image.width(); ++x) {
      const Vec4 p = image.at(x, y);
      const float rgb[3] = {p.x, p.y, p.z};
      unsigned char raw[sizeof rgb];
      std::memcpy(raw, rgb, sizeof rgb);
      bytes.insert(bytes.end(), raw, raw + sizeof rgb);
    }
  return bytes;
}

}  // namespace

std::vector<std::string> output_extensions() {
  std::vector<std::string> extensions;
  for (const OutputFormat& format : kOutputFormats) extensions.emplace_back(format.extension);
  return extensions;
}

std::string output_extension_list() {
  std::string list;
  for (size_t i = 0; i < std::size(kOutputFormats); ++i)
    list.append(i == 0                               ? ""
                : i + 1 == std::size(kOutputFormats) ? " or "
                                                     : ", ")
        .append(kOutputFormats[i].extension);
  return list;
}

Result<ImageFormat> output_format(const std::string& path) {
  const std::string extension = lower_extension(path);
  for (const OutputFormat& format : kOutputFormats)
    if (extension == format.extension) return format.format;
  return Error{path + ": unknown output format '" + extension + "' (expected " +
               output_extension_list() + ")"};
}

ImageRgba8 encode_8bit(const ImageRgbaF& image, const raster::DisplayOptions& display) {
  return raster::display_image(image, display);
}

ImageRgbaF to_float_image(const ImageRgba8& image) {
  ImageRgbaF out(image.width(), image.height());
  for (size_t i = 0; i < image.size(); ++i) out.data()[i] = to_float(image.data()[i]);
  return out;
}

Status write_image(const std::string& path, const ImageRgbaF& image,
                   const raster::DisplayOptions& display) {
  Result<ImageFormat> format = output_format(path);
  if (!format) return Error{format.error()};
  if (image.empty()) return Error{path + ": refusing to write an empty image"};
  switch (format.value()) {
    case ImageFormat::kPng:
      return write_png(path, encode_8bit(image, display));
    case ImageFormat::kPpm:
      return write_file_atomically(path, encode_ppm(encode_8bit(image, display)));
    case ImageFormat::kPfm:
      return write_file_atomically(path, encode_pfm(image));
    case ImageFormat::kExr: {
      Result<std::vector<unsigned char>> bytes = encode_exr(image);
      if (!bytes) return Error{path + ": " + bytes.error()};
      return write_file_atomically(path, bytes.value());
    }
  }
  return Error{path + ": unknown output format"};
}

}  // namespace candela::cli
