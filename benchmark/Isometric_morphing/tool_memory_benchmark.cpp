// The tool's peak memory, measured side by side in one run: how it grows with the number of threads, and what
// a glTF asset adds to a run that writes nothing.
//
// Each run is the isometric-morph tool in a child process; its peak is the child's maximum resident set (wait4).
// - Threads: 64 frames with -f none at -j 1, 2, 16 and 64; "kB/thread" is (peak at -j J - peak at -j 1) / (J - 1),
//   and "B/face/thread" that per face.
// - glTF: 200 frames as one glb at -j 2, against the same run with -f none; "added / asset" is the difference
//   over the asset's size (the frames are held once, then the buffer is streamed from them).
// On generated pairs (a folded plate of 1,600 faces, rolled plates of 20k and 125k faces) and, where DATA_DIR
// holds them, the ogre's pair of ../shared/METRICS.md.
//
// usage: tool_memory_benchmark [DATA_DIR] [--methods refined,gauss-newton]

#include <CGAL/Isometric_morphing/generators.h>

#include "../../src/pose_pair_io.h"
#include "../../test/Isometric_morphing/tool_process.h"

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace IM = CGAL::Isometric_morphing;
namespace fs = std::filesystem;
using isometric_morph_io::Mesh;

namespace {

// The tool's peak resident memory in kB on `arguments`, or -1 if it failed.
long peak_kb(const std::vector<std::string>& arguments)
{
  const pid_t pid = test::start_process(ISOMETRIC_MORPH_TOOL, arguments, "/dev/null");
  if(pid < 0) return -1;
  const test::Process_end end = test::wait_process(pid);
  return end.status == 0 ? end.peak_kb : -1;
}

struct Pair_files
{
  std::string name, source, target;
  std::size_t faces;
};

Pair_files write_pair(const IM::Pose_pair& pair, const std::string& name, const fs::path& folder)
{
  Pair_files files{name, (folder / (name + "_source.off")).string(), (folder / (name + "_target.off")).string(),
                   pair.triangles.size()};
  Mesh mesh;
  IM::make_mesh(pair.source, pair.triangles, mesh);
  CGAL::IO::write_polygon_mesh(files.source, mesh, CGAL::parameters::stream_precision(17));
  mesh.clear();
  IM::make_mesh(pair.target, pair.triangles, mesh);
  CGAL::IO::write_polygon_mesh(files.target, mesh, CGAL::parameters::stream_precision(17));
  return files;
}

void measure(const Pair_files& pair, const std::string& method, const fs::path& scratch)
{
  const std::vector<std::string> common = {pair.source, pair.target, "-q", "-m", method, "--overwrite"};
  auto with = [&](std::initializer_list<std::string> more) {
    std::vector<std::string> words = common;
    words.insert(words.end(), more);
    return words;
  };
  std::printf("%-14s %-13s %8zu", pair.name.c_str(), method.c_str(), pair.faces);
  const long one = peak_kb(with({"-f", "none", "-n", "64", "-j", "1"}));
  std::printf(" %9ld", one);
  for(const int threads : {2, 16, 64}) {
    const long peak = peak_kb(with({"-f", "none", "-n", "64", "-j", std::to_string(threads)}));
    const double per_thread = double(peak - one) / (threads - 1);
    std::printf(" | %9ld %7.0f %6.0f", peak, per_thread, per_thread * 1024 / double(pair.faces));
  }
  const fs::path out = scratch / "glb";
  const long none = peak_kb(with({"-f", "none", "-n", "200", "-j", "2"}));
  const long glb = peak_kb(with({"-f", "glb", "-n", "200", "-j", "2", "-o", out.string()}));
  std::error_code ignored;
  const double asset_kb = double(fs::file_size(out / "morph.glb", ignored)) / 1024;
  std::printf(" | %9ld %9ld %9.0f %5.2f\n", none, glb, asset_kb, double(glb - none) / asset_kb);
  std::fflush(stdout);
  fs::remove_all(out, ignored);
}

} // namespace

int main(int argc, char** argv)
{
  std::string data = "../shared/data";
  std::vector<std::string> methods = {"refined", "gauss-newton"};
  for(int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if(argument == "--methods" && i + 1 < argc) {
      methods.clear();
      std::stringstream list(argv[++i]);
      for(std::string m; std::getline(list, m, ',');) methods.push_back(m);
    } else {
      data = argument;
    }
  }
  const fs::path scratch = fs::temp_directory_path() / ("tool_memory_benchmark_" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  std::vector<Pair_files> pairs = {
    write_pair(IM::folded_plate(40, 20, {10, 25}, {0.6, -0.8}, {1.0, 1.0}), "plate1.6k", scratch),
    write_pair(IM::rolled_plate(100, 100, 0.5, 2.0, 0.05), "plate20k", scratch),
    write_pair(IM::rolled_plate(250, 250, 0.5, 2.0, 0.05), "plate125k", scratch)};
  const fs::path ogre = fs::path(data) / "ogre-blendshapes";
  if(fs::exists(ogre / "bs_rest.obj"))
    pairs.push_back({"ogre", (ogre / "bs_rest.obj").string(), (ogre / "bs_smile.obj").string(),
                     num_faces(isometric_morph_io::read_mesh((ogre / "bs_rest.obj").string()))});
  else
    std::printf("SKIPPED: the ogre pair (no %s)\n", (ogre / "bs_rest.obj").c_str());
  std::printf("peaks in kB; per thread: (peak at -j J - peak at -j 1) / (J - 1)\n");
  std::printf("%-14s %-13s %8s %9s | %9s %7s %6s | %9s %7s %6s | %9s %7s %6s | %9s %9s %9s %5s\n", "pair", "method",
              "faces", "-j 1", "-j 2", "kB/thr", "B/f/t", "-j 16", "kB/thr", "B/f/t", "-j 64", "kB/thr", "B/f/t",
              "200 none", "200 glb", "asset kB", "add/a");
  for(const Pair_files& pair : pairs)
    for(const std::string& method : methods) measure(pair, method, scratch);
  std::error_code ignored;
  fs::remove_all(scratch, ignored);
  return 0;
}
