// The tool on bad input, run as a user runs it: exit code 1 (bad input) or 2 (usage), one line
// "error: ..." on stderr that names the file and the problem, and no output left behind.
#define BOOST_TEST_MODULE tool_bad_input
#include <boost/test/unit_test.hpp>

#include "tool_workspace.h"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// Two triangles over the hinge 1-2, flat in the source and folded in the target.
const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n1 1 0\n", folded_vertices = "0 0 0\n1 0 0\n0 1 0\n0.5 0.5 0.7\n";
const std::string header = "OFF\n4 2 0\n", faces = "3 0 1 2\n3 1 3 2\n";

struct Workspace : test::Tool_workspace
{
  Workspace() : Tool_workspace("bad_input_test")
  {
    write("source.off", header + vertices + faces);
    write("target.off", header + folded_vertices + faces);
  }

  // Runs the tool on `source` and `target` with frames and metrics requested and checks the failure: the exit
  // code, one error line containing every one of `parts`, and neither frames nor metrics nor temporary files.
  void expect_failure(const std::string& source, const std::string& target, const std::string& options, int code,
                      const std::vector<std::string>& parts) const
  {
    const std::string what = source + " " + target + " " + options;
    std::string errors;
    const int status = run(source + " " + target + " -n 3 -o " + file("out") + " --metrics " + file("m.json") + " " +
                             options, errors);
    BOOST_TEST(status == code, what << ": exit code " << status << ", stderr " << errors);
    BOOST_TEST(errors.rfind("error: ", 0) == 0u, what << ": " << errors);
    const std::size_t lines = std::count(errors.begin(), errors.end(), '\n');
    // Usage errors add a hint line "(try isometric-morph --help)".
    BOOST_TEST(lines == (code == 2 ? 2u : 1u), what << ": " << errors);
    for(const std::string& part : parts)
      BOOST_TEST(errors.find(part) != std::string::npos, what << ": '" << errors << "' lacks '" << part << "'");
    BOOST_TEST(!fs::exists(file("out")), what << ": left an output folder");
    BOOST_TEST(!fs::exists(file("m.json")), what << ": left a metrics file");
    for(const auto& entry : fs::recursive_directory_iterator(dir))
      BOOST_TEST((entry.path().string().find("partial") == std::string::npos &&
                  entry.path().string().find("staging") == std::string::npos), what << ": left " << entry.path());
  }

  // A bad source file (against the good target): exit code 1 and the file's name in the message.
  void expect_bad_source(const std::string& name, const std::string& bytes, const std::vector<std::string>& parts) const
  {
    std::vector<std::string> with_name = parts;
    with_name.push_back(name);
    expect_failure(write(name, bytes), file("target.off"), "", 1, with_name);
  }
};

} // namespace

BOOST_AUTO_TEST_CASE(the_good_pair_works)
{
  const Workspace w;
  std::string errors;
  BOOST_TEST(w.run(w.file("source.off") + " " + w.file("target.off") + " -q -n 3 -o " + w.file("out"), errors) == 0, errors);
  BOOST_TEST(fs::exists(w.file("out/frame_0002.off")));
}

BOOST_AUTO_TEST_CASE(files_that_cannot_be_read)
{
  const Workspace w;
  w.expect_failure(w.file("missing.off"), w.file("target.off"), "", 1, {"missing.off", "no such file"});
  w.expect_failure(w.file("source.off"), w.file("missing.off"), "", 1, {"missing.off", "no such file"});
  fs::create_directories(w.file("folder.off"));
  w.expect_failure(w.file("folder.off"), w.file("target.off"), "", 1, {"folder.off", "not a regular file"});
  w.expect_bad_source("empty.off", "", {"is empty"});
  w.expect_bad_source("empty.ply", "", {"is empty"});
  w.expect_bad_source("mesh.xyz", header + vertices + faces, {"unknown extension"});
  w.expect_bad_source("truncated.off", header + "0 0 0\n1 0 0\n", {"truncated", "2 of the 4 vertices"});
  w.expect_bad_source("cut.off", header + vertices + "3 0 1 2\n3 1", {"line 8", "face 1 announces 3 corners"});
  // Random bytes under each extension.
  std::mt19937 random(11);
  for(const std::string extension : {".off", ".obj", ".ply", ".stl"}) {
    std::string bytes(300, '\0');
    for(char& c : bytes) c = char(random() % 256);
    w.expect_bad_source("random" + extension, bytes, {});
  }
  w.expect_bad_source("random_text.off", "OFF\n3 1 0\n1 7 x -2\n", {"line 3", "vertex 0", "'x'"});
}

BOOST_AUTO_TEST_CASE(files_that_are_not_manifold_triangle_meshes)
{
  const Workspace w;
  w.expect_bad_source("quad.off", "OFF\n4 1 0\n" + vertices + "4 0 1 3 1\n", {"face 0 uses vertex 1 twice"});
  w.expect_bad_source("book.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n",
                      {"edge between vertices 0 and 1 belongs to 3 faces", "non-manifold edge"});
  w.expect_bad_source("bowtie.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 1\n3 0 1 2\n3 0 3 4\n",
                      {"vertex 0 is non-manifold"});
  w.expect_bad_source("flipped.off", header + vertices + "3 0 1 2\n3 1 2 3\n", {"faces 0 and 1", "inconsistent"});
  w.expect_bad_source("nan.off", header + "0 0 0\nnan 0 0\n0 1 0\n1 1 0\n" + faces, {"line 4", "'nan' is not a finite number"});
  w.expect_bad_source("inf.off", header + "0 0 0\n1 0 0\n0 inf 0\n1 1 0\n" + faces, {"line 5", "'inf'"});
  w.expect_bad_source("overflow.off", header + "0 0 0\n1 0 0\n0 1 0\n1e999 1 0\n" + faces, {"line 6", "'1e999'"});
  w.expect_bad_source("range.off", header + vertices + "3 0 1 2\n3 1 4 2\n", {"line 8", "refers to vertex 4"});
  w.expect_bad_source("nofaces.off", "OFF\n4 0 0\n" + vertices, {"no faces"});
  w.expect_bad_source("lonely.off", "OFF\n5 2 0\n" + vertices + "2 2 2\n" + faces, {"vertex 4 belongs to no face"});
  // NaN in a binary PLY (which CGAL reads): refused by the soup check.
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const float coordinates[9] = {0, 0, 0, std::numeric_limits<float>::quiet_NaN(), 0, 0, 0, 1, 0};
  ply.append(reinterpret_cast<const char*>(coordinates), sizeof coordinates);
  const std::int32_t corners[3] = {0, 1, 2};
  ply += char(3);
  ply.append(reinterpret_cast<const char*>(corners), sizeof corners);
  w.expect_bad_source("nan.ply", ply, {"vertex 1 has a coordinate that is not finite"});
}

BOOST_AUTO_TEST_CASE(pairs_that_do_not_match_or_are_degenerate)
{
  const Workspace w;
  const std::string source = w.file("source.off"), target = w.file("target.off");
  const std::string five = w.write("five.off", "OFF\n5 3 0\n" + vertices + "2 2 0\n" + faces + "3 3 4 2\n");
  w.expect_failure(source, five, "", 1, {"source.off", "five.off", "the source has 4 vertices and the target 5"});
  const std::string diagonal = w.write("diagonal.off", header + folded_vertices + "3 0 1 3\n3 0 3 2\n");
  w.expect_failure(source, diagonal, "", 1, {"diagonal.off", "differ at face 0 (vertices 0, 1, 2)", "(vertices 0, 1, 3) in the target"});
  // STL welds its corners by position in the order of first use: facets that start at another corner give
  // another vertex order than the OFF source's, and the message says why.
  const std::string stl = w.write("folded.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 0 1 0\n"
                                               "vertex 0 0 0\nendloop\nendfacet\nfacet normal 0 0 1\nouter loop\n"
                                               "vertex 1 0 0\nvertex 0.5 0.5 0.7\nvertex 0 1 0\nendloop\nendfacet\n"
                                               "endsolid s\n");
  w.expect_failure(source, stl, "", 1, {"source.off", "folded.stl", "differ at face 1",
                                        "'" + stl + "' is STL, which stores no shared vertices",
                                        "vertex order of '" + source + "'", "every pose in STL"});
  const std::string zero = w.write("zero.off", header + "0 0 0\n1 0 0\n1 0 0\n1 1 0\n" + faces);
  w.expect_failure(source, zero, "", 1, {"zero.off", "face 0 (vertices 0, 1, 2) is degenerate in the target"});
  const std::string line = w.write("line.off", header + "0 0 0\n1 0 0\n2 0 0\n1 1 0\n" + faces);
  for(const std::string method : {"auto", "polygon", "tree", "average", "exponential", "least-squares", "refined"})
    w.expect_failure(line, target, "-m " + method, 1, {"line.off", "face 0 (vertices 0, 1, 2) is degenerate in the source"});
  // Not a triangulated polygon for the polygon method; too few candidates for the exponential one.
  const std::string closed = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n";
  const std::string tetrahedron = w.write("tetrahedron.off", closed);
  w.expect_failure(tetrahedron, tetrahedron, "-m polygon", 1, {"tetrahedron.off", "not a triangulated polygon"});
  w.expect_failure(tetrahedron, tetrahedron, "-m exponential --budget 3", 1, {"tetrahedron.off", "budget of 3"});
}

BOOST_AUTO_TEST_CASE(coordinates_out_of_range_are_refused_by_every_method_naming_the_file)
{
  const Workspace w;
  const std::string huge = w.write("huge.off", header + "0 0 0\n1e200 0 0\n0 1e200 0\n1e200 1e200 0\n" + faces);
  const std::string tiny = w.write("tiny.off", header + "0 0 0\n1e-200 0 0\n0 1e-200 0\n1e-200 1e-200 0\n" + faces);
  for(const std::string method : {"polygon", "tree", "average", "exponential", "least-squares", "refined",
                                  "gauss-newton", "auto", "linear", "deformation-gradient"}) {
    w.expect_failure(huge, w.file("target.off"), "-m " + method, 1,
                     {huge + " -> ", "vertex 1 of the source has a coordinate larger than 1e+60", "scale the input"});
    w.expect_failure(w.file("source.off"), tiny, "-m " + method, 1,
                     {tiny, "long in the target, shorter than 1e-60", "would underflow"});
  }
}

BOOST_AUTO_TEST_CASE(options_that_are_wrong)
{
  const Workspace w;
  const std::string source = w.file("source.off"), target = w.file("target.off");
  const std::vector<std::pair<std::string, std::string> > cases = {
    {"-n abc", "'abc'"}, {"-n 0", "'0'"}, {"-n -4", "'-4'"}, {"-n 1", "at least 2"}, {"-n 3.5", "'3.5'"},
    {"-n nan", "'nan'"}, {"-n inf", "'inf'"}, {"-n 1e400", "'1e400'"}, {"-n 7x", "'7x'"}, {"-n ''", "''"},
    {"--budget -1", "'-1'"}, {"--budget zero", "'zero'"}, {"--iterations -1", "'-1'"}, {"-j 0", "'0'"},
    {"-j two", "'two'"}, {"--normal-weight 1", "unknown option"},
    {"--times 0,1.5", "[0, 1]"}, {"--times ,", "--times"}, {"--times 0,nan", "'nan'"},
    {"-m fastest", "unknown method 'fastest'"}, {"-f gif", "unknown format 'gif'"}, {"--frames", "needs a value"},
    {"--what", "unknown option '--what'"}, {"-n 3 --times 0,1", "not both"}};
  for(const auto& c : cases) w.expect_failure(source, target, c.first, 2, {c.second});
  std::string errors;
  BOOST_TEST(w.run(source, errors) == 2);
  BOOST_TEST(errors.find("got 1 file name") != std::string::npos, errors);
}

BOOST_AUTO_TEST_CASE(outputs_that_cannot_be_written)
{
  const Workspace w;
  const std::string pair = w.file("source.off") + " " + w.file("target.off") + " -n 3 -q";
  const std::string regular = w.write("regular_file", "not a folder\n");
  std::string errors;
  // The output folder is an existing regular file, or below one (root cannot write there either).
  for(const std::string& out : {regular, regular + "/frames"}) {
    BOOST_TEST(w.run(pair + " -o " + out, errors) == 1, out);
    BOOST_TEST(errors.rfind("error: cannot create the output folder '" + out + "'", 0) == 0u, errors);
    BOOST_TEST(std::count(errors.begin(), errors.end(), '\n') == 1);
    BOOST_TEST(Workspace::read(regular) == "not a folder\n");
  }
  // The metrics file below a regular file: refused before any frame is written.
  BOOST_TEST(w.run(pair + " -o " + w.file("out") + " --metrics " + regular + "/m.json", errors) == 1);
  BOOST_TEST(errors.rfind("error: cannot write the metrics file '" + regular + "/m.json'", 0) == 0u, errors);
  BOOST_TEST(!fs::exists(w.file("out")));
  // The metrics file is a folder: the rename fails; nothing partial is left.
  fs::create_directories(w.file("metrics_folder/inside"));
  BOOST_TEST(w.run(pair + " -f none --metrics " + w.file("metrics_folder"), errors) == 1);
  BOOST_TEST(errors.rfind("error: ", 0) == 0u, errors);
  BOOST_TEST(errors.find("metrics_folder") != std::string::npos, errors);
  for(const auto& entry : fs::recursive_directory_iterator(w.dir))
    BOOST_TEST(entry.path().string().find("partial") == std::string::npos, entry.path());
}

BOOST_AUTO_TEST_CASE(two_runs_write_identical_bytes)
{
  const Workspace w;
  const std::string pair = w.file("source.off") + " " + w.file("target.off") + " -n 5 -q";
  for(const std::string method : {"polygon", "refined", "exponential"}) {
    std::string errors;
    BOOST_TEST(w.run(pair + " -m " + method + " -o " + w.file("a") + " --metrics " + w.file("a.json"), errors) == 0, errors);
    BOOST_TEST(w.run(pair + " -m " + method + " -j 3 -o " + w.file("b") + " --metrics " + w.file("b.json"), errors) == 0, errors);
    for(int k = 0; k < 5; ++k) {
      const std::string name = "/frame_000" + std::to_string(k) + ".off";
      BOOST_TEST(Workspace::read(w.file("a") + name).size() > 0u);
      BOOST_TEST(Workspace::read(w.file("a") + name) == Workspace::read(w.file("b") + name), method << name);
    }
    fs::remove_all(w.file("a"));
    fs::remove_all(w.file("b"));
  }
}
