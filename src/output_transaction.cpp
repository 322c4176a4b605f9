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
namespace {

// A file's identity: device and inode, or nothing when the path does not exist.
std::pair<bool, std::pair<dev_t, ino_t> > identity(const fs::path& path)
{
  struct stat info;
  if(::stat(path.c_str(), &info) != 0) return {false, {}};
  return {true, {info.st_dev, info.st_ino}};
}

// The path made absolute, with `.`, `..` and symbolic links of its existing part resolved.
fs::path normalized(const fs::path& path)
{
  std::error_code error;
  fs::path result = fs::weakly_canonical(fs::absolute(path, error), error);
  return error ? fs::absolute(path).lexically_normal() : result;
}

fs::path folder_of(const fs::path& file) { return file.parent_path().empty() ? fs::path(".") : file.parent_path(); }

std::string in_quotes(const fs::path& path) { return "'" + path.string() + "'"; }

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

std::string frame_name(std::size_t k, std::size_t count, const std::string& extension)
{
  int width = 4;
  for(std::size_t last = count > 0 ? count - 1 : 0, limit = 10000; last >= limit && width < 20; limit *= 10) ++width;
  char name[64];
  std::snprintf(name, sizeof name, "frame_%0*zu.", width, k);
  return name + extension;
}

bool is_run_file_name(const std::string& name)
{
  if(name == "morph.gltf" || name == "morph.bin" || name == "morph.glb") return true;
  const std::size_t dot = name.rfind('.');
  if(name.compare(0, 6, "frame_") != 0 || dot == std::string::npos || dot < 6 + 4) return false;
  const std::string extension = name.substr(dot + 1);
  return std::all_of(name.begin() + 6, name.begin() + std::ptrdiff_t(dot), [](char c) { return c >= '0' && c <= '9'; }) &&
         (extension == "off" || extension == "obj" || extension == "ply");
}

std::vector<fs::path> earlier_run_files(const Output_plan& plan)
{
  std::vector<fs::path> earlier;
  std::error_code error;
  if(plan.output_folder.empty() || !fs::is_directory(plan.output_folder, error)) return earlier;
  std::set<fs::path> planned;
  for(const Planned_file& file : plan.files) planned.insert(normalized(file.path));
  for(const fs::directory_entry& entry : fs::directory_iterator(plan.output_folder, error))
    if(!entry.is_directory(error) && is_run_file_name(entry.path().filename().string()) &&
       !planned.count(normalized(entry.path())))
      earlier.push_back(entry.path());
  std::sort(earlier.begin(), earlier.end());
  return earlier;
}

void check_plan(const Output_plan& plan, const std::vector<std::string>& inputs)
{
  // The output folder: an existing folder, or one that can be made (no regular file on its way).
  if(!plan.output_folder.empty()) {
    for(fs::path folder = fs::absolute(plan.output_folder); !folder.empty(); folder = folder.parent_path()) {
      std::error_code error;
      const fs::file_status status = fs::status(folder, error);
      if(fs::exists(status)) {
        if(!fs::is_directory(status))
          throw std::runtime_error("cannot create the output folder " + in_quotes(plan.output_folder) + ": " +
                                   in_quotes(folder) + " is not a folder");
        break;
      }
      if(folder == folder.parent_path()) break;
    }
  }
  std::map<std::pair<dev_t, ino_t>, std::string> input_ids;
  std::map<fs::path, std::string> input_paths;
  for(const std::string& input : inputs) {
    const auto id = identity(input);
    if(id.first) input_ids[id.second] = input;
    input_paths[normalized(input)] = input;
  }
  // Which input `path` is (by identity or normalized path), or null.
  auto input_of = [&](const fs::path& path, const fs::path& normal) -> const std::string* {
    const auto id = identity(path);
    if(id.first && input_ids.count(id.second)) return &input_ids[id.second];
    return input_paths.count(normal) ? &input_paths[normal] : nullptr;
  };
  const fs::path output_folder = plan.output_folder.empty() ? fs::path() : normalized(plan.output_folder);
  std::map<std::pair<dev_t, ino_t>, const Planned_file*> seen_ids;
  std::map<fs::path, const Planned_file*> seen_paths;
  for(const Planned_file& file : plan.files) {
    const fs::path normal = normalized(file.path);
    if(const std::string* input = input_of(file.path, normal))
      throw std::runtime_error("the " + file.what + " " + in_quotes(file.path) + " would overwrite an input file (" +
                               in_quotes(*input) + ")");
    if(!output_folder.empty() && normal == output_folder)
      throw std::runtime_error("the " + file.what + " " + in_quotes(file.path) + " is the output folder " +
                               in_quotes(plan.output_folder));
    const auto id = identity(file.path);
    const Planned_file* other = seen_paths.count(normal) ? seen_paths[normal]
                                : id.first && seen_ids.count(id.second) ? seen_ids[id.second] : nullptr;
    if(other)
      throw std::runtime_error("the " + other->what + " " + in_quotes(other->path) + " and the " + file.what + " " +
                               in_quotes(file.path) + " are the same file: give them different names");
    seen_paths[normal] = &file;
    if(id.first) seen_ids[id.second] = &file;

    std::error_code error;
    const fs::file_status status = fs::status(file.path, error);
    if(fs::is_directory(status))
      throw std::runtime_error("cannot write the " + file.what + " " + in_quotes(file.path) + ": it is a folder");
    if(fs::exists(status) && !fs::is_regular_file(status))
      throw std::runtime_error("cannot write the " + file.what + " " + in_quotes(file.path) + ": it is not a regular file");
    const fs::path folder = folder_of(file.path);
    if(normalized(folder) != output_folder && !fs::is_directory(folder, error))
      throw std::runtime_error("cannot write the " + file.what + " " + in_quotes(file.path) + ": " + in_quotes(folder) +
                               " is not an existing folder");
  }
  const std::vector<fs::path> earlier = earlier_run_files(plan);
  if(!earlier.empty() && !plan.replace_earlier)
    throw std::runtime_error("the output folder " + in_quotes(plan.output_folder) + " holds " +
                             std::to_string(earlier.size()) + " file(s) of an earlier run that this run would not " +
                             "replace (" + in_quotes(earlier.front().filename()) +
                             (earlier.size() > 1 ? ", ..." : "") + "): give --overwrite to replace that set, " +
                             "or choose another folder");
  for(const fs::path& file : earlier)
    if(const std::string* input = input_of(file, normalized(file)))
      throw std::runtime_error("--overwrite would remove " + in_quotes(file) + ", an input file (" + in_quotes(*input) + ")");
}

Output_transaction::Output_transaction(const Output_plan& plan) : m_plan(plan), m_fail_at(injected_failure())
{
  if(!plan.output_folder.empty()) {
    std::vector<fs::path> missing;
    for(fs::path folder = fs::absolute(plan.output_folder); !fs::exists(folder); folder = folder.parent_path()) {
      missing.push_back(folder);
      if(folder == folder.parent_path()) break;
    }
    std::error_code error;
    fs::create_directories(plan.output_folder, error);
    m_created_folders.assign(missing.rbegin(), missing.rend());
    if(!fs::is_directory(plan.output_folder))
      throw std::runtime_error("cannot create the output folder " + in_quotes(plan.output_folder) +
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
