// The serial part of --threads: one thread reading standard input and cutting it into
// blocks of whole CSV records (io::run_blocks), with workers that do nothing. Its time
// bounds what any number of threads can reach (bench/run.sh's scaling estimate).
//   orient_bench_blocks BLOCK_BYTES < rows.csv
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "io/blocks.hpp"
#include "io/format.hpp"

int main(int argc, char** argv) {
  using namespace orient;
  io::FdSource src(STDIN_FILENO, "stdin");
  io::StringSource none("");
  io::LineInput unused(none, "stdin");
  const io::InputSpec spec;
  const std::unique_ptr<io::Reader> csv = io::make_reader(io::Format::csv, unused, spec);
  io::BlockPlan plan;
  plan.threads = 1;
  plan.block_bytes = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 262144;
  plan.record_end = [&](std::string_view b) { return csv->record_end(b); };
  plan.worker = []() -> std::function<void(io::Block&)> { return [](io::Block&) {}; };
  std::size_t blocks = 0;
  plan.deliver = [&](io::Block&) {
    ++blocks;
    return true;
  };
  const auto start = std::chrono::steady_clock::now();
  io::run_blocks(src, "", 1, plan);
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  std::printf("%.4f %zu\n", took.count(), blocks);
  return 0;
}
