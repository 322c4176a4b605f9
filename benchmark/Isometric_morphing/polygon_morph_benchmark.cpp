// Time per frame of the polygon morph (Theorem 1) on sine strips of growing size, measured side by side with a
// bare pass over the same mesh that computes every edge length and face normal.
// Targets: within 4x of the bare pass, and linear growth (8x the faces, at most 10x the time).
//
// usage: polygon_morph_benchmark [--quick]     (--quick stops at 64,000 faces)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Isometric_morphing.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;
typedef CGAL::Surface_mesh<Point> Mesh;
namespace IM = CGAL::Isometric_morphing;

namespace {

template <class Function>
double best_seconds(Function f, int repeats)
{
  double best = 1e300;
  for(int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

// The reference: one pass that computes what a frame is made of, every edge length and every face normal.
double bare_pass(const Mesh& mesh, std::vector<double>& lengths, std::vector<Vector>& normals)
{
  double sum = 0;
  for(Mesh::Edge_index e : edges(mesh)) {
    const Mesh::Halfedge_index h = halfedge(e, mesh);
    lengths[e.idx()] = std::sqrt(CGAL::squared_distance(mesh.point(source(h, mesh)), mesh.point(target(h, mesh))));
  }
  for(Mesh::Face_index f : faces(mesh)) {
    const Mesh::Halfedge_index h = halfedge(f, mesh);
    const Point& p = mesh.point(source(h, mesh));
    const Vector n = CGAL::cross_product(mesh.point(target(h, mesh)) - p, mesh.point(target(next(h, mesh), mesh)) - p);
    normals[f.idx()] = n / std::sqrt(n.squared_length());
    sum += normals[f.idx()].z();
  }
  return sum;
}

// Quality on generated polygon pairs: the figure of a sequence is the mean over its interior frames
// (t = 0.1 .. 0.9) of the relative edge-length RMS error, and the largest max error, for the polygon morph
// and for linear vertex interpolation (lerp), as defined in ../shared/METRICS.md.
void quality_table()
{
  struct Case { const char* name; IM::Pose_pair pair; };
  const Case cases[] = {{"sine strip, 400 faces (Fig. 2)", IM::sine_strip(200)},
                        {"random bent polygon, 60 vertices", IM::random_bent_polygon(60, 1)},
                        {"random bent polygon, 2000 vertices", IM::random_bent_polygon(2000, 2)}};
  std::printf("quality over 11 frames (mean RMS of interior frames, largest max)\n");
  std::printf("%-38s %12s %12s %12s %12s\n", "pair", "morph RMS", "morph max", "lerp RMS", "lerp max");
  for(const Case& c : cases) {
    Mesh mesh;
    IM::make_mesh(c.pair.source, c.pair.triangles, mesh);
    auto target = mesh.add_property_map<Mesh::Vertex_index, Point>("v:target").first;
    auto frame = mesh.add_property_map<Mesh::Vertex_index, Point>("v:frame").first;
    IM::set_pose(mesh, c.pair.target, target);
    const IM::Isometric_morph<Mesh> morph(mesh, mesh.points(), target);
    double morph_rms = 0, morph_max = 0, lerp_rms = 0, lerp_max = 0;
    for(int k = 1; k <= 9; ++k) {
      const double t = k / 10.0;
      morph.pose_at(t, frame);
      IM::Length_error e = IM::relative_length_error(mesh, mesh.points(), target, t, frame, Kernel());
      morph_rms += e.rms / 9;
      morph_max = std::max(morph_max, e.max);
      for(Mesh::Vertex_index v : vertices(mesh))
        frame[v] = CGAL::barycenter(mesh.point(v), 1 - t, target[v], t);
      e = IM::relative_length_error(mesh, mesh.points(), target, t, frame, Kernel());
      lerp_rms += e.rms / 9;
      lerp_max = std::max(lerp_max, e.max);
    }
    std::printf("%-38s %12.2e %12.2e %12.2e %12.2e\n", c.name, morph_rms, morph_max, lerp_rms, lerp_max);
  }
  std::printf("\n");
}

} // namespace

int main(int argc, char** argv)
{
  quality_table();

  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::vector<std::size_t> sizes = {1000, 8000, 64000};
  if(!quick) {
    sizes.push_back(512000);
    sizes.push_back(1000000);
  }

  std::printf("polygon morph of sine strips: time per frame next to a bare pass (edge lengths + face normals)\n");
  std::printf("%10s %12s %14s %14s %8s %12s\n", "faces", "setup ms", "morph ms/frame", "bare ms/pass", "ratio",
              "growth");
  double previous_morph = 0;
  std::size_t previous_faces = 0;
  bool within_4x = true, linear = true;
  for(std::size_t faces_wanted : sizes) {
    const IM::Pose_pair strip = IM::sine_strip(faces_wanted / 2, 0.5, 200.0);
    Mesh mesh;
    IM::make_mesh(strip.source, strip.triangles, mesh);
    auto target = mesh.add_property_map<Mesh::Vertex_index, Point>("v:target").first;
    auto frame = mesh.add_property_map<Mesh::Vertex_index, Point>("v:frame").first;
    IM::set_pose(mesh, strip.target, target);

    const auto setup_start = std::chrono::steady_clock::now();
    const IM::Isometric_morph<Mesh> morph(mesh, mesh.points(), target);
    const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - setup_start).count();

    std::vector<double> lengths(num_edges(mesh));
    std::vector<Vector> normals(num_faces(mesh));
    const int repeats = faces_wanted >= 500000 ? 5 : 15;
    double sink = 0;
    // Interleaved so that both see the same machine state.
    double morph_seconds = 1e300, bare_seconds = 1e300;
    for(int round = 0; round < 3; ++round) {
      int k = 0;
      morph_seconds = std::min(morph_seconds, best_seconds([&] { morph.pose_at(0.1 * (++k % 10), frame); }, repeats));
      bare_seconds = std::min(bare_seconds, best_seconds([&] { sink += bare_pass(mesh, lengths, normals); }, repeats));
    }
    const double ratio = morph_seconds / bare_seconds;
    within_4x = within_4x && ratio <= 4;
    char growth[32] = "";
    if(previous_faces > 0 && num_faces(mesh) == 8 * previous_faces) {
      const double g = morph_seconds / previous_morph;
      linear = linear && g <= 10;
      std::snprintf(growth, sizeof growth, "%.2fx", g);
    }
    std::printf("%10zu %12.2f %14.4f %14.4f %8.2f %12s\n", std::size_t(num_faces(mesh)), 1e3 * setup,
                1e3 * morph_seconds, 1e3 * bare_seconds, ratio, growth);
    previous_morph = morph_seconds;
    previous_faces = num_faces(mesh);
    if(sink == 12345.678) std::printf(" ");
  }
  std::printf("target within 4x of the bare pass: %s\n", within_4x ? "met" : "NOT met");
  std::printf("target linear growth (8x faces, <= 10x time): %s\n", linear ? "met" : "NOT met");
  return 0;
}
