// tinygltf's implementation, compiled here from Debian's header rather than
// linked from its shared library: the library's build settles the layout
// of tinygltf::Model differently from what the header gives us (AddressSanitizer
// saw the library write past our Model), so one build of both sides it is.
// Images are not decoded (the scene reader ignores textures), so no stb:
// gltf_import.cpp installs an image loader that skips them.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wcast-align"
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
// TINYGLTF_NO_STB_IMAGE, _NO_STB_IMAGE_WRITE and _NO_EXTERNAL_IMAGE come from
// src/CMakeLists.txt, for every file of the library alike.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
#pragma GCC diagnostic pop
