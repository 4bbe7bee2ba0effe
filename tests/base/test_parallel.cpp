// The phases' thread pool: a range split into contiguous chunks that cover it once, in
// order of their index, whatever the thread count; exceptions come back to the caller;
// two passes at once (two runs in one process) both complete; jobs of unequal cost are
// shared out as threads come free, and a pass inside a job stays on its thread; each
// thread of a pass has a slot of its own.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "base/parallel.h"

using namespace porebox;

namespace {

// Restores the thread count a test changed.
struct ThreadsKept {
  int before = threads();
  ~ThreadsKept() { set_threads(before); }
};

}  // namespace

TEST_CASE("parallel_chunks: contiguous chunks n k / c .. n (k + 1) / c, each item once, for 1 to 5 threads") {
  ThreadsKept kept;
  for (int t = 1; t <= 5; ++t) {
    set_threads(t);
    for (std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(7), std::size_t(1000), std::size_t(100003)}) {
      std::vector<std::atomic<int>> hits(n);
      std::vector<std::size_t> begins(8, 0), ends(8, 0);
      const int c = parallel_chunks(n, 10, [&](int k, std::size_t b, std::size_t e) {
        begins[std::size_t(k)] = b;
        ends[std::size_t(k)] = e;
        for (std::size_t i = b; i < e; ++i) hits[i].fetch_add(1);
      });
      // At most `t` chunks, none under 10 items unless the range is smaller than that.
      CHECK(c == chunk_count(n, 10));
      CHECK(c <= t);
      if (n == 0) CHECK(c == 0);
      if (n >= 10) CHECK(n / std::size_t(c) >= 10);
      for (int k = 0; k < c; ++k) {
        CHECK(begins[std::size_t(k)] == n * std::size_t(k) / std::size_t(c));
        CHECK(ends[std::size_t(k)] == n * std::size_t(k + 1) / std::size_t(c));
      }
      int wrong = 0;
      for (std::size_t i = 0; i < n; ++i) wrong += hits[i].load() != 1;
      CHECK(wrong == 0);
    }
  }
}

TEST_CASE("parallel_chunks: the chunks run side by side, and an exception in one comes back after all ended") {
  ThreadsKept kept;
  set_threads(2);
  // Chunk 0 waits for chunk 1 to start: this only ends if they run at once.
  std::atomic<bool> second_started{false};
  std::atomic<int> ended{0};
  parallel_chunks(2, 1, [&](int k, std::size_t, std::size_t) {
    if (k == 1) second_started = true;
    while (!second_started) std::this_thread::yield();
    ++ended;
  });
  CHECK(ended == 2);
  ended = 0;
  CHECK_THROWS_WITH_AS(parallel_chunks(4000, 1, [&](int k, std::size_t, std::size_t) {
                         ++ended;
                         if (k == 1) throw std::runtime_error("chunk 1 failed");
                       }),
                       "chunk 1 failed", std::runtime_error);
  CHECK(ended == 2);
  // The pool still works after the failure.
  std::atomic<std::size_t> sum{0};
  parallel_chunks(1000, 1, [&](int, std::size_t b, std::size_t e) { sum += e - b; });
  CHECK(sum == 1000);
}

TEST_CASE("parallel_chunks: passes started from two threads at once both cover their ranges") {
  ThreadsKept kept;
  set_threads(2);
  std::atomic<long> total{0};
  auto many_passes = [&] {
    for (int r = 0; r < 200; ++r)
      parallel_chunks(5000, 100, [&](int, std::size_t b, std::size_t e) { total += long(e - b); });
  };
  std::thread other(many_passes);
  many_passes();
  other.join();
  CHECK(total == 2L * 200 * 5000);
}

TEST_CASE("parallel_jobs: every job once and claimed in order - a long first job leaves the rest to the others") {
  ThreadsKept kept;
  for (int t = 1; t <= 3; ++t) {
    set_threads(t);
    std::vector<std::atomic<int>> hits(9);
    std::vector<int> order;  // the jobs in the order they start
    std::vector<std::thread::id> by;  // and the thread that ran each
    std::mutex order_lock;
    std::atomic<bool> first_done{false};
    std::atomic<int> later_before_first{0};
    parallel_jobs(9, [&](int k, std::size_t b, std::size_t e) {
      CHECK(b == std::size_t(k));
      CHECK(e == std::size_t(k) + 1);
      {
        std::lock_guard<std::mutex> l(order_lock);
        order.push_back(k);
        by.push_back(std::this_thread::get_id());
      }
      if (k == 0) {
        // On several threads, wait until another thread has run a later job: it
        // cannot be this one, which is busy, so jobs are shared out as threads free.
        for (int spin = 0; t > 1 && later_before_first == 0 && spin < 20000000; ++spin) std::this_thread::yield();
        first_done = true;
      } else if (!first_done) {
        ++later_before_first;
      }
      hits[std::size_t(k)].fetch_add(1);
    });
    int wrong = 0;
    for (auto& h : hits) wrong += h.load() != 1;
    CHECK(wrong == 0);
    REQUIRE(order.size() == 9);
    if (t == 1) {
      for (int k = 0; k < 9; ++k) CHECK(order[std::size_t(k)] == k);  // one thread: in order
    } else {
      // Claimed in order: each thread's jobs rise (which thread logs its start first is
      // the scheduler's choice, so the log's order across threads is not checked).
      int falling = 0;
      for (std::size_t i = 0; i < order.size(); ++i)
        for (std::size_t j = i + 1; j < order.size(); ++j) falling += by[i] == by[j] && order[j] < order[i];
      CHECK(falling == 0);
      CHECK(later_before_first > 0);
    }
  }
}

TEST_CASE("parallel_chunks: a pass started inside a job runs whole on that thread") {
  ThreadsKept kept;
  set_threads(2);
  std::atomic<long> total{0};
  std::atomic<int> off_thread{0};
  parallel_jobs(4, [&](int, std::size_t, std::size_t) {
    const std::thread::id me = std::this_thread::get_id();
    parallel_chunks(10000, 10, [&](int, std::size_t b, std::size_t e) {
      off_thread += std::this_thread::get_id() != me;
      total += long(e - b);
    });
  });
  CHECK(total == 4L * 10000);
  CHECK(off_thread == 0);
}

TEST_CASE(
    "pass_slot: one slot per thread of a pass, below its thread count, the caller's 0, kept by a pass inside a job") {
  ThreadsKept kept;
  for (int t = 1; t <= 3; ++t) {
    set_threads(t);
    std::mutex lock;
    std::vector<std::pair<std::thread::id, int>> seen;  // (thread, slot) of each job and of a pass inside it
    parallel_jobs(12, [&](int, std::size_t, std::size_t) {
      const int outer = pass_slot();
      std::this_thread::sleep_for(std::chrono::milliseconds(2));  // so every thread takes some
      int inner = -1;
      parallel_chunks(100, 10, [&](int, std::size_t, std::size_t) { inner = pass_slot(); });
      std::lock_guard<std::mutex> l(lock);
      seen.emplace_back(std::this_thread::get_id(), outer);
      CHECK(inner == outer);
    });
    REQUIRE(seen.size() == 12);
    // A thread keeps one slot; two threads never share one (so two jobs side by side
    // add to different sums).
    int wrong = 0;
    for (const auto& a : seen) {
      wrong += a.second < 0 || a.second >= t;
      for (const auto& b : seen) wrong += (a.first == b.first) != (a.second == b.second);
    }
    CHECK(wrong == 0);
  }
  CHECK(pass_slot() == 0);  // the caller's, outside any pass
}

TEST_CASE("default_threads: the cores shared between jobs, at least 1") {
  CHECK(default_threads(1) >= 1);
  CHECK(default_threads(1000000) == 1);
  CHECK(hardware_threads() >= 1);
}
