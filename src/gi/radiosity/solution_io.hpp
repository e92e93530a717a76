// The radiosity solution file: the display mesh (display_mesh.hpp) — world-
// space positions, one linear radiance per vertex, triangles — as JSON, so
// one solve serves any number of views (`candela render --renderer
// radiosity --radiosity-load FILE`). docs/radiosity.md documents it:
//
//   {"format": "candela-radiosity", "version": 1,
//    "positions": [x0, y0, z0, x1, …],   // world space, 3 per vertex
//    "radiance":  [r0, g0, b0, r1, …],   // linear radiance, 3 per vertex
//    "triangles": [a0, b0, c0, a1, …],   // vertex indices, counter-clockwise
//    "info": {…}}                        // free: how it was solved
//
// Consumes / produces: a DisplayMesh and a file path.
// Errors: a message naming the file and what is wrong (missing key, wrong
// type, an index out of range, a non-finite or negative number); the file
// is written atomically (a temporary, then renamed).
#pragma once

#include <string>

#include "core/result.hpp"
#include "gi/radiosity/display_mesh.hpp"

namespace candela::gi::radiosity {

inline constexpr const char* kSolutionFormat = "candela-radiosity";
inline constexpr int kSolutionVersion = 1;

// `info_json` is a JSON object's text stored under "info" ("" for none).
Status save_solution(const std::string& path, const DisplayMesh& mesh,
                     const std::string& info_json = "");
Result<DisplayMesh> load_solution(const std::string& path);

// The same from and to text (for tests and for callers with their own I/O).
std::string solution_to_json(const DisplayMesh& mesh, const std::string& info_json = "");
Result<DisplayMesh> solution_from_json(const std::string& text, const std::string& source);

}  // namespace candela::gi::radiosity
