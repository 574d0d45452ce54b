#include "platform/atomic_write.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace nesy::platform {

std::string write_file_atomically(const std::string& path, std::string_view content) {
  const auto fail = [&](const char* what) { return path + ": " + what + ": " + std::strerror(errno); };
  // Same folder as the target, so the rename stays within one file system (atomic).
  std::string temp = path + ".tmp-XXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) return fail("cannot create a temporary file");
  const auto abandon = [&](const char* what) {
    std::string error = fail(what);
    ::close(fd);
    ::unlink(temp.c_str());
    return error;
  };
  // mkstemp creates 0600; the file is an ordinary document, not a secret.
  if (::fchmod(fd, 0644) != 0) return abandon("cannot set permissions");
  for (std::size_t written = 0; written < content.size();) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return abandon("cannot write");
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) return abandon("cannot flush");
  if (::close(fd) != 0) {
    std::string error = fail("cannot close");
    ::unlink(temp.c_str());
    return error;
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    std::string error = fail("cannot rename the temporary file over it");
    ::unlink(temp.c_str());
    return error;
  }
  return {};
}

}  // namespace nesy::platform
