// The tool on keyframes (issue 14), run as a user runs it on files written here: three or more poses as keys,
// --key-times, the frames at the key times, the metrics against the path, the glTF timing, n-gon keys, the
// refusals; and two poses, now read and morphed by the keyframe code, giving today's files byte for byte.
//
// The byte-for-byte table was recorded with the tool before keyframes (commit d96939d). When a change of the
// two-pose files is intended, print the new table with
//   ISOMETRIC_MORPHING_PRINT_CHECKSUMS=1 build/bin/test_tool_keyframes --run_test=two_poses_give_the_files_of_before
// and say in the commit why the files changed.
#define BOOST_TEST_MODULE tool_keyframes
#include <boost/test/unit_test.hpp>

#include "polygon_mesh_pairs.h"
#include "tool_workspace.h"

#include <CGAL/IO/polygon_soup_io.h>

#include <nlohmann/json.hpp>

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace test;

namespace {

typedef std::vector<std::array<std::size_t, 3> > Triangles;

// Poses of one triangle mesh, the keys of a morph.
struct Keys
{
  std::vector<Points> poses;
  Triangles triangles;
};

// Three isometric poses of a plate of 4 x 2 unit squares folded along x = 2: interior vertices, so the refined
// method.
Keys folded_plate_keys()
{
  const IM::Pose_pair a = IM::folded_plate(4, 2, {2}, {0.3}, {1.4}), b = IM::folded_plate(4, 2, {2}, {-0.8}, {0});
  return {{a.source, a.target, b.source}, a.triangles};
}

// Three isometric poses of a strip of 6 x 1 squares folded along x = 2 and x = 4: a triangulated polygon, so the
// polygon method.
Keys folded_strip_keys()
{
  const IM::Pose_pair a = IM::folded_plate(6, 1, {2, 4}, {0.2, -0.5}, {1.1, 0.7}),
                      b = IM::folded_plate(6, 1, {2, 4}, {-0.6, 1.5}, {0, 0});
  return {{a.source, a.target, b.source}, a.triangles};
}

Surface_mesh mesh_of(const Points& points, const Triangles& triangles)
{
  Surface_mesh mesh;
  IM::make_mesh(points, triangles, mesh);
  return mesh;
}

// Writes every pose of `keys` as name_k.off with 17 significant digits (read back exactly); returns the files,
// as the first arguments of the tool.
std::string write_keys(const Tool_workspace& w, const std::string& name, const Keys& keys)
{
  std::string files;
  for(std::size_t k = 0; k < keys.poses.size(); ++k) {
    const std::string file = w.file(name + "_" + std::to_string(k) + ".off");
    Surface_mesh mesh = mesh_of(keys.poses[k], keys.triangles);
    BOOST_REQUIRE(CGAL::IO::write_polygon_mesh(file, mesh, CGAL::parameters::stream_precision(17)));
    files += file + " ";
  }
  return files;
}

// The points of a frame file, read with CGAL's reader (not the tool's).
Points read_points(const std::string& file)
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > faces;
  BOOST_REQUIRE_MESSAGE(CGAL::IO::read_polygon_soup(file, points, faces), "cannot read " << file);
  Points result;
  for(const Point& p : points) result.push_back({p.x(), p.y(), p.z()});
  return result;
}

double max_difference(const Points& a, const Points& b)
{
  BOOST_REQUIRE_EQUAL(a.size(), b.size());
  double worst = 0;
  for(std::size_t i = 0; i < a.size(); ++i)
    for(std::size_t c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a[i][c] - b[i][c]));
  return worst;
}

double diagonal(const Points& points)
{
  const Surface_mesh mesh = mesh_of(points, {{0, 1, 2}});
  return bounding_box_diagonal(mesh, mesh.points());
}

std::string frame_file(const Tool_workspace& w, const std::string& folder, std::size_t k, const std::string& format = "off")
{
  return w.file(folder + "/frame_000" + std::to_string(k) + "." + format);
}

nlohmann::json read_json(const std::string& file) { return nlohmann::json::parse(Tool_workspace::read(file)); }

} // namespace

// Two poses: the files of every format, byte for byte those of the tool before keyframes.
BOOST_AUTO_TEST_CASE(two_poses_give_the_files_of_before)
{
  const Tool_workspace w("keyframes_before");
  w.write_pair(IM::folded_plate(4, 2, {2}, {0.3}, {1.4}), "plate");  // refined
  w.write_pair(IM::random_bent_polygon(20, 5), "polygon");          // polygon
  w.write_pair(stretched_plate(), "stretched");                     // not isometric
  struct Run
  {
    const char* pair;
    const char* options;
    std::uint64_t checksum;
  };
  const std::vector<Run> runs = {
#include "tool_keyframes_checksums.inc"
  };
  const bool print = std::getenv("ISOMETRIC_MORPHING_PRINT_CHECKSUMS") != nullptr;
  std::size_t index = 0;
  for(const Run& run : runs) {
    const std::string folder = w.file("run" + std::to_string(index++));
    std::string errors;
    BOOST_TEST_INFO(run.pair << " " << run.options);
    BOOST_REQUIRE_EQUAL(w.run(w.pair(run.pair) + " -q -j 2 " + run.options + " -o " + folder, errors), 0);
    Frame_checksum checksum;
    for(const std::string& name : Tool_workspace::listing(folder)) {
      checksum.add(name);
      checksum.add(Tool_workspace::read(folder + "/" + name));
    }
    if(print)
      std::printf("{\"%s\", \"%s\", 0x%016" PRIx64 "ull},\n", run.pair, run.options, checksum.value);
    else
      BOOST_CHECK_MESSAGE(checksum.value == run.checksum, run.pair << " " << run.options << ": the files changed");
  }
}
