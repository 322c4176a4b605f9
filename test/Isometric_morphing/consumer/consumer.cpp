// The consumer project's program: morphs a strip (a triangulated 3D polygon, so the morph is exact) to its
// mirror image and checks, with its own edge-length computation, that the half-way frame is isometric to the
// source and differs from both poses. Exit 0 on success, 1 with a message otherwise.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Isometric_morphing.h>

#include <algorithm>
#include <cmath>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;

int main()
{
  // The strip on y = sin x (width 0.5 along z) as source, on y = -sin x as target.
  Mesh mesh;
  Mesh::Property_map<Vertex, Point> target = mesh.add_property_map<Vertex, Point>("v:target").first;
  const int n = 40;
  for(int i = 0; i < n; ++i) {
    const double x = 0.2 * i;
    for(double z : {0.0, 0.5}) target[mesh.add_vertex(Point(x, std::sin(x), z))] = Point(x, -std::sin(x), z);
  }
  for(int i = 0; i + 1 < n; ++i) {
    const Vertex a(2 * i), b(2 * i + 1), c(2 * i + 2), d(2 * i + 3);
    mesh.add_face(a, c, b);
    mesh.add_face(b, c, d);
  }

  const CGAL::Isometric_morphing::Isometric_morph<Mesh> morph(mesh, mesh.points(), target);
  Mesh::Property_map<Vertex, Point> frame = mesh.add_property_map<Vertex, Point>("v:frame").first;
  morph.pose_at(0.5, frame);

  double length_error = 0, from_source = 0, from_target = 0;
  for(Mesh::Edge_index e : edges(mesh)) {
    const Vertex u = mesh.source(mesh.halfedge(e)), v = mesh.target(mesh.halfedge(e));
    const double l0 = std::sqrt(CGAL::squared_distance(mesh.point(u), mesh.point(v)));
    const double l = std::sqrt(CGAL::squared_distance(frame[u], frame[v]));
    length_error = (std::max)(length_error, std::abs(l - l0) / l0);
  }
  for(Vertex v : vertices(mesh)) {
    from_source = (std::max)(from_source, std::sqrt(CGAL::squared_distance(frame[v], mesh.point(v))));
    from_target = (std::max)(from_target, std::sqrt(CGAL::squared_distance(frame[v], target[v])));
  }
  std::cout << "half-way frame: max relative edge-length error " << length_error << ", moved " << from_source
            << " from the source and " << from_target << " from the target\n";
  if(!(length_error < 1e-9) || !(from_source > 0.1) || !(from_target > 0.1)) {
    std::cerr << "error: the half-way frame is not an isometric in-between pose\n";
    return 1;
  }
  return 0;
}
