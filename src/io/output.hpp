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

  /// The bytes buffered, for writers to append to.
  std::string& buffer() {
    if (formatted_) settle();
    return buf_;
  }
  /// Room for `n` bytes at the end of the buffer, for a writer to format into; commit()
  /// then says where they end. (A std::string cannot grow without zeroing in C++20: the
  /// buffer keeps zeroed slack past the bytes, zeroed once, not once a record.)
  char* room(std::size_t n) {
    if (!formatted_) {
      used_ = buf_.size();
      formatted_ = true;
    }
    if (buf_.size() - used_ < n) grow(n);
    return buf_.data() + used_;
  }
  void commit(const char* end) { used_ = static_cast<std::size_t>(end - buf_.data()); }
  /// A record is complete: write it now if flushing per record, or when the buffer is full.
  void end_record() {
    if (per_record_ || size() >= kFlushAt) flush();
  }
  /// Writes everything buffered. Throws BrokenPipe when the reader has gone, IoError
  /// otherwise.
  void flush();
  /// Records written elsewhere (a block of --threads), after those buffered: written at
  /// once when they are many, not copied.
  void append(std::string_view records);

 private:
  std::size_t size() const { return formatted_ ? used_ : buf_.size(); }
  void settle();  // the slack cut off: buf_ holds the bytes
  void grow(std::size_t n);
  void write_all(std::string_view bytes);
  static constexpr std::size_t kFlushAt = 1 << 16;
  int fd_;
  bool per_record_;
  std::string buf_;
  bool formatted_ = false;  // room() was called: the bytes are buf_'s first used_, slack follows
  std::size_t used_ = 0;
};

}  // namespace orient::io
