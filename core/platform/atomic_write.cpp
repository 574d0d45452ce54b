#include "platform/atomic_write.h"

#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>

namespace nesy::platform {
namespace {

// The file a path names, through any symlinks: saving writes the link's target, as an
// editor does, and leaves the link a link. A link to nowhere names the file it points at.
std::optional<std::string> link_target(const std::string& path, std::string& error) {
  std::string current = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st {};
    if (::lstat(current.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return current;
    char buffer[PATH_MAX];
    const ssize_t n = ::readlink(current.c_str(), buffer, sizeof buffer - 1);
    if (n < 0) {
      error = path + ": cannot read the symbolic link: " + std::strerror(errno);
      return std::nullopt;
    }
    std::string next(buffer, static_cast<std::size_t>(n));
    if (!next.starts_with('/')) {
      const std::size_t slash = current.rfind('/');
      if (slash != std::string::npos) next = current.substr(0, slash + 1) + next;
    }
    current = std::move(next);
  }
  error = path + ": too many levels of symbolic links";
  return std::nullopt;
}

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISFIFO(mode)) return "a pipe";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// The process's umask, read without changing it (umask(2) would, for every thread at once).
mode_t current_umask() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("Umask:", 0) == 0) return static_cast<mode_t>(std::strtoul(line.c_str() + 6, nullptr, 8));
  }
  return 022;
}

}  // namespace

std::string write_file_atomically(const std::string& requested, std::string_view content) {
  std::string link_error;
  const std::optional<std::string> target = link_target(requested, link_error);
  if (!target) return link_error;
  const std::string& path = *target;
  const auto fail = [&](const char* what) { return requested + ": " + what + ": " + std::strerror(errno); };

  // Only a regular file is replaced: a device, a folder or a pipe at the path is refused
  // (renaming over /dev/null as root would replace the device with a file).
  struct stat existing {};
  const bool exists = ::stat(path.c_str(), &existing) == 0;
  if (exists && !S_ISREG(existing.st_mode)) return requested + ": is " + kind_of(existing.st_mode) + ", not replaced";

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
  // mkstemp creates 0600. A file replaced keeps its mode (and owner, where we may set it: a
  // 0600 session stays private); a new one gets what the umask leaves of 0666.
  const mode_t mode = exists ? (existing.st_mode & 07777) : (0666 & ~current_umask());
  if (::fchmod(fd, mode) != 0) return abandon("cannot set permissions");
  if (exists && (existing.st_uid != ::geteuid() || existing.st_gid != ::getegid()))
    (void)::fchown(fd, existing.st_uid, existing.st_gid);  // only root may: otherwise the file becomes ours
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
