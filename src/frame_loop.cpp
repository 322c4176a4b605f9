// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "frame_loop.h"

#include "interruption.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <iostream>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <unistd.h>

namespace isometric_morph_tool {
namespace {

std::string seconds_text(double seconds)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", seconds);
  return text;
}

} // namespace

Progress::Progress(std::size_t total, bool quiet) : m_total(total), m_quiet(quiet), m_terminal(isatty(fileno(stderr)) != 0)
{}

void Progress::frame_done(std::size_t done)
{
  if(m_quiet) return;
  if(!m_terminal) {
    std::cerr << "frame " << done << "/" << m_total << " done\n";
    return;
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  if(done < m_total && elapsed - m_drawn_at < 0.1) return;  // at most 10 redraws a second
  m_drawn_at = elapsed;
  const double remaining = elapsed / double(done) * double(m_total - done);
  const std::size_t width = 30, filled = width * done / m_total;
  std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done << "/" << m_total
            << " frames, " << seconds_text(elapsed) << " elapsed, " << seconds_text(remaining) << " left   "
            << std::flush;
  m_open_line = true;
  if(done == m_total) end();
}

void Progress::end()
{
  if(m_open_line) std::cerr << "\n";
  m_open_line = false;
}

void run_frames(std::size_t count, unsigned threads, const std::function<Frame_worker()>& make_worker,
                Progress& progress)
{
  std::atomic<std::size_t> next(0), done(0);
  std::mutex mutex;  // guards `failure` and `progress`
  std::exception_ptr failure;
  auto fail = [&](std::exception_ptr error) {
    std::lock_guard<std::mutex> lock(mutex);
    if(!failure) failure = error;
    next = count;
  };
  // The threads begin only once all of them exist. When one cannot be started the memory is short, and no
  // thread may have begun a frame then: the library's first frame in a thread registers its thread-local
  // buffers, and glibc aborts the process when that registration finds no memory.
  std::condition_variable gate;
  bool open = false;
  auto work = [&]() {
    {
      std::unique_lock<std::mutex> lock(mutex);
      gate.wait(lock, [&] { return open; });
    }
    if(next >= count) return;  // a thread could not be started
    try {
      const Frame_worker worker = make_worker();
      for(std::size_t k = next++; k < count && !received_signal(); k = next++) {
        try {
          worker(k);
        } catch(const std::bad_alloc&) {
          throw std::runtime_error("out of memory while computing frame " + std::to_string(k));
        }
        const std::size_t finished = ++done;
        std::lock_guard<std::mutex> lock(mutex);
        progress.frame_done(finished);
      }
    } catch(const std::bad_alloc&) {
      fail(std::make_exception_ptr(std::runtime_error("out of memory while preparing a thread's frames")));
    } catch(...) {
      fail(std::current_exception());
    }
  };
  std::vector<std::thread> pool;
  const unsigned wanted = unsigned(std::min<std::size_t>(threads, count));
  for(unsigned i = 1; i < wanted; ++i) {
    try {
      pool.emplace_back(work);
    } catch(const std::system_error& e) {
      fail(std::make_exception_ptr(std::runtime_error("cannot start thread " + std::to_string(i + 1) + " of " +
                                                      std::to_string(wanted) + " (give fewer with -j): " + e.what())));
      break;
    } catch(const std::bad_alloc&) {
      fail(std::make_exception_ptr(std::runtime_error("out of memory while starting thread " + std::to_string(i + 1))));
      break;
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    open = true;
  }
  gate.notify_all();
  work();
  for(std::thread& thread : pool) thread.join();
  progress.end();
  if(failure) std::rethrow_exception(failure);
  throw_if_interrupted();
}

} // namespace isometric_morph_tool
