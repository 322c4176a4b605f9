// The tool's output formats and behaviours, run as a user runs it: every frame format read back with CGAL's
// readers, the glTF asset read back with tinygltf and checked by the Khronos validator, progress, extrapolation
// and the self-intersection check.
#define BOOST_TEST_MODULE tool_formats
#include <boost/test/unit_test.hpp>

#include "tool_workspace.h"

#include <CGAL/IO/polygon_soup_io.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <tiny_gltf.h>

#include <cfloat>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

using namespace test;
namespace fs = std::filesystem;

namespace {

typedef std::vector<std::array<std::size_t, 3> > Triangles;

// A pose pair of the generators, kept in memory (for the expected frames) and written as OFF files.
struct Pair_files
{
  IM::Pose_pair pair;
  std::string source, target;
};

// A scratch folder, removed at the end, with a runner of the tool on a pair of files.
struct Workspace : Tool_workspace
{
  Workspace() : Tool_workspace("formats_test") {}

  Pair_files write_pair(const IM::Pose_pair& pair, const std::string& name) const
  {
    Tool_workspace::write_pair(pair, name);
    return {pair, file(name + "_source.off"), file(name + "_target.off")};
  }
  using Tool_workspace::run;
  int run(const Pair_files& pair, const std::string& arguments, std::string* errors = nullptr) const
  {
    return run(pair.source + " " + pair.target + " " + arguments, errors);
  }
};

// The frames the library gives for `pair` at `times`, with the tool's default options.
std::vector<Points> expected_frames(const IM::Pose_pair& pair, const std::vector<double>& times)
{
  Pose_mesh pm(pair);
  const IM::Isometric_morph<Surface_mesh> morph(pm.mesh, pm.mesh.points(), pm.target);
  std::vector<Points> frames;
  for(double t : times) {
    morph.pose_at(t, pm.frame);
    Points points;
    for(Vertex v : vertices(pm.mesh)) points.push_back({pm.frame[v].x(), pm.frame[v].y(), pm.frame[v].z()});
    frames.push_back(points);
  }
  return frames;
}

double diagonal(const Points& points)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for(const auto& p : points) {
    lo = lo.cwiseMin(Eigen::Vector3d(p[0], p[1], p[2]));
    hi = hi.cwiseMax(Eigen::Vector3d(p[0], p[1], p[2]));
  }
  return (hi - lo).norm();
}

double max_difference(const Points& a, const Points& b)
{
  BOOST_REQUIRE_EQUAL(a.size(), b.size());
  double d = 0;
  for(std::size_t i = 0; i < a.size(); ++i)
    for(int c = 0; c < 3; ++c) d = std::max(d, std::abs(a[i][c] - b[i][c]));
  return d;
}

// A frame file read back as a polygon soup: the faces as written, in the order written.
struct Soup
{
  Points points;
  std::vector<std::vector<std::size_t> > polygons;
};

Soup read_soup(const std::string& file)
{
  std::vector<Point> points;
  Soup soup;
  BOOST_REQUIRE_MESSAGE(CGAL::IO::read_polygon_soup(file, points, soup.polygons), file);
  for(const Point& p : points) soup.points.push_back({p.x(), p.y(), p.z()});
  return soup;
}

bool same_faces(const Soup& soup, const Triangles& triangles)
{
  if(soup.polygons.size() != triangles.size()) return false;
  for(std::size_t f = 0; f < triangles.size(); ++f)
    if(soup.polygons[f] != std::vector<std::size_t>(triangles[f].begin(), triangles[f].end())) return false;
  return true;
}

std::string frame_name(std::size_t k, const std::string& extension)
{
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04zu.%s", k, extension.c_str());
  return name;
}

std::set<std::string> files_in(const std::string& folder)
{
  std::set<std::string> names;
  for(const auto& entry : fs::directory_iterator(folder)) names.insert(entry.path().filename().string());
  return names;
}

boost::property_tree::ptree read_json(const std::string& file)
{
  boost::property_tree::ptree tree;
  boost::property_tree::read_json(file, tree);
  return tree;
}

// The values of a float or uint32 accessor of a glTF model, tightly packed as the tool writes them.
template <class T>
std::vector<T> accessor_values(const tinygltf::Model& model, int index)
{
  const tinygltf::Accessor& accessor = model.accessors.at(std::size_t(index));
  const tinygltf::BufferView& view = model.bufferViews.at(std::size_t(accessor.bufferView));
  const std::vector<unsigned char>& data = model.buffers.at(std::size_t(view.buffer)).data;
  const std::size_t width = accessor.type == TINYGLTF_TYPE_VEC3 ? 3 : 1;
  std::vector<T> values(accessor.count * width);
  BOOST_REQUIRE(view.byteOffset + accessor.byteOffset + values.size() * sizeof(T) <= data.size());
  std::memcpy(values.data(), data.data() + view.byteOffset + accessor.byteOffset, values.size() * sizeof(T));
  return values;
}

} // namespace

BOOST_AUTO_TEST_CASE(every_frame_format_reads_back_with_the_same_faces_and_coordinates)
{
  const Workspace w;
  // A triangulated polygon (exact polygon method) and a fan with an interior vertex (refined method).
  const IM::Pose_pair fan = lifted_fan(0.5);
  for(const auto& [name, pair] : {std::make_pair(std::string("strip"), IM::sine_strip(30)), std::make_pair(std::string("fan"), fan)}) {
    const Pair_files files = w.write_pair(pair, name);
    const std::vector<double> times = {0, 1.0 / 3, 2.0 / 3, 1};
    const std::vector<Points> expected = expected_frames(pair, times);
    const double tolerance = 1e-12 * diagonal(pair.source);
    for(const std::string& format : {std::string("off"), std::string("obj"), std::string("ply"), std::string("ply --ascii")}) {
      const std::string out = w.file(name + "_" + format.substr(0, 3) + (format.size() > 3 ? "_ascii" : ""));
      BOOST_TEST_REQUIRE(w.run(files, "-n 4 -q -o " + out + " -f " + format) == 0, name << " " << format);
      const std::string extension = format.substr(0, 3);
      // Exactly the frames, no temporary file left.
      BOOST_TEST(files_in(out) == (std::set<std::string>{frame_name(0, extension), frame_name(1, extension),
                                                          frame_name(2, extension), frame_name(3, extension)}));
      for(std::size_t k = 0; k < times.size(); ++k) {
        const Soup soup = read_soup(out + "/" + frame_name(k, extension));
        BOOST_TEST(same_faces(soup, pair.triangles), name << " " << format << " frame " << k);
        BOOST_TEST(max_difference(soup.points, expected[k]) <= tolerance, name << " " << format << " frame " << k);
      }
    }
    // CGAL writes binary PLY coordinates as doubles (the header says so): they are the very doubles that the
    // 17-digit text formats spell, bit for bit.
    const std::string binary = w.file(name + "_ply/" + frame_name(2, "ply"));
    BOOST_TEST(Workspace::read(binary).find("format binary_little_endian 1.0") != std::string::npos);
    BOOST_TEST(Workspace::read(binary).find("property double x") != std::string::npos);
    BOOST_TEST(Workspace::read(w.file(name + "_ply_ascii/" + frame_name(2, "ply"))).find("format ascii 1.0") !=
               std::string::npos);
    for(std::size_t k = 0; k < times.size(); ++k) {
      const Points from_binary = read_soup(w.file(name + "_ply/" + frame_name(k, "ply"))).points;
      BOOST_TEST(max_difference(from_binary, read_soup(w.file(name + "_off/" + frame_name(k, "off"))).points) == 0);
      BOOST_TEST(max_difference(from_binary, read_soup(w.file(name + "_ply_ascii/" + frame_name(k, "ply"))).points) == 0);
      BOOST_TEST(max_difference(from_binary, read_soup(w.file(name + "_obj/" + frame_name(k, "obj"))).points) == 0);
    }
  }
}

namespace {

// Reads the tool's glTF asset back and checks it against the library's frames at `times`.
void check_gltf_asset(const std::string& file, bool binary, const IM::Pose_pair& pair, const std::vector<double>& times,
                      double duration)
{
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  const bool loaded = binary ? loader.LoadBinaryFromFile(&model, &error, &warning, file)
                             : loader.LoadASCIIFromFile(&model, &error, &warning, file);
  BOOST_TEST_REQUIRE(loaded, file << ": " << error);
  BOOST_TEST(error.empty(), error);
  BOOST_TEST(warning.empty(), warning);
  const std::size_t count = times.size(), n = pair.source.size();

  BOOST_TEST_REQUIRE(model.meshes.size() == 1u);
  BOOST_TEST_REQUIRE(model.meshes[0].primitives.size() == 1u);
  const tinygltf::Primitive& primitive = model.meshes[0].primitives[0];
  BOOST_TEST(primitive.mode == TINYGLTF_MODE_TRIANGLES);
  BOOST_TEST_REQUIRE(primitive.targets.size() == count);  // one morph target per frame
  BOOST_TEST(model.meshes[0].weights.size() == count);

  // The faces, in order.
  const std::vector<std::uint32_t> indices = accessor_values<std::uint32_t>(model, primitive.indices);
  BOOST_TEST_REQUIRE(indices.size() == 3 * pair.triangles.size());
  for(std::size_t f = 0; f < pair.triangles.size(); ++f)
    for(std::size_t j = 0; j < 3; ++j) BOOST_TEST(indices[3 * f + j] == pair.triangles[f][j]);

  // Base + displacement k, summed in float as a viewer does, is frame k to float precision.
  const std::vector<Points> expected = expected_frames(pair, times);
  const std::vector<float> base = accessor_values<float>(model, primitive.attributes.at("POSITION"));
  BOOST_TEST_REQUIRE(base.size() == 3 * n);
  const double tolerance = 4 * FLT_EPSILON * diagonal(pair.source);
  for(std::size_t k = 0; k < count; ++k) {
    const int accessor = primitive.targets[k].at("POSITION");
    const std::vector<float> displacement = accessor_values<float>(model, accessor);
    BOOST_TEST_REQUIRE(displacement.size() == 3 * n);
    Points frame(n);
    for(std::size_t i = 0; i < 3 * n; ++i) frame[i / 3][i % 3] = double(base[i] + displacement[i]);
    BOOST_TEST(max_difference(frame, expected[k]) <= tolerance, "frame " << k);
    // The min and max that the specification requires of POSITION accessors, exact.
    for(std::size_t c = 0; c < 3; ++c) {
      float lo = displacement[c], hi = displacement[c];
      for(std::size_t i = c; i < 3 * n; i += 3) lo = std::min(lo, displacement[i]), hi = std::max(hi, displacement[i]);
      BOOST_TEST(model.accessors[std::size_t(accessor)].minValues.at(c) == double(lo));
      BOOST_TEST(model.accessors[std::size_t(accessor)].maxValues.at(c) == double(hi));
    }
  }

  // One animation of the node's weights: frame k alone at time k * duration / (N - 1).
  BOOST_TEST_REQUIRE(model.animations.size() == 1u);
  const tinygltf::Animation& animation = model.animations[0];
  BOOST_TEST_REQUIRE(animation.channels.size() == 1u);
  BOOST_TEST(animation.channels[0].target_path == "weights");
  BOOST_TEST(model.nodes.at(std::size_t(animation.channels[0].target_node)).mesh == 0);
  const tinygltf::AnimationSampler& sampler = animation.samplers.at(std::size_t(animation.channels[0].sampler));
  BOOST_TEST((sampler.interpolation == "LINEAR" || sampler.interpolation == "STEP"));
  const std::vector<float> keys = accessor_values<float>(model, sampler.input);
  const std::vector<float> weights = accessor_values<float>(model, sampler.output);
  BOOST_TEST_REQUIRE(keys.size() == count);
  BOOST_TEST_REQUIRE(weights.size() == count * count);
  for(std::size_t k = 0; k < count; ++k) {
    BOOST_TEST(std::abs(keys[k] - duration * double(k) / double(count - 1)) <= 1e-6 * duration);
    for(std::size_t j = 0; j < count; ++j) BOOST_TEST(weights[k * count + j] == (j == k ? 1.0f : 0.0f));
  }
  BOOST_TEST(model.accessors.at(std::size_t(sampler.input)).maxValues.at(0) == double(keys.back()));
}

// Runs the Khronos glTF validator on `file`: no error allowed. Fails (does not skip) without node or the validator.
void validate(const Workspace& w, const std::string& file)
{
  const int status = w.shell(std::string(NODE_EXECUTABLE) + " " + GLTF_VALIDATOR + " " + file + " 2>&1");
  const std::string report = Workspace::read(w.file("stdout.txt")) + Workspace::read(w.file("stderr.txt"));
  BOOST_TEST(status == 0, "the glTF validator (node " GLTF_VALIDATOR ", installed by scripts/install-deps.sh) on "
                            << file << " exited with " << status << ":\n" << report);
  BOOST_TEST(report.find(": 0 errors") != std::string::npos, report);
}

} // namespace

BOOST_AUTO_TEST_CASE(gltf_and_glb_hold_every_frame_as_a_morph_target_of_one_animation)
{
  const Workspace w;
  const IM::Pose_pair pair = IM::random_bent_polygon(40, 7);
  const Pair_files files = w.write_pair(pair, "polygon");
  const std::vector<double> times = {0, 0.2, 0.4, 0.6, 0.8, 1};

  BOOST_TEST_REQUIRE(w.run(files, "-n 6 -q -f gltf --duration 3 -o " + w.file("gltf")) == 0);
  BOOST_TEST(files_in(w.file("gltf")) == (std::set<std::string>{"morph.gltf", "morph.bin"}));
  BOOST_TEST(Workspace::read(w.file("gltf/morph.gltf")).find("\"uri\": \"morph.bin\"") != std::string::npos);
  check_gltf_asset(w.file("gltf/morph.gltf"), false, pair, times, 3);
  validate(w, w.file("gltf/morph.gltf"));

  BOOST_TEST_REQUIRE(w.run(files, "-n 6 -q -f glb -o " + w.file("glb")) == 0);
  BOOST_TEST(files_in(w.file("glb")) == (std::set<std::string>{"morph.glb"}));
  BOOST_TEST(Workspace::read(w.file("glb/morph.glb")).substr(0, 4) == "glTF");
  check_gltf_asset(w.file("glb/morph.glb"), true, pair, times, 2);
  validate(w, w.file("glb/morph.glb"));

  // The validator does fail on a broken asset (a morph target whose accessor min is wrong).
  std::string text = Workspace::read(w.file("gltf/morph.gltf"));
  const std::size_t min = text.find("\"min\"", text.find("\"bufferView\": 3"));
  BOOST_TEST_REQUIRE(min != std::string::npos);
  const std::size_t first = text.find('[', min) + 1;
  text.replace(first, text.find(',', first) - first, " -1000.0");
  std::ofstream(w.file("gltf/broken.gltf")) << text;
  BOOST_TEST(w.shell(std::string(NODE_EXECUTABLE) + " " + GLTF_VALIDATOR + " " + w.file("gltf/broken.gltf")) == 1);
}

BOOST_AUTO_TEST_CASE(gltf_at_the_limits_is_finite_and_valid)
{
  const Workspace w;
  // Coordinates at the limit for glTF (1e30), extrapolated as far as allowed: every float finite.
  IM::Pose_pair large = IM::random_bent_polygon(20, 9);
  for(auto* pose : {&large.source, &large.target})
    for(auto& p : *pose)
      for(double& c : p) c *= 1e29;
  const Pair_files files = w.write_pair(large, "large");
  std::string errors;
  BOOST_TEST_REQUIRE(w.run(files, "-q -f glb --extrapolate --times -1000,0,1,1000 -o " + w.file("large"), &errors) == 0,
                     errors);
  validate(w, w.file("large/morph.glb"));
  // The most frames and the longest and shortest durations: key times finite and increasing as floats.
  const Pair_files small = w.write_pair(IM::random_bent_polygon(8, 2), "small");
  for(const std::string duration : {"1e6", "0.001"}) {
    BOOST_TEST_REQUIRE(w.run(small, "-q -f gltf -n 1024 --overwrite --duration " + duration + " -o " + w.file("long"),
                             &errors) == 0, errors);
    validate(w, w.file("long/morph.gltf"));
  }
}

BOOST_AUTO_TEST_CASE(gltf_files_never_overwrite_an_input)
{
  const Workspace w;
  const Pair_files files = w.write_pair(IM::sine_strip(10), "strip");
  fs::create_directories(w.file("out"));
  fs::create_hard_link(files.source, w.file("out/morph.bin"));  // the same file under the name of the buffer
  const std::string before = Workspace::read(files.source);
  std::string errors;
  BOOST_TEST(w.run(files, "-q -f gltf -o " + w.file("out"), &errors) == 1);
  BOOST_TEST(errors.find("error: ") == 0u, errors);
  BOOST_TEST(errors.find("overwrite an input") != std::string::npos, errors);
  BOOST_TEST(Workspace::read(files.source) == before);
  BOOST_TEST(!fs::exists(w.file("out/morph.gltf")));
}

BOOST_AUTO_TEST_CASE(progress_plain_lines_without_a_terminal_nothing_when_quiet)
{
  const Workspace w;
  const Pair_files files = w.write_pair(IM::sine_strip(10), "strip");
  std::string errors;
  BOOST_TEST(w.run(files, "-n 5 -q -f none", &errors) == 0);
  BOOST_TEST(errors.empty(), errors);

  BOOST_TEST(w.run(files, "-n 5 -j 2 -f none", &errors) == 0);  // stderr is a file here
  std::multiset<std::string> lines;
  std::istringstream stream(errors);
  for(std::string line; std::getline(stream, line);) lines.insert(line);
  BOOST_TEST((lines == std::multiset<std::string>{"frame 1/5 done", "frame 2/5 done", "frame 3/5 done",
                                                  "frame 4/5 done", "frame 5/5 done"}), errors);
  BOOST_TEST(errors.find('\r') == std::string::npos);

  // On a terminal (util-linux's script gives the tool one): a bar redrawn in place, no plain lines.
  BOOST_TEST_REQUIRE(w.shell("command -v script") == 0, "util-linux's script is missing");
  const std::string command = std::string(ISOMETRIC_MORPH_TOOL) + " " + files.source + " " + files.target + " -n 5 -f none";
  BOOST_TEST(w.shell("script -qec '" + command + "' /dev/null") == 0);
  const std::string terminal = Workspace::read(w.file("stdout.txt"));
  BOOST_TEST(terminal.find("\r[") != std::string::npos, terminal);
  BOOST_TEST(terminal.find("5/5 frames") != std::string::npos, terminal);
  BOOST_TEST(terminal.find("left") != std::string::npos, terminal);
  BOOST_TEST(terminal.find("frame 1/5 done") == std::string::npos, terminal);
  BOOST_TEST(w.shell("script -qec '" + command + " -q' /dev/null") == 0);
  BOOST_TEST(Workspace::read(w.file("stdout.txt")).find("frames") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(extrapolation_only_when_asked_and_exact_where_the_line_is_isometric)
{
  const Workspace w;
  // Isometric poses (the strip on sin x and on -sin x): every edge keeps its length along the whole line.
  const IM::Pose_pair strip = IM::sine_strip(30);
  const Pair_files files = w.write_pair(strip, "strip");
  std::string errors;
  BOOST_TEST(w.run(files, "-f none --times 0,1.5", &errors) == 2);
  BOOST_TEST(errors.find("error: ") == 0u, errors);
  BOOST_TEST(errors.find("--extrapolate") != std::string::npos, errors);
  BOOST_TEST(w.run(files, "-f none --times -0.5", &errors) == 2);

  const std::vector<double> times = {-0.5, 1.5, 3};
  BOOST_TEST_REQUIRE(w.run(files, "-q --extrapolate --times -0.5,1.5,3 -o " + w.file("x")) == 0);
  const std::vector<Points> expected = expected_frames(strip, times);
  Surface_mesh source;
  IM::make_mesh(strip.source, strip.triangles, source);
  for(std::size_t k = 0; k < times.size(); ++k) {
    const Soup soup = read_soup(w.file("x/" + frame_name(k, "off")));
    BOOST_TEST(max_difference(soup.points, expected[k]) <= 1e-12 * diagonal(strip.source));
    // Every edge has its source length: the frame is an isometric pose.
    Surface_mesh frame;
    IM::make_mesh(soup.points, strip.triangles, frame);
    for(auto e : edges(source)) {
      const double l0 = std::sqrt(CGAL::squared_distance(source.point(source.vertex(e, 0)), source.point(source.vertex(e, 1))));
      const double l = std::sqrt(CGAL::squared_distance(frame.point(frame.vertex(e, 0)), frame.point(frame.vertex(e, 1))));
      BOOST_TEST(std::abs(l - l0) <= 1e-10 * l0, "t = " << times[k]);
    }
  }

  // A rigid motion extrapolates to a rigid motion: the frame is the source moved rigidly.
  IM::Pose_pair rigid = strip;
  const Eigen::AngleAxisd turn(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  rigid.target.clear();
  for(const auto& p : rigid.source) {
    const Eigen::Vector3d q = turn * Eigen::Vector3d(p[0], p[1], p[2]) + Eigen::Vector3d(0.5, -1, 2);
    rigid.target.push_back({q.x(), q.y(), q.z()});
  }
  const Pair_files rigid_files = w.write_pair(rigid, "rigid");
  BOOST_TEST_REQUIRE(w.run(rigid_files, "-q --extrapolate --times -1,2.5 -o " + w.file("rigid")) == 0);
  for(std::size_t k = 0; k < 2; ++k) {
    Pose_mesh pm(rigid.source, read_soup(w.file("rigid/" + frame_name(k, "off"))).points, rigid.triangles);
    BOOST_TEST(rigid_alignment_residual(pm.mesh, pm.mesh.points(), pm.target) <= 1e-12 * diagonal(rigid.source));
  }
}

BOOST_AUTO_TEST_CASE(extrapolation_that_leaves_the_space_of_triangles_is_refused)
{
  const Workspace w;
  // One triangle, equilateral in the source; its third edge grows from 1 to 1.9 in the target.
  IM::Pose_pair triangle;
  triangle.source = {{0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(0.75), 0}};
  triangle.target = {{0, 0, 0}, {1.9, 0, 0}, {0.95, std::sqrt(1 - 0.95 * 0.95), 0}};
  triangle.triangles = {{0, 1, 2}};
  const Pair_files files = w.write_pair(triangle, "triangle");
  std::string errors;
  BOOST_TEST(w.run(files, "-f none -q --extrapolate --times 1.05", &errors) == 0, errors);  // 1, 1, 1.945
  // At t = 2 the lengths are 1, 1, 2.8: all positive, but no triangle.
  BOOST_TEST(w.run(files, "-f none --extrapolate --times 2", &errors) == 1);
  BOOST_TEST(errors.find("error: ") == 0u, errors);
  BOOST_TEST(errors.find("triangle inequality") != std::string::npos, errors);
  // At t = -2 the third length is 1 - 2 * 0.9 < 0.
  BOOST_TEST(w.run(files, "-f none --extrapolate --times -2", &errors) == 1);
  BOOST_TEST(errors.find("not positive") != std::string::npos, errors);
}

BOOST_AUTO_TEST_CASE(check_intersections_reports_each_frame)
{
  const Workspace w;
  // A plate of three panels folded twice the same way by 150 degrees: the third panel cuts through the first.
  // Halfway (75 degrees twice) the panels are apart, as in the flat source.
  const IM::Pose_pair plate = IM::folded_plate(6, 1, {2, 4}, {0, 0}, {150 * CGAL_PI / 180, 150 * CGAL_PI / 180});
  const Pair_files files = w.write_pair(plate, "plate");
  BOOST_TEST_REQUIRE(w.run(files, "-q -f none -n 3 --check-intersections --metrics " + w.file("m.json")) == 0);
  std::vector<bool> intersects;
  const boost::property_tree::ptree m_metrics = read_json(w.file("m.json"));  // alive through the loop
  for(const auto& frame : m_metrics.get_child("frames"))
    intersects.push_back(frame.second.get<bool>("self_intersects"));
  BOOST_TEST((intersects == std::vector<bool>{false, false, true}));
  BOOST_TEST(w.run(files, "-f none -n 3 --check-intersections") == 0);
  BOOST_TEST(Workspace::read(w.file("stdout.txt")).find("1 of 3 frames self-intersect") != std::string::npos);

  // The strip never does; without the option the metrics say nothing about it.
  const Pair_files strip = w.write_pair(IM::sine_strip(30), "strip");
  BOOST_TEST_REQUIRE(w.run(strip, "-q -f none -n 5 --check-intersections --metrics " + w.file("s.json")) == 0);
  std::size_t frames = 0;
  const boost::property_tree::ptree s_metrics = read_json(w.file("s.json"));  // alive through the loop
  for(const auto& frame : s_metrics.get_child("frames")) {
    BOOST_TEST(frame.second.get<bool>("self_intersects") == false);
    ++frames;
  }
  BOOST_TEST(frames == 5u);
  BOOST_TEST_REQUIRE(w.run(strip, "-q -f none -n 2 --metrics " + w.file("n.json")) == 0);
  const boost::property_tree::ptree n_metrics = read_json(w.file("n.json"));  // alive through the loop
  for(const auto& frame : n_metrics.get_child("frames"))
    BOOST_TEST(!frame.second.get_child_optional("self_intersects"));
}

BOOST_AUTO_TEST_CASE(format_usage_errors_exit_with_2)
{
  const Workspace w;
  const Pair_files files = w.write_pair(IM::sine_strip(10), "strip");
  std::string errors;
  for(const std::string bad : {"-f stl", "-f PLY", "-f", "--ascii", "-f obj --ascii", "-f glb --duration 0",
                               "-f gltf --duration -1", "-f gltf --duration x", "-f off --duration 2"}) {
    BOOST_TEST(w.run(files, "-o " + w.file("never") + " " + bad, &errors) == 2, bad);
    BOOST_TEST(errors.find("error: ") == 0u, bad << ": " << errors);
  }
  BOOST_TEST(w.run(files, "-f stl", &errors) == 2);
  BOOST_TEST(errors.find("off, obj, ply, gltf, glb or none") != std::string::npos, errors);
  BOOST_TEST(!fs::exists(w.file("never")));

  // The message for an unknown method names every method.
  BOOST_TEST(w.run(files, "-m nonsense", &errors) == 2);
  for(const char* method : {"polygon", "tree", "average", "exponential", "least-squares", "refined", "auto"})
    BOOST_TEST(errors.find(method) != std::string::npos, method << ": " << errors);

  // --help shows every option.
  BOOST_TEST(w.shell(std::string(ISOMETRIC_MORPH_TOOL) + " --help") == 0);
  const std::string help = Workspace::read(w.file("stdout.txt"));
  for(const char* option : {"--method", "--budget", "--iterations", "--frames", "--times",
                            "--extrapolate", "--output", "--format", "--ascii", "--duration", "--metrics",
                            "--check-intersections", "--threads", "--quiet", "--help", "--version", "example"})
    BOOST_TEST(help.find(option) != std::string::npos, option);
}
