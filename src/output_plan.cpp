// Copyright (c) 2026 The Isometric_morphing authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "output_plan.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>
#include <system_error>

#include <sys/stat.h>

namespace isometric_morph_tool {

namespace path_helpers {

std::pair<bool, std::pair<dev_t, ino_t> > identity(const fs::path& path)
{
  struct stat info;
  if(::stat(path.c_str(), &info) != 0) return {false, {}};
  return {true, {info.st_dev, info.st_ino}};
}

fs::path normalized(const fs::path& path)
{
  std::error_code error;
  fs::path result = fs::weakly_canonical(fs::absolute(path, error), error);
  return error ? fs::absolute(path).lexically_normal() : result;
}

fs::path folder_of(const fs::path& file) { return file.parent_path().empty() ? fs::path(".") : file.parent_path(); }

std::string in_quotes(const fs::path& path) { return "'" + path.string() + "'"; }

} // namespace path_helpers

using namespace path_helpers;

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

std::vector<fs::path> Output_plan::created_folders() const
{
  std::vector<fs::path> folders;
  for(const fs::path& folder : {output_folder, viewer_folder})
    if(!folder.empty()) folders.push_back(folder);
  return folders;
}

std::string Output_plan::role_of(const fs::path& folder) const
{
  return folder == viewer_folder ? "viewer folder" : "output folder";
}

namespace {

// A viewer folder may hold only an earlier viewer (with --overwrite), never an input.
void check_viewer_folder(const Output_plan& plan, const std::vector<std::string>& inputs)
{
  if(plan.viewer_folder.empty()) return;
  const fs::path folder = normalized(plan.viewer_folder);
  if(!plan.output_folder.empty() && normalized(plan.output_folder) == folder)
    throw std::runtime_error("the viewer folder " + in_quotes(plan.viewer_folder) + " is the output folder: give "
                             "the viewer a folder of its own");
  std::error_code error;
  if(!fs::is_directory(plan.viewer_folder, error)) return;
  for(const std::string& input : inputs)
    if(normalized(input).parent_path() == folder)
      throw std::runtime_error("the viewer folder " + in_quotes(plan.viewer_folder) + " holds the input " +
                               in_quotes(input) + ": choose another folder");
  if(!plan.replace_earlier && !fs::is_empty(plan.viewer_folder, error))
    throw std::runtime_error("the viewer folder " + in_quotes(plan.viewer_folder) + " is not empty: give "
                             "--overwrite to replace its viewer files, or choose another folder");
}

} // namespace

void check_plan(const Output_plan& plan, const std::vector<std::string>& inputs)
{
  // The created folders: existing folders, or ones that can be made (no regular file on their way).
  for(const fs::path& created : plan.created_folders()) {
    for(fs::path folder = fs::absolute(created); !folder.empty(); folder = folder.parent_path()) {
      std::error_code error;
      const fs::file_status status = fs::status(folder, error);
      if(fs::exists(status)) {
        if(!fs::is_directory(status))
          throw std::runtime_error("cannot create the " + plan.role_of(created) + " " + in_quotes(created) +
                                   ": " + in_quotes(folder) + " is not a folder");
        break;
      }
      if(folder == folder.parent_path()) break;
    }
  }
  check_viewer_folder(plan, inputs);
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
  std::map<fs::path, fs::path> created;  // normalized: as given
  for(const fs::path& folder : plan.created_folders()) created[normalized(folder)] = folder;
  std::map<std::pair<dev_t, ino_t>, const Planned_file*> seen_ids;
  std::map<fs::path, const Planned_file*> seen_paths;
  for(const Planned_file& file : plan.files) {
    const fs::path normal = normalized(file.path);
    if(const std::string* input = input_of(file.path, normal))
      throw std::runtime_error("the " + file.what + " " + in_quotes(file.path) + " would overwrite an input file (" +
                               in_quotes(*input) + ")");
    if(created.count(normal))
      throw std::runtime_error("the " + file.what + " " + in_quotes(file.path) + " is the " +
                               plan.role_of(created[normal]) + " " + in_quotes(created[normal]));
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
    if(!created.count(normalized(folder)) && !fs::is_directory(folder, error))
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

} // namespace isometric_morph_tool
