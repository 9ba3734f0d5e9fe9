// --threads: an input cut into blocks of whole records by one thread, each block turned
// into output by one of N workers, the outputs written in input order by the first thread.
// Knows bytes and blocks only; what a block's records become is the caller's (cli/driver.cpp).
#pragma once

#include <cstddef>
#include <exception>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "io/source.hpp"

namespace orient::io {

/// What a run says on standard error, a line each: a warning, or a record skipped under
/// --keep-going. A worker's are held with its block, for the thread that writes in order.
struct Said {
  bool warning = false;
  std::string line;
};

/// One block: whole records of the input, and what a worker made of them.
struct Block {
  std::string bytes;
  std::size_t first_line = 1;  // the line number of its first line
  // The worker's:
  std::string out;                  // the output records
  std::vector<Said> said;           // ... what it says, in order
  std::size_t unsaid_warnings = 0;  // ... and warnings past those held (never shown)
  int status = 0;                   // kInvalidInput after a record skipped (--keep-going)
  std::size_t last_line = 0, last_column = 0;  // of its last record, for errors at the end
  std::exception_ptr stopped;       // what ended it early: a bad record without --keep-going
};

/// How run_blocks cuts and runs.
struct BlockPlan {
  unsigned threads = 2;
  std::size_t block_bytes = 1 << 18;  // about this many bytes a block (whole records)
  /// Where the last whole record of some bytes (whole lines from a record's start) ends;
  /// 0: none yet (io::Reader::record_end).
  std::function<std::size_t(std::string_view)> record_end;
  /// Makes the work of one worker thread, called on that thread (its own state).
  std::function<std::function<void(Block&)>()> worker;
  /// Takes each block done, in input order, on the calling thread; false stops the run.
  std::function<bool(Block&)> deliver;
};

/// What is left when run_blocks cannot cut the input: the bytes read but not cut (a
/// record of more than a block and 2 MiB: a line without end), from line `first_line`;
/// the source holds the rest. Empty and `cut` true when every byte was cut and delivered,
/// or when deliver stopped the run (`stopped`).
struct BlockRest {
  bool stopped = false;
  bool cut = true;
  std::string bytes;
  std::size_t first_line = 0;
};

/// Reads `src` after `buffered` (bytes already read, from line `first_line`), cuts blocks
/// at plan.record_end, runs plan.worker over them on plan.threads threads, and hands them
/// to plan.deliver in order, with at most 2 * threads blocks in flight: memory stays flat
/// whatever the input's size. A read that would wait (a slow pipe) cuts a block at once,
/// so output keeps up with its input. Rethrows, after every block before it is
/// delivered, an error reading `src`; and what plan.deliver throws, at once.
BlockRest run_blocks(ByteSource& src, std::string buffered, std::size_t first_line, const BlockPlan& plan);

/// The threads that --threads N asks for: N, or every core for 0.
unsigned thread_count(unsigned requested);

}  // namespace orient::io
