// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The frame loop of isometric-morph: frames 0..count-1 computed by a pool of threads, each taking the next frame
// not yet taken, and its progress on stderr.

#ifndef ISOMETRIC_MORPHING_SRC_FRAME_LOOP_H
#define ISOMETRIC_MORPHING_SRC_FRAME_LOOP_H

#include <chrono>
#include <cstddef>
#include <functional>

namespace isometric_morph_tool {

// Reports finished frames on stderr: on a terminal a bar redrawn in place with the elapsed and the estimated
// remaining time, otherwise one plain line per frame, which logs keep readable. A closed or failing stderr is
// ignored: progress never ends a run.
class Progress
{
public:
  Progress(std::size_t total, bool quiet);
  void frame_done(std::size_t done);
  // Ends the bar's line, so that what follows (e.g. an error) starts on a line of its own.
  void end();

private:
  std::size_t m_total;
  bool m_quiet, m_terminal;
  std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
  bool m_open_line = false;  // a bar is drawn and its line not ended
  double m_drawn_at = -1;    // seconds since start of the last redraw
};

// The work of one thread: called with the index of each frame it takes. Made once per thread by the factory
// given to run_frames(), so that it can own a copy of what it modifies (e.g. a mesh).
typedef std::function<void(std::size_t frame)> Frame_worker;

// Computes frames 0..count-1 on up to `threads` threads (TBB's, the calling one included; the calling one alone
// without TBB), each thread running a worker made by `make_worker` at its first frame, and reports each finished
// frame to `progress`. Stops taking frames at the first exception of a worker or when a signal is received (see
// interruption.h), and rethrows that exception once all threads have stopped; std::bad_alloc in a worker becomes
// a std::runtime_error naming the frame.
void run_frames(std::size_t count, unsigned threads, const std::function<Frame_worker()>& make_worker,
                Progress& progress);

} // namespace isometric_morph_tool

#endif
