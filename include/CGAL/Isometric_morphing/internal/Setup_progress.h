// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): Isometric_morphing team

#ifndef CGAL_ISOMETRIC_MORPHING_INTERNAL_SETUP_PROGRESS_H
#define CGAL_ISOMETRIC_MORPHING_INTERNAL_SETUP_PROGRESS_H

#include <CGAL/Isometric_morphing/Setup_cancelled.h>

#include <algorithm>
#include <atomic>
#include <functional>
#include <thread>
#include <utility>

namespace CGAL {
namespace Isometric_morphing {
namespace internal {

// The setup's advancement and the user's `callback` (CGAL's convention: it is given the fraction done, in
// [0, 1], and returns false to stop). The setup checks in at places where it may stop, from any of its threads;
// the callback is called only on the thread that started the setup (the caller's, where a user's code expects
// it, e.g. Python's signal checks), and the other threads stop at their next check once it has said stop.
class Setup_progress
{
public:
  explicit Setup_progress(std::function<bool(double)> callback = {})
    : m_callback(std::move(callback)), m_caller(std::this_thread::get_id())
  {}

  Setup_progress(const Setup_progress&) = delete;
  Setup_progress& operator=(const Setup_progress&) = delete;

  // Records that `done` of the setup is done (kept only if more than before) and checks in.
  void report(double done) const
  {
    double before = m_done.load(std::memory_order_relaxed);
    while(before < done && !m_done.compare_exchange_weak(before, done, std::memory_order_relaxed)) {
    }
    check();
  }

  // Throws Setup_cancelled if the callback, asked now on the caller's thread or earlier, said stop.
  void check() const
  {
    if(m_callback && !m_stopped.load(std::memory_order_relaxed) && std::this_thread::get_id() == m_caller &&
       !m_callback(std::min(1.0, m_done.load(std::memory_order_relaxed))))
      m_stopped.store(true, std::memory_order_relaxed);
    if(m_stopped.load(std::memory_order_relaxed)) throw Setup_cancelled();
  }

private:
  std::function<bool(double)> m_callback;
  std::thread::id m_caller;
  mutable std::atomic<double> m_done{0};
  mutable std::atomic<bool> m_stopped{false};
};

} // namespace internal
} // namespace Isometric_morphing
} // namespace CGAL

#endif // CGAL_ISOMETRIC_MORPHING_INTERNAL_SETUP_PROGRESS_H
