// Bytes out: a buffer written to a file descriptor in large pieces, or after every record
// when the output is a terminal or --unbuffered.
#pragma once

#include <string>
#include <string_view>

namespace orient::io {

class Output {
 public:
  /// Writes to `fd`; kMemory keeps everything in buffer() instead (tests, fuzzing).
  Output(int fd, bool per_record) : fd_(fd), per_record_(per_record) {}
  static constexpr int kMemory = -1;
  ~Output();
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;

  std::string& buffer() { return buf_; }
  /// A record is complete: write it now if flushing per record, or when the buffer is full.
  void end_record() {
    if (per_record_ || buf_.size() >= kFlushAt) flush();
  }
  /// Writes everything buffered. Throws BrokenPipe when the reader has gone, IoError
  /// otherwise.
  void flush();
  /// Records written elsewhere (a block of --threads), after those buffered: written at
  /// once when they are many, not copied.
  void append(std::string_view records);

 private:
  void write_all(std::string_view bytes);
  static constexpr std::size_t kFlushAt = 1 << 16;
  int fd_;
  bool per_record_;
  std::string buf_;
};

}  // namespace orient::io
