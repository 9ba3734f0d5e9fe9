// Bytes in: a source of bytes, and a buffered reader of lines over it that never holds
// more than one line (bounded by kMaxLine) however the bytes arrive.
#pragma once

#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace orient::io {

/// Where bytes come from: a file descriptor in the program, pieces of any size in tests.
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  /// Reads up to `n` bytes into `buf`; 0 at the end. Throws IoError on a read error.
  virtual std::size_t read(char* buf, std::size_t n) = 0;
  /// Whether read() would return at once (bytes, or the end) rather than wait for bytes
  /// not yet written (a slow pipe).
  virtual bool ready() { return true; }
};

/// A POSIX file descriptor (not closed here).
class FdSource : public ByteSource {
 public:
  FdSource(int fd, std::string name) : fd_(fd), name_(std::move(name)) {}
  std::size_t read(char* buf, std::size_t n) override;
  bool ready() override;

 private:
  int fd_;
  std::string name_;
};

/// Bytes held in memory (a block of an input cut for --threads), then those of `then`
/// when given (the rest of the input after bytes read ahead).
class StringSource : public ByteSource {
 public:
  explicit StringSource(std::string bytes, ByteSource* then = nullptr) : bytes_(std::move(bytes)), then_(then) {}
  std::size_t read(char* buf, std::size_t n) override;

 private:
  std::string bytes_;
  std::size_t at_ = 0;
  ByteSource* then_;
};

/// A longest record line: beyond it the line is skipped and reported, so a huge line or
/// binary garbage without newlines costs bounded memory.
inline constexpr std::size_t kMaxLine = 1 << 20;

/// The whole lines of some bytes as LineInput gives them, without "\n" or "\r\n" (for a
/// reader's record_end): next() is false at the first line without its newline.
struct LineScan {
  explicit LineScan(std::string_view b) : bytes(b) {}
  bool next() {
    const std::size_t nl = bytes.find('\n', at);
    if (nl == std::string_view::npos) return false;
    line = bytes.substr(at, nl - at);
    too_long = line.size() > kMaxLine;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    at = nl + 1;
    return true;
  }
  std::string_view bytes;
  std::size_t at = 0;     // after the newline of the line last given
  std::string_view line;  // that line
  bool too_long = false;  // LineInput's error: more than kMaxLine bytes before its newline
};

/// Lines of a byte source, "\n" or "\r\n" terminated (the last may lack it). A UTF-8
/// byte-order mark at the very start is skipped. A line longer than kMaxLine bytes (before
/// its newline) is an error, however the bytes arrive.
class LineInput {
 public:
  LineInput(ByteSource& src, std::string name);
  /// The lines of `src` numbered from `first_line`: the rest of an input from one of its
  /// lines (a block of it), so no byte-order mark is looked for.
  LineInput(ByteSource& src, std::string name, std::size_t first_line);

  /// The next line without its terminator, valid until the next call; false at the end.
  /// Throws InputError for a line longer than kMaxLine (and skips it, so that the caller
  /// may go on with the next line).
  /// (Inline for the common line, whose newline is in the buffer and which is not too
  /// long; the rest is next_slow.)
  [[gnu::always_inline]] bool next(std::string_view& line) {
    const char* const data = buf_.data();
    const void* nl = std::memchr(data + begin_, '\n', end_ - begin_);
    if (nl == nullptr) return next_slow(line);
    const std::size_t at = static_cast<std::size_t>(static_cast<const char*>(nl) - data);
    std::size_t len = at - begin_;
    if (len > kMaxLine) return next_slow(line);
    if (len > 0 && data[at - 1] == '\r') --len;
    line = std::string_view(data + begin_, len);
    begin_ = at + 1;
    line_ = next_line_++;
    return true;
  }

  /// The k-th (0-based) byte that is not whitespace, looking ahead without consuming
  /// anything; -1 when the input ends first. Used to detect the format.
  int peek_significant(int k);

  /// The first data line: not blank, and not a comment (its first non-blank byte '#'),
  /// without consuming anything; empty when there is none within kMaxLine bytes. Valid
  /// until the next call of any other member.
  std::string_view peek_data_line();

  /// Consumes and returns the next byte, or -1 at the end (for the JSON document reader).
  int get();
  int peek();

  std::size_t line_number() const { return line_; }  // of the line last returned
  std::size_t next_line_number() const { return next_line_; }

  /// The bytes read from the source but not yet returned as lines, which are no longer
  /// this input's (the rest of the input is read on from the source by another reader).
  std::string take_buffered();
  const std::string& name() const { return name_; }

 private:
  bool next_slow(std::string_view& line);  // next(), when the buffer holds no whole line
  bool fill();  // reads more bytes; false at the end
  void skip_byte_order_mark();  // once, at the start of the input

  ByteSource& src_;
  std::string name_;
  std::vector<char> buf_;
  std::size_t begin_ = 0, end_ = 0;
  bool eof_ = false;
  bool started_ = false;  // the byte-order mark has been looked for
  std::size_t line_ = 0;
  std::size_t next_line_ = 1;
};

}  // namespace orient::io
