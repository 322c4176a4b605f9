// A pipeline from two files to an animation: read both poses, check them, morph, and write the source mesh
// (OBJ) with a point cache of all frames (Point Cache 2, `.pc2`, the format of Blender's Mesh Cache modifier and
// of 3ds Max). In Blender: import OUTPUT_DIR/source.obj (keep the vertex order), add a Mesh Cache modifier with
// format PC2 and file OUTPUT_DIR/morph.pc2, and play the timeline.
//
// usage: morph_animation SOURCE TARGET OUTPUT_DIR [FRAMES]   (default 25 frames)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Isometric_morphing.h>

#include <boost/property_map/property_map.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
namespace IM = CGAL::Isometric_morphing;

// Point Cache 2: a 32-byte little-endian header, then per frame the vertices' x y z as 32-bit floats.
class Point_cache_writer
{
public:
  Point_cache_writer(const std::string& file, std::size_t vertices, std::size_t frames)
    : m_out(file, std::ios::binary)
  {
    m_out.write("POINTCACHE2", 12);  // with its terminating zero
    write_int(1);                    // file version
    write_int(std::int32_t(vertices));
    write_float(0.f);                // start frame
    write_float(1.f);                // sampling rate: one sample per frame
    write_int(std::int32_t(frames));
  }
  void write_frame(const std::vector<Point>& points)
  {
    for(const Point& p : points)
      for(int i = 0; i < 3; ++i) write_float(float(CGAL::to_double(p[i])));
  }
  bool good() const { return bool(m_out); }

private:
  void write_int(std::int32_t value) { write_bytes(&value); }
  void write_float(float value) { write_bytes(&value); }
  template <class T>
  void write_bytes(const T* value)  // the host is little-endian (x86, ARM), as the format is
  {
    m_out.write(reinterpret_cast<const char*>(value), sizeof(T));
  }
  std::ofstream m_out;
};

int main(int argc, char** argv)
{
  if(argc < 4 || argc > 5) {
    std::cerr << "usage: morph_animation SOURCE TARGET OUTPUT_DIR [FRAMES]\n";
    return 2;
  }
  const std::string folder = argv[3];
  const int frames = argc == 5 ? std::atoi(argv[4]) : 25;
  if(frames < 2) {
    std::cerr << "error: FRAMES must be at least 2\n";
    return 2;
  }
  Mesh source, target;
  if(!CGAL::IO::read_polygon_mesh(argv[1], source) || !CGAL::IO::read_polygon_mesh(argv[2], target)) {
    std::cerr << "error: cannot read " << argv[1] << " or " << argv[2] << " as a polygon mesh\n";
    return 1;
  }
  try {
    const IM::Isometric_morph<Mesh> morph(source, target);  // validates both poses: throws IM::Invalid_input

    std::filesystem::create_directories(folder);
    if(!CGAL::IO::write_OBJ(folder + "/source.obj", source, CGAL::parameters::stream_precision(9))) {
      std::cerr << "error: cannot write " << folder << "/source.obj\n";
      return 1;
    }
    // The frames go into a vector indexed like the vertices: any writable vertex point map will do.
    std::vector<Point> points(num_vertices(source));
    const auto frame = boost::make_iterator_property_map(points.begin(), get(CGAL::vertex_index, source));
    Point_cache_writer cache(folder + "/morph.pc2", points.size(), std::size_t(frames));
    double worst = 0;
    for(int k = 0; k < frames; ++k) {
      const double t = double(k) / (frames - 1);
      morph.pose_at(t, frame);
      cache.write_frame(points);
      // Against the edge lengths interpolated between the poses (Surface_mesh: the target's vertex indices are
      // the source's, as both files list their vertices in the same order).
      worst = (std::max)(worst, IM::relative_length_error(source, source.points(), target.points(), t, frame, Kernel()).rms);
    }
    if(!cache.good()) {
      std::cerr << "error: cannot write " << folder << "/morph.pc2\n";
      return 1;
    }
    std::cout << "wrote " << folder << "/source.obj and " << folder << "/morph.pc2 (" << frames << " frames of "
              << points.size() << " vertices); relative edge-length error (RMS) at most " << worst << "\n";
  } catch(const IM::Invalid_input& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
