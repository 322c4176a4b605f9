// The tool on quads and n-gons: frames with the input's faces, the morph of the triangulation, the
// metrics of the triangulation, glTF with the triangles, and the refused faces named as the file numbers them.
#define BOOST_TEST_MODULE tool_polygon_faces
#include <boost/test/unit_test.hpp>

#include "polygon_mesh_pairs.h"
#include "tool_workspace.h"

#include <CGAL/IO/polygon_soup_io.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

using namespace test;

namespace {

struct Named_pair
{
  std::string name;
  Polygon_pose_pair pair;
};

std::vector<Named_pair> pairs()
{
  return {{"strip", bent_quad_strip(6)}, {"box", closed_quad_box(2)}, {"disk", mixed_polygon_disk()}};
}

std::size_t polygon_count(const Polygons& faces)
{
  std::size_t n = 0;
  for(const auto& face : faces) n += face.size() > 3;
  return n;
}

// A frame file read back with CGAL's reader (not the tool's).
struct Frame
{
  std::vector<Point> points;
  Polygons faces;
};

Frame read_frame(const std::string& path)
{
  Frame frame;
  BOOST_REQUIRE_MESSAGE(CGAL::IO::read_polygon_soup(path, frame.points, frame.faces), "cannot read " << path);
  return frame;
}

std::string frame_path(const Tool_workspace& w, const std::string& folder, std::size_t k, const std::string& format)
{
  return w.file(folder + "/frame_000" + std::to_string(k) + "." + format);
}

// Writes `points`, `faces` twice (source and target poses) as name_source.format and name_target.format;
// returns the tool's first two arguments.
std::string write_pair(const Tool_workspace& w, const std::string& name, const std::string& format, const Points& source,
                       const Points& target, const Polygons& faces)
{
  return w.write(name + "_source." + format, polygon_file(format, source, faces)) + " " +
         w.write(name + "_target." + format, polygon_file(format, target, faces));
}

} // namespace

BOOST_AUTO_TEST_CASE(frames_keep_the_input_faces_in_every_format)
{
  const Tool_workspace w("polygon_faces_formats");
  for(const Named_pair& named : pairs())
    for(const std::string input : {"off", "obj", "ply"})
      for(const std::string output : {"off", "obj", "ply", "ply --ascii"}) {
        const std::string format = output.substr(0, 3), folder = named.name + "_" + input + "_" + output.substr(0, 3) +
                                                                 (output.size() > 3 ? "_ascii" : "");
        const std::string files =
          write_pair(w, named.name, input, named.pair.source, named.pair.target, named.pair.faces);
        std::string errors;
        BOOST_TEST_INFO(folder);
        BOOST_REQUIRE_EQUAL(w.run(files + " -n 3 -q -f " + output + " -o " + w.file(folder), errors), 0);
        for(std::size_t k = 0; k < 3; ++k) {
          const Frame frame = read_frame(frame_path(w, folder, k, format));
          BOOST_CHECK(frame.faces == named.pair.faces);  // the same faces, each from the same first corner
          BOOST_CHECK_EQUAL(frame.points.size(), named.pair.source.size());
        }
        // The first and last frames are the poses.
        const Frame last = read_frame(frame_path(w, folder, 2, format));
        double worst = 0;
        for(std::size_t i = 0; i < last.points.size(); ++i)
          worst = std::max(worst, (vec(last.points[i]) - Eigen::Vector3d(named.pair.target[i][0], named.pair.target[i][1],
                                                                         named.pair.target[i][2])).norm());
        BOOST_CHECK_LE(worst, 1e-9);
      }
}

BOOST_AUTO_TEST_CASE(the_frames_are_those_of_the_mesh_triangulated_beforehand)
{
  const Tool_workspace w("polygon_faces_before");
  for(const Named_pair& named : pairs()) {
    const Polygon_pose_pair& pair = named.pair;
    const std::string polygons = write_pair(w, named.name, "off", pair.source, pair.target, pair.faces);
    const std::string triangles =
      write_pair(w, named.name + "_triangles", "off", pair.source, pair.target, fans_from_first_corners(pair.faces));
    BOOST_REQUIRE_EQUAL(w.run(polygons + " -n 5 -q -o " + w.file(named.name + "_p") + " --metrics " +
                              w.file(named.name + "_p.json")), 0);
    BOOST_REQUIRE_EQUAL(w.run(triangles + " -n 5 -q -o " + w.file(named.name + "_t") + " --metrics " +
                              w.file(named.name + "_t.json")), 0);
    const Surface_mesh mesh = polygon_mesh(pair.source, pair.faces);
    const double scale = bounding_box_diagonal(mesh, mesh.points());
    for(std::size_t k = 0; k < 5; ++k) {
      const Frame p = read_frame(frame_path(w, named.name + "_p", k, "off")),
                  t = read_frame(frame_path(w, named.name + "_t", k, "off"));
      BOOST_REQUIRE_EQUAL(p.points.size(), t.points.size());
      double worst = 0;
      for(std::size_t i = 0; i < p.points.size(); ++i) worst = std::max(worst, (vec(p.points[i]) - vec(t.points[i])).norm());
      BOOST_TEST_INFO(named.name << " frame " << k);
      BOOST_CHECK_LE(worst, 1e-12 * scale);
    }
    // The metrics are the triangulation's, and say so.
    const nlohmann::json metrics = nlohmann::json::parse(Tool_workspace::read(w.file(named.name + "_p.json")));
    const nlohmann::json reference = nlohmann::json::parse(Tool_workspace::read(w.file(named.name + "_t.json")));
    BOOST_CHECK_EQUAL(metrics["faces"].get<std::size_t>(), pair.faces.size());
    BOOST_CHECK_EQUAL(metrics["triangulated_faces"].get<std::size_t>(), polygon_count(pair.faces));
    BOOST_CHECK_EQUAL(metrics["triangles"].get<std::size_t>(), fans_from_first_corners(pair.faces).size());
    BOOST_CHECK_EQUAL(reference["triangulated_faces"].get<std::size_t>(), 0u);
    BOOST_CHECK_EQUAL(reference["triangles"].get<std::size_t>(), reference["faces"].get<std::size_t>());
    BOOST_CHECK_EQUAL(metrics["method"], reference["method"]);
    for(std::size_t k = 0; k < 5; ++k)
      BOOST_CHECK_CLOSE(metrics["frames"][k]["max_rel_length_error"].get<double>() + 1,
                        reference["frames"][k]["max_rel_length_error"].get<double>() + 1, 1e-8);
    if(named.name == "strip") {  // a triangulated polygon with an isometric path: the polygon method, exact
      BOOST_CHECK_EQUAL(metrics["method"], "polygon");
      for(const auto& frame : metrics["frames"]) BOOST_CHECK_LE(frame["max_rel_length_error"].get<double>(), 1e-9);
    }
  }
}

BOOST_AUTO_TEST_CASE(gltf_gets_the_triangulation)
{
  const Tool_workspace w("polygon_faces_gltf");
  const Polygon_pose_pair pair = mixed_polygon_disk();
  const std::string files = write_pair(w, "disk", "obj", pair.source, pair.target, pair.faces);
  BOOST_REQUIRE_EQUAL(w.run(files + " -n 4 -q -f gltf -o " + w.file("anim")), 0);
  const nlohmann::json gltf = nlohmann::json::parse(Tool_workspace::read(w.file("anim/morph.gltf")));
  const std::size_t indices = gltf["meshes"][0]["primitives"][0]["indices"].get<std::size_t>();
  BOOST_CHECK_EQUAL(gltf["accessors"][indices]["count"].get<std::size_t>(), 3 * fans_from_first_corners(pair.faces).size());
}

BOOST_AUTO_TEST_CASE(faces_that_cannot_be_triangulated_are_refused_with_their_number_in_the_file)
{
  const Tool_workspace w("polygon_faces_refused");
  // A square, then a dart whose inside diagonal differs between the poses (OBJ: face 2, on line 9).
  const Points source{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, -1, 0}, {0, -1, 0}};
  Points target = source;
  const Polygons faces{{0, 3, 2, 1}, {0, 1, 4, 5}};
  // Face 2 (0, 1, 4, 5): a dart with its reflex corner at 5 in the source and at 4 in the target.
  Points dart_source = source, dart_target = target;
  dart_source[5] = {0.5, -0.2, 0};
  dart_target[4] = {0.5, -0.2, 0};
  std::string errors;
  BOOST_CHECK_EQUAL(w.run(write_pair(w, "dart", "obj", dart_source, dart_target, faces) + " -o " + w.file("dart_out"), errors), 1);
  BOOST_TEST_INFO(errors);
  BOOST_CHECK(errors.rfind("error: ", 0) == 0);
  BOOST_CHECK(errors.find("face 2 (line 8) (vertices 1, 2, 5, 6)") != std::string::npos);
  BOOST_CHECK(errors.find("same diagonals in both poses") != std::string::npos);
  BOOST_CHECK(!fs::exists(w.file("dart_out")));
  // Degenerate in the target: the second quad's corners on one line (PLY numbers from 0).
  Points flat = target;
  flat[4] = {2, 0, 0};
  flat[5] = {3, 0, 0};
  BOOST_CHECK_EQUAL(w.run(write_pair(w, "flat", "ply", source, flat, faces) + " -o " + w.file("flat_out"), errors), 1);
  BOOST_TEST_INFO(errors);
  BOOST_CHECK(errors.find("face 1 (vertices 0, 1, 4, 5) is degenerate in the target (its corners are collinear)") !=
              std::string::npos);
  // STL holds triangles only; a face of 2 corners is still refused.
  BOOST_CHECK_EQUAL(w.run(w.write("two.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n") + " " + w.file("two.obj"), errors), 1);
  BOOST_CHECK(errors.find("face 1 has 2 corners, a face needs at least 3") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(the_help_says_how_polygon_faces_are_handled)
{
  const Tool_workspace w("polygon_faces_help");
  BOOST_REQUIRE_EQUAL(w.run("--help"), 0);
  const std::string help = Tool_workspace::read(w.file("stdout.txt"));
  BOOST_CHECK(help.find("Quads and n-gons") != std::string::npos);
  BOOST_CHECK(help.find("triangulated_faces") != std::string::npos);
}
