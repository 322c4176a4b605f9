// Shared by the tests of the command-line tool: a scratch folder, removed at the end, and ways of running the
// tool (ISOMETRIC_MORPH_TOOL, set by CMake) in it as a user does, through the shell or as a child process.
#ifndef CGAL_ISOMETRIC_MORPHING_TEST_TOOL_WORKSPACE_H
#define CGAL_ISOMETRIC_MORPHING_TEST_TOOL_WORKSPACE_H

#include "test_support.h"
#include "tool_process.h"

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace test {

namespace fs = std::filesystem;

struct Tool_workspace
{
  fs::path dir;

  // A fresh folder named after `name` and this process in the temporary folder.
  explicit Tool_workspace(const std::string& name)
    : dir(fs::temp_directory_path() / ("isometric_morph_" + name + "_" + std::to_string(::getpid())))
  {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Tool_workspace()
  {
    std::error_code ignored;
    fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add, ignored);
    fs::remove_all(dir, ignored);
  }
  Tool_workspace(const Tool_workspace&) = delete;
  Tool_workspace& operator=(const Tool_workspace&) = delete;

  std::string file(const std::string& name) const { return (dir / name).string(); }

  // Writes `bytes` to the file `name` of the workspace; returns its path.
  std::string write(const std::string& name, const std::string& bytes) const
  {
    std::ofstream(file(name), std::ios::binary) << bytes;
    return file(name);
  }

  static std::string read(const std::string& path)
  {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  // Writes `pair` as name_source.off and name_target.off, with 17 significant digits: the tool reads back
  // exactly the doubles of `pair`.
  void write_pair(const IM::Pose_pair& pair, const std::string& name) const
  {
    Surface_mesh mesh;
    IM::make_mesh(pair.source, pair.triangles, mesh);
    BOOST_REQUIRE(CGAL::IO::write_polygon_mesh(file(name + "_source.off"), mesh, CGAL::parameters::stream_precision(17)));
    IM::make_mesh(pair.target, pair.triangles, mesh);
    BOOST_REQUIRE(CGAL::IO::write_polygon_mesh(file(name + "_target.off"), mesh, CGAL::parameters::stream_precision(17)));
  }
  // The two files of write_pair(..., name), as the first arguments of the tool.
  std::string pair(const std::string& name) const { return file(name + "_source.off") + " " + file(name + "_target.off"); }

  // Runs `command` in the shell with stdout and stderr to stdout.txt and stderr.txt of the workspace; returns its
  // exit code (-1 if it did not exit), with stderr in `errors`.
  int shell(const std::string& command, std::string* errors = nullptr) const
  {
    const int status = std::system((command + " > " + file("stdout.txt") + " 2> " + file("stderr.txt")).c_str());
    if(errors) *errors = read(file("stderr.txt"));
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  // Runs the tool with `arguments` (shell syntax).
  int run(const std::string& arguments, std::string* errors = nullptr) const
  {
    return shell(std::string(ISOMETRIC_MORPH_TOOL) + " " + arguments, errors);
  }
  int run(const std::string& arguments, std::string& errors) const { return run(arguments, &errors); }

  // Starts the tool with `arguments` (one word each) as a child process, stdout and stderr to `log`; returns its
  // process id, for wait().
  pid_t start(const std::vector<std::string>& arguments, const std::string& log) const
  {
    const pid_t pid = start_process(ISOMETRIC_MORPH_TOOL, arguments, log);
    BOOST_REQUIRE_MESSAGE(pid >= 0, "cannot start the tool");
    return pid;
  }
  // Waits for a child of start(); returns its exit code, or -signal if a signal ended it.
  static int wait(pid_t pid) { return wait_process(pid).status; }

  // Runs the tool with `arguments` (one word each), output to `log`; returns its exit code and its peak resident
  // memory in kB.
  std::pair<int, long> run_measured(const std::vector<std::string>& arguments, const std::string& log) const
  {
    const Process_end end = wait_process(start(arguments, log));
    return {end.status, end.peak_kb};
  }

  // Every file and folder below `folder` (relative names), sorted.
  static std::vector<std::string> listing(const std::string& folder)
  {
    std::vector<std::string> names;
    std::error_code ignored;
    for(const auto& entry : fs::recursive_directory_iterator(folder, ignored))
      names.push_back(fs::relative(entry.path(), folder).string());
    std::sort(names.begin(), names.end());
    return names;
  }

  // Files whose name contains `part`, anywhere under the workspace.
  std::size_t count_files_containing(const std::string& part) const
  {
    std::size_t count = 0;
    for(const auto& entry : fs::recursive_directory_iterator(dir))
      if(entry.path().filename().string().find(part) != std::string::npos) ++count;
    return count;
  }
};

} // namespace test

#endif
