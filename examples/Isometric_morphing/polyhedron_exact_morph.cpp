// Morphing two files with CGAL::Polyhedron_3 and an exact kernel, and writing the frame where it belongs.
//
// The output point map of pose_at() is indexed by the vertex descriptors of the source mesh. For Polyhedron_3 a
// descriptor is a handle into the mesh it came from, so the Surface_mesh habit of writing into a copy,
//     Mesh frame = source;  morph.pose_at(0.5, get(CGAL::vertex_point, frame));   // WRONG for Polyhedron_3
// compiles and silently overwrites the points of `source` (the handles are source's), leaving `frame` as it was.
// Below, the two right ways: a dynamic property map of the source mesh, and a second mesh reached through the
// vertex-to-vertex map of copy_face_graph(). The program checks that the source kept its points.
//
// usage: polyhedron_exact_morph SOURCE TARGET [OUTPUT]   (writes the half-way frame to OUTPUT, default half_way.off)

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Isometric_morphing.h>

#include <iostream>
#include <map>
#include <vector>

typedef CGAL::Exact_predicates_exact_constructions_kernel Kernel;  // the morph computes in double (see the manual)
typedef Kernel::Point_3 Point;
typedef CGAL::Polyhedron_3<Kernel> Mesh;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
namespace IM = CGAL::Isometric_morphing;

int main(int argc, char** argv)
{
  if(argc < 3 || argc > 4) {
    std::cerr << "usage: polyhedron_exact_morph SOURCE TARGET [OUTPUT]\n";
    return 2;
  }
  const std::string output = argc == 4 ? argv[3] : "half_way.off";
  Mesh source, target;
  if(!CGAL::IO::read_polygon_mesh(argv[1], source) || !CGAL::IO::read_polygon_mesh(argv[2], target)) {
    std::cerr << "error: cannot read " << argv[1] << " or " << argv[2] << " as a polygon mesh\n";
    return 1;
  }
  std::vector<Point> source_points;  // to check below that the source kept them
  for(vertex_descriptor v : vertices(source)) source_points.push_back(v->point());

  try {
    const IM::Isometric_morph<Mesh> morph(source, target);

    // 1. A dynamic property map of the source mesh: its keys are the source's handles.
    auto frame_points = get(CGAL::dynamic_vertex_property_t<Point>(), source);
    morph.pose_at(0.5, frame_points);

    // 2. A second mesh: its vertices are reached from the source's through the map copy_face_graph() fills.
    Mesh frame;
    std::map<vertex_descriptor, vertex_descriptor> to_frame;
    CGAL::copy_face_graph(source, frame, CGAL::parameters::vertex_to_vertex_map(boost::make_assoc_property_map(to_frame)));
    for(vertex_descriptor v : vertices(source)) to_frame.at(v)->point() = get(frame_points, v);

    // The target pose as a map on the source's vertices (the two files list their vertices in the same order),
    // for the edge-length error of the frame.
    auto target_points = get(CGAL::dynamic_vertex_property_t<Point>(), source);
    auto t = vertices(target).begin();
    for(vertex_descriptor v : vertices(source)) put(target_points, v, (*t++)->point());
    const IM::Length_error error = IM::relative_length_error(source, get(CGAL::vertex_point, source), target_points,
                                                             0.5, frame_points, Kernel());
    std::size_t kept = 0, k = 0;
    for(vertex_descriptor v : vertices(source)) kept += v->point() == source_points[k++];
    std::cout << "half-way frame of " << vertices(source).size() << " vertices (" << morph.method()
              << "): relative edge-length error " << error.rms << " (RMS), " << error.max << " (max); the source kept "
              << kept << " of its points\n";
    if(kept != source_points.size()) {
      std::cerr << "error: the source mesh was overwritten\n";
      return 1;
    }
    if(!CGAL::IO::write_polygon_mesh(output, frame, CGAL::parameters::stream_precision(17))) {
      std::cerr << "error: cannot write " << output << "\n";
      return 1;
    }
  } catch(const IM::Invalid_input& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  std::cout << "wrote " << output << "\n";
  return 0;
}
