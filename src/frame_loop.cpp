// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "frame_loop.h"

#include "interruption.h"

#include <CGAL/Isometric_morphing/internal/Parallel_for.h>

#include <atomic>
#include <cstdio>
#include <exception>
#include <iostream>
#include <mutex>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>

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
  std::atomic<bool> stop(false);
  std::atomic<std::size_t> done(0);
  std::mutex mutex;  // guards `failure` and `progress`
  std::exception_ptr failure;
  CGAL::Isometric_morphing::internal::Per_thread<std::optional<Frame_worker> > workers;
  CGAL::Isometric_morphing::internal::run_indices<CGAL::Parallel_if_available_tag>(count, threads, [&](std::size_t k) {
    if(stop || received_signal()) return;
    try {
      std::optional<Frame_worker>& worker = workers.local();
      try {
        if(!worker) worker = make_worker();
      } catch(const std::bad_alloc&) {
        throw std::runtime_error("out of memory while preparing a thread's frames");
      }
      try {
        (*worker)(k);
      } catch(const std::bad_alloc&) {
        throw std::runtime_error("out of memory while computing frame " + std::to_string(k));
      }
      const std::size_t finished = ++done;
      std::lock_guard<std::mutex> lock(mutex);
      progress.frame_done(finished);
    } catch(...) {
      std::lock_guard<std::mutex> lock(mutex);
      if(!failure) failure = std::current_exception();
      stop = true;
    }
  });
  progress.end();
  if(failure) std::rethrow_exception(failure);
  throw_if_interrupted();
}

} // namespace isometric_morph_tool
