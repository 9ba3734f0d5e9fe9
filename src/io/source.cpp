#include "io/source.hpp"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "io/errors.hpp"

namespace orient::io {

namespace {
constexpr std::size_t kChunk = 1 << 16;
InputError too_long(const std::string& name, std::size_t line) {
  return InputError({name, line, 1}, "line longer than " + std::to_string(kMaxLine) + " bytes: skipped");
}
bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}
}  // namespace

std::size_t FdSource::read(char* buf, std::size_t n) {
  for (;;) {
    const ssize_t got = ::read(fd_, buf, n);
    if (got >= 0) return static_cast<std::size_t>(got);
    if (errno == EINTR) continue;
    throw IoError("cannot read " + name_ + ": " + std::strerror(errno));
  }
}

std::size_t StringSource::read(char* buf, std::size_t n) {
  if (at_ == bytes_.size() && then_ != nullptr) return then_->read(buf, n);
  const std::size_t k = std::min(n, bytes_.size() - at_);
  bytes_.copy(buf, k, at_);
  at_ += k;
  return k;
}

bool FdSource::ready() {
  pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, 0) != 0;  // (an error, too, is for read() to report)
}

LineInput::LineInput(ByteSource& src, std::string name)
    : src_(src), name_(std::move(name)), buf_(kChunk) {}

LineInput::LineInput(ByteSource& src, std::string name, std::size_t first_line)
    : src_(src), name_(std::move(name)), buf_(kChunk), started_(true), next_line_(first_line) {}

std::string LineInput::take_buffered() {
  std::string rest(buf_.data() + begin_, end_ - begin_);
  begin_ = end_ = 0;
  return rest;
}

bool LineInput::fill() {
  if (eof_) return false;
  if (begin_ > 0) {  // keep the unread bytes at the front
    std::memmove(buf_.data(), buf_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (buf_.size() - end_ < kChunk / 2) buf_.resize(end_ + kChunk);
  const std::size_t got = src_.read(buf_.data() + end_, buf_.size() - end_);
  if (got == 0) {
    eof_ = true;
    return false;
  }
  end_ += got;
  if (!started_) {
    skip_byte_order_mark();
    if (begin_ == end_) return fill();  // nothing but the mark yet: callers expect a byte
  }
  return true;
}

void LineInput::skip_byte_order_mark() {
  // Excel and Notepad start UTF-8 files with EF BB BF; it is not part of the first field.
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  started_ = true;
  while (end_ - begin_ < kBom.size() && !eof_) {  // a source may return one byte at a time
    const std::size_t got = src_.read(buf_.data() + end_, buf_.size() - end_);
    if (got == 0) eof_ = true;
    end_ += got;
  }
  if (std::string_view(buf_.data() + begin_, end_ - begin_).starts_with(kBom)) {
    begin_ += kBom.size();
  }
}

bool LineInput::next_slow(std::string_view& line) {
  std::size_t scanned = begin_;
  for (;;) {
    const void* nl = std::memchr(buf_.data() + scanned, '\n', end_ - scanned);
    if (nl != nullptr) {
      const std::size_t at = static_cast<std::size_t>(static_cast<const char*>(nl) - buf_.data());
      std::size_t len = at - begin_;
      if (len > kMaxLine) {  // (its newline arrived with the bytes that made it too long)
        begin_ = at + 1;
        line_ = next_line_++;
        throw too_long(name_, line_);
      }
      if (len > 0 && buf_[begin_ + len - 1] == '\r') --len;
      line = std::string_view(buf_.data() + begin_, len);
      begin_ = at + 1;
      line_ = next_line_++;
      return true;
    }
    if (end_ - begin_ > kMaxLine) {
      // Too long: drop it up to its newline, then report it.
      line_ = next_line_++;
      for (;;) {
        begin_ = end_ = 0;
        if (!fill()) break;
        const void* skip = std::memchr(buf_.data(), '\n', end_);
        if (skip != nullptr) {
          begin_ = static_cast<std::size_t>(static_cast<const char*>(skip) - buf_.data()) + 1;
          break;
        }
      }
      // Keep what follows the newline (a regular file's read fills the whole grown
      // buffer, so it may hold much more than a chunk); give back the rest of the memory.
      const std::size_t rest = end_ - begin_;
      std::memmove(buf_.data(), buf_.data() + begin_, rest);
      begin_ = 0;
      end_ = rest;
      buf_.resize(std::max(kChunk, rest));
      buf_.shrink_to_fit();
      throw too_long(name_, line_);
    }
    const std::size_t kept = end_ - begin_;
    if (!fill()) {
      if (kept == 0) return false;
      std::size_t len = end_ - begin_;  // a last line without a newline
      if (len > 0 && buf_[begin_ + len - 1] == '\r') --len;
      line = std::string_view(buf_.data() + begin_, len);
      begin_ = end_;
      line_ = next_line_++;
      return true;
    }
    scanned = begin_ + kept;  // fill() moved the unread bytes to the front
  }
}

int LineInput::peek_significant(int k) {
  std::size_t at = begin_;
  int seen = -1;
  for (;;) {
    while (at < end_) {
      if (!is_blank(buf_[at]) && ++seen == k) return static_cast<unsigned char>(buf_[at]);
      ++at;
    }
    const std::size_t offset = at - begin_;
    if (offset > kMaxLine || !fill()) return -1;
    at = begin_ + offset;
  }
}

std::string_view LineInput::peek_data_line() {
  std::size_t at = begin_, start = begin_;  // (as offsets from begin_ across fills)
  auto line_is_data = [&](std::size_t end) {
    std::size_t i = start;
    while (i < end && is_blank(buf_[i])) ++i;
    return i < end && buf_[i] != '#';
  };
  for (;;) {
    while (at < end_) {
      if (buf_[at] != '\n') {
        ++at;
        continue;
      }
      if (line_is_data(at)) {
        const std::size_t len = at - start;
        return std::string_view(buf_.data() + start, len > 0 && buf_[at - 1] == '\r' ? len - 1 : len);
      }
      start = ++at;
    }
    const std::size_t offset = at - begin_, start_offset = start - begin_;
    if (offset > kMaxLine) break;
    const bool more = fill();  // (which may move the unread bytes to the front, even at the end)
    at = begin_ + offset;
    start = begin_ + start_offset;
    if (!more) break;
  }
  if (at - begin_ <= kMaxLine && line_is_data(at)) {  // a last line without a newline
    return std::string_view(buf_.data() + start, at - start);
  }
  return {};
}

int LineInput::peek() {
  if (begin_ == end_ && !fill()) return -1;
  return static_cast<unsigned char>(buf_[begin_]);
}

int LineInput::get() {
  const int c = peek();
  if (c >= 0) ++begin_;
  return c;
}

}  // namespace orient::io
