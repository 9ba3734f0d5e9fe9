#include "io/output.hpp"

#include <unistd.h>

#include <algorithm>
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

void Output::settle() {
  buf_.resize(used_);
  formatted_ = false;
}

void Output::grow(std::size_t n) {
  buf_.resize(used_ + std::max(n, kFlushAt / 16));  // (zeroed here, once for many records)
}

void Output::flush() {
  if (fd_ == kMemory) return;
  try {
    write_all(std::string_view(buf_.data(), size()));
  } catch (const IoError&) {
    buf_.clear();
    formatted_ = false;
    throw;
  }
  if (formatted_) {
    used_ = 0;  // (the slack stays, zeroed already, for the next records)
  } else {
    buf_.clear();
  }
}

void Output::append(std::string_view records) {
  if (fd_ == kMemory || records.size() < kFlushAt) {
    buffer() += records;
    end_record();
    return;
  }
  flush();
  write_all(records);
}

void Output::write_all(std::string_view bytes) {
  std::size_t at = 0;
  while (at < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + at, bytes.size() - at);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EPIPE) throw BrokenPipe();
      throw IoError(std::string("cannot write output: ") + std::strerror(errno));
    }
    at += static_cast<std::size_t>(n);
  }
}

}  // namespace orient::io
