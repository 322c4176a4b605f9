// The tool on keyframes, run as a user runs it on files written here: three or more poses as keys,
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
#include <set>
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

// The files of every format for two poses, byte for byte those of tool_keyframes_checksums.inc: a guard for
// refactorings, run on purpose with ISOMETRIC_MORPHING_BITWISE_FRAMES=1 (rounding differs from one libm or
// processor to another; the frames' portable check is test_frame_checksums' golden frames). Print a new table
// with ISOMETRIC_MORPHING_PRINT_CHECKSUMS=1 when a change of the files is intended.
BOOST_AUTO_TEST_CASE(the_files_of_two_poses_are_unchanged_bit_for_bit)
{
  const bool print = std::getenv("ISOMETRIC_MORPHING_PRINT_CHECKSUMS") != nullptr;
  if(!print && !std::getenv("ISOMETRIC_MORPHING_BITWISE_FRAMES")) {
    say_skipped("the bitwise guard of the tool's files runs with ISOMETRIC_MORPHING_BITWISE_FRAMES=1");
    return;
  }
  const Tool_workspace w("keyframes_bitwise");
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

// The frames at the key times are the keys, in their own place (no alignment), with uniform and given key times,
// for every method that takes keys.
BOOST_AUTO_TEST_CASE(frames_at_the_key_times_are_the_keys)
{
  const Tool_workspace w("keyframes_keys");
  struct Named_keys
  {
    std::string name;
    Keys keys;
    std::vector<std::string> methods;
  };
  // Keys with no isometric path between them: key 1 of the plate stretched along y.
  Keys stretched = folded_plate_keys();
  for(auto& p : stretched.poses[1]) p[1] *= 1.2;
  const std::vector<Named_keys> cases = {
    {"plate", folded_plate_keys(), {"auto", "tree", "average", "least-squares"}},
    {"strip", folded_strip_keys(), {"auto", "polygon", "refined"}},
    {"stretched", stretched, {"refined", "gauss-newton"}}};
  // The options, and the frame of each key: uniform times (k / 2 is frame 2k of -n 5), given times.
  const std::vector<std::pair<std::string, std::vector<std::size_t> > > timings = {
    {"-n 5", {0, 2, 4}}, {"--key-times 0,0.3,1 --times 0.65,0,0.3,1", {1, 2, 3}}};
  for(const Named_keys& c : cases) {
    const std::string files = write_keys(w, c.name, c.keys);
    const double tolerance = 1e-9 * diagonal(c.keys.poses[0]);
    for(const std::string& method : c.methods)
      for(const auto& [options, key_frames] : timings) {
        const std::string folder = c.name + "_" + method + "_" + std::to_string(key_frames[0]);
        std::string errors;
        BOOST_TEST_INFO(folder << ": " << options);
        BOOST_REQUIRE_EQUAL(w.run(files + "-q -m " + method + " " + options + " -o " + w.file(folder), errors), 0);
        for(std::size_t k = 0; k < 3; ++k)
          BOOST_CHECK_LE(max_difference(read_points(frame_file(w, folder, key_frames[k])), c.keys.poses[k]), tolerance);
        // Between the keys the frame is none of them.
        const std::size_t between = key_frames[0] == 0 ? 1 : 0;
        for(std::size_t k = 0; k < 3; ++k)
          BOOST_CHECK_GT(max_difference(read_points(frame_file(w, folder, between)), c.keys.poses[k]), 1e-3);
      }
  }
}

// The metrics of a morph through three keys that are not isometric: "keys", "key_times", and per frame the
// errors the written frames have against the path's own lengths and against the dihedral target (linear between
// the keys around t), both computed here from the frame files.
BOOST_AUTO_TEST_CASE(the_metrics_measure_against_the_path)
{
  const Tool_workspace w("keyframes_metrics");
  Keys keys = folded_plate_keys();
  for(auto& p : keys.poses[1]) p[1] *= 1.2;  // stretched: no isometric path
  const std::vector<double> key_times{0, 0.3, 1}, times{0, 0.15, 0.3, 0.65, 1};
  const std::string files = write_keys(w, "plate", keys);
  BOOST_REQUIRE_EQUAL(w.run(files + "-q --key-times 0,0.3,1 --times 0,0.15,0.3,0.65,1 -o " + w.file("frames") +
                            " --metrics " + w.file("metrics.json")), 0);
  const nlohmann::json metrics = read_json(w.file("metrics.json"));
  BOOST_CHECK_EQUAL(metrics["keys"].get<std::size_t>(), 3u);
  BOOST_CHECK(metrics["key_times"].get<std::vector<double> >() == key_times);
  BOOST_CHECK_EQUAL(metrics["method"], "refined");
  BOOST_REQUIRE_EQUAL(metrics["frames"].size(), times.size());

  const Surface_mesh mesh = mesh_of(keys.poses[0], keys.triangles);
  std::vector<Surface_mesh::Property_map<Vertex, Point> > key_maps;
  Surface_mesh poses = mesh;
  for(std::size_t k = 0; k < 3; ++k) {
    key_maps.push_back(poses.add_property_map<Vertex, Point>("v:key" + std::to_string(k)).first);
    for(Vertex v : vertices(poses)) key_maps[k][v] = Point(keys.poses[k][v][0], keys.poses[k][v][1], keys.poses[k][v][2]);
  }
  const IM::Isometric_morph<Surface_mesh> path(poses, key_maps, key_times);  // for the path's lengths only
  double largest_between = 0;
  for(std::size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    const nlohmann::json& frame = metrics["frames"][i];
    BOOST_TEST_INFO("t = " << t);
    BOOST_CHECK_EQUAL(frame["t"].get<double>(), t);
    Surface_mesh written = poses;
    const Points points = read_points(frame_file(w, "frames", i));
    for(Vertex v : vertices(written)) written.point(v) = Point(points[v][0], points[v][1], points[v][2]);
    double worst = 0, squares = 0;
    for(auto e : edges(poses)) {
      const double l = std::sqrt(CGAL::squared_distance(written.point(source(e, written)), written.point(target(e, written))));
      const double expected = path.interpolated_length(e, t), error = std::abs(l - expected) / expected;
      worst = std::max(worst, error);
      squares += error * error;
    }
    BOOST_CHECK_CLOSE(frame["max_rel_length_error"].get<double>() + 1, worst + 1, 1e-9);
    BOOST_CHECK_CLOSE(frame["rms_rel_length_error"].get<double>() + 1, std::sqrt(squares / double(num_edges(poses))) + 1,
                      1e-9);
    // The dihedral target: linear in t between the keys around t.
    const std::size_t k = t <= key_times[1] ? 0 : 1;
    const double s = (t - key_times[k]) / (key_times[k + 1] - key_times[k]);
    const double deviation =
      IM::mean_dihedral_deviation(poses, key_maps[k], key_maps[k + 1], s, written.points(), Kernel());
    BOOST_CHECK_SMALL(frame["mean_dihedral_deviation_degrees"].get<double>() - deviation, 1e-9);
    if(t == 0 || t == 0.3 || t == 1) {  // a key: no error
      BOOST_CHECK_LE(frame["max_rel_length_error"].get<double>(), 1e-9);
      BOOST_CHECK_LE(frame["mean_dihedral_deviation_degrees"].get<double>(), 1e-7);
    } else {
      largest_between = std::max(largest_between, frame["max_rel_length_error"].get<double>());
    }
  }
  BOOST_CHECK_GT(largest_between, 1e-4);  // a stretch is not realised exactly: the measure is not blind

  // Two poses: the metrics of before, with the keys added.
  w.write_pair(IM::folded_plate(4, 2, {2}, {0.3}, {1.4}), "pair");
  BOOST_REQUIRE_EQUAL(w.run(w.pair("pair") + " -q -n 3 -f none --metrics " + w.file("pair.json")), 0);
  const nlohmann::json pair = read_json(w.file("pair.json"));
  BOOST_CHECK_EQUAL(pair["keys"].get<std::size_t>(), 2u);
  BOOST_CHECK(pair["key_times"].get<std::vector<double> >() == std::vector<double>({0, 1}));
  for(const char* field : {"method", "vertices", "faces", "triangulated_faces", "triangles", "setup_seconds",
                           "seconds_per_frame", "frames"})
    BOOST_CHECK_MESSAGE(pair.contains(field), field);
  for(const char* field : {"t", "rms_rel_length_error", "max_rel_length_error", "off_tree_error_share",
                           "mean_dihedral_deviation_degrees"})
    BOOST_CHECK_MESSAGE(pair["frames"][1].contains(field), field);
}

// Usage errors (exit 2) name the offending entry or count; nothing is written.
BOOST_AUTO_TEST_CASE(bad_key_times_and_options_are_refused)
{
  const Tool_workspace w("keyframes_refused");
  const std::string three = write_keys(w, "plate", folded_plate_keys());
  const std::string two = w.file("plate_0.off") + " " + w.file("plate_1.off") + " ";
  const std::vector<std::pair<std::string, std::string> > refused = {
    {three + "--key-times 0,1", "--key-times expects one time per pose: 3 poses, got 2 time(s)"},
    {three + "--key-times 0,0.5,0.5", "the time of key 2, 0.5, is not greater than that of key 1, 0.5"},
    {three + "--key-times 0,0.7,0.4", "the time of key 2, 0.4, is not greater than that of key 1, 0.7"},
    {three + "--key-times 0.1,0.5,1", "--key-times must start at 0 (the time of key 0), got 0.1"},
    {three + "--key-times 0,0.5,0.9", "--key-times must end at 1 (the time of key 2), got 0.9"},
    {three + "--key-times 0,x,1", "option --key-times expects a number, got 'x'"},
    {three + "--key-times 0,0.5,", "--key-times expects a comma-separated list of numbers"},
    {two + "--key-times 0,0.5", "--key-times must end at 1 (the time of key 1), got 0.5"},
    {three + "--times 0,1.5", "--times values must lie in [0, 1] with more than two poses"},
    {three + "--times -0.1", "--times values must lie in [0, 1] with more than two poses"},
    {three + "--extrapolate --times 0,1", "--extrapolate applies to two poses only"},
    {three + "-m linear", "-m linear interpolates between two poses only, got 3"},
    {three + "-m deformation-gradient", "-m deformation-gradient interpolates between two poses only"},
    {w.file("plate_0.off"), "expected a SOURCE and a TARGET mesh (or more poses, as keys), got 1 file name(s)"}};
  for(const auto& [arguments, message] : refused) {
    std::string errors;
    BOOST_TEST_INFO(arguments);
    BOOST_CHECK_EQUAL(w.run(arguments + " -o " + w.file("out"), errors), 2);
    BOOST_CHECK_MESSAGE(errors.rfind("error: ", 0) == 0 && errors.find(message) != std::string::npos, errors);
    BOOST_CHECK(!fs::exists(w.file("out")));
  }
  // Two poses with --key-times 0,1 are the morph of before.
  BOOST_CHECK_EQUAL(w.run(two + "-q -f none --key-times 0,1"), 0);
}

// Bad keys (exit 1): another connectivity names the file and the key; a degenerate key is named by the library.
BOOST_AUTO_TEST_CASE(bad_keys_are_refused_with_their_file_or_number)
{
  const Tool_workspace w("keyframes_bad_keys");
  const Keys plate = folded_plate_keys();
  const std::string files = write_keys(w, "plate", plate);
  w.write_pair(IM::folded_plate(4, 3, {2}, {0.3}, {1.4}), "bigger");
  std::string errors;
  BOOST_CHECK_EQUAL(w.run(files + w.file("bigger_source.off") + " -o " + w.file("out"), errors), 1);
  BOOST_TEST_INFO(errors);
  BOOST_CHECK(errors.rfind("error: ", 0) == 0);
  BOOST_CHECK(errors.find("'" + w.file("bigger_source.off") + "' (key 3) does not have the connectivity of '" +
                          w.file("plate_0.off") + "' (key 0): the source has 15 vertices and the target 20") !=
              std::string::npos);
  // Key 2 with a face of zero area (vertex 1 moved onto vertex 0).
  Keys degenerate = plate;
  degenerate.poses[2][1] = degenerate.poses[2][0];
  BOOST_CHECK_EQUAL(w.run(write_keys(w, "degenerate", degenerate) + " -o " + w.file("out"), errors), 1);
  BOOST_TEST_INFO(errors);
  BOOST_CHECK(errors.rfind("error: ", 0) == 0);
  BOOST_CHECK(errors.find("key 2") != std::string::npos);
  BOOST_CHECK(!fs::exists(w.file("out")));
}

// Every key is an input: an output that is the third key is refused, and the key is left as it was.
BOOST_AUTO_TEST_CASE(outputs_that_are_a_key_are_refused)
{
  const Tool_workspace w("keyframes_collisions");
  const Keys keys = folded_plate_keys();
  const std::string files = write_keys(w, "plate", keys);
  fs::create_directories(w.file("out"));
  const std::string third = w.file("out/frame_0002.off");
  fs::copy_file(w.file("plate_2.off"), third);
  const std::string before = Tool_workspace::read(third);
  std::string errors;
  const std::string keys_with_third = w.file("plate_0.off") + " " + w.file("plate_1.off") + " " + third;
  BOOST_CHECK_EQUAL(w.run(keys_with_third + " -n 3 -o " + w.file("out"), errors), 1);
  BOOST_CHECK_MESSAGE(errors.find("would overwrite an input file ('" + third + "')") != std::string::npos, errors);
  BOOST_CHECK_EQUAL(w.run(files + "-f none --metrics " + w.file("plate_2.off"), errors), 1);
  BOOST_CHECK_MESSAGE(errors.find("the metrics file '" + w.file("plate_2.off") + "' would overwrite an input file") !=
                      std::string::npos, errors);
  BOOST_CHECK(Tool_workspace::read(third) == before);
  BOOST_CHECK(Tool_workspace::read(w.file("plate_2.off")) == before);
  BOOST_CHECK(Tool_workspace::listing(w.file("out")) == std::vector<std::string>{"frame_0002.off"});
}

namespace {

// The values of accessor `index` of the glTF asset `gltf` whose buffer is `bin`, as floats or 32-bit indices.
template <class T>
std::vector<T> gltf_values(const nlohmann::json& gltf, const std::string& bin, std::size_t index)
{
  const nlohmann::json& accessor = gltf["accessors"][index];
  const nlohmann::json& view = gltf["bufferViews"][accessor["bufferView"].get<std::size_t>()];
  const std::size_t width = accessor["type"] == "VEC3" ? 3 : 1, count = accessor["count"].get<std::size_t>() * width;
  const std::size_t offset = view.value("byteOffset", std::size_t(0)) + accessor.value("byteOffset", std::size_t(0));
  BOOST_REQUIRE_LE(offset + count * sizeof(T), bin.size());
  std::vector<T> values(count);
  std::memcpy(values.data(), bin.data() + offset, count * sizeof(T));
  return values;
}

} // namespace

// glTF: frame k of N at k * duration / (N - 1), so with -n a key sits at its key time * duration, and there the
// frame is the key (to float precision).
BOOST_AUTO_TEST_CASE(the_gltf_animation_shows_each_key_at_its_time)
{
  const Tool_workspace w("keyframes_gltf");
  const Keys keys = folded_plate_keys();
  BOOST_REQUIRE_EQUAL(w.run(write_keys(w, "plate", keys) + "-q --key-times 0,0.25,1 -n 5 -f gltf --duration 4 -o " +
                            w.file("anim")), 0);
  const nlohmann::json gltf = read_json(w.file("anim/morph.gltf"));
  const std::string bin = Tool_workspace::read(w.file("anim/morph.bin"));
  const nlohmann::json& sampler = gltf["animations"][0]["samplers"][0];
  const std::vector<float> times = gltf_values<float>(gltf, bin, sampler["input"].get<std::size_t>());
  BOOST_REQUIRE_EQUAL(times.size(), 5u);
  for(std::size_t k = 0; k < 5; ++k) BOOST_CHECK_CLOSE(double(times[k]) + 1, 4 * (double(k) / 4) + 1, 1e-5);
  const nlohmann::json& primitive = gltf["meshes"][0]["primitives"][0];
  const std::vector<float> base = gltf_values<float>(gltf, bin, primitive["attributes"]["POSITION"].get<std::size_t>());
  const double tolerance = 1e-6 * diagonal(keys.poses[0]);
  // Key k is frame 0, 1, 4, shown at 0, 1 = 0.25 * 4 and 4 seconds.
  const std::vector<std::size_t> key_frames{0, 1, 4};
  const std::vector<double> key_times{0, 0.25, 1};
  for(std::size_t k = 0; k < 3; ++k) {
    const std::size_t frame = key_frames[k];
    BOOST_CHECK_CLOSE(double(times[frame]) + 1, key_times[k] * 4 + 1, 1e-5);
    const std::vector<float> displacement =
      gltf_values<float>(gltf, bin, primitive["targets"][frame]["POSITION"].get<std::size_t>());
    Points points(base.size() / 3);
    for(std::size_t i = 0; i < base.size(); ++i) points[i / 3][i % 3] = double(base[i] + displacement[i]);
    BOOST_CHECK_LE(max_difference(points, keys.poses[k]), tolerance);
  }
  BOOST_REQUIRE_EQUAL(w.run(write_keys(w, "plate", keys) + "-q -n 3 -f glb -o " + w.file("glb")), 0);
  BOOST_CHECK(fs::file_size(w.file("glb/morph.glb")) > 0);
}

namespace {

// A square (vertices 0, 3, 2, 1) and a quad below it (0, 1, 4, 5), square or a dart with its reflex corner at
// vertex `reflex` (4 or 5; 0: no dart).
Points two_quads(std::size_t reflex)
{
  Points points{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, -1, 0}, {0, -1, 0}};
  if(reflex) points[reflex] = {0.5, -0.2, 0};
  return points;
}

std::string write_polygon_keys(const Tool_workspace& w, const std::string& name, const std::vector<Points>& keys,
                               const Polygons& faces)
{
  std::string files;
  for(std::size_t k = 0; k < keys.size(); ++k)
    files += w.write(name + "_" + std::to_string(k) + ".obj", polygon_file("obj", keys[k], faces)) + " ";
  return files;
}

} // namespace

// Keys with quads and n-gons: the frames keep the input's faces and pass through the keys; the diagonals are
// those that stay inside the faces in every key, and a face without such diagonals is refused naming the keys.
BOOST_AUTO_TEST_CASE(polygon_keys_are_triangulated_inside_every_key)
{
  const Tool_workspace w("keyframes_polygons");
  // A bent quad strip, and as a third key its source turned and moved (its quads stay planar and convex).
  const Polygon_pose_pair strip = bent_quad_strip(6);
  Points turned = strip.source;
  for(auto& p : turned) p = {0.8 * p[0] - 0.6 * p[2] + 3, p[1] - 1, 0.6 * p[0] + 0.8 * p[2]};
  const std::vector<Points> keys{strip.source, strip.target, turned};
  BOOST_REQUIRE_EQUAL(w.run(write_polygon_keys(w, "strip", keys, strip.faces) + "-q -n 5 -f obj -o " + w.file("strip")), 0);
  for(std::size_t k = 0; k < 3; ++k) {
    std::vector<Point> points;
    Polygons faces;
    BOOST_REQUIRE(CGAL::IO::read_polygon_soup(frame_file(w, "strip", 2 * k, "obj"), points, faces));
    BOOST_CHECK(faces == strip.faces);
    BOOST_CHECK_LE(max_difference(read_points(frame_file(w, "strip", 2 * k, "obj")), keys[k]), 1e-9 * diagonal(keys[0]));
  }

  // Squares in keys 0 and 1 take any diagonal; the dart of key 2 only 1-5: the fan from the quad's second corner.
  const Polygons faces{{0, 3, 2, 1}, {0, 1, 4, 5}};
  BOOST_REQUIRE_EQUAL(w.run(write_polygon_keys(w, "dart", {two_quads(0), two_quads(0), two_quads(5)}, faces) +
                            "-q -n 3 -f gltf -o " + w.file("dart")), 0);
  const nlohmann::json gltf = read_json(w.file("dart/morph.gltf"));
  const std::vector<std::uint32_t> indices = gltf_values<std::uint32_t>(
    gltf, Tool_workspace::read(w.file("dart/morph.bin")), gltf["meshes"][0]["primitives"][0]["indices"].get<std::size_t>());
  std::set<std::pair<std::uint32_t, std::uint32_t> > edges;
  for(std::size_t i = 0; i < indices.size(); i += 3)
    for(std::size_t j = 0; j < 3; ++j) edges.insert(std::minmax(indices[i + j], indices[i + (j + 1) % 3]));
  BOOST_CHECK(edges.count({1, 5}) == 1);
  BOOST_CHECK(edges.count({0, 4}) == 0);

  std::string errors;
  BOOST_CHECK_EQUAL(w.run(write_polygon_keys(w, "darts", {two_quads(5), two_quads(0), two_quads(4)}, faces) + "-o " + w.file("darts"), errors), 1);
  BOOST_CHECK_MESSAGE(errors.find("face 2 (line 8) (vertices 1, 2, 5, 6) cannot be triangulated with the same "
                                  "diagonals in all 3 keys") != std::string::npos, errors);
  Points flat = two_quads(0);
  flat[4] = {2, 0, 0};
  flat[5] = {3, 0, 0};
  BOOST_CHECK_EQUAL(w.run(write_polygon_keys(w, "flat", {two_quads(0), two_quads(0), flat}, faces) + "-o " + w.file("flat"), errors), 1);
  BOOST_CHECK_MESSAGE(errors.find("face 2 (line 8) (vertices 1, 2, 5, 6) is degenerate in key 2 (its corners are "
                                  "collinear)") != std::string::npos, errors);
}
