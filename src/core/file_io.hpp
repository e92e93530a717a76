// Writing files so that a reader never sees a partial one: the bytes go to a
// temporary file beside the target, which is renamed over it only once
// complete (rename is atomic within a file system, POSIX rename(2)).
#pragma once

#include <span>
#include <string>

#include "core/result.hpp"

namespace candela {

Status write_file_atomically(const std::string& path, std::span<const unsigned char> bytes);

}  // namespace candela
