// Writing files so that a reader never sees a partial one: the bytes go to a
// temporary file beside the target, which is renamed over it only once
// complete (rename is atomic within a file system, POSIX rename(2)).
#pragma once

#include <span>
#include <string>

#include "core/result.hpp"

namespace candela {

Status write_file_atomically(const std::string& path, std::span<const unsigned char> bytes);

// Whether write_file_atomically(path, …) can succeed, asked before the work
// that makes the bytes: `path` is not a directory or another non-regular
// file, its directory exists, and a temporary file can be created there
// (created and removed again, so the answer is the file system's, with its
// permissions, read-only mounts and pseudo file systems). The Error names
// the path and the reason.
Status check_writable(const std::string& path);

}  // namespace candela
