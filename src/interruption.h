// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// SIGINT, SIGTERM and SIGHUP for isometric-morph, without signal handlers: the signals are blocked in every thread
// and received by one dedicated thread with sigwait(), where any function may be called. Before the run has
// anything to clean up, a signal ends the process at once; afterwards it sets a flag that the frame loop and the
// run check, so that the run unwinds, removes its staging folders and exits with 128 + the signal's number. A
// signal that arrives once the run's files are all in place ends it with status 0: the run has succeeded.

#ifndef ISOMETRIC_MORPHING_SRC_INTERRUPTION_H
#define ISOMETRIC_MORPHING_SRC_INTERRUPTION_H

#include <stdexcept>
#include <string>

namespace isometric_morph_tool {

// Thrown by throw_if_interrupted(): the run was asked to stop by a signal.
struct Interrupted : std::runtime_error
{
  int signal_number;
  explicit Interrupted(int signal);
};

// Ignores SIGPIPE (a closed stdout or stderr gives write errors instead of ending the run), blocks SIGINT,
// SIGTERM and SIGHUP in this thread and every thread started afterwards, and starts the thread that receives
// them. Call first in main(), before any other thread exists. Throws std::system_error if no thread can start.
void start_signal_thread();

// The number of the signal received since the run has had something to clean up, 0 if none.
int received_signal();

// Throws Interrupted if a signal was received.
void throw_if_interrupted();

// For the tests: sends this process the signal whose number is in ISOMETRIC_MORPH_SIGNAL_SELF (SIGINT, SIGTERM or
// SIGHUP), if set, and returns once the signal thread has received it.
void signal_self_if_asked();

// While an object of this type lives, a signal only sets the flag (the run has files to remove); before and
// after, it ends the process at once with the message "interrupted by SIG...".
class Cleanup_scope
{
public:
  Cleanup_scope();
  ~Cleanup_scope();
  Cleanup_scope(const Cleanup_scope&) = delete;
  Cleanup_scope& operator=(const Cleanup_scope&) = delete;
};

// The exit status of a run ended by `signal`: 128 + its number (130 for SIGINT, 143 for SIGTERM, 129 for SIGHUP).
inline int exit_status_of_signal(int signal) { return 128 + signal; }

} // namespace isometric_morph_tool

#endif
