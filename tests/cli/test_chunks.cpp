// --header and --headerless-output: a CSV file cut into chunks (Spark partitions, GNU
// parallel blocks, split -l) is converted chunk by chunk, each told the file's header, and
// the outputs, the first with its header and the rest without, concatenate to the output
// of one process on the whole file. Values here are closed forms: a quarter turn about z
// is (sqrt(1/2), 0, 0, sqrt(1/2)).
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "support/process.hpp"

using orient::test::has;
using orient::test::Result;
using orient::test::run_orient;

namespace {

const std::string kHeader = "frame,alpha,beta,gamma,note";

// Rows with a pass-through frame number before the angles and a note after them.
std::string rows(int from, int to) {
  std::string s;
  for (int k = from; k <= to; ++k) {
    const std::string n = std::to_string(k);
    s += n + ",0,0," + std::to_string(k % 4 * 90) + ",n" + n + "\n";
  }
  return s;
}

}  // namespace

TEST_CASE("chunks: chunks told the header concatenate to one process's output, header included") {
  const std::string file = kHeader + "\n" + rows(1, 40);
  const Result whole = run_orient({"euler2quat"}, file);
  REQUIRE(whole.status == 0);
  REQUIRE(whole.out.rfind("frame,w,x,y,z,note\n", 0) == 0);
  // Row 1: gamma 90 about z, a quarter turn: cos 45 and sin 45 degrees are sqrt(1/2).
  CHECK(has(whole.out, "\n1,0.7071067811865476,0,0,0.7071067811865476,n1\n"));
  // Cut after rows 1, 13 and 39: each chunk its own process.
  const std::vector<std::string> chunks = {kHeader + "\n" + rows(1, 1), rows(2, 13), rows(14, 39), rows(40, 40)};
  std::string joined;
  for (std::size_t c = 0; c < chunks.size(); ++c) {
    std::vector<std::string> args = {"euler2quat", "--header", kHeader};
    if (c != 0) args.emplace_back("--headerless-output");
    const Result part = run_orient(args, chunks[c]);
    INFO("chunk " << c);
    REQUIRE(part.status == 0);
    CHECK(part.err.empty());
    joined += part.out;
  }
  CHECK(joined == whole.out);
  // The first chunk holds header and rows; the header line, equal to --header's, is read
  // as the header and written once.
  const Result first = run_orient({"euler2quat", "--header", kHeader}, kHeader + "\n" + rows(1, 13));
  const Result rest = run_orient({"euler2quat", "--header", kHeader, "--headerless-output"}, rows(14, 40));
  CHECK(first.out + rest.out == whole.out);
  // A chunk of the header line alone has no records, and writes nothing, as one process
  // on a file of only the header does.
  CHECK(run_orient({"euler2quat", "--header", kHeader}, kHeader + "\n").out.empty());
  CHECK(run_orient({"euler2quat"}, kHeader + "\n").out.empty());
}

TEST_CASE("chunks: --header gives a headerless CSV its names, with the file's delimiter") {
  const Result r = run_orient({"euler2quat", "--header", "frame;alpha;beta;gamma"}, "7;0;0;90\n");
  CHECK(r.status == 0);
  CHECK(r.out == "frame;w;x;y;z\n7;0.7071067811865476;0;0;0.7071067811865476\n");
  // Names read by --columns from it, and other commands alike.
  const Result cols = run_orient({"quat2euler", "--header", "id,a,b,c,d", "--columns", "a,b,c,d"},
                                 "p,0.7071067811865476,0,0,0.7071067811865476\n");
  CHECK(cols.status == 0);
  CHECK(cols.out == "id,alpha,beta,gamma\np,0,0,90\n");
  const Result inverse = run_orient({"inverse", "--from", "quat", "--header", "qw,qx,qy,qz", "--headerless-output"},
                                    "0.7071067811865476,0,0,0.7071067811865476\n");
  CHECK(inverse.status == 0);
  CHECK(inverse.out == "0.7071067811865476,0,0,-0.7071067811865476\n");
}

TEST_CASE("chunks: --header, a chunk's own different header is a bad record at its line") {
  const Result r = run_orient({"euler2quat", "--header", "alpha,beta,gamma"}, "x,y,z\n0,0,90\n");
  CHECK(r.status == 3);
  CHECK(has(r.err, "stdin:1"));
  CHECK(r.out.empty());
  // With --keep-going the rows after it are written (line numbers are the chunk's own).
  const Result going = run_orient({"euler2quat", "--header", "alpha,beta,gamma", "--keep-going"},
                                  "x,y,z\n0,0,90\n");
  CHECK(going.status == 3);
  CHECK(going.out == "w,x,y,z\n0.7071067811865476,0,0,0.7071067811865476\n");
}

TEST_CASE("chunks: --header and --headerless-output are refused where they mean nothing") {
  auto usage = [](const std::vector<std::string>& args, const std::string& why) {
    const Result r = run_orient(args, "0,0,90\n");
    INFO(args.back());
    CHECK(r.status == 2);
    CHECK(has(r.err, why));
    CHECK(r.out.empty());
  };
  usage({"euler2quat", "--header", "frame,a,b,c"}, "--header frame,a,b,c: the header names no rotation fields");
  usage({"euler2quat", "--header", "\"alpha,beta,gamma"}, "its quotes are not those of a CSV line");
  usage({"euler2quat", "--header", " "}, "give the header line");
  usage({"euler2quat", "--header", "alpha,alpha,gamma"}, "twice");
  usage({"euler2quat", "--header", "alpha,beta,gamma", "--format", "jsonl"}, "only a CSV input has a header line");
  usage({"euler2quat", "--header", "alpha beta gamma", "--delimiter", "space"}, "only a CSV input");
  usage({"euler2quat", "--headerless-output", "--output-format", "jsonl"}, "only CSV output has a header row");
  usage({"random", "--headerless-output"}, "the output is text");
  usage({"presets", "--header", "a"}, "--header");
}
