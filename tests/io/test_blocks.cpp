// --threads' blocks: where each reader's records end (offsets counted by hand), and
// run_blocks over memory: whole records a block, in order, lines numbered, a worker's
// failure kept with its block, a line without end left to the caller, a slow source cut
// at once.
#include <catch2/catch.hpp>

#include <atomic>
#include <stdexcept>
#include <string>

#include "io/blocks.hpp"
#include "io/format.hpp"
#include "io/helpers.hpp"

using namespace orient;

namespace {

std::size_t record_end(io::Format f, const std::string& bytes) {
  io::StringSource none("");
  io::LineInput in(none, "in");
  io::InputSpec spec = test::quat_spec();
  return io::make_reader(f, in, spec)->record_end(bytes);
}

// A source that has `pieces`, one a read, and is never ready between them (a slow pipe).
class SlowSource : public io::ByteSource {
 public:
  explicit SlowSource(std::vector<std::string> pieces) : pieces_(std::move(pieces)) {}
  std::size_t read(char* buf, std::size_t n) override {
    if (next_ == pieces_.size()) return 0;
    const std::string& p = pieces_[next_++];
    REQUIRE(p.size() <= n);
    p.copy(buf, p.size());
    return p.size();
  }
  bool ready() override { return false; }

 private:
  std::vector<std::string> pieces_;
  std::size_t next_ = 0;
};

// Runs blocks of `input` on two threads, each block's output its bytes upper-cased.
struct Delivered {
  std::vector<std::string> blocks;
  std::vector<std::size_t> first_lines;
  io::BlockRest rest;
};
Delivered run(io::ByteSource& src, std::size_t block_bytes, std::size_t fail_at_line = 0) {
  Delivered d;
  io::BlockPlan plan;
  plan.threads = 2;
  plan.block_bytes = block_bytes;
  plan.record_end = [](std::string_view b) {
    const std::size_t nl = b.rfind('\n');
    return nl == std::string_view::npos ? 0 : nl + 1;
  };
  plan.worker = [fail_at_line]() -> std::function<void(io::Block&)> {
    return [fail_at_line](io::Block& b) {
      if (b.first_line == fail_at_line) throw std::runtime_error("worker failed");
      for (char c : b.bytes) b.out += static_cast<char>(c >= 'a' && c <= 'z' ? c - 32 : c);
    };
  };
  plan.deliver = [&](io::Block& b) {
    d.blocks.push_back(b.stopped ? "stopped" : b.out);
    d.first_lines.push_back(b.first_line);
    return true;
  };
  d.rest = io::run_blocks(src, "", 1, plan);
  return d;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& b : v) s += b;
  return s;
}

}  // namespace

TEST_CASE("blocks: JSON Lines and text records end at a newline, a bracketed matrix when it closes") {
  CHECK(record_end(io::Format::jsonl, "[1,0,0,0]\n[0,1") == 10);
  CHECK(record_end(io::Format::jsonl, "[1,0,0,0") == 0);
  CHECK(record_end(io::Format::text, "1 0 0 0\n0 1") == 8);
  // "[[1 0 0]\n" (9 bytes) opens a matrix its third line closes: 9 + 9 + 10 = 28.
  const std::string m = "[[1 0 0]\n [0 1 0]\n [0 0 1]]\n";
  CHECK(record_end(io::Format::text, m) == 28);
  CHECK(record_end(io::Format::text, m.substr(0, 18)) == 0);              // still open
  CHECK(record_end(io::Format::text, "1 0 0 0\n" + m.substr(0, 18)) == 8);  // before it
  CHECK(record_end(io::Format::text, "# [ a comment\n1 0 0 0\n") == 22);
}

TEST_CASE("blocks: a CSV record ends where the reader's does, quoted lines and all") {
  CHECK(record_end(io::Format::csv, "1,0,0,0\n0,1") == 8);
  // A quoted field spanning lines: the record is "1,\"a\nb\",0,0" (11 bytes and a newline).
  CHECK(record_end(io::Format::csv, "1,\"a\nb\",0,0\n0,1,0,0\n") == 20);
  CHECK(record_end(io::Format::csv, "1,\"a\nb\",0,0\n") == 12);
  CHECK(record_end(io::Format::csv, "1,\"a\nb") == 0);
  CHECK(record_end(io::Format::csv, "9,9\n1,\"a\nb") == 4);
  // A quote inside an unquoted field is malformed at once: its line is a record.
  CHECK(record_end(io::Format::csv, "1,a\"b\n2,3\n") == 10);
  // A spanning field followed by text after its closing quote is malformed; its lines
  // after the first are read again as records: "y\"z" (malformed at once), then "3,4".
  CHECK(record_end(io::Format::csv, "1,\"x\ny\"z\n3,4\n") == 13);
  // ... but not between them before the reader has read past them: "1,\"x" cannot be
  // known malformed without the line after it.
  CHECK(record_end(io::Format::csv, "1,\"x\ny\"z\n3,\"4") == 9);
  CHECK(record_end(io::Format::csv, "1,\"x\n\"\"\n,\"a\n") == 0);  // (given back: "\"\"" then ",\"a", open)
  CHECK(record_end(io::Format::csv, "1,\"x\n\"\"\n,\"a\n9\"\n") == 15);
  // A comment or a blank line holds no record, quotes or not.
  CHECK(record_end(io::Format::csv, "# \"a quote\n\n1,2\n") == 16);
  // CRLF: the carriage return is not part of the field.
  CHECK(record_end(io::Format::csv, "1,\"a\"\r\n2,3\r\n") == 12);
}

TEST_CASE("blocks: whole lines a block, in order, each numbered from its first line") {
  std::string input;
  for (int k = 0; k < 500; ++k) input += "line " + std::to_string(k) + "\n";
  io::StringSource src(input);
  const Delivered d = run(src, 64);
  REQUIRE(d.blocks.size() > 10);
  std::string upper = input;
  for (char& c : upper) c = static_cast<char>(c >= 'a' && c <= 'z' ? c - 32 : c);
  CHECK(joined(d.blocks) == upper);
  std::size_t line = 1;
  for (std::size_t k = 0; k < d.blocks.size(); ++k) {
    CHECK(d.first_lines[k] == line);
    CHECK(d.blocks[k].back() == '\n');
    line += static_cast<std::size_t>(std::count(d.blocks[k].begin(), d.blocks[k].end(), '\n'));
  }
  CHECK(d.rest.cut);
}

TEST_CASE("blocks: a worker's failure is kept with its block, delivered in its place") {
  std::string input;
  for (int k = 0; k < 100; ++k) input += "abcdefgh\n";
  io::StringSource src(input);
  const Delivered d = run(src, 90, 31);  // 90 bytes: ten lines a block; lines 31-40 fail
  REQUIRE(d.blocks.size() == 10);
  CHECK(d.blocks[3] == "stopped");
  std::string ten;
  for (int k = 0; k < 10; ++k) ten += "ABCDEFGH\n";
  CHECK(d.blocks[2] == ten);
  CHECK(d.blocks[4] == ten);
}

TEST_CASE("blocks: a line without end is left, with the rest of the input, to one thread") {
  const std::string input = "a\nb\n" + std::string(3 * io::kMaxLine, 'x') + "\nc\n";
  io::StringSource src(input);
  const Delivered d = run(src, 1024);
  CHECK(joined(d.blocks) == "A\nB\n");
  CHECK_FALSE(d.rest.cut);
  CHECK(d.rest.first_line == 3);
  // The bytes kept start with the long line; the source holds what was not read.
  std::string rest = d.rest.bytes;
  char buf[1 << 16];
  for (std::size_t n; (n = src.read(buf, sizeof buf)) > 0;) rest.append(buf, n);
  CHECK(rest == input.substr(4));
}

TEST_CASE("blocks: a source that would wait has what it gave cut at once") {
  SlowSource src({"1\n2\n", "3\n", "4\n5\n6"});
  const Delivered d = run(src, 1 << 20);
  // (the last line is known whole only at the end of the input, a read later)
  CHECK(d.blocks == std::vector<std::string>{"1\n2\n", "3\n", "4\n5\n", "6"});
  CHECK(d.first_lines == std::vector<std::size_t>{1, 3, 4, 6});
}
