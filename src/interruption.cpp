// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "interruption.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

namespace isometric_morph_tool {
namespace {

std::atomic<int> signal_received(0);
std::mutex scope_mutex;  // held while a signal is handled and while a cleanup scope opens or closes
bool cleanup_pending = false;
bool files_complete = false;  // a cleanup scope has closed: the run's files are in place

const char* signal_name(int signal)
{
  return signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : signal == SIGHUP ? "SIGHUP" : "a signal";
}

const int stop_signal_numbers[] = {SIGINT, SIGTERM, SIGHUP};

sigset_t stop_signals()
{
  sigset_t set;
  sigemptyset(&set);
  for(const int signal : stop_signal_numbers) sigaddset(&set, signal);
  return set;
}

// Nothing to clean up: the message, and the end of the process (no destructor of the run may run concurrently).
// A run whose files are all in place has succeeded, whatever arrives afterwards: it exits 0 and says so.
[[noreturn]] void exit_at_once(int signal)
{
  if(files_complete)
    std::fprintf(stderr, "isometric-morph: %s arrived after the run's files were complete: they are in place and "
                         "the run succeeded\n", signal_name(signal));
  else
    std::fprintf(stderr, "error: interrupted by %s; no file was written\n", signal_name(signal));
  std::fflush(stderr);
  ::_exit(files_complete ? 0 : exit_status_of_signal(signal));
}

void receive_signals()
{
  const sigset_t set = stop_signals();
  for(;;) {
    int signal = 0;
    if(sigwait(&set, &signal) != 0) continue;
    std::lock_guard<std::mutex> lock(scope_mutex);
    if(!cleanup_pending) exit_at_once(signal);
    int none = 0;
    signal_received.compare_exchange_strong(none, signal);  // the first signal is the one reported
  }
}

// A thread started before main() (a linked library's own pool: OpenBLAS starts one when it is loaded) has the
// stop signals unblocked, and the kernel may give it one sent to the process: its handler hands the signal on to
// the receiving thread, which has it blocked and takes it in sigwait().
pthread_t receiver;

void hand_on(int signal) { pthread_kill(receiver, signal); }

} // namespace

Interrupted::Interrupted(int signal)
  : std::runtime_error(std::string("interrupted by ") + signal_name(signal) + "; no file was written"),
    signal_number(signal)
{}

void start_signal_thread()
{
  std::signal(SIGPIPE, SIG_IGN);
  const sigset_t set = stop_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread thread(receive_signals);
  receiver = thread.native_handle();
  thread.detach();
  struct sigaction action;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = hand_on;
  sigfillset(&action.sa_mask);
  for(const int signal : stop_signal_numbers) sigaction(signal, &action, nullptr);
}

int received_signal() { return signal_received.load(); }

void throw_if_interrupted()
{
  if(const int signal = received_signal()) throw Interrupted(signal);
}

void signal_self_if_asked()
{
  const char* value = std::getenv("ISOMETRIC_MORPH_SIGNAL_SELF");
  if(!value) return;
  const int signal = std::atoi(value);
  if(signal != SIGINT && signal != SIGTERM && signal != SIGHUP) return;
  ::kill(::getpid(), signal);
  // Until the signal thread has taken it (at most a few seconds on a loaded machine).
  for(int waited = 0; received_signal() == 0 && waited < 5000; ++waited) ::usleep(1000);
}

Cleanup_scope::Cleanup_scope()
{
  std::lock_guard<std::mutex> lock(scope_mutex);
  cleanup_pending = true;
}

Cleanup_scope::~Cleanup_scope()
{
  std::lock_guard<std::mutex> lock(scope_mutex);
  cleanup_pending = false;
  files_complete = std::uncaught_exceptions() == 0;
  // Received too late to stop the run (while its files were moved into place): reported now.
  if(const int signal = received_signal())
    if(files_complete) exit_at_once(signal);
}

} // namespace isometric_morph_tool
