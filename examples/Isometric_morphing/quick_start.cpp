// Quick start: morphs two poses given as files and writes the half-way pose.
// usage: quick_start SOURCE TARGET OUTPUT     (e.g. data/finger0.ply data/finger1.ply half_way.off)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Isometric_morphing.h>

typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;

int main(int argc, char** argv)
{
  Mesh source, target;
  if(argc != 4 || !CGAL::IO::read_polygon_mesh(argv[1], source) || !CGAL::IO::read_polygon_mesh(argv[2], target))
    return 1;
  const CGAL::Isometric_morphing::Isometric_morph<Mesh> morph(source, target);  // all per-pair work, once
  Mesh frame = source;                 // a copy: Surface_mesh's vertex indices are the same in both
  morph.pose_at(0.5, frame.points());  // one frame, linear time; t = 0 is the source, t = 1 the target
  return CGAL::IO::write_polygon_mesh(argv[3], frame, CGAL::parameters::stream_precision(17)) ? 0 : 1;
}
