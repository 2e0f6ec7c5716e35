// core/worker_pool.hpp — a fixed set of sleeping worker threads for short data-parallel phases.
//
// What it offers: WorkerPool(T) keeps T - 1 std::threads; run(tasks, f) calls f(k) for
// k = 0 .. tasks-1, task 0 on the calling thread and task k on worker k, and returns when all
// are done. Idle workers sleep on a condition variable (no busy-waiting: the caller's core is
// the event loop's). Which thread runs which task is fixed, but callers must not let results
// depend on it: the engine partitions work so that every value is computed the same way for
// any task count. The first exception thrown by a task is rethrown by run().
#pragma once
#include <algorithm>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace grangas {

class WorkerPool {
 public:
  // threads = 0: std::thread::hardware_concurrency().
  explicit WorkerPool(unsigned threads) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    size_ = threads;
    for (unsigned k = 1; k < threads; ++k) workers_.emplace_back([this, k] { loop(k); });
  }
  ~WorkerPool() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      quit_ = true;
    }
    start_.notify_all();
    for (std::thread& t : workers_) t.join();
  }
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  unsigned size() const { return size_; }

  // f(k) for k < min(tasks, size()); blocks until all have returned.
  template <class F>
  void run(unsigned tasks, F&& f) {
    tasks = std::min(tasks, size_);
    if (tasks <= 1) {
      if (tasks == 1) f(0u);
      return;
    }
    {
      std::lock_guard<std::mutex> lock(mu_);
      fn_ = [](void* ctx, unsigned k) { (*static_cast<F*>(ctx))(k); };
      ctx_ = &f;
      tasks_ = tasks;
      pending_ = tasks - 1;
      error_ = nullptr;
      ++generation_;
    }
    start_.notify_all();
    std::exception_ptr mine;
    try {
      f(0u);
    } catch (...) {
      mine = std::current_exception();
    }
    std::unique_lock<std::mutex> lock(mu_);
    done_.wait(lock, [this] { return pending_ == 0; });
    if (mine) std::rethrow_exception(mine);
    if (error_) std::rethrow_exception(error_);
  }

 private:
  void loop(unsigned k) {
    uint64_t seen = 0;
    for (;;) {
      void (*fn)(void*, unsigned);
      void* ctx;
      {
        std::unique_lock<std::mutex> lock(mu_);
        start_.wait(lock, [&] { return quit_ || generation_ != seen; });
        if (quit_) return;
        seen = generation_;
        if (k >= tasks_) continue;  // not needed this time
        fn = fn_;
        ctx = ctx_;
      }
      std::exception_ptr err;
      try {
        fn(ctx, k);
      } catch (...) {
        err = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mu_);
      if (err && !error_) error_ = err;
      if (--pending_ == 0) done_.notify_one();
    }
  }

  unsigned size_ = 1;
  std::vector<std::thread> workers_;
  std::mutex mu_;
  std::condition_variable start_, done_;
  void (*fn_)(void*, unsigned) = nullptr;
  void* ctx_ = nullptr;
  unsigned tasks_ = 0, pending_ = 0;
  uint64_t generation_ = 0;
  bool quit_ = false;
  std::exception_ptr error_;
};

}  // namespace grangas
