// The morph of the paper's Figures 2 and 3: a strip on the curve y = sin x, thickened along z, morphed to the
// same strip on y = -sin x. The strip is a triangulated 3D polygon, so the morph is exact (Theorem 1): every
// frame is isometric to both poses.
//
// usage: polygon_strip_morph [OUTPUT_DIR [FRAMES]]
// writes OUTPUT_DIR/strip_source.off, strip_target.off and strip_frame_00.off, ...

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Isometric_morphing.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
namespace IM = CGAL::Isometric_morphing;

int main(int argc, char** argv)
{
  const std::string folder = argc > 1 ? argv[1] : "strip_morph";
  const int frames = argc > 2 ? std::stoi(argv[2]) : 9;
  if(frames < 2) {
    std::cerr << "error: at least 2 frames\n";
    return 2;
  }
  std::filesystem::create_directories(folder);

  // One mesh with two vertex point maps: the source pose as its points, the target pose in "v:target".
  const IM::Pose_pair strip = IM::sine_strip(60, 0.5);
  Mesh mesh;
  IM::make_mesh(strip.source, strip.triangles, mesh);
  Mesh::Property_map<Mesh::Vertex_index, Point> target = mesh.add_property_map<Mesh::Vertex_index, Point>("v:target").first;
  IM::set_pose(mesh, strip.target, target);

  // All per-pair work (validation, shape-space points, dual tree) happens once, here.
  const IM::Isometric_morph<Mesh> morph(mesh, mesh.points(), target);

  Mesh frame = mesh;  // the frames are written into the points of a copy
  const auto write = [&](const Mesh& m, const std::string& name) {
    if(!CGAL::IO::write_polygon_mesh(folder + "/" + name, m, CGAL::parameters::stream_precision(17)))
      throw std::runtime_error("cannot write " + folder + "/" + name);
  };
  write(mesh, "strip_source.off");
  for(Mesh::Vertex_index v : vertices(frame)) frame.point(v) = target[v];
  write(frame, "strip_target.off");

  for(int k = 0; k < frames; ++k) {
    const double t = double(k) / (frames - 1);
    morph.pose_at(t, frame.points());  // any writable vertex point map will do
    const IM::Length_error error = IM::relative_length_error(mesh, mesh.points(), target, t, frame.points(), Kernel());
    char name[32];
    std::snprintf(name, sizeof name, "strip_frame_%02d.off", k);
    write(frame, name);
    std::cout << "t = " << t << ": relative edge-length error " << error.max << " (max), " << name << "\n";
  }
  std::cout << "wrote " << frames << " frames to " << folder << "/\n";
  return 0;
}
