// The one list of libcandela-gl's exported entry points (name → address),
// from which OSMesaGetProcAddress answers. Every extern "C" gl*/OSMesa*
// function the library defines has a line in entry_points.cpp; a test checks
// the list against the library's dynamic symbol table.
#pragma once

#include <span>

#include "gl/gl_headers.hpp"

namespace candela::gl {

struct EntryPoint {
  const char* name;
  OSMESAproc address;
};

std::span<const EntryPoint> entry_points();

// The address of the entry point `name`, or nullptr.
OSMESAproc find_entry_point(const char* name);

}  // namespace candela::gl
