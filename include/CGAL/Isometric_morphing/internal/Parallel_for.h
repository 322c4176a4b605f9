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

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_PARALLEL_FOR_H
