#pragma once
// porebox's own phases on threads: a range split into contiguous chunks, one per
// thread, chunk k before chunk k+1 in the range's order. A pass whose results are
// summed exactly (fixed point) or kept per chunk and joined in chunk order gives the
// same bits for any thread count.
//
// The threads are a small pool of our own, not OpenMP: its workers spin for a short
// while between a step's parallel passes (the serial Box2D phases in between last tens
// of microseconds), then sleep, so porebox processes sharing the machine's cores (a
// study's jobs, a test suite) do not burn each other's time. OpenMP's wait policy is
// read from the environment at load and cannot be set per run.
#include <cstddef>
#include <type_traits>
#include <utility>

namespace porebox {

// The most threads a run, or jobs a batch, may ask for.
inline constexpr int kMaxThreads = 256;

// The threads porebox's phases use (1: everything on the calling thread). The pool is
// made on the first parallel pass after a change.
void set_threads(int n);
int threads();

// The machine's cores (std::thread::hardware_concurrency, at least 1).
int hardware_threads();
// The default: POREBOX_THREADS when it is set to a count, else the cores shared
// between `jobs` processes run side by side, at least 1.
int default_threads(int jobs);

// One chunk of a split range: items [begin, end), the chunk's index. A reference to
// the caller's callable (no copy, no allocation per pass).
class ChunkFn {
 public:
  template <class F, class = std::enable_if_t<!std::is_same<std::decay_t<F>, ChunkFn>::value>>
  ChunkFn(F& f)  // NOLINT(google-explicit-constructor): a view of any callable
      : object_(const_cast<void*>(static_cast<const void*>(&f))),
        call_([](void* o, int k, std::size_t b, std::size_t e) { (*static_cast<F*>(o))(k, b, e); }) {}
  void operator()(int chunk, std::size_t begin, std::size_t end) const { call_(object_, chunk, begin, end); }

 private:
  void* object_;
  void (*call_)(void*, int, std::size_t, std::size_t);
};

// fn over [0, n) in chunks of at least `min_chunk` items, at most threads() of them,
// run side by side; returns the number of chunks (0 when n = 0). Chunk k is
// [n k / c, n (k + 1) / c). An exception in a chunk is rethrown here after every chunk
// has ended. A pass started while another is running (two runs in one process) or from
// inside a chunk runs its chunks one after another on its own thread.
int parallel_chunks(std::size_t n, std::size_t min_chunk, ChunkFn fn);
template <class F>
int parallel_chunks(std::size_t n, std::size_t min_chunk, F&& fn) {
  return parallel_chunks(n, min_chunk, ChunkFn(fn));
}

// fn(k, k, k + 1) for k in [0, jobs), the jobs claimed in that order by the threads as
// they come free: jobs of unequal cost (a long one first, then chunks of a range that
// fill the other threads and the first when it is done). On one thread: in that order.
void parallel_jobs(int jobs, ChunkFn fn);
template <class F>
void parallel_jobs(int jobs, F&& fn) {
  parallel_jobs(jobs, ChunkFn(fn));
}

// The number of chunks parallel_chunks(n, min_chunk, ...) would use.
int chunk_count(std::size_t n, std::size_t min_chunk);

// The slot of the thread running this code in the pool: 0 for a pass's caller (and any
// thread outside the pool), k for the pool's worker k. Two jobs of one pass side by side
// never share a slot; a pass run one job after another keeps its thread's. Below the
// threads() a pass on the pool began with.
int pass_slot();

}  // namespace porebox
