#include "io/blocks.hpp"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

namespace orient::io {

namespace {

struct Job {
  Block block;
  bool done = false;
};

// The workers: each takes the oldest block not taken, runs its own work over it, marks it
// done. Stopped and joined when destroyed (blocks not taken are dropped).
class Pool {
 public:
  explicit Pool(const BlockPlan& plan) {
    for (unsigned k = 0; k < plan.threads; ++k) threads_.emplace_back([this, &plan] { run(plan); });
  }
  ~Pool() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    work_.notify_all();
    for (std::thread& t : threads_) t.join();
  }
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;

  void submit(Job& job) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      queue_.push_back(&job);
    }
    work_.notify_one();
  }
  bool done(const Job& job) {
    const std::lock_guard<std::mutex> lock(mutex_);
    return job.done;
  }
  void wait(const Job& job) {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return job.done; });
  }

 private:
  void run(const BlockPlan& plan) {
    std::function<void(Block&)> work;
    std::exception_ptr unmade;  // (every block then fails with it)
    try {
      work = plan.worker();
    } catch (...) {
      unmade = std::current_exception();
    }
    for (;;) {
      Job* job = nullptr;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        work_.wait(lock, [&] { return stop_ || !queue_.empty(); });
        if (stop_) return;
        job = queue_.front();
        queue_.pop_front();
      }
      try {
        if (unmade) std::rethrow_exception(unmade);
        work(job->block);
      } catch (...) {
        job->block.stopped = std::current_exception();
      }
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        job->done = true;
      }
      done_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable work_, done_;
  std::deque<Job*> queue_;
  bool stop_ = false;
  std::vector<std::thread> threads_;  // (last: started once the rest is built)
};

constexpr std::size_t kRead = 1 << 16;

// The newlines of `bytes`: in runs of 255 bytes counted in one byte each, which GCC
// vectorises to a compare and a subtraction per 16 bytes. (std::count widens every
// byte's count to 64 bits: 3 instructions a byte, the serial part's largest cost.)
std::size_t count_newlines(std::string_view bytes) {
  std::size_t total = 0;
  for (std::size_t at = 0; at < bytes.size();) {
    const std::size_t n = std::min<std::size_t>(bytes.size() - at, 255);
    unsigned char run = 0;
    for (std::size_t i = 0; i < n; ++i) run = static_cast<unsigned char>(run + (bytes[at + i] == '\n'));
    total += run;
    at += n;
  }
  return total;
}

}  // namespace

unsigned thread_count(unsigned requested) {
  if (requested != 0) return requested;
  return std::max(1U, std::thread::hardware_concurrency());
}

BlockRest run_blocks(ByteSource& src, std::string buffered, std::size_t first_line, const BlockPlan& plan) {
  std::deque<std::unique_ptr<Job>> flight;  // in input order
  Pool pool(plan);  // (after: its threads are joined before the jobs they hold are freed)
  const std::size_t most = 2 * static_cast<std::size_t>(plan.threads);
  // A record longer than this has no end a reader would find: the rest is not cut.
  const std::size_t longest = plan.block_bytes + 2 * kMaxLine;
  auto deliver_front = [&] {
    pool.wait(*flight.front());
    const bool go = plan.deliver(flight.front()->block);
    flight.pop_front();
    return go;
  };
  auto drain = [&] {
    while (!flight.empty()) {
      if (!deliver_front()) return false;
    }
    return true;
  };

  std::string pending = std::move(buffered);  // pending[from...]: from the start of a record
  std::size_t from = 0;
  std::size_t line = first_line;
  bool end_of_input = false;
  std::exception_ptr read_error;
  auto read_more = [&] {
    const std::size_t at = pending.size();
    pending.resize(at + kRead);
    const std::size_t got = src.read(pending.data() + at, kRead);
    pending.resize(at + got);
    end_of_input = got == 0;
  };
  // The records that end within a block's bytes, or else the first that ends after them.
  auto cut_of = [&](std::string_view rest) -> std::size_t {
    for (std::size_t w = std::min(rest.size(), plan.block_bytes);; w = std::min(rest.size(), 2 * w)) {
      if (const std::size_t c = plan.record_end(rest.substr(0, w)); c != 0) return c;
      if (w == rest.size()) return 0;
    }
  };
  for (;;) {
    // Read up to a block, or less when the source would wait; more when no record ends.
    std::size_t cut = 0;
    try {
      bool waited = pending.size() > from;  // (bytes in hand are cut without waiting for more)
      for (;;) {
        const std::size_t have = pending.size() - from;
        if (!end_of_input && have < plan.block_bytes && (!waited || src.ready())) {
          read_more();
          waited = true;
          continue;
        }
        cut = cut_of(std::string_view(pending).substr(from));
        if (cut != 0) break;
        if (end_of_input) {  // (the last line, without its newline)
          cut = have;
          break;
        }
        if (have > longest) {  // a line without end: the rest is read on one thread
          if (!drain()) return {true, true, {}, 0};
          return {false, false, pending.substr(from), line};
        }
        read_more();  // no record ends yet: wait for more
      }
    } catch (...) {  // the records before it are written first, as on one thread
      read_error = std::current_exception();
      end_of_input = true;
      cut = cut_of(std::string_view(pending).substr(from));
      pending.resize(from + cut);
    }
    if (cut == 0) break;
    auto job = std::make_unique<Job>();
    job->block.bytes.assign(pending, from, cut);
    job->block.first_line = line;
    line += count_newlines(job->block.bytes);
    from += cut;
    if (from >= pending.size() - from) {  // (the bytes cut off dropped, in amortised O(1))
      pending.erase(0, from);
      from = 0;
    }
    pool.submit(*job);
    flight.push_back(std::move(job));
    while (!flight.empty() && (flight.size() >= most || pool.done(*flight.front()))) {
      if (!deliver_front()) return {true, true, {}, 0};
    }
    if (end_of_input && from == pending.size()) break;
  }
  if (!drain()) return {true, true, {}, 0};
  if (read_error) std::rethrow_exception(read_error);
  return {};
}

}  // namespace orient::io
