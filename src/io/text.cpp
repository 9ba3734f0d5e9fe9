#include "io/text.hpp"

#include <cerrno>
#include <cstring>

#include "io/number.hpp"

namespace orient::io {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::string shown(std::string_view field) {
  constexpr std::size_t kMaxShown = 40;
  std::string s(field.substr(0, kMaxShown));
  if (field.size() > kMaxShown) s += "...";
  return "\"" + s + "\"";
}

}  // namespace

std::string Position::text() const {
  // Appended piece by piece: GCC 12 at -O3 warns falsely (-Wrestrict) on ":" + string.
  std::string s = source;
  if (line == 0) {
    if (column != 0) s.append(": value ").append(std::to_string(column));
    return s;
  }
  s.append(":").append(std::to_string(line));
  if (column != 0) s.append(":").append(std::to_string(column));
  return s;
}

bool TextReader::next(Record& record) {
  while (std::getline(in_, line_)) {
    ++line_number_;
    record.clear();
    record.line = line_number_;
    std::size_t at = 0;
    while (at < line_.size() && is_space(line_[at])) ++at;
    if (at == line_.size() || line_[at] == '#') continue;
    while (at < line_.size()) {
      std::size_t end = at;
      while (end < line_.size() && !is_space(line_[end])) ++end;
      const std::string_view field(line_.data() + at, end - at);
      const std::optional<double> v = parse_number(field);
      if (!v) {
        throw InputError({source_, line_number_, at + 1}, "not a number: " + shown(field));
      }
      record.values.push_back(*v);
      record.columns.push_back(at + 1);
      at = end;
      while (at < line_.size() && is_space(line_[at])) ++at;
    }
    return true;
  }
  if (in_.bad()) throw IoError(source_ + ": read error");
  return false;
}

Writer::~Writer() {
  try {
    flush();
  } catch (...) {  // flushed explicitly on every normal path; nothing to report here
  }
}

void Writer::write(std::span<const double> values) {
  for (std::size_t n = 0; n < values.size(); ++n) {
    if (n != 0) buffer_ += ' ';
    append_number(buffer_, values[n], precision_);
  }
  buffer_ += '\n';
  constexpr std::size_t kFlushAt = 1 << 16;
  if (buffer_.size() >= kFlushAt) flush();
}

void Writer::flush() {
  if (!buffer_.empty()) {
    const std::size_t written = std::fwrite(buffer_.data(), 1, buffer_.size(), out_);
    const bool complete = written == buffer_.size();
    buffer_.clear();
    if (!complete) {
      if (errno == EPIPE) throw BrokenPipe();
      throw IoError(std::string("cannot write output: ") + std::strerror(errno));
    }
  }
  if (std::fflush(out_) != 0) {
    if (errno == EPIPE) throw BrokenPipe();
    throw IoError(std::string("cannot write output: ") + std::strerror(errno));
  }
}

void append_argument(Record& record, const std::string& arg, std::size_t& value_number) {
  std::size_t at = 0;
  while (at <= arg.size()) {
    std::size_t end = arg.find(',', at);
    if (end == std::string::npos) end = arg.size();
    std::string_view field(arg.data() + at, end - at);
    while (!field.empty() && is_space(field.front())) field.remove_prefix(1);
    while (!field.empty() && is_space(field.back())) field.remove_suffix(1);
    if (!field.empty()) {  // "0.75," pasted from a slide leaves an empty piece
      ++value_number;
      const std::optional<double> v = parse_number(field);
      if (!v) throw InputError({"command line", 0, value_number}, "not a number: " + shown(field));
      record.values.push_back(*v);
      record.columns.push_back(value_number);
    }
    at = end + 1;
  }
}

}  // namespace orient::io
