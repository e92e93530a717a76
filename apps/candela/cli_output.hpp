// What every command shares at its edge: exit codes, the --size parser, and
// writing the result image atomically with a one-line summary.
#pragma once

#include <chrono>
#include <string>
#include <string_view>

#include "core/image.hpp"
#include "core/result.hpp"
#include "core/vec.hpp"
#include "scene/scene_reader.hpp"

namespace candela::cli {

// DESIGN.md, "Command line": 0 success, 2 bad usage or bad input, 1 internal error.
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitInternalError = 1;
inline constexpr int kExitUsage = 2;

// The largest image a renderer makes, the scene file's limits
// (scene/scene_reader.hpp): each side at most kMaxImageSide, at most
// kMaxImagePixels in all (supersampling with --aa included).
inline constexpr int kMaxImageSide = scene::kMaxImageSide;
inline constexpr long long kMaxImagePixels = scene::kMaxImagePixels;

// Parses "WxH" (e.g. "1280x720"), each side in [1, kMaxImageSide] and at most
// kMaxImagePixels in all. The Error quotes the text and says the limit.
Result<Vec2i> parse_size(std::string_view text);

// Writes `image` to `path` as PNG (atomically: on failure nothing is left) and
// prints "candela: wrote PATH (WxH, what) in T ms" on stderr. Returns the exit
// code: success, or an internal error with the reason printed.
int write_result(const std::string& path, const ImageRgba8& image, std::string_view what,
                 std::chrono::steady_clock::time_point started);

// Scales `image` to fit inside width × height keeping its aspect ratio (area
// average when shrinking, bilinear when enlarging), centred on `background`.
ImageRgba8 fit_image(const ImageRgba8& image, int width, int height, Rgba8 background);

}  // namespace candela::cli
