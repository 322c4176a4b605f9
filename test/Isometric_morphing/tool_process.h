// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tool as a child process, for the tests (tool_workspace.h) and the benchmarks that run it: started with
// posix_spawn, its standard output and error into one file, and waited for with its exit and its peak memory.

#ifndef ISOMETRIC_MORPHING_TEST_TOOL_PROCESS_H
#define ISOMETRIC_MORPHING_TEST_TOOL_PROCESS_H

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <string>
#include <vector>

extern char** environ;

namespace test {

// Starts `program` with `arguments` (one word each), stdout and stderr to the file `log`; returns its process id,
// -1 if it could not start.
inline pid_t start_process(const std::string& program, const std::vector<std::string>& arguments, const std::string& log)
{
  std::vector<std::string> words{program};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for(std::string& word : words) argv.push_back(&word[0]);
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return error == 0 ? pid : -1;
}

// How a child ended: its exit code, or -signal if a signal ended it, and its peak resident memory in kB (the
// kernel's account of that child alone, from wait4).
struct Process_end
{
  int status;
  long peak_kb;
};

inline Process_end wait_process(pid_t pid)
{
  int status = 0;
  struct rusage usage {};
  while(::wait4(pid, &status, 0, &usage) < 0) {}
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status), usage.ru_maxrss};
}

} // namespace test

#endif
