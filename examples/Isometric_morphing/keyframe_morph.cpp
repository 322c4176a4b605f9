// A keyframe morph: five poses of a folding strip (folding_strip_animation(), an animation whose every instant
// is known) as keys at uneven times, and the in-betweens of the path through them. The strip is a triangulated
// polygon, so every frame is exactly isometric; the path passes through every key and moves smoothly through it.
// Each frame is compared with the animation's own pose at that time.
//
// usage: keyframe_morph [OUTPUT_DIR [FRAMES]]
// writes OUTPUT_DIR/keyframe_00.off, ... (FRAMES frames over [0, 1], 21 by default)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Isometric_morphing.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
namespace IM = CGAL::Isometric_morphing;

int main(int argc, char** argv)
{
  const std::string folder = argc > 1 ? argv[1] : "keyframe_morph";
  const int frames = argc > 2 ? std::stoi(argv[2]) : 21;
  if(frames < 2) {
    std::cerr << "error: at least 2 frames\n";
    return 2;
  }
  std::filesystem::create_directories(folder);

  //! [keyframe morph]
  // The keys: one mesh per pose, all with the same faces, at the times of the animation they were taken at.
  const IM::Folding_strip_animation animation = IM::folding_strip_animation(30, 1);
  const std::vector<double> key_times = {0.0, 0.2, 0.45, 0.7, 1.0};
  std::vector<Mesh> keys(key_times.size());
  for(std::size_t k = 0; k < keys.size(); ++k)
    IM::make_mesh(animation.pose(key_times[k]), animation.triangles, keys[k]);

  // All the work shared by the frames (validation, dual tree, the curves through the keys) happens once, here.
  const IM::Isometric_morph<Mesh> morph(keys, key_times);

  Mesh frame = keys.front();          // frames go into the points of a copy of the first key
  morph.pose_at(0.3, frame.points());  // the frame at t = 0.3, between the keys at 0.2 and 0.45
  //! [keyframe morph]

  for(int i = 0; i < frames; ++i) {
    const double t = double(i) / (frames - 1);
    morph.pose_at(t, frame.points());
    // How far from isometric (every length is its rest length) and from the animation's own pose at t.
    const std::vector<std::array<double, 3> > truth = animation.pose(t);
    double length_error = 0, distance = 0;
    for(Mesh::Edge_index e : edges(frame)) {
      const Mesh::Vertex_index a = source(e, frame), b = target(e, frame);
      const auto& pa = animation.rest[std::size_t(a)];
      const auto& pb = animation.rest[std::size_t(b)];
      const double rest = std::hypot(pa[0] - pb[0], pa[1] - pb[1], pa[2] - pb[2]);
      const double length = std::sqrt(CGAL::squared_distance(frame.point(a), frame.point(b)));
      length_error = std::max(length_error, std::abs(length - rest) / rest);
    }
    for(Mesh::Vertex_index v : vertices(frame)) {
      const auto& p = truth[std::size_t(v)];
      distance = std::max(distance, std::sqrt(CGAL::squared_distance(frame.point(v), Point(p[0], p[1], p[2]))));
    }
    char name[32];
    std::snprintf(name, sizeof name, "keyframe_%02d.off", i);
    if(!CGAL::IO::write_polygon_mesh(folder + "/" + name, frame, CGAL::parameters::stream_precision(17))) {
      std::cerr << "error: cannot write " << folder << "/" << name << "\n";
      return 1;
    }
    std::cout << "t = " << t << ": relative edge-length error " << length_error << " (max), largest distance to the "
              << "animation " << distance << ", " << name << "\n";
    if(!(length_error < 1e-9)) {
      std::cerr << "error: the frame at t = " << t << " is not isometric\n";
      return 1;
    }
  }
  std::cout << morph.number_of_keys() << " keys, " << frames << " frames in " << folder << "/\n";
  return 0;
}
