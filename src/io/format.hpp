// Record formats and the readers and writers of each.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/output.hpp"
#include "io/record.hpp"
#include "io/source.hpp"

namespace orient::io {

enum class Format { csv, jsonl, json, text };

/// "csv", "jsonl", "json", "text"; nullopt otherwise.
std::optional<Format> parse_format(std::string_view name);
std::string_view format_name(Format f);

/// Detection (SPEC.md): JSON when the first significant byte is '{' or '[' (json when it
/// is '[' followed by '[' or '{', an array of records; jsonl otherwise), csv when the
/// first record has a comma, text otherwise (an empty input is text).
Format detect_format(LineInput& in);

/// What a command's records look like, for the readers.
struct InputSpec {
  std::vector<Layout> layouts;       // tried in order against named records
  std::vector<std::string> columns;  // --columns: these fields, in this order, override
  Layout columns_layout;             // (filled by the reader from `columns`)
};

class Reader {
 public:
  virtual ~Reader() = default;
  /// Fills `rec` with the next record; false at the end. Throws InputError for a bad
  /// record; after one, next() goes on with the following record unless the error was
  /// fatal (a broken CSV header, a JSON document that lost its structure), when it
  /// returns false.
  virtual bool next(Record& rec) = 0;
};

std::unique_ptr<Reader> make_reader(Format f, LineInput& in, const InputSpec& spec);

class Writer {
 public:
  virtual ~Writer() = default;
  /// Writes one output record: `values` in the shape of `in` (its layout and pass-through).
  virtual void write(const Record& in, std::span<const double> values) = 0;
  /// Ends the output (closes a JSON array). Called once, also after an error.
  virtual void finish() {}
};

std::unique_ptr<Writer> make_writer(Format f, Output& out, int precision);

}  // namespace orient::io
