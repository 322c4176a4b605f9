// Morphing a general triangle mesh (with interior vertices, boundary or closed, one or several components):
// the shape-space line is walked along a minimum spanning tree of the dual graph, then made globally consistent
// by the refined method (the default). Compares the methods with linear vertex interpolation.
//
// usage: general_mesh_morph [SOURCE TARGET]     (default: a generated folded plate, morphed to other folds)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Isometric_morphing.h>

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;
namespace IM = CGAL::Isometric_morphing;

int main(int argc, char** argv)
{
  Mesh mesh;
  Mesh::Property_map<Vertex, Point> target = mesh.add_property_map<Vertex, Point>("v:target").first;
  if(argc == 3) {
    Mesh target_mesh;
    if(!CGAL::IO::read_polygon_mesh(argv[1], mesh) || !CGAL::IO::read_polygon_mesh(argv[2], target_mesh)) {
      std::cerr << "error: cannot read " << argv[1] << " or " << argv[2] << "\n";
      return 1;
    }
    IM::check_same_connectivity(mesh, target_mesh);  // throws IM::Invalid_input naming the first difference
    target = mesh.add_property_map<Vertex, Point>("v:target").first;
    auto t = vertices(target_mesh).begin();
    for(Vertex v : vertices(mesh)) target[v] = target_mesh.point(*t++);
  } else {
    // A plate folded along two grid lines, morphed to other fold angles: an isometric path exists.
    const IM::Pose_pair plate = IM::folded_plate(12, 6, {4, 8}, {0.8, -1.2}, {-0.5, 2.0});
    IM::make_mesh(plate.source, plate.triangles, mesh);
    target = mesh.add_property_map<Vertex, Point>("v:target").first;
    IM::set_pose(mesh, plate.target, target);
  }

  const IM::Linear_interpolation<Mesh> lerp(mesh, mesh.points(), target);
  const IM::Sequence_quality baseline = IM::sequence_quality(mesh, lerp, mesh.points(), target, 11, Kernel());
  std::cout << "linear interpolation: relative edge-length RMS " << baseline.mean_rms << "\n";

  for(IM::Reconstruction_method method : {IM::Reconstruction_method::tree, IM::Reconstruction_method::average,
                                          IM::Reconstruction_method::least_squares, IM::Reconstruction_method::refined}) {
    // all per-pair work, once
    const IM::Isometric_morph<Mesh> morph(mesh, mesh.points(), target, IM::parameters::reconstruction_method(method));
    const IM::Sequence_quality q = IM::sequence_quality(mesh, morph, mesh.points(), target, 11, Kernel());
    std::cout << IM::method_name(method) << ": relative edge-length RMS " << q.mean_rms << ", max " << q.max
              << ", mean dihedral deviation " << q.mean_dihedral_deviation << " degrees, "
              << 1e3 * q.seconds_per_frame << " ms per frame, " << morph.number_of_components() << " component(s)\n";
  }

  // One frame without keeping a morph: the free function does the per-pair work, writes the frame, and drops it.
  auto half_way = get(CGAL::dynamic_vertex_property_t<Point>(), mesh);
  IM::isometric_morph_pose(mesh, mesh.points(), target, 0.5, half_way);
  std::cout << "half-way pose by isometric_morph_pose(): relative edge-length RMS "
            << IM::relative_length_error(mesh, mesh.points(), target, 0.5, half_way, Kernel()).rms << "\n";
  return 0;
}
