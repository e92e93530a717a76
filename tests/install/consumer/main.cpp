// A program outside the tree that uses the installed libcandela: it must
// build with `pkg-config --cflags --libs candela` and with find_package.
#include <core/png_io.hpp>
#include <core/transform.hpp>
#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  candela::Vec4 p = candela::rotate(90.0f, {0, 0, 1}) * candela::Vec4(1, 0, 0, 1);
  candela::ImageRgba8 image(4, 4, {255, 0, 0, 255});
  candela::Status status = candela::write_png(argv[1], image);
  if (!status.ok()) {
    std::fprintf(stderr, "%s\n", status.error().c_str());
    return 1;
  }
  return (p.y > 0.99f) ? 0 : 1;
}
