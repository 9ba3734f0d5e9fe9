#include <catch2/catch.hpp>

#include "io/helpers.hpp"
#include "io/fields.hpp"
#include "io/text.hpp"

using namespace orient;
using io::Format;
using test::convert;
using test::quat_spec;

TEST_CASE("detect_format: JSON by its first byte, csv by a comma on the first line, else text") {
  const io::InputSpec spec = quat_spec();
  CHECK(convert("{\"w\":1,\"x\":0,\"y\":0,\"z\":0}\n", spec).detected == Format::jsonl);
  CHECK(convert("[1,0,0,0]\n[0,1,0,0]\n", spec).detected == Format::jsonl);
  CHECK(convert("[{\"w\":1,\"x\":0,\"y\":0,\"z\":0}]", spec).detected == Format::json);
  CHECK(convert("  \n [\n  [1,0,0,0]\n]\n", spec).detected == Format::json);
  CHECK(convert("[]", spec).detected == Format::json);
  CHECK(convert("\n\n1,0,0,0\n", spec).detected == Format::csv);
  CHECK(convert("w,x,y,z\n1,0,0,0\n", spec).detected == Format::csv);
  CHECK(convert("1 0 0 0\n0,1,0,0\n", spec).detected == Format::text);
  CHECK(convert("", spec).detected == Format::text);
}

TEST_CASE("text: numbers per line, blank and # lines skipped, a non-number names line and column") {
  const auto c = convert("1 2 3\n\n# a comment\n  -4\t5.5   6\r\n1 x2 3\n", quat_spec());
  CHECK(c.out == "1 2 3\n-4 5.5 6\n");
  CHECK(c.errors == "in:5:3: not a number: \"x2\"\n");
}

TEST_CASE("csv: without a header every field is a value, and no header is written") {
  const auto c = convert("1,0,0,0\r\n\r\n0, 1 ,0,0\n", quat_spec());
  CHECK(c.out == "1,0,0,0\n0,1,0,0\n");
  CHECK(c.errors.empty());
}

TEST_CASE("csv: a header names the fields, others pass through in place") {
  const auto c = convert("frame,w,x,y,z,label\n7,1,0,0,0,first\n8,0,1,0,0,\"a, \"\"quoted\"\" b\"\n",
                         quat_spec());
  CHECK(c.out ==
        "frame,w,x,y,z,label\n7,1,0,0,0,first\n8,0,1,0,0,\"a, \"\"quoted\"\" b\"\n");
}

TEST_CASE("csv: named fields in any order are read in the representation's order") {
  const auto c = convert("z,y,x,w,t\n0.5,0,0,2,9\n", quat_spec(), std::nullopt, Format::jsonl);
  CHECK(c.out == "{\"w\":2,\"x\":0,\"y\":0,\"z\":0.5,\"t\":9}\n");
}

TEST_CASE("csv: a quoted field may hold a line break, CRLF line ends are accepted") {
  // Output lines end in LF, and so does the line break inside the quoted field.
  const auto c = convert("w,x,y,z,note\r\n1,0,0,0,\"two\r\nlines\"\r\n0,0,0,1,x\r\n", quat_spec());
  CHECK(c.out == "w,x,y,z,note\n1,0,0,0,\"two\nlines\"\n0,0,0,1,x\n");
  CHECK(c.errors.empty());
}

TEST_CASE("csv: a header without the rotation's names is an error that names both") {
  const auto c = convert("a,b,c,d\n1,0,0,0\n", quat_spec());
  CHECK(c.out.empty());
  CHECK(c.errors.find("in:1:1: the header names no rotation fields: expected w,x,y,z or quat") == 0);
  CHECK(c.errors.find("found a,b,c,d") != std::string::npos);
}

TEST_CASE("csv: a row with the wrong number of fields or a non-number names its line") {
  const auto c = convert("w,x,y,z\n1,0,0\n1,0,zero,0\n0,0,0,1\n", quat_spec());
  CHECK(c.out == "w,x,y,z\n0,0,0,1\n");
  CHECK(c.errors ==
        "in:2:1: expected 4 fields as the header names, found 3\nin:3:5: not a number: \"zero\"\n");
}

TEST_CASE("csv: --columns picks fields by name, in order") {
  io::InputSpec spec;
  spec.layouts.push_back(io::Layout::flat({io::Family{{{"qw", "qx", "qy", "qz"}}}}, {io::OutNames{{{"w", "x", "y", "z"}}, -1}}));
  const auto c = convert("t,qx,qy,qz,qw\n0.5,0,0,1,0\n", spec);
  CHECK(c.out == "t,w,x,y,z\n0.5,0,0,0,1\n");
}

TEST_CASE("jsonl: arrays stay arrays, objects stay objects, pass-through kept in place") {
  const auto c = convert(
      "[1,0,0,0]\n{\"label\":\"a\\\"b\",\"w\":1,\"x\":0,\"y\":0,\"z\":0,\"meta\":{\"k\":[1,\"x\"]},\"ok\":true}\n",
      quat_spec());
  CHECK(c.out ==
        "[1,0,0,0]\n{\"label\":\"a\\\"b\",\"w\":1,\"x\":0,\"y\":0,\"z\":0,\"meta\":{\"k\":[1,\"x\"]},\"ok\":true}\n");
  CHECK(c.errors.empty());
}

TEST_CASE("jsonl: a nested {\"quat\": [...]} comes back nested") {
  const auto c = convert("{\"t\":1,\"quat\":[1,0,0,0]}\n", quat_spec());
  CHECK(c.out == "{\"t\":1,\"quat\":[1,0,0,0]}\n");
}

TEST_CASE("jsonl: keys with escapes are read by their text") {
  const auto c = convert("{\"\\u0077\":1,\"x\":0,\"y\":0,\"z\":0}\n", quat_spec());
  CHECK(c.out == "{\"w\":1,\"x\":0,\"y\":0,\"z\":0}\n");
}

TEST_CASE("jsonl: malformed records name their line and column, and the rest go on") {
  const auto c = convert(
      "{\"w\":1,\"x\":0,\"y\":0,\"z\":0\n"  // unterminated
      "[1,0,0,0] x\n"                      // trailing text
      "{\"w\":\"1\",\"x\":0,\"y\":0,\"z\":0}\n"  // a string where a number belongs
      "[1,0,nan,0]\n"
      "{\"a\":1}\n"
      "[0,0,0,1]\n",
      quat_spec());
  CHECK(c.out == "[0,0,0,1]\n");
  CHECK(c.errors ==
        "in:1:25: unexpected end of the record: expected ',' or '}'\n"
        "in:2:11: expected the end of the record, found \"x\"\n"
        "in:3:6: field w is a string, not a number: \"\\\"1\\\"\"\n"
        "in:4:6: expected a number, found \"nan,0]\"\n"
        "in:5:1: the object names no rotation fields: expected w,x,y,z or quat (or --columns)\n");
}

TEST_CASE("json: one array of records, read and written as a stream") {
  const std::string doc = "[\n {\"w\":1,\"x\":0,\"y\":0,\"z\":0},\n [0,1,0,0]\n]\n";
  const auto c = convert(doc, quat_spec());
  CHECK(c.detected == Format::json);
  CHECK(c.out == "[\n{\"w\":1,\"x\":0,\"y\":0,\"z\":0},\n[0,1,0,0]\n]\n");
  CHECK(convert("[]", quat_spec()).out == "[]\n");
}

TEST_CASE("json: a bad record is skipped, a broken document stops with its position") {
  const auto c = convert("[[1,0,0,0],{\"a\":1},[0,1,0,0] [0,0,1,0]]", quat_spec());
  CHECK(c.out == "[\n[1,0,0,0],\n[0,1,0,0]\n]\n");
  CHECK(c.errors.find("in:1:12: the object names no rotation fields") == 0);
  CHECK(c.errors.find("in:1:31: expected ',' or ']' between records") != std::string::npos);
  const auto t = convert("[[1,0,0,0]] trailing", quat_spec());
  CHECK(t.errors.find("unexpected text after the array of records") != std::string::npos);
  const auto u = convert("[[1,0,0,0],", quat_spec());
  CHECK(u.errors.find("expected a record") != std::string::npos);
}

TEST_CASE("formats: every format read in 1-byte pieces gives the same output as in 64 KiB pieces") {
  const std::string inputs[] = {
      "1 0 0 0\n# c\n\n0 1 0 0\n0 0 1 0",
      "frame,w,x,y,z,label\r\n1,1,0,0,0,\"a,\r\nb\"\r\n2,0,1,0,0,x\r\n",
      "{\"t\":1,\"quat\":[1,0,0,0]}\n\n{\"w\":0,\"x\":1,\"y\":0,\"z\":0,\"s\":\"\\\"\"}\n[0,0,1,0]",
      "[\n{\"w\":1,\"x\":0,\"y\":0,\"z\":0},\n[0,1,0,0],{\"quat\":[0,0,0,1],\"n\":null}\n]\n",
  };
  for (const std::string& in : inputs) {
    INFO(in);
    const auto big = convert(in, quat_spec(), std::nullopt, std::nullopt, 1 << 16);
    const auto small = convert(in, quat_spec(), std::nullopt, std::nullopt, 1);
    CHECK(big.errors.empty());
    CHECK(!big.out.empty());
    CHECK(small.out == big.out);
    CHECK(small.errors == big.errors);
  }
}

TEST_CASE("formats: pass-through fields survive a change of format") {
  const auto j = convert("frame,w,x,y,z,label\n7,1,0,0,0,\"a, b\"\n", quat_spec(), std::nullopt,
                         Format::jsonl);
  CHECK(j.out == "{\"frame\":7,\"w\":1,\"x\":0,\"y\":0,\"z\":0,\"label\":\"a, b\"}\n");
  const auto c = convert("{\"frame\":7,\"label\":\"a, b\",\"quat\":[1,0,0,0]}\n", quat_spec(),
                         std::nullopt, Format::csv);
  CHECK(c.out == "frame,label,w,x,y,z\n7,\"a, b\",1,0,0,0\n");
}

TEST_CASE("formats: a line longer than 1 MiB is reported and skipped, in bounded memory") {
  std::string in = "1 0 0 0\n" + std::string(3 << 20, '7') + "\n0 1 0 0\n";
  const auto c = convert(in, quat_spec(), Format::text);
  CHECK(c.out == "1 0 0 0\n0 1 0 0\n");
  CHECK(c.errors == "in:2:1: line longer than 1048576 bytes: skipped\n");
}

TEST_CASE("formats: a long line read as a regular file reads it (whole chunks) keeps the records after it") {
  // A regular file's read() fills the whole buffer grown for the long line, so what
  // follows the line's newline is in it: the next records must survive the skip. Each
  // format, every earlier and later record kept, whatever the size of the reads.
  const std::string long_line(3 << 20, '7');
  for (const Format f : {Format::text, Format::csv, Format::jsonl}) {
    const std::string a = f == Format::jsonl ? "[1,0,0,0]\n" : f == Format::csv ? "1,0,0,0\n" : "1 0 0 0\n";
    const std::string b = f == Format::jsonl ? "[0,1,0,0]\n" : f == Format::csv ? "0,1,0,0\n" : "0 1 0 0\n";
    std::string after;
    for (int k = 0; k < 20000; ++k) after += b;  // more than a chunk after the long line
    for (const std::size_t chunk : {std::size_t{1} << 16, std::size_t{1} << 22, std::string::npos}) {
      const auto c = convert(a + long_line + "\n" + after, quat_spec(), f, std::nullopt, chunk);
      INFO(static_cast<int>(f) << " " << chunk);
      CHECK(c.out == a + after);
      CHECK(c.errors == "in:2:1: line longer than 1048576 bytes: skipped\n");
    }
  }
}

TEST_CASE("formats: binary garbage is an error, never a crash or a hang") {
  std::string garbage;
  for (int n = 0; n < 5000; ++n) garbage += static_cast<char>((n * 7919) % 256);
  for (Format f : {Format::text, Format::csv, Format::jsonl, Format::json}) {
    const auto c = convert(garbage, quat_spec(), f);
    CHECK(!c.errors.empty());
  }
  const auto deep = convert(std::string(100000, '[') + "\n", quat_spec(), Format::jsonl);
  CHECK(deep.errors.find("nested too deeply") != std::string::npos);
}

TEST_CASE("fields: a time field's name says its unit, in brackets, parentheses or after an underscore") {
  using io::detail::written_time_unit;
  CHECK(written_time_unit("timestamp [ns]") == "ns");  // EuRoC
  CHECK(written_time_unit("t[s]") == "s");
  CHECK(written_time_unit("time (ms)") == "ms");
  CHECK(written_time_unit("timestamp_ns") == "ns");
  CHECK(written_time_unit("t_us") == "us");
  CHECK(written_time_unit("T_USEC") == "us");
  CHECK(written_time_unit("time [seconds]") == "s");
  CHECK(written_time_unit("frame") == "frames");
  CHECK(written_time_unit("%time") == "ns");  // rostopic echo -p
  CHECK(written_time_unit("t").empty());
  CHECK(written_time_unit("time [m]").empty());  // a unit, but not of time
  CHECK(written_time_unit("my_field").empty());
  CHECK(io::detail::without_time_unit("timestamp_ns") == "timestamp");
  CHECK(io::detail::without_time_unit("time (ms)") == "time");
  CHECK(io::detail::without_time_unit("t") == "t");
}
