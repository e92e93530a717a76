#include "core/file_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace candela {
namespace {

namespace fs = std::filesystem;

fs::path directory_of(const fs::path& target) {
  return target.has_parent_path() ? target.parent_path() : fs::path(".");
}

// The mkstemp pattern of the temporary file beside `target`: ".NAME.XXXXXX".
std::string temporary_pattern(const fs::path& target) {
  // Built by append: GCC 12 warns falsely (-Wrestrict) on "." + string.
  std::string temporary_name(".");
  temporary_name.append(target.filename().string()).append(".XXXXXX");
  return (directory_of(target) / temporary_name).string();
}

}  // namespace

Status check_writable(const std::string& path) {
  if (path.empty()) return Error{"an empty file name"};
  const fs::path target(path);
  std::error_code error;
  const fs::file_status status = fs::status(target, error);
  if (fs::is_directory(status)) return Error{path + " is a directory"};
  if (fs::exists(status) && !fs::is_regular_file(status))
    return Error{path + " is not a regular file"};
  if (!target.has_filename()) return Error{path + " names no file"};
  const fs::path directory = directory_of(target);
  const fs::file_status directory_status = fs::status(directory, error);
  if (!fs::exists(directory_status))
    return Error{path + ": the directory " + directory.string() + " does not exist"};
  if (!fs::is_directory(directory_status))
    return Error{path + ": " + directory.string() + " is not a directory"};
  std::string pattern = temporary_pattern(target);
  const int fd = mkstemp(pattern.data());
  if (fd < 0)
    return Error{path + ": cannot create a file in " + directory.string() + " (" +
                 std::strerror(errno) + ")"};
  ::close(fd);
  ::unlink(pattern.c_str());
  return {};
}

Status write_file_atomically(const std::string& path, std::span<const unsigned char> bytes) {
  std::string pattern = temporary_pattern(fs::path(path));
  int fd = mkstemp(pattern.data());
  if (fd < 0) return Error{path + ": cannot create a temporary file: " + std::strerror(errno)};

  size_t written = 0;
  while (written < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      std::string reason = std::strerror(errno);
      ::close(fd);
      ::unlink(pattern.c_str());
      return Error{path + ": write failed: " + reason};
    }
    written += static_cast<size_t>(n);
  }
  // mkstemp creates the file 0600; give it the usual permissions (umask applies).
  mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  if (::close(fd) != 0) {
    std::string reason = std::strerror(errno);
    ::unlink(pattern.c_str());
    return Error{path + ": write failed: " + reason};
  }
  if (std::rename(pattern.c_str(), path.c_str()) != 0) {
    std::string reason = std::strerror(errno);
    ::unlink(pattern.c_str());
    return Error{path + ": cannot replace file: " + reason};
  }
  return {};
}

}  // namespace candela
