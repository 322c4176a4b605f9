// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "output_transaction.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>
#include <set>
#include <stdexcept>
#include <utility>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace isometric_morph_tool {

using namespace path_helpers;

namespace {

// A descriptor of the folder `folder` (for flock and fsync), -1 if it cannot be opened.
int open_folder(const fs::path& folder) { return ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); }

// fsync of `fd`, retried when interrupted; returns the error, 0 if none.
int sync_descriptor(int fd)
{
  while(::fsync(fd) != 0)
    if(errno != EINTR) return errno;
  return 0;
}

// Makes the file at `path` durable: its data reach the disk before the call returns (fsync), so that a crash of
// the machine after the run cannot leave a frame renamed into place without its contents. Returns the error, 0
// if none.
int flush_to_disk(const fs::path& path)
{
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if(fd < 0) return errno;
  const int error = sync_descriptor(fd);
  ::close(fd);
  return error;
}

// The environment variable of the test hook that makes one write fail as on a full disk.
std::size_t injected_failure()
{
  const char* value = std::getenv("ISOMETRIC_MORPH_FAIL_WRITE");
  return value ? std::size_t(std::strtoull(value, nullptr, 10)) : 0;
}

// A name no other process uses: the process id and 64 random bits.
std::string staging_name()
{
  std::random_device device;
  char name[80];
  std::snprintf(name, sizeof name, ".isometric-morph-staging-%ld-%08x%08x", long(::getpid()), unsigned(device()),
                unsigned(device()));
  return name;
}

// Removes the staging folders in `folder` left by runs that ended without cleaning up (killed with SIGKILL, or
// a power cut), saying so in one line each: those whose process is gone (the process id in the name) and whose
// lock is free (a run holds its folder's lock while it lives). A live run's folder is never touched, also one
// of another PID namespace, whose lock is held.
void remove_stale_staging(const fs::path& folder)
{
  static const std::string prefix = ".isometric-morph-staging-";
  std::error_code error;
  for(const fs::directory_entry& entry : fs::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if(name.compare(0, prefix.size(), prefix) != 0 || !entry.is_directory(error)) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if(pid <= 0 || ::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to tell
    const int fd = open_folder(entry.path());
    if(fd < 0) continue;
    if(::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      std::error_code ignored;
      fs::remove_all(entry.path(), ignored);
      std::cerr << "isometric-morph: removed " << in_quotes(entry.path()) << ", the staging folder of a run that did "
                << "not finish (process " << pid << ")" << std::endl;
    }
    ::close(fd);  // releases the lock
  }
}

} // namespace

Output_transaction::Output_transaction(const Output_plan& plan) : m_plan(plan), m_fail_at(injected_failure())
{
  for(const fs::path& created : plan.created_folders()) {
    std::vector<fs::path> missing;
    for(fs::path folder = fs::absolute(created); !fs::exists(folder); folder = folder.parent_path()) {
      missing.push_back(folder);
      if(folder == folder.parent_path()) break;
    }
    std::error_code error;
    fs::create_directories(created, error);
    m_created_folders.insert(m_created_folders.end(), missing.rbegin(), missing.rend());
    if(!fs::is_directory(created))
      throw std::runtime_error("cannot create the " + plan.role_of(created) + " " + in_quotes(created) +
                               (error ? ": " + error.message() : std::string()));
  }
  for(const Planned_file& file : plan.files) {
    const fs::path folder = folder_of(file.path);
    m_what[file.path] = file.what;
    if(m_staging.count(folder)) continue;
    remove_stale_staging(folder);
    const fs::path staging = folder / staging_name();
    std::error_code error;
    if(!fs::create_directory(staging, error))
      throw std::runtime_error("cannot write the " + file.what + " " + in_quotes(file.path) + ": cannot create " +
                               in_quotes(staging) + ": " + (error ? error.message() : "it exists"));
    m_staging[folder] = staging;
    // held until the run ends: the folder is live (see remove_stale_staging())
    const int lock = open_folder(staging);
    if(lock >= 0) {
      m_staging_locks.push_back(lock);
      ::flock(lock, LOCK_EX | LOCK_NB);
    }
  }
}

Output_transaction::~Output_transaction()
{
  if(!m_committed) roll_back();
  for(int lock : m_staging_locks) ::close(lock);
}

void Output_transaction::roll_back() noexcept
{
  std::error_code ignored;
  for(const auto& folder : m_staging) fs::remove_all(folder.second, ignored);
  for(auto folder = m_created_folders.rbegin(); folder != m_created_folders.rend(); ++folder)
    fs::remove(*folder, ignored);  // only if empty: another process may have put files there meanwhile
}

const fs::path& Output_transaction::staging_folder_of(const fs::path& final_path) const
{
  const auto found = m_staging.find(folder_of(final_path));
  if(found == m_staging.end()) throw std::logic_error("'" + final_path.string() + "' is not in the output plan");
  return found->second;
}

fs::path Output_transaction::staged(const fs::path& final_path) const
{
  return staging_folder_of(final_path) / final_path.filename();
}

void Output_transaction::fail_if_injected(const fs::path& final_path, const std::string& what)
{
  std::lock_guard<std::mutex> lock(m_mutex);
  if(++m_files_written == m_fail_at)
    throw std::runtime_error("cannot write the " + what + " " + in_quotes(final_path) + ": " + std::strerror(ENOSPC) +
                             " (injected by ISOMETRIC_MORPH_FAIL_WRITE)");
}

void Output_transaction::write(const fs::path& final_path, bool binary, const std::function<bool(std::ostream&)>& write)
{
  const fs::path path = staged(final_path);
  const std::string& what = m_what.at(final_path);
  errno = 0;
  std::ofstream out(path, binary ? std::ios::out | std::ios::binary : std::ios::out);
  bool written = out && write(out) && out.flush();
  out.close();
  written = written && !out.fail();
  int reason = errno;
  if(written && (reason = flush_to_disk(path)) != 0) written = false;
  if(!written) {
    std::error_code ignored;
    fs::remove(path, ignored);
    throw std::runtime_error("cannot write the " + what + " " + in_quotes(final_path) + ": " +
                             (reason ? std::strerror(reason) : "the writer failed"));
  }
  fail_if_injected(final_path, what);
}

void Output_transaction::check_written(const fs::path& final_path, bool ok)
{
  const std::string& what = m_what.at(final_path);
  if(!ok)
    throw std::runtime_error("cannot write the " + what + " " + in_quotes(final_path));
  if(const int reason = flush_to_disk(staged(final_path)))
    throw std::runtime_error("cannot write the " + what + " " + in_quotes(final_path) + ": " + std::strerror(reason));
  fail_if_injected(final_path, what);
}

void Output_transaction::commit()
{
  // A concurrent run committing into the same folders waits: the set of files in a folder comes from one run.
  std::vector<int> locks;
  struct Unlock
  {
    std::vector<int>& fds;
    ~Unlock()
    {
      for(int fd : fds) ::close(fd);  // closing releases the lock
    }
  } unlock{locks};
  std::set<fs::path> folders;
  for(const auto& folder : m_staging) folders.insert(normalized(folder.first));
  for(const fs::path& folder : folders) {  // in one order in every process: no deadlock
    const int fd = open_folder(folder);
    if(fd >= 0) {
      locks.push_back(fd);
      while(::flock(fd, LOCK_EX) != 0 && errno == EINTR) {}
    }
  }
  const std::vector<fs::path> earlier = earlier_run_files(m_plan);
  if(!earlier.empty() && !m_plan.replace_earlier)
    throw std::runtime_error("another run wrote " + std::to_string(earlier.size()) + " file(s) into the output " +
                             "folder " + in_quotes(m_plan.output_folder) + " meanwhile (" +
                             in_quotes(earlier.front().filename()) + "): give --overwrite to replace that set");

  std::vector<std::pair<fs::path, fs::path> > moved;  // from, to: undone in reverse order on failure
  std::size_t backups = 0;
  auto move = [&](const fs::path& from, const fs::path& to, const fs::path& final_path) {
    std::error_code error;
    fs::rename(from, to, error);
    if(error) {
      for(auto m = moved.rbegin(); m != moved.rend(); ++m) fs::rename(m->second, m->first, error);
      throw std::runtime_error("cannot move the " + m_what[final_path] + " " + in_quotes(final_path) +
                               " into place: " + error.message());
    }
    moved.emplace_back(from, to);
  };
  // The file at `path` of before the run goes to the staging folder, removed with it once all is in place.
  auto set_aside = [&](const fs::path& path) {
    std::error_code error;
    if(fs::exists(fs::symlink_status(path, error)))
      move(path, staging_folder_of(path) / (".replaced-" + std::to_string(backups++)), path);
  };
  for(const fs::path& path : earlier) {
    m_what[path] = "file of an earlier run";
    set_aside(path);
  }
  for(const Planned_file& file : m_plan.files) {
    set_aside(file.path);
    move(staged(file.path), file.path, file.path);
  }
  m_committed = true;
  // The renames themselves are durable once each destination folder is flushed, through its lock's descriptor
  // (the files were before they were moved). The files are in place already: a folder that cannot be flushed is
  // not a reason to undo the run.
  for(int fd : locks) sync_descriptor(fd);
  std::error_code ignored;
  for(const auto& folder : m_staging) fs::remove_all(folder.second, ignored);
}

} // namespace isometric_morph_tool
