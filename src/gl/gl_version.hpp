// What the context advertises (DESIGN.md, "GL version"): GL_VERSION names
// the highest core version every function and feature of which Candela
// implements, and GL_EXTENSIONS only extensions that are complete, with
// their entry points exported (the ARB/EXT-suffixed aliases of core
// functions in api_extension_aliases.cpp). tests/gl/advertised_api_test.cpp
// reads the Khronos headers on the machine and checks every function of
// what is advertised, so the two lists cannot drift from the library.
#pragma once

#include <span>

namespace candela::gl {

inline constexpr int kAdvertisedMajorVersion = 1;
inline constexpr int kAdvertisedMinorVersion = 3;

// "1.3 Candela <release>", as glGetString(GL_VERSION) returns it.
const char* advertised_version_string();

// What the next core version (1.4) still lacks beyond its functions, which
// all exist: tests/gl/advertised_api_test.cpp requires this list to be
// empty exactly when GL_VERSION could move up.
std::span<const char* const> features_missing_from_next_version();

// The advertised extensions, one name each, and the space-separated string
// glGetString(GL_EXTENSIONS) returns.
std::span<const char* const> advertised_extensions();
const char* advertised_extensions_string();

}  // namespace candela::gl
