// The text format: whitespace-separated numbers, one record a line.
#pragma once

#include <cstdio>
#include <istream>
#include <span>
#include <string>

#include "io/record.hpp"

namespace orient::io {

/// Reads records line by line. Blank lines and lines starting with '#' are skipped.
class TextReader {
 public:
  TextReader(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}

  /// Fills `record` with the next line's numbers; false at the end of the input.
  /// Throws InputError naming line and column for a field that is not a number.
  bool next(Record& record);
  const std::string& source() const { return source_; }

 private:
  std::istream& in_;
  std::string source_;
  std::string line_;
  std::size_t line_number_ = 0;
};

/// Writes records as space-separated numbers into a buffered FILE*. Throws IoError when
/// the output cannot be written, BrokenPipe when its reader has gone.
class Writer {
 public:
  Writer(std::FILE* out, int precision) : out_(out), precision_(precision) {}
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  void write(std::span<const double> values);
  void flush();

 private:
  std::FILE* out_;
  int precision_;
  std::string buffer_;
};

/// Splits a command-line argument that may hold several values ("45,45,45", "0.75,") into
/// numbers, appending them to `record` with their value numbers as columns.
void append_argument(Record& record, const std::string& arg, std::size_t& value_number);

}  // namespace orient::io
