#include "core/file_io.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace candela {

Status write_file_atomically(const std::string& path, std::span<const unsigned char> bytes) {
  namespace fs = std::filesystem;
  fs::path target(path);
  fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
  // Built by append: GCC 12 warns falsely (-Wrestrict) on "." + string.
  std::string temporary_name(".");
  temporary_name.append(target.filename().string()).append(".XXXXXX");
  std::string pattern = (directory / temporary_name).string();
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
