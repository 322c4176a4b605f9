// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_PARALLEL_FOR_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_PARALLEL_FOR_H

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// Calls task(i) for every i in [0, count), on up to `threads` threads, the calling one among them, and returns
// when all calls are done. If some throw, the exception of the lowest i is rethrown, whatever the threads'
// timing. The threads begin only once all of them exist: if one cannot be started (the memory is short) the
// calling thread does all the calls alone, since a new thread's first thread-local buffer may then abort the
// process (glibc aborts when it cannot register the buffer's destructor).
template <class Task>
void parallel_for(std::size_t count, std::size_t threads, const Task& task)
{
  std::vector<std::exception_ptr> failures(count);
  std::atomic<std::size_t> next(0);
  std::mutex mutex;
  std::condition_variable gate;
  bool open = false, alone = false;
  auto work = [&]() {
    for(std::size_t i = next++; i < count; i = next++) {
      try {
        task(i);
      } catch(...) {
        failures[i] = std::current_exception();
      }
    }
  };
  auto helper = [&]() {
    {
      std::unique_lock<std::mutex> lock(mutex);
      gate.wait(lock, [&] { return open; });
      if(alone) return;
    }
    work();
  };
  std::vector<std::thread> pool;
  const std::size_t wanted = std::min(threads, count);
  try {
    while(pool.size() + 1 < wanted) pool.emplace_back(helper);
  } catch(...) {  // std::system_error or std::bad_alloc
    alone = true;
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    open = true;
  }
  gate.notify_all();
  work();
  for(std::thread& thread : pool) thread.join();
  for(const std::exception_ptr& failure : failures)
    if(failure) std::rethrow_exception(failure);
}

// The calling thread and up to `threads - 1` helpers kept for many short parallel steps (the conjugate-gradient
// iterations of one fit): run(task) calls task(part, parts) for every part in [0, parts) at once, part 0 on the
// calling thread, and returns when all calls are done. Between steps the helpers yield briefly, then sleep. The
// tasks must not throw. If a helper cannot be started the team is smaller (parts() tells), for the reason given
// at parallel_for().
class Thread_team
{
public:
  explicit Thread_team(std::size_t threads)
  {
    try {
      while(m_helpers.size() + 1 < threads) {
        const std::size_t part = m_helpers.size() + 1;
        m_helpers.emplace_back([this, part] { serve(part); });
      }
    } catch(...) {  // std::system_error or std::bad_alloc: fewer helpers
    }
    m_parts = m_helpers.size() + 1;
  }

  Thread_team(const Thread_team&) = delete;
  Thread_team& operator=(const Thread_team&) = delete;

  ~Thread_team()
  {
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_stop = true;
      ++m_generation;
    }
    m_wake.notify_all();
    for(std::thread& helper : m_helpers) helper.join();
  }

  std::size_t parts() const { return m_parts; }

  template <class Task>
  void run(const Task& task)
  {
    if(m_parts == 1) {
      task(std::size_t(0), std::size_t(1));
      return;
    }
    m_call = [](const void* context, std::size_t part, std::size_t parts) {
      (*static_cast<const Task*>(context))(part, parts);
    };
    m_context = &task;
    m_pending.store(m_parts - 1, std::memory_order_relaxed);
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_generation.fetch_add(1, std::memory_order_release);
    }
    m_wake.notify_all();
    task(std::size_t(0), m_parts);
    while(m_pending.load(std::memory_order_acquire) != 0) std::this_thread::yield();
  }

private:
  void serve(std::size_t part)
  {
    std::size_t seen = 0;
    for(;;) {
      // a short wait first, yielding (the calling thread may need this core): the next step usually comes
      // within microseconds
      for(int spin = 0; spin < 200 && m_generation.load(std::memory_order_acquire) == seen; ++spin)
        std::this_thread::yield();
      if(m_generation.load(std::memory_order_acquire) == seen) {
        std::unique_lock<std::mutex> lock(m_mutex);
        m_wake.wait(lock, [&] { return m_generation.load(std::memory_order_acquire) != seen; });
      }
      seen = m_generation.load(std::memory_order_acquire);
      if(m_stop) return;
      m_call(m_context, part, m_parts);
      m_pending.fetch_sub(1, std::memory_order_acq_rel);
    }
  }

  std::vector<std::thread> m_helpers;
  std::size_t m_parts = 1;
  std::mutex m_mutex;
  std::condition_variable m_wake;
  std::atomic<std::size_t> m_generation{0}, m_pending{0};
  bool m_stop = false;  // written under m_mutex, read after a new generation
  void (*m_call)(const void*, std::size_t, std::size_t) = nullptr;
  const void* m_context = nullptr;
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_PARALLEL_FOR_H
