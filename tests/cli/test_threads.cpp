// --threads: every command that maps records one to one writes, on three threads and with
// blocks of any size (one byte: a record a block), the bytes, messages and exit status of
// one thread: on inputs with a header, pass-through fields, quoted fields spanning lines,
// comments, bad records (with and without --keep-going) and more than five warnings.
// One thread is what the rest of the suite checks against hand-derived values; here the
// threads are checked against it.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "support/process.hpp"

using orient::test::has;
using orient::test::Result;
using orient::test::run_orient;
using orient::test::run_shell;
using orient::test::words;

namespace {

// Rows of quaternions w,x,y,z with a name and a note around them; every seventh has a
// quoted note spanning two lines, every eleventh is not unit (a warning), and rows 40, 95
// and 150 are bad (a word, a zero quaternion, a missing field).
std::string quaternion_csv(int rows) {
  std::string s = "# poses of a test\nname,qw,qx,qy,qz,note\n";
  for (int k = 1; k <= rows; ++k) {
    const std::string number = std::to_string(k);  // (not "p" + to_string: GCC 12's -Wrestrict)
    const std::string name = std::string("p") + number;
    const double c = 0.1 * (k % 9);
    std::string q = std::to_string(1.0) + "," + std::to_string(c) + ",0.25," + std::to_string(-c / 2);
    if (k % 11 == 0) q = "2," + std::to_string(c) + ",0,0";
    if (k == 40) q = "1,x,0,0";
    if (k == 95) q = "0,0,0,0";
    if (k == 150) q = "1,0,0";
    const std::string note = k % 7 == 0 ? std::string("\"spans, a comma\nand a line\"") : std::string("n") + number;
    s += name + "," + q + "," + note + "\n";
    if (k % 13 == 0) s += "\n# a comment\n";
  }
  return s;
}

// The same rows as JSON Lines objects, and as positional text (with numpy's bracketed
// matrices for mat input).
std::string quaternion_jsonl(int rows) {
  std::string s;
  for (int k = 1; k <= rows; ++k) {
    const std::string w = k == 40 ? "\"x\"" : k % 11 == 0 ? "2" : "1";
    s += "{\"t\":" + std::to_string(k) + ",\"w\":" + w + ",\"x\":0." + std::to_string(k % 9) +
         ",\"y\":0.25,\"z\":0,\"tag\":[" + std::to_string(k) + "]}\n";
  }
  return s;
}

std::string matrix_text(int rows) {
  std::string s;
  for (int k = 1; k <= rows; ++k) {
    if (k % 5 == 0) {
      s += "[[ 0. -1.  0.]\n [ 1.  0.  0.]\n [ 0.  0.  1.]]\n";
    } else if (k == 33) {
      s += "1 0 0 0 1 0 0 0\n";
    } else {
      s += "1 0 0 0 1 0 0 0 1\n";
    }
  }
  return s;
}

void same_on_threads(const std::string& command, const std::string& input) {
  const Result one = run_orient(words(command), input);
  for (const char* blocks : {"1", "7", "100", "1000000"}) {
    INFO(command << " --threads 3 --block-size " << blocks);
    const Result three = run_orient(words(command + " --threads 3 --block-size " + blocks), input);
    CHECK(three.status == one.status);
    CHECK(three.out == one.out);
    CHECK(three.err == one.err);
  }
}

}  // namespace

TEST_CASE("threads: every one-to-one command writes what one thread writes") {
  const std::string csv = quaternion_csv(170), jsonl = quaternion_jsonl(120), text = matrix_text(60);
  // Directions with an up vector or not, parallel ones (warned), zero ones and text (bad).
  std::string directions = "id,dx,dy,dz\n";
  for (int k = 0; k < 150; ++k) {
    const std::string id = std::to_string(k) + ",";
    directions += k % 17 == 3 ? id + "0,0,0\n" : k % 23 == 5 ? id + "0,0,2\n" : k % 29 == 7 ? id + "a,1,0\n"
                                                 : id + std::to_string(k % 7 - 3) + "," + std::to_string(k % 5 - 2) + ",1\n";
  }
  for (const char* policy : {"", " --keep-going"}) {
    for (const char* format : {"", " --output-format json", " --output-format jsonl", " --output-format text"}) {
      const std::string tail = std::string(policy) + format;
      same_on_threads("quat2euler" + tail, csv);
      same_on_threads("convert --to all" + tail, csv);
      same_on_threads("inverse" + tail, jsonl);
      same_on_threads("quat2mat --4x4" + tail, jsonl);
      same_on_threads("mat2axis" + tail, text);
      same_on_threads("swing-twist --axis z" + tail, csv);
    }
    same_on_threads(std::string("swing-twist --axis 1,2,3 --to-twist-angle") + policy, jsonl);
    same_on_threads(std::string("lookat --preset ros --to euler") + policy, directions);
    same_on_threads(std::string("compose --right 0.7071067811865476,0,0,0.7071067811865476") + policy, csv);
    same_on_threads(std::string("rotate --by 0.7071067811865476,0,0,0.7071067811865476 --columns qx,qy,qz") + policy, csv);
    same_on_threads(std::string("delta --reference first") + policy, csv);
    same_on_threads(std::string("delta --to angle --reference 1,0,0,0") + policy, jsonl);
    same_on_threads(std::string("distance --to-reference 1,0,0,0") + policy, jsonl);
    same_on_threads(std::string("quat2euler --columns 2-5") + policy, "1,1,0,0,0,a\n2,1,0,0,0,b\n3,0,0,0,0,c\n4,1,0,0,1,d\n");
    same_on_threads(std::string("mat2quat --strict") + policy, text);
  }
}

TEST_CASE("threads: check in a stream keeps its verdicts and exit status") {
  std::string right, wrong;
  for (int k = 0; k < 200; ++k) {
    right += "1,0,0,0,1,0,0,0\n";
    wrong += k == 150 ? "1,0,0,0,0,1,0,0\n" : "1,0,0,0,1,0,0,0\n";
  }
  same_on_threads("check --from quat --given quat", right);
  same_on_threads("check --from quat --given quat", wrong);
  CHECK(run_orient(words("check --from quat --given quat --threads 3 --block-size 16"), right).status == 0);
  CHECK(run_orient(words("check --from quat --given quat --threads 3 --block-size 16"), wrong).status == 1);
}

TEST_CASE("threads: commands with state say they run on one thread, and do") {
  const std::string keys = "0,1,0,0,0\n1,0.7071067811865476,0,0,0.7071067811865476\n2,0,0,0,1\n";
  for (const char* command : {"interp --dt 0.25", "mean", "delta", "quat2euler --continuous"}) {
    INFO(command);
    const std::string input = std::string(command).starts_with("interp") ? keys : "1,0,0,0\n0,0,0,1\n1,0,0,0\n";
    const Result one = run_orient(words(command), input);
    const Result two = run_orient(words(std::string(command) + " --threads 2"), input);
    CHECK(two.out == one.out);
    CHECK(two.status == one.status);
    CHECK(has(two.err, "orient: note: --threads: one thread, as "));
  }
  CHECK(has(run_orient(words("quat2euler --threads 2"), "[[1,0,0,0]]").err, "a JSON document is read element by element"));
  // --threads 1 (the default) says nothing.
  CHECK(run_orient(words("delta --threads 1"), "1,0,0,0\n0,0,0,1\n").err.empty());
}

TEST_CASE("threads: a closed pipe ends the run with status 0, a bad record stops it as on one thread") {
  const Result r = run_shell(
      "awk 'BEGIN { for (k = 0; k < 400000; k++) print k % 90 \",0,0\" }' | "
      "{ \"$ORIENT\" euler2quat --threads 2 --block-size 4096; echo \"status $?\" >&2; } | head -1");
  CHECK(r.out == "1,0,0,0\n");
  CHECK(has(r.err, "status 0"));
  const Result bad = run_shell(
      "awk 'BEGIN { for (k = 1; k <= 50000; k++) print (k == 30000 ? \"x\" : k % 90) \",0,0\" }' | "
      "\"$ORIENT\" euler2quat --threads 2 --block-size 512 | wc -l");
  CHECK(bad.out.find("29999") != std::string::npos);
  CHECK(has(bad.err, "stdin:30000:1: "));
}

TEST_CASE("threads: --threads and --block-size take whole numbers in range") {
  CHECK(run_orient(words("euler2quat --threads -1"), "0,0,0\n").status == 2);
  CHECK(has(run_orient(words("euler2quat --threads 2000"), "0,0,0\n").err, "from 1 to 1024, or 0 for every core"));
  CHECK(run_orient(words("euler2quat --block-size 0"), "0,0,0\n").status == 2);
  CHECK(run_orient(words("euler2quat --threads 0"), "0,0,90\n").out == "0.7071067811865476,0,0,0.7071067811865476\n");
}
