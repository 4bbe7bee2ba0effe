#include "base/parallel.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace porebox {

namespace {

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

// How long a worker spins for the next pass before it sleeps: longer than the serial
// phases between a step's passes at paper scale (about 60 us of Box2D at 1.5k
// particles), short against a step at 183k (about 15 ms), where it sleeps between
// passes and the wake-up (tens of us) is lost in the step.
constexpr std::chrono::microseconds kSpin(200);

thread_local int this_slot = 0;  // pass_slot()

// Workers 1..n-1; the caller of run() is the n-th thread. Chunks are claimed under a
// lock (a pass has as many chunks as threads), so which thread runs a chunk does not
// matter and a worker late to one pass can only take chunks of the pass then running.
class Pool {
 public:
  explicit Pool(int n) : n_(n) {
    for (int t = 1; t < n_; ++t)
      workers_.emplace_back([this, t] {
        this_slot = t;
        work();
      });
  }
  ~Pool() {
    {
      std::lock_guard<std::mutex> l(m_);
      stop_ = true;
      generation_.fetch_add(1, std::memory_order_release);
    }
    cv_.notify_all();
    for (std::thread& w : workers_) w.join();
  }
  int size() const { return n_; }

  void run(int chunks, const std::function<void(int)>& job) {
    {
      std::lock_guard<std::mutex> l(m_);
      job_ = &job;
      chunks_ = chunks;
      next_ = 0;
      remaining_.store(chunks, std::memory_order_relaxed);
      generation_.fetch_add(1, std::memory_order_release);
    }
    cv_.notify_all();
    claim_and_run();
    for (unsigned k = 0; remaining_.load(std::memory_order_acquire) != 0; ++k)
      if (k < 4096) cpu_relax(); else std::this_thread::yield();
  }

 private:
  void claim_and_run() {
    for (;;) {
      const std::function<void(int)>* job;
      int k;
      {
        std::lock_guard<std::mutex> l(m_);
        if (next_ >= chunks_) return;
        k = next_++;
        job = job_;
      }
      (*job)(k);
      remaining_.fetch_sub(1, std::memory_order_acq_rel);
    }
  }

  // From generation 0, the pool's first: a worker that starts late still sees every
  // pass since, and the stop.
  void work() {
    unsigned seen = 0;
    for (;;) {
      seen = wait_for_pass(seen);
      {
        std::lock_guard<std::mutex> l(m_);
        if (stop_) return;
      }
      claim_and_run();
    }
  }

  unsigned wait_for_pass(unsigned seen) {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point until = Clock::now() + kSpin;
    for (unsigned k = 1;; ++k) {
      const unsigned g = generation_.load(std::memory_order_acquire);
      if (g != seen) return g;
      cpu_relax();
      if (k % 256 == 0 && Clock::now() > until) break;
    }
    std::unique_lock<std::mutex> l(m_);
    cv_.wait(l, [&] { return generation_.load(std::memory_order_acquire) != seen; });
    return generation_.load(std::memory_order_acquire);
  }

  const int n_;
  std::vector<std::thread> workers_;
  std::mutex m_;
  std::condition_variable cv_;
  std::atomic<unsigned> generation_{0};
  std::atomic<int> remaining_{0};
  const std::function<void(int)>* job_ = nullptr;  // guarded by m_
  int chunks_ = 0, next_ = 0;                       // guarded by m_
  bool stop_ = false;                               // guarded by m_
};

std::atomic<int> wanted{1};
std::mutex pool_busy;  // held while a pass runs on the pool
std::unique_ptr<Pool> pool;

}  // namespace

void set_threads(int n) { wanted.store(std::max(1, n)); }
int threads() { return wanted.load(); }

int hardware_threads() { return std::max(1, int(std::thread::hardware_concurrency())); }
int default_threads(int jobs) {
  if (const char* env = std::getenv("POREBOX_THREADS")) {
    char* end = nullptr;
    const long n = std::strtol(env, &end, 10);
    if (end != env && *end == '\0' && n >= 1 && n <= 1024) return int(n);
  }
  return std::max(1, hardware_threads() / std::max(1, jobs));
}

int pass_slot() { return this_slot; }

int chunk_count(std::size_t n, std::size_t min_chunk) {
  if (n == 0) return 0;
  const std::size_t by_size = std::max<std::size_t>(1, n / std::max<std::size_t>(1, min_chunk));
  return int(std::min<std::size_t>(std::size_t(threads()), by_size));
}

namespace {

// Set while this thread runs a job of a pass: a pass started from inside one (Box2D's
// island inside the step's jobs) runs on this thread, as does one started while another
// thread's pass holds the pool.
thread_local bool inside_pass = false;

// one(0) .. one(count - 1) on the pool, each job claimed once in that order, or one
// after another here when the pool is taken; an exception in a job is rethrown here
// after every job has ended.
void run_pass(int count, const std::function<void(int)>& one) {
  std::unique_lock<std::mutex> busy(pool_busy, std::defer_lock);
  if (count <= 1 || inside_pass || !busy.try_lock()) {
    for (int k = 0; k < count; ++k) one(k);
    return;
  }
  if (!pool || pool->size() != threads()) {
    pool.reset();
    pool = std::make_unique<Pool>(threads());
  }
  struct Pass {
    const std::function<void(int)>& one;
    std::exception_ptr failure;
    std::mutex failure_lock;
    void operator()(int k) {
      inside_pass = true;
      try {
        one(k);
      } catch (...) {
        std::lock_guard<std::mutex> l(failure_lock);
        if (!failure) failure = std::current_exception();
      }
      inside_pass = false;
    }
  } pass{one, nullptr, {}};
  pool->run(count, std::ref(pass));  // a reference: no allocation per pass
  if (pass.failure) std::rethrow_exception(pass.failure);
}

}  // namespace

int parallel_chunks(std::size_t n, std::size_t min_chunk, ChunkFn fn) {
  const int chunks = chunk_count(n, min_chunk);
  auto bounds = [n, chunks](int k) { return n * std::size_t(k) / std::size_t(chunks); };
  run_pass(chunks, [&](int k) { fn(k, bounds(k), bounds(k + 1)); });
  return chunks;
}

void parallel_jobs(int jobs, ChunkFn fn) {
  run_pass(jobs, [&](int k) { fn(k, std::size_t(k), std::size_t(k) + 1); });
}

}  // namespace porebox
