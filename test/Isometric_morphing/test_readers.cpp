// The mesh readers of the tool (src/pose_pair_io.h, src/mesh_readers/): every valid file of OFF (ASCII and its
// variants, binary), OBJ, PLY (ASCII, binary little and big endian) and STL (ASCII, binary) is read exactly,
// compared with what wrote it (CGAL's writers, or bytes written here); everything else is refused with one
// message that names the file, what is wrong and where; a header's counts cost no memory beyond the file's size.
#define BOOST_TEST_MODULE readers
#include <boost/test/unit_test.hpp>

#include "test_support.h"
#include "../../src/pose_pair_io.h"

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <sys/resource.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace test;
namespace fs = std::filesystem;
using isometric_morph_io::Soup;

namespace {

typedef std::vector<std::vector<std::size_t> > Polygons;

// A folded plate: a valid manifold triangle mesh with coordinates that need all 17 digits.
struct Reference_soup
{
  std::vector<Point> points;
  Polygons polygons;
  Reference_soup()
  {
    const IM::Pose_pair pair = IM::folded_plate(4, 3, {2}, {0.3}, {1.1});
    for(const auto& p : pair.target) points.emplace_back(p[0] + 1.0 / 3, p[1] - 2.0 / 7, p[2] * std::sqrt(2.0));
    for(const auto& t : pair.triangles) polygons.push_back({t[0], t[1], t[2]});
  }
};

std::string file_bytes(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

Soup read(const std::string& bytes, const std::string& format)
{
  return isometric_morph_io::read_soup(bytes, format, "x." + format);
}

// The soup read from `bytes` has exactly these points (after `round`) and polygons.
template <class Round>
void expect_same(const Soup& soup, const Reference_soup& reference, Round round, const std::string& what)
{
  BOOST_TEST_REQUIRE(soup.points.size() == reference.points.size(), what);
  for(std::size_t i = 0; i < soup.points.size(); ++i)
    for(int k = 0; k < 3; ++k)
      BOOST_TEST(soup.points[i][k] == round(reference.points[i][k]), what << " vertex " << i);
  BOOST_TEST((soup.polygons == reference.polygons), what);
}
// The same for STL, which numbers vertices in the order the facets first use them: the same corners.
template <class Round>
void expect_same_corners(const Soup& soup, const Reference_soup& reference, Round round, const std::string& what)
{
  BOOST_TEST_REQUIRE(soup.points.size() == reference.points.size(), what);
  BOOST_TEST_REQUIRE(soup.polygons.size() == reference.polygons.size(), what);
  for(std::size_t f = 0; f < soup.polygons.size(); ++f)
    for(std::size_t k = 0; k < 3; ++k)
      for(int c = 0; c < 3; ++c)
        BOOST_TEST(soup.points[soup.polygons[f][k]][c] == round(reference.points[reference.polygons[f][k]][c]),
                   what << " face " << f);
}
double exact(double x) { return x; }
double to_float(double x) { return double(float(x)); }

// Reading `bytes` as `format` throws a message with "'x.format'" and every one of `parts`.
void expect_refused(const std::string& bytes, const std::string& format, const std::vector<std::string>& parts)
{
  try {
    isometric_morph_io::mesh_from_soup(read(bytes, format), "x." + format);
    BOOST_ERROR("no error for the " << format << " file " << bytes.substr(0, 200));
  } catch(const std::runtime_error& e) {
    const std::string message = e.what();
    BOOST_TEST(message.find("'x." + format + "'") != std::string::npos, message);
    for(const std::string& part : parts)
      BOOST_TEST(message.find(part) != std::string::npos, "'" << message << "' lacks '" << part << "'");
  }
}

// Big- or little-endian bytes of a value.
template <class T>
std::string bytes_of(T value, bool big_endian)
{
  std::string b(sizeof value, '\0');
  std::memcpy(&b[0], &value, sizeof value);
  const std::uint16_t one = 1;
  if(big_endian == (*reinterpret_cast<const char*>(&one) == 1)) std::reverse(b.begin(), b.end());
  return b;
}

// A binary OFF of `soup`: vertices as floats, each face with a colour of `colors` floats after their count
// (Geomview's layout), or with `colors` floats and no count when `counted` is false (PMP's layout when
// big-endian without colours, OpenMesh's when little-endian).
std::string binary_off(const Reference_soup& soup, int colors, const std::string& keyword = "OFF BINARY\n",
                       bool big_endian = true, bool counted = true)
{
  std::string b = keyword + bytes_of<std::int32_t>(std::int32_t(soup.points.size()), big_endian) +
                  bytes_of<std::int32_t>(std::int32_t(soup.polygons.size()), big_endian) +
                  bytes_of<std::int32_t>(0, big_endian);
  for(const Point& p : soup.points)
    for(int k = 0; k < 3; ++k) b += bytes_of(float(p[k]), big_endian);
  for(const auto& polygon : soup.polygons) {
    b += bytes_of<std::int32_t>(3, big_endian);
    for(std::size_t v : polygon) b += bytes_of<std::int32_t>(std::int32_t(v), big_endian);
    if(counted) b += bytes_of<std::int32_t>(colors, big_endian);
    for(int c = 0; c < colors; ++c) b += bytes_of(0.5f, big_endian);
  }
  return b;
}

std::string ascii_off(const Reference_soup& soup)
{
  std::ostringstream out;
  out.precision(17);
  out << "OFF\n" << soup.points.size() << " " << soup.polygons.size() << " 0\n";
  for(const Point& p : soup.points) out << p << "\n";
  for(const auto& polygon : soup.polygons) out << "3 " << polygon[0] << " " << polygon[1] << " " << polygon[2] << "\n";
  return out.str();
}

const std::string square_off = "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0.5\n3 0 1 2\n3 1 3 2\n";
const std::string square_obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0.5\nf 1 2 3\nf 2 4 3\n";
const std::string ply_header = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                               "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";
const std::string ply_body = "0 0 0\n1 0 0\n0 1 0\n1 1 0.5\n3 0 1 2\n3 1 3 2\n";
const Polygons square_polygons = {{0, 1, 2}, {1, 3, 2}};

// The square read from `bytes` as `format`: 4 points, the two faces of square_polygons.
void expect_square(const std::string& bytes, const std::string& format, const std::string& what)
{
  Soup soup;
  try {
    soup = read(bytes, format);
  } catch(const std::runtime_error& e) {
    BOOST_ERROR(what << ": " << e.what());
    return;
  }
  BOOST_TEST_REQUIRE(soup.points.size() == 4u, what);
  BOOST_TEST((soup.polygons == square_polygons), what);
  BOOST_TEST(soup.points[3].z() == 0.5, what);
  BOOST_TEST(soup.points[1].x() == 1.0, what);
}

std::size_t peak_memory_kb()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return std::size_t(usage.ru_maxrss);
}

} // namespace

// ---------------------------------------------------------------------------------------------------------
// Valid files are read exactly

BOOST_AUTO_TEST_CASE(files_written_by_cgal_read_back_exactly)
{
  const Reference_soup reference;
  const fs::path folder = fs::temp_directory_path() / ("im_readers_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  const auto precision = CGAL::parameters::stream_precision(17);
  auto path = [&](const std::string& name) { return (folder / name).string(); };
  BOOST_REQUIRE(CGAL::IO::write_OFF(path("a.off"), reference.points, reference.polygons, precision));
  BOOST_REQUIRE(CGAL::IO::write_OBJ(path("a.obj"), reference.points, reference.polygons, precision));
  BOOST_REQUIRE(CGAL::IO::write_PLY(path("ascii.ply"), reference.points, reference.polygons,
                                    CGAL::parameters::use_binary_mode(false).stream_precision(17)));
  BOOST_REQUIRE(CGAL::IO::write_PLY(path("binary.ply"), reference.points, reference.polygons,
                                    CGAL::parameters::use_binary_mode(true)));
  BOOST_REQUIRE(CGAL::IO::write_STL(path("ascii.stl"), reference.points, reference.polygons,
                                    CGAL::parameters::use_binary_mode(false).stream_precision(17)));
  BOOST_REQUIRE(CGAL::IO::write_STL(path("binary.stl"), reference.points, reference.polygons,
                                    CGAL::parameters::use_binary_mode(true)));
  expect_same(read(file_bytes(path("a.off")), "off"), reference, exact, "OFF");
  expect_same(read(file_bytes(path("a.obj")), "obj"), reference, exact, "OBJ");
  expect_same(read(file_bytes(path("ascii.ply")), "ply"), reference, exact, "ASCII PLY");
  expect_same(read(file_bytes(path("binary.ply")), "ply"), reference, exact, "binary PLY");
  expect_same_corners(read(file_bytes(path("ascii.stl")), "stl"), reference, exact, "ASCII STL");
  expect_same_corners(read(file_bytes(path("binary.stl")), "stl"), reference, to_float, "binary STL");
  // The files themselves, by extension, through the tool's path to a mesh.
  for(const std::string name : {"a.off", "a.obj", "ascii.ply", "binary.ply", "ascii.stl", "binary.stl"}) {
    const isometric_morph_io::Mesh mesh = isometric_morph_io::read_mesh(path(name));
    BOOST_TEST(num_vertices(mesh) == reference.points.size(), name);
    BOOST_TEST(num_faces(mesh) == reference.polygons.size(), name);
  }
  fs::remove_all(folder);
  // Binary OFF (Geomview's layout), without and with face colours, and a binary PLY in big endian.
  expect_same(read(binary_off(reference, 0), "off"), reference, to_float, "binary OFF");
  expect_same(read(binary_off(reference, 4), "off"), reference, to_float, "binary OFF, RGBA faces");
  expect_same(read(binary_off(reference, 1), "off"), reference, to_float, "binary OFF, colour index");
  expect_same(read(ascii_off(reference), "off"), reference, exact, "ASCII OFF written here");
  std::string big = "ply\nformat binary_big_endian 1.0\nelement vertex " + std::to_string(reference.points.size()) +
                    "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
                    std::to_string(reference.polygons.size()) + "\nproperty list uchar uint vertex_indices\nend_header\n";
  for(const Point& p : reference.points)
    for(int k = 0; k < 3; ++k) big += bytes_of(p[k], true);
  for(const auto& polygon : reference.polygons) {
    big += char(3);
    for(std::size_t v : polygon) big += bytes_of(std::uint32_t(v), true);
  }
  expect_same(read(big, "ply"), reference, exact, "big-endian PLY");
}

BOOST_AUTO_TEST_CASE(every_variant_of_off_is_read)
{
  expect_square(square_off, "off", "plain");
  expect_square("# comment\nOFF 4 2 0\n0 0 0\n1 0 0 # x\n0 1 0\n\n1 1 0.5\n3 0 1 2 255 0 0\n3 1 3 2 1\n", "off",
                "comments, counts on the keyword line, face colours");
  expect_square("OFF\n4 2\n0 0 0\n1 0 0\n0 1 0\n1 1 0.5\n3 0 1 2\n3 1 3 2\n", "off", "without the edge count");
  expect_square("OFF\r\n4\t2\t0\r\n0\t0 0\r\n1 0 0\r\n0 1 0\r\n1 1 0.5\r\n3 0 1 2\r\n3\t1 3 2\r\n", "off", "CRLF and tabs");
  expect_square("COFF\n4 2 0\n0 0 0 1 1 1 1\n1 0 0 0.5 0.5 0.5 1\n0 1 0 255 0 0\n1 1 0.5 3\n3 0 1 2\n3 1 3 2\n",
                "off", "COFF");
  expect_square("NOFF\n4 2 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n1 1 0.5 0 0 1\n3 0 1 2\n3 1 3 2\n", "off", "NOFF");
  expect_square("STCNOFF\n4 2 0\n0 0 0 0 0 1 1 0 0 1 0 0\n1 0 0 0 0 1 1 0 0 1 1 0\n0 1 0 0 0 1 1 0 0 1 0 1\n"
                "1 1 0.5 0 0 1 1 0 0 1 1 1\n3 0 1 2\n3 1 3 2\n", "off", "STCNOFF");
  expect_square("4OFF\n4 2 0\n0 0 0 2\n2 0 0 2\n0 0.5 0 0.5\n2 2 1 2\n3 0 1 2\n3 1 3 2\n", "off", "4OFF (homogeneous)");
  expect_square("nOFF\n3\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0.5\n3 0 1 2\n3 1 3 2\n", "off", "nOFF of dimension 3");
  Reference_soup square;
  square.points = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(1, 1, 0.5)};
  square.polygons = square_polygons;
  expect_square(binary_off(square, 3), "off", "binary, RGB face colours");
  // The other layouts writers use, each read whole by one layout only.
  expect_square(binary_off(square, 0, "OFF BINARY\n", true, false), "off", "binary without colour counts (PMP)");
  expect_square(binary_off(square, 0, "OFF BINARY\n", false, false), "off", "binary little-endian (OpenMesh)");
  expect_square(binary_off(square, 3, "OFF BINARY\n", false, true), "off", "binary little-endian, colour counts");
  std::string normals = "NOFF BINARY\n" + bytes_of<std::int32_t>(4, true) + bytes_of<std::int32_t>(2, true) +
                        bytes_of<std::int32_t>(0, true);
  for(const Point& p : square.points)
    for(float c : {float(p.x()), float(p.y()), float(p.z()), 0.f, 0.f, 1.f}) normals += bytes_of(c, true);
  for(const auto& polygon : square_polygons) {
    normals += bytes_of<std::int32_t>(3, true);
    for(std::size_t v : polygon) normals += bytes_of(std::int32_t(v), true);
    normals += bytes_of<std::int32_t>(0, true);
  }
  expect_square(normals, "off", "binary NOFF");
}

BOOST_AUTO_TEST_CASE(every_form_of_obj_is_read)
{
  expect_square(square_obj, "obj", "plain");
  expect_square("v\t0 0 0\nv 1\t0\t0\nv 0 1 0\nv 1 1 0.5\nf\t1\t2\t3\nf 2 4 3\n", "obj", "tabs");
  expect_square("# c\nmtllib a.mtl\no plate\ng part\nv 0 0 0 1\nv 1 0 0 1 0 0\nv 0 1 0 0 1 0\nv 1 1 0.5\n"
                "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\nusemtl m\ns off\nf 1/1 2/2 3/3\nf 2/2/1 4/1/1 3/3/1\ncstype bspline\n",
                "obj", "w, colours, v/vt and v/vt/vn, other statements");
  expect_square("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nv 1 1 0.5\nf -3 -1 -2\n", "obj",
                "v//vn, negative indices relative to the vertices so far");
  expect_square("f 1 2 3\nf 2 4 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0.5\n", "obj", "faces before their vertices");
  expect_square("v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nv 1 1 0.5\r\nf 1 2 3\r\nf 2 4 3", "obj", "CRLF, no final newline");
}

BOOST_AUTO_TEST_CASE(every_form_of_ply_is_read)
{
  expect_square(ply_header + ply_body, "ply", "ascii");
  expect_square("ply\r\nformat ascii 1.0\r\ncomment made here\r\nobj_info x\r\nelement vertex 4\r\nproperty double z\r\n"
                "property uchar red\r\nproperty float y\r\nproperty float x\r\nelement face 2\r\n"
                "property list int short vertex_index\r\nproperty float quality\r\nelement edge 1\r\n"
                "property int vertex1\r\nproperty int vertex2\r\nend_header\r\n"
                "0 1 0 0\r\n0 2 0 1\r\n0 3 1 0\r\n0.5 4 1 1\r\n3 0 1 2 0.5\r\n3 1 3 2 1\r\n0 1\r\n",
                "ply", "properties in any order, vertex_index, other properties and elements");
  // Binary little endian with every integer type for the lists.
  for(const std::string& types : {std::string("uchar int"), std::string("char uint"), std::string("ushort short"),
                                  std::string("int uchar"), std::string("uint ushort")}) {
    std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 2\nproperty list " + types + " vertex_indices\nend_header\n";
    for(float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 1.f, 1.f, 0.5f}) ply += bytes_of(c, false);
    std::istringstream names(types);
    std::string count_type, index_type;
    names >> count_type >> index_type;
    auto integer = [&](const std::string& type, int v) {
      if(type == "uchar" || type == "char") return std::string(1, char(v));
      if(type == "ushort" || type == "short") return bytes_of(std::int16_t(v), false);
      return bytes_of(std::int32_t(v), false);
    };
    for(const auto& polygon : square_polygons) {
      ply += integer(count_type, 3);
      for(std::size_t v : polygon) ply += integer(index_type, int(v));
    }
    expect_square(ply, "ply", "binary, list " + types);
  }
}

BOOST_AUTO_TEST_CASE(every_form_of_stl_is_read)
{
  const std::string facets =
    "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
    "  FACET NORMAL 0 0 1\n\tOUTER LOOP\n vertex 1 0 0\n vertex 1 1 0.5\n vertex 0 1 0\n ENDLOOP\nENDFACET\n";
  expect_square("solid square\n" + facets + "endsolid square\n", "stl", "ascii, any case and indentation");
  const std::size_t second = facets.find("  FACET");
  expect_square("solid a\n" + facets.substr(0, second) + "endsolid a\nsolid b\n" + facets.substr(second) + "endsolid\n",
                "stl", "two solids");
  // Binary, with a header that starts with "solid" (as many exporters write).
  std::string binary = "solid binary header";
  binary.resize(80, ' ');
  binary += bytes_of<std::uint32_t>(2, false);
  for(const std::vector<float>& corners : {std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0},
                                           std::vector<float>{1, 0, 0, 1, 1, 0.5, 0, 1, 0}}) {
    for(float n : {0.f, 0.f, 1.f}) binary += bytes_of(n, false);
    for(float c : corners) binary += bytes_of(c, false);
    binary += std::string(2, '\0');
  }
  expect_square(binary, "stl", "binary starting with solid");
  const Soup soup = read(binary, "stl");
  BOOST_TEST(soup.vertices_by_position);
}

BOOST_AUTO_TEST_CASE(the_shared_meshes_read_as_cgal_reads_them)
{
  const fs::path data = fs::path(ISOMETRIC_MORPHING_DATA_DIR);
  if(!fs::exists(data)) {
    std::cout << "skipped: the shared meshes are not in " << data << std::endl;
    return;
  }
  std::size_t files = 0;
  for(const auto& entry : fs::recursive_directory_iterator(data)) {
    const std::string extension = entry.path().extension().string();
    if(extension != ".obj" && extension != ".ply" && extension != ".off") continue;
    std::vector<Point> points;
    Polygons polygons;
    BOOST_REQUIRE(CGAL::IO::read_polygon_soup(entry.path().string(), points, polygons));
    const Soup soup = read(file_bytes(entry.path().string()), extension.substr(1));
    BOOST_TEST((soup.points == points), entry.path());
    BOOST_TEST((soup.polygons == polygons), entry.path());
    ++files;
  }
  BOOST_TEST(files > 0u);
  std::cout << files << " shared meshes read as CGAL reads them" << std::endl;
}

// ---------------------------------------------------------------------------------------------------------
// Everything else is refused, saying what and where

BOOST_AUTO_TEST_CASE(off_files_that_are_refused)
{
  const std::string header = "OFF\n4 2 0\n", vertices = "0 0 0\n1 0 0\n0 1 0\n1 1 0.5\n";
  const std::string faces = "3 0 1 2\n3 1 3 2\n";
  expect_refused(header + vertices + faces + "3 0 1 3\n", "off", {"line 9", "goes on after", "2 faces", "does not match"});
  expect_refused("OFF\n3 2 0\n" + vertices + faces, "off", {"line 8", "goes on after the 3 vertices and 2 faces"});
  expect_refused(header + vertices + "3 0 1 2\n", "off", {"truncated", "1 of the 2 faces"});
  expect_refused(header + vertices + "3 0 1 2 7 7\n3 1 3 2\n", "off", {"line 7", "face 0 lists 5 numbers", "colour"});
  expect_refused(header + vertices + "3 0 1 2 1 1 1 1 1\n3 1 3 2\n", "off", {"line 7", "face 0"});
  expect_refused(header + vertices + "3 0 1.5 2\n3 1 3 2\n", "off", {"line 7", "'1.5' is not a whole number"});
  expect_refused(header + vertices + "3 0 1 x\n3 1 3 2\n", "off", {"line 7", "'x'"});
  expect_refused(header + vertices + "3 0 1 2 red\n3 1 3 2\n", "off", {"line 7", "'red' is not a number"});
  expect_refused(header + "0 0 0\n1 0 0 junk\n0 1 0\n1 1 0.5\n" + faces, "off", {"line 4", "vertex 1", "'junk'"});
  expect_refused(header + vertices + "4 0 1 3 1\n3 1 3 2\n", "off", {"face 0 uses vertex 1 twice"});  // quads are read
  expect_refused("NOFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0.5\n" + faces, "off", {"line 3", "vertex 0 needs 6 numbers"});
  expect_refused("4OFF\n4 2 0\n0 0 0 0\n1 0 0 1\n0 1 0 1\n1 1 0.5 1\n" + faces, "off", {"line 3", "homogeneous coordinate 0"});
  expect_refused("nOFF\n4\n4 2 0\n" + vertices + faces, "off", {"line 2", "dimension 4"});
  expect_refused("XOFF\n4 2 0\n", "off", {"line 1", "does not start with an OFF header", "'XOFF'"});
  expect_refused("OFF\n4 2 0 9\n", "off", {"line 2", "found 4 numbers"});
  expect_refused("OFF\n-4 2 0\n", "off", {"line 2", "'-4' is not a whole number"});
  // Binary: a Geomview face with a colour count, a bad colour count, truncation, and trailing bytes.
  Reference_soup square;
  square.points = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(1, 1, 0.5)};
  square.polygons = square_polygons;
  const std::string binary = binary_off(square, 0);
  expect_refused(binary.substr(0, binary.size() - 6), "off", {"byte ", "face 1 announces 3 corners, more than the rest"});
  expect_refused(binary.substr(0, binary.size() - 2), "off", {"byte ", "the file ends in face 1's number of colour"});
  expect_refused(binary + "abcd", "off", {"byte " + std::to_string(binary.size()), "goes on after the 2 faces"});
  std::string colours = binary;
  colours.replace(colours.size() - 4, 4, bytes_of<std::int32_t>(9, true));
  expect_refused(colours, "off", {"face 1 has 9 colour components"});
  std::string index = binary;
  index.replace(index.size() - 8, 4, bytes_of<std::int32_t>(4, true));
  expect_refused(index, "off", {"byte " + std::to_string(index.size() - 8), "face 1 refers to vertex 4"});
  expect_refused(binary_off(square, 0, "COFF BINARY\n"), "off", {"vertex colours", "not read"});
  // A layout's error is the one of the layout that reads furthest; colours without counts are read by none.
  const std::string openmesh = binary_off(square, 0, "OFF BINARY\n", false, false);
  expect_refused(openmesh.substr(0, openmesh.size() - 2), "off",
                 {"byte " + std::to_string(openmesh.size() - 16), "face 1 announces 3 corners, more than the rest",
                  "little-endian without colour counts (as OpenMesh writes it)", "no layout in use reads the whole file"});
  expect_refused(binary_off(square, 3, "OFF BINARY\n", false, false), "off",
                 {"byte ", "no layout in use reads the whole file"});
}

BOOST_AUTO_TEST_CASE(obj_files_that_are_refused)
{
  expect_refused("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1.9 2 3\n", "obj", {"line 5", "'1.9'", "not a whole number"});
  expect_refused("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "obj", {"line 4", "index 0 is not valid in OBJ (indices start at 1)"});
  expect_refused(square_obj + "v 2 2 2\nv 3 3 3\nf 1 2 99999999999\n", "obj",
                 {"line 9", "face 3 refers to vertex 99999999999", "only 6 vertices"});
  expect_refused("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", "obj", {"line 4", "relative vertex index -4", "only 3"});
  expect_refused("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 4 2\n", "obj", {"face 1 (line 5) uses vertex 2 twice"});
  expect_refused("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", "obj", {"line 4", "face 1 has 2 corners"});
  expect_refused("v 0 0 0\nv 1 0\nv 0 1 0\n", "obj", {"line 2", "vertex 2 has 2 numbers"});
  expect_refused("v 0 0 0\nv 1 nan 0\nv 0 1 0\n", "obj", {"line 2", "vertex 2", "'nan' is not a finite number"});
  expect_refused("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/2 2/2 3/2\n", "obj", {"line 4", "texture coordinate 2", "only 0"});
  expect_refused("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//2 2//1 3//1\n", "obj", {"line 5", "normal 2", "only 1"});
  expect_refused("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n", "obj", {"line 4", "more than 3 parts"});
  expect_refused("v 0 0 0\nbogus 1 2\n", "obj", {"line 2", "unknown OBJ statement 'bogus'"});
  // Elements that are not polygons: the file is not the surface it seems.
  expect_refused(square_obj + "l 1 2\n", "obj", {"line 7", "'l' is a line element (a polyline)", "not read"});
  expect_refused(square_obj + "# x\np 4\n", "obj", {"line 8", "'p' is a point element"});
  expect_refused(square_obj + "cstype bspline\ndeg 3\ncurv 0 1 1 2 3 4\n", "obj", {"line 9", "free-form curve"});
  expect_refused("v 0 0 0\nvp 0.5\ncurv2 1\n", "obj", {"line 3", "'curv2'", "curve on a surface"});
  expect_refused(square_obj + "surf 0 1 0 1 1 2 3 4\n", "obj", {"line 7", "'surf' is a free-form surface"});
  expect_refused("# only a comment\n", "obj", {"no vertices and no faces"});
  // The soup checks name vertices and faces as the file does: from 1, faces with their lines.
  expect_refused("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 5 5 5\nf 1 2 3\n# x\nf 2 4 3\n", "obj",
                 {"vertex 5 belongs to no face"});
  expect_refused("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\n# x\nf 2 3 4\n", "obj",
                 {"faces 1 (line 5) and 2 (line 7) both run from vertex 2 to vertex 3", "inconsistent"});
}

BOOST_AUTO_TEST_CASE(ply_files_that_are_refused)
{
  auto with_header = [](const std::string& from, const std::string& to) {
    std::string header = ply_header;
    header.replace(header.find(from), from.size(), to);
    return header;
  };
  expect_refused(with_header("element face 2", "element face 1") + ply_body, "ply",
                 {"line 15", "goes on after the 4 vertex elements, 1 face elements", "does not match"});
  expect_refused(with_header("element face 2", "element face 3") + ply_body, "ply", {"truncated", "face 2"});
  expect_refused(with_header("element vertex 4", "element vertex 5") + ply_body, "ply", {"line 14", "vertex 4 has 4 values on its line"});
  std::string px = ply_header;
  for(const char* c : {"x\n", "y\n", "z\n"}) px.replace(px.find(std::string("float ") + c), 6 + 2, std::string("float p") + c);
  expect_refused(px + ply_body, "ply", {"line 3", "no x/y/z vertex properties", "px, py, pz"});
  expect_refused(with_header("vertex_indices", "corners") + ply_body, "ply", {"line 7", "no integer list property vertex_indices", "corners"});
  expect_refused(with_header("uchar int", "uchar float") + ply_body, "ply", {"vertex_indices"});
  expect_refused(ply_header + "0 0 0\n1 0 0 7\n0 1 0\n1 1 0.5\n3 0 1 2\n3 1 3 2\n", "ply",
                 {"line 11", "vertex 1 has 4 values on its line, its properties take 3"});
  expect_refused(ply_header + "0 0 0\n1 0\n0 1 0\n1 1 0.5\n3 0 1 2\n3 1 3 2\n", "ply", {"line 11", "vertex 1 ends before its property z"});
  expect_refused(ply_header + "0 0 0\n1 0 0\n0 1 0\n1 1 0.5\n3 0 1.5 2\n3 1 3 2\n", "ply", {"line 14", "face 0 has the vertex_indices '1.5', not an integer"});
  expect_refused(ply_header + "0 0 0\n1 0 0\n0 1 0\n1 1 0.5\n3 0 1 -2\n3 1 3 2\n", "ply", {"line 14", "face 0 refers to vertex -2"});
  expect_refused(ply_header + "0 0 0\n1 0 0\n0 1 0\n1 1 0.5\n4 0 1 3 1\n3 1 3 2\n", "ply", {"face 0 uses vertex 1 twice"});
  expect_refused(with_header("format ascii 1.0", "format binary_middle_endian 1.0") + ply_body, "ply", {"line 2", "unknown format"});
  expect_refused(with_header("property float y", "property real y") + ply_body, "ply", {"line 5", "unknown property type 'real'"});
  expect_refused("ply\nformat ascii 1.0\nelement vertex 4\n", "ply", {"without 'end_header'"});
  expect_refused("PLY\n", "ply", {"line 1", "'ply'"});
  // Binary: a header that announces more than the file holds.
  std::string binary = with_header("format ascii 1.0", "format binary_little_endian 1.0");
  for(float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 1.f, 1.f, 0.5f}) binary += bytes_of(c, false);
  std::string faces;
  for(const auto& polygon : square_polygons) {
    faces += char(3);
    for(std::size_t v : polygon) faces += bytes_of(std::int32_t(v), false);
  }
  expect_square(binary + faces, "ply", "binary reference");
  expect_refused(binary + faces + "x", "ply", {"byte " + std::to_string(binary.size() + faces.size()), "goes on for 1 bytes"});
  expect_refused(binary + faces.substr(0, 20), "ply", {"face 1 has a list vertex_indices of 3 entries, more than"});
  std::string bad_index = binary + faces;
  bad_index.replace(bad_index.size() - 4, 4, bytes_of(std::int32_t(-7), false));
  expect_refused(bad_index, "ply", {"face 1 refers to vertex -7"});
}

BOOST_AUTO_TEST_CASE(stl_files_that_are_refused)
{
  const std::string facet = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";
  expect_refused("solid a\n" + facet, "stl", {"truncated", "endsolid"});
  expect_refused("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid\n",
                 "stl", {"line 6", "facet 0 has 2 corners, not 3"});
  expect_refused("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 x\n", "stl", {"line 4", "facet 0", "'x'"});
  expect_refused("solid a\nfacet 0 0 1\n", "stl", {"line 2", "expected 'facet normal nx ny nz'"});
  expect_refused("solid a\nendsolid a\n", "stl", {"line 2", "no facets"});
  expect_refused("solid a\n" + facet + "endsolid\nrest\n", "stl", {"line 10", "expected 'solid'"});
  std::string binary(80, ' ');
  binary += bytes_of<std::uint32_t>(1000, false);
  expect_refused(binary + std::string(100, '\0'), "stl", {"1000 facets", "has 50084 bytes, this one has 184"});
  expect_refused("abc", "stl", {"3 bytes", "too short"});
}

// ---------------------------------------------------------------------------------------------------------
// A header's counts cost no memory beyond what the file holds

BOOST_AUTO_TEST_CASE(a_header_that_claims_huge_counts_is_refused_with_little_memory)
{
  const std::size_t before = peak_memory_kb();
  std::string coff = "COFF\n4 300000000 0\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n1 1 0 1 1 1 1\n3 0 1 2\n";
  coff.resize(300, '\n');
  expect_refused(coff, "off", {"truncated", "1 of the 300000000 faces"});
  expect_refused("OFF\n300000000 300000000 0\n0 0 0\n", "off", {"truncated", "1 of the 300000000 vertices"});
  expect_refused("OFF BINARY\n" + bytes_of<std::int32_t>(4, true) + bytes_of<std::int32_t>(300000000, true) +
                   bytes_of<std::int32_t>(0, true) + std::string(200, '\0'), "off",
                 {"announces 4 vertices and 300000000 faces", "only 200"});
  const std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 300000000\nproperty list uchar int vertex_indices\nend_header\n";
  expect_refused(ply + std::string(100, '\0'), "ply", {"line 7", "300000000 face elements", "only 64 bytes"});
  expect_refused("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                 "element face 300000000\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                 "ply", {"truncated", "face 1"});
  std::string face = "OFF BINARY\n" + bytes_of<std::int32_t>(3, true) + bytes_of<std::int32_t>(1, true) +
                     bytes_of<std::int32_t>(0, true) + std::string(36, '\0') + bytes_of<std::int32_t>(2000000000, true);
  expect_refused(face + std::string(40, '\0'), "off", {"face 0 announces 2000000000 corners"});
  std::string stl(80, ' ');
  expect_refused(stl + bytes_of<std::uint32_t>(4000000000u, false), "stl", {"4000000000 facets"});
  const std::size_t after = peak_memory_kb();
  BOOST_TEST(after - before < 64 * 1024u, "reading these headers raised the peak memory by " << after - before << " kB");
}

// ---------------------------------------------------------------------------------------------------------
// Damaged files never crash a reader: an error, or by chance a soup

BOOST_AUTO_TEST_CASE(damaged_files_give_an_error_or_a_soup)
{
  const Reference_soup reference;
  std::vector<std::pair<std::string, std::string> > valid = {
    {ascii_off(reference), "off"}, {binary_off(reference, 1), "off"}, {square_obj, "obj"},
    {ply_header + ply_body, "ply"},
    {"solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid\n", "stl"}};
  std::mt19937 random(3);
  std::size_t refused = 0, read_anyway = 0;
  for(const auto& file : valid)
    for(int trial = 0; trial < 300; ++trial) {
      std::string bytes = file.first;
      const int edits = 1 + int(random() % 4);
      for(int e = 0; e < edits && !bytes.empty(); ++e) {
        const std::size_t at = random() % bytes.size();
        switch(random() % 4) {
        case 0: bytes[at] = char(random() % 256); break;
        case 1: bytes.erase(at, 1 + random() % 8); break;
        case 2: bytes.insert(at, 1, " 0123456789\n-./e"[random() % 16]); break;
        default: bytes.resize(at); break;
        }
      }
      try {
        isometric_morph_io::mesh_from_soup(read(bytes, file.second), "x");
        ++read_anyway;
      } catch(const std::runtime_error& e) {
        BOOST_TEST(std::string(e.what()).find("'x") != std::string::npos, e.what());
        ++refused;
      }
    }
  BOOST_TEST(refused > 0u);
  BOOST_TEST_MESSAGE(refused << " damaged files refused, " << read_anyway << " still valid");
}
