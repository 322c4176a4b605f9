// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_PARALLEL_FOR_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_PARALLEL_FOR_H

// The package's parallel loops, in CGAL's convention: with `CGAL::Parallel_tag` they run on TBB's threads (CGAL's
// `CGAL_LINKED_WITH_TBB`, as `CGAL::for_each` does), up to a given number at once; with `CGAL::Sequential_tag`,
// or without TBB for `CGAL::Parallel_if_available_tag`, on the calling thread. Every task writes only its own
// results, so that they are the same for any number of threads.

#include <CGAL/tags.h>
#include <CGAL/use.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <cstddef>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// Whether ConcurrencyTag asks for TBB's threads and has them.
template <class ConcurrencyTag>
constexpr bool runs_in_parallel()
{
#ifdef CGAL_LINKED_WITH_TBB
  return std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value;
#else
  static_assert(!std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag is enabled but TBB is unavailable (CGAL_LINKED_WITH_TBB is not defined)");
  return false;
#endif
}

#ifdef CGAL_LINKED_WITH_TBB
// A TBB arena of `threads` threads, kept for the process (TBB does not give back all the memory of an arena
// created and destroyed at every call).
inline tbb::task_arena& kept_arena(std::size_t threads)
{
  static std::mutex mutex;
  static std::map<std::size_t, std::unique_ptr<tbb::task_arena> > arenas;
  std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<tbb::task_arena>& arena = arenas[threads];
  if(!arena) arena = std::make_unique<tbb::task_arena>(int(threads));
  return *arena;
}

// Runs `work` on up to `threads` threads: in the calling thread's arena when it has no more, else in a kept one.
template <class Work>
void in_arena(std::size_t threads, const Work& work)
{
  if(std::size_t(tbb::this_task_arena::max_concurrency()) <= threads) work();
  else kept_arena(threads).execute(work);
}
#endif

// Calls body(i) for every i in [0, count) on up to `threads` threads, the calling one among them, and returns when
// all calls are done. The loop is isolated: a thread waiting in it for other threads takes no work from outside
// it, so that a task's thread-local buffers stay its own until it returns.
template <class ConcurrencyTag, class Body>
void run_indices(std::size_t count, std::size_t threads, const Body& body)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(runs_in_parallel<ConcurrencyTag>() && threads > 1 && count > 1) {
    in_arena(std::min(threads, count), [&] {
      tbb::this_task_arena::isolate([&] {
        tbb::parallel_for(std::size_t(0), count, [&](std::size_t i) { body(i); });
      });
    });
    return;
  }
#else
  CGAL_USE(threads);
#endif
  for(std::size_t i = 0; i < count; ++i) body(i);
}

// Calls task(i) for every i in [0, count), on up to `threads` threads, the calling one among them. If some throw,
// the exception of the lowest i is rethrown once all are done, whatever the threads' timing.
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class Task>
void parallel_for(std::size_t count, std::size_t threads, const Task& task)
{
  std::vector<std::exception_ptr> failures(count);
  run_indices<ConcurrencyTag>(count, threads, [&](std::size_t i) {
    try {
      task(i);
    } catch(...) {
      failures[i] = std::current_exception();
    }
  });
  for(const std::exception_ptr& failure : failures)
    if(failure) std::rethrow_exception(failure);
}

// Many short parallel steps on the same threads (the conjugate-gradient iterations of one fit): run(task) calls
// task(part, parts) for every part in [0, parts) and returns when all calls are done. The tasks must not throw.
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Thread_team
{
public:
  explicit Thread_team(std::size_t threads)
    : m_parts(runs_in_parallel<ConcurrencyTag>() ? std::max<std::size_t>(threads, 1) : 1)
  {}

  std::size_t parts() const { return m_parts; }

  template <class Task>
  void run(const Task& task)
  {
#ifdef CGAL_LINKED_WITH_TBB
    if(m_parts > 1) {
      in_arena(m_parts, [&] {
        tbb::this_task_arena::isolate([&] {
          tbb::parallel_for(std::size_t(0), m_parts, [&](std::size_t part) { task(part, m_parts); },
                            tbb::static_partitioner());
        });
      });
      return;
    }
#endif
    task(std::size_t(0), std::size_t(1));
  }

private:
  std::size_t m_parts;
};

// A value of T for each thread that asks for one (local(), default-constructed at a thread's first call).
#ifdef CGAL_LINKED_WITH_TBB
template <class T>
using Per_thread = tbb::enumerable_thread_specific<T>;
#else
template <class T>
class Per_thread
{
public:
  T& local() { return m_value; }

private:
  T m_value;
};
#endif

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_PARALLEL_FOR_H
