// libFuzzer harness: bytes -> a pose pair -> validation and one frame of every method and baseline.
// Findings: a crash, a sanitizer report, an exception of an undocumented kind, a hang, or a frame that is not
// finite although the morph was constructed. Build with -DISOMETRIC_MORPHING_FUZZ=ON and clang (see
// scripts/test.sh); run as  fuzz_pose_pair CORPUS_COPY -max_total_time=60.
//
// Input: byte 0 chooses the decoding.
// - even: the rest is two files separated by a line "---" (the target defaults to the source), read with the
//   tool's readers (src/pose_pair_io.h) in the format (byte 0 / 2) % 4: OFF, OBJ, PLY or STL (ASCII or binary,
//   as the bytes say);
// - odd: a compact binary pair, so that most inputs reach the morph rather than the parser: byte 1 is the
//   number of vertices (3 + b % 14), byte 2 the number of faces (1 + b % 24), then 3 bytes per face (vertex
//   indices mod n), then 3 bytes per vertex for the source and 3 for the target, each byte a coordinate on a
//   coarse grid (many collinear and coincident points) or, for the bytes 250..255, a special value (NaN, +-inf,
//   1e300, 1e-300, 1 + 1e-15). The soup goes through the same checks as the tool's files.
// The byte after those (for the files: the last byte) chooses t (in [-0.25, 1.25]).

#include "../../../src/pose_pair_io.h"

#include <CGAL/Isometric_morphing.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

namespace {

namespace IM = CGAL::Isometric_morphing;
using isometric_morph_io::Mesh;
using isometric_morph_io::Point;
using isometric_morph_io::Vertex;

struct Bytes
{
  const std::uint8_t* data;
  std::size_t size, at = 0;
  std::uint8_t next() { return at < size ? data[at++] : 0; }
};

double coordinate(std::uint8_t b)
{
  switch(b) {
  case 250: return std::numeric_limits<double>::quiet_NaN();
  case 251: return std::numeric_limits<double>::infinity();
  case 252: return -std::numeric_limits<double>::infinity();
  case 253: return 1e300;
  case 254: return 1e-300;
  case 255: return 1 + 1e-15;
  default: return (double(b) - 125) / 8;
  }
}

[[noreturn]] void finding(const std::string& what)
{
  std::fprintf(stderr, "FINDING: %s\n", what.c_str());
  std::abort();
}

template <class Morph, class Frame>
void check_frame(const Mesh& mesh, const Morph& morph, double t, Frame frame, const std::string& what)
{
  try {
    morph.pose_at(t, frame);
  } catch(const IM::Invalid_input&) {  // documented: an extrapolated length that is not positive
    if(t >= 0 && t <= 1) finding(what + ": pose_at threw inside [0, 1]");
    return;
  }
  for(Vertex v : vertices(mesh)) {
    const Point& p = get(frame, v);
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      finding(what + ": a frame coordinate is not finite at t = " + std::to_string(t));
  }
}

void morph_all(const Mesh& mesh, const Mesh::Property_map<Vertex, Point>& target, double t)
{
  auto frame = get(CGAL::dynamic_vertex_property_t<Point>(), mesh);
  for(IM::Reconstruction_method method :
      {IM::Reconstruction_method::automatic, IM::Reconstruction_method::polygon, IM::Reconstruction_method::tree,
       IM::Reconstruction_method::average, IM::Reconstruction_method::exponential,
       IM::Reconstruction_method::least_squares, IM::Reconstruction_method::refined}) {
    try {
      const IM::Isometric_morph<Mesh> morph(mesh, mesh.points(), target,
                                            IM::parameters::reconstruction_method(method).candidate_budget(2000));
      check_frame(mesh, morph, t, frame, IM::method_name(method));
    } catch(const IM::Invalid_input&) {
    } catch(const IM::Candidate_budget_exceeded&) {
    }
  }
  try {
    const IM::Linear_interpolation<Mesh> linear(mesh, mesh.points(), target);
    check_frame(mesh, linear, t, frame, "linear");
  } catch(const IM::Invalid_input&) {
  }
  try {
    const IM::Deformation_gradient_interpolation<Mesh> gradient(mesh, mesh.points(), target);
    check_frame(mesh, gradient, t, frame, "deformation gradient");
  } catch(const IM::Invalid_input&) {
  }
}

void run(Bytes bytes)
{
  const std::uint8_t mode = bytes.next();
  Mesh source, target;
  if(mode % 2 == 0) {
    // The files are the bytes between byte 0 and the last byte, which chooses t.
    const std::string text(reinterpret_cast<const char*>(bytes.data + 1), bytes.size < 2 ? 0 : bytes.size - 2);
    const std::size_t split = text.find("\n---\n");
    const std::string source_file = text.substr(0, split);
    const std::string target_file = split == std::string::npos ? text : text.substr(split + 5);
    static const char* const formats[] = {"off", "obj", "ply", "stl"};
    const std::string format = formats[(mode / 2) % 4];
    source = isometric_morph_io::mesh_from_soup(isometric_morph_io::read_soup(source_file, format, "source"), "source");
    target = isometric_morph_io::mesh_from_soup(isometric_morph_io::read_soup(target_file, format, "target"), "target");
    bytes.at = bytes.size - 1;  // t from the last byte
  } else {
    const std::size_t n = 3 + bytes.next() % 14, f = 1 + bytes.next() % 24;
    isometric_morph_io::Soup soup, target_soup;
    for(std::size_t i = 0; i < f; ++i) {
      std::vector<std::size_t> face;
      for(int k = 0; k < 3; ++k) face.push_back(bytes.next() % n);
      soup.polygons.push_back(face);
    }
    for(isometric_morph_io::Soup* s : {&soup, &target_soup})
      for(std::size_t i = 0; i < n; ++i) {
        const double x = coordinate(bytes.next()), y = coordinate(bytes.next()), z = coordinate(bytes.next());
        s->points.emplace_back(x, y, z);
      }
    target_soup.polygons = soup.polygons;
    source = isometric_morph_io::mesh_from_soup(soup, "source");
    target = isometric_morph_io::mesh_from_soup(target_soup, "target");
  }
  const double t = -0.25 + 1.5 * bytes.next() / 255.0;
  // The tool's path from two meshes to a pair: polygon faces triangulated, the morph on the triangles.
  const isometric_morph_io::Pose_pair_mesh pair =
    isometric_morph_io::make_pose_pair(source, target, IM::internal::Soup_indices());
  morph_all(pair.triangulation.triangles, pair.target, t);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size == 0) return 0;
  try {
    run(Bytes{data, size});
  } catch(const IM::Invalid_input&) {  // documented kinds: refused input
  } catch(const std::runtime_error&) {  // the reader's errors (Invalid_input is one too)
  }
  return 0;
}
