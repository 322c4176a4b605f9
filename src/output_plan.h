// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The plan of a run of isometric-morph: every file it will write, known before any work and checked against the
// inputs and against itself. Also the path helpers the plan and the transaction (output_transaction.h) share.

#ifndef ISOMETRIC_MORPHING_SRC_OUTPUT_PLAN_H
#define ISOMETRIC_MORPHING_SRC_OUTPUT_PLAN_H

#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <sys/types.h>

namespace isometric_morph_tool {

namespace fs = std::filesystem;

// One file the run will write.
struct Planned_file
{
  fs::path path;
  std::string what;  // "frame", "metrics file", ... for messages
};

// Every file a run writes, known before any work.
struct Output_plan
{
  std::vector<Planned_file> files;
  fs::path output_folder;      // the folder of the frames or the glTF asset; empty when none is written
  fs::path viewer_folder;      // the folder of the viewer page; empty when none is written
  bool replace_earlier = false;  // --overwrite: an earlier run's set of files in output_folder is removed

  // The folders the run creates when they are missing: the output folder and the viewer's, those given.
  std::vector<fs::path> created_folders() const;
  // "output folder" or "viewer folder", for messages.
  std::string role_of(const fs::path& folder) const;
};

// The name of frame `k` of `count`, with as many digits as the last frame's number needs, at least 4, so that
// the names sort in frame order.
std::string frame_name(std::size_t k, std::size_t count, const std::string& extension);

// Whether `name` is a file of the tool's set in an output folder (frame_NNNN.off|obj|ply, morph.gltf|bin|glb).
bool is_run_file_name(const std::string& name);

// Checks `plan` before any work, throws std::runtime_error with one clear message: an output that is an input
// (same file by device and inode, or the same normalized path, symbolic links followed), two outputs that are one
// file, an output that is a folder, a missing destination folder (other than the created folders), an earlier
// run's files left beside the new ones without --overwrite, or a viewer folder that holds an input or, without
// --overwrite, any file.
void check_plan(const Output_plan& plan, const std::vector<std::string>& inputs);

// The files of an earlier run in `plan.output_folder` that the run would not replace (empty if none).
std::vector<fs::path> earlier_run_files(const Output_plan& plan);

namespace path_helpers {

// A file's identity: device and inode, or nothing when the path does not exist.
std::pair<bool, std::pair<dev_t, ino_t> > identity(const fs::path& path);
// The path made absolute, with `.`, `..` and symbolic links of its existing part resolved.
fs::path normalized(const fs::path& path);
// The folder of a file ("." for a bare name).
fs::path folder_of(const fs::path& file);
// The path in single quotes, for messages.
std::string in_quotes(const fs::path& path);

} // namespace path_helpers

} // namespace isometric_morph_tool

#endif
