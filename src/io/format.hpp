// Record formats and the readers and writers of each.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.hpp"
#include "io/output.hpp"
#include "io/record.hpp"
#include "io/source.hpp"

namespace orient::io {

enum class Format { csv, jsonl, json, text };

/// "csv", "jsonl", "json", "text"; nullopt otherwise.
std::optional<Format> parse_format(std::string_view name);
std::string_view format_name(Format f);
/// Every format's name, in the enum's order.
std::span<const std::string_view> format_names();

/// Detection (SPEC.md): JSON when the first significant byte is '{' or '[' (json when it
/// is '[' followed by '[' or '{', an array of records; jsonl otherwise), csv when the
/// first data line (not blank, not a '#' comment) has a delimiter (see detect_delimiter),
/// text otherwise (an empty input is text).
Format detect_format(LineInput& in);

/// The CSV delimiter of a line: a tab or ';' when it has one outside quotes (neither is
/// ever part of a number, and ';' is how spreadsheets that write decimal commas separate
/// fields), else ','.
char delimiter_of(std::string_view line);
/// delimiter_of() the first data line.
char detect_delimiter(LineInput& in);

/// "tab", "space", or one character: the delimiter --delimiter names ('\0' for space,
/// which means the text format); nullopt otherwise.
std::optional<char> parse_delimiter(std::string_view name);

/// One --columns: the fields of one rotation, by name (a CSV header's or a JSON object's)
/// or by 1-based position, in the order the command takes the values.
struct ColumnGroup {
  std::vector<std::string> names;
  std::vector<std::size_t> positions;
  /// The output names when the names are a family of the command's (resolve_columns):
  /// the family's prefix and spelling kept; empty: derived from the names.
  std::vector<std::string> out;
};

/// "5-8", "2,3,4", "qw,qx,qy,qz": positions and ranges, or names, not both. nullopt with
/// `error` set otherwise.
std::optional<ColumnGroup> parse_column_group(std::string_view text, std::string& error);

/// Names a command does not read as they stand, and the flag that would read them so.
struct Hint {
  Layout layout;
  std::string advice;
};

/// What a command's records look like, for the readers.
struct InputSpec {
  std::vector<Layout> layouts;       // tried in order against named records
  std::vector<Hint> hints;           // for messages: names the layouts miss
  /// --columns, each a rotation: these fields hold the values, whatever the layouts say.
  /// Groups are placed in the record in the order their first fields appear.
  std::vector<ColumnGroup> groups;
  char delimiter = ',';              // csv: the field delimiter
  /// csv: the header line of an input that has none (--header), as the file writes it;
  /// a first line equal to it is that header. Empty: the first line says.
  std::string header;
  /// The command's unit, for values written as students write them in CSV and text
  /// fields (pi/4, 45 deg, sqrt(2)/2: parse_value).
  orient::AngleUnit unit = orient::AngleUnit::degrees;
  /// Whether readers keep the text of each record's time value (Record::time): the first
  /// value of a named record or a --columns group, value `positional_time` (0-based) of a
  /// positional one.
  bool keep_time = false;
  std::size_t positional_time = 0;
  /// Whether the command takes a record of n values (empty: unknown). The json reader
  /// asks it to read numpy's [[..],[..],[..]] as one matrix.
  std::function<bool(std::size_t)> accepts;
};

class Reader {
 public:
  virtual ~Reader() = default;
  /// Fills `rec` with the next record; false at the end. Throws InputError for a bad
  /// record; after one, next() goes on with the following record unless the error was
  /// fatal (a broken CSV header, a JSON document that lost its structure), when it
  /// returns false.
  virtual bool next(Record& rec) = 0;

  /// --threads: a reader of the rest of the input from `in`, one block of whole records
  /// (cut at record_end()), in the state this one is in (the header read, the names
  /// resolved); the records it gives may point into this reader, which must outlive it.
  /// nullptr when this reader cannot be forked (a JSON document) or not now (lines of a
  /// malformed record given back to be read again).
  virtual std::unique_ptr<Reader> fork(LineInput& in) const {
    (void)in;
    return nullptr;
  }

  /// --threads: where the last whole record of `bytes` (whole lines, from the start of a
  /// record) ends: the offset after a newline from which this reader starts a record
  /// afresh, as it would reading every byte from the start. 0 when there is none yet (a
  /// quoted field or a bracketed matrix still open at the end of `bytes`).
  virtual std::size_t record_end(std::string_view bytes) const {
    (void)bytes;
    return 0;
  }
};

/// --columns names that hold one of the command's families (qx,qy,qz,qw: a quaternion by
/// its names) are put in the command's order, each group's output names resolved; other
/// names stay in the order given (the command's order, by position). Throws NameError for
/// names a flag of the command would read (spec.hints: x,y,z for the angles about x, y, z,
/// without --xyz-angles) and for a name given twice.
void resolve_columns(InputSpec& spec);

std::unique_ptr<Reader> make_reader(Format f, LineInput& in, const InputSpec& spec);

class Writer {
 public:
  virtual ~Writer() = default;
  /// Writes one output record: `values` in the shape of `in` (its layout and pass-through).
  virtual void write(const Record& in, std::span<const double> values) = 0;
  /// Ends the output (closes a JSON array). Called once, also after an error.
  virtual void finish() {}
  /// --threads: a writer to `out` in the state this one is in (a CSV header written, the
  /// first record of a JSON document written), for the records of one block.
  virtual std::unique_ptr<Writer> fork(Output& out) const = 0;
};

/// `delimiter`: csv's field delimiter; `header`: whether csv writes its header row.
std::unique_ptr<Writer> make_writer(Format f, Output& out, int precision, char delimiter = ',',
                                    bool header = true);

}  // namespace orient::io
