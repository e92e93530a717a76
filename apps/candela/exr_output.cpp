#include "exr_output.hpp"

#include <ImfIO.h>
#include <ImfRgbaFile.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <string>

namespace candela::cli {
namespace {

// An Imf::OStream over a growing byte vector.
class MemoryStream : public Imf::OStream {
 public:
  MemoryStream() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    const size_t end = position_ + static_cast<size_t>(n);
    if (bytes_.size() < end) bytes_.resize(end);
    std::memcpy(bytes_.data() + position_, c, static_cast<size_t>(n));
    position_ = end;
  }
  uint64_t tellp() override { return position_; }
  void seekp(uint64_t position) override { position_ = static_cast<size_t>(position); }
  std::vector<unsigned char> take() { return std::move(bytes_); }

 private:
  std::vector<unsigned char> bytes_;
  size_t position_ = 0;
};

}  // namespace

Result<std::vector<unsigned char>> encode_exr(const ImageRgbaF& image) {
  const int width = image.width(), height = image.height();
  std::vector<Imf::Rgba> pixels(static_cast<size_t>(width) * static_cast<size_t>(height));
  for (size_t i = 0; i < pixels.size(); ++i) {
    const Vec4 p = image.data()[i];
    pixels[i] = Imf::Rgba(p.x, p.y, p.z, p.w);
  }
  try {
    MemoryStream stream;
    {
      Imf::Header header(width, height);
      header.compression() = Imf::ZIP_COMPRESSION;
      Imf::RgbaOutputFile file(stream, header, Imf::WRITE_RGBA);
      file.setFrameBuffer(pixels.data(), 1, static_cast<size_t>(width));
      file.writePixels(height);
    }  // the file is complete once RgbaOutputFile is destroyed (line offsets)
    return stream.take();
  } catch (const std::exception& error) {
    return Error{std::string("OpenEXR: ") + error.what()};
  }
}

}  // namespace candela::cli
