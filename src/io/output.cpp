#include "io/output.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "io/errors.hpp"

namespace orient::io {

Output::~Output() {
  try {
    flush();
  } catch (...) {  // every normal path flushes explicitly; nothing to report from here
  }
}

void Output::flush() {
  if (fd_ == kMemory) return;
  std::size_t at = 0;
  while (at < buf_.size()) {
    const ssize_t n = ::write(fd_, buf_.data() + at, buf_.size() - at);
    if (n < 0) {
      if (errno == EINTR) continue;
      buf_.clear();
      if (errno == EPIPE) throw BrokenPipe();
      throw IoError(std::string("cannot write output: ") + std::strerror(errno));
    }
    at += static_cast<std::size_t>(n);
  }
  buf_.clear();
}

}  // namespace orient::io
