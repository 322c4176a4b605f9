// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one writer of every file of isometric-morph, following the run's output plan (output_plan.h). The files are then written into private staging
// folders (one per destination folder, unique per process) and moved into place together at the end; a run that
// fails or is interrupted removes its staging folders and leaves every file as it was.

#ifndef ISOMETRIC_MORPHING_SRC_OUTPUT_TRANSACTION_H
#define ISOMETRIC_MORPHING_SRC_OUTPUT_TRANSACTION_H

#include "output_plan.h"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace isometric_morph_tool {

namespace fs = std::filesystem;

// A run's files under construction. Thread-safe: frames are written by several threads at once.
class Output_transaction
{
public:
  // Creates the output folder if missing and one staging folder in each destination folder of `plan`.
  explicit Output_transaction(const Output_plan& plan);
  // Without commit(): removes the staging folders and the folders the run created.
  ~Output_transaction();
  Output_transaction(const Output_transaction&) = delete;
  Output_transaction& operator=(const Output_transaction&) = delete;

  // Writes the file `final_path` of the plan through `write` into its staging folder. Throws std::runtime_error
  // with the reason (the system's error text) if it cannot be written.
  void write(const fs::path& final_path, bool binary, const std::function<bool(std::ostream&)>& write);

  // For writers that make their files themselves: the staged name of `final_path`,
  // which the writer creates; then `check_written(final_path, ok)` records whether it succeeded.
  fs::path staged(const fs::path& final_path) const;
  void check_written(const fs::path& final_path, bool ok);

  // Moves every staged file into place (with the destination folders locked against a concurrent run), removes
  // an earlier run's files with --overwrite, and removes the staging folders. On failure, everything moved is
  // moved back and std::runtime_error is thrown.
  void commit();

private:
  void roll_back() noexcept;
  const fs::path& staging_folder_of(const fs::path& final_path) const;
  void fail_if_injected(const fs::path& final_path, const std::string& what);

  Output_plan m_plan;
  std::map<fs::path, fs::path> m_staging;  // destination folder -> its staging folder
  std::vector<fs::path> m_created_folders;  // made by this run, deepest last
  std::map<fs::path, std::string> m_what;   // final path -> what it is
  std::mutex m_mutex;
  std::size_t m_files_written = 0;
  std::size_t m_fail_at = 0;  // the test hook ISOMETRIC_MORPH_FAIL_WRITE: this file fails as on a full disk
  bool m_committed = false;
  std::vector<int> m_staging_locks;  // a descriptor of each staging folder, locked while the run lives
};

} // namespace isometric_morph_tool

#endif
