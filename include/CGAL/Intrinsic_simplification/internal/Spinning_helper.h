// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_SPINNING_HELPER_H
#define CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_SPINNING_HELPER_H

#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#if defined(__x86_64__) || defined(__i386__) || defined(_M_X64) || defined(_M_IX86)
#include <immintrin.h>
#endif

namespace CGAL {
namespace Intrinsic_simplification {
namespace internal {

/*
One helper thread for jobs of a few tens of microseconds (the second front of a farthest point
sampling's pair of insertions), too short for a task scheduler whose workers sleep between tasks
(a TBB task_group measured no faster than one thread there): it waits for the next job by
spinning, and falls asleep only when none came for about a millisecond. Active only when asked
at construction; the thread ends with the object.
*/
class Spinning_helper
{
public:
  explicit Spinning_helper(bool active)
  {
    if (active) thread_ = std::thread([this] { run(); });
  }
  Spinning_helper(const Spinning_helper&) = delete;
  Spinning_helper& operator=(const Spinning_helper&) = delete;
  ~Spinning_helper()
  {
    if (thread_.joinable()) {
      while (state_.load() != idle) pause(); // a job posted or running ends first
      {
        std::lock_guard<std::mutex> lock(mutex_);
        quit_.store(true);
      }
      wake_.notify_one();
      thread_.join();
    }
  }

  bool active() const { return thread_.joinable(); }

  /// Runs `job` on the helper thread; call wait() before the next start().
  void start(std::function<void()> job)
  {
    job_ = std::move(job);
    error_ = nullptr;
    // Sequentially consistent, as the helper's going to sleep: a store then a load on each side,
    // so that at least one of the two sees the other's store (no lost wake-up).
    state_.store(posted);
    if (sleeping_.load()) {
      std::lock_guard<std::mutex> lock(mutex_);
      wake_.notify_one();
    }
  }
  /// Waits for the job started last; rethrows what it threw.
  void wait()
  {
    for (unsigned spins = 0; state_.load(std::memory_order_acquire) != idle; ++spins)
      if (spins < 100000)
        pause();
      else
        std::this_thread::yield(); // a long job, or a loaded machine
    if (error_) std::rethrow_exception(error_);
  }

private:
  enum State { idle, posted };
  static void pause()
  {
#if defined(__x86_64__) || defined(__i386__) || defined(_M_X64) || defined(_M_IX86)
    _mm_pause();
#else
    std::this_thread::yield();
#endif
  }
  void run()
  {
    for (int idle_rounds = 0;;) {
      const int s = state_.load(std::memory_order_acquire);
      if (s != posted) {
        if (quit_.load()) return;
        if (++idle_rounds < 20000) { // pauses of tens of cycles: about a millisecond
          pause();
          continue;
        }
        std::unique_lock<std::mutex> lock(mutex_);
        sleeping_.store(true);
        wake_.wait(lock, [this] { return state_.load() != idle || quit_.load(); });
        sleeping_.store(false);
        idle_rounds = 0;
        continue;
      }
      idle_rounds = 0;
      try {
        job_();
      } catch (...) {
        error_ = std::current_exception();
      }
      state_.store(idle, std::memory_order_release);
    }
  }

  std::atomic<int> state_{idle};
  std::atomic<bool> sleeping_{false}, quit_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  std::function<void()> job_;
  std::exception_ptr error_;
  std::thread thread_;
};

} // namespace internal
} // namespace Intrinsic_simplification
} // namespace CGAL

#endif // CGAL_INTRINSIC_SIMPLIFICATION_INTERNAL_SPINNING_HELPER_H
