#include "platform/process_memory.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace nesy::platform {

std::size_t resident_bytes() {
  // Opened once and read with pread: a limit check reads it thousands of times a second.
  static const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  char buffer[128];
  const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
  if (n <= 0) return 0;
  buffer[n] = '\0';
  unsigned long size_pages = 0, resident_pages = 0;
  if (std::sscanf(buffer, "%lu %lu", &size_pages, &resident_pages) != 2) return 0;
  static const long page = ::sysconf(_SC_PAGESIZE);
  return static_cast<std::size_t>(resident_pages) * static_cast<std::size_t>(page > 0 ? page : 4096);
}

}  // namespace nesy::platform
