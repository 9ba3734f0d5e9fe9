// Errors of reading and writing records, mapped to exit statuses at the top of the CLI.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace orient::io {

/// Where a value came from. line 0 is the command line, where `column` counts values.
struct Position {
  std::string source;      // file name, "stdin", or "command line"
  std::size_t line = 0;    // 1-based; 0 for the command line
  std::size_t column = 0;  // 1-based byte column (value number on the command line); 0: none

  /// "stdin:3:7", "poses.csv:12", "command line: value 2".
  std::string text() const;
};

/// Invalid input data (exit status 3): the message says what was wrong and what was found.
class InputError : public std::runtime_error {
 public:
  InputError(Position where, const std::string& what)
      : std::runtime_error(what), where_(std::move(where)) {}
  const Position& where() const noexcept { return where_; }

 private:
  Position where_;
};

/// A record a writer cannot write as it stands: its fields do not fit the CSV header
/// already written, or its text is not valid UTF-8 for JSON. The caller reports it as
/// invalid input at the record's position; nothing of the record has been written.
class RecordRejected : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Field names the command line asks for that cannot be used (exit status 2, a usage
/// error): an output name that is also a pass-through field of the input, two output
/// fields of one name, --columns names that another flag would read. Names the field;
/// nothing of the record is written.
class NameError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file that cannot be opened, read or written (exit status 4).
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The reader of our output has gone away (`orient ... | head -1`): stop quietly.
class BrokenPipe : public IoError {
 public:
  BrokenPipe() : IoError("broken pipe") {}
};

}  // namespace orient::io
